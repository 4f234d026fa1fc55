#pragma once
/// @file Helpers for the model tests: paths of the shipped models, small .osim documents
/// written to a temporary folder, the line of a piece of text (for error-location checks), and
/// random states and the difference to compare dynamics with.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <Eigen/Dense>

#include <unistd.h>

#ifndef SPACETIME_SOURCE_DIR
#error "SPACETIME_SOURCE_DIR (the repository root) must be defined by the build"
#endif

namespace spacetime::test {

/// The shipped models' gravity (m/s^2), and the tolerance of a comparison with a closed form.
constexpr double kG = 9.81;
constexpr double kTol = 1e-10;

/// Path of a model shipped in Models/.
inline std::string shippedModel(const std::string& file) {
  return std::string(SPACETIME_SOURCE_DIR) + "/Models/" + file;
}

/// Writes `text` to a file of that name in a per-process temporary folder; returns its path.
inline std::string writeTempFile(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("spacetime_model_tests_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path.string();
}

/// 1-based line of the first occurrence of `needle` in `text` (0 if absent).
inline int lineOf(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  if (at == std::string::npos) return 0;
  int line = 1;
  for (size_t i = 0; i < at; ++i) line += text[i] == '\n';
  return line;
}

/// A body element with the given name and mass (mass center at the origin, inertia given).
inline std::string osimBody(const std::string& name, const std::string& mass = "1",
                            const std::string& inertia = "0 0 0 0 0 0",
                            const std::string& massCenter = "0 0 0") {
  return "<Body name=\"" + name + "\">\n<mass>" + mass + "</mass>\n<mass_center>" + massCenter +
         "</mass_center>\n<inertia>" + inertia + "</inertia>\n</Body>\n";
}

/// A joint element of the given type whose frames are offsets of `parent` and `child` (paths
/// such as "/ground" or "/bodyset/b") with the given translations/orientations, and the given
/// <Coordinate> elements.
inline std::string osimJoint(const std::string& type, const std::string& name, const std::string& parent,
                             const std::string& child, const std::string& coordinates,
                             const std::string& parentTranslation = "0 0 0",
                             const std::string& childTranslation = "0 0 0",
                             const std::string& parentOrientation = "0 0 0",
                             const std::string& childOrientation = "0 0 0") {
  return "<" + type + " name=\"" + name + "\">\n<socket_parent_frame>parent_offset</socket_parent_frame>\n"
         "<socket_child_frame>child_offset</socket_child_frame>\n<coordinates>\n" + coordinates +
         "</coordinates>\n<frames>\n"
         "<PhysicalOffsetFrame name=\"parent_offset\">\n<socket_parent>" + parent +
         "</socket_parent>\n<translation>" + parentTranslation + "</translation>\n<orientation>" +
         parentOrientation + "</orientation>\n</PhysicalOffsetFrame>\n"
         "<PhysicalOffsetFrame name=\"child_offset\">\n<socket_parent>" + child +
         "</socket_parent>\n<translation>" + childTranslation + "</translation>\n<orientation>" +
         childOrientation + "</orientation>\n</PhysicalOffsetFrame>\n</frames>\n</" + type + ">\n";
}

/// A Coordinate element.
inline std::string osimCoordinate(const std::string& name, const std::string& extra = "") {
  return "<Coordinate name=\"" + name + "\">\n" + extra + "</Coordinate>\n";
}

/// A whole OpenSim 4 document from the contents of its sets.
inline std::string osimDocument(const std::string& bodies, const std::string& joints,
                                const std::string& forces = "", const std::string& markers = "",
                                const std::string& gravity = "0 -9.81 0",
                                const std::string& extraModelElements = "") {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n<OpenSimDocument Version=\"40000\">\n"
         "<Model name=\"test_model\">\n<gravity>" + gravity + "</gravity>\n<Ground name=\"ground\" />\n" +
         extraModelElements + "<BodySet name=\"bodyset\">\n<objects>\n" + bodies +
         "</objects>\n<groups />\n</BodySet>\n<JointSet name=\"jointset\">\n<objects>\n" + joints +
         "</objects>\n</JointSet>\n<ForceSet name=\"forceset\">\n<objects>\n" + forces +
         "</objects>\n</ForceSet>\n<MarkerSet name=\"markerset\">\n<objects>\n" + markers +
         "</objects>\n</MarkerSet>\n</Model>\n</OpenSimDocument>\n";
}

/// `n` numbers drawn uniformly from [-scale, scale].
inline Eigen::VectorXd randomVector(std::mt19937& rng, int n, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = u(rng);
  return v;
}

/// max |a - b| / max(1, max |b|): absolute below 1, relative above; 0 for empty matrices.
inline double mixedDifference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  if (a.size() == 0) return 0;
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

}  // namespace spacetime::test
