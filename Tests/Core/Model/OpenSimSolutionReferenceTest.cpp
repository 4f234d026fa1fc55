// Specification: on spacetime's own solution trajectories (the double pendulum swing-up on the
// .osim and on the URDF model, the Panda reach), spacetime's inverse dynamics equals OpenSim
// 4.6's. The reference values in data/opensim_solution_reference.txt are OpenSim's
// InverseDynamicsSolver at every 10th row of those solutions (for the URDF models, on the .osim
// `spacetime-tool convert` writes), produced by Tests/CrossCheck/check_solutions_with_opensim.py
// --write-reference; this test needs no OpenSim. The states are read from the file, so the test
// does not depend on the solver reproducing the solutions bit for bit.
#include <cstdio>
#include <map>

#include <gtest/gtest.h>

#include "Core/Model/Model.h"
#include "Tests/Core/Model/ReferenceFile.h"

namespace spacetime {
namespace {

TEST(OpenSimSolutionReference, InverseDynamicsOnSolutionTrajectoriesMatchesOpenSim) {
  const auto references = test::readReferenceFile("Tests/Core/Model/data/opensim_solution_reference.txt");
  ASSERT_GE(references.size(), 30u);
  std::map<std::string, std::unique_ptr<Model>> models;
  std::map<std::string, double> worst;
  std::map<std::string, int> rows;
  for (const auto& r : references) {
    SCOPED_TRACE(r.setup + " at t = " + std::to_string(r.time));
    auto& model = models[r.model];
    if (!model) model = Model::load(std::string(SPACETIME_SOURCE_DIR) + "/" + r.model);
    ASSERT_EQ(static_cast<int>(r.coordinates.size()), model->numCoordinates());
    for (int k = 0; k < model->numCoordinates(); ++k) EXPECT_EQ(model->coordinates()[k].name, r.coordinates[k]);
    auto data = model->createData();
    Eigen::VectorXd tau;
    model->inverseDynamics(*data, r.q, r.qd, r.qdd, {}, tau);
    const double e = test::relativeDifference(tau, r.tau);
    EXPECT_LT(e, 1e-9) << "ours " << tau.transpose() << "\nOpenSim " << r.tau.transpose();
    worst[r.setup] = std::max(worst[r.setup], e);
    ++rows[r.setup];
  }
  EXPECT_EQ(rows.size(), 3u);
  for (const auto& [setup, count] : rows)
    std::printf("  %-30s %2d rows: worst relative difference from OpenSim %.1e\n", setup.c_str(), count, worst[setup]);
}

}  // namespace
}  // namespace spacetime
