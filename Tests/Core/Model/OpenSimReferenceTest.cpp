// Specification: spacetime's Model computes what OpenSim 4.6 computes for the same model files.
// The reference values in data/opensim_reference.txt were produced by OpenSim itself
// (Tests/CrossCheck/check_models_in_opensim.py --write-reference), so this test needs no OpenSim.
#include <fstream>
#include <map>
#include <sstream>

#include <gtest/gtest.h>

#include "Core/Model/Model.h"
#include "Tests/Core/Model/ModelTestSupport.h"

namespace spacetime {
namespace {

struct Reference {
  std::string model;
  std::vector<std::string> coordinates;
  std::vector<double> q, qd, qdd, tau, M;
  std::map<std::string, Eigen::Vector3d> markers;
};

std::vector<Reference> readReferences() {
  const std::string path = std::string(SPACETIME_SOURCE_DIR) + "/Tests/Core/Model/data/opensim_reference.txt";
  std::ifstream in(path);
  EXPECT_TRUE(in) << "cannot read " << path;
  std::vector<Reference> out;
  Reference current;
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string key;
    if (!(words >> key) || key[0] == '#') continue;
    auto numbers = [&] {
      std::vector<double> v;
      for (double x; words >> x;) v.push_back(x);
      return v;
    };
    if (key == "model") {
      current = Reference{};
      words >> current.model;
    } else if (key == "coordinates") {
      for (std::string name; words >> name;) current.coordinates.push_back(name);
    } else if (key == "q") {
      current.q = numbers();
    } else if (key == "qd") {
      current.qd = numbers();
    } else if (key == "qdd") {
      current.qdd = numbers();
    } else if (key == "tau") {
      current.tau = numbers();
    } else if (key == "M") {
      current.M = numbers();
    } else if (key == "marker") {
      std::string name;
      words >> name;
      const auto p = numbers();
      EXPECT_EQ(p.size(), 3u) << line;
      if (p.size() == 3) current.markers[name] = Eigen::Vector3d(p[0], p[1], p[2]);
    } else if (key == "end") {
      out.push_back(current);
    } else {
      ADD_FAILURE() << "unexpected line in " << path << ": " << line;
    }
  }
  return out;
}

Eigen::VectorXd toEigen(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

TEST(OpenSimReference, InverseDynamicsMassMatrixAndMarkersMatchOpenSim) {
  const auto references = readReferences();
  ASSERT_GE(references.size(), 18u);
  std::map<std::string, std::unique_ptr<Model>> models;
  for (const auto& r : references) {
    SCOPED_TRACE(r.model + " at q = " + ::testing::PrintToString(r.q));
    auto& model = models[r.model];
    if (!model) model = Model::load(std::string(SPACETIME_SOURCE_DIR) + "/" + r.model);
    const int n = model->numCoordinates();
    ASSERT_EQ(static_cast<int>(r.coordinates.size()), n);
    for (int k = 0; k < n; ++k) EXPECT_EQ(model->coordinates()[k].name, r.coordinates[k]);
    ASSERT_EQ(static_cast<int>(r.M.size()), n * n);
    auto data = model->createData();
    Eigen::VectorXd tau;
    model->inverseDynamics(*data, toEigen(r.q), toEigen(r.qd), toEigen(r.qdd), {}, tau);
    EXPECT_LT((tau - toEigen(r.tau)).cwiseAbs().maxCoeff(), 1e-9) << "ours " << tau.transpose();
    Eigen::MatrixXd M;
    model->massMatrix(*data, toEigen(r.q), M);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) EXPECT_NEAR(M(i, j), r.M[i * n + j], 1e-9) << i << "," << j;
    ASSERT_EQ(r.markers.size(), model->markers().size());
    for (const auto& [name, p] : r.markers)
      EXPECT_LT((model->markerPosition(*data, toEigen(r.q), model->markerIndex(name)) - p).norm(), 1e-9) << name;
  }
}

}  // namespace
}  // namespace spacetime
