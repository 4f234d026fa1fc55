// ContactGuess: the generated guess of a contact schedule (a stance, a flight, a stance).
#include <algorithm>
#include <memory>

#include <gtest/gtest.h>

#include "Core/Constraints/UnactuatedDynamics.h"
#include "Core/Model/Model.h"
#include "Core/Problem/SpacetimeProblem.h"
#include "Plugins/Contact/ContactPhase.h"
#include "Plugins/Objectives/Effort.h"
#include "Plugins/Parameterizations/HermiteSimpsonCollocation.h"

namespace spacetime {
namespace {

constexpr double kTakeoff = 0.4, kTouchdown = 0.8, kEnd = 1.2, kDistance = 0.4;

/// Heel and toe held at x = heelX and heelX + 0.2 during [start, end].
void stance(ContactPhase& c, double start, double end, double heelX) {
  c.markers = std::vector<std::string>{"heel", "toe"};
  c.time_interval = std::vector<double>{start, end};
  c.ground_points = std::vector<double>{heelX, 0, heelX + 0.2, 0};
}

/// The lamp jumping kDistance forward: on the ground, in flight on [kTakeoff, kTouchdown], on the
/// ground again; its generated guess.
struct LampJump {
  LampJump() {
    mesh.num_intervals = 24;
    stance(takeoff, 0, kTakeoff, -0.1);
    stance(landing, kTouchdown, kEnd, kDistance - 0.1);
    SpacetimeProblem::TimeSettings times;
    times.finalTime = kEnd;
    problem = std::make_unique<SpacetimeProblem>(*model, mesh, std::vector<Objective*>{&effort},
                                                 std::vector<Constraint*>{&physics, &takeoff, &landing}, times);
    guess = problem->generateInitialGuess();
  }
  /// q and q' at t on `side`.
  std::pair<Eigen::VectorXd, Eigen::VectorXd> at(double t, Side side) {
    Eigen::VectorXd q, qd, qdd, tau;
    std::vector<MarkerForce> forces;
    problem->motionAt(guess, t, side, q, qd, qdd, tau, forces);
    return {q, qd};
  }
  std::unique_ptr<Model> model = Model::load(std::string(SPACETIME_SOURCE_DIR) + "/Models/luxo.osim");
  HermiteSimpsonCollocation mesh;
  Effort effort;
  UnactuatedDynamics physics;
  ContactPhase takeoff, landing;
  std::unique_ptr<SpacetimeProblem> problem;
  Eigen::VectorXd guess;
};

TEST(ContactGuess, TheFloatingBaseLeavesAndLandsAtRestSoItsSpeedsDoNotJumpAtThePhaseBoundaries) {
  // A speed that jumped at takeoff would be an impulse no contact force balances (a free-fall arc
  // from the stance takes off at g (touchdown - takeoff) / 2 = 1.96 m/s).
  LampJump lamp;
  const int tx = lamp.model->coordinateIndex("base_tx"), ty = lamp.model->coordinateIndex("base_ty");
  for (double t : {kTakeoff, kTouchdown}) {
    const Eigen::VectorXd before = lamp.at(t, Side::Before).second, after = lamp.at(t, Side::After).second;
    for (int i : {tx, ty}) {
      EXPECT_NEAR(after[i], before[i], 1e-9) << lamp.model->coordinates()[i].name << " at t = " << t;
      EXPECT_LT(std::abs(after[i]), 0.1) << lamp.model->coordinates()[i].name << " at t = " << t;  // the mesh's fit of 0
    }
  }
  // It moves the distance between the two stances' ground points.
  EXPECT_NEAR(lamp.at(kEnd, Side::Before).first[tx] - lamp.at(0, Side::After).first[tx], kDistance, 1e-6);
}

TEST(ContactGuess, TheFloatingBaseRisesAsHighAsAFreeFallArcOfTheFlight) {
  LampJump lamp;
  const int ty = lamp.model->coordinateIndex("base_ty");
  const double ground = lamp.at(kTakeoff, Side::Before).first[ty];
  double apex = ground;
  for (int k = 0; k <= 100; ++k)
    apex = std::max(apex, lamp.at(kTakeoff + (kTouchdown - kTakeoff) * k / 100.0, Side::After).first[ty]);
  const double flight = kTouchdown - kTakeoff;
  EXPECT_NEAR(apex - ground, 9.81 * flight * flight / 8, 0.01);  // 0.196 m
  EXPECT_NEAR(lamp.at(kTouchdown, Side::After).first[ty], ground, 1e-6);
}

}  // namespace
}  // namespace spacetime
