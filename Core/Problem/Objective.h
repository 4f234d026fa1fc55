#pragma once
/// @file The kind that says what a motion costs.
#include "Core/Component/Component.h"
#include "Core/Problem/PointState.h"
#include "Core/Problem/ProblemInfo.h"

namespace spacetime {

/// A term of the performance metric: J = weight * (integral over [t0, tf] of integrand dt
/// + endpoint(tf)).
///
/// To write one (see Examples/ExamplePlugin for a template): override typeName(), declare its
/// properties, implement integrand() (and, for speed, integrandGradient()), resolve names in
/// initialize(). Nothing else: the problem evaluates it at every evaluation point and chains its
/// derivatives to the decision variables.
class Objective : public ComponentOfKind<Objective> {
 public:
  static constexpr const char* kKind = "Objective";

  Property<double> weight{this, "weight", 1.0, "Multiplies this objective."};

  /// Resolves coordinate names against the model, checks properties. Throws InputError.
  virtual void initialize(const ProblemInfo& info) {}

  /// Whether it has an integral part (evaluated at every evaluation point).
  virtual bool hasIntegral() const { return true; }
  /// The integrand at one point (before `weight`).
  virtual double integrand(const PointState& point) const { return 0; }
  /// Its derivatives w.r.t. the point's inputs (1 row). The default takes central differences
  /// of integrand() at this one point.
  virtual void integrandGradient(const PointState& point, PointJacobian& gradient) const;
  /// Its second derivatives w.r.t. the point's inputs stacked as (q, qd, qdd, tau): 4n x 4n.
  /// The default takes central differences of integrandGradient().
  virtual void integrandHessian(const PointState& point, Eigen::MatrixXd& hessian) const;
  /// Whether the integrand depends on tau (if not, no inverse dynamics is needed for it).
  virtual bool integrandUsesTau() const { return true; }

  /// Whether it has a part over each pair of adjacent evaluation points a, b (in time order),
  /// sum_k pairCost(a_k, b_k, dt_k) with dt_k = t_b - t_a: a difference quotient, e.g. the
  /// integral of the squared force rate ~ sum |tau_b - tau_a|^2 / dt.
  virtual bool hasPairs() const { return false; }
  /// Which inputs of the two points its pair terms depend on (structural: the problem leaves the
  /// others out of the pair's Hessian pattern, e.g. a jerk term meets only accelerations).
  /// Default: all of them.
  struct PairInputs {
    bool q = true, qd = true, qdd = true, tau = true;
  };
  virtual PairInputs pairInputs() const { return {}; }
  virtual double pairCost(const PointState& a, const PointState& b, double dt) const { return 0; }
  /// Its derivatives w.r.t. both points' inputs (1 row each) and dt. Default: central differences.
  virtual void pairGradient(const PointState& a, const PointState& b, double dt, PointJacobian& gradientA,
                            PointJacobian& gradientB, double& gradientDt) const;
  /// Its second derivatives w.r.t. the stacked inputs (q, qd, qdd, tau of a, then of b), 8n x 8n,
  /// at fixed dt. Default: central differences of pairGradient().
  virtual void pairHessian(const PointState& a, const PointState& b, double dt, Eigen::MatrixXd& hessian) const;

  /// Endpoint part as a function of the final time (e.g. FinalTime: tf), and its derivative.
  virtual double endpoint(double initialTime, double finalTime) const { return 0; }
  virtual double endpointDerivative(double initialTime, double finalTime) const { return 0; }
};

}  // namespace spacetime
