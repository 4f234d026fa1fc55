// Specification: a solution's multipliers carried to the same components on a refined mesh
// (MultiplierTransfer, SpacetimeProblem::multiplierSamples and setInitialMultipliers). A row
// at an evaluation point carries its density per unit time, interpolated in time and weighted
// by its new point's quadrature weight; a point constraint's rows carry one to one; the linear
// rows (collocation defects) start at zero.
#include "Core/Problem/MultiplierTransfer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "Core/Common/Error.h"
#include "Core/Model/Model.h"
#include "Core/Problem/SpacetimeProblem.h"
#include "Plugins/Objectives/Effort.h"
#include "Plugins/Parameterizations/HermiteSimpsonCollocation.h"
#include "Tests/Support/RestToRestMove.h"

namespace spacetime {
namespace {

TEST(MultiplierTransfer, ARowsDensityIsCarriedByTimeAndAPointConstraintsRowsOneToOne) {
  test::RestToRestMove move("block.osim", 4, 5);
  HermiteSimpsonCollocation& mesh = move.mesh;
  Effort effort;
  effort.setName("effort");
  SpacetimeProblem::TimeSettings times;  // [0, 1] s: a row's time is its normalized time
  auto build = [&] {
    return std::make_unique<SpacetimeProblem>(*move.model, mesh, std::vector<Objective*>{&effort},
                                              move.constraints(), times);
  };
  // The bound's density 3 + 2 t at each evaluation point (times its weight), the poses' rows
  // numbered, the defects' 1.
  auto weightAt = [&mesh](double t) {
    const std::vector<double> s = mesh.evaluationTimes(), w = mesh.quadratureWeights();
    for (size_t k = 0; k < s.size(); ++k)
      if (std::abs(s[k] - t) < 1e-12) return w[k];
    ADD_FAILURE() << "no evaluation point at t = " << t;
    return 0.0;
  };
  std::unique_ptr<SpacetimeProblem> coarse = build();
  const Eigen::VectorXd x = coarse->initialGuess();
  Eigen::VectorXd lambda = Eigen::VectorXd::Ones(coarse->numConstraints());
  std::map<std::string, double> poses;
  for (int row = 0; row < coarse->numConstraints(); ++row) {
    const ConstraintRowInfo info = coarse->describeConstraint(row, x);
    if (info.component.rfind("GeneralizedForceBounds", 0) == 0)
      lambda[row] = weightAt(info.times.at(0)) * (3 + 2 * info.times.at(0));
    else if (info.component.rfind("PoseAtTime", 0) == 0)
      lambda[row] = poses[info.component + info.quantity] = 7 + row;
  }
  const Eigen::VectorXd none = Eigen::VectorXd::Zero(coarse->numVariables());
  const MultiplierSamples samples = coarse->multiplierSamples(lambda, none, none);
  EXPECT_THROW(coarse->multiplierSamples(lambda.head(3), none, none), Error);

  mesh.splitIntervals({1, 2});  // unequal intervals: the weights differ from the coarse mesh's
  std::unique_ptr<SpacetimeProblem> fine = build();
  fine->setInitialGuess(fine->initialGuess());
  Eigen::VectorXd carried, zL, zU;
  EXPECT_FALSE(fine->initialMultipliers(carried, zL, zU));  // none until set
  fine->setInitialMultipliers(samples);
  ASSERT_TRUE(fine->initialMultipliers(carried, zL, zU));
  ASSERT_EQ(carried.size(), fine->numConstraints());
  EXPECT_EQ(zL.size(), fine->numVariables());
  int bounds = 0;
  for (int row = 0; row < fine->numConstraints(); ++row) {
    const ConstraintRowInfo info = fine->describeConstraint(row, fine->initialGuess());
    if (info.component.rfind("GeneralizedForceBounds", 0) == 0) {
      const double t = info.times.at(0);
      EXPECT_NEAR(carried[row], weightAt(t) * (3 + 2 * t), 1e-12) << "t = " << t;
      ++bounds;
    } else if (info.component.rfind("PoseAtTime", 0) == 0) {
      EXPECT_EQ(carried[row], poses.at(info.component + info.quantity)) << info.quantity;
    } else {
      EXPECT_EQ(carried[row], 0) << constraintRowText(info);
    }
  }
  EXPECT_EQ(bounds, 2 * 6 + 1);  // 6 intervals' nodes and midpoints
  // A new guess drops them: they belonged to the old one.
  fine->setInitialGuess(fine->initialGuess());
  EXPECT_FALSE(fine->initialMultipliers(carried, zL, zU));
}

}  // namespace
}  // namespace spacetime
