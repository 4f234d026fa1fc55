// Specification of Models/luxo.osim, the planar Luxo lamp of Witkin & Kass (1988) in the
// proportions the model file states: its coordinates and actuators, its mass, its marker
// geometry against the hand-computed link chain, and its dynamics (static holds by hand, forward
// dynamics inverting inverse dynamics). OpenSim's own values for it are in data/opensim_reference.txt
// (OpenSimReferenceTest.cpp).
#include <cmath>
#include <random>

#include <Eigen/Cholesky>
#include <gtest/gtest.h>

#include "Core/Model/Model.h"
#include "Tests/Core/Model/ModelTestSupport.h"

namespace spacetime {
namespace {

using test::kG;
using test::kTol;
using test::randomVector;

// The lamp as the model file documents it.
constexpr double kBaseMass = 1.0, kArmMass = 0.2, kHeadMass = 0.3;
constexpr double kTotalMass = kBaseMass + 2 * kArmMass + kHeadMass;  // 1.7 kg
constexpr double kBaseHalfLength = 0.10, kBaseHeight = 0.02;
constexpr double kArmLength = 0.30, kHeadLength = 0.15;
// Default pose: the crouch.
constexpr double kCrouchLower = 1.0, kCrouchUpper = 1.6, kCrouchHead = -2.6;

enum { kRz, kTx, kTy, kLower, kUpper, kHead };

Eigen::Vector2d dir(double angle) { return {std::cos(angle), std::sin(angle)}; }

/// Points of the lamp in ground, by hand: each link's angle in ground is base_rz plus the pin
/// angles up to it; the lower hinge is at (0, 0.02) on the base.
struct Chain {
  Eigen::Vector2d origin, heel, toe, baseCenter, lowerHinge, upperHinge, headHinge, lowerCenter,
      upperCenter, headCenter, headTip;
  explicit Chain(const Eigen::VectorXd& q) {
    const double a0 = q[kRz], a1 = a0 + q[kLower], a2 = a1 + q[kUpper], a3 = a2 + q[kHead];
    const Eigen::Vector2d up = dir(a0 + M_PI / 2);  // the base's +y
    origin = {q[kTx], q[kTy]};
    heel = origin - kBaseHalfLength * dir(a0);
    toe = origin + kBaseHalfLength * dir(a0);
    baseCenter = origin + kBaseHeight / 2 * up;
    lowerHinge = origin + kBaseHeight * up;
    lowerCenter = lowerHinge + kArmLength / 2 * dir(a1);
    upperHinge = lowerHinge + kArmLength * dir(a1);
    upperCenter = upperHinge + kArmLength / 2 * dir(a2);
    headHinge = upperHinge + kArmLength * dir(a2);
    headCenter = headHinge + kHeadLength / 2 * dir(a3);
    headTip = headHinge + kHeadLength * dir(a3);
  }
  Eigen::Vector2d massCenter() const {
    return (kBaseMass * baseCenter + kArmMass * (lowerCenter + upperCenter) + kHeadMass * headCenter) /
           kTotalMass;
  }
};

Eigen::Vector3d in3d(const Eigen::Vector2d& p) { return {p[0], p[1], 0}; }

class Luxo : public ::testing::Test {
 protected:
  void SetUp() override {
    model = Model::load(test::shippedModel("luxo.osim"));
    data = model->createData();
    crouch = Eigen::VectorXd::Zero(6);
    crouch[kLower] = kCrouchLower;
    crouch[kUpper] = kCrouchUpper;
    crouch[kHead] = kCrouchHead;
  }
  /// Inverse dynamics at rest (qd = qdd = 0) with the given marker forces.
  Eigen::VectorXd holdAtRest(const Eigen::VectorXd& q, const std::vector<MarkerForce>& forces = {}) {
    Eigen::VectorXd tau;
    model->inverseDynamics(*data, q, Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(6), forces, tau);
    return tau;
  }
  std::unique_ptr<Model> model;
  std::unique_ptr<ModelData> data;
  Eigen::VectorXd crouch;
  std::mt19937 rng{1988};
};

TEST_F(Luxo, HasSixCoordinatesInOrderWithOnlyTheHingesActuated) {
  EXPECT_EQ(model->name(), "luxo");
  ASSERT_EQ(model->numCoordinates(), 6);
  const auto& c = model->coordinates();
  const std::vector<std::string> names = {"base_rz", "base_tx", "base_ty", "q_lower", "q_upper", "q_head"};
  const std::vector<std::string> joints = {"base_joint", "base_joint", "base_joint",
                                           "lower_joint", "upper_joint", "head_joint"};
  const std::vector<std::string> actuators = {"", "", "", "tau_lower", "tau_upper", "tau_head"};
  for (int k = 0; k < 6; ++k) {
    SCOPED_TRACE(names[k]);
    EXPECT_EQ(c[k].name, names[k]);
    EXPECT_EQ(c[k].joint, joints[k]);
    EXPECT_EQ(c[k].path, "/jointset/" + joints[k] + "/" + names[k]);
    EXPECT_EQ(c[k].rotational, k != kTx && k != kTy);
    EXPECT_EQ(c[k].actuated, k >= kLower);
    EXPECT_EQ(c[k].actuator, actuators[k]);
    if (c[k].actuated) {
      EXPECT_DOUBLE_EQ(c[k].optimalForce, 1);
    }
  }
  EXPECT_EQ(model->gravity(), Eigen::Vector3d(0, -kG, 0));
  EXPECT_EQ(model->bodyNames(), (std::vector<std::string>{"base", "lower_arm", "upper_arm", "head"}));
}

TEST_F(Luxo, DefaultPoseIsTheCrouchStandingAtTheOriginWithinTheRanges) {
  const auto& c = model->coordinates();
  for (int k = 0; k < 6; ++k) {
    EXPECT_DOUBLE_EQ(c[k].defaultValue, crouch[k]) << c[k].name;
    EXPECT_LE(c[k].rangeMin, c[k].defaultValue) << c[k].name;
    EXPECT_GE(c[k].rangeMax, c[k].defaultValue) << c[k].name;
  }
  EXPECT_DOUBLE_EQ(c[kLower].rangeMin, 0.1);
  EXPECT_DOUBLE_EQ(c[kLower].rangeMax, 3.0);
  // Each fold one way only, short of a link swinging through the next (at pi).
  EXPECT_DOUBLE_EQ(c[kUpper].rangeMin, 0.0);
  EXPECT_DOUBLE_EQ(c[kUpper].rangeMax, 3.0);
  EXPECT_DOUBLE_EQ(c[kHead].rangeMin, -3.0);
  EXPECT_DOUBLE_EQ(c[kHead].rangeMax, 0.0);
  // The hinges' ranges are limits (clamped), the floating base's are not.
  for (int k = 0; k < 6; ++k) EXPECT_EQ(c[k].clamped, k == kLower || k == kUpper || k == kHead) << c[k].name;
  // The crouch is statically stable on the base: its mass centre is between heel and toe.
  const Chain chain(crouch);
  EXPECT_GT(chain.massCenter()[0], -kBaseHalfLength);
  EXPECT_LT(chain.massCenter()[0], kBaseHalfLength);
  // Lower arm leaning forward up, upper arm folded back over the base, head pointing forward.
  EXPECT_GT(chain.upperHinge[0], 0);
  EXPECT_LT(chain.headHinge[0], 0);
  EXPECT_GT(chain.headTip[0], chain.headHinge[0]);
  EXPECT_NEAR(chain.headTip[1], chain.headHinge[1], kTol);
}

TEST_F(Luxo, TotalMassIsCarriedByTheVerticalBaseCoordinate) {
  // Held at rest in the crouch by the base coordinates alone: base_ty carries the whole weight,
  // base_tx nothing, base_rz the weight's moment about the base origin.
  const Eigen::VectorXd tau = holdAtRest(crouch);
  EXPECT_NEAR(tau[kTy], kTotalMass * kG, kTol);
  EXPECT_NEAR(tau[kTy], 1.7 * 9.81, kTol);
  EXPECT_NEAR(tau[kTx], 0, kTol);
  EXPECT_NEAR(tau[kRz], kTotalMass * kG * Chain(crouch).massCenter()[0], kTol);
  // The translational block of the mass matrix is the total mass, at any pose.
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::MatrixXd M;
    model->massMatrix(*data, randomVector(rng, 6, 2.0), M);
    EXPECT_NEAR(M(kTx, kTx), kTotalMass, kTol);
    EXPECT_NEAR(M(kTy, kTy), kTotalMass, kTol);
    EXPECT_NEAR(M(kTx, kTy), 0, kTol);
  }
}

TEST_F(Luxo, HingeTorquesOfAStaticHoldAreTheWeightsTimesTheirLeverArms) {
  for (const Eigen::VectorXd& q : {crouch, randomVector(rng, 6, 2.0), randomVector(rng, 6, 2.0)}) {
    const Chain p(q);
    const Eigen::VectorXd tau = holdAtRest(q);
    // tau_k = dV/dq_k with V = sum m g y: the weight of everything beyond hinge k times its
    // horizontal distance from the hinge (positive when it lies in +x of the hinge).
    const double lower = kG * (kArmMass * (p.lowerCenter[0] - p.lowerHinge[0]) +
                               kArmMass * (p.upperCenter[0] - p.lowerHinge[0]) +
                               kHeadMass * (p.headCenter[0] - p.lowerHinge[0]));
    const double upper = kG * (kArmMass * (p.upperCenter[0] - p.upperHinge[0]) +
                               kHeadMass * (p.headCenter[0] - p.upperHinge[0]));
    const double head = kG * kHeadMass * (p.headCenter[0] - p.headHinge[0]);
    EXPECT_NEAR(tau[kLower], lower, kTol) << q.transpose();
    EXPECT_NEAR(tau[kUpper], upper, kTol) << q.transpose();
    EXPECT_NEAR(tau[kHead], head, kTol) << q.transpose();
    EXPECT_NEAR(tau[kTy], kTotalMass * kG, kTol);
    EXPECT_NEAR(tau[kRz], kTotalMass * kG * (p.massCenter()[0] - q[kTx]), kTol);
  }
}

TEST_F(Luxo, StandingInTheCrouchNeedsOnlyUpwardHeelAndToeForces) {
  // Vertical ground forces at heel and toe that carry the weight and its moment leave the
  // unactuated base coordinates with nothing to do: the lamp can stand with its hinges alone.
  const double x = Chain(crouch).massCenter()[0];
  const double w = kTotalMass * kG;
  const double heelForce = w * (kBaseHalfLength - x) / (2 * kBaseHalfLength);
  const double toeForce = w * (kBaseHalfLength + x) / (2 * kBaseHalfLength);
  EXPECT_GT(heelForce, 0);
  EXPECT_GT(toeForce, 0);
  const Eigen::VectorXd free = holdAtRest(crouch);
  const Eigen::VectorXd standing =
      holdAtRest(crouch, {{model->markerIndex("heel"), Eigen::Vector3d(0, heelForce, 0)},
                          {model->markerIndex("toe"), Eigen::Vector3d(0, toeForce, 0)}});
  EXPECT_LT(standing.head(3).cwiseAbs().maxCoeff(), 1e-9) << standing.transpose();
  EXPECT_LT((standing.tail(3) - free.tail(3)).cwiseAbs().maxCoeff(), 1e-12);  // hinges unchanged
}

TEST_F(Luxo, HeelAndToeAreTheEndsOfTheBaseBottomEdge) {
  ASSERT_EQ(model->markers().size(), 4u);
  const int heel = model->markerIndex("heel"), toe = model->markerIndex("toe");
  EXPECT_EQ(model->markers()[heel].body, "base");
  EXPECT_EQ(model->markers()[toe].body, "base");
  // Base at the origin, level: both on the ground, 0.2 m apart, whatever the arms do.
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd q = randomVector(rng, 6, 2.0);
    q.head(3).setZero();
    EXPECT_LT((model->markerPosition(*data, q, heel) - Eigen::Vector3d(-0.1, 0, 0)).norm(), kTol);
    EXPECT_LT((model->markerPosition(*data, q, toe) - Eigen::Vector3d(0.1, 0, 0)).norm(), kTol);
  }
  // Anywhere else: the base's pose moves them rigidly.
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd q = randomVector(rng, 6, 2.0);
    const Chain p(q);
    EXPECT_LT((model->markerPosition(*data, q, heel) - in3d(p.heel)).norm(), kTol);
    EXPECT_LT((model->markerPosition(*data, q, toe) - in3d(p.toe)).norm(), kTol);
  }
}

TEST_F(Luxo, HeadMarkersFollowTheHandComputedChain) {
  const int head = model->markerIndex("head"), center = model->markerIndex("head_center");
  EXPECT_EQ(model->markers()[head].body, "head");
  // The crouch, written out: (0.3 cos 1 + 0.3 cos 2.6 + 0.15, 0.02 + 0.3 sin 1 + 0.3 sin 2.6).
  const Eigen::Vector3d tip(0.3 * std::cos(1.0) + 0.3 * std::cos(2.6) + 0.15,
                            0.02 + 0.3 * std::sin(1.0) + 0.3 * std::sin(2.6), 0);
  EXPECT_LT((model->markerPosition(*data, crouch, head) - tip).norm(), kTol);
  EXPECT_NEAR(tip[0], 0.0550, 1e-4);
  EXPECT_NEAR(tip[1], 0.4271, 1e-4);
  EXPECT_LT((model->markerPosition(*data, crouch, center) - (tip - Eigen::Vector3d(0.075, 0, 0))).norm(), kTol);
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = randomVector(rng, 6, 2.5);
    const Chain p(q);
    EXPECT_LT((model->markerPosition(*data, q, head) - in3d(p.headTip)).norm(), kTol) << q.transpose();
    EXPECT_LT((model->markerPosition(*data, q, center) - in3d(p.headCenter)).norm(), kTol);
  }
}

TEST_F(Luxo, BodyFramesSitAtTheHinges) {
  const Chain p(crouch);
  Eigen::Vector3d origin;
  Eigen::Matrix3d R;
  const Eigen::Vector2d hinges[] = {p.origin, p.lowerHinge, p.upperHinge, p.headHinge};
  for (int body = 0; body < 4; ++body) {
    model->bodyPose(*data, crouch, body, origin, R);
    EXPECT_LT((origin - in3d(hinges[body])).norm(), kTol) << body;
  }
}

TEST_F(Luxo, MassMatrixIsSymmetricPositiveDefinite) {
  for (int trial = 0; trial < 10; ++trial) {
    Eigen::MatrixXd M;
    model->massMatrix(*data, randomVector(rng, 6, 2.5), M);
    ASSERT_EQ(M.rows(), 6);
    EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), kTol);
    EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(M).info(), Eigen::Success);
  }
}

TEST_F(Luxo, ForwardDynamicsInvertsInverseDynamics) {
  const int heel = model->markerIndex("heel"), toe = model->markerIndex("toe");
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = randomVector(rng, 6, 2.5);
    const Eigen::VectorXd qd = randomVector(rng, 6, 3);
    const Eigen::VectorXd qdd = randomVector(rng, 6, 10);
    const std::vector<MarkerForce> forces = {{heel, Eigen::Vector3d(randomVector(rng, 3, 20))},
                                             {toe, Eigen::Vector3d(randomVector(rng, 3, 20))}};
    Eigen::VectorXd tau, qddBack;
    model->inverseDynamics(*data, q, qd, qdd, forces, tau);
    model->forwardDynamics(*data, q, qd, tau, forces, qddBack);
    EXPECT_LT((qddBack - qdd).cwiseAbs().maxCoeff(), 1e-8) << q.transpose();
  }
  // Dropped at rest with no torques anywhere, the lamp falls straight down without changing shape
  // (in free fall gravity does no work on the shape).
  Eigen::VectorXd qdd;
  model->forwardDynamics(*data, crouch, Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(6), {}, qdd);
  Eigen::VectorXd expected = Eigen::VectorXd::Zero(6);
  expected[kTy] = -kG;
  EXPECT_LT((qdd - expected).cwiseAbs().maxCoeff(), 1e-9) << qdd.transpose();
}

}  // namespace
}  // namespace spacetime
