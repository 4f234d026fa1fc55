#pragma once
/// @file Reads the reference-value files that the cross-check scripts write from other tools'
/// results (Tests/CrossCheck/check_urdf_with_pinocchio.py: pinocchio_reference.txt;
/// check_solutions_with_opensim.py: opensim_solution_reference.txt), so the core tests compare
/// with Pinocchio and OpenSim without Python. Blocks of "key values..." lines ending in "end":
/// model, setup (name and time), coordinates, q, qd, qdd, tau, M (row-major, optional), marker
/// NAME x y z (optional, repeatable). '#' lines are comments.
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

namespace spacetime::test {

struct ReferenceState {
  std::string model;                      ///< relative to the repository root
  std::string setup;                      ///< the setup the state comes from ("" for random states)
  double time = 0;                        ///< and its time there
  std::vector<std::string> coordinates;   ///< coordinate order
  Eigen::VectorXd q, qd, qdd, tau;
  Eigen::MatrixXd M;                      ///< empty when the file has none
  std::map<std::string, Eigen::Vector3d> markers;
};

/// Reads a reference file of the repository (path relative to its root); a malformed line is a
/// test failure.
inline std::vector<ReferenceState> readReferenceFile(const std::string& relativePath) {
  const std::string path = std::string(SPACETIME_SOURCE_DIR) + "/" + relativePath;
  std::ifstream in(path);
  EXPECT_TRUE(in) << "cannot read " << path;
  std::vector<ReferenceState> out;
  ReferenceState current;
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string key;
    if (!(words >> key) || key[0] == '#') continue;
    auto numbers = [&] {
      std::vector<double> v;
      for (double x; words >> x;) v.push_back(x);
      return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())));
    };
    if (key == "model") {
      current = ReferenceState{};
      words >> current.model;
    } else if (key == "setup") {
      words >> current.setup >> current.time;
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
      const Eigen::VectorXd m = numbers();
      const auto n = static_cast<Eigen::Index>(current.coordinates.size());
      EXPECT_EQ(m.size(), n * n) << line;
      if (m.size() == n * n) current.M = Eigen::Map<const Eigen::MatrixXd>(m.data(), n, n).transpose();
    } else if (key == "marker") {
      std::string name;
      words >> name;
      const Eigen::VectorXd p = numbers();
      EXPECT_EQ(p.size(), 3) << line;
      if (p.size() == 3) current.markers[name] = p;
    } else if (key == "end") {
      out.push_back(current);
    } else {
      ADD_FAILURE() << "unexpected line in " << path << ": " << line;
    }
  }
  return out;
}

/// max |a - b| / max |b| (absolute when b is zero); infinite when the sizes differ.
inline double relativeDifference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return INFINITY;
  if (a.size() == 0) return 0;
  const double scale = b.cwiseAbs().maxCoeff();
  const double diff = (a - b).cwiseAbs().maxCoeff();
  return scale > 0 ? diff / scale : diff;
}

}  // namespace spacetime::test
