#pragma once
/// @file A shipped setup solved in a test, and what every human setup's solution must hold at each of its samples: the actuated
/// coordinates' torques within the model's limits and their values within the joints' ranges;
/// and the law between the points, the contact conditions and the verdict.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "Core/Model/Model.h"
#include "Core/Tool/SpacetimeTool.h"
#include "Tests/Support/BuiltinRegistry.h"

namespace spacetime::test {

/// Setups/NAME.xml run as shipped, its results written to a temporary folder and removed.
inline SpacetimeTool::Result solveShippedSetup(const std::string& name) {
  auto tool = readSetup(std::string(SPACETIME_SOURCE_DIR) + "/Setups/" + name + ".xml", builtinRegistry());
  const auto folder = std::filesystem::temp_directory_path() / ("spacetime_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(folder);
  SpacetimeTool::Result r = tool->run(folder.string());
  std::filesystem::remove_all(folder);
  return r;
}

/// Models/human2d.osim.
inline std::unique_ptr<Model> human2d() { return Model::load(std::string(SPACETIME_SOURCE_DIR) + "/Models/human2d.osim"); }

/// The value of the column labelled `column` at `row`.
inline double valueAt(const Trajectory& s, int row, const std::string& column) {
  return s.value(row, s.columnIndex(column));
}

/// The contact force columns along `axis` ("x" or "y") whose marker part contains `marker`
/// (`/contactset/<phase>/<marker>/force_<axis>`, one per phase that holds it).
inline std::vector<int> markerForceColumns(const Trajectory& s, const std::string& marker, const std::string& axis) {
  std::vector<int> columns;
  const std::string suffix = "/force_" + axis;
  for (int k = 0; k < s.numColumns(); ++k) {
    const std::string& name = s.labels()[k];
    if (name.rfind("/contactset/", 0) == 0 && name.find(marker) != std::string::npos && name.size() > suffix.size() &&
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
      columns.push_back(k);
  }
  return columns;
}

/// The contact force columns along `axis` of one side's markers (named *_r or *_l).
inline std::vector<int> footForceColumns(const Trajectory& s, const std::string& side, const std::string& axis) {
  return markerForceColumns(s, "_" + side + "/", axis);
}

inline void expectWithinTheModelsLimitsAndPhysical(const Model& model, const SpacetimeTool::Result& r) {
  const Trajectory& s = r.solution;
  for (const CoordinateInfo& c : model.coordinates()) {
    if (!c.actuated) continue;
    const int force = s.columnIndex(c.path + "/generalized_force"), value = s.columnIndex(c.path + "/value");
    for (int row = 0; row < s.numRows(); ++row) {
      const double tau = s.value(row, force), q = s.value(row, value);
      EXPECT_GE(tau, c.minControl * c.optimalForce - 1e-6) << c.name << " at t = " << s.times()[row];
      EXPECT_LE(tau, c.maxControl * c.optimalForce + 1e-6) << c.name << " at t = " << s.times()[row];
      EXPECT_GE(q, c.rangeMin - 1e-6) << c.name << " at t = " << s.times()[row];
      EXPECT_LE(q, c.rangeMax + 1e-6) << c.name << " at t = " << s.times()[row];
    }
  }
  EXPECT_LE(r.soundness.maxUnactuatedResidual, 0.01 * r.soundness.residualScale)
      << "at t = " << r.soundness.timeOfMaxUnactuatedResidual;
  EXPECT_LE(r.soundness.maxPenetration, 1e-3);
  EXPECT_TRUE(r.verification.passed) << verificationSummaryLine(r.verification);
}

}  // namespace spacetime::test
