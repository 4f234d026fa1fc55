// Specification of Model: kinematics and dynamics of the shipped models against closed-form
// formulas and finite differences, in OpenSim's coordinate order.
#include "Core/Model/Model.h"

#include <cmath>
#include <random>
#include <thread>

#include <Eigen/Geometry>
#include <Simbody.h>
#include <gtest/gtest.h>

#include "Core/Common/Error.h"
#include "Core/Model/ModelTesting.h"
#include "Tests/Core/Model/ModelTestSupport.h"

namespace spacetime {
namespace {

using test::kG;
using test::kTol;
using test::randomVector;
using test::shippedModel;

// ---------- closed forms: the point-mass two-link arm, m1 = m2 = 1, L1 = L2 = 1 ----------
// Angles from +x, q2 relative to link 1, gravity -g y.

Eigen::Matrix2d twoLinkMassMatrix(const Eigen::Vector2d& q) {
  const double m1 = 1, m2 = 1, l1 = 1, l2 = 1, c2 = std::cos(q[1]);
  Eigen::Matrix2d M;
  M(0, 0) = m1 * l1 * l1 + m2 * (l1 * l1 + l2 * l2 + 2 * l1 * l2 * c2);
  M(0, 1) = M(1, 0) = m2 * (l2 * l2 + l1 * l2 * c2);
  M(1, 1) = m2 * l2 * l2;
  return M;
}

Eigen::Vector2d twoLinkInverseDynamics(const Eigen::Vector2d& q, const Eigen::Vector2d& qd,
                                       const Eigen::Vector2d& qdd) {
  const double m1 = 1, m2 = 1, l1 = 1, l2 = 1;
  const double s2 = std::sin(q[1]), c1 = std::cos(q[0]), c12 = std::cos(q[0] + q[1]);
  const Eigen::Vector2d coriolis(-m2 * l1 * l2 * s2 * (2 * qd[0] * qd[1] + qd[1] * qd[1]),
                                 m2 * l1 * l2 * s2 * qd[0] * qd[0]);
  // dV/dq with V = m1 g y1 + m2 g y2, y1 = l1 s1, y2 = l1 s1 + l2 s12.
  const Eigen::Vector2d gravity((m1 + m2) * kG * l1 * c1 + m2 * kG * l2 * c12, m2 * kG * l2 * c12);
  return twoLinkMassMatrix(q) * qdd + coriolis + gravity;
}

Eigen::Vector3d twoLinkTip(const Eigen::Vector2d& q) {
  return {std::cos(q[0]) + std::cos(q[0] + q[1]), std::sin(q[0]) + std::sin(q[0] + q[1]), 0};
}

Eigen::MatrixXd twoLinkTipJacobian(const Eigen::Vector2d& q) {
  const double s1 = std::sin(q[0]), c1 = std::cos(q[0]);
  const double s12 = std::sin(q[0] + q[1]), c12 = std::cos(q[0] + q[1]);
  Eigen::MatrixXd J(3, 2);
  J << -s1 - s12, -s12, c1 + c12, c12, 0, 0;
  return J;
}

class DoublePendulum : public ::testing::Test {
 protected:
  void SetUp() override {
    model = Model::load(shippedModel("double_pendulum.osim"));
    data = model->createData();
  }
  std::unique_ptr<Model> model;
  std::unique_ptr<ModelData> data;
  std::mt19937 rng{42};
};

TEST_F(DoublePendulum, MassMatrixEqualsClosedFormAtRandomStates) {
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = randomVector(rng, 2, M_PI);
    Eigen::MatrixXd M;
    model->massMatrix(*data, q, M);
    ASSERT_EQ(M.rows(), 2);
    ASSERT_EQ(M.cols(), 2);
    EXPECT_LT((M - twoLinkMassMatrix(q)).cwiseAbs().maxCoeff(), kTol) << "q = " << q.transpose();
  }
}

TEST_F(DoublePendulum, InverseDynamicsEqualsClosedFormAtRandomStates) {
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = randomVector(rng, 2, M_PI);
    const Eigen::VectorXd qd = randomVector(rng, 2, 3);
    const Eigen::VectorXd qdd = randomVector(rng, 2, 10);
    Eigen::VectorXd tau;
    model->inverseDynamics(*data, q, qd, qdd, {}, tau);
    ASSERT_EQ(tau.size(), 2);
    EXPECT_LT((tau - twoLinkInverseDynamics(q, qd, qdd)).cwiseAbs().maxCoeff(), kTol)
        << "q = " << q.transpose() << ", qd = " << qd.transpose() << ", qdd = " << qdd.transpose();
  }
}

TEST_F(DoublePendulum, HangingAtRestNeedsNoTorque) {
  Eigen::VectorXd tau;
  model->inverseDynamics(*data, Eigen::Vector2d(-M_PI / 2, 0), Eigen::Vector2d::Zero(),
                         Eigen::Vector2d::Zero(), {}, tau);
  EXPECT_LT(tau.cwiseAbs().maxCoeff(), kTol);
  // Horizontal arm: the shoulder holds both masses (1 m and 2 m away), the elbow one (1 m away).
  model->inverseDynamics(*data, Eigen::Vector2d(0, 0), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(),
                         {}, tau);
  EXPECT_NEAR(tau[0], 3 * kG, kTol);
  EXPECT_NEAR(tau[1], kG, kTol);
}

TEST_F(DoublePendulum, MarkerPositionsAreTheLinkEnds) {
  const int elbow = model->markerIndex("elbow_point");
  const int tip = model->markerIndex("tip");
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = randomVector(rng, 2, M_PI);
    const Eigen::Vector3d e(std::cos(q[0]), std::sin(q[0]), 0);
    EXPECT_LT((model->markerPosition(*data, q, elbow) - e).norm(), kTol);
    EXPECT_LT((model->markerPosition(*data, q, tip) - twoLinkTip(q)).norm(), kTol);
  }
}

TEST_F(DoublePendulum, MarkerJacobianEqualsClosedFormAndFiniteDifferences) {
  const int tip = model->markerIndex("tip");
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = randomVector(rng, 2, M_PI);
    Eigen::MatrixXd J;
    model->markerJacobian(*data, q, tip, J);
    ASSERT_EQ(J.rows(), 3);
    ASSERT_EQ(J.cols(), 2);
    EXPECT_LT((J - twoLinkTipJacobian(q)).cwiseAbs().maxCoeff(), kTol);
    const double h = 1e-6;
    for (int k = 0; k < 2; ++k) {
      Eigen::VectorXd qp = q, qm = q;
      qp[k] += h;
      qm[k] -= h;
      const Eigen::Vector3d fd =
          (model->markerPosition(*data, qp, tip) - model->markerPosition(*data, qm, tip)) / (2 * h);
      EXPECT_LT((J.col(k) - fd).norm(), 1e-8);
    }
  }
}

TEST_F(DoublePendulum, MarkerVelocityIsJacobianTimesSpeeds) {
  const int tip = model->markerIndex("tip");
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = randomVector(rng, 2, M_PI);
    const Eigen::VectorXd qd = randomVector(rng, 2, 3);
    EXPECT_LT((model->markerVelocity(*data, q, qd, tip) - twoLinkTipJacobian(q) * qd).norm(), kTol);
    // Finite difference along the motion q + t qd.
    const double h = 1e-6;
    const Eigen::Vector3d fd =
        (model->markerPosition(*data, q + h * qd, tip) - model->markerPosition(*data, q - h * qd, tip)) /
        (2 * h);
    EXPECT_LT((model->markerVelocity(*data, q, qd, tip) - fd).norm(), 1e-8);
  }
}

TEST_F(DoublePendulum, MarkerForcesEnterAsMinusJacobianTransposeTimesForce) {
  const int tip = model->markerIndex("tip");
  const int elbow = model->markerIndex("elbow_point");
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = randomVector(rng, 2, M_PI);
    const Eigen::VectorXd qd = randomVector(rng, 2, 3);
    const Eigen::VectorXd qdd = randomVector(rng, 2, 10);
    const Eigen::Vector3d fTip(randomVector(rng, 3, 20)), fElbow(randomVector(rng, 3, 20));
    Eigen::VectorXd tau0, tau;
    model->inverseDynamics(*data, q, qd, qdd, {}, tau0);
    model->inverseDynamics(*data, q, qd, qdd, {{tip, fTip}, {elbow, fElbow}}, tau);
    Eigen::MatrixXd Jt, Je;
    model->markerJacobian(*data, q, tip, Jt);
    model->markerJacobian(*data, q, elbow, Je);
    const Eigen::VectorXd expected = tau0 - Jt.transpose() * fTip - Je.transpose() * fElbow;
    EXPECT_LT((tau - expected).cwiseAbs().maxCoeff(), 1e-9);
  }
}

TEST_F(DoublePendulum, ForwardDynamicsInvertsInverseDynamics) {
  const int tip = model->markerIndex("tip");
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = randomVector(rng, 2, M_PI);
    const Eigen::VectorXd qd = randomVector(rng, 2, 3);
    const Eigen::VectorXd qdd = randomVector(rng, 2, 10);
    const std::vector<MarkerForce> forces = {{tip, Eigen::Vector3d(randomVector(rng, 3, 20))}};
    Eigen::VectorXd tau, qddBack;
    model->inverseDynamics(*data, q, qd, qdd, forces, tau);
    model->forwardDynamics(*data, q, qd, tau, forces, qddBack);
    EXPECT_LT((qddBack - qdd).cwiseAbs().maxCoeff(), 1e-9);
  }
}

TEST_F(DoublePendulum, BodyPosesFollowTheLinks) {
  ASSERT_EQ(model->bodyNames(), (std::vector<std::string>{"link1", "link2"}));
  const Eigen::Vector2d q(0.3, -0.8);
  Eigen::Vector3d p;
  Eigen::Matrix3d R;
  model->bodyPose(*data, q, 1, p, R);
  EXPECT_LT((p - twoLinkTip(q)).norm(), kTol);
  const Eigen::Matrix3d Rz =
      Eigen::AngleAxisd(q[0] + q[1], Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_LT((R - Rz).cwiseAbs().maxCoeff(), kTol);
  EXPECT_THROW(model->bodyPose(*data, q, 2, p, R), Error);
}

TEST_F(DoublePendulum, CoordinatesAreReadWithNamesPathsRangesAndActuation) {
  ASSERT_EQ(model->name(), "double_pendulum");
  ASSERT_EQ(model->numCoordinates(), 2);
  const auto& c = model->coordinates();
  EXPECT_EQ(c[0].name, "q1");
  EXPECT_EQ(c[0].joint, "shoulder");
  EXPECT_EQ(c[0].path, "/jointset/shoulder/q1");
  EXPECT_EQ(c[1].path, "/jointset/elbow/q2");
  EXPECT_DOUBLE_EQ(c[0].defaultValue, -M_PI / 2);
  EXPECT_DOUBLE_EQ(c[1].defaultValue, 0);
  EXPECT_DOUBLE_EQ(c[0].rangeMin, -2 * M_PI);
  EXPECT_DOUBLE_EQ(c[0].rangeMax, 2 * M_PI);
  for (const auto& coordinate : c) {
    EXPECT_TRUE(coordinate.rotational);
    EXPECT_TRUE(coordinate.actuated);
    EXPECT_DOUBLE_EQ(coordinate.optimalForce, 1);
    EXPECT_EQ(coordinate.minControl, -INFINITY);
    EXPECT_EQ(coordinate.maxControl, INFINITY);
  }
  EXPECT_EQ(c[0].actuator, "tau1");
  EXPECT_EQ(c[1].actuator, "tau2");
  EXPECT_EQ(model->gravity(), Eigen::Vector3d(0, -kG, 0));
}

TEST_F(DoublePendulum, LooksUpCoordinatesAndMarkersByNameOrPath) {
  EXPECT_EQ(model->coordinateIndex("q2"), 1);
  EXPECT_EQ(model->coordinateIndex("/jointset/shoulder/q1"), 0);
  try {
    model->coordinateIndex("q3");
    FAIL() << "expected Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean"), std::string::npos) << e.what();
  }
  EXPECT_EQ(model->markerIndex("tip"), 1);
  try {
    model->markerIndex("tipp");
    FAIL() << "expected Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'tip'"), std::string::npos) << e.what();
  }
}

TEST_F(DoublePendulum, DefaultStateHoldsTheDefaultValues) {
  const SimTK::State& s = ModelTesting::system(*model).getDefaultState();
  EXPECT_DOUBLE_EQ(s.getQ()[ModelTesting::simbodyQIndex(*model, 0)], -M_PI / 2);
  EXPECT_DOUBLE_EQ(s.getQ()[ModelTesting::simbodyQIndex(*model, 1)], 0);
}

TEST_F(DoublePendulum, RejectsWrongSizesAndForeignData) {
  Eigen::VectorXd tau;
  EXPECT_THROW(model->inverseDynamics(*data, Eigen::VectorXd::Zero(3), Eigen::Vector2d::Zero(),
                                      Eigen::Vector2d::Zero(), {}, tau),
               Error);
  EXPECT_THROW(model->inverseDynamics(*data, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(),
                                      Eigen::Vector2d::Zero(), {{5, Eigen::Vector3d::Zero()}}, tau),
               Error);
  EXPECT_THROW(model->markerPosition(*data, Eigen::Vector2d::Zero(), 7), Error);
  const auto other = Model::load(shippedModel("double_pendulum.osim"));
  EXPECT_THROW(other->markerPosition(*data, Eigen::Vector2d::Zero(), 0), Error);
}

TEST_F(DoublePendulum, TheVelocityCurvatureRejectsWrongSizesAndForeignData) {
  Eigen::MatrixXd K2;
  EXPECT_THROW(model->inverseDynamicsVelocityCurvature(*data, Eigen::VectorXd::Zero(3), Eigen::Vector2d::Ones(), K2),
               Error);
  EXPECT_THROW(model->inverseDynamicsVelocityCurvature(*data, Eigen::Vector2d::Zero(), Eigen::VectorXd::Ones(1), K2),
               Error);
  const auto other = Model::load(shippedModel("double_pendulum.osim"));
  EXPECT_THROW(other->inverseDynamicsVelocityCurvature(*data, Eigen::Vector2d::Zero(), Eigen::Vector2d::Ones(), K2),
               Error);
  model->inverseDynamicsVelocityCurvature(*data, Eigen::Vector2d::Zero(), Eigen::Vector2d::Ones(), K2);
  EXPECT_EQ(K2.rows(), 2);
}

TEST_F(DoublePendulum, ConcurrentQueriesWithSeparateDataAgreeWithSerialOnes) {
  std::vector<Eigen::VectorXd> qs, qds, qdds;
  for (int i = 0; i < 200; ++i) {
    qs.push_back(randomVector(rng, 2, M_PI));
    qds.push_back(randomVector(rng, 2, 3));
    qdds.push_back(randomVector(rng, 2, 10));
  }
  std::vector<Eigen::VectorXd> serial(qs.size()), parallel(qs.size());
  for (size_t i = 0; i < qs.size(); ++i) model->inverseDynamics(*data, qs[i], qds[i], qdds[i], {}, serial[i]);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      auto own = model->createData();
      for (int repeat = 0; repeat < 20; ++repeat)
        for (size_t i = t; i < qs.size(); i += 4)
          model->inverseDynamics(*own, qs[i], qds[i], qdds[i], {}, parallel[i]);
    });
  }
  for (auto& thread : threads) thread.join();
  for (size_t i = 0; i < qs.size(); ++i) EXPECT_EQ(serial[i], parallel[i]) << i;
}

// ---------- the other shipped models ----------

TEST(Particle, InverseDynamicsIsMassTimesAccelerationPlusWeight) {
  const auto model = Model::load(shippedModel("particle.osim"));
  auto data = model->createData();
  ASSERT_EQ(model->numCoordinates(), 2);
  EXPECT_EQ(model->coordinates()[0].path, "/jointset/tx_joint/tx");
  EXPECT_EQ(model->coordinates()[1].path, "/jointset/ty_joint/ty");
  EXPECT_EQ(model->coordinates()[0].actuator, "jet_x");
  EXPECT_EQ(model->coordinates()[1].actuator, "jet_y");
  EXPECT_FALSE(model->coordinates()[0].rotational);
  EXPECT_FALSE(model->coordinates()[1].rotational);
  std::mt19937 rng(7);
  const double m = 1;
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = randomVector(rng, 2, 5);
    const Eigen::VectorXd qd = randomVector(rng, 2, 5);
    const Eigen::VectorXd qdd = randomVector(rng, 2, 10);
    Eigen::VectorXd tau;
    model->inverseDynamics(*data, q, qd, qdd, {}, tau);
    EXPECT_LT((tau - (m * qdd + Eigen::Vector2d(0, m * kG))).cwiseAbs().maxCoeff(), kTol);
    // The particle is where the coordinates say, and moves with them.
    const int point = model->markerIndex("particle_point");
    EXPECT_LT((model->markerPosition(*data, q, point) - Eigen::Vector3d(q[0], q[1], 0)).norm(), kTol);
    EXPECT_LT((model->markerVelocity(*data, q, qd, point) - Eigen::Vector3d(qd[0], qd[1], 0)).norm(), kTol);
    Eigen::MatrixXd J;
    model->markerJacobian(*data, q, point, J);
    Eigen::MatrixXd expectedJ = Eigen::MatrixXd::Zero(3, 2);
    expectedJ(0, 0) = expectedJ(1, 1) = 1;
    EXPECT_LT((J - expectedJ).cwiseAbs().maxCoeff(), kTol);
    // The massless carriage does not stop forward dynamics.
    Eigen::VectorXd qddBack;
    model->forwardDynamics(*data, q, qd, tau, {}, qddBack);
    EXPECT_LT((qddBack - qdd).cwiseAbs().maxCoeff(), 1e-9);
    // A ground reaction pushing up with the particle's weight lets it hover without jets.
    model->inverseDynamics(*data, q, qd, Eigen::Vector2d::Zero(),
                           {{point, Eigen::Vector3d(0, m * kG, 0)}}, tau);
    EXPECT_LT(tau.cwiseAbs().maxCoeff(), kTol);
  }
}

TEST(Pendulum, InverseDynamicsEqualsClosedForm) {
  const auto model = Model::load(shippedModel("pendulum.osim"));
  auto data = model->createData();
  ASSERT_EQ(model->numCoordinates(), 1);
  EXPECT_EQ(model->coordinates()[0].path, "/jointset/pin/q");
  EXPECT_EQ(model->coordinates()[0].actuator, "tau");
  EXPECT_DOUBLE_EQ(model->coordinates()[0].defaultValue, -M_PI / 2);
  std::mt19937 rng(3);
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = randomVector(rng, 1, M_PI);
    const Eigen::VectorXd qd = randomVector(rng, 1, 3);
    const Eigen::VectorXd qdd = randomVector(rng, 1, 10);
    Eigen::VectorXd tau;
    model->inverseDynamics(*data, q, qd, qdd, {}, tau);
    EXPECT_NEAR(tau[0], qdd[0] + kG * std::cos(q[0]), kTol);
    const Eigen::Vector3d tip(std::cos(q[0]), std::sin(q[0]), 0);
    EXPECT_LT((model->markerPosition(*data, q, model->markerIndex("tip")) - tip).norm(), kTol);
  }
}

TEST(SlidingMass, InverseDynamicsIsTwoTimesAccelerationWithoutGravity) {
  const auto model = Model::load(shippedModel("sliding_mass.osim"));
  auto data = model->createData();
  ASSERT_EQ(model->numCoordinates(), 1);
  EXPECT_EQ(model->coordinates()[0].path, "/jointset/slider/x");
  EXPECT_EQ(model->coordinates()[0].actuator, "F");
  EXPECT_FALSE(model->coordinates()[0].rotational);
  EXPECT_EQ(model->gravity(), Eigen::Vector3d::Zero());
  Eigen::VectorXd tau;
  model->inverseDynamics(*data, Eigen::VectorXd::Constant(1, 0.4), Eigen::VectorXd::Constant(1, -1.5),
                         Eigen::VectorXd::Constant(1, 3.0), {}, tau);
  EXPECT_NEAR(tau[0], 2 * 3.0, kTol);
  Eigen::MatrixXd M;
  model->massMatrix(*data, Eigen::VectorXd::Zero(1), M);
  EXPECT_NEAR(M(0, 0), 2, kTol);
}

TEST(Block, GravityIsPerpendicularToTheSlider) {
  const auto model = Model::load(shippedModel("block.osim"));
  auto data = model->createData();
  ASSERT_EQ(model->numCoordinates(), 1);
  EXPECT_EQ(model->coordinates()[0].name, "x");
  EXPECT_EQ(model->coordinates()[0].actuator, "F");
  EXPECT_EQ(model->gravity(), Eigen::Vector3d(0, -kG, 0));
  Eigen::VectorXd tau;
  model->inverseDynamics(*data, Eigen::VectorXd::Constant(1, 0.4), Eigen::VectorXd::Constant(1, -1.5),
                         Eigen::VectorXd::Constant(1, 3.0), {}, tau);
  EXPECT_NEAR(tau[0], 3.0, kTol);
}

// ---------- models written inline ----------

TEST(PlanarModel, CoordinatesAreRotationThenTranslationsInTheParentFrame) {
  using namespace test;
  // A 2 kg disk with Izz = 0.5 about its center (at the body origin) on a PlanarJoint.
  const std::string text = osimDocument(
      osimBody("disk", "2", "0.25 0.25 0.5 0 0 0"),
      osimJoint("PlanarJoint", "planar", "/ground", "/bodyset/disk",
                osimCoordinate("rz") + osimCoordinate("tx") + osimCoordinate("ty")),
      "", "<Marker name=\"rim\">\n<socket_parent_frame>/bodyset/disk</socket_parent_frame>\n"
          "<location>0.5 0 0</location>\n</Marker>\n");
  const auto model = Model::load(writeTempFile("planar.osim", text));
  auto data = model->createData();
  ASSERT_EQ(model->numCoordinates(), 3);
  EXPECT_EQ(model->coordinates()[0].name, "rz");
  EXPECT_TRUE(model->coordinates()[0].rotational);
  EXPECT_EQ(model->coordinates()[1].name, "tx");
  EXPECT_FALSE(model->coordinates()[1].rotational);
  EXPECT_EQ(model->coordinates()[2].name, "ty");
  EXPECT_FALSE(model->coordinates()[2].rotational);
  const Eigen::Vector3d q(0.7, 1.5, -2.0);
  Eigen::Vector3d p;
  Eigen::Matrix3d R;
  model->bodyPose(*data, q, 0, p, R);
  EXPECT_LT((p - Eigen::Vector3d(1.5, -2.0, 0)).norm(), kTol);
  EXPECT_LT((R - Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix()).cwiseAbs().maxCoeff(), kTol);
  const Eigen::Vector3d rim(1.5 + 0.5 * std::cos(0.7), -2.0 + 0.5 * std::sin(0.7), 0);
  EXPECT_LT((model->markerPosition(*data, q, 0) - rim).norm(), kTol);
  const Eigen::Vector3d qdd(0.3, -1.0, 4.0);
  Eigen::VectorXd tau;
  model->inverseDynamics(*data, q, Eigen::Vector3d(2.0, 1.0, -1.0), qdd, {}, tau);
  EXPECT_LT((tau - Eigen::Vector3d(0.5 * 0.3, 2 * -1.0, 2 * (4.0 + kG))).cwiseAbs().maxCoeff(), kTol);
}

TEST(InlineModel, JointsInAnyFileOrderKeepTheFileOrderForCoordinates) {
  using namespace test;
  // The elbow (child of link1) is listed before the shoulder that connects link1 to ground.
  const std::string text = osimDocument(
      osimBody("link1") + osimBody("link2"),
      osimJoint("PinJoint", "elbow", "/bodyset/link1", "/bodyset/link2", osimCoordinate("q2"), "0 0 0", "-1 0 0") +
          osimJoint("PinJoint", "shoulder", "/ground", "/bodyset/link1", osimCoordinate("q1"), "0 0 0", "-1 0 0"),
      "", "<Marker name=\"tip\">\n<socket_parent_frame>/bodyset/link2</socket_parent_frame>\n"
          "<location>0 0 0</location>\n</Marker>\n");
  const auto model = Model::load(writeTempFile("reversed.osim", text));
  auto data = model->createData();
  ASSERT_EQ(model->numCoordinates(), 2);
  EXPECT_EQ(model->coordinates()[0].name, "q2");
  EXPECT_EQ(model->coordinates()[1].name, "q1");
  const Eigen::Vector2d q21(0.4, 1.1);  // (q2, q1)
  const Eigen::Vector2d q12(1.1, 0.4);
  EXPECT_LT((model->markerPosition(*data, q21, 0) - twoLinkTip(q12)).norm(), kTol);
  Eigen::MatrixXd M;
  model->massMatrix(*data, q21, M);
  const Eigen::Matrix2d expected = twoLinkMassMatrix(q12);
  EXPECT_NEAR(M(0, 0), expected(1, 1), kTol);
  EXPECT_NEAR(M(1, 1), expected(0, 0), kTol);
  EXPECT_NEAR(M(0, 1), expected(0, 1), kTol);
}

TEST(InlineModel, WeldedBodyMassAndOffsetFramesWithOrientation) {
  using namespace test;
  // A slider whose frame on ground is turned +90 deg about z (so it moves along +y), carrying a
  // 1 kg cart to which a 3 kg weight is welded 2 m further along ground +x.
  const std::string text = osimDocument(
      osimBody("cart") + osimBody("weight", "3"),
      osimJoint("SliderJoint", "lift", "/ground", "/bodyset/cart", osimCoordinate("h"), "0 0 0", "0 0 0",
                "0 0 1.5707963267948966", "0 0 1.5707963267948966") +
          osimJoint("WeldJoint", "glue", "/bodyset/cart", "/bodyset/weight", "", "2 0 0"),
      "", "<Marker name=\"w\">\n<socket_parent_frame>/bodyset/weight</socket_parent_frame>\n"
          "<location>0 0 0</location>\n</Marker>\n");
  const auto model = Model::load(writeTempFile("welded.osim", text));
  auto data = model->createData();
  ASSERT_EQ(model->numCoordinates(), 1);
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(1, 0.25);
  EXPECT_LT((model->markerPosition(*data, q, 0) - Eigen::Vector3d(2, 0.25, 0)).norm(), kTol);
  Eigen::VectorXd tau;
  model->inverseDynamics(*data, q, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Constant(1, 1.0), {}, tau);
  EXPECT_NEAR(tau[0], 4 * (1.0 + kG), kTol);
}

TEST(InlineModel, MasslessLeafBodyMakesForwardDynamicsThrowError) {
  using namespace test;
  // A massless body at the end of a chain has no inertia to accelerate: Simbody cannot solve.
  const std::string text = osimDocument(
      osimBody("ghost", "0"),
      osimJoint("PinJoint", "pin", "/ground", "/bodyset/ghost", osimCoordinate("q")));
  const auto model = Model::load(writeTempFile("ghost.osim", text));
  auto data = model->createData();
  Eigen::VectorXd tau, qdd;
  model->inverseDynamics(*data, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1),
                         Eigen::VectorXd::Constant(1, 1.0), {}, tau);
  EXPECT_NEAR(tau[0], 0, kTol);
  EXPECT_THROW(model->forwardDynamics(*data, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1),
                                      Eigen::VectorXd::Constant(1, 1.0), {}, qdd),
               Error);
}

}  // namespace
}  // namespace spacetime
