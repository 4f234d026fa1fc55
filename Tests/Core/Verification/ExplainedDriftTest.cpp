// Specification of ExplainedDrift (Core/Verification): the drift of a replay that a motion's own
// departures from physics account for, on the block (a 1 kg slider: q'' = tau) moved by
// x = 3 t^2 - 2 t^3 over 1 s.
#include <gtest/gtest.h>

#include <cmath>

#include "Core/Model/Model.h"
#include "Core/Verification/ExplainedDrift.h"
#include "Core/Verification/SolutionMotion.h"
#include "Tests/Core/Model/ModelTestSupport.h"

namespace spacetime {
namespace {

using test::shippedModel;

/// The block move with tau = forceScale x''; its speed column scaled by speedScale (1: the
/// derivative of its values) and its breakpoints at `breaks`.
SolutionMotion blockMove(double forceScale, double speedScale, std::vector<double> breaks = {}) {
  SolutionMotion m;
  m.initialTime = 0;
  m.finalTime = 1;
  m.breakpoints = std::move(breaks);
  m.evaluate = [=](double t, Side, MotionSample& out) {
    out.q = Eigen::VectorXd::Constant(1, 3 * t * t - 2 * t * t * t);
    out.qd = Eigen::VectorXd::Constant(1, speedScale * (6 * t - 6 * t * t));
    out.qdd = Eigen::VectorXd::Constant(1, 6 - 12 * t);
    out.tau = forceScale * out.qdd;
    out.markerForces.clear();
  };
  return m;
}

/// The drift at t = 1 on a 1 ms grid, with the integrator's share left out (tolerances 0).
ExplainedDrift driftOver(const Model& model, const SolutionMotion& m, double until = 1) {
  ExplainedDrift drift(model, m, 0, 0);
  for (int k = 1; k <= std::lround(until * 1000); ++k) drift.advanceTo(k * 1e-3);
  return drift;
}

TEST(ExplainedDrift, AConsistentMotionWithItsExactForceExplainsNoDrift) {
  const auto model = Model::load(shippedModel("block.osim"));
  const SolutionMotion m = blockMove(1.0, 1.0, {0.3, 0.7});
  const ExplainedDrift drift = driftOver(*model, m);
  EXPECT_LT(drift.fromForces()[0], 1e-12);
  EXPECT_LT(drift.fromKinematics()[0], 1e-9);
}

TEST(ExplainedDrift, AForceInExcessExplainsItsDoubleIntegralAsOnAFreeBody) {
  // 5 % too much force: 0.05 |x''| integrated twice, int_0^1 (1 - s) 0.05 |6 - 12 s| ds = 0.075 m
  // (the replay's own drift, 0.05 x(1) = 0.05 m, is no more).
  const auto model = Model::load(shippedModel("block.osim"));
  const ExplainedDrift drift = driftOver(*model, blockMove(1.05, 1.0));
  EXPECT_NEAR(drift.fromForces()[0], 0.075, 1e-6);
  EXPECT_LT(drift.fromKinematics()[0], 1e-9);
}

TEST(ExplainedDrift, SpeedsThatAreNotTheValuesDerivativeExplainTheirDifference) {
  // Speeds 10 % too large: q - q_0 - int q' = -0.1 x, |0.1 x(1)| = 0.1 m; and q' - int q''
  // = 0.1 x', whose integral is 0.1 m again.
  const auto model = Model::load(shippedModel("block.osim"));
  const ExplainedDrift drift = driftOver(*model, blockMove(1.0, 1.1));
  EXPECT_NEAR(drift.fromKinematics()[0], 0.2, 1e-6);
  EXPECT_LT(drift.fromForces()[0], 1e-12);
}

TEST(ExplainedDrift, ARestartStartsTheDriftAgainFromZero) {
  const auto model = Model::load(shippedModel("block.osim"));
  const SolutionMotion m = blockMove(1.05, 1.0);
  ExplainedDrift drift(*model, m, 0, 0);
  for (int k = 1; k <= 500; ++k) drift.advanceTo(k * 1e-3);
  drift.restartAt(0.5);
  EXPECT_EQ(drift.total()[0], 0.0);
  for (int k = 501; k <= 1000; ++k) drift.advanceTo(k * 1e-3);
  // int_0.5^1 (1 - s) 0.05 (12 s - 6) ds = 0.05 * 0.25.
  EXPECT_NEAR(drift.fromForces()[0], 0.0125, 1e-6);
}

TEST(ExplainedDrift, TheIntegratorsToleranceAddsUpOverTheOutputSteps) {
  const auto model = Model::load(shippedModel("block.osim"));
  const SolutionMotion m = blockMove(1.0, 1.0);
  ExplainedDrift drift(*model, m, 1e-8, 1e-10);
  for (int k = 1; k <= 1000; ++k) drift.advanceTo(k * 1e-3);
  // sum_k 1e-8 |x(t_k)| + 1e-10 over 1000 steps: 1e-8 * 500 + 1e-7 (the mean of x is 1/2).
  EXPECT_NEAR(drift.fromIntegrator()[0], 5.1e-6, 1e-8);
}

}  // namespace
}  // namespace spacetime
