// MarkerHeightBound: markers at or above a height during an interval (a hurdle).
#include <gtest/gtest.h>

#include "Core/Model/Model.h"
#include "Plugins/Constraints/MarkerHeightBound.h"

namespace spacetime {
namespace {

TEST(MarkerHeightBound, RowsAreTheMarkersHeightsBoundedBelowDuringTheInterval) {
  auto model = Model::load(std::string(SPACETIME_SOURCE_DIR) + "/Models/luxo.osim");
  MarkerHeightBound hurdle;
  hurdle.markers = std::vector<std::string>{"head"};
  hurdle.time_interval = std::vector<double>{0.56, 0.64};
  hurdle.min_height = 0.6;
  hurdle.initialize(ProblemInfo{*model, 0, 1.2, false});
  EXPECT_FALSE(hurdle.appliesAt(0.5, Side::Either));
  EXPECT_TRUE(hurdle.appliesAt(0.6, Side::Either));
  Eigen::VectorXd lower, upper;
  hurdle.bounds(lower, upper);
  EXPECT_EQ(lower[0], 0.6);
  EXPECT_TRUE(std::isinf(upper[0]));
  auto data = model->createData();
  Eigen::VectorXd q(6), zero = Eigen::VectorXd::Zero(6);
  q << 0, 0, 0.2, 1.0, 1.6, -2.6;
  Eigen::VectorXd v(1);
  hurdle.evaluate(PointState{0.6, q, zero, zero, zero, *model, *data}, v);
  EXPECT_NEAR(v[0], 0.2 + 0.4271, 1e-4);  // the crouch's head height (luxo.osim) lifted by 0.2
  PointJacobian J;
  hurdle.jacobian(PointState{0.6, q, zero, zero, zero, *model, *data}, J);
  EXPECT_NEAR(J.q(0, 2), 1.0, 1e-12);  // d height / d base_ty
}

TEST(MarkerHeightBound, AnIntervalOutsideTheProblemIsAnInputError) {
  auto model = Model::load(std::string(SPACETIME_SOURCE_DIR) + "/Models/luxo.osim");
  MarkerHeightBound hurdle;
  hurdle.markers = std::vector<std::string>{"head"};
  hurdle.time_interval = std::vector<double>{0.5, 2.0};
  EXPECT_THROW(hurdle.initialize(ProblemInfo{*model, 0, 1.2, false}), InputError);
}

}  // namespace
}  // namespace spacetime
