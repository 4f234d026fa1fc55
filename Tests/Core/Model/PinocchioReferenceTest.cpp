// Specification: spacetime's Model computes what Pinocchio computes for the same URDF files. The
// reference values in data/pinocchio_reference.txt were produced by Pinocchio itself (rnea, crba,
// frame placements; Tests/CrossCheck/check_urdf_with_pinocchio.py --write-reference, which maps
// Pinocchio's continuous, planar and free-flyer joint coordinates to spacetime's; the solo12
// quadruped on a floating joint is one of the models), so this test needs no
// Python. The cross-check compares 100 random states per model live; this keeps 10.
#include <cstdio>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "Core/Model/Model.h"
#include "Tests/Core/Model/ReferenceFile.h"

namespace spacetime {
namespace {

constexpr double kTolerance = 1e-9;  // relative, as the cross-check

TEST(PinocchioReference, InverseDynamicsMassMatrixAndLinkOriginsMatchPinocchio) {
  const auto references = test::readReferenceFile("Tests/Core/Model/data/pinocchio_reference.txt");
  ASSERT_GE(references.size(), 30u);
  std::map<std::string, std::unique_ptr<Model>> models;
  std::map<std::string, double> worstTau, worstM, worstMarker;
  std::map<std::string, int> states;
  for (const auto& r : references) {
    SCOPED_TRACE(r.model + " at q = " + ::testing::PrintToString(std::vector<double>(r.q.data(), r.q.data() + r.q.size())));
    auto& model = models[r.model];
    if (!model) model = Model::load(std::string(SPACETIME_SOURCE_DIR) + "/" + r.model);
    const int n = model->numCoordinates();
    ASSERT_EQ(static_cast<int>(r.coordinates.size()), n);
    for (int k = 0; k < n; ++k) EXPECT_EQ(model->coordinates()[k].name, r.coordinates[k]);
    auto data = model->createData();
    Eigen::VectorXd tau;
    Eigen::MatrixXd M;
    model->inverseDynamics(*data, r.q, r.qd, r.qdd, {}, tau);
    model->massMatrix(*data, r.q, M);
    const double eTau = test::relativeDifference(tau, r.tau), eM = test::relativeDifference(M, r.M);
    EXPECT_LT(eTau, kTolerance) << "ours " << tau.transpose() << "\nPinocchio " << r.tau.transpose();
    EXPECT_LT(eM, kTolerance) << "ours\n" << M << "\nPinocchio\n" << r.M;
    EXPECT_EQ(r.markers.size(), model->markers().size());
    double eMarker = 0;
    for (const auto& [name, p] : r.markers)
      eMarker = std::max(eMarker, (model->markerPosition(*data, r.q, model->markerIndex(name)) - p).cwiseAbs().maxCoeff());
    EXPECT_LT(eMarker, kTolerance);
    worstTau[r.model] = std::max(worstTau[r.model], eTau);
    worstM[r.model] = std::max(worstM[r.model], eM);
    worstMarker[r.model] = std::max(worstMarker[r.model], eMarker);
    ++states[r.model];
  }
  for (const auto& [file, count] : states)
    std::printf("  %-45s %2d Pinocchio states: tau %.1e, M %.1e, link origins %.1e\n", file.c_str(), count,
                worstTau[file], worstM[file], worstMarker[file]);
  // Every URDF the cross-check covers is in the reference file.
  std::set<std::string> expected = {"Models/double_pendulum.urdf", "Models/panda_arm.urdf",
                                    "Tests/Core/Model/data/solo12_floating.urdf",
                                    "Tests/Core/Model/data/urdf_features.urdf"};
  for (const auto& file : expected) EXPECT_TRUE(states.count(file)) << file;
}

}  // namespace
}  // namespace spacetime
