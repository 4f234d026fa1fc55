#pragma once
/// @file Hand-made solutions carried by contact forces, for the forward-dynamics verifier's tests
/// (Tests/Core/Verification): a model with its actuators removed, a given motion q(t), and the
/// marker force that makes that motion physical, in the solution file's
/// contact force columns `/contactset/<phase>/<marker>/force_{x,y,z}`.
#include <Eigen/Dense>

#include <cmath>
#include <fstream>
#include <functional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "Core/Model/Model.h"
#include "Core/Trajectory/Trajectory.h"

namespace spacetime::test {

/// Writes a copy of an .osim model without its CoordinateActuators: every coordinate unactuated.
inline void writeUnactuatedCopy(const std::string& from, const std::string& to) {
  std::ifstream in(from);
  std::stringstream text;
  text << in.rdbuf();
  const std::string stripped =
      std::regex_replace(text.str(), std::regex("<CoordinateActuator[\\s\\S]*?</CoordinateActuator>"), "");
  std::ofstream(to) << stripped;
}

/// A motion as functions of time: q, q', q'' of every coordinate.
struct GivenMotion {
  std::function<void(double t, Eigen::VectorXd& q, Eigen::VectorXd& qd, Eigen::VectorXd& qdd)> at;
};

/// The pendulum (Models/pendulum.osim) swinging q(t) = -pi/2 + A sin(w t), faster than it
/// would by itself (its own rate is sqrt(g / l) = 3.1 / s).
inline GivenMotion pendulumSwing(double A = 0.8, double w = 5.0) {
  return {[A, w](double t, Eigen::VectorXd& q, Eigen::VectorXd& qd, Eigen::VectorXd& qdd) {
    q.resize(1), qd.resize(1), qdd.resize(1);
    q[0] = -M_PI / 2 + A * std::sin(w * t);
    qd[0] = A * w * std::cos(w * t);
    qdd[0] = -A * w * w * std::sin(w * t);
  }};
}

/// The particle (Models/particle.osim) on a loop: tx = 0.5 sin(2 t), ty = 0.3 (1 - cos(3 t)).
inline GivenMotion particleLoop() {
  return {[](double t, Eigen::VectorXd& q, Eigen::VectorXd& qd, Eigen::VectorXd& qdd) {
    q.resize(2), qd.resize(2), qdd.resize(2);
    q << 0.5 * std::sin(2 * t), 0.3 * (1 - std::cos(3 * t));
    qd << 1.0 * std::cos(2 * t), 0.9 * std::sin(3 * t);
    qdd << -2.0 * std::sin(2 * t), 2.7 * std::cos(3 * t);
  }};
}

/// The least-norm force at `marker` (ground frame) that makes the motion physical with every
/// coordinate unactuated: J^T F = tau(q, q', q'') (inverse dynamics without it), F = J (J^T J)^-1 tau.
inline Eigen::Vector3d holdingForce(const Model& model, ModelData& data, int marker, const Eigen::VectorXd& q,
                                    const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) {
  Eigen::VectorXd tau;
  model.inverseDynamics(data, q, qd, qdd, {}, tau);
  Eigen::MatrixXd J;
  model.markerJacobian(data, q, marker, J);
  const Eigen::MatrixXd JtJ = J.transpose() * J;
  return J * JtJ.ldlt().solve(tau);
}

/// A solution file's table of the held motion at `samples` + 1 uniform times on [0, duration]:
/// value, speed, accel and generalized_force (inverse dynamics with the force: ~0) of every
/// coordinate, then `/contactset/<phase>/<marker>/force_x`, `_y`, `_z`.
inline Trajectory heldSolution(const Model& model, const GivenMotion& motion, const std::string& phase,
                               const std::string& marker, int samples = 100, double duration = 1.0) {
  const int n = model.numCoordinates();
  std::vector<std::string> labels;
  for (const char* what : {"value", "speed", "accel", "generalized_force"})
    for (const auto& c : model.coordinates()) labels.push_back(c.path + "/" + what);
  for (const char* axis : {"x", "y", "z"}) labels.push_back("/contactset/" + phase + "/" + marker + "/force_" + axis);
  Trajectory out(labels);
  out.name = "solution";
  auto data = model.createData();
  const int m = model.markerIndex(marker);
  Eigen::VectorXd q, qd, qdd, tau, row(4 * n + 3);
  for (int k = 0; k <= samples; ++k) {
    const double t = duration * k / samples;
    motion.at(t, q, qd, qdd);
    const Eigen::Vector3d F = holdingForce(model, *data, m, q, qd, qdd);
    model.inverseDynamics(*data, q, qd, qdd, {MarkerForce{m, F}}, tau);
    row << q, qd, qdd, tau, F;
    out.appendRow(t, row);
  }
  return out;
}

}  // namespace spacetime::test
