#include "Core/Verification/VerificationReport.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

namespace spacetime {

namespace {
const char* unitOf(bool rotational) { return rotational ? "rad" : "m"; }
}  // namespace

std::string verificationSummaryLine(const VerificationReport& r) {
  std::ostringstream s;
  s.precision(3);
  auto worst = [&]() -> const CoordinateDeviation* {
    const CoordinateDeviation* w = nullptr;
    for (const auto& c : r.coordinates)
      if (!w || c.maxError > w->maxError) w = &c;
    return w;
  };
  const CoordinateDeviation* w = worst();
  if (r.passed) {
    s << "passed, max |q error| " << r.maxError;
    if (w) s << " " << unitOf(w->rotational) << " (" << w->name << " at t = " << w->timeOfMax << " s)";
    s << ", tolerance " << r.maxCoordinateError;
    if (!r.restartTimes.empty()) s << ", " << r.restartTimes.size() << " restart(s)";
    return s.str();
  }
  std::vector<std::string> parts;
  if (r.firstCoordinate >= 0) {
    const auto& c = r.coordinates[r.firstCoordinate];
    std::ostringstream p;
    p.precision(4);
    p << "coordinate " << c.name << " (" << c.path << ") diverged first, at t = " << r.firstTime << " s: |q error| "
      << r.firstError << " " << unitOf(c.rotational) << " > max_coordinate_error " << r.maxCoordinateError
      << " (max " << c.maxError << " at t = " << c.timeOfMax << " s)";
    parts.push_back(p.str());
  }
  if (!r.integratorFailure.empty()) {
    std::ostringstream p;
    p.precision(4);
    p << "the replay stopped at t = " << r.integratorFailureTime << " s: " << r.integratorFailure;
    if (r.firstCoordinate < 0 && w) p << " (max |q error| before it " << w->maxError << " " << unitOf(w->rotational) << ", " << w->name << ")";
    parts.push_back(p.str());
  }
  for (const auto& p : r.problems) parts.push_back(p);
  std::string line = "failed: ";
  for (size_t i = 0; i < parts.size(); ++i) line += (i ? "; " : "") + parts[i];
  // One line: messages from CVODES may carry newlines.
  std::replace(line.begin(), line.end(), '\n', ' ');
  return line;
}

std::string verificationJson(const VerificationReport& r) {
  using json = nlohmann::ordered_json;
  auto number = [](double v) -> json { return std::isfinite(v) ? json(v) : json(nullptr); };
  json j;
  j["passed"] = r.passed;
  j["summary"] = verificationSummaryLine(r);
  j["source"] = r.source;
  j["integrator"] = r.integrator;
  j["relative_tolerance"] = r.relativeTolerance;
  j["absolute_tolerance"] = r.absoluteTolerance;
  j["max_coordinate_error"] = r.maxCoordinateError;
  j["output_step"] = r.outputStep;
  j["restart_times"] = r.restartTimes;
  j["initial_time"] = r.initialTime;
  j["final_time"] = r.finalTime;
  j["max_error"] = number(r.maxError);
  j["backward_error"] = {
      {"max", number(r.maxBackwardError)},
      {"share_of_weight", number(r.maxBackwardError / r.backwardErrorScale)},
      {"scale", r.backwardErrorScale},
      {"max_share", r.maxBackwardErrorShare},
      {"time", number(r.timeOfMaxBackwardError)},
      {"coordinate", r.backwardErrorCoordinate >= 0 ? json(r.coordinates[r.backwardErrorCoordinate].path) : json(nullptr)}};
  if (r.kinematicDefectCoordinate >= 0)
    j["kinematic_defect"] = {{"share_of_span", number(r.maxKinematicDefectShare)},
                             {"max_share", r.maxKinematicDefectAllowed},
                             {"time", number(r.timeOfMaxKinematicDefect)},
                             {"coordinate", r.coordinates[r.kinematicDefectCoordinate].path}};
  if (r.firstCoordinate >= 0)
    j["first_exceedance"] = {{"coordinate", r.coordinates[r.firstCoordinate].path},
                             {"time", r.firstTime},
                             {"error", number(r.firstError)}};
  else
    j["first_exceedance"] = nullptr;
  j["integrator_failure"] = r.integratorFailure.empty() ? json(nullptr)
                                                        : json{{"time", number(r.integratorFailureTime)},
                                                               {"message", r.integratorFailure}};
  j["problems"] = r.problems;
  json coordinates = json::object();
  for (const auto& c : r.coordinates) {
    json e;
    e["unit"] = unitOf(c.rotational);
    e["actuated"] = c.actuated;
    e["max_error"] = number(c.maxError);
    e["rms_error"] = number(c.rmsError);
    e["time_of_max"] = c.timeOfMax;
    e["first_exceedance_time"] = number(c.firstExceedance);
    if (!c.actuated) {
      e["max_residual"] = number(c.maxResidual);
      e["rms_residual"] = number(c.rmsResidual);
      e["time_of_max_residual"] = number(c.timeOfMaxResidual);
    }
    coordinates[c.path] = e;
  }
  j["coordinates"] = coordinates;
  json segments = json::array();
  for (const auto& s : r.segments)
    segments.push_back({{"start", s.start}, {"end", s.end}, {"max_error", number(s.maxError)}, {"passed", s.passed}});
  j["segments"] = segments;
  j["statistics"] = {{"steps", r.statistics.steps},
                     {"rhs_evaluations", r.statistics.rhsEvaluations},
                     {"jacobian_evaluations", r.statistics.jacobianEvaluations},
                     {"error_test_failures", r.statistics.errorTestFailures},
                     {"nonlinear_convergence_failures", r.statistics.nonlinearConvergenceFailures},
                     {"seconds", r.statistics.seconds}};
  return j.dump(2);
}

Trajectory verificationTrajectory(const VerificationReport& r) {
  std::vector<std::string> labels;
  for (const auto& c : r.coordinates) {
    labels.push_back(c.path + "/value");
    labels.push_back(c.path + "/replayed_value");
  }
  Trajectory out(labels);
  out.name = "verification";
  const int n = static_cast<int>(r.coordinates.size());
  Eigen::VectorXd row(2 * n);
  for (size_t k = 0; k < r.times.size(); ++k) {
    for (int i = 0; i < n; ++i) {
      row[2 * i] = r.solutionQ(k, i);
      row[2 * i + 1] = r.replayedQ(k, i);
    }
    out.appendRow(r.times[k], row);
  }
  return out;
}

}  // namespace spacetime
