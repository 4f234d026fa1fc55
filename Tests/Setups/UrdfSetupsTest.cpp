// The setups on URDF models end to end: Setups/double_pendulum_urdf_swingup.xml gives exactly the
// .osim swing-up's optimum (same physics, same mesh); Setups/panda_reach.xml solves and its
// solution does what the setup asks (the tool center point at the target, gripper down, at
// rest, within joint and torque limits), its jerk term at most 1% of the objective.
#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h>

#include "Core/Component/Registry.h"
#include "Core/Model/Model.h"
#include "Core/Tool/SpacetimeTool.h"
#include "Tests/Support/BuiltinRegistry.h"

namespace spacetime {
namespace {

SpacetimeTool::Result runSetup(const std::string& name) {
  auto tool = readSetup(std::string(SPACETIME_SOURCE_DIR) + "/Setups/" + name + ".xml", test::builtinRegistry());
  const auto folder = std::filesystem::temp_directory_path() / ("spacetime_urdf_setup_" + name + "_" + std::to_string(::getpid()));
  auto result = tool->run(folder.string());
  std::filesystem::remove_all(folder);
  return result;
}

TEST(UrdfSetups, DoublePendulumSwingupOnTheUrdfModelHasTheOsimOptimum) {
  const auto urdf = runSetup("double_pendulum_urdf_swingup");
  const auto osim = runSetup("double_pendulum_swingup");
  ASSERT_TRUE(urdf.solver.success) << urdf.solver.status;
  ASSERT_TRUE(osim.solver.success) << osim.solver.status;
  EXPECT_NEAR(urdf.solver.objective, 542.50, 0.0005 * 542.50);
  EXPECT_NEAR(urdf.solver.objective, osim.solver.objective, 1e-9 * osim.solver.objective);
  const Eigen::VectorXd a = urdf.solution.column("/jointset/shoulder/shoulder/value");
  const Eigen::VectorXd b = osim.solution.column("/jointset/shoulder/q1/value");
  ASSERT_EQ(a.size(), b.size());
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-8);
  const Eigen::VectorXd ta = urdf.solution.column("/jointset/elbow/elbow/generalized_force");
  const Eigen::VectorXd tb = osim.solution.column("/jointset/elbow/q2/generalized_force");
  EXPECT_LT((ta - tb).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_TRUE(urdf.verified && urdf.verification.passed);
}

TEST(UrdfSetups, PandaReachesTheTargetAtRestWithinItsLimits) {
  const auto r = runSetup("panda_reach");
  ASSERT_TRUE(r.solver.success) << r.solver.status;
  EXPECT_TRUE(r.verified && r.verification.passed) << r.verification.maxError;
  const auto model = Model::load(std::string(SPACETIME_SOURCE_DIR) + "/Models/panda_arm.urdf");
  auto data = model->createData();
  const Trajectory& s = r.solution;
  const int n = model->numCoordinates(), last = s.numRows() - 1;
  Eigen::VectorXd q(n);
  for (int k = 0; k < n; ++k) {
    const auto& c = model->coordinates()[k];
    const Eigen::VectorXd value = s.column(c.path + "/value"), speed = s.column(c.path + "/speed");
    const Eigen::VectorXd tau = s.column(c.path + "/generalized_force");
    q[k] = value[last];
    EXPECT_NEAR(speed[0], 0, 1e-8) << c.name;
    EXPECT_NEAR(speed[last], 0, 1e-8) << c.name;
    EXPECT_GE(value.minCoeff(), c.rangeMin - 1e-6) << c.name;
    EXPECT_LE(value.maxCoeff(), c.rangeMax + 1e-6) << c.name;
    EXPECT_LE(tau.cwiseAbs().maxCoeff(), c.maxControl + 1e-6) << c.name;
  }
  EXPECT_LT((model->markerPosition(*data, q, model->markerIndex("panda_hand_tcp")) - Eigen::Vector3d(0.4, 0.3, 0.3)).norm(), 1e-7);
  EXPECT_LT((model->markerPosition(*data, q, model->markerIndex("panda_link8")) - Eigen::Vector3d(0.4, 0.3, 0.4034)).norm(), 1e-7);
  // Its jerk term only conditions the redundant arm's solve: at most 1% of the objective.
  double smooth = -1;
  for (const auto& [component, value] : r.objectiveBreakdown)
    if (component == "smooth") smooth = value;
  EXPECT_GE(smooth, 0);
  EXPECT_LE(smooth, 0.01 * r.solver.objective);
  std::printf("panda_reach: %s, objective %.6f, %d iterations, replay within %.1e rad\n", r.solver.status.c_str(),
              r.solver.objective, r.solver.iterations, r.verification.maxError);
}

}  // namespace
}  // namespace spacetime
