#include "Core/Verification/VerificationReport.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

namespace spacetime {

namespace {
const char* unitOf(bool rotational) { return rotational ? "rad" : "m"; }

/// "backward error 0.086% of the weight M g (max 1%)".
std::string backwardErrorPhrase(const VerificationReport& r) {
  std::ostringstream s;
  s.precision(3);
  const double share = r.maxBackwardError / r.backwardErrorScale;
  s << "backward error " << 100 * share << "% of " << r.backwardErrorScaleName;
  if (r.maxBackwardErrorShare > 0)
    s << " (max " << 100 * r.maxBackwardErrorShare << "%)";
  else
    s << " (not checked)";
  return s.str();
}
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
    s << "passed: " << backwardErrorPhrase(r) << "; replay max |q error| " << r.maxError;
    if (w)
      s << " " << unitOf(w->rotational) << " (" << w->name << " at t = " << w->timeOfMax << " s), within "
        << r.maxCoordinateError << " and the " << w->explainedAtMax << " the motion explains";
    if (!r.restartTimes.empty()) s << ", " << r.restartTimes.size() << " restart(s)";
    if (r.maxAmplification > 1.1) s << ", deviations amplified up to " << r.maxAmplification << "x";
    return s.str();
  }
  // The verdict's own reasons first (the backward error and the contact conditions), then the
  // replay's.
  std::vector<std::string> parts(r.problems.begin(), r.problems.end());
  if (r.firstCoordinate >= 0) {
    const auto& c = r.coordinates[r.firstCoordinate];
    std::ostringstream p;
    p.precision(4);
    p << "the replay of " << c.name << " (" << c.path << ") departs first, at t = " << r.firstTime << " s: |q error| "
      << r.firstError << " " << unitOf(c.rotational) << " > max_coordinate_error " << r.maxCoordinateError
      << " + the " << r.firstExplained << " the motion explains (max " << c.maxError << " at t = " << c.timeOfMax
      << " s)";
    parts.push_back(p.str());
  }
  if (!r.integratorFailure.empty()) {
    std::ostringstream p;
    p.precision(4);
    p << "the replay stopped at t = " << r.integratorFailureTime << " s: " << r.integratorFailure;
    if (r.firstCoordinate < 0 && w) p << " (max |q error| before it " << w->maxError << " " << unitOf(w->rotational) << ", " << w->name << ")";
    parts.push_back(p.str());
  }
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
  j["max_amplification"] = number(r.maxAmplification);
  j["backward_error"] = {
      {"max", number(r.maxBackwardError)},
      {"share_of_weight", number(r.maxBackwardError / r.backwardErrorScale)},
      {"passed", !(r.maxBackwardErrorShare > 0) || r.maxBackwardError / r.backwardErrorScale <= r.maxBackwardErrorShare},
      {"scale", r.backwardErrorScale},
      {"scale_name", r.backwardErrorScaleName},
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
                             {"error", number(r.firstError)},
                             {"explained", number(r.firstExplained)}};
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
    e["explained_at_max"] = number(c.explainedAtMax);
    e["max_explained"] = number(c.maxExplained);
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
    segments.push_back({{"start", s.start}, {"end", s.end}, {"max_error", number(s.maxError)},
                        {"amplification", number(s.amplification)}, {"passed", s.passed}});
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
  labels.push_back("backward_error_share");
  Trajectory out(labels);
  out.name = "verification";
  const int n = static_cast<int>(r.coordinates.size());
  Eigen::VectorXd row(2 * n + 1);
  for (size_t k = 0; k < r.times.size(); ++k) {
    for (int i = 0; i < n; ++i) {
      row[2 * i] = r.solutionQ(k, i);
      row[2 * i + 1] = r.replayedQ(k, i);
    }
    row[2 * n] = k < r.backwardErrorShare.size() ? r.backwardErrorShare[k] : std::nan("");
    out.appendRow(r.times[k], row);
  }
  return out;
}

}  // namespace spacetime
