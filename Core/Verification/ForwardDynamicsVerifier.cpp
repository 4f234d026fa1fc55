#include "Core/Verification/ForwardDynamicsVerifier.h"

#include <cvodes/cvodes.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "Core/Common/Error.h"
#include "Core/Common/Text.h"

namespace spacetime {

void ForwardDynamicsVerifier::validate() const {
  if (integrator.get() != "bdf" && integrator.get() != "adams")
    throw integrator.error("'" + integrator.get() + "' is not available; expected bdf or adams" +
                           didYouMean(integrator.get(), {"bdf", "adams"}));
  auto positive = [](const Property<double>& p) {
    if (!(p.get() > 0) || !std::isfinite(p.get()))
      throw p.error("expected a positive finite number, got " + formatDouble(p.get()));
  };
  positive(relative_tolerance);
  positive(absolute_tolerance);
  positive(max_coordinate_error);
  positive(output_step);
  for (double t : restart_times.get())
    if (!std::isfinite(t)) throw restart_times.error("expected finite times, got " + formatDouble(t));
  for (size_t i = 1; i < restart_times.get().size(); ++i)
    if (!(restart_times.get()[i] > restart_times.get()[i - 1]))
      throw restart_times.error("expected increasing times, got " + formatDouble(restart_times.get()[i]) + " after " +
                                formatDouble(restart_times.get()[i - 1]));
}

namespace {

/// Owns the CVODES objects of one replay.
struct Cvodes {
  SUNContext context = nullptr;
  N_Vector y = nullptr;
  SUNMatrix matrix = nullptr;
  SUNLinearSolver linearSolver = nullptr;
  void* memory = nullptr;
  ~Cvodes() {
    if (memory) CVodeFree(&memory);
    if (linearSolver) SUNLinSolFree(linearSolver);
    if (matrix) SUNMatDestroy(matrix);
    if (y) N_VDestroy(y);
    if (context) SUNContext_Free(&context);
  }
};

/// What the right-hand side needs, and the first failure inside it.
struct ReplayContext {
  const Model* model = nullptr;
  const SolutionMotion* motion = nullptr;
  std::unique_ptr<ModelData> data;
  std::vector<char> actuated;
  MotionSample sample;
  Eigen::VectorXd q, qd, tau, qdd;
  std::string failure;       // an exception inside the right-hand side
  int recoverableFailures = 0;
  std::string cvodesMessage; // CVODES's last error message
};

int rightHandSide(realtype t, N_Vector y, N_Vector ydot, void* userData) {
  auto& c = *static_cast<ReplayContext*>(userData);
  const int n = c.model->numCoordinates();
  const realtype* in = N_VGetArrayPointer(y);
  realtype* out = N_VGetArrayPointer(ydot);
  try {
    for (int i = 0; i < n; ++i) {
      c.q[i] = in[i];
      c.qd[i] = in[n + i];
    }
    c.motion->evaluate(t, c.sample);
    for (int i = 0; i < n; ++i) c.tau[i] = c.actuated[i] ? c.sample.tau[i] : 0.0;
    c.model->forwardDynamics(*c.data, c.q, c.qd, c.tau, c.sample.markerForces, c.qdd);
  } catch (const std::exception& e) {
    // Recoverable: CVODES retries with smaller steps, so the replay stops close to where the
    // forward dynamics fails (it reports the repeated failure, and this message, from there).
    // After many, give up: a persistent failure would otherwise crawl towards its time.
    c.failure = e.what();
    return ++c.recoverableFailures > 40 ? -1 : 1;
  }
  for (int i = 0; i < n; ++i) {
    out[i] = c.qd[i];
    out[n + i] = c.qdd[i];
  }
  return 0;
}

void errorHandler(int, const char*, const char* function, char* message, void* userData) {
  static_cast<ReplayContext*>(userData)->cvodesMessage = std::string(function) + ": " + message;
}

void check(int flag, const char* call) {
  if (flag < 0) throw Error(std::string("ForwardDynamicsVerifier: CVODES ") + call + " failed (flag " + std::to_string(flag) + ")");
}

/// Sorted, without near duplicates, inside (lo, hi).
std::vector<double> cleanTimes(std::vector<double> times, double lo, double hi) {
  const double eps = 1e-12 * std::max({1.0, std::abs(lo), std::abs(hi)});
  std::sort(times.begin(), times.end());
  std::vector<double> out;
  for (double t : times) {
    if (!(t > lo + eps && t < hi - eps)) continue;
    if (!out.empty() && t - out.back() <= eps) continue;
    out.push_back(t);
  }
  return out;
}

const char* unitOf(bool rotational) { return rotational ? "rad" : "m"; }

}  // namespace

VerificationReport ForwardDynamicsVerifier::verify(const Model& model, const SolutionMotion& motion,
                                                   const std::vector<double>& phaseBoundaries) const {
  validate();
  const int n = model.numCoordinates();
  const double t0 = motion.initialTime, tf = motion.finalTime;
  if (!(tf > t0)) throw Error("ForwardDynamicsVerifier: the solution's final time must exceed its initial time");
  if (!motion.evaluate) throw Error("ForwardDynamicsVerifier: the solution has no motion to evaluate");

  VerificationReport report;
  report.source = motion.source;
  report.integrator = integrator.get();
  report.relativeTolerance = relative_tolerance;
  report.absoluteTolerance = absolute_tolerance;
  report.maxCoordinateError = max_coordinate_error;
  report.outputStep = output_step;
  report.initialTime = t0;
  report.finalTime = tf;
  std::vector<double> restarts = restart_times.get();
  if (restart_at_phase_boundaries) restarts.insert(restarts.end(), phaseBoundaries.begin(), phaseBoundaries.end());
  restarts = cleanTimes(restarts, t0, tf);
  report.restartTimes = restarts;

  // The fine grid, with every restart time on it.
  const double steps = (tf - t0) / output_step;
  if (steps > 2e6)
    throw output_step.error("the output step " + formatDouble(output_step) + " s makes " + formatDouble(std::ceil(steps)) +
                            " grid points over the solution's " + formatDouble(tf - t0) + " s; expected at most 2e6");
  std::vector<double> grid;
  for (long k = 0; t0 + k * output_step < tf - 1e-9 * output_step; ++k) grid.push_back(t0 + k * output_step);
  grid.push_back(tf);
  grid.insert(grid.end(), restarts.begin(), restarts.end());
  {
    std::vector<double> inner = cleanTimes(grid, t0, tf);
    grid.clear();
    grid.push_back(t0);
    grid.insert(grid.end(), inner.begin(), inner.end());
    grid.push_back(tf);
  }
  std::vector<double> breakpoints = motion.breakpoints;
  breakpoints.insert(breakpoints.end(), restarts.begin(), restarts.end());
  breakpoints.insert(breakpoints.end(), phaseBoundaries.begin(), phaseBoundaries.end());
  breakpoints = cleanTimes(breakpoints, t0, tf);
  breakpoints.push_back(tf);

  ReplayContext context;
  context.model = &model;
  context.motion = &motion;
  context.data = model.createData();
  for (const auto& c : model.coordinates()) context.actuated.push_back(c.actuated ? 1 : 0);
  context.q.resize(n);
  context.qd.resize(n);
  context.tau.resize(n);

  bool anyUnactuated = false;
  for (const auto& info : model.coordinates()) {
    CoordinateDeviation d;
    d.name = info.name;
    d.path = info.path;
    d.rotational = info.rotational;
    d.actuated = info.actuated;
    if (!info.actuated) {
      d.maxResidual = 0;
      d.rmsResidual = 0;
      anyUnactuated = true;
    }
    report.coordinates.push_back(d);
  }

  MotionSample solution;
  auto solutionAt = [&](double t) {
    motion.evaluate(t, solution);
    if (solution.q.size() != n || solution.qd.size() != n || solution.tau.size() != n)
      throw Error("ForwardDynamicsVerifier: the solution's motion does not have the model's " + std::to_string(n) +
                  " coordinates");
  };

  Cvodes cv;
  check(SUNContext_Create(nullptr, &cv.context), "SUNContext_Create");
  cv.y = N_VNew_Serial(2 * n, cv.context);
  if (!cv.y) throw Error("ForwardDynamicsVerifier: CVODES N_VNew_Serial failed");
  auto setState = [&](double t) {
    solutionAt(t);
    realtype* y = N_VGetArrayPointer(cv.y);
    for (int i = 0; i < n; ++i) {
      y[i] = solution.q[i];
      y[n + i] = solution.qd[i];
    }
  };
  setState(t0);
  cv.memory = CVodeCreate(integrator.get() == "adams" ? CV_ADAMS : CV_BDF, cv.context);
  if (!cv.memory) throw Error("ForwardDynamicsVerifier: CVodeCreate failed");
  check(CVodeSetErrHandlerFn(cv.memory, errorHandler, &context), "CVodeSetErrHandlerFn");
  check(CVodeInit(cv.memory, rightHandSide, t0, cv.y), "CVodeInit");
  check(CVodeSetUserData(cv.memory, &context), "CVodeSetUserData");
  check(CVodeSStolerances(cv.memory, relative_tolerance, absolute_tolerance), "CVodeSStolerances");
  cv.matrix = SUNDenseMatrix(2 * n, 2 * n, cv.context);
  cv.linearSolver = cv.matrix ? SUNLinSol_Dense(cv.y, cv.matrix, cv.context) : nullptr;
  if (!cv.linearSolver) throw Error("ForwardDynamicsVerifier: CVODES's dense linear solver could not be created");
  check(CVodeSetLinearSolver(cv.memory, cv.linearSolver, cv.matrix), "CVodeSetLinearSolver");
  check(CVodeSetMaxNumSteps(cv.memory, 20000), "CVodeSetMaxNumSteps");
  // At most one output step per integrator step. The forcing (the solution's tau and contact
  // forces) is only piecewise smooth, and an adaptive step that happens to sample it where it
  // repeats itself sees nothing in between: the sliding mass's replay once stepped from a node
  // to the next midpoint, where tau is 50 N at both ends but peaks at 56 N between them, and
  // lost 0.02 m/s (4.5 mm at the end), or not, depending on rounding in the solution.
  check(CVodeSetMaxStep(cv.memory, output_step), "CVodeSetMaxStep");

  auto addStatistics = [&] {
    long v = 0;
    if (CVodeGetNumSteps(cv.memory, &v) == CV_SUCCESS) report.statistics.steps += v;
    if (CVodeGetNumRhsEvals(cv.memory, &v) == CV_SUCCESS) report.statistics.rhsEvaluations += v;
    if (CVodeGetNumLinRhsEvals(cv.memory, &v) == CV_SUCCESS) report.statistics.rhsEvaluations += v;
    if (CVodeGetNumJacEvals(cv.memory, &v) == CV_SUCCESS) report.statistics.jacobianEvaluations += v;
    if (CVodeGetNumErrTestFails(cv.memory, &v) == CV_SUCCESS) report.statistics.errorTestFailures += v;
    if (CVodeGetNumNonlinSolvConvFails(cv.memory, &v) == CV_SUCCESS) report.statistics.nonlinearConvergenceFailures += v;
  };

  // Accumulators.
  const int K = static_cast<int>(grid.size());
  report.solutionQ.setZero(K, n);
  report.replayedQ.setZero(K, n);
  std::vector<double> sumSquares(n, 0.0), residualSquares(n, 0.0);
  std::unique_ptr<ModelData> idData = model.createData();
  Eigen::VectorXd needed;
  VerificationSegment segment;
  segment.start = t0;
  size_t nextRestart = 0;
  size_t nextBreak = 0;
  double tcur = t0;
  int rows = 0;

  auto record = [&](int k, const realtype* y) {
    const double t = grid[k];
    solutionAt(t);
    for (int i = 0; i < n; ++i) {
      report.solutionQ(k, i) = solution.q[i];
      report.replayedQ(k, i) = y[i];
      const double e = std::abs(y[i] - solution.q[i]);
      CoordinateDeviation& d = report.coordinates[i];
      sumSquares[i] += e * e;
      if (e > d.maxError || std::isnan(e)) {
        d.maxError = std::isnan(e) ? std::numeric_limits<double>::infinity() : e;
        d.timeOfMax = t;
      }
      segment.maxError = std::max(segment.maxError, std::isnan(e) ? std::numeric_limits<double>::infinity() : e);
      if (!(e <= max_coordinate_error)) {
        segment.passed = false;
        if (std::isnan(d.firstExceedance)) d.firstExceedance = t;
        if (report.firstCoordinate < 0) {
          report.firstCoordinate = i;
          report.firstTime = t;
          report.firstError = e;
        }
      }
    }
    if (anyUnactuated) {
      model.inverseDynamics(*idData, solution.q, solution.qd, solution.qdd, solution.markerForces, needed);
      for (int i = 0; i < n; ++i) {
        if (report.coordinates[i].actuated) continue;
        const double r = std::abs(needed[i]);
        if (r > report.coordinates[i].maxResidual || std::isnan(report.coordinates[i].timeOfMaxResidual)) {
          report.coordinates[i].maxResidual = r;
          report.coordinates[i].timeOfMaxResidual = t;
        }
        residualSquares[i] += r * r;
      }
    }
    rows = k + 1;
  };

  const auto start = std::chrono::steady_clock::now();
  record(0, N_VGetArrayPointer(cv.y));
  for (int k = 1; k < K; ++k) {
    const double target = grid[k];
    bool failed = false;
    while (tcur < target) {
      const double eps = 1e-12 * std::max(1.0, std::abs(tcur));
      while (nextBreak < breakpoints.size() && breakpoints[nextBreak] <= tcur + eps) ++nextBreak;
      const double stop = nextBreak < breakpoints.size() ? breakpoints[nextBreak] : tf;
      check(CVodeSetStopTime(cv.memory, stop), "CVodeSetStopTime");
      const double tout = std::min(target, stop);
      realtype treturned = tcur;
      context.cvodesMessage.clear();
      const int flag = CVode(cv.memory, tout, cv.y, &treturned, CV_NORMAL);
      if (flag < 0) {
        report.integratorFailure = !context.failure.empty() ? context.failure
                                   : !context.cvodesMessage.empty()
                                       ? "CVODES " + context.cvodesMessage
                                       : "CVODES failed with flag " + std::to_string(flag);
        report.integratorFailureTime = treturned;
        failed = true;
        break;
      }
      tcur = tout;
    }
    if (failed) break;
    tcur = target;
    record(k, N_VGetArrayPointer(cv.y));
    if (nextRestart < restarts.size() && std::abs(restarts[nextRestart] - target) <= 1e-12 * std::max(1.0, std::abs(target))) {
      ++nextRestart;
      segment.end = target;
      report.segments.push_back(segment);
      segment = VerificationSegment();
      segment.start = target;
      addStatistics();
      setState(target);
      check(CVodeReInit(cv.memory, target, cv.y), "CVodeReInit");
    }
  }
  addStatistics();
  report.statistics.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  segment.end = grid[rows - 1];
  if (!report.integratorFailure.empty()) segment.passed = false;
  report.segments.push_back(segment);

  report.times.assign(grid.begin(), grid.begin() + rows);
  report.solutionQ.conservativeResize(rows, n);
  report.replayedQ.conservativeResize(rows, n);
  for (int i = 0; i < n; ++i) {
    CoordinateDeviation& d = report.coordinates[i];
    d.rmsError = std::sqrt(sumSquares[i] / rows);
    if (!d.actuated) d.rmsResidual = std::sqrt(residualSquares[i] / rows);
    report.maxError = std::max(report.maxError, d.maxError);
  }
  report.passed = report.integratorFailure.empty() && report.firstCoordinate < 0 && report.problems.empty();
  return report;
}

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
