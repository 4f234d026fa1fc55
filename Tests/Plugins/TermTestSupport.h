#pragma once
/// @file Helpers for the objective and constraint tests: a point of the motion built by hand,
/// and comparisons of a term's analytic local derivatives with point-local central differences.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <memory>
#include <sstream>
#include <string>

#include <unistd.h>

#include "Core/Common/Error.h"
#include "Core/Model/Model.h"
#include "Core/Problem/Constraint.h"
#include "Core/Problem/Objective.h"
#include "Core/Problem/PointDifferences.h"

namespace spacetime::test {

/// An infinite bound.
inline const double kInf = std::numeric_limits<double>::infinity();

inline std::string modelPath(const std::string& name) { return std::string(SPACETIME_SOURCE_DIR) + "/Models/" + name; }

/// A shipped model's text with `from` replaced by `to`, written to a temporary file; its path.
inline std::string editedModel(const std::string& name, const std::string& from, const std::string& to) {
  std::ifstream in(modelPath(name));
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const auto at = text.find(from);
  if (at == std::string::npos) throw Error("editedModel: '" + from + "' not in " + name);
  text.replace(at, from.size(), to);
  const auto dir = std::filesystem::temp_directory_path() / ("spacetime_term_tests_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = dir / ("edited_" + std::to_string(std::hash<std::string>()(text)) + "_" + name);
  std::ofstream(path) << text;
  return path.string();
}

/// One point's inputs, owned, with tau = inverse dynamics of (q, qd, qdd) unless given.
struct LocalPoint {
  const Model& model;
  std::unique_ptr<ModelData> data;
  Eigen::VectorXd q, qd, qdd, tau;
  double time = 0.3;
  LocalPoint(const Model& m, Eigen::VectorXd q_, Eigen::VectorXd qd_, Eigen::VectorXd qdd_)
      : model(m), data(m.createData()), q(std::move(q_)), qd(std::move(qd_)), qdd(std::move(qdd_)) {
    model.inverseDynamics(*data, q, qd, qdd, {}, tau);
  }
  PointState state() { return PointState{time, q, qd, qdd, tau, model, *data}; }
};

inline double maxAbs(const PointJacobian& J) {
  double m = 0;
  for (const Eigen::MatrixXd* b : {&J.q, &J.qd, &J.qdd, &J.tau})
    if (b->size()) m = std::max(m, b->cwiseAbs().maxCoeff());
  return m;
}

inline void expectSameJacobian(const PointJacobian& analytic, const PointJacobian& differences, double tolerance) {
  const double scale = std::max(1.0, maxAbs(differences));
  const char* names[] = {"q", "qd", "qdd", "tau"};
  const Eigen::MatrixXd* a[] = {&analytic.q, &analytic.qd, &analytic.qdd, &analytic.tau};
  const Eigen::MatrixXd* d[] = {&differences.q, &differences.qd, &differences.qdd, &differences.tau};
  for (int b = 0; b < 4; ++b) {
    ASSERT_EQ(a[b]->rows(), d[b]->rows()) << names[b];
    ASSERT_EQ(a[b]->cols(), d[b]->cols()) << names[b];
    if (a[b]->size()) EXPECT_LT((*a[b] - *d[b]).cwiseAbs().maxCoeff(), tolerance * scale) << "block " << names[b];
  }
}

/// The constraint's jacobian() equals central differences of evaluate() over ALL inputs, and
/// every nonzero lies inside sparsity(); its hessian() equals differences of jacobian().
inline void expectConstraintDerivativesMatch(const SinglePointConstraint& c, LocalPoint& p, double tolerance = 1e-6) {
  PointState s = p.state();
  const int n = static_cast<int>(p.q.size());
  const int m = c.numRows();
  PointJacobian J, Jfd;
  c.jacobian(s, J);
  centralDifferences(
      s, m, [&c](const PointState& x, Eigen::Ref<Eigen::VectorXd> v) { c.evaluate(x, v); }, nullptr, Jfd);
  expectSameJacobian(J, Jfd, tolerance);
  PointSparsity sp;
  c.sparsity(n, sp);
  const PointSparsity::Mask* masks[] = {&sp.q, &sp.qd, &sp.qdd, &sp.tau};
  const Eigen::MatrixXd* blocks[] = {&Jfd.q, &Jfd.qd, &Jfd.qdd, &Jfd.tau};
  for (int b = 0; b < 4; ++b) {
    ASSERT_EQ(masks[b]->rows(), m);
    ASSERT_EQ(masks[b]->cols(), n);
    for (int r = 0; r < m; ++r)
      for (int i = 0; i < n; ++i)
        if (std::abs((*blocks[b])(r, i)) > 1e-9) EXPECT_TRUE((*masks[b])(r, i)) << "block " << b << " (" << r << ", " << i << ")";
  }
  if (m == 0) return;
  Eigen::VectorXd lambda = Eigen::VectorXd::LinSpaced(m, 0.7, -1.3);
  Eigen::MatrixXd H, Hfd;
  c.hessian(s, lambda, H);
  hessianByDifferences(
      s,
      [&](const PointState& x, PointJacobian& g) {
        PointJacobian Jx;
        c.jacobian(x, Jx);
        g.q = lambda.transpose() * Jx.q;
        g.qd = lambda.transpose() * Jx.qd;
        g.qdd = lambda.transpose() * Jx.qdd;
        g.tau = lambda.transpose() * Jx.tau;
      },
      Hfd);
  ASSERT_EQ(H.rows(), 4 * n);
  ASSERT_EQ(H.cols(), 4 * n);
  EXPECT_LT((H - Hfd).cwiseAbs().maxCoeff(), 1e-4 * std::max(1.0, Hfd.cwiseAbs().maxCoeff()));
}

/// The objective's integrandGradient() equals central differences of integrand(), and its
/// integrandHessian() equals differences of the gradient.
inline void expectObjectiveDerivativesMatch(const Objective& o, LocalPoint& p, double tolerance = 1e-6) {
  PointState s = p.state();
  const int n = static_cast<int>(p.q.size());
  PointJacobian g, gfd;
  o.integrandGradient(s, g);
  centralDifferences(
      s, 1, [&o](const PointState& x, Eigen::Ref<Eigen::VectorXd> v) { v[0] = o.integrand(x); }, nullptr, gfd);
  expectSameJacobian(g, gfd, tolerance);
  Eigen::MatrixXd H, Hfd;
  o.integrandHessian(s, H);
  hessianByDifferences(
      s, [&o](const PointState& x, PointJacobian& gx) { o.integrandGradient(x, gx); }, Hfd);
  ASSERT_EQ(H.rows(), 4 * n);
  EXPECT_LT((H - Hfd).cwiseAbs().maxCoeff(), 1e-4 * std::max(1.0, Hfd.cwiseAbs().maxCoeff()));
}

/// Runs f, expecting an InputError whose message contains every one of `parts`.
inline void expectInputError(const std::function<void()>& f, std::initializer_list<std::string> parts) {
  try {
    f();
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    for (const std::string& part : parts)
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << "'" << part << "' not in: " << e.what();
  }
}

}  // namespace spacetime::test
