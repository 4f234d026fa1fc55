// Specification: marker kinematics on the rigid-body tree. The positions are checked against
// OpenSim and Pinocchio elsewhere (OpenSimReferenceTest, PinocchioReferenceTest); here, for every
// shipped model and marker at random states, the velocity, acceleration and Jacobian must be
// the time derivatives of that position: v = d p / dt and a = d v / dt along the motion
// q(t) = q + t qd + t^2/2 qdd, and J = d p / d q.
#include <filesystem>
#include <random>

#include <gtest/gtest.h>

#include "Core/Common/Error.h"
#include "Core/Model/Model.h"
#include "Tests/Core/Model/ModelTestSupport.h"

namespace spacetime {
namespace {

/// A random state: q in [-2, 2], q' in [-3, 3], q'' in [-5, 5], drawn per coordinate in that order.
void randomState(std::mt19937& rng, int n, Eigen::VectorXd& q, Eigen::VectorXd& qd, Eigen::VectorXd& qdd) {
  std::uniform_real_distribution<double> unit(-1, 1);
  q.resize(n), qd.resize(n), qdd.resize(n);
  for (int i = 0; i < n; ++i) {
    q[i] = 2 * unit(rng);
    qd[i] = 3 * unit(rng);
    qdd[i] = 5 * unit(rng);
  }
}

std::vector<std::string> shippedModelsWithMarkers() {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(SPACETIME_SOURCE_DIR) + "/Models")) {
    const std::string ext = entry.path().extension().string();
    if (ext == ".osim" || ext == ".urdf") files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(TreeKinematics, VelocityAccelerationAndJacobianAreDerivativesOfThePosition) {
  std::mt19937 rng(7);
  int modelsChecked = 0, statesChecked = 0;
  for (const std::string& file : shippedModelsWithMarkers()) {
    const auto model = Model::load(file);
    if (model->markers().empty()) continue;
    ++modelsChecked;
    auto data = model->createData();
    const int n = model->numCoordinates();
    for (int trial = 0; trial < 20; ++trial) {
      Eigen::VectorXd q, qd, qdd;
      randomState(rng, n, q, qd, qdd);
      ++statesChecked;
      const double h = 1e-5;
      auto along = [&](double t) -> Eigen::VectorXd { return q + t * qd + 0.5 * t * t * qdd; };
      auto speedAlong = [&](double t) -> Eigen::VectorXd { return qd + t * qdd; };
      for (int m = 0; m < static_cast<int>(model->markers().size()); ++m) {
        const std::string where = file + " marker " + model->markers()[m].name;
        const Eigen::Vector3d v = model->markerVelocity(*data, q, qd, m);
        const Eigen::Vector3d a = model->markerAcceleration(*data, q, qd, qdd, m);
        const Eigen::Vector3d vFd =
            (model->markerPosition(*data, along(h), m) - model->markerPosition(*data, along(-h), m)) / (2 * h);
        const Eigen::Vector3d aFd = (model->markerVelocity(*data, along(h), speedAlong(h), m) -
                                     model->markerVelocity(*data, along(-h), speedAlong(-h), m)) /
                                    (2 * h);
        EXPECT_LT((v - vFd).norm(), 1e-7 * (1 + v.norm())) << where;
        EXPECT_LT((a - aFd).norm(), 1e-6 * (1 + a.norm())) << where;
        Eigen::MatrixXd J;
        model->markerJacobian(*data, q, m, J);
        ASSERT_EQ(J.rows(), 3);
        ASSERT_EQ(J.cols(), n);
        EXPECT_LT((J * qd - v).norm(), 1e-12 * (1 + v.norm())) << where;
        for (int k = 0; k < n; ++k) {
          Eigen::VectorXd qp = q, qm = q;
          qp[k] += h;
          qm[k] -= h;
          const Eigen::Vector3d col =
              (model->markerPosition(*data, qp, m) - model->markerPosition(*data, qm, m)) / (2 * h);
          EXPECT_LT((J.col(k) - col).norm(), 1e-7) << where << " coordinate " << k;
        }
      }
    }
  }
  EXPECT_GE(modelsChecked, 5);
  std::cout << "[ TreeKinematics ] " << modelsChecked << " models, " << statesChecked << " states\n";
}

TEST(TreeKinematics, ThePositionHessianIsTheDerivativeOfTheJacobianAndGivesTheVelocityProductAcceleration) {
  // For every shipped model and marker at random states and weights w: the closed-form
  // d^2(w . p)/dq^2 equals central differences of w^T J, and w . a = w^T J q'' + q'^T H q'.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(-1, 1);
  int markersChecked = 0;
  for (const std::string& file : shippedModelsWithMarkers()) {
    const auto model = Model::load(file);
    auto data = model->createData();
    const int n = model->numCoordinates();
    for (int trial = 0; trial < 10; ++trial) {
      Eigen::VectorXd q, qd, qdd;
      randomState(rng, n, q, qd, qdd);
      const Eigen::Vector3d w(unit(rng), unit(rng), unit(rng));
      for (int m = 0; m < static_cast<int>(model->markers().size()); ++m) {
        const std::string where = file + " marker " + model->markers()[m].name;
        Eigen::MatrixXd H, J, Jp, Jm;
        model->markerPositionHessian(*data, q, m, w, H);
        ASSERT_EQ(H.rows(), n);
        ASSERT_EQ(H.cols(), n);
        EXPECT_LT((H - H.transpose()).norm(), 1e-12) << where;
        const double h = 1e-6;
        for (int k = 0; k < n; ++k) {
          Eigen::VectorXd qp = q, qm = q;
          qp[k] += h;
          qm[k] -= h;
          model->markerJacobian(*data, qp, m, Jp);
          model->markerJacobian(*data, qm, m, Jm);
          const Eigen::VectorXd column = (Jp - Jm).transpose() * w / (2 * h);
          EXPECT_LT((H.col(k) - column).norm(), 1e-7 * (1 + column.norm())) << where << " coordinate " << k;
        }
        model->markerJacobian(*data, q, m, J);
        const double wa = w.dot(model->markerAcceleration(*data, q, qd, qdd, m));
        const double split = (w.transpose() * J * qdd)(0) + qd.dot(H * qd);
        EXPECT_NEAR(wa, split, 1e-10 * (1 + std::abs(wa))) << where;
        ++markersChecked;
      }
    }
  }
  EXPECT_GE(markersChecked, 50);
  const auto lamp = Model::load(std::string(SPACETIME_SOURCE_DIR) + "/Models/luxo.osim");
  auto data = lamp->createData();
  Eigen::MatrixXd H;
  EXPECT_THROW(lamp->markerPositionHessian(*data, Eigen::VectorXd::Zero(6), 99, Eigen::Vector3d::UnitY(), H), Error);
  EXPECT_THROW(lamp->markerPositionHessian(*data, Eigen::VectorXd::Zero(5), 0, Eigen::Vector3d::UnitY(), H), Error);
}

TEST(TreeKinematics, AccelerationOfAPointOnASpinningWheelIsCentripetal) {
  // The double pendulum's tip with the elbow locked straight (q2 = 0) at constant shoulder speed
  // w moves on a circle of radius L1 + L2: its acceleration is -w^2 (p - shoulder) exactly.
  const auto model = Model::load(test::shippedModel("double_pendulum.osim"));
  auto data = model->createData();
  const int tip = model->markerIndex("tip");
  Eigen::VectorXd q(2), qd(2), qdd = Eigen::VectorXd::Zero(2);
  q << 0.3, 0;
  qd << 2.0, 0;
  const Eigen::Vector3d zero = model->markerPosition(*data, Eigen::VectorXd::Zero(2), tip);
  const Eigen::Vector3d p = model->markerPosition(*data, q, tip);
  // The shoulder is where the tip is at distance L from in every pose: recover it from q = 0 and
  // q = (pi, 0) (opposite ends of the circle).
  Eigen::VectorXd half(2);
  half << M_PI, 0;
  const Eigen::Vector3d shoulder = 0.5 * (zero + model->markerPosition(*data, half, tip));
  const Eigen::Vector3d a = model->markerAcceleration(*data, q, qd, qdd, tip);
  EXPECT_LT((a + qd[0] * qd[0] * (p - shoulder)).norm(), 1e-12);
}

}  // namespace
}  // namespace spacetime
