#include "Core/Problem/SpacetimeProblem.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <thread>

#include "Core/Common/Text.h"

namespace spacetime {

namespace {

/// A nonzero of a point's kinematic maps P, V, A: `input` is the row of the stacked
/// (q, q', q''), 0 .. 3n - 1.
struct MapEntry {
  int input, col;
  double value;
};

/// The entry as it enters q, q' = V x / D or q'' = A x / D^2 (the variables are in normalized time).
double scaledEntry(const MapEntry& e, double D, int n) {
  const int block = e.input / n;
  return block == 0 ? e.value : block == 1 ? e.value / D : e.value / (D * D);
}

}  // namespace

/// A time at which the motion is evaluated: an evaluation point of the parameterization, or a
/// time a point constraint names. Its kinematics are dense blocks over the few variables it
/// touches (`cols`): q = P x[cols], q' = V x[cols] / D, q'' = A x[cols] / D^2 (D = tf - t0).
struct SpacetimeProblem::Point {
  double s = 0;
  double weight = 0;  // quadrature weight (evaluation points only)
  std::vector<int> cols;
  Eigen::MatrixXd P, V, A;
  /// P, V and A's nonzeros, which the chain rule runs over instead of multiplying the dense maps:
  /// they are sparse (a selection for collocation, a few basis functions for a spline).
  std::vector<MapEntry> mapEntries;
  bool needsTau = false;
  /// Forces constraints apply at markers here, linear in their own variables: F = map x[cols]
  /// (3 x cols). Their columns come after every trajectory column (zero in P, V, A).
  struct ForceTerm {
    int marker;
    Eigen::Matrix<double, 3, Eigen::Dynamic> map;
  };
  std::vector<ForceTerm> forces;
};

/// The motion and inverse dynamics at a point, and their derivatives.
struct SpacetimeProblem::PointValues {
  Eigen::VectorXd q, qd, qdd, tau;
  Eigen::MatrixXd M, dTauDq, dTauDqd;  // d tau / d q'' = M
  std::vector<MarkerForce> forces;     // the point's marker forces at x
  Eigen::MatrixXd dTauDx;              // tau's direct dependence on x[cols] (through the forces)
  // Scratch, kept per point so that evaluating it allocates nothing after the first time.
  Eigen::VectorXd xs;
  std::vector<Eigen::Matrix<double, Eigen::Dynamic, 3>> dTauDF;  // per force, d tau / dF
};

/// A constraint bound to one point: rows [firstRow, firstRow + rows) of g, and the structural
/// nonzeros of its Jacobian: (row, local column) pairs, local column == cols.size() meaning tf.
struct SpacetimeProblem::Binding {
  Constraint* constraint = nullptr;
  int point = 0;
  int firstRow = 0;
  int rows = 0;
  bool usesTau = false;  ///< some row depends on tau (its sparsity says so)
  std::vector<std::pair<int, int>> pattern;
  int firstEntry = 0;  ///< where its pattern's values start among the Jacobian's entries
};

/// A joint constraint bound to several points at once: its Jacobian runs over the union of their
/// columns (`cols`, then tf), `local[k][j]` being point k's column j in that union.
struct SpacetimeProblem::JointBinding {
  Constraint* constraint = nullptr;
  std::vector<int> points;
  int firstRow = 0;
  int rows = 0;
  std::vector<int> cols;
  std::vector<std::vector<int>> local;
  std::vector<std::pair<int, int>> pattern;  // (row, union column); cols.size() is tf
};

/// Two evaluation points adjacent in time, for objectives' pair terms: the union of their
/// columns, where each point's columns sit in it, and the Hessian entries of the union.
struct SpacetimeProblem::AdjacentPair {
  int a = 0, b = 0;
  double ds = 0;  // s_b - s_a
  std::vector<int> cols;
  std::vector<int> localA, localB;
  std::vector<int> hessianIndex;  // cols.size()^2
};

/// What hessianValues computes per point, kept between calls: its matrices are allocated once,
/// not on every call (Eigen's temporaries inside expressions still are).
struct SpacetimeProblem::PointHessian {
  Eigen::MatrixXd G;    // d(q, q', q'', tau) / d x[cols]: 4n x cols
  Eigen::MatrixXd Lin;  // the Lagrangian's Hessian over (q, q', q'', tau)
  Eigen::MatrixXd Hx;   // the point's Hessian over x[cols]
  Eigen::MatrixXd LinG;  // Lin G
  Eigen::VectorXd mu;   // the Lagrangian's weight on tau (exact Hessian)
  // A term's own block and gradient, the dynamics' curvature and its force cross term.
  Eigen::MatrixXd term, curvature, cross, crossHalf;
  PointJacobian gradient;
  // dynamicsCurvature's moved q, its gradients ([0] at the moved q, [1] at the point), its q'-q'
  // block and the q-q block before symmetrizing.
  Eigen::VectorXd wq, gq[2], gqd[2], gqdd[2];
  std::vector<Eigen::Vector3d> gF[2];
  Eigen::MatrixXd velocityCurvature, Hqq;
};

/// Per pair of adjacent points, for pair terms' Hessians.
struct SpacetimeProblem::PairHessian {
  Eigen::MatrixXd L, inputs, H;
  std::vector<int> used;  // the inputs L has entries in
  Eigen::MatrixXd usedL, usedInputs;
};

namespace {

/// Dense blocks of the three maps over the union of their nonzero columns.
void densify(const KinematicMaps& maps, std::vector<int>& cols, Eigen::MatrixXd& P,
             Eigen::MatrixXd& V, Eigen::MatrixXd& A) {
  std::set<int> columns;
  for (const SparseRows* m : {&maps.position, &maps.velocity, &maps.acceleration})
    for (int r = 0; r < m->outerSize(); ++r)
      for (SparseRows::InnerIterator it(*m, r); it; ++it) columns.insert(static_cast<int>(it.col()));
  cols.assign(columns.begin(), columns.end());
  std::map<int, int> local;
  for (size_t j = 0; j < cols.size(); ++j) local[cols[j]] = static_cast<int>(j);
  const int n = static_cast<int>(maps.position.rows());
  auto fill = [&](const SparseRows& m, Eigen::MatrixXd& out) {
    out.setZero(n, static_cast<int>(cols.size()));
    for (int r = 0; r < m.outerSize(); ++r)
      for (SparseRows::InnerIterator it(m, r); it; ++it) out(r, local[static_cast<int>(it.col())]) += it.value();
  };
  fill(maps.position, P);
  fill(maps.velocity, V);
  fill(maps.acceleration, A);
}

}  // namespace

SpacetimeProblem::SpacetimeProblem(const Model& model, TrajectoryParameterization& parameterization,
                                   std::vector<Objective*> objectives, std::vector<Constraint*> constraints,
                                   TimeSettings times)
    : model_(model),
      parameterization_(parameterization),
      objectives_(std::move(objectives)),
      constraints_(std::move(constraints)),
      times_(times),
      data_(model.createData()) {
  setNumThreads(1);
  n_ = model_.numCoordinates();
  if (!(times_.finalTime > times_.initialTime))
    throw Error("the final time (" + formatDouble(times_.finalTime) + ") must exceed the initial time (" +
                formatDouble(times_.initialTime) + ")");
  if (times_.freeFinalTime && !(times_.finalTimeLower > times_.initialTime &&
                                times_.finalTimeUpper >= times_.finalTimeLower))
    throw Error("final time bounds must satisfy initial time < lower <= upper");

  parameterization_.initialize(n_);
  numTrajectoryVariables_ = parameterization_.numVariables();
  numVariables_ = numTrajectoryVariables_ + (times_.freeFinalTime ? 1 : 0);

  ProblemInfo info{model_, times_.initialTime, times_.finalTime, times_.freeFinalTime};
  for (double s : parameterization_.evaluationTimes())
    info.evaluationTimes.push_back(times_.initialTime + s * (times_.finalTime - times_.initialTime));
  std::sort(info.evaluationTimes.begin(), info.evaluationTimes.end());
  for (Objective* o : objectives_) o->initialize(info);
  for (Constraint* c : constraints_) c->initialize(info);
  for (size_t ci = 0, given = constraints_.size(); ci < given; ++ci)
    for (Constraint* companion : constraints_[ci]->companions()) constraints_.push_back(companion);
  // Constraints' own variables (contact forces) follow the trajectory's and tf.
  for (Constraint* c : constraints_) {
    ownFirst_.push_back(numVariables_);
    numVariables_ += c->numOwnVariables();
    if (c->numOwnVariables() > 0 && times_.freeFinalTime)
      throw c->error("a constraint with variables of its own (contact forces over a time interval) needs a fixed "
                     "final time");
  }

  // Evaluation points first (k = 0..K-1), so that path terms index them directly.
  const auto s = parameterization_.evaluationTimes();
  const auto w = parameterization_.quadratureWeights();
  numEvaluationPoints_ = static_cast<int>(s.size());
  bool pathNeedsTau = false;
  bool anyPairs = false;
  for (Objective* o : objectives_) {
    pathNeedsTau |= (o->hasIntegral() && o->integrandUsesTau()) || o->hasPairs();
    anyPairs |= o->hasPairs();
  }
  for (Constraint* c : constraints_) {
    if (!c->isPath()) continue;
    PointSparsity sp;
    c->sparsity(n_, sp);
    pathNeedsTau |= sp.needsTau();
  }
  for (int k = 0; k < numEvaluationPoints_; ++k) {
    Point p;
    p.s = s[k];
    p.weight = w[k];
    p.needsTau = pathNeedsTau;
    densify(parameterization_.evaluationMaps(k), p.cols, p.P, p.V, p.A);
    points_.push_back(std::move(p));
  }

  // Points of point constraints, then the marker forces at every point, then the bindings.
  std::vector<std::vector<int>> constraintPoints(constraints_.size());
  for (size_t ci = 0; ci < constraints_.size(); ++ci) {
    Constraint* c = constraints_[ci];
    PointSparsity sp;
    c->sparsity(n_, sp);
    std::vector<int>& pointIndices = constraintPoints[ci];
    if (c->isPath()) {
      for (int k = 0; k < numEvaluationPoints_; ++k)
        if (c->appliesAt(pointTime(points_[k].s, times_.finalTime - times_.initialTime))) pointIndices.push_back(k);
    } else {
      for (const TimePoint& t : c->times()) {
        Point p;
        p.s = toNormalized(t, *c);
        p.needsTau = sp.needsTau();
        densify(parameterization_.mapsAt(p.s), p.cols, p.P, p.V, p.A);
        pointIndices.push_back(static_cast<int>(points_.size()));
        points_.push_back(std::move(p));
      }
    }
  }
  attachMarkerForces();
  for (Point& p : points_) {
    const Eigen::MatrixXd* maps[3] = {&p.P, &p.V, &p.A};
    for (int block = 0; block < 3; ++block)
      for (int j = 0; j < maps[block]->cols(); ++j)
        for (int i = 0; i < n_; ++i)
          if ((*maps[block])(i, j) != 0) p.mapEntries.push_back({block * n_ + i, j, (*maps[block])(i, j)});
  }

  // Bind each constraint to its points and work out its structural nonzeros.
  int row = 0;
  for (size_t ci = 0; ci < constraints_.size(); ++ci) {
    Constraint* c = constraints_[ci];
    PointSparsity sp;
    c->sparsity(n_, sp);
    const int m = c->numRows();
    const std::vector<int>& pointIndices = constraintPoints[ci];
    if (c->isJoint()) {
      jointBindings_.push_back(bindJointly(c, pointIndices, sp, row));
      row += m;
      continue;
    }
    for (int pi : pointIndices) {
      const Point& p = points_[pi];
      Binding b;
      b.constraint = c;
      b.point = pi;
      b.firstRow = row;
      b.rows = m;
      b.usesTau = sp.needsTau();
      const int nc = static_cast<int>(p.cols.size());
      for (int r = 0; r < m; ++r) {
        const bool anyTau = sp.tau.row(r).any();
        for (int j = 0; j < nc; ++j) {
          bool nonzero = anyTau;  // tau depends on every coordinate's q, q', q''
          for (int i = 0; i < n_ && !nonzero; ++i)
            nonzero = (sp.q(r, i) && p.P(i, j) != 0) || (sp.qd(r, i) && p.V(i, j) != 0) ||
                      (sp.qdd(r, i) && p.A(i, j) != 0);
          if (nonzero) b.pattern.emplace_back(r, j);
        }
        if (times_.freeFinalTime && (anyTau || sp.qd.row(r).any() || sp.qdd.row(r).any()))
          b.pattern.emplace_back(r, nc);
      }
      row += m;
      bindings_.push_back(std::move(b));
    }
  }
  bindingsAtPoint_.assign(points_.size(), {});
  for (size_t bi = 0; bi < bindings_.size(); ++bi) bindingsAtPoint_[bindings_[bi].point].push_back(static_cast<int>(bi));
  linearFirstRow_ = row;
  assembleLinearConstraints();
  numConstraints_ = row + static_cast<int>(linearA_.rows());
  numJacobianEntries_ = static_cast<int>(linearA_.nonZeros());
  // Entries in jacobianStructure's order: per binding, then joint bindings, then the linear rows.
  numPointJacobianEntries_ = 0;
  for (Binding& b : bindings_) {
    b.firstEntry = numPointJacobianEntries_;
    numPointJacobianEntries_ += static_cast<int>(b.pattern.size());
  }
  numJacobianEntries_ += numPointJacobianEntries_;
  for (const JointBinding& b : jointBindings_) numJacobianEntries_ += static_cast<int>(b.pattern.size());
  values_.resize(points_.size());

  // Hessian structure: every pair of columns that share a point.
  std::map<std::pair<int, int>, int> entries;
  for (const Point& p : points_) {
    const int nc = static_cast<int>(p.cols.size());
    std::vector<int> index(nc * nc, -1);
    for (int a = 0; a < nc; ++a)
      for (int b = 0; b < nc; ++b) {
        const auto key = std::make_pair(std::max(p.cols[a], p.cols[b]), std::min(p.cols[a], p.cols[b]));
        auto it = entries.find(key);
        if (it == entries.end()) {
          it = entries.emplace(key, static_cast<int>(hessianRows_.size())).first;
          hessianRows_.push_back(key.first);
          hessianCols_.push_back(key.second);
        }
        index[a * nc + b] = it->second;
      }
    hessianIndex_.push_back(std::move(index));
  }
  if (anyPairs) {
    Objective::PairInputs pairUses{false, false, false, false};
    for (const Objective* o : objectives_) {
      if (!o->hasPairs()) continue;
      const Objective::PairInputs u = o->pairInputs();
      pairUses.q |= u.q;
      pairUses.qd |= u.qd;
      pairUses.qdd |= u.qdd;
      pairUses.tau |= u.tau;
    }
    std::vector<int> order(numEvaluationPoints_);
    for (int k = 0; k < numEvaluationPoints_; ++k) order[k] = k;
    std::stable_sort(order.begin(), order.end(), [&](int i, int j) { return points_[i].s < points_[j].s; });
    for (size_t k = 0; k + 1 < order.size(); ++k) {
      AdjacentPair pair;
      pair.a = order[k];
      pair.b = order[k + 1];
      pair.ds = points_[pair.b].s - points_[pair.a].s;
      if (!(pair.ds > 1e-12)) continue;  // coincident points have no difference quotient
      // The union of the columns the pair terms can meet (all of a point's when one uses tau).
      auto meets = [&](const Point& p, int j) {
        return pairUses.tau || (pairUses.q && !p.P.col(j).isZero(0)) || (pairUses.qd && !p.V.col(j).isZero(0)) ||
               (pairUses.qdd && !p.A.col(j).isZero(0));
      };
      std::set<int> all;
      for (int pi : {pair.a, pair.b})
        for (size_t j = 0; j < points_[pi].cols.size(); ++j)
          if (meets(points_[pi], static_cast<int>(j))) all.insert(points_[pi].cols[j]);
      pair.cols.assign(all.begin(), all.end());
      auto place = [&](const Point& p, std::vector<int>& local) {
        for (size_t j = 0; j < p.cols.size(); ++j)
          local.push_back(meets(p, static_cast<int>(j))
                              ? static_cast<int>(std::lower_bound(pair.cols.begin(), pair.cols.end(), p.cols[j]) -
                                                 pair.cols.begin())
                              : -1);  // a column the pair terms do not meet
      };
      place(points_[pair.a], pair.localA);
      place(points_[pair.b], pair.localB);
      const int nu = static_cast<int>(pair.cols.size());
      pair.hessianIndex.assign(nu * nu, -1);
      for (int i = 0; i < nu; ++i)
        for (int j = 0; j <= i; ++j) {
          const auto key = std::make_pair(pair.cols[i], pair.cols[j]);  // sorted: i >= j
          auto it = entries.find(key);
          if (it == entries.end()) {
            it = entries.emplace(key, static_cast<int>(hessianRows_.size())).first;
            hessianRows_.push_back(key.first);
            hessianCols_.push_back(key.second);
          }
          pair.hessianIndex[i * nu + j] = it->second;
        }
      pairs_.push_back(std::move(pair));
    }
  }
  if (times_.freeFinalTime) {
    // The final time's row: it meets every variable (it scales every speed and acceleration).
    const int t = numTrajectoryVariables_;
    for (int j = 0; j <= t; ++j) {
      const auto key = std::make_pair(t, j);
      auto it = entries.find(key);
      if (it == entries.end()) {
        it = entries.emplace(key, static_cast<int>(hessianRows_.size())).first;
        hessianRows_.push_back(t);
        hessianCols_.push_back(j);
      }
      finalTimeHessianIndex_.push_back(it->second);
    }
  }
  initialGuess_ = generateInitialGuess();
}

void SpacetimeProblem::hessianStructure(std::vector<int>& rows, std::vector<int>& cols) const {
  rows = hessianRows_;
  cols = hessianCols_;
}

void SpacetimeProblem::hessianValues(const Eigen::VectorXd& x, double objectiveFactor,
                                     const Eigen::VectorXd& multipliers, Eigen::VectorXd& values) {
  evaluate(x, true);
  values.setZero(static_cast<int>(hessianRows_.size()));
  const double D = duration(x);
  // Per point, the Hessian over its columns x[cols] of everything evaluated there: Lin over the
  // point's inputs u = (q, q', q'', tau), summed over its terms first, then carried to the
  // columns once, Hx = G^T Lin G with G = du / d x[cols], plus what depends on x[cols] otherwise
  // (the contact forces' cross term).
  // With the exact Hessian: per point, the weight mu of tau in the Lagrangian (d L / d tau).
  const bool exact = hessianKind_ == HessianKind::Exact;
  pointHessians_.resize(points_.size());
  // The objectives' integrands, per point in parallel (each point's sums in objective order).
  forEachPoint(static_cast<int>(points_.size()), [&](int k, ModelData& data) {
    PointHessian& w = pointHessians_[k];
    inputsByColumns(points_[k], values_[k], D, w.G);
    w.Lin.setZero(w.G.rows(), w.G.rows());
    w.Hx.setZero(w.G.cols(), w.G.cols());
    if (exact) w.mu.setZero(n_);
    if (k >= numEvaluationPoints_) return;
    const PointValues& v = values_[k];
    const PointState state{pointTime(points_[k].s, D), v.q, v.qd, v.qdd, v.tau, model_, data};
    for (const Objective* o : objectives_) {
      if (!o->hasIntegral()) continue;
      const double c = objectiveFactor * o->weight * D * points_[k].weight;
      o->integrandHessian(state, w.term);
      w.Lin += c * w.term;
      if (exact && points_[k].needsTau) {
        o->integrandGradient(state, w.gradient);
        w.mu += c * w.gradient.tau.row(0).transpose();
      }
    }
  });
  // Pair terms' weight on tau (none for those whose pairInputs leave tau out: a jerk term).
  PointJacobian ga, gb;
  for (const Objective* o : objectives_) {
    if (exact && o->hasPairs() && o->pairInputs().tau) {
      double gdt;
      for (const AdjacentPair& pair : pairs_) {
        const PointValues& va = values_[pair.a];
        const PointValues& vb = values_[pair.b];
        const PointState a{pointTime(points_[pair.a].s, D), va.q, va.qd, va.qdd, va.tau, model_, *data_};
        const PointState b{pointTime(points_[pair.b].s, D), vb.q, vb.qd, vb.qdd, vb.tau, model_, *data_};
        o->pairGradient(a, b, pair.ds * D, ga, gb, gdt);
        pointHessians_[pair.a].mu += objectiveFactor * o->weight * ga.tau.row(0).transpose();
        pointHessians_[pair.b].mu += objectiveFactor * o->weight * gb.tau.row(0).transpose();
      }
    }
  }
  // Joint constraints: their weight on tau (they add no curvature of their own: exact when linear).
  std::vector<PointJacobian> jointJacobians;
  for (const JointBinding& b : jointBindings_) {
    if (!exact) break;
    const Eigen::VectorXd lambda = multipliers.segment(b.firstRow, b.rows);
    if (lambda.isZero(0)) continue;
    b.constraint->jacobianJoint(jointStates(b, D), jointJacobians);
    for (size_t k = 0; k < b.points.size(); ++k)
      if (points_[b.points[k]].needsTau) pointHessians_[b.points[k]].mu += jointJacobians[k].tau.transpose() * lambda;
  }
  // Per point in parallel (each point's Lin, mu and Hx are its own; a constraint's hessian() and
  // jacobian() see only the point and that thread's ModelData): the constraint rows there, then
  // with the exact Hessian the curvature of mu^T tau, then Hx += G^T Lin G.
  bindingMultipliers_.resize(bindings_.size());
  bindingJacobians_.resize(bindings_.size());
  forEachPoint(static_cast<int>(points_.size()), [&](int pi, ModelData& data) {
    const Point& p = points_[pi];
    const PointValues& v = values_[pi];
    PointHessian& w = pointHessians_[pi];
    const PointState state{pointTime(p.s, D), v.q, v.qd, v.qdd, v.tau, model_, data};
    for (int bi : bindingsAtPoint_[pi]) {
      const Binding* b = &bindings_[bi];
      Eigen::VectorXd& lambda = bindingMultipliers_[bi];
      lambda = multipliers.segment(b->firstRow, b->rows);
      if (lambda.isZero(0)) continue;
      b->constraint->hessian(state, lambda, w.term);
      w.Lin += w.term;
      if (exact && b->usesTau) {  // its weight on tau (a kinematic row has none)
        // Into the binding's own workspace (jacobianValues' too): its shape is the binding's, so
        // it is not reallocated as the point's bindings of other row counts come and go.
        PointJacobian& J = bindingJacobians_[bi].gradient;
        b->constraint->jacobian(state, J);
        w.mu += J.tau.transpose() * lambda;
      }
    }
    if (exact && p.needsTau && !w.mu.isZero(0)) {
      dynamicsCurvature(pi, w, data);
      w.Lin.topLeftCorner(3 * n_, 3 * n_) += w.curvature;  // G's first 3n rows: (P, V / D, A / D^2)
      if (!p.forces.empty()) {
        // Contact forces: d^2(mu^T tau) / dq dy, tau = ... - J(q)^T F(y).
        w.crossHalf.setZero(w.Hx.rows(), w.Hx.cols());  // P^T cross, by P's entries
        for (const MapEntry& e : p.mapEntries)
          if (e.input < n_) w.crossHalf.row(e.col) += e.value * w.cross.row(e.input);
        w.Hx += w.crossHalf + w.crossHalf.transpose();
      }
    }
    if (!w.Lin.isZero(0)) {
      // Hx += G^T Lin G with G = [K; T]: K, the maps' rows, by its entries (sparse), T, tau's
      // rows, by products (dense).
      const auto T = w.G.bottomRows(n_);
      w.LinG.setZero(w.G.rows(), w.G.cols());
      for (const MapEntry& e : p.mapEntries) w.LinG.col(e.col) += w.G(e.input, e.col) * w.Lin.col(e.input);
      if (p.needsTau) w.LinG.noalias() += w.Lin.rightCols(n_) * T;
      for (const MapEntry& e : p.mapEntries) w.Hx.row(e.col) += w.G(e.input, e.col) * w.LinG.row(e.input);
      if (p.needsTau) w.Hx.noalias() += T.transpose() * w.LinG.bottomRows(n_);
    }
  });
  for (size_t pi = 0; pi < points_.size(); ++pi) {
    const int nc = static_cast<int>(points_[pi].cols.size());
    for (int a = 0; a < nc; ++a)
      for (int c = 0; c <= a; ++c) {
        // cols are sorted and distinct: each unordered pair of variables once.
        values[hessianIndex_[pi][a * nc + c]] += pointHessians_[pi].Hx(a, c);
      }
  }
  // Pair terms couple adjacent points: their Hessian runs over the union of both points' columns.
  // Per pair in parallel (each its own product), then added in pair order.
  pairHessians_.resize(pairs_.size());
  for (const Objective* o : objectives_) {
    if (!o->hasPairs()) continue;
    forEachPoint(static_cast<int>(pairs_.size()), [&](int k, ModelData& data) {
      const AdjacentPair& pair = pairs_[k];
      PairHessian& w = pairHessians_[k];
      const PointValues& va = values_[pair.a];
      const PointValues& vb = values_[pair.b];
      const PointState a{pointTime(points_[pair.a].s, D), va.q, va.qd, va.qdd, va.tau, model_, data};
      const PointState b{pointTime(points_[pair.b].s, D), vb.q, vb.qd, vb.qdd, vb.tau, model_, data};
      o->pairHessian(a, b, pair.ds * D, w.L);
      // d(inputs of a, inputs of b) / d(union variables): blocks chain * Z per point.
      const int nu = static_cast<int>(pair.cols.size());
      w.inputs.setZero(8 * n_, nu);
      for (int side = 0; side < 2; ++side) {
        const int pi = side == 0 ? pair.a : pair.b;
        const std::vector<int>& where = side == 0 ? pair.localA : pair.localB;
        for (size_t j = 0; j < points_[pi].cols.size(); ++j)
          if (where[j] >= 0) w.inputs.block(4 * n_ * side, where[j], 4 * n_, 1) += pointHessians_[pi].G.col(j);
      }
      // Over the inputs the term has curvature in only (a jerk term: the q'' of both points, 12
      // of luxo_jump's 48): the rest of L is zero, and the product over all of them took most of
      // the Hessian's time.
      w.used.clear();
      for (int r = 0; r < w.L.rows(); ++r)
        if (!w.L.row(r).isZero(0)) w.used.push_back(r);
      w.usedL = w.L(w.used, w.used);
      w.usedInputs = w.inputs(w.used, Eigen::all);
      w.H.noalias() = (objectiveFactor * o->weight) * w.usedInputs.transpose() * w.usedL * w.usedInputs;
    });
    for (size_t k = 0; k < pairs_.size(); ++k) {
      const AdjacentPair& pair = pairs_[k];
      const int nu = static_cast<int>(pair.cols.size());
      for (int i = 0; i < nu; ++i)
        for (int j = 0; j <= i; ++j) values[pair.hessianIndex[i * nu + j]] += pairHessians_[k].H(i, j);
    }
  }
  if (times_.freeFinalTime) {
    // The final time's row and column: central differences, in tf alone, of the Lagrangian's
    // gradient (the per-point terms above hold the duration fixed).
    const int t = numTrajectoryVariables_;
    const double h = 1e-6 * std::max(1.0, std::abs(x[t]));
    std::vector<int> rows, cols;
    jacobianStructure(rows, cols);
    auto lagrangianGradient = [&](const Eigen::VectorXd& at) {
      Eigen::VectorXd g, jacobian;
      objectiveGradient(at, g);
      g *= objectiveFactor;
      jacobianValues(at, jacobian);
      for (size_t k = 0; k < rows.size(); ++k) g[cols[k]] += multipliers[rows[k]] * jacobian[k];
      return g;
    };
    Eigen::VectorXd plus = x, minus = x;
    plus[t] += h;
    minus[t] -= h;
    const Eigen::VectorXd column = (lagrangianGradient(plus) - lagrangianGradient(minus)) / (2 * h);
    for (int j = 0; j <= t; ++j) values[finalTimeHessianIndex_[j]] = column[j];
    evaluate(x, true);  // leave the cache at x
  }
}

SpacetimeProblem::~SpacetimeProblem() = default;

void SpacetimeProblem::attachMarkerForces() {
  const double D = times_.finalTime - times_.initialTime;
  std::vector<MarkerForceMap> maps;
  for (Point& p : points_) {
    // (marker, global column, 3-vector) of every force term at this point's time.
    struct Entry {
      int marker;
      std::vector<std::pair<int, Eigen::Vector3d>> columns;
    };
    std::vector<Entry> entries;
    std::set<int> extra;
    for (size_t ci = 0; ci < constraints_.size(); ++ci) {
      if (constraints_[ci]->numOwnVariables() == 0) continue;
      maps.clear();
      constraints_[ci]->markerForces(pointTime(p.s, D), maps);
      for (const MarkerForceMap& m : maps) {
        Entry e{m.marker, {}};
        for (int j = 0; j < m.map.cols(); ++j)
          if (!m.map.col(j).isZero(0)) {
            e.columns.emplace_back(ownFirst_[ci] + j, m.map.col(j));
            extra.insert(ownFirst_[ci] + j);
          }
        if (!e.columns.empty()) entries.push_back(std::move(e));
      }
    }
    if (entries.empty()) continue;
    // Own variables come after every trajectory column: appending keeps cols sorted.
    const int before = static_cast<int>(p.cols.size());
    p.cols.insert(p.cols.end(), extra.begin(), extra.end());
    const int nc = static_cast<int>(p.cols.size());
    for (Eigen::MatrixXd* block : {&p.P, &p.V, &p.A}) {
      block->conservativeResize(Eigen::NoChange, nc);
      block->rightCols(nc - before).setZero();
    }
    for (const Entry& e : entries) {
      Point::ForceTerm term{e.marker, Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, nc)};
      for (const auto& [column, coefficients] : e.columns) {
        const int local = static_cast<int>(std::lower_bound(p.cols.begin(), p.cols.end(), column) - p.cols.begin());
        term.map.col(local) += coefficients;
      }
      p.forces.push_back(std::move(term));
    }
  }
}

void SpacetimeProblem::assembleLinearConstraints() {
  // The parameterization's rows, then each constraint's rows on its own variables.
  SparseRows A;
  Eigen::VectorXd lower, upper;
  std::vector<Eigen::Triplet<double>> triplets;
  std::vector<double> lo, hi;
  int row = 0;
  auto append = [&](const SparseRows& block, const Eigen::VectorXd& l, const Eigen::VectorXd& u, int firstColumn) {
    for (int r = 0; r < block.outerSize(); ++r)
      for (SparseRows::InnerIterator it(block, r); it; ++it)
        triplets.emplace_back(row + r, firstColumn + static_cast<int>(it.col()), it.value());
    lo.insert(lo.end(), l.data(), l.data() + l.size());
    hi.insert(hi.end(), u.data(), u.data() + u.size());
    row += static_cast<int>(block.rows());
  };
  parameterization_.linearConstraints(A, lower, upper);
  append(A, lower, upper, 0);
  for (size_t ci = 0; ci < constraints_.size(); ++ci) {
    ownLinearFirst_.push_back(row);
    if (constraints_[ci]->numOwnVariables() == 0) continue;
    constraints_[ci]->ownLinearConstraints(A, lower, upper);
    append(A, lower, upper, ownFirst_[ci]);
  }
  linearA_.resize(row, numVariables_);
  linearA_.setFromTriplets(triplets.begin(), triplets.end());
  linearLower_ = Eigen::Map<Eigen::VectorXd>(lo.data(), static_cast<Eigen::Index>(lo.size()));
  linearUpper_ = Eigen::Map<Eigen::VectorXd>(hi.data(), static_cast<Eigen::Index>(hi.size()));
}

void SpacetimeProblem::chainRule(const Point& p, const PointValues& v, const PointJacobian& J, double D,
                                 Chained& out) const {
  Eigen::MatrixXd& eq = out.eq;
  Eigen::MatrixXd& eqd = out.eqd;
  Eigen::MatrixXd& eqdd = out.eqdd;
  eq = J.q;
  eqd = J.qd;
  eqdd = J.qdd;
  if (p.needsTau) {
    eq += J.tau * v.dTauDq;
    eqd += J.tau * v.dTauDqd;
    eqdd += J.tau * v.M;
  }
  // columns = eq P + eqd V / D + eqdd A / D^2, by the maps' entries.
  out.columns.setZero(eq.rows(), static_cast<int>(p.cols.size()));
  const Eigen::MatrixXd* blocks[3] = {&eq, &eqd, &eqdd};
  for (const MapEntry& e : p.mapEntries)
    out.columns.col(e.col) += scaledEntry(e, D, n_) * blocks[e.input / n_]->col(e.input % n_);
  if (p.needsTau && !p.forces.empty()) out.columns += J.tau * v.dTauDx;
  if (times_.freeFinalTime) out.finalTime = eqd * (-v.qd / D) + eqdd * (-2 * v.qdd / D);
}

void SpacetimeProblem::inputsByColumns(const Point& p, const PointValues& v, double D, Eigen::MatrixXd& G) const {
  // d(q, q', q'', tau) / d x[cols], 4n x cols: (P, V / D, A / D^2) and tau's rows
  // dTauDq P + dTauDqd V / D + M A / D^2 (+ dTauDx), by the maps' entries.
  const int nc = static_cast<int>(p.cols.size());
  G.setZero(4 * n_, nc);
  const Eigen::MatrixXd* tauBlocks[3] = {&v.dTauDq, &v.dTauDqd, &v.M};
  for (const MapEntry& e : p.mapEntries) {
    const double value = scaledEntry(e, D, n_);
    G(e.input, e.col) = value;
    if (p.needsTau) G.bottomRows(n_).col(e.col) += value * tauBlocks[e.input / n_]->col(e.input % n_);
  }
  if (p.needsTau && !p.forces.empty()) G.bottomRows(n_) += v.dTauDx;
}

void SpacetimeProblem::dynamicsCurvature(int pi, PointHessian& w, ModelData& data) const {
  // phi(z) = mu^T tau(q, q', q'', F). Its gradient is analytic (reverse mode on the tree). One
  // forward difference of that gradient per entry of q gives the q rows: the q-q, q-q', q-q''
  // blocks and the q-F cross terms (none for a floating base's translations, on which tau does
  // not depend: Model::isBaseTranslation). Why forward, with a step of sqrt(eps) relative: it
  // costs one gradient per entry instead of central differences' two, and its error (about
  // 1e-8 relative, against 1e-10) is far below what Newton's steps notice: over guesses moved
  // by 1e-9 the same iteration counts, optima and replays as with central differences
  // (Tests/Benchmarks/RESULTS.md). The rest follows from the structure of tau = M(q) q'' +
  // c(q, q') + g(q) - J(q)^T F, with c homogeneous quadratic in q' (the velocity products of
  // recursive Newton-Euler): phi = q'^T K(q) q' + (terms without q'), so d phi / d q' = 2 K q'
  // at any q'', F, and the q'-q' block, 2 K, has the gradient's q' part at q' = e_i as its
  // column i, exactly (Model::inverseDynamicsVelocityCurvature: the velocity part of n gradients,
  // where differences would take 2n whole ones). phi is linear in q'' and
  // in F: the (q'', q'') and (q'', q') blocks are zero, and q' does not meet F.
  const Point& p = points_[pi];
  const PointValues& v = values_[pi];
  const int nc = static_cast<int>(p.cols.size());
  const Eigen::VectorXd& mu = w.mu;
  Eigen::MatrixXd& H = w.curvature;
  Eigen::MatrixXd& C = w.cross;
  H.setZero(3 * n_, 3 * n_);
  C.setZero(p.forces.empty() ? 0 : n_, p.forces.empty() ? 0 : nc);
  Eigen::VectorXd& wq = w.wq;
  wq = v.q;
  Eigen::VectorXd* gq = w.gq;
  Eigen::VectorXd* gqd = w.gqd;
  Eigen::VectorXd* gqdd = w.gqdd;
  std::vector<Eigen::Vector3d>* gF = w.gF;
  // The gradient at the point itself, then one forward difference per entry of q (divided by
  // the step as represented in floating point).
  model_.inverseDynamicsGradient(data, wq, v.qd, v.qdd, v.forces, mu, gq[1], gqd[1], gqdd[1], gF[1]);
  for (int i = 0; i < n_; ++i) {
    if (model_.isBaseTranslation(i)) continue;  // tau does not depend on it: its rows are zero
    const double z = wq[i];
    const double h = 1.5e-8 * std::max(1.0, std::abs(z));
    wq[i] = z + h;
    const double step = wq[i] - z;  // the step as represented
    model_.inverseDynamicsGradient(data, wq, v.qd, v.qdd, v.forces, mu, gq[0], gqd[0], gqdd[0], gF[0]);
    wq[i] = z;
    H.block(i, 0, 1, n_) = ((gq[0] - gq[1]) / step).transpose();
    H.block(i, n_, 1, n_) = ((gqd[0] - gqd[1]) / step).transpose();
    H.block(i, 2 * n_, 1, n_) = ((gqdd[0] - gqdd[1]) / step).transpose();  // d(mu^T M)/dq_i
    for (size_t f = 0; f < p.forces.size(); ++f)
      C.row(i) += ((gF[0][f] - gF[1][f]) / step).transpose() * p.forces[f].map;
  }
  // The differenced q-q block is symmetric up to the differences' error, the q'-q' block up to
  // rounding: average them. The q'-q and q''-q blocks are the transposes of the q rows.
  model_.inverseDynamicsVelocityCurvature(data, v.q, mu, w.velocityCurvature);
  const Eigen::MatrixXd& Kvv = w.velocityCurvature;
  H.block(n_, n_, n_, n_) = (Kvv + Kvv.transpose()) / 2;
  Eigen::MatrixXd& Hqq = w.Hqq;
  Hqq = H.topLeftCorner(n_, n_);
  H.topLeftCorner(n_, n_) = (Hqq + Hqq.transpose()) / 2;
  H.block(n_, 0, n_, n_) = H.block(0, n_, n_, n_).transpose();
  H.block(2 * n_, 0, n_, n_) = H.block(0, 2 * n_, n_, n_).transpose();
}

SpacetimeProblem::JointBinding SpacetimeProblem::bindJointly(Constraint* c, const std::vector<int>& pointIndices,
                                                             const PointSparsity& sp, int firstRow) const {
  JointBinding b;
  b.constraint = c;
  b.points = pointIndices;
  b.firstRow = firstRow;
  b.rows = c->numRows();
  std::set<int> all;
  for (int pi : pointIndices) all.insert(points_[pi].cols.begin(), points_[pi].cols.end());
  b.cols.assign(all.begin(), all.end());
  for (int pi : pointIndices) {
    std::vector<int> local;
    for (int col : points_[pi].cols)
      local.push_back(static_cast<int>(std::lower_bound(b.cols.begin(), b.cols.end(), col) - b.cols.begin()));
    b.local.push_back(std::move(local));
  }
  const int nu = static_cast<int>(b.cols.size());
  for (int r = 0; r < b.rows; ++r) {
    std::set<int> touched;
    const bool anyTau = sp.tau.row(r).any();
    for (size_t k = 0; k < pointIndices.size(); ++k) {
      const Point& p = points_[pointIndices[k]];
      for (size_t j = 0; j < p.cols.size(); ++j) {
        bool nonzero = anyTau;
        for (int i = 0; i < n_ && !nonzero; ++i)
          nonzero = (sp.q(r, i) && p.P(i, j) != 0) || (sp.qd(r, i) && p.V(i, j) != 0) ||
                    (sp.qdd(r, i) && p.A(i, j) != 0);
        if (nonzero) touched.insert(b.local[k][j]);
      }
    }
    for (int j : touched) b.pattern.emplace_back(r, j);
    if (times_.freeFinalTime && (anyTau || sp.qd.row(r).any() || sp.qdd.row(r).any())) b.pattern.emplace_back(r, nu);
  }
  return b;
}

std::vector<PointState> SpacetimeProblem::jointStates(const JointBinding& b, double duration) const {
  std::vector<PointState> states;
  for (int pi : b.points) {
    const PointValues& v = values_[pi];
    states.push_back(PointState{pointTime(points_[pi].s, duration), v.q, v.qd, v.qdd, v.tau, model_, *data_});
  }
  return states;
}

double SpacetimeProblem::toNormalized(const TimePoint& time, const Component& owner) const {
  switch (time.kind) {
    case TimePoint::Kind::Start: return 0;
    case TimePoint::Kind::End: return 1;
    case TimePoint::Kind::Seconds: break;
  }
  if (times_.freeFinalTime && time.seconds != times_.initialTime)
    throw owner.error("a time in seconds (" + formatDouble(time.seconds) +
                      ") needs a fixed final time; with a free final time use 'start' or 'end'");
  const double s = (time.seconds - times_.initialTime) / (times_.finalTime - times_.initialTime);
  if (s < -1e-12 || s > 1 + 1e-12)
    throw owner.error("time " + formatDouble(time.seconds) + " s is outside the problem's time range [" +
                      formatDouble(times_.initialTime) + ", " + formatDouble(times_.finalTime) + "]");
  return std::clamp(s, 0.0, 1.0);
}

double SpacetimeProblem::finalTime(const Eigen::VectorXd& x) const {
  return times_.freeFinalTime ? x[numTrajectoryVariables_] : times_.finalTime;
}

double SpacetimeProblem::duration(const Eigen::VectorXd& x) const {
  return finalTime(x) - times_.initialTime;
}

double SpacetimeProblem::pointTime(double s, double duration) const {
  return times_.initialTime + s * duration;
}

void SpacetimeProblem::setNumThreads(int numThreads) {
  if (numThreads <= 0) numThreads = std::max(1u, std::thread::hardware_concurrency());
  threadData_.clear();
  for (int t = 0; t < numThreads; ++t) threadData_.push_back(model_.createData());
  workers_ = numThreads > 1 ? std::make_unique<WorkerPool>(numThreads) : nullptr;
}

void SpacetimeProblem::evaluatePoint(int pi, const Eigen::VectorXd& x, bool derivatives, ModelData& data) {
  const Point& p = points_[pi];
  PointValues& v = values_[pi];
  const double D = duration(x);
  v.xs.resize(static_cast<Eigen::Index>(p.cols.size()));
  for (size_t j = 0; j < p.cols.size(); ++j) v.xs[j] = x[p.cols[j]];
  v.q.noalias() = p.P * v.xs;
  v.qd.noalias() = p.V * v.xs / D;
  v.qdd.noalias() = p.A * v.xs / (D * D);
  if (!p.needsTau) {
    v.tau.setZero(n_);
    return;
  }
  v.forces.resize(p.forces.size());
  for (size_t f = 0; f < p.forces.size(); ++f) v.forces[f] = MarkerForce{p.forces[f].marker, p.forces[f].map * v.xs};
  if (!derivatives) {
    model_.inverseDynamics(data, v.q, v.qd, v.qdd, v.forces, v.tau);
    return;
  }
  // tau with its exact Jacobian in (q, q', q'', F): one inverse dynamics and n reverse sweeps
  // (central differences would cost 4n inverse dynamics and be accurate to about 1e-10 only).
  // d tau / d q'' is the mass matrix M; the force columns go through each force's map.
  model_.inverseDynamicsJacobian(data, v.q, v.qd, v.qdd, v.forces, v.tau, v.dTauDq, v.dTauDqd, v.M, v.dTauDF);
  if (!p.forces.empty()) {
    v.dTauDx.setZero(n_, static_cast<Eigen::Index>(p.cols.size()));
    for (size_t f = 0; f < p.forces.size(); ++f) v.dTauDx.noalias() += v.dTauDF[f] * p.forces[f].map;
  }
}

void SpacetimeProblem::forEachPoint(int count, const std::function<void(int, ModelData&)>& work) {
  // Points are independent: contiguous blocks of them per thread, each with its own ModelData.
  const int numThreads = std::min<int>(static_cast<int>(threadData_.size()), count);
  if (numThreads <= 1) {
    for (int i = 0; i < count; ++i) work(i, *threadData_.at(0));
    return;
  }
  workers_->run([&](int t) {
    if (t >= numThreads) return;
    for (int i = t * count / numThreads; i < (t + 1) * count / numThreads; ++i) work(i, *threadData_[t]);
  });
}

void SpacetimeProblem::evaluate(const Eigen::VectorXd& x, bool derivatives) {
  if (cacheValid_ && (cacheHasDerivatives_ || !derivatives) && x.size() == cachedX_.size() &&
      x == cachedX_)
    return;
  forEachPoint(static_cast<int>(points_.size()),
               [&](int p, ModelData& data) { evaluatePoint(p, x, derivatives, data); });
  cachedX_ = x;
  cacheValid_ = true;
  cacheHasDerivatives_ = derivatives;
}

void SpacetimeProblem::variableBounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const {
  const double inf = std::numeric_limits<double>::infinity();
  lower = Eigen::VectorXd::Constant(numVariables_, -inf);
  upper = Eigen::VectorXd::Constant(numVariables_, inf);
  if (times_.freeFinalTime) {
    lower[numTrajectoryVariables_] = times_.finalTimeLower;
    upper[numTrajectoryVariables_] = times_.finalTimeUpper;
  }
  Eigen::VectorXd l, u;
  for (size_t ci = 0; ci < constraints_.size(); ++ci) {
    const int m = constraints_[ci]->numOwnVariables();
    if (m == 0) continue;
    constraints_[ci]->ownVariableBounds(l, u);
    lower.segment(ownFirst_[ci], m) = l;
    upper.segment(ownFirst_[ci], m) = u;
  }
}

void SpacetimeProblem::constraintBounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const {
  lower.resize(numConstraints_);
  upper.resize(numConstraints_);
  Eigen::VectorXd l, u;
  for (const Binding& b : bindings_) {
    b.constraint->bounds(l, u);
    lower.segment(b.firstRow, b.rows) = l;
    upper.segment(b.firstRow, b.rows) = u;
  }
  for (const JointBinding& b : jointBindings_) {
    b.constraint->bounds(l, u);
    lower.segment(b.firstRow, b.rows) = l;
    upper.segment(b.firstRow, b.rows) = u;
  }
  const int nl = static_cast<int>(linearA_.rows());
  lower.segment(linearFirstRow_, nl) = linearLower_;
  upper.segment(linearFirstRow_, nl) = linearUpper_;
}

double SpacetimeProblem::objective(const Eigen::VectorXd& x) {
  double total = 0;
  for (double value : objectiveTerms(x)) total += value;
  return total;
}

std::vector<std::pair<std::string, double>> SpacetimeProblem::objectiveBreakdown(const Eigen::VectorXd& x) {
  const std::vector<double> values = objectiveTerms(x);
  std::vector<std::pair<std::string, double>> out;
  for (size_t i = 0; i < objectives_.size(); ++i) out.emplace_back(objectives_[i]->name(), values[i]);
  return out;
}

std::vector<double> SpacetimeProblem::objectiveTerms(const Eigen::VectorXd& x) {
  evaluate(x, false);
  const double D = duration(x), tf = finalTime(x);
  std::vector<double> out;
  for (const Objective* o : objectives_) {
    double integral = 0;
    if (o->hasIntegral()) {
      for (int k = 0; k < numEvaluationPoints_; ++k) {
        const PointValues& v = values_[k];
        const PointState state{pointTime(points_[k].s, D), v.q, v.qd, v.qdd, v.tau, model_, *data_};
        integral += points_[k].weight * o->integrand(state);
      }
    }
    double pairs = 0;
    if (o->hasPairs()) {
      for (const AdjacentPair& pair : pairs_) {
        const PointValues& va = values_[pair.a];
        const PointValues& vb = values_[pair.b];
        const PointState a{pointTime(points_[pair.a].s, D), va.q, va.qd, va.qdd, va.tau, model_, *data_};
        const PointState b{pointTime(points_[pair.b].s, D), vb.q, vb.qd, vb.qdd, vb.tau, model_, *data_};
        pairs += o->pairCost(a, b, pair.ds * D);
      }
    }
    out.push_back(o->weight * (D * integral + pairs + o->endpoint(times_.initialTime, tf)));
  }
  return out;
}

void SpacetimeProblem::objectiveGradient(const Eigen::VectorXd& x, Eigen::VectorXd& gradient) {
  evaluate(x, true);
  gradient.setZero(numVariables_);
  const double D = duration(x), tf = finalTime(x);
  pointGradients_.resize(numEvaluationPoints_);
  for (const Objective* o : objectives_) {
    if (o->hasIntegral()) {
      // Each point's chain rule in parallel, then the sums in point order (the same for any
      // number of threads).
      forEachPoint(numEvaluationPoints_, [&](int k, ModelData& data) {
        const PointValues& v = values_[k];
        PointGradient& w = pointGradients_[k];
        const PointState state{pointTime(points_[k].s, D), v.q, v.qd, v.qdd, v.tau, model_, data};
        o->integrandGradient(state, w.gradient);
        chainRule(points_[k], v, w.gradient, D, w.chained);
        if (times_.freeFinalTime) w.integrand = o->integrand(state);
      });
      for (int k = 0; k < numEvaluationPoints_; ++k) {
        const Point& p = points_[k];
        const Chained& chained = pointGradients_[k].chained;
        const double c = o->weight * D * p.weight;
        for (size_t j = 0; j < p.cols.size(); ++j) gradient[p.cols[j]] += c * chained.columns(0, j);
        if (times_.freeFinalTime)
          gradient[numTrajectoryVariables_] += o->weight * p.weight * pointGradients_[k].integrand + c * chained.finalTime[0];
      }
    }
    if (o->hasPairs()) {
      PointJacobian ga, gb;
      Chained chained;
      double gdt = 0;
      for (const AdjacentPair& pair : pairs_) {
        const PointValues& va = values_[pair.a];
        const PointValues& vb = values_[pair.b];
        const PointState a{pointTime(points_[pair.a].s, D), va.q, va.qd, va.qdd, va.tau, model_, *data_};
        const PointState b{pointTime(points_[pair.b].s, D), vb.q, vb.qd, vb.qdd, vb.tau, model_, *data_};
        o->pairGradient(a, b, pair.ds * D, ga, gb, gdt);
        double dT = o->weight * gdt * pair.ds;
        for (int side = 0; side < 2; ++side) {
          const Point& p = points_[side == 0 ? pair.a : pair.b];
          const PointValues& v = side == 0 ? va : vb;
          chainRule(p, v, side == 0 ? ga : gb, D, chained);
          for (size_t j = 0; j < p.cols.size(); ++j) gradient[p.cols[j]] += o->weight * chained.columns(0, j);
          if (times_.freeFinalTime) dT += o->weight * chained.finalTime[0];
        }
        if (times_.freeFinalTime) gradient[numTrajectoryVariables_] += dT;
      }
    }
    if (times_.freeFinalTime)
      gradient[numTrajectoryVariables_] += o->weight * o->endpointDerivative(times_.initialTime, tf);
  }
}

void SpacetimeProblem::constraints(const Eigen::VectorXd& x, Eigen::VectorXd& values) {
  evaluate(x, false);
  values.resize(numConstraints_);
  const double D = duration(x);
  for (const Binding& b : bindings_) {
    const PointValues& v = values_[b.point];
    const PointState state{pointTime(points_[b.point].s, D), v.q, v.qd, v.qdd, v.tau, model_, *data_};
    b.constraint->evaluate(state, values.segment(b.firstRow, b.rows));
  }
  for (const JointBinding& b : jointBindings_)
    b.constraint->evaluateJoint(jointStates(b, D), values.segment(b.firstRow, b.rows));
  values.segment(linearFirstRow_, linearA_.rows()) = linearA_ * x;
}

void SpacetimeProblem::jacobianStructure(std::vector<int>& rows, std::vector<int>& cols) const {
  rows.clear();
  cols.clear();
  for (const Binding& b : bindings_) {
    const Point& p = points_[b.point];
    for (const auto& [r, j] : b.pattern) {
      rows.push_back(b.firstRow + r);
      cols.push_back(j == static_cast<int>(p.cols.size()) ? numTrajectoryVariables_ : p.cols[j]);
    }
  }
  for (const JointBinding& b : jointBindings_)
    for (const auto& [r, j] : b.pattern) {
      rows.push_back(b.firstRow + r);
      cols.push_back(j == static_cast<int>(b.cols.size()) ? numTrajectoryVariables_ : b.cols[j]);
    }
  for (int r = 0; r < linearA_.outerSize(); ++r)
    for (SparseRows::InnerIterator it(linearA_, r); it; ++it) {
      rows.push_back(linearFirstRow_ + r);
      cols.push_back(static_cast<int>(it.col()));
    }
}

void SpacetimeProblem::jacobianValues(const Eigen::VectorXd& x, Eigen::VectorXd& values) {
  evaluate(x, true);
  values.resize(numJacobianEntries_);
  const double D = duration(x);
  // Per binding in parallel, each into its own range of entries.
  bindingJacobians_.resize(bindings_.size());
  forEachPoint(static_cast<int>(bindings_.size()), [&](int bi, ModelData& data) {
    const Binding& b = bindings_[bi];
    const Point& p = points_[b.point];
    const PointValues& v = values_[b.point];
    const PointState state{pointTime(p.s, D), v.q, v.qd, v.qdd, v.tau, model_, data};
    PointGradient& w = bindingJacobians_[bi];
    b.constraint->jacobian(state, w.gradient);
    chainRule(p, v, w.gradient, D, w.chained);
    const Chained& chained = w.chained;
    const int nc = static_cast<int>(p.cols.size());
    int k = b.firstEntry;
    for (const auto& [r, j] : b.pattern) values[k++] = j == nc ? chained.finalTime[r] : chained.columns(r, j);
  });
  int k = numPointJacobianEntries_;
  std::vector<PointJacobian> jacobians;
  Chained chained;
  for (const JointBinding& b : jointBindings_) {
    const std::vector<PointState> states = jointStates(b, D);
    b.constraint->jacobianJoint(states, jacobians);
    const int nu = static_cast<int>(b.cols.size());
    Eigen::MatrixXd local = Eigen::MatrixXd::Zero(b.rows, nu + 1);  // last column: tf
    for (size_t kp = 0; kp < b.points.size(); ++kp) {
      const Point& p = points_[b.points[kp]];
      const PointValues& v = values_[b.points[kp]];
      chainRule(p, v, jacobians[kp], D, chained);
      for (size_t j = 0; j < p.cols.size(); ++j) local.col(b.local[kp][j]) += chained.columns.col(j);
      if (times_.freeFinalTime) local.col(nu) += chained.finalTime;
    }
    for (const auto& [r, j] : b.pattern) values[k++] = local(r, j);
  }
  for (int r = 0; r < linearA_.outerSize(); ++r)
    for (SparseRows::InnerIterator it(linearA_, r); it; ++it) values[k++] = it.value();
}

std::string SpacetimeProblem::constraintName(int row) const {
  for (const Binding& b : bindings_) {
    if (row >= b.firstRow && row < b.firstRow + b.rows) {
      const double t = pointTime(points_[b.point].s, times_.finalTime - times_.initialTime);
      return b.constraint->typeName() + " '" + b.constraint->name() + "' at t = " + formatDouble(t) +
             " s: " + b.constraint->rowName(row - b.firstRow);
    }
  }
  for (const JointBinding& b : jointBindings_) {
    if (row >= b.firstRow && row < b.firstRow + b.rows) {
      std::string at;
      for (int pi : b.points)
        at += (at.empty() ? "" : ", ") + formatDouble(pointTime(points_[pi].s, times_.finalTime - times_.initialTime));
      return b.constraint->typeName() + " '" + b.constraint->name() + "' at t = " + at + " s: " +
             b.constraint->rowName(row - b.firstRow);
    }
  }
  if (row >= linearFirstRow_ && row < numConstraints_)
  {
    const int linearRow = row - linearFirstRow_;
    for (size_t ci = constraints_.size(); ci-- > 0;)
      if (constraints_[ci]->numOwnVariables() > 0 && linearRow >= ownLinearFirst_[ci])
        return constraints_[ci]->typeName() + " '" + constraints_[ci]->name() + "' linear row " +
               std::to_string(linearRow - ownLinearFirst_[ci]);
    return parameterization_.linearConstraintName(linearRow);
  }
  return "constraint " + std::to_string(row);
}

std::string SpacetimeProblem::variableName(int i) const {
  if (i == numTrajectoryVariables_ && times_.freeFinalTime) return "final time";
  for (size_t ci = 0; ci < constraints_.size(); ++ci) {
    const int m = constraints_[ci]->numOwnVariables();
    if (m > 0 && i >= ownFirst_[ci] && i < ownFirst_[ci] + m)
      return constraints_[ci]->typeName() + " '" + constraints_[ci]->name() + "': " +
             constraints_[ci]->ownVariableName(i - ownFirst_[ci]);
  }
  return parameterization_.variableName(i);
}

void SpacetimeProblem::setInitialGuess(const Eigen::VectorXd& x) {
  if (x.size() != numVariables_)
    throw Error("initial guess has " + std::to_string(x.size()) + " variables, the problem " +
                std::to_string(numVariables_));
  initialGuess_ = x;
}

double SpacetimeProblem::Flight::progress(double t) const {
  // Time as seen by a body that moves only in flight: total flight before t, scaled to the span.
  double before = 0, total = 0;
  for (const auto& [a, b] : gaps) {
    total += b - a;
    before += std::clamp(t, a, b) - a;
  }
  return start + (end - start) * before / total;
}

SpacetimeProblem::Flight SpacetimeProblem::findFlight() const {
  Flight flight;
  flight.start = times_.initialTime;
  flight.end = times_.finalTime;
  const double D = times_.finalTime - times_.initialTime;
  // Contact at the evaluation points, in time order.
  std::vector<std::pair<double, bool>> contact;
  int marker = -1;
  std::vector<MarkerForceMap> maps;
  for (int k = 0; k < numEvaluationPoints_; ++k) {
    const double t = pointTime(points_[k].s, D);
    bool any = false;
    for (const Constraint* c : constraints_) {
      if (c->numOwnVariables() == 0) continue;
      maps.clear();
      c->markerForces(t, maps);
      if (!maps.empty()) {
        any = true;
        marker = maps.front().marker;
      }
    }
    contact.emplace_back(t, any);
  }
  if (marker < 0) return flight;
  std::sort(contact.begin(), contact.end());
  // Flight: a run of points without contact that has contact on both sides.
  for (size_t k = 1; k < contact.size(); ++k) {
    if (!(contact[k - 1].second && !contact[k].second)) continue;
    size_t j = k;
    while (j < contact.size() && !contact[j].second) ++j;
    if (j < contact.size()) flight.gaps.emplace_back(contact[k - 1].first, contact[j].first);
  }
  if (flight.gaps.empty()) return flight;
  // The vertical coordinate: unactuated, moving a contact marker straight up at unit rate.
  const Eigen::Vector3d up = -model_.gravity().normalized();
  Eigen::MatrixXd J;
  Eigen::VectorXd q0(n_);
  for (int i = 0; i < n_; ++i) q0[i] = model_.coordinates()[i].defaultValue;
  model_.markerJacobian(*data_, q0, marker, J);
  for (int i = 0; i < n_; ++i)
    if (!model_.coordinates()[i].actuated && (J.col(i) - up).norm() < 1e-9) flight.vertical = i;
  return flight;
}

Eigen::VectorXd SpacetimeProblem::generateInitialGuess() const {
  // Per coordinate, the (time, value) pairs that pose constraints give, sorted by time.
  std::vector<std::map<double, double>> knots(n_);
  std::vector<GuessHint> hints;
  for (const Constraint* c : constraints_) c->guessHints(hints);
  for (const GuessHint& h : hints) {
    const double s = h.time.kind == TimePoint::Kind::Start ? 0
                     : h.time.kind == TimePoint::Kind::End
                         ? 1
                         : (h.time.seconds - times_.initialTime) / (times_.finalTime - times_.initialTime);
    knots.at(h.coordinate)[s] = h.value;
  }
  const auto& coordinates = model_.coordinates();
  auto q = [&](double s) {
    Eigen::VectorXd out(n_);
    for (int i = 0; i < n_; ++i) {
      const auto& k = knots[i];
      if (k.empty()) {
        out[i] = coordinates[i].defaultValue;
        continue;
      }
      auto hi = k.lower_bound(s);
      if (hi == k.begin()) { out[i] = hi->second; continue; }
      if (hi == k.end()) { out[i] = std::prev(hi)->second; continue; }
      auto lo = std::prev(hi);
      const double a = (s - lo->first) / (hi->first - lo->first);
      out[i] = (1 - a) * lo->second + a * hi->second;
    }
    return out;
  };
  // With contact: unactuated coordinates (a floating base) move only in flight, the vertical one
  // on a free-fall arc, and stand still while their markers are held on the ground.
  const Flight flight = findFlight();
  auto guess = [&](double s) {
    if (flight.gaps.empty()) return q(s);
    const double D = times_.finalTime - times_.initialTime;
    const double t = pointTime(s, D);
    Eigen::VectorXd out = q(s);
    const Eigen::VectorXd floating = q((flight.progress(t) - times_.initialTime) / D);
    for (int i = 0; i < n_; ++i)
      if (!coordinates[i].actuated) out[i] = floating[i];
    if (flight.vertical >= 0)
      for (const auto& [a, b] : flight.gaps)
        if (t > a && t < b) out[flight.vertical] += 0.5 * model_.gravity().norm() * (t - a) * (b - t);
    return out;
  };
  Eigen::VectorXd x(numVariables_);
  x.head(numTrajectoryVariables_) = parameterization_.fit(guess);
  for (size_t ci = 0; ci < constraints_.size(); ++ci)
    if (constraints_[ci]->numOwnVariables() > 0)
      x.segment(ownFirst_[ci], constraints_[ci]->numOwnVariables()) = constraints_[ci]->ownInitialGuess();
  if (times_.freeFinalTime)
    x[numTrajectoryVariables_] = std::clamp(times_.finalTime, times_.finalTimeLower, times_.finalTimeUpper);
  return x;
}

Eigen::VectorXd SpacetimeProblem::guessFromTrajectory(const Trajectory& trajectory) const {
  const auto& coordinates = model_.coordinates();
  std::vector<int> columns(n_, -1);
  bool any = false;
  for (int i = 0; i < n_; ++i) {
    const std::string label = coordinates[i].path + "/value";
    if (trajectory.hasColumn(label)) {
      columns[i] = trajectory.columnIndex(label);
      any = true;
    }
  }
  if (!any || trajectory.numRows() < 1)
    throw Error("the initial guess trajectory has no column '<coordinate path>/value' of this model, e.g. '" +
                coordinates.at(0).path + "/value'");
  Eigen::VectorXd x = generateInitialGuess();
  const double t0 = times_.initialTime, tf = finalTime(x);
  const Eigen::VectorXd generated = x;
  auto q = [&](double s) {
    Eigen::VectorXd out(n_);
    const double t = t0 + s * (tf - t0);
    for (int i = 0; i < n_; ++i) out[i] = columns[i] >= 0 ? trajectory.interpolate(columns[i], t) : 0;
    return out;
  };
  x.head(numTrajectoryVariables_) = parameterization_.fit(q);
  fitOwnVariables(trajectory, x);
  return x;
}

void SpacetimeProblem::fitOwnVariables(const Trajectory& trajectory, Eigen::VectorXd& x) const {
  // The contact forces a constraint applies are linear in its own variables (F(t) = map(t) y):
  // least squares of the trajectory's force columns at the evaluation points, drawn weakly
  // (1e-6) toward the generated guess so that variables no column determines keep it.
  const double D = times_.finalTime - times_.initialTime;
  std::vector<MarkerForceMap> maps;
  for (size_t ci = 0; ci < constraints_.size(); ++ci) {
    const int m = constraints_[ci]->numOwnVariables();
    if (m == 0) continue;
    const Eigen::VectorXd y0 = x.segment(ownFirst_[ci], m);
    Eigen::MatrixXd normal = 1e-6 * Eigen::MatrixXd::Identity(m, m);
    Eigen::VectorXd rhs = 1e-6 * y0;
    bool any = false;
    for (int k = 0; k < numEvaluationPoints_; ++k) {
      const double t = pointTime(points_[k].s, D);
      maps.clear();
      constraints_[ci]->markerForces(t, maps);
      for (const MarkerForceMap& f : maps) {
        Eigen::Vector3d F;
        bool found = true;
        for (int axis = 0; axis < 3 && found; ++axis) {
          const std::string label = contactForceLabel(constraints_[ci]->name(), model_.markers()[f.marker].name,
                                                      std::string("xyz").substr(axis, 1));
          found = trajectory.hasColumn(label);
          if (found) F[axis] = trajectory.interpolate(trajectory.columnIndex(label), t);
        }
        if (!found) continue;
        any = true;
        normal += f.map.transpose() * f.map;
        rhs += f.map.transpose() * F;
      }
    }
    if (any) x.segment(ownFirst_[ci], m) = normal.ldlt().solve(rhs);
  }
}

std::vector<SpacetimeProblem::ContactForce> SpacetimeProblem::contactForcesAt(const Eigen::VectorXd& x,
                                                                              double time) const {
  std::vector<ContactForce> out;
  std::vector<MarkerForceMap> maps;
  for (size_t ci = 0; ci < constraints_.size(); ++ci) {
    const int m = constraints_[ci]->numOwnVariables();
    if (m == 0) continue;
    maps.clear();
    constraints_[ci]->markerForces(time, maps);
    for (const MarkerForceMap& f : maps)
      out.push_back({static_cast<int>(ci), f.marker, f.map * x.segment(ownFirst_[ci], m)});
  }
  return out;
}

Trajectory SpacetimeProblem::solution(const Eigen::VectorXd& x) {
  const auto& coordinates = model_.coordinates();
  const double D = duration(x);
  const std::vector<double> times = parameterization_.outputTimes();
  // Contact force columns: every (constraint, marker) that applies a force at some output time.
  std::vector<std::pair<int, int>> contacts;
  for (double s : times)
    for (const ContactForce& f : contactForcesAt(x, pointTime(s, D)))
      if (std::find(contacts.begin(), contacts.end(), std::make_pair(f.constraint, f.marker)) == contacts.end())
        contacts.emplace_back(f.constraint, f.marker);
  std::vector<std::string> labels;
  for (const auto& c : coordinates) labels.push_back(c.path + "/value");
  for (const auto& c : coordinates) labels.push_back(c.path + "/speed");
  for (const auto& c : coordinates) labels.push_back(c.path + "/accel");
  for (const auto& c : coordinates) labels.push_back(c.path + "/generalized_force");
  for (const auto& c : coordinates)
    if (c.actuated) labels.push_back("/forceset/" + c.actuator);
  for (const auto& [ci, marker] : contacts)
    for (const char* axis : {"x", "y", "z"})
      labels.push_back(contactForceLabel(constraints_[ci]->name(), model_.markers()[marker].name, axis));
  Trajectory out(labels);
  out.name = "solution";
  const Eigen::VectorXd xt = x.head(numTrajectoryVariables_);
  Eigen::VectorXd tau;
  std::vector<MarkerForce> forces;
  for (double s : times) {
    const double t = pointTime(s, D);
    const KinematicMaps maps = parameterization_.mapsAt(s);
    const Eigen::VectorXd q = maps.position * xt;
    const Eigen::VectorXd qd = maps.velocity * xt / D;
    const Eigen::VectorXd qdd = maps.acceleration * xt / (D * D);
    const std::vector<ContactForce> contactForces = contactForcesAt(x, t);
    forces.clear();
    for (const ContactForce& f : contactForces) forces.push_back(MarkerForce{f.marker, f.force});
    model_.inverseDynamics(*data_, q, qd, qdd, forces, tau);
    Eigen::VectorXd row = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(labels.size()));
    int j = 0;
    for (int i = 0; i < n_; ++i) row[j++] = q[i];
    for (int i = 0; i < n_; ++i) row[j++] = qd[i];
    for (int i = 0; i < n_; ++i) row[j++] = qdd[i];
    for (int i = 0; i < n_; ++i) row[j++] = tau[i];
    for (int i = 0; i < n_; ++i)
      if (coordinates[i].actuated) row[j++] = tau[i] / coordinates[i].optimalForce;
    for (const ContactForce& f : contactForces) {
      const auto at = std::find(contacts.begin(), contacts.end(), std::make_pair(f.constraint, f.marker));
      row.segment(j + 3 * static_cast<int>(at - contacts.begin()), 3) += f.force;
    }
    out.appendRow(t, row);
  }
  return out;
}

std::string contactForceLabel(const std::string& constraint, const std::string& marker, const std::string& axis) {
  return "/contactset/" + constraint + "/" + marker + "/force_" + axis;
}

void SpacetimeProblem::motionAt(const Eigen::VectorXd& x, double t, Eigen::VectorXd& q, Eigen::VectorXd& qd,
                                Eigen::VectorXd& qdd, Eigen::VectorXd& tau, std::vector<MarkerForce>& forces) {
  const double D = duration(x);
  const double s = std::clamp((t - times_.initialTime) / D, 0.0, 1.0);
  const Eigen::VectorXd xt = x.head(numTrajectoryVariables_);
  const KinematicMaps maps = parameterization_.mapsAt(s);
  q = maps.position * xt;
  qd = maps.velocity * xt / D;
  qdd = maps.acceleration * xt / (D * D);
  forces.clear();
  for (const ContactForce& f : contactForcesAt(x, pointTime(s, D))) forces.push_back(MarkerForce{f.marker, f.force});
  model_.inverseDynamics(*data_, q, qd, qdd, forces, tau);
}

}  // namespace spacetime
