// Specification: spacetime's Model computes what OpenSim 4.6 computes for the same model files.
// The reference values in data/opensim_reference.txt were produced by OpenSim itself
// (Tests/CrossCheck/check_models_in_opensim.py --write-reference), so this test needs no OpenSim.
#include <map>

#include <gtest/gtest.h>

#include "Core/Model/Model.h"
#include "Tests/Core/Model/ModelTestSupport.h"
#include "Tests/Core/Model/ReferenceFile.h"

namespace spacetime {
namespace {

TEST(OpenSimReference, InverseDynamicsMassMatrixAndMarkersMatchOpenSim) {
  const auto references = test::readReferenceFile("Tests/Core/Model/data/opensim_reference.txt");
  ASSERT_GE(references.size(), 18u);
  std::map<std::string, std::unique_ptr<Model>> models;
  for (const auto& r : references) {
    SCOPED_TRACE(r.model + " at q = " + ::testing::PrintToString(r.q.transpose()));
    auto& model = models[r.model];
    if (!model) model = Model::load(std::string(SPACETIME_SOURCE_DIR) + "/" + r.model);
    const int n = model->numCoordinates();
    ASSERT_EQ(static_cast<int>(r.coordinates.size()), n);
    for (int k = 0; k < n; ++k) EXPECT_EQ(model->coordinates()[k].name, r.coordinates[k]);
    ASSERT_EQ(r.M.rows(), n);
    ASSERT_EQ(r.M.cols(), n);
    auto data = model->createData();
    Eigen::VectorXd tau;
    model->inverseDynamics(*data, r.q, r.qd, r.qdd, {}, tau);
    EXPECT_LT((tau - r.tau).cwiseAbs().maxCoeff(), 1e-9) << "ours " << tau.transpose();
    Eigen::MatrixXd M;
    model->massMatrix(*data, r.q, M);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) EXPECT_NEAR(M(i, j), r.M(i, j), 1e-9) << i << "," << j;
    ASSERT_EQ(r.markers.size(), model->markers().size());
    for (const auto& [name, p] : r.markers)
      EXPECT_LT((model->markerPosition(*data, r.q, model->markerIndex(name)) - p).norm(), 1e-9) << name;
  }
}

}  // namespace
}  // namespace spacetime
