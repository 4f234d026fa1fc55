#pragma once
/// @file Independent reference solutions of Witkin & Kass's spacetime particle, for tests.
///
/// Written with dense Eigen only and no other spacetime code, so that the solutions the
/// framework finds (with its own transcription, NLP assembly and solver) can be checked
/// against numbers obtained a different way.
///
/// The problem: a point mass m in the vertical plane (x, y), gravity g along -y, duration T,
/// n intervals of dt = T/n, nodes x_0..x_n (2-vectors), forces f_0..f_{n-2} (2-vectors).
///   x_0 = a,  x_1 = x_0 (starts at rest),  x_n = b  (final velocity free),
///   m (x_{i+1} - 2 x_i + x_{i-1}) / dt^2 + m g e_y = f_{i-1}   for i = 1..n-1,
///   minimize dt * sum_i |f_i|^2.
/// Problem A: as above. Problem B: also |f_i| <= 11 N. Problem C: also x_k = viaPoint at the
/// node k = viaTime/dt.
#include <limits>

#include <Eigen/Dense>

namespace spacetime::test {

/// The particle problem; the defaults are problem A.
struct ParticleProblem {
  double mass = 1;
  double g = 9.81;
  double T = 1;
  int n = 20;
  Eigen::Vector2d a{0, 0};
  Eigen::Vector2d b{1, 0};
  /// |f_i| <= forceLimit (Euclidean magnitude); problem B uses 11 N.
  double forceLimit = std::numeric_limits<double>::infinity();
  /// Problem C: x(viaTime) = viaPoint; viaTime must fall on a node k = viaTime/dt, 2 <= k <= n-1.
  bool hasViaPoint = false;
  double viaTime = 0.5;
  Eigen::Vector2d viaPoint{0.5, 0.5};
};

/// A solution: the objective dt * sum |f_i|^2, the nodes and the forces.
struct ParticleReferenceResult {
  double objective = 0;
  Eigen::MatrixXd nodes;   ///< (n+1) x 2: row i is x_i
  Eigen::MatrixXd forces;  ///< (n-1) x 2: row i is f_i
};

/// Problem A (forceLimit = inf) with the standard force limit of problem B.
ParticleProblem particleProblemB();
/// Problem C: problem A plus the via point (0.5, 0.5) at t = 0.5.
ParticleProblem particleProblemC();

/// Solves an equality-only problem (A or C) in the seed's formulation (variables: all nodes
/// and all forces) by assembling the dense KKT system [2H A^T; A 0][z; lambda] = [0; c] of
/// the quadratic program and solving it with LU.
/// @throws std::invalid_argument if the problem has a finite force limit or is invalid
///   (n < 2, mass or T not positive, via time not on a node in 2..n-1).
ParticleReferenceResult solveParticleByKkt(const ParticleProblem& problem);

/// Solves any of A, B, C by a primal log-barrier Newton method on the forces alone: the nodes
/// are eliminated by integrating the dynamics forward from x_0 = x_1 = a, which leaves the
/// end (and via) conditions as linear equalities kept in the KKT system of each Newton step.
/// The force limit is the barrier -mu * sum log(L^2 - |f_i|^2), mu driven from 1 to 1e-12 (a
/// duality gap of (n-1)*1e-12). A strictly feasible start is the minimum-norm solution of the
/// equalities, or, if that breaks the limit, the result of a phase-I barrier that minimizes
/// max |f_i|^2.
/// @throws std::invalid_argument if the problem is invalid (as solveParticleByKkt, and
///   forceLimit must be positive); std::runtime_error if no force within the limit meets the
///   equalities.
ParticleReferenceResult solveParticleByBarrier(const ParticleProblem& problem);

/// The optimum of the continuous problem A (no limit, no via point; the discrete objective
/// tends to it as n grows): 3 m^2 [dx^2 + (dy + g T^2 / 2)^2] / T^3 with (dx, dy) = b - a.
double particleContinuousOptimum(const ParticleProblem& problem);

}  // namespace spacetime::test
