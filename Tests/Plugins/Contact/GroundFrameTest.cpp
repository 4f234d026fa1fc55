// The ground frame: "up" is the model's (minus gravity), so contact, height rows and the
// soundness check agree on a URDF model, whose gravity is along -z, as on an OpenSim one (-y).
#include <gtest/gtest.h>

#include "Core/Model/Model.h"
#include "Core/Problem/SpacetimeProblem.h"
#include "Core/Verification/ForwardDynamicsVerifier.h"
#include "Core/Verification/PhysicalSoundness.h"
#include "Plugins/Constraints/MarkerHeightBound.h"
#include "Core/Constraints/UnactuatedDynamics.h"
#include "Plugins/Contact/ContactPhase.h"
#include "Plugins/Contact/GroundFrame.h"
#include "Plugins/Contact/NonPenetration.h"
#include "Plugins/Objectives/Effort.h"
#include "Plugins/Parameterizations/PiecewiseLinear.h"
#include "Plugins/Solvers/IpoptSolver.h"
#include "Tests/Core/Model/ModelTestSupport.h"

namespace spacetime {
namespace {

/// A 2 kg block on two sliders, x (actuated, on a 0.5 kg carriage) then z (passive), with a foot
/// link 0.1 m below its centre and a top link 0.1 m above: the ground can hold it up only along z.
const char* kBlockUrdf = R"(<?xml version="1.0"?>
<robot name="block_on_z_ground">
  <link name="world"/>
  <joint name="slide_x" type="prismatic">
    <parent link="world"/>
    <child link="carriage"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="100" velocity="10"/>
  </joint>
  <link name="carriage">
    <inertial><mass value="0.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
  </link>
  <joint name="slide_z" type="prismatic">
    <parent link="carriage"/>
    <child link="block"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="0" velocity="10"/>
  </joint>
  <link name="block">
    <inertial><mass value="2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="foot_joint" type="fixed">
    <parent link="block"/>
    <child link="foot"/>
    <origin xyz="0 0 -0.1"/>
  </joint>
  <link name="foot"/>
  <joint name="top_joint" type="fixed">
    <parent link="block"/>
    <child link="top"/>
    <origin xyz="0 0 0.1"/>
  </joint>
  <link name="top"/>
</robot>
)";

std::unique_ptr<Model> blockModel() { return Model::load(test::writeTempFile("block_on_z_ground.urdf", kBlockUrdf)); }

TEST(GroundFrame, IsTheCoordinateAxesForYUpAndZUp) {
  // y up: the tangents x and z (OpenSim's frame), z up: x and y, exactly.
  const Eigen::Matrix3d yUp = groundFrame(Eigen::Vector3d::UnitY());
  EXPECT_EQ(yUp.col(0), Eigen::Vector3d::UnitX());
  EXPECT_EQ(yUp.col(1), Eigen::Vector3d::UnitY());
  EXPECT_EQ(yUp.col(2), Eigen::Vector3d::UnitZ());
  const Eigen::Matrix3d zUp = groundFrame(Eigen::Vector3d::UnitZ());
  EXPECT_EQ(zUp.col(0), Eigen::Vector3d::UnitX());
  EXPECT_EQ(zUp.col(1), Eigen::Vector3d::UnitZ());
  EXPECT_EQ(zUp.col(2), Eigen::Vector3d::UnitY());
  // A tilted up gives an orthonormal frame with up as its second column.
  const Eigen::Vector3d tilted = Eigen::Vector3d(0.3, 0.9, -0.2).normalized();
  const Eigen::Matrix3d f = groundFrame(tilted);
  EXPECT_LT((f.transpose() * f - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((f.col(1) - tilted).norm(), 1e-15);
}

TEST(GroundFrame, AUrdfModelsHeightRowsAreAlongZ) {
  const auto model = blockModel();
  ASSERT_EQ(model->up(), Eigen::Vector3d::UnitZ());
  const int x = model->coordinateIndex("slide_x"), z = model->coordinateIndex("slide_z");
  NonPenetration above;
  above.markers = std::vector<std::string>{"top"};
  above.initialize(ProblemInfo{*model, 0, 1, false});
  MarkerHeightBound high;
  high.markers = std::vector<std::string>{"top"};
  high.time_interval = std::vector<double>{0, 1};
  high.initialize(ProblemInfo{*model, 0, 1, false});
  auto data = model->createData();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(2), zero = Eigen::VectorXd::Zero(2);
  q[x] = 0.2;
  q[z] = 0.3;
  const PointState point{0.5, q, zero, zero, zero, *model, *data};
  for (PathConstraint* c : std::vector<PathConstraint*>{&above, &high}) {
    SCOPED_TRACE(c->typeName());
    Eigen::VectorXd v(1);
    c->evaluate(point, v);
    EXPECT_NEAR(v[0], 0.3 + 0.1, 1e-12);  // the top's z, not its y (0)
    PointJacobian J;
    c->jacobian(point, J);
    EXPECT_NEAR(J.q(0, z), 1.0, 1e-12);
    EXPECT_NEAR(J.q(0, x), 0.0, 1e-12);
  }
}

TEST(GroundFrame, ABlockStandingOnAUrdfModelsGroundIsHeldAlongZByItsWeight) {
  const auto model = blockModel();
  const int x = model->coordinateIndex("slide_x"), z = model->coordinateIndex("slide_z");
  PiecewiseLinear mesh;
  mesh.num_intervals = 10;
  Effort effort;
  UnactuatedDynamics physics;
  ContactPhase ground;
  ground.setName("ground");
  ground.markers = std::vector<std::string>{"foot"};
  ground.time_interval = std::vector<double>{0, 1};
  ground.ground_points = std::vector<double>{0.2, 0};  // along the tangents x and y
  NonPenetration above;
  above.markers = std::vector<std::string>{"top"};
  SpacetimeProblem problem(*model, mesh, {&effort}, {&physics, &ground, &above}, SpacetimeProblem::TimeSettings{});
  IpoptSolver solver;
  const SolverResult r = solver.solve(problem);
  ASSERT_TRUE(r.success) << r.status;
  const Trajectory s = problem.solution(r.x);

  const double blockWeight = 2 * model->gravity().norm();
  for (int row = 1; row + 1 < s.numRows(); ++row) {  // PiecewiseLinear's evaluation points
    SCOPED_TRACE("t = " + std::to_string(s.times()[row]));
    // The foot on the ground point (0.2, 0, 0): the block's centre 0.1 m up along z.
    EXPECT_NEAR(s.value(row, s.columnIndex(model->coordinates()[x].path + "/value")), 0.2, 1e-9);
    EXPECT_NEAR(s.value(row, s.columnIndex(model->coordinates()[z].path + "/value")), 0.1, 1e-9);
    // The ground pushes up along +z with the block's weight, and along nothing else.
    EXPECT_NEAR(s.value(row, s.columnIndex("/contactset/ground/foot/force_z")), blockWeight, 1e-6 * blockWeight);
    EXPECT_NEAR(s.value(row, s.columnIndex("/contactset/ground/foot/force_x")), 0, 1e-6 * blockWeight);
    EXPECT_NEAR(s.value(row, s.columnIndex("/contactset/ground/foot/force_y")), 0, 1e-12);
  }

  // The soundness check measures along the same up: the normal force is the weight, the foot on
  // the ground and not below it.
  const SolutionMotion motion = interpolateSolution(s, *model);
  const PhysicalSoundness sound = assessPhysicalSoundness(*model, motion, {model->markerIndex("foot")});
  EXPECT_TRUE(sound.hasContact);
  EXPECT_NEAR(sound.minNormalForce, blockWeight, 1e-4 * blockWeight);
  EXPECT_LT(sound.maxPenetration, 1e-9);
  EXPECT_LT(sound.maxFrictionConeRatio, 1e-4);
  // And forward dynamics under those forces keeps the block where it stands.
  ForwardDynamicsVerifier verifier;
  const VerificationReport replay = verifier.verify(*model, motion);
  EXPECT_TRUE(replay.passed) << verificationSummaryLine(replay);
  EXPECT_LT(replay.maxError, 1e-6);
}

}  // namespace
}  // namespace spacetime
