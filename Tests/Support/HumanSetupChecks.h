#pragma once
/// @file A shipped setup solved in a test, and what every human setup's solution must hold at each of its samples: the actuated
/// coordinates' torques within the model's limits and their values within the joints' ranges;
/// and the law between the points, the contact conditions and the verdict.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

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
