#include "Core/Verification/ForwardDynamicsVerifier.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>

#include "Core/Common/Error.h"
#include "Core/Common/Interruption.h"
#include "Core/Common/Text.h"
#include "Core/Verification/CvodesIntegrator.h"
#include "Core/Verification/DeviationAccumulator.h"
#include "Core/Verification/ExplainedDrift.h"
#include "Core/Verification/PhysicalSoundness.h"
#include "Core/Verification/ReplayGrid.h"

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
  // The checks that 0 turns off.
  auto offOrPositive = [](const Property<double>& p, const std::string& what) {
    if (!(p.get() >= 0) || !std::isfinite(p.get()))
      throw p.error("expected 0 (not checked) or a positive " + what + ", got " + formatDouble(p.get()));
  };
  offOrPositive(max_backward_error, "share of the weight");
  offOrPositive(max_kinematic_defect, "share of the span");
  offOrPositive(max_penetration, "depth in m");
  if (!(max_amplification >= 0) || !std::isfinite(max_amplification))
    throw max_amplification.error("expected 0 (no automatic restarts) or a positive finite number, got " +
                                  formatDouble(max_amplification));
  for (double t : restart_times.get())
    if (!std::isfinite(t)) throw restart_times.error("expected finite times, got " + formatDouble(t));
  for (size_t i = 1; i < restart_times.get().size(); ++i)
    if (!(restart_times.get()[i] > restart_times.get()[i - 1]))
      throw restart_times.error("expected increasing times, got " + formatDouble(restart_times.get()[i]) + " after " +
                                formatDouble(restart_times.get()[i - 1]));
}

namespace {

/// The replay's right-hand side, y = (q, q'), y' = (q', q''): the model's forward dynamics under
/// the solution's actuated tau and contact forces; and the first failure inside it. The
/// integrator never steps past `stepEnd`, the next breakpoint: at it the forcing is the limit
/// from before (a phase's end), elsewhere from after (a phase's start).
struct ForwardDynamicsRhs {
  const Model& model;
  const SolutionMotion& motion;
  double stepEnd = std::numeric_limits<double>::infinity();
  std::unique_ptr<ModelData> data = model.createData();
  MotionSample sample;
  Eigen::VectorXd q, qd, tau, qdd;
  std::string failure;  // an exception inside the right-hand side
  int recoverableFailures = 0;

  int operator()(double t, const double* in, double* out) {
    const int n = model.numCoordinates();
    q.resize(n);
    qd.resize(n);
    tau.resize(n);
    try {
      for (int i = 0; i < n; ++i) {
        q[i] = in[i];
        qd[i] = in[n + i];
      }
      motion.evaluate(t, t >= stepEnd ? Side::Before : Side::After, sample);
      for (int i = 0; i < n; ++i) tau[i] = model.coordinates()[i].actuated ? sample.tau[i] : 0.0;
      model.forwardDynamics(*data, q, qd, tau, sample.markerForces, qdd);
    } catch (const std::exception& e) {
      // Recoverable: CVODES retries with smaller steps, so the replay stops close to where the
      // forward dynamics fails (it reports the repeated failure, and this message, from there).
      // After many, give up: a persistent failure would otherwise crawl towards its time.
      failure = e.what();
      return ++recoverableFailures > 40 ? -1 : 1;
    }
    for (int i = 0; i < n; ++i) {
      out[i] = qd[i];
      out[n + i] = qdd[i];
    }
    return 0;
  }
};

/// The solution's samples, checked against the model once each.
struct SolutionSamples {
  const SolutionMotion& motion;
  int n;
  MotionSample sample;

  const MotionSample& at(double t) {
    motion.evaluate(t, Side::After, sample);  // q and q', the same on both sides
    if (sample.q.size() != n || sample.qd.size() != n || sample.tau.size() != n)
      throw Error("ForwardDynamicsVerifier: the solution's motion does not have the model's " + std::to_string(n) +
                  " coordinates");
    return sample;
  }
  /// The replay's state (q, q') at t.
  Eigen::VectorXd stateAt(double t) {
    const MotionSample& s = at(t);
    Eigen::VectorXd y(2 * n);
    y << s.q, s.qd;
    return y;
  }
};

/// Integrates to `target` across the breakpoints from `nextBreak` on; false (with the failure in
/// the report) if the integrator fails or Ctrl-C asks it to stop (a long replay ends at its next
/// step, not at its end).
bool integrateTo(double target, const ReplayGrid& grid, size_t& nextBreak, double& tcur, CvodesIntegrator& cv,
                 ForwardDynamicsRhs& rhs, VerificationReport& report) {
  const double tf = grid.breakpoints.back();
  while (tcur < target) {
    if (interruptionRequested()) {
      report.integratorFailure = "interrupted (Ctrl-C)";
      report.integratorFailureTime = tcur;
      report.interrupted = true;
      return false;
    }
    const double eps = 1e-12 * std::max(1.0, std::abs(tcur));
    while (nextBreak < grid.breakpoints.size() && grid.breakpoints[nextBreak] <= tcur + eps) ++nextBreak;
    const double stop = nextBreak < grid.breakpoints.size() ? grid.breakpoints[nextBreak] : tf;
    const double tout = std::min(target, stop);
    double reached = tcur;
    rhs.stepEnd = stop;
    const int flag = cv.advance(tout, stop, reached);
    if (flag < 0) {
      report.integratorFailure = !rhs.failure.empty()         ? rhs.failure
                                 : !cv.lastMessage().empty() ? "CVODES " + cv.lastMessage()
                                                             : "CVODES failed with flag " + std::to_string(flag);
      report.integratorFailureTime = reached;
      return false;
    }
    tcur = tout;
  }
  tcur = target;
  return true;
}

/// A second replay from the solution's state with q nudged by `epsilon` along a fixed direction
/// (a difference of flows, the finite-difference form of the variational equations): how many
/// times the motion has amplified a small deviation since the last restart. An open-loop replay
/// of an unstable motion (a stance on prescribed forces, an inverted pendulum) diverges from any
/// error, however small, so its windows must end where that amplification becomes large.
struct InstabilityProbe {
  static constexpr double epsilon = 1e-5;
  ForwardDynamicsRhs rhs;
  Eigen::VectorXd direction;  // in q, largest entry 1; its entries differ, so it is in no symmetry
  CvodesIntegrator cv;
  size_t nextBreak = 0;
  double tcur = 0;
  bool failed = false;

  InstabilityProbe(const Model& model, const SolutionMotion& motion, const CvodesIntegrator::Settings& settings,
                   double t0, const Eigen::VectorXd& y0)
      : rhs{model, motion},
        direction(directionOf(model.numCoordinates())),
        cv(settings, std::ref(rhs), t0, nudged(y0)),
        tcur(t0) {}
  static Eigen::VectorXd directionOf(int n) {
    Eigen::VectorXd d(n);
    for (int i = 0; i < n; ++i) d[i] = (i % 2 == 0 ? 1.0 : -1.0) * (n + i) / (2.0 * n - 1);
    return d;
  }
  Eigen::VectorXd nudged(Eigen::VectorXd y) const {
    y.head(direction.size()) += epsilon * direction;
    return y;
  }
  void advance(double target, const ReplayGrid& grid) {
    VerificationReport ignored;  // a failure here only means the deviation grew without bound
    if (!failed) failed = !integrateTo(target, grid, nextBreak, tcur, cv, rhs, ignored);
  }
  /// max_i |q_probe,i - q_replay,i| / epsilon; infinite once the probe failed.
  double amplification(const double* replay) const {
    if (failed) return std::numeric_limits<double>::infinity();
    double largest = 0;
    for (int i = 0; i < direction.size(); ++i) largest = std::max(largest, std::abs(cv.state()[i] - replay[i]));
    return largest / epsilon;
  }
  void restart(double t, const Eigen::VectorXd& y) {
    cv.restart(t, nudged(y));
    tcur = t;
    failed = false;
  }
};

/// The drift a motion explains, amplified: a coordinate without drift of its own stays at zero
/// (an unbounded amplification times nothing explains nothing).
Eigen::VectorXd explainedDrift(const Eigen::VectorXd& drift, double amplification) {
  Eigen::VectorXd out(drift.size());
  for (int i = 0; i < drift.size(); ++i) out[i] = drift[i] > 0 ? amplification * drift[i] : 0.0;
  return out;
}

bool isAt(const std::vector<double>& times, size_t next, double t) {
  return next < times.size() && std::abs(times[next] - t) <= 1e-12 * std::max(1.0, std::abs(t));
}

}  // namespace

VerificationReport ForwardDynamicsVerifier::settingsReport(const SolutionMotion& motion) const {
  VerificationReport report;
  report.source = motion.source;
  report.integrator = integrator.get();
  report.relativeTolerance = relative_tolerance;
  report.absoluteTolerance = absolute_tolerance;
  report.maxCoordinateError = max_coordinate_error;
  report.outputStep = output_step;
  report.initialTime = motion.initialTime;
  report.finalTime = motion.finalTime;
  return report;
}

void ForwardDynamicsVerifier::checkBackwardError(const Model& model, const SolutionMotion& motion,
                                                 const BackwardErrorScales& scales,
                                                 VerificationReport& report) const {
  if (motion.interpolated) {
    // Between a file's samples the error would be the interpolation's: measure at the samples.
    report.maxBackwardError = 0;
    report.backwardErrorCoordinate = -1;
    auto data = model.createData();
    MotionSample sample;
    Eigen::VectorXd needed, lacking;
    for (double t : motion.breakpoints) {
      motion.evaluate(t, Side::Either, sample);
      model.inverseDynamics(*data, sample.q, sample.qd, sample.qdd, sample.markerForces, needed);
      recordBackwardError(model, needed, sample.tau, t, scales, report, lacking);
    }
  }
  report.maxBackwardErrorShare = max_backward_error;
  if (!(max_backward_error > 0) || report.backwardErrorCoordinate < 0) return;
  const double share = report.maxBackwardError / report.backwardErrorScale;
  if (share <= max_backward_error) return;
  const CoordinateDeviation& c = report.coordinates[report.backwardErrorCoordinate];
  report.problems.push_back("the motion lacks a generalized force of " + formatDouble(report.maxBackwardError) +
                            (c.rotational ? " N m" : " N") + " on " + c.name + " (" + c.path + ") at t = " +
                            formatDouble(report.timeOfMaxBackwardError) + " s: " + formatDouble(100 * share) +
                            "% of " + report.backwardErrorScaleName +
                            " > max_backward_error " + formatDouble(100 * max_backward_error.get()) + "%");
}

namespace {

/// How far a coordinate's values depart from what its speeds say over [from, to], signed.
struct KinematicDeparture {
  double departure = 0, from = 0, to = 0;
};

/// Per sample interval (or, for central differences, per sample), the departures. Central
/// differences span two intervals each, so each counts half.
std::vector<KinematicDeparture> kinematicDepartures(const std::vector<double>& t, const std::vector<MotionSample>& starts,
                                                    const std::vector<MotionSample>& ends, int i,
                                                    bool centralDifferences) {
  std::vector<KinematicDeparture> out;
  const size_t intervals = t.size() - 1;
  if (centralDifferences) {
    // q'_k (t_{k+1} - t_{k-1}) = q_{k+1} - q_{k-1} inside, one-sided at the two ends.
    out.push_back({ends[0].q[i] - starts[0].q[i] - (t[1] - t[0]) * starts[0].qd[i], t[0], t[1]});
    for (size_t k = 1; k < intervals; ++k)
      out.push_back({(ends[k].q[i] - starts[k - 1].q[i] - (t[k + 1] - t[k - 1]) * starts[k].qd[i]) / 2, t[k - 1],
                     t[k + 1]});
    const size_t last = intervals - 1;
    out.push_back({ends[last].q[i] - starts[last].q[i] - (t[last + 1] - t[last]) * ends[last].qd[i], t[last],
                   t[last + 1]});
    return out;
  }
  for (size_t k = 0; k < intervals; ++k) {
    const MotionSample &a = starts[k], &b = ends[k];
    const double h = t[k + 1] - t[k];
    // The corrected trapezoidal rule: exact when the speeds are cubic between the samples.
    const double integral = h / 2 * (a.qd[i] + b.qd[i]) + h * h / 12 * (a.qdd[i] - b.qdd[i]);
    out.push_back({b.q[i] - a.q[i] - integral, t[k], t[k + 1]});
  }
  return out;
}

/// The largest departure over any run of consecutive departures (of their sum, so a smooth edit
/// spread over many samples counts whole), with the run's times.
KinematicDeparture largestRun(const std::vector<KinematicDeparture>& departures) {
  // max over i < j of |S_j - S_i|, S the running sum: from its lowest to its highest point so
  // far (in either order).
  KinematicDeparture run{0, departures.front().from, departures.front().from};
  double sum = 0, low = 0, high = 0, lowAt = run.from, highAt = run.from;
  for (const KinematicDeparture& d : departures) {
    sum += d.departure;
    if (std::isnan(sum)) return {std::numeric_limits<double>::infinity(), d.from, d.to};
    if (sum - low > run.departure) run = {sum - low, lowAt, d.to};
    if (high - sum > run.departure) run = {high - sum, highAt, d.to};
    if (sum < low) low = sum, lowAt = d.to;
    if (sum > high) high = sum, highAt = d.to;
  }
  return run;
}

}  // namespace

void ForwardDynamicsVerifier::checkKinematicDefect(const Model& model, const SolutionMotion& motion,
                                                   VerificationReport& report) const {
  report.maxKinematicDefectAllowed = max_kinematic_defect;
  if (!motion.interpolated || !(max_kinematic_defect > 0) || motion.breakpoints.size() < 2) return;
  const std::vector<double>& t = motion.breakpoints;
  // Each interval's ends from inside it: at a phase boundary the accelerations jump.
  std::vector<MotionSample> starts(t.size() - 1), ends(t.size() - 1);
  for (size_t k = 0; k + 1 < t.size(); ++k) {
    motion.evaluate(t[k], Side::After, starts[k]);
    motion.evaluate(t[k + 1], Side::Before, ends[k]);
  }
  double runEnd = 0;
  for (int i = 0; i < model.numCoordinates(); ++i) {
    double low = starts[0].q[i], high = low;
    for (const MotionSample& s : ends) low = std::min(low, s.q[i]), high = std::max(high, s.q[i]);
    // A coordinate at rest (to round-off) has nothing to compare.
    if (!(high - low > 1e-9 * std::max({1.0, std::abs(low), std::abs(high)}))) continue;
    const KinematicDeparture run =
        largestRun(kinematicDepartures(t, starts, ends, i, motion.kinematics == "central_differences"));
    const double share = run.departure / (high - low);
    if (share > report.maxKinematicDefectShare) {
      report.maxKinematicDefectShare = share;
      report.timeOfMaxKinematicDefect = run.from;
      report.kinematicDefectCoordinate = i;
      runEnd = run.to;
    }
  }
  if (report.kinematicDefectCoordinate < 0 || report.maxKinematicDefectShare <= max_kinematic_defect) return;
  const CoordinateInfo& c = model.coordinates()[report.kinematicDefectCoordinate];
  report.problems.push_back("the values of " + c.name + " (" + c.path + ") depart from its speeds (" +
                            motion.kinematics + ") between t = " + formatDouble(report.timeOfMaxKinematicDefect) +
                            " s and " + formatDouble(runEnd) + " s by " +
                            formatDouble(100 * report.maxKinematicDefectShare) +
                            "% of its span of motion > max_kinematic_defect " +
                            formatDouble(100 * max_kinematic_defect.get()) + "%");
}

void ForwardDynamicsVerifier::checkContactConditions(const PhysicalSoundness& soundness,
                                                     VerificationReport& report) const {
  const size_t before = report.problems.size();
  if (max_penetration > 0 && soundness.maxPenetration > max_penetration)
    report.problems.push_back("marker " + soundness.penetratingMarker + " is " +
                              formatDouble(soundness.maxPenetration) + " m below the ground at t = " +
                              formatDouble(soundness.timeOfMaxPenetration) + " s > max_penetration " +
                              formatDouble(max_penetration) + " m");
  if (soundness.hasContact && soundness.minNormalForce < -1e-6 * soundness.residualScale)
    report.problems.push_back("a contact force pulls on the ground at t = " +
                              formatDouble(soundness.timeOfMinNormalForce) + " s: normal force " +
                              formatDouble(soundness.minNormalForce) + " N");
  if (soundness.hasContact && soundness.maxFrictionConeExcess > 1e-3)
    report.problems.push_back("the contact force at " + soundness.frictionMarker + " leaves its friction cone at t = " +
                              formatDouble(soundness.timeOfMaxFrictionConeExcess) + " s: |F_t| / F_n exceeds mu by " +
                              formatDouble(soundness.maxFrictionConeExcess));
  if (report.problems.size() > before) report.passed = false;
}

VerificationReport ForwardDynamicsVerifier::verify(const Model& model, const SolutionMotion& motion,
                                                   const std::vector<double>& discontinuities) const {
  validate();
  const int n = model.numCoordinates();
  const double t0 = motion.initialTime, tf = motion.finalTime;
  if (!(tf > t0)) throw Error("ForwardDynamicsVerifier: the solution's final time must exceed its initial time");
  if (!motion.evaluate) throw Error("ForwardDynamicsVerifier: the solution has no motion to evaluate");
  VerificationReport report = settingsReport(motion);
  const double steps = (tf - t0) / output_step;
  if (steps > 2e6)
    throw output_step.error("the output step " + formatDouble(output_step) + " s makes " + formatDouble(std::ceil(steps)) +
                            " grid points over the solution's " + formatDouble(tf - t0) + " s; expected at most 2e6");
  const ReplayGrid grid = makeReplayGrid(t0, tf, output_step, restart_times.get(), discontinuities,
                                         restart_at_phase_boundaries, motion.breakpoints);

  SolutionSamples solution{motion, n, {}};
  ForwardDynamicsRhs rhs{model, motion};
  CvodesIntegrator::Settings settings;
  settings.adams = integrator.get() == "adams";
  settings.relativeTolerance = relative_tolerance;
  settings.absoluteTolerance = absolute_tolerance;
  settings.maxNumSteps = 20000;
  // At most one output step per integrator step. The forcing (the solution's tau and contact
  // forces) is only piecewise smooth, and an adaptive step that happens to sample it where it
  // repeats itself sees nothing in between (a sliding mass's replay once lost millimetres so,
  // or not, depending on rounding in the solution).
  settings.maxStep = output_step;
  CvodesIntegrator cv(settings, std::ref(rhs), t0, solution.stateAt(t0));
  // The probe always measures the motion's amplification (it scales the drift the motion
  // explains); it places restarts only when max_amplification is positive.
  InstabilityProbe probe(model, motion, settings, t0, solution.stateAt(t0));
  ExplainedDrift drift(model, motion, relative_tolerance, absolute_tolerance);
  const BackwardErrorScales scales = backwardErrorScales(model, motion, grid.outputTimes);
  DeviationAccumulator deviations(model, max_coordinate_error, grid.outputTimes, scales, report);

  const auto start = std::chrono::steady_clock::now();
  deviations.record(0, cv.state(), solution.at(t0), Eigen::VectorXd::Zero(n), 1);
  size_t nextRestart = 0, nextBreak = 0;
  double tcur = t0;
  const int last = static_cast<int>(grid.outputTimes.size()) - 1;
  for (int k = 1; k <= last; ++k) {
    const double target = grid.outputTimes[k];
    if (!integrateTo(target, grid, nextBreak, tcur, cv, rhs, report)) break;
    probe.advance(target, grid);
    drift.advanceTo(target);
    const double amplification = std::max(1.0, probe.amplification(cv.state()));
    // The probe measures one direction of deviation; a window may amplify any up to
    // max_amplification before it ends, so the drift explained allows that much.
    const double allowed = std::max(amplification, max_amplification.get());
    deviations.record(k, cv.state(), solution.at(target), explainedDrift(drift.total(), allowed), amplification);
    const bool asked = isAt(grid.restarts, nextRestart, target);
    nextRestart += asked;
    // The next window starts here when one was asked for, or when a small deviation has grown
    // too much since the last restart (never at the end: no window follows).
    if (asked || (k < last && max_amplification > 0 && amplification > max_amplification)) {
      report.restartTimes.push_back(target);
      deviations.restartAt(k);
      cv.addStatisticsTo(report.statistics);
      cv.restart(target, solution.stateAt(target));
      probe.restart(target, solution.stateAt(target));
      drift.restartAt(target);
    }
  }
  cv.addStatisticsTo(report.statistics);
  report.statistics.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  deviations.finish(!report.integratorFailure.empty());
  checkBackwardError(model, motion, scales, report);
  checkKinematicDefect(model, motion, report);
  report.passed = report.integratorFailure.empty() && report.firstCoordinate < 0 && report.problems.empty();
  return report;
}

}  // namespace spacetime
