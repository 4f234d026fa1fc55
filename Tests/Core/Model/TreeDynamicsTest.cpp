// Specification of TreeDynamics: the rigid-body tree's inverse dynamics (recursive Newton-Euler)
// and mass matrix (composite rigid body algorithm) equal Simbody's for the same model, at random
// states with random marker forces, for every shipped model, the conventions model and a
// branching tree written here.
#include "Core/Model/TreeDynamics.h"

#include <algorithm>
#include <filesystem>
#include <random>

#include <Eigen/Cholesky>
#include <gtest/gtest.h>

#include "Core/Common/Error.h"
#include "Core/Model/Model.h"
#include "Core/Model/ModelDescription.h"
#include "Core/Model/ModelTesting.h"
#include "Core/Model/ModelTopology.h"
#include "Core/Model/OsimReader.h"
#include "Tests/Core/Model/ModelTestSupport.h"

namespace spacetime {
namespace {

constexpr double kRelTol = 1e-10;

using test::randomVector;

/// A tree with branches and every joint kind off the main line: a platform welded to ground
/// (rotated), two branches from it (a pin and a planar joint), a slider and a massless body
/// (Simbody wants no inertia then) on the pin's body, a weld at the end of the slider, a planar joint
/// on the massless body; joints out of topological order; markers on ground, on the welded
/// platform and on most bodies; gravity on three axes.
std::string branchingModel() {
  using namespace test;
  const std::string bodies =
      osimBody("platform", "3", "0.1 0.2 0.15 0.01 0 -0.02", "0.1 0 0.05") +
      osimBody("a", "1.2", "0.02 0.03 0.04 0.001 -0.002 0.003", "0.3 0.02 -0.01") +
      osimBody("b", "0.7", "0.01 0.01 0.015 0 0.001 0", "0 0.1 0") +
      osimBody("c", "0.4", "0.003 0.004 0.005 0 0 0", "0.05 0 0") +
      osimBody("d", "0") +
      osimBody("e", "0.9", "0.02 0.02 0.02 0.002 0 0", "0 0 0.1") +
      osimBody("f", "0.3", "0.001 0.002 0.002 0 0 0", "0.02 -0.03 0.01");
  const std::string joints =
      osimJoint("SliderJoint", "c_joint", "/bodyset/a", "/bodyset/c", osimCoordinate("c_x"), "0.2 0.1 0",
                "0 0 0.05", "0.3 -0.2 0.5", "0 0.4 0") +
      osimJoint("PlanarJoint", "f_joint", "/bodyset/d", "/bodyset/f",
                osimCoordinate("f_rz") + osimCoordinate("f_tx") + osimCoordinate("f_ty"), "0.1 0 0",
                "0 0.05 0", "0.2 0.1 -0.3", "-0.1 0 0.6") +
      osimJoint("WeldJoint", "platform_joint", "/ground", "/bodyset/platform", "", "0.5 1 -0.2", "0 0 0",
                "0.4 0.1 -0.7", "0.2 0 0") +
      osimJoint("PinJoint", "a_joint", "/bodyset/platform", "/bodyset/a", osimCoordinate("a_q"), "0.3 0 0.1",
                "-0.2 0 0", "0 0.5 0", "0.1 0.2 0.3") +
      osimJoint("PlanarJoint", "b_joint", "/bodyset/platform", "/bodyset/b",
                osimCoordinate("b_rz") + osimCoordinate("b_tx") + osimCoordinate("b_ty"), "-0.3 0.2 0",
                "0.05 0 0", "1.0 0 0.2", "0 -0.3 0") +
      osimJoint("PinJoint", "d_joint", "/bodyset/a", "/bodyset/d", osimCoordinate("d_q"), "0.4 0 0", "0 0 0",
                "0 0 0.9", "0.3 0 0") +
      osimJoint("WeldJoint", "e_joint", "/bodyset/c", "/bodyset/e", "", "0.1 0.2 0.3", "0 -0.1 0",
                "0.5 0.5 0", "0 0 -0.4");
  auto marker = [](const std::string& name, const std::string& frame, const std::string& at) {
    return "<Marker name=\"" + name + "\">\n<socket_parent_frame>" + frame +
           "</socket_parent_frame>\n<location>" + at + "</location>\n</Marker>\n";
  };
  const std::string markers = marker("m_ground", "/ground", "1 2 3") +
                              marker("m_platform", "/bodyset/platform", "0.1 0.2 0.3") +
                              marker("m_a", "/bodyset/a", "0.4 -0.1 0.2") + marker("m_b", "/bodyset/b", "0 0.3 0.1") +
                              marker("m_d", "/bodyset/d", "0.2 0.2 0") + marker("m_e", "/bodyset/e", "-0.1 0 0.2") +
                              marker("m_f", "/bodyset/f", "0.05 0.05 0.05");
  return osimDocument(bodies, joints, "", markers, "1.1 -9.6 -0.7");
}

/// Free and ball joints: a base on a FreeJoint from ground (rotated offset frames on both sides),
/// a BallJoint to an arm, a BallJoint to a massless body and a pin after it, a FreeJoint between
/// two moving bodies, a PlanarJoint; markers on every body, gravity on three axes. OpenSim's
/// values for it are in data/opensim_reference.txt.
const std::string kFreeAndBall = std::string(SPACETIME_SOURCE_DIR) + "/Tests/Core/Model/data/free_and_ball.osim";

/// Every model the comparison runs on.
std::vector<std::string> modelFiles() {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(SPACETIME_SOURCE_DIR) + "/Models"))
    if (entry.path().extension() == ".osim" || entry.path().extension() == ".urdf") files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  EXPECT_GE(files.size(), 5u);
  files.push_back(std::string(SPACETIME_SOURCE_DIR) + "/Tests/Core/Model/data/conventions.osim");
  files.push_back(std::string(SPACETIME_SOURCE_DIR) + "/Tests/Core/Model/data/urdf_features.urdf");
  files.push_back(test::writeTempFile("branching.osim", branchingModel()));
  files.push_back(kFreeAndBall);
  return files;
}

double relativeError(const Eigen::MatrixXd& ours, const Eigen::MatrixXd& reference) {
  if (ours.rows() != reference.rows() || ours.cols() != reference.cols()) return INFINITY;
  if (ours.size() == 0) return 0;
  return (ours - reference).cwiseAbs().maxCoeff() / std::max(1.0, reference.cwiseAbs().maxCoeff());
}

/// A random force on every marker and a second one on marker 0 (forces at one marker add up).
std::vector<MarkerForce> randomMarkerForces(std::mt19937& rng, int numMarkers) {
  std::vector<MarkerForce> forces;
  for (int k = 0; k < numMarkers; ++k) forces.push_back({k, randomVector(rng, 3, 20)});
  if (numMarkers > 0) forces.push_back({0, randomVector(rng, 3, 5)});
  return forces;
}

TEST(TreeDynamics, InverseDynamicsAndMassMatrixEqualSimbodysForEveryModel) {
  std::mt19937 rng(2024);
  for (const std::string& file : modelFiles()) {
    SCOPED_TRACE(file);
    const auto model = Model::load(file);
    auto data = model->createData();
    const int n = model->numCoordinates();
    const int numMarkers = static_cast<int>(model->markers().size());
    double worstTau = 0, worstM = 0;
    for (int trial = 0; trial < 100; ++trial) {
      const Eigen::VectorXd q = randomVector(rng, n, M_PI);
      const Eigen::VectorXd qd = randomVector(rng, n, 3);
      const Eigen::VectorXd qdd = randomVector(rng, n, 10);
      // Without and with marker forces.
      const std::vector<MarkerForce> forces = randomMarkerForces(rng, numMarkers);
      const std::vector<MarkerForce> none;
      for (const std::vector<MarkerForce>* applied : {&none, const_cast<const std::vector<MarkerForce>*>(&forces)}) {
        const auto& f = *applied;
        Eigen::VectorXd tau, reference;
        model->inverseDynamics(*data, q, qd, qdd, f, tau);
        ModelTesting::simbodyInverseDynamics(*model, *data, q, qd, qdd, f, reference);
        const double e = relativeError(tau, reference);
        worstTau = std::max(worstTau, e);
        ASSERT_LT(e, kRelTol) << "q = " << q.transpose() << "\nqd = " << qd.transpose()
                              << "\nqdd = " << qdd.transpose() << "\nours " << tau.transpose()
                              << "\nSimbody " << reference.transpose();
      }
      Eigen::MatrixXd M, reference;
      model->massMatrix(*data, q, M);
      ModelTesting::simbodyMassMatrix(*model, *data, q, reference);
      const double e = relativeError(M, reference);
      worstM = std::max(worstM, e);
      ASSERT_LT(e, kRelTol) << "q = " << q.transpose() << "\nours\n" << M << "\nSimbody\n" << reference;
    }
    std::printf("  %-60s n = %d: worst relative difference tau %.1e, M %.1e\n",
                std::filesystem::path(file).filename().c_str(), n, worstTau, worstM);
  }
}

TEST(TreeDynamics, TheGradientOfMuTransposeTauEqualsCentralDifferencesForEveryModel) {
  // d(mu^T tau)/d(q, qd, qdd, F) by the hand-written reverse pass against central differences
  // of inverseDynamics, at random states with a random force on every marker (and a second one
  // on marker 0) and random weights mu.
  std::mt19937 rng(77);
  for (const std::string& file : modelFiles()) {
    SCOPED_TRACE(file);
    const auto model = Model::load(file);
    auto data = model->createData();
    const int n = model->numCoordinates();
    const int numMarkers = static_cast<int>(model->markers().size());
    double worst = 0;
    for (int trial = 0; trial < 20; ++trial) {
      Eigen::VectorXd q = randomVector(rng, n, M_PI), qd = randomVector(rng, n, 3), qdd = randomVector(rng, n, 10);
      const Eigen::VectorXd mu = randomVector(rng, n, 2);
      std::vector<MarkerForce> forces = randomMarkerForces(rng, numMarkers);
      Eigen::VectorXd gq, gqd, gqdd;
      std::vector<Eigen::Vector3d> gF;
      model->inverseDynamicsGradient(*data, q, qd, qdd, forces, mu, gq, gqd, gqdd, gF);
      ASSERT_EQ(gF.size(), forces.size());
      Eigen::VectorXd tau;
      auto phi = [&] {
        model->inverseDynamics(*data, q, qd, qdd, forces, tau);
        return mu.dot(tau);
      };
      auto difference = [&](double& x) {
        const double h = 1e-6 * std::max(1.0, std::abs(x)), x0 = x;
        x = x0 + h;
        const double plus = phi();
        x = x0 - h;
        const double minus = phi();
        x = x0;
        return (plus - minus) / (2 * h);
      };
      Eigen::VectorXd expected(3 * n + 3 * static_cast<int>(forces.size())), ours(expected.size());
      for (int i = 0; i < n; ++i) {
        expected[i] = difference(q[i]);
        expected[n + i] = difference(qd[i]);
        expected[2 * n + i] = difference(qdd[i]);
      }
      for (size_t m = 0; m < forces.size(); ++m)
        for (int axis = 0; axis < 3; ++axis) expected[3 * n + 3 * m + axis] = difference(forces[m].force[axis]);
      ours << gq, gqd, gqdd, Eigen::VectorXd::Zero(3 * static_cast<int>(forces.size()));
      for (size_t m = 0; m < forces.size(); ++m) ours.segment<3>(3 * n + 3 * m) = gF[m];
      const double e = relativeError(ours, expected);
      worst = std::max(worst, e);
      ASSERT_LT(e, 1e-7) << "ours     " << ours.transpose() << "\nexpected " << expected.transpose();
    }
    std::printf("  %-60s n = %d: worst relative difference %.1e\n", std::filesystem::path(file).filename().c_str(),
                n, worst);
  }
}

TEST(TreeDynamics, TheVelocityCurvatureIsTheSpeedGradientAtUnitSpeedsAndSecondDifferences) {
  // d^2(mu^T tau)/dq'^2 = 2 K(q): column i equals inverseDynamicsGradient's q' part at q' = e_i
  // (any q'' and forces: they do not enter it), to the last bits since it is the same arithmetic,
  // and matches second differences of mu^T tau in q' at a random state.
  std::mt19937 rng(78);
  for (const std::string& file : modelFiles()) {
    SCOPED_TRACE(file);
    const auto model = Model::load(file);
    auto data = model->createData();
    const int n = model->numCoordinates();
    const int numMarkers = static_cast<int>(model->markers().size());
    for (int trial = 0; trial < 5; ++trial) {
      const Eigen::VectorXd q = randomVector(rng, n, M_PI), qdd = randomVector(rng, n, 10);
      const Eigen::VectorXd mu = randomVector(rng, n, 2);
      const std::vector<MarkerForce> forces = randomMarkerForces(rng, numMarkers);
      Eigen::MatrixXd K2;
      model->inverseDynamicsVelocityCurvature(*data, q, mu, K2);
      ASSERT_EQ(K2.rows(), n);
      ASSERT_EQ(K2.cols(), n);
      Eigen::VectorXd gq, gqd, gqdd;
      std::vector<Eigen::Vector3d> gF;
      for (int i = 0; i < n; ++i) {
        model->inverseDynamicsGradient(*data, q, Eigen::VectorXd::Unit(n, i), qdd, forces, mu, gq, gqd, gqdd, gF);
        EXPECT_LE((K2.col(i) - gqd).cwiseAbs().maxCoeff(), 1e-12 * std::max(1.0, gqd.cwiseAbs().maxCoeff()))
            << "column " << i;
      }
      // Second differences of phi(q') = mu^T tau(q, q', 0, no forces): exact for a quadratic.
      const Eigen::VectorXd qd = randomVector(rng, n, 3), zero = Eigen::VectorXd::Zero(n);
      Eigen::VectorXd tau;
      auto phi = [&](const Eigen::VectorXd& speeds) {
        model->inverseDynamics(*data, q, speeds, zero, {}, tau);
        return mu.dot(tau);
      };
      const double h = 1e-3;
      Eigen::MatrixXd expected(n, n);
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          const Eigen::VectorXd ei = h * Eigen::VectorXd::Unit(n, i), ej = h * Eigen::VectorXd::Unit(n, j);
          expected(i, j) = (phi(qd + ei + ej) - phi(qd + ei - ej) - phi(qd - ei + ej) + phi(qd - ei - ej)) / (4 * h * h);
        }
      EXPECT_LT(relativeError(K2, expected), 1e-6) << "ours\n" << K2 << "\nexpected\n" << expected;
    }
  }
}

TEST(TreeDynamics, AFloatingBasesTranslationsMoveNothingButPositions) {
  // isBaseTranslation marks exactly the translations with only translations below them (the
  // lamp's base x and y, a free body's three); shifting one of them changes no inverse dynamics
  // (with marker forces), no marker acceleration or Jacobian, and moves every marker rigidly.
  std::mt19937 rng(5);
  int flagged = 0;
  for (const std::string& file : modelFiles()) {
    SCOPED_TRACE(file);
    const auto model = Model::load(file);
    auto data = model->createData();
    const int n = model->numCoordinates();
    const int numMarkers = static_cast<int>(model->markers().size());
    const Eigen::VectorXd q = randomVector(rng, n, M_PI), qd = randomVector(rng, n, 3), qdd = randomVector(rng, n, 10);
    const std::vector<MarkerForce> forces = randomMarkerForces(rng, numMarkers);
    Eigen::VectorXd tau, shiftedTau;
    model->inverseDynamics(*data, q, qd, qdd, forces, tau);
    for (int i = 0; i < n; ++i) {
      if (!model->isBaseTranslation(i)) continue;
      ++flagged;
      Eigen::VectorXd shifted = q;
      shifted[i] += 0.7;
      model->inverseDynamics(*data, shifted, qd, qdd, forces, shiftedTau);
      EXPECT_LT((shiftedTau - tau).norm(), 1e-9 * (1 + tau.norm())) << "coordinate " << i;
      for (int m = 0; m < numMarkers; ++m) {
        Eigen::MatrixXd J, shiftedJ;
        model->markerJacobian(*data, q, m, J);
        model->markerJacobian(*data, shifted, m, shiftedJ);
        EXPECT_LT((shiftedJ - J).norm(), 1e-12) << "coordinate " << i << " marker " << m;
        const Eigen::Vector3d a = model->markerAcceleration(*data, q, qd, qdd, m);
        EXPECT_LT((model->markerAcceleration(*data, shifted, qd, qdd, m) - a).norm(), 1e-9 * (1 + a.norm()));
        const Eigen::Vector3d moved = model->markerPosition(*data, shifted, m) - model->markerPosition(*data, q, m);
        EXPECT_LT((moved - 0.7 * J.col(i)).norm(), 1e-12) << "coordinate " << i << " marker " << m;
      }
    }
  }
  EXPECT_GE(flagged, 5);  // the lamp's 2, the free bodies' 3 each
  const auto lamp = Model::load(std::string(SPACETIME_SOURCE_DIR) + "/Models/luxo.osim");
  for (int i = 0; i < lamp->numCoordinates(); ++i)
    EXPECT_EQ(lamp->isBaseTranslation(i), lamp->coordinates()[i].name == "base_tx" || lamp->coordinates()[i].name == "base_ty")
        << lamp->coordinates()[i].name;
  EXPECT_THROW(lamp->isBaseTranslation(6), Error);
  // A marker's turning coordinates: its coordinates less those translations (the heel hangs from
  // the base alone: its angle).
  const int heel = lamp->markerIndex("heel");
  ASSERT_EQ(lamp->markerCoordinates(heel).size(), 3u);
  ASSERT_EQ(lamp->markerTurningCoordinates(heel).size(), 1u);
  EXPECT_EQ(lamp->coordinates()[lamp->markerTurningCoordinates(heel)[0]].name, "base_rz");
  EXPECT_THROW(lamp->markerTurningCoordinates(-1), Error);
}

TEST(TreeDynamics, TheJacobianOfTauHasTheGradientsOfItsEntriesAsRows) {
  // inverseDynamicsJacobian (one inverse dynamics, then a reverse sweep per coordinate) against
  // inverseDynamics, massMatrix and inverseDynamicsGradient with mu = e_i, which repeats the
  // inverse dynamics each time: the same numbers.
  std::mt19937 rng(78);
  for (const std::string& file : modelFiles()) {
    SCOPED_TRACE(file);
    const auto model = Model::load(file);
    auto data = model->createData();
    const int n = model->numCoordinates();
    const Eigen::VectorXd q = randomVector(rng, n, M_PI), qd = randomVector(rng, n, 3), qdd = randomVector(rng, n, 10);
    const std::vector<MarkerForce> forces = randomMarkerForces(rng, static_cast<int>(model->markers().size()));
    Eigen::VectorXd tau, reference;
    Eigen::MatrixXd dq, dqd, M, referenceM;
    std::vector<Eigen::Matrix<double, Eigen::Dynamic, 3>> dF;
    model->inverseDynamicsJacobian(*data, q, qd, qdd, forces, tau, dq, dqd, M, dF);
    model->inverseDynamics(*data, q, qd, qdd, forces, reference);
    EXPECT_LT(relativeError(tau, reference), 1e-14);
    model->massMatrix(*data, q, referenceM);
    EXPECT_LT(relativeError(M, referenceM), 1e-12);
    ASSERT_EQ(dF.size(), forces.size());
    for (int i = 0; i < n; ++i) {
      Eigen::VectorXd gq, gqd, gqdd;
      std::vector<Eigen::Vector3d> gF;
      model->inverseDynamicsGradient(*data, q, qd, qdd, forces, Eigen::VectorXd::Unit(n, i), gq, gqd, gqdd, gF);
      EXPECT_LT(relativeError(dq.row(i).transpose(), gq), 1e-14) << "row " << i;
      EXPECT_LT(relativeError(dqd.row(i).transpose(), gqd), 1e-14) << "row " << i;
      EXPECT_LT(relativeError(M.row(i).transpose(), gqdd), 1e-14) << "row " << i;
      for (size_t f = 0; f < forces.size(); ++f)
        EXPECT_LT(relativeError(dF[f].row(i).transpose(), gF[f]), 1e-14) << "row " << i << ", force " << f;
    }
  }
}

TEST(TreeDynamics, FreeFunctionsOnATreeBuiltFromTheDescriptionAgreeWithModel) {
  const std::string file = std::string(SPACETIME_SOURCE_DIR) + "/Tests/Core/Model/data/conventions.osim";
  const ModelDescription description = readOsim(file);
  const RigidBodyTree tree = RigidBodyTree::build(description, modelTopology(description));
  // Planar = 3 nodes, pin and slider 1 each, the weld none (merged into the slider's node).
  EXPECT_EQ(tree.numCoordinates, 5);
  EXPECT_EQ(tree.nodes.size(), 5u);
  EXPECT_EQ(tree.markers.size(), 3u);
  for (size_t i = 0; i < tree.nodes.size(); ++i) EXPECT_LT(tree.nodes[i].parent, static_cast<int>(i));
  RigidBodyTreeData treeData(tree);
  const auto model = Model::build(description);
  auto data = model->createData();
  std::mt19937 rng(5);
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = randomVector(rng, 5, 2), qd = randomVector(rng, 5, 2), qdd = randomVector(rng, 5, 2);
    const std::vector<MarkerForce> forces = {{2, randomVector(rng, 3, 10)}};
    Eigen::VectorXd tau, expected;
    inverseDynamics(tree, treeData, q, qd, qdd, forces, tau);
    model->inverseDynamics(*data, q, qd, qdd, forces, expected);
    EXPECT_EQ(tau, expected);
    Eigen::MatrixXd M, expectedM;
    massMatrix(tree, treeData, q, M);
    model->massMatrix(*data, q, expectedM);
    EXPECT_EQ(M, expectedM);
  }
}

TEST(TreeDynamics, FreeAndBallJointsAreChainsOfOneDofNodesInCoordinateOrder) {
  const ModelDescription description = readOsim(kFreeAndBall);
  const RigidBodyTree tree = RigidBodyTree::build(description, modelTopology(description));
  // 6 + 3 + 3 + 1 + 6 + 3 nodes, one per coordinate.
  EXPECT_EQ(tree.numCoordinates, 22);
  ASSERT_EQ(tree.nodes.size(), 22u);
  // The base's FreeJoint: translations along x, y, z of the parent frame (coordinates 3 to 5),
  // then rotations about x, y, z (coordinates 0 to 2), each node the child of the one before.
  const std::vector<int> axes = {3, 4, 5, 0, 1, 2}, coordinates = {3, 4, 5, 0, 1, 2};
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(tree.nodes[i].axis, axes[i]) << i;
    EXPECT_EQ(tree.nodes[i].coordinate, coordinates[i]) << i;
    EXPECT_EQ(tree.nodes[i].parent, i - 1) << i;
    // Only the last node carries the base's mass.
    EXPECT_EQ(tree.nodes[i].inertia.m, i == 5 ? 5.0 : 0.0) << i;
  }
}

/// Kinetic energy of every body from Simbody's body poses alone: the body's velocity by central
/// differences of its pose along q + t qd (so qd is taken as dq/dt, whatever the joint's speeds).
double kineticEnergyFromPoses(const Model& model, ModelData& data, const ModelDescription& d,
                              const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  const double h = 1e-6;
  double T = 0;
  for (int b = 0; b < static_cast<int>(d.bodies.size()); ++b) {
    Eigen::Vector3d pp, pm, p;
    Eigen::Matrix3d Rp, Rm, R;
    model.bodyPose(data, q + h * qd, b, pp, Rp);
    model.bodyPose(data, q - h * qd, b, pm, Rm);
    model.bodyPose(data, q, b, p, R);
    const Eigen::Matrix3d Rdot = (Rp - Rm) / (2 * h);
    const Eigen::Matrix3d W = Rdot * R.transpose();  // [w]x in ground
    const Eigen::Vector3d w(W(2, 1), W(0, 2), W(1, 0));
    const BodyDescription& body = d.bodies[b];
    const Eigen::Vector3d vc = (pp - pm) / (2 * h) + Rdot * body.massCenter;
    const auto& J = body.inertia;
    Eigen::Matrix3d Ic;
    Ic << J[0], J[3], J[4], J[3], J[1], J[5], J[4], J[5], J[2];
    T += 0.5 * body.mass * vc.squaredNorm() + 0.5 * w.dot(R * Ic * R.transpose() * w);
  }
  return T;
}

TEST(TreeDynamics, TheMassMatrixOfFreeAndBallJointsIsInTheCoordinatesDerivatives) {
  // 1/2 qd^T M qd is the kinetic energy when qd = dq/dt: the speeds of Free and Ball joints are
  // the Euler angles' derivatives (not the angular velocity, as OpenSim's and Simbody's Free and
  // Ball mobilizers have it). Checked against the bodies' motion alone.
  const ModelDescription d = readOsim(kFreeAndBall);
  const auto model = Model::build(d);
  auto data = model->createData();
  std::mt19937 rng(17);
  const int n = model->numCoordinates();
  double worst = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = randomVector(rng, n, 1.2), qd = randomVector(rng, n, 2);
    Eigen::MatrixXd M;
    model->massMatrix(*data, q, M);
    const double T = kineticEnergyFromPoses(*model, *data, d, q, qd);
    const double e = std::abs(0.5 * qd.dot(M * qd) - T) / T;
    worst = std::max(worst, e);
    EXPECT_LT(e, 1e-7) << "q = " << q.transpose() << "\nqd = " << qd.transpose();
  }
  std::printf("  kinetic energy 1/2 qd^T M qd vs the bodies' motion, 20 states: worst relative %.1e\n", worst);
}

TEST(TreeDynamics, AFreeBodyInFreeFallNeedsNoForce) {
  // Translating with the parent frame's gravity and not rotating: every particle falls with g.
  const std::string joint =
      test::osimJoint("FreeJoint", "j", "/ground", "/bodyset/b",
                      test::osimCoordinate("rx") + test::osimCoordinate("ry") + test::osimCoordinate("rz") +
                          test::osimCoordinate("tx") + test::osimCoordinate("ty") + test::osimCoordinate("tz"),
                      "0 1 0", "0.1 0 0", "0.4 0 0.2", "0 0.3 0");
  const std::string text = test::osimDocument(test::osimBody("b", "2", "0.1 0.2 0.15 0.01 0 0", "0.2 0.1 -0.1"),
                                              joint, "", "", "0.5 -9.8 0.3");
  const ModelDescription d = readOsim(test::writeTempFile("free_fall.osim", text));
  const auto model = Model::build(d);
  auto data = model->createData();
  const Eigen::Matrix3d R_GF = d.joints[0].parent.rotation;
  std::mt19937 rng(23);
  for (int trial = 0; trial < 10; ++trial) {
    Eigen::VectorXd q = randomVector(rng, 6, 1.3), qd = randomVector(rng, 6, 2), qdd(6);
    qd.head<3>().setZero();
    qdd << 0, 0, 0, R_GF.transpose() * d.gravity;
    Eigen::VectorXd tau;
    model->inverseDynamics(*data, q, qd, qdd, {}, tau);
    EXPECT_LT(tau.cwiseAbs().maxCoeff(), 1e-12) << tau.transpose();
  }
}

TEST(TreeDynamics, ResultsDoNotDependOnWhatTheWorkspaceComputedBefore) {
  const auto model = Model::load(test::writeTempFile("branching.osim", branchingModel()));
  auto used = model->createData();
  const int n = model->numCoordinates();
  std::mt19937 rng(11);
  const Eigen::VectorXd q = randomVector(rng, n, 1), qd = randomVector(rng, n, 1), qdd = randomVector(rng, n, 1);
  const std::vector<MarkerForce> forces = {{3, Eigen::Vector3d(1, 2, 3)}};
  Eigen::VectorXd tau, scratch;
  Eigen::MatrixXd M, scratchM;
  for (int k = 0; k < 5; ++k) {
    model->inverseDynamics(*used, randomVector(rng, n, 3), randomVector(rng, n, 3), randomVector(rng, n, 3),
                           {{6, Eigen::Vector3d(4, 5, 6)}}, scratch);
    model->massMatrix(*used, randomVector(rng, n, 3), scratchM);
  }
  model->inverseDynamics(*used, q, qd, qdd, forces, tau);
  model->massMatrix(*used, q, M);
  auto fresh = model->createData();
  model->inverseDynamics(*fresh, q, qd, qdd, forces, scratch);
  model->massMatrix(*fresh, q, scratchM);
  EXPECT_EQ(tau, scratch);
  EXPECT_EQ(M, scratchM);
}

TEST(TreeDynamics, MassMatrixIsSymmetricAndHasZerosBetweenBranches) {
  const auto model = Model::load(test::writeTempFile("branching.osim", branchingModel()));
  auto data = model->createData();
  const int n = model->numCoordinates();
  Eigen::MatrixXd M;
  std::mt19937 rng(3);
  model->massMatrix(*data, randomVector(rng, n, M_PI), M);
  EXPECT_EQ(M, M.transpose());
  // b_joint's coordinates (its own branch off the welded platform) couple to no other joint's.
  const int b = model->coordinateIndex("b_rz");
  for (int k = 0; k < n; ++k)
    if (k < b || k > b + 2) {
      for (int i = b; i < b + 3; ++i) EXPECT_EQ(M(i, k), 0) << i << "," << k;
    }
  EXPECT_GT(M.ldlt().vectorD().minCoeff(), 0);
}

}  // namespace
}  // namespace spacetime
