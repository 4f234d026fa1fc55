#include "Core/Tool/SetupTemplate.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "Core/Common/Error.h"
#include "Core/Common/Text.h"

namespace spacetime {

namespace {

template <class T>
std::unique_ptr<T> created(const Registry& registry, const std::string& type, const std::string& name) {
  std::unique_ptr<Component> made = registry.create(type);
  T* typed = dynamic_cast<T*>(made.get());
  if (!typed) throw Error("the registry's '" + type + "' is not a " + T::kKind);
  made.release();
  std::unique_ptr<T> out(typed);
  out->setName(name);
  return out;
}

std::string joined(const std::vector<std::string>& words) { return joinNames(words, " "); }

std::string numbers(const std::vector<double>& values) {
  std::vector<std::string> words;
  for (double v : values) words.push_back(formatDouble(v));
  return joined(words);
}

std::string rangeText(const CoordinateInfo& c) {
  if (!std::isfinite(c.rangeMin) && !std::isfinite(c.rangeMax)) return "no range";
  return "range " + formatDouble(c.rangeMin) + " to " + formatDouble(c.rangeMax) + (c.clamped ? ", clamped" : "");
}

/// The default value moved by a step (0.2 rad, 0.05 m) up, or down where up leaves the range, or
/// to the middle of a range narrower than the step.
double targetValue(const CoordinateInfo& c) {
  const double step = c.rotational ? 0.2 : 0.05, v = c.defaultValue;
  if (v + step <= c.rangeMax) return v + step;
  if (v - step >= c.rangeMin) return v - step;
  return 0.5 * (c.rangeMin + c.rangeMax);
}

/// The markers within 1 cm of the lowest along up at the default pose.
std::vector<std::string> lowestMarkers(const Model& model) {
  if (model.markers().empty()) return {};
  Eigen::VectorXd q(model.numCoordinates());
  for (int i = 0; i < model.numCoordinates(); ++i) q[i] = model.coordinates()[i].defaultValue;
  const auto data = model.createData();
  std::vector<double> heights;
  for (size_t m = 0; m < model.markers().size(); ++m)
    heights.push_back(model.up().dot(model.markerPosition(*data, q, static_cast<int>(m))));
  const double lowest = *std::min_element(heights.begin(), heights.end());
  std::vector<std::string> out;
  for (size_t m = 0; m < heights.size(); ++m)
    if (heights[m] <= lowest + 0.01) out.push_back(model.markers()[m].name);
  return out;
}

void writePose(std::ostringstream& out, const std::string& name, const std::string& time,
               const std::vector<std::string>& coordinates, const std::vector<double>& values) {
  out << "        <PoseAtTime name=\"" << name << "\">\n"
      << "            <time>" << time << "</time>\n"
      << "            <coordinates>" << joined(coordinates) << "</coordinates>\n"
      << "            <values>" << numbers(values) << "</values>\n"
      << "            <speeds>" << numbers(std::vector<double>(values.size(), 0.0)) << "</speeds>\n"
      << "        </PoseAtTime>\n";
}

}  // namespace

std::unique_ptr<SpacetimeTool> spacetimeToolTemplate(const Registry& registry) {
  auto tool = created<SpacetimeTool>(registry, "SpacetimeTool", "my_setup");
  tool->parameterization.set(created<TrajectoryParameterization>(registry, "HermiteSimpsonCollocation", "mesh"));
  tool->objectives.add(created<Objective>(registry, "Effort", "effort"));
  tool->solver.set(created<Solver>(registry, "IpoptSolver", "ipopt"));
  tool->verifier.set(created<ForwardDynamicsVerifier>(registry, "ForwardDynamicsVerifier", "replay"));
  return tool;
}

std::string newSetupXml(const Model& model, const std::string& modelFile, const std::string& name) {
  const auto& coordinates = model.coordinates();
  std::vector<std::string> contactMarkers;
  bool unactuated = false;
  for (const auto& c : coordinates) unactuated = unactuated || !c.actuated;
  if (unactuated) contactMarkers = lowestMarkers(model);

  std::vector<std::string> startNames, endNames;
  std::vector<double> startValues, endValues;
  for (const auto& c : coordinates) {
    if (!c.actuated && !contactMarkers.empty()) continue;  // the contact places a floating base
    startNames.push_back(c.name);
    startValues.push_back(c.defaultValue);
    endNames.push_back(c.name);
    endValues.push_back(c.actuated ? targetValue(c) : c.defaultValue);
  }

  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<!-- A setup for " << modelFile << ", written by `spacetime-tool new`: from the model's default pose at rest\n"
      << "     to a pose that moves each actuated coordinate a little, at rest, in 1 s, minimizing the\n"
      << "     integral of the squared actuator forces. Edit the poses, the time and the objective;\n"
      << "     `spacetime-tool list-types` and `print-xml TYPE` document every component.\n"
      << "     Coordinates (rad or m; the physical law holds on every unactuated one):\n";
  for (const auto& c : coordinates)
    out << "       " << c.name << ": " << (c.rotational ? "rotation" : "translation") << ", default "
        << formatDouble(c.defaultValue) << ", " << rangeText(c) << ", "
        << (c.actuated ? "actuated by " + c.actuator : std::string("unactuated")) << "\n";
  if (!model.markers().empty()) {
    std::vector<std::string> markerNames;
    for (const auto& m : model.markers()) markerNames.push_back(m.name + " (on " + m.body + ")");
    out << "     Markers: " << joined(markerNames) << ".\n";
  }
  if (!contactMarkers.empty())
    out << "     The unactuated coordinates are a floating base: it stands on its lowest markers, "
        << joined(contactMarkers) << ",\n     for the whole time (the ContactPhase 'stance'), which place it. -->\n";
  else
    out << "     -->\n";
  out << "<SpacetimeTool name=\"" << name << "\">\n"
      << "    <model_file>" << modelFile << "</model_file>\n"
      << "    <time_range>0 1</time_range>\n"
      << "    <parameterization>\n"
      << "        <HermiteSimpsonCollocation name=\"mesh\">\n"
      << "            <num_intervals>50</num_intervals>\n"
      << "        </HermiteSimpsonCollocation>\n"
      << "    </parameterization>\n"
      << "    <objectives>\n"
      << "        <Effort name=\"effort\"/>\n"
      << "    </objectives>\n"
      << "    <constraints>\n";
  writePose(out, "start_at_rest", "start", startNames, startValues);
  writePose(out, "end_at_rest", "end", endNames, endValues);
  if (!contactMarkers.empty())
    out << "        <ContactPhase name=\"stance\">\n"
        << "            <markers>" << joined(contactMarkers) << "</markers>\n"
        << "            <time_interval>0 1</time_interval>\n"
        << "        </ContactPhase>\n";
  out << "    </constraints>\n"
      << "    <solver>\n"
      << "        <IpoptSolver name=\"ipopt\"/>\n"
      << "    </solver>\n"
      << "</SpacetimeTool>\n";
  return out.str();
}

}  // namespace spacetime
