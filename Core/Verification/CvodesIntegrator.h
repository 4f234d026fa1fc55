#pragma once
/// @file An ODE integrator over SUNDIALS CVODES that owns every CVODES object of one integration.
#include <functional>
#include <memory>
#include <string>

#include <Eigen/Dense>

namespace spacetime {

/// CVODES's counters, summed over the integrations of a replay.
struct IntegratorStatistics {
  long steps = 0;
  long rhsEvaluations = 0;       ///< including those of the difference-quotient Jacobian
  long jacobianEvaluations = 0;
  long errorTestFailures = 0;
  long nonlinearConvergenceFailures = 0;
  double seconds = 0;
};

/// Integrates y' = f(t, y) with SUNDIALS CVODES (Hindmarsh et al. 2005, "SUNDIALS: Suite of
/// nonlinear and differential/algebraic equation solvers", ACM TOMS 31(3)): BDF or Adams,
/// Newton iteration with a dense linear solver and CVODES's difference-quotient Jacobian.
///
/// Owns the SUNContext, the state N_Vector, the dense SUNMatrix and SUNLinearSolver and the
/// CVODES memory, and frees them in reverse order of creation (RAII), so an exception thrown
/// halfway through setting up or integrating leaks nothing. Not copyable.
class CvodesIntegrator {
 public:
  /// The right-hand side: writes f(t, y) into ydot (both of the state's size). Returns 0 on
  /// success, a positive value for a recoverable failure (CVODES retries with a smaller step),
  /// a negative one for an unrecoverable failure. It must not throw.
  using RightHandSide = std::function<int(double t, const double* y, double* ydot)>;

  struct Settings {
    bool adams = false;          ///< Adams-Moulton; else BDF
    double relativeTolerance = 1e-8;
    double absoluteTolerance = 1e-10;
    double maxStep = 0;          ///< the largest step (s); 0: no limit
    long maxNumSteps = 500;      ///< steps allowed per call of advance()
  };

  /// Sets CVODES up to integrate from (t0, y0). Throws Error naming the CVODES call that failed.
  CvodesIntegrator(const Settings& settings, RightHandSide rightHandSide, double t0, const Eigen::VectorXd& y0);
  ~CvodesIntegrator();
  CvodesIntegrator(const CvodesIntegrator&) = delete;
  CvodesIntegrator& operator=(const CvodesIntegrator&) = delete;

  /// Integrates towards `tout` without stepping past `stopTime` (a breakpoint of the forcing).
  /// Returns CVODES's flag (negative: the integration failed; state() then holds the state at
  /// `reached`). Throws Error if the stop time cannot be set.
  int advance(double tout, double stopTime, double& reached);
  /// Restarts the integration from (t, y), as at a new initial time. Throws Error on failure.
  void restart(double t, const Eigen::VectorXd& y);
  /// The current state (the last output of advance(), or the initial state).
  const double* state() const;
  /// CVODES's error message of the last advance() (function: message), empty if none.
  const std::string& lastMessage() const;
  /// Adds the counters since the start or the last restart (restart() resets CVODES's own).
  void addStatisticsTo(IntegratorStatistics& statistics) const;

 private:
  struct Handles;  // the SUNDIALS objects, so that this header needs no SUNDIALS header
  std::unique_ptr<Handles> handles_;
};

}  // namespace spacetime
