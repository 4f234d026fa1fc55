// Specification: the physical soundness figures of summary.json, on motions made by hand where
// the answer is known: the Luxo lamp standing still on heel and toe, then the same with a base
// sunk into the ground, a sideways push and a missing force.
#include <cmath>
#include <optional>

#include <gtest/gtest.h>

#include "Core/Model/Model.h"
#include "Core/Verification/PhysicalSoundness.h"

namespace spacetime {
namespace {

struct Standing {
  std::unique_ptr<Model> model = Model::load(std::string(SPACETIME_SOURCE_DIR) + "/Models/luxo.osim");
  double sink = 0;       // base height below the ground (m)
  double push = 0;       // tangential force at the heel (N)
  bool dropToe = false;  // leave out the toe's force
  std::optional<Eigen::Vector3d> toeForce;  // the toe's force when given (then not in balance)
  SolutionMotion motion() {
    SolutionMotion m;
    m.initialTime = 0;
    m.finalTime = 1;
    m.evaluate = [this](double, Side, MotionSample& out) {
      out.q = Eigen::VectorXd(6);
      out.q << 0, 0, -sink, 1.0, 1.6, -2.6;
      out.qd = out.qdd = Eigen::VectorXd::Zero(6);
      // Heel and toe share the weight so that the base's moment balances: solve the two normal
      // forces from the static equilibrium (tau at the unactuated coordinates zero).
      const double weight = model->totalMass() * 9.81;
      auto data = model->createData();
      const double xc = 0.0100;  // the whole mass centre's x over the base (luxo.osim)
      const double heel = weight * (0.1 - xc) / 0.2;
      out.markerForces = {{model->markerIndex("heel"), Eigen::Vector3d(push, heel, 0)}};
      const Eigen::Vector3d toe = toeForce.value_or(Eigen::Vector3d(0, weight - heel, 0));
      if (!dropToe) out.markerForces.push_back({model->markerIndex("toe"), toe});
      model->inverseDynamics(*data, out.q, out.qd, out.qdd, out.markerForces, out.tau);
    };
    return m;
  }
};

TEST(PhysicalSoundness, TheLampStandingStillIsSound) {
  Standing s;
  const PhysicalSoundness r = assessPhysicalSoundness(*s.model, s.motion(), {s.model->markerIndex("head")}, {}, 0.1);
  EXPECT_EQ(r.samples, 11);
  EXPECT_TRUE(r.hasContact);
  EXPECT_LT(r.maxUnactuatedResidual, 1e-3);  // the mass centre's x is given to 1e-4 m
  EXPECT_NEAR(r.minNormalForce, s.model->totalMass() * 9.81 * 0.09 / 0.2, 1e-9);
  EXPECT_EQ(r.maxFrictionConeRatio, 0);
  EXPECT_EQ(r.maxPenetration, 0);
}

TEST(PhysicalSoundness, PenetrationPushAndMissingForceShow) {
  Standing sunk;
  sunk.sink = 0.002;
  PhysicalSoundness r = assessPhysicalSoundness(*sunk.model, sunk.motion(), {}, {}, 0.1);
  EXPECT_NEAR(r.maxPenetration, 0.002, 1e-12);  // heel and toe: markers carrying force are watched
  EXPECT_TRUE(r.penetratingMarker == "heel" || r.penetratingMarker == "toe");

  Standing pushed;
  pushed.push = 2.0;
  r = assessPhysicalSoundness(*pushed.model, pushed.motion(), {}, {}, 0.1);
  const double heel = pushed.model->totalMass() * 9.81 * 0.09 / 0.2;
  EXPECT_NEAR(r.maxFrictionConeRatio, 2.0 / heel, 1e-12);
  EXPECT_NEAR(r.maxUnactuatedResidual, 2.0, 1e-3);  // the base_tx residual is the push itself
  EXPECT_EQ(r.residualCoordinate, "/jointset/base_joint/base_tx");

  Standing dropped;
  dropped.dropToe = true;
  r = assessPhysicalSoundness(*dropped.model, dropped.motion(), {}, {}, 0.1);
  EXPECT_GT(r.maxUnactuatedResidual, 5.0);  // the toe's share of the weight is missing
}

TEST(PhysicalSoundness, TheConeRatioLeavesOutNormalForcesAtTheSolversTolerance) {
  // A toe lifting off: F_n = 1e-6 N with |F_t| = 1e-8 N more than mu F_n (the cone met to
  // Ipopt's tolerance) would read as a ratio of 0.81; from 1e-4 N on the ratio counts.
  Standing lifting;
  lifting.toeForce = Eigen::Vector3d(0.8e-6 + 1e-8, 1e-6, 0);
  PhysicalSoundness r = assessPhysicalSoundness(*lifting.model, lifting.motion(), {}, {}, 0.1);
  EXPECT_EQ(r.maxFrictionConeRatio, 0);
  EXPECT_NEAR(r.minNormalForce, 1e-6, 1e-15);
  Standing sliding;
  sliding.toeForce = Eigen::Vector3d(0.9e-3, 1e-3, 0);
  r = assessPhysicalSoundness(*sliding.model, sliding.motion(), {}, {}, 0.1);
  EXPECT_NEAR(r.maxFrictionConeRatio, 0.9, 1e-12);
}

TEST(PhysicalSoundness, AForceOutsideItsMarkersConeShowsByHowMuchAndWhere) {
  // The toe pushed sideways at 0.9 F_n: outside a cone of mu 0.8 by 0.1, inside one of 1.
  Standing sliding;
  const int toe = sliding.model->markerIndex("toe");
  sliding.toeForce = Eigen::Vector3d(0.9, 1.0, 0);
  PhysicalSoundness r = assessPhysicalSoundness(*sliding.model, sliding.motion(), {}, {{toe, 0.8}}, 0.1);
  EXPECT_NEAR(r.maxFrictionConeExcess, 0.1, 1e-12);
  EXPECT_EQ(r.frictionMarker, "toe");
  r = assessPhysicalSoundness(*sliding.model, sliding.motion(), {}, {{toe, 1.0}}, 0.1);
  EXPECT_NEAR(r.maxFrictionConeExcess, -0.1, 1e-12);
  // No coefficient, no comparison.
  r = assessPhysicalSoundness(*sliding.model, sliding.motion(), {}, {}, 0.1);
  EXPECT_FALSE(std::isfinite(r.maxFrictionConeExcess));
}

}  // namespace
}  // namespace spacetime
