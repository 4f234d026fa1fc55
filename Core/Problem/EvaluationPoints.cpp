#include "Core/Problem/EvaluationPoints.h"

#include <algorithm>
#include <map>
#include <set>

namespace spacetime {

bool evaluationPointsNeedTau(int n, const std::vector<Objective*>& objectives,
                             const std::vector<Constraint*>& constraints) {
  bool needsTau = false;
  for (const Objective* o : objectives) needsTau |= (o->hasIntegral() && o->integrandUsesTau()) || o->hasPairs();
  for (const Constraint* c : constraints) {
    if (!dynamic_cast<const PathConstraint*>(c)) continue;
    PointSparsity sp;
    c->sparsity(n, sp);
    needsTau |= sp.needsTau();
  }
  return needsTau;
}

namespace {

/// Dense blocks of the three maps over the union of their nonzero columns.
void densify(const KinematicMaps& maps, std::vector<int>& cols, Eigen::MatrixXd& P, Eigen::MatrixXd& V,
             Eigen::MatrixXd& A) {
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

/// The parameterization's evaluation points; they need tau when any path term or integrand does.
void addEvaluationPoints(int n, const TrajectoryParameterization& parameterization,
                         const std::vector<Objective*>& objectives, const std::vector<Constraint*>& constraints,
                         TranscriptionPoints& points) {
  const auto s = parameterization.evaluationTimes();
  const auto w = parameterization.quadratureWeights();
  const auto sides = parameterization.evaluationSides();
  points.numEvaluation = static_cast<int>(s.size());
  const bool pathNeedsTau = evaluationPointsNeedTau(n, objectives, constraints);
  for (int k = 0; k < points.numEvaluation; ++k) {
    EvaluationPoint p;
    p.s = s[k];
    p.weight = w[k];
    p.side = sides[k];
    p.needsTau = pathNeedsTau;
    densify(parameterization.evaluationMaps(k), p.cols, p.P, p.V, p.A);
    points.all.push_back(std::move(p));
  }
}

/// The times a point or multi-point constraint applies at.
std::vector<TimePoint> timesOf(const Constraint& c) {
  if (const auto* point = dynamic_cast<const PointConstraint*>(&c)) return point->times();
  return dynamic_cast<const MultiPointConstraint&>(c).times();
}

/// Each constraint's points: the evaluation points where a path constraint applies, a new point
/// per time of a point or multi-point constraint.
void addConstraintPoints(int n, const TrajectoryParameterization& parameterization, const TranscriptionTimes& times,
                         const std::vector<Constraint*>& constraints, TranscriptionPoints& points) {
  points.ofConstraint.assign(constraints.size(), {});
  for (size_t ci = 0; ci < constraints.size(); ++ci) {
    Constraint* c = constraints[ci];
    PointSparsity sp;
    c->sparsity(n, sp);
    std::vector<int>& pointIndices = points.ofConstraint[ci];
    if (const auto* path = dynamic_cast<const PathConstraint*>(c)) {
      for (int k = 0; k < points.numEvaluation; ++k)
        if (path->appliesAt(times.pointTime(points.all[k].s, times.fixedDuration()), points.all[k].side))
          pointIndices.push_back(k);
    } else {
      for (const TimePoint& t : timesOf(*c)) {
        EvaluationPoint p;
        p.s = times.toNormalized(t, *c);
        p.needsTau = sp.needsTau();
        densify(parameterization.mapsAt(p.s, p.side), p.cols, p.P, p.V, p.A);
        pointIndices.push_back(static_cast<int>(points.all.size()));
        points.all.push_back(std::move(p));
      }
    }
  }
}

/// The marker forces every constraint applies at a point's time, over the point's columns.
void attachMarkerForces(const TranscriptionTimes& times, const std::vector<Constraint*>& constraints,
                        const VariableLayout& layout, EvaluationPoint& p) {
  // (marker, global column, 3-vector) of every force term at this point's time.
  struct Entry {
    int marker;
    std::vector<std::pair<int, Eigen::Vector3d>> columns;
  };
  std::vector<Entry> entries;
  std::set<int> extra;
  std::vector<MarkerForceMap> maps;
  for (size_t ci = 0; ci < constraints.size(); ++ci) {
    const ForceVariables* own = layout.ownVariables(ci);
    if (!own) continue;
    maps.clear();
    own->markerForces(times.pointTime(p.s, times.fixedDuration()), p.side, maps);
    for (const MarkerForceMap& m : maps) {
      Entry e{m.marker, {}};
      for (int j = 0; j < m.map.cols(); ++j)
        if (!m.map.col(j).isZero(0)) {
          e.columns.emplace_back(layout.ownFirst(ci) + j, m.map.col(j));
          extra.insert(layout.ownFirst(ci) + j);
        }
      if (!e.columns.empty()) entries.push_back(std::move(e));
    }
  }
  if (entries.empty()) return;
  // Own variables come after every trajectory column: appending keeps cols sorted.
  const int before = static_cast<int>(p.cols.size());
  p.cols.insert(p.cols.end(), extra.begin(), extra.end());
  const int nc = static_cast<int>(p.cols.size());
  for (Eigen::MatrixXd* block : {&p.P, &p.V, &p.A}) {
    block->conservativeResize(Eigen::NoChange, nc);
    block->rightCols(nc - before).setZero();
  }
  for (const Entry& e : entries) {
    EvaluationPoint::ForceTerm term{e.marker, Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, nc)};
    for (const auto& [column, coefficients] : e.columns) {
      const int local = static_cast<int>(std::lower_bound(p.cols.begin(), p.cols.end(), column) - p.cols.begin());
      term.map.col(local) += coefficients;
    }
    p.forces.push_back(std::move(term));
  }
}

/// Evaluation point k's force variables (the layout's), appended to its columns: they come after
/// every other column, so cols stays sorted.
void attachForceVariables(int k, const VariableLayout& layout, EvaluationPoint& p) {
  const std::vector<int>& coordinates = layout.forceVariableCoordinates();
  if (coordinates.empty() || !p.needsTau) return;
  const int before = static_cast<int>(p.cols.size());
  const int added = static_cast<int>(coordinates.size());
  for (int a = 0; a < added; ++a) {
    p.cols.push_back(layout.forceVariableIndex(k, a));
    p.forceVariables.push_back({coordinates[a], before + a});
  }
  for (Eigen::MatrixXd* block : {&p.P, &p.V, &p.A}) {
    block->conservativeResize(Eigen::NoChange, before + added);
    block->rightCols(added).setZero();
  }
  for (EvaluationPoint::ForceTerm& f : p.forces) {
    f.map.conservativeResize(Eigen::NoChange, before + added);
    f.map.rightCols(added).setZero();
  }
}

void collectMapEntries(int n, EvaluationPoint& p) {
  const Eigen::MatrixXd* maps[3] = {&p.P, &p.V, &p.A};
  for (int block = 0; block < 3; ++block)
    for (int j = 0; j < maps[block]->cols(); ++j)
      for (int i = 0; i < n; ++i)
        if ((*maps[block])(i, j) != 0) p.mapEntries.push_back({block * n + i, j, (*maps[block])(i, j)});
}

/// The inputs any objective's pair terms use.
Objective::PairInputs pairInputsOf(const std::vector<Objective*>& objectives) {
  Objective::PairInputs uses{false, false, false, false};
  for (const Objective* o : objectives) {
    if (!o->hasPairs()) continue;
    const Objective::PairInputs u = o->pairInputs();
    uses.q |= u.q;
    uses.qd |= u.qd;
    uses.qdd |= u.qdd;
    uses.tau |= u.tau;
  }
  return uses;
}

/// Adjacent evaluation points in time order, each pair over the union of the columns its terms
/// can meet (all of a point's when one uses tau).
std::vector<AdjacentPair> adjacentPairs(const TranscriptionPoints& points, const Objective::PairInputs& uses) {
  const std::vector<EvaluationPoint>& all = points.all;
  std::vector<int> order(points.numEvaluation);
  for (int k = 0; k < points.numEvaluation; ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](int i, int j) { return all[i].s < all[j].s; });
  auto meets = [&](const EvaluationPoint& p, int j) {
    return uses.tau || (uses.q && !p.P.col(j).isZero(0)) || (uses.qd && !p.V.col(j).isZero(0)) ||
           (uses.qdd && !p.A.col(j).isZero(0));
  };
  std::vector<AdjacentPair> pairs;
  for (size_t k = 0; k + 1 < order.size(); ++k) {
    AdjacentPair pair;
    pair.a = order[k];
    pair.b = order[k + 1];
    pair.ds = all[pair.b].s - all[pair.a].s;
    if (!(pair.ds > 1e-12)) continue;  // coincident points have no difference quotient
    std::set<int> union_;
    for (int pi : {pair.a, pair.b})
      for (size_t j = 0; j < all[pi].cols.size(); ++j)
        if (meets(all[pi], static_cast<int>(j))) union_.insert(all[pi].cols[j]);
    pair.cols.assign(union_.begin(), union_.end());
    auto place = [&](const EvaluationPoint& p, std::vector<int>& local) {
      for (size_t j = 0; j < p.cols.size(); ++j)
        local.push_back(meets(p, static_cast<int>(j))
                            ? static_cast<int>(std::lower_bound(pair.cols.begin(), pair.cols.end(), p.cols[j]) -
                                               pair.cols.begin())
                            : -1);
    };
    place(all[pair.a], pair.localA);
    place(all[pair.b], pair.localB);
    pairs.push_back(std::move(pair));
  }
  return pairs;
}

}  // namespace

TranscriptionPoints buildPoints(int n, const TrajectoryParameterization& parameterization,
                                const TranscriptionTimes& times, const std::vector<Objective*>& objectives,
                                const std::vector<Constraint*>& constraints, const VariableLayout& layout) {
  TranscriptionPoints points;
  addEvaluationPoints(n, parameterization, objectives, constraints, points);
  addConstraintPoints(n, parameterization, times, constraints, points);
  for (EvaluationPoint& p : points.all) attachMarkerForces(times, constraints, layout, p);
  for (int k = 0; k < points.numEvaluation; ++k) attachForceVariables(k, layout, points.all[k]);
  for (EvaluationPoint& p : points.all) collectMapEntries(n, p);
  bool anyPairs = false;
  for (const Objective* o : objectives) anyPairs |= o->hasPairs();
  if (anyPairs) points.pairs = adjacentPairs(points, pairInputsOf(objectives));
  return points;
}

}  // namespace spacetime
