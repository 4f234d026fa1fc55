// A guess trajectory's values against the model's ranges: a solution's tolerance passes, degrees do not.
#include "Core/Problem/CoordinateNames.h"

#include <gtest/gtest.h>

#include "Core/Model/Model.h"
#include "Core/Trajectory/Trajectory.h"
#include "Tests/Support/Expectations.h"

namespace spacetime {
namespace {

Trajectory qLowerAt(const Model& model, double value) {
  Trajectory t({model.coordinates()[model.coordinateIndex("q_lower")].path + "/value"});
  t.appendRow(0.0, Eigen::VectorXd::Constant(1, 1.0));
  t.appendRow(1.0, Eigen::VectorXd::Constant(1, value));
  return t;
}

TEST(CoordinateNames, ASolutionAtARangesEndWithinTheSolversToleranceIsAGuessWithinRange) {
  // luxo.osim clamps q_lower to [0.1, 3]; Ipopt keeps a bound to about 1e-8.
  const auto model = Model::load(std::string(SPACETIME_SOURCE_DIR) + "/Models/luxo.osim");
  EXPECT_NO_THROW(checkTrajectoryWithinRanges(*model, qLowerAt(*model, 0.1 - 9e-9), "solution.sto"));
  EXPECT_CONTAINS(test::errorMessage([&] { checkTrajectoryWithinRanges(*model, qLowerAt(*model, 0.0999), "guess.sto"); }),
                  "value 0.0999 of coordinate 'q_lower' is outside its range [0.1, 3] rad");
  EXPECT_CONTAINS(test::errorMessage([&] { checkTrajectoryWithinRanges(*model, qLowerAt(*model, 60), "guess.sto"); }),
                  "did you mean radians?");
}

}  // namespace
}  // namespace spacetime
