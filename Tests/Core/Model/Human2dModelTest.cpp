// Specification of Models/human2d.osim, the planar human the model file derives from de Leva
// (1996) and Anderson et al. (2007) for a man of 75 kg and 1.75 m: its coordinates, ranges and
// torque limits, its mass and mass centre, and its joint conventions against points computed by
// hand from the file's segment lengths. OpenSim's own values for it are in
// data/opensim_reference.txt (OpenSimReferenceTest.cpp).
#include <cmath>

#include <gtest/gtest.h>

#include "Core/Model/Model.h"
#include "Tests/Core/Model/ModelTestSupport.h"

namespace spacetime {
// Named, not anonymous: the unity build puts this file with LuxoModelTest.cpp, whose anonymous
// namespace has coordinate enumerators of the same names.
namespace human2d_model_test {

using test::kG;
using test::kTol;

// The body as the model file documents it.
constexpr double kMass = 75, kStature = 1.75;
constexpr double kScale = kStature / 1.741;  // de Leva's reference man is 1.741 m
constexpr double kThigh = 0.4222 * kScale, kShank = 0.4403 * kScale, kFootLength = 0.2581 * kScale;
constexpr double kAnkleHeight = 0.039 * kStature;
constexpr double kHipHeight = kThigh + kShank + kAnkleHeight;
constexpr double kHeelX = -0.25 * kFootLength, kToeX = 0.47 * kFootLength;  // from the ankle
constexpr double kDeg = M_PI / 180;
// The file writes its lengths to 6 significant digits.
constexpr double kFileDigits = 1e-6;

enum { kTilt, kTx, kTy, kHipR, kKneeR, kAnkleR, kHipL, kKneeL, kAnkleL, kN };

class Human2d : public ::testing::Test {
 protected:
  void SetUp() override {
    model = Model::load(test::shippedModel("human2d.osim"));
    data = model->createData();
    standing = Eigen::VectorXd::Zero(kN);
    standing[kTy] = kHipHeight;
  }
  Eigen::VectorXd holdAtRest(const Eigen::VectorXd& q, const std::vector<MarkerForce>& forces = {}) {
    Eigen::VectorXd tau;
    model->inverseDynamics(*data, q, Eigen::VectorXd::Zero(kN), Eigen::VectorXd::Zero(kN), forces, tau);
    return tau;
  }
  Eigen::Vector3d marker(const Eigen::VectorXd& q, const std::string& name) {
    return model->markerPosition(*data, q, model->markerIndex(name));
  }
  std::unique_ptr<Model> model;
  std::unique_ptr<ModelData> data;
  Eigen::VectorXd standing;
};

TEST_F(Human2d, HasNineCoordinatesInGaitModelOrderWithTheTorsoUnactuated) {
  ASSERT_EQ(model->numCoordinates(), kN);
  const std::vector<std::string> names = {"pelvis_tilt", "pelvis_tx",     "pelvis_ty",    "hip_flexion_r", "knee_angle_r",
                                          "ankle_angle_r", "hip_flexion_l", "knee_angle_l", "ankle_angle_l"};
  for (int k = 0; k < kN; ++k) {
    SCOPED_TRACE(names[k]);
    const auto& c = model->coordinates()[k];
    EXPECT_EQ(c.name, names[k]);
    EXPECT_EQ(c.actuated, k > kTy);
    EXPECT_EQ(c.clamped, k > kTy);  // the joints' ranges are limits, the torso's are not
    if (c.actuated) EXPECT_EQ(c.actuator, "tau_" + names[k]);
  }
  EXPECT_EQ(model->gravity(), Eigen::Vector3d(0, -kG, 0));
}

TEST_F(Human2d, JointRangesAreTheNormalActiveRangesInDegrees) {
  for (int side : {kHipR, kHipL}) {
    const auto& c = model->coordinates();
    EXPECT_NEAR(c[side].rangeMin, -30 * kDeg, 1e-15);      // hip extension
    EXPECT_NEAR(c[side].rangeMax, 120 * kDeg, 1e-15);      // hip flexion
    EXPECT_NEAR(c[side + 1].rangeMin, -135 * kDeg, 1e-15); // knee flexion (negative)
    EXPECT_EQ(c[side + 1].rangeMax, 0);                    // knee straight
    EXPECT_NEAR(c[side + 2].rangeMin, -50 * kDeg, 1e-15);  // plantarflexion
    EXPECT_NEAR(c[side + 2].rangeMax, 20 * kDeg, 1e-15);   // dorsiflexion
  }
}

TEST_F(Human2d, TorqueLimitsArePeakIsometricTorquesInBodyWeightTimesHeight) {
  const double bwh = kMass * kG * kStature;
  // Anderson et al. (2007), Table 3, men 18 to 25: extensor and flexor c1 per joint.
  const double extension[] = {0.161, 0.163, 0.095}, flexion[] = {0.113, 0.087, 0.033};
  for (int side : {kHipR, kHipL}) {
    const auto& c = model->coordinates();
    SCOPED_TRACE(c[side].name);
    // hip: flexion positive; knee: extension positive; ankle: dorsiflexion (its flexion) positive.
    EXPECT_NEAR(c[side].minControl, -extension[0] * bwh, 1e-3);
    EXPECT_NEAR(c[side].maxControl, flexion[0] * bwh, 1e-3);
    EXPECT_NEAR(c[side + 1].minControl, -flexion[1] * bwh, 1e-3);
    EXPECT_NEAR(c[side + 1].maxControl, extension[1] * bwh, 1e-3);
    EXPECT_NEAR(c[side + 2].minControl, -extension[2] * bwh, 1e-3);
    EXPECT_NEAR(c[side + 2].maxControl, flexion[2] * bwh, 1e-3);
    for (int k = side; k < side + 3; ++k) EXPECT_EQ(c[k].optimalForce, 1);
  }
}

TEST_F(Human2d, StandingUprightByDefaultPutsHeelsAndToesOnTheGround) {
  for (int k = 0; k < kN; ++k) EXPECT_NEAR(model->coordinates()[k].defaultValue, standing[k], kFileDigits);
  for (const char* side : {"r", "l"}) {
    SCOPED_TRACE(side);
    EXPECT_NEAR(marker(standing, std::string("heel_") + side)[0], kHeelX, kFileDigits);
    EXPECT_NEAR(marker(standing, std::string("heel_") + side)[1], 0, kFileDigits);
    EXPECT_NEAR(marker(standing, std::string("toe_") + side)[0], kToeX, kFileDigits);
    EXPECT_NEAR(marker(standing, std::string("toe_") + side)[1], 0, kFileDigits);
  }
  EXPECT_NEAR(marker(standing, "head")[1], kStature, kFileDigits);
}

TEST_F(Human2d, WeighsSeventyFiveKilogramsWithItsMassCentreAt57PercentOfTheStature) {
  const Eigen::VectorXd tau = holdAtRest(standing);
  EXPECT_NEAR(tau[kTy], kMass * kG, 1e-9);
  EXPECT_NEAR(tau[kTx], 0, 1e-9);
  // Tipped back a quarter turn about the hip, the mass centre's height above the hip becomes a
  // lever arm behind it: pelvis_tilt then holds -m g (y_com - hip height).
  Eigen::VectorXd tipped = standing;
  tipped[kTilt] = M_PI / 2;
  const double comHeight = kHipHeight - holdAtRest(tipped)[kTilt] / (kMass * kG);
  EXPECT_NEAR(comHeight, 1.00797, 1e-5);  // the file's figure
  EXPECT_NEAR(comHeight / kStature, 0.576, 1e-3);
}

TEST_F(Human2d, JointAnglesFollowTheGaitModelSigns) {
  // Right hip flexed 90 deg (thigh forward, horizontal), knee flexed 90 deg (shank hanging down
  // from the knee), ankle neutral: by hand from the segment lengths.
  Eigen::VectorXd q = standing;
  q[kHipR] = 90 * kDeg;
  q[kKneeR] = -90 * kDeg;
  const Eigen::Vector3d heel = marker(q, "heel_r");
  EXPECT_NEAR(heel[0], kThigh + kHeelX, kFileDigits);
  EXPECT_NEAR(heel[1], kHipHeight - kShank - kAnkleHeight, kFileDigits);
  // Dorsiflexion lifts the toe: ankle 20 deg up.
  q = standing;
  q[kAnkleL] = 20 * kDeg;
  const Eigen::Vector3d toe = marker(q, "toe_l");
  EXPECT_NEAR(toe[0], kToeX * std::cos(20 * kDeg) + kAnkleHeight * std::sin(20 * kDeg), kFileDigits);
  EXPECT_NEAR(toe[1], kAnkleHeight * (1 - std::cos(20 * kDeg)) + kToeX * std::sin(20 * kDeg), kFileDigits);
  EXPECT_NEAR(marker(q, "heel_l")[1], kAnkleHeight * (1 - std::cos(20 * kDeg)) + kHeelX * std::sin(20 * kDeg), kFileDigits);
}

TEST_F(Human2d, StandingStillNeedsOnlyUpwardHeelAndToeForces) {
  // The feet carry the weight and its moment about the ankles: with those forces the torso's
  // coordinates have nothing left to hold.
  const Eigen::VectorXd free = holdAtRest(standing);
  const double w = kMass * kG;
  const double comX = free[kTilt] / w;  // the mass centre's distance in front of the hip
  const double heelX = marker(standing, "heel_r")[0], toeX = marker(standing, "toe_r")[0];
  EXPECT_GT(comX, heelX);
  EXPECT_LT(comX, toeX);
  const double toe = w / 2 * (comX - heelX) / (toeX - heelX), heel = w / 2 - toe;
  std::vector<MarkerForce> forces;
  for (const char* side : {"r", "l"}) {
    forces.push_back({model->markerIndex(std::string("heel_") + side), Eigen::Vector3d(0, heel, 0)});
    forces.push_back({model->markerIndex(std::string("toe_") + side), Eigen::Vector3d(0, toe, 0)});
  }
  const Eigen::VectorXd standingTau = holdAtRest(standing, forces);
  EXPECT_LT(standingTau.head(3).cwiseAbs().maxCoeff(), 1e-9) << standingTau.transpose();
  EXPECT_GT(heel, 0);
  EXPECT_GT(toe, 0);
}

}  // namespace human2d_model_test
}  // namespace spacetime
