#include "Core/Problem/PointEvaluation.h"

#include <algorithm>
#include <thread>

namespace spacetime {

void evaluatePoint(const Model& model, const EvaluationPoint& p, const Eigen::VectorXd& x, double D, bool derivatives,
                   ModelData& data, PointValues& v) {
  const int n = model.numCoordinates();
  v.xs.resize(static_cast<Eigen::Index>(p.cols.size()));
  for (size_t j = 0; j < p.cols.size(); ++j) v.xs[j] = x[p.cols[j]];
  v.q.noalias() = p.P * v.xs;
  v.qd.noalias() = p.V * v.xs / D;
  v.qdd.noalias() = p.A * v.xs / (D * D);
  if (!p.needsTau) {
    v.tau.setZero(n);
    return;
  }
  v.forces.resize(p.forces.size());
  for (size_t f = 0; f < p.forces.size(); ++f) v.forces[f] = MarkerForce{p.forces[f].marker, p.forces[f].map * v.xs};
  if (!derivatives) {
    model.inverseDynamics(data, v.q, v.qd, v.qdd, v.forces, v.tau);
  } else {
    // tau with its exact Jacobian in (q, q', q'', F): one inverse dynamics and n reverse sweeps
    // (central differences would cost 4n inverse dynamics and be accurate to about 1e-10 only).
    // d tau / d q'' is the mass matrix M; the force columns go through each force's map.
    model.inverseDynamicsJacobian(data, v.q, v.qd, v.qdd, v.forces, v.tau, v.dTauDq, v.dTauDqd, v.M, v.dTauDF);
    if (!p.forces.empty()) {
      v.dTauDx.setZero(n, static_cast<Eigen::Index>(p.cols.size()));
      for (size_t f = 0; f < p.forces.size(); ++f) v.dTauDx.noalias() += v.dTauDF[f] * p.forces[f].map;
    }
  }
  if (p.forceVariables.empty()) return;
  v.inverseDynamics = v.tau;
  for (const EvaluationPoint::ForceVariable& f : p.forceVariables) v.tau[f.coordinate] = v.xs[f.column];
}

PointEvaluator::PointEvaluator(const Transcription& transcription)
    : t_(transcription), values_(transcription.points.all.size()), data_(transcription.model.createData()) {
  setNumThreads(1);
}

PointEvaluator::~PointEvaluator() = default;

void PointEvaluator::setNumThreads(int numThreads) {
  if (numThreads <= 0) numThreads = std::max(1u, std::thread::hardware_concurrency());
  threadData_.clear();
  for (int t = 0; t < numThreads; ++t) threadData_.push_back(t_.model.createData());
  workers_ = numThreads > 1 ? std::make_unique<WorkerPool>(numThreads) : nullptr;
}

void PointEvaluator::forEach(int count, const std::function<void(int, ModelData&)>& work) {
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

void PointEvaluator::evaluate(const Eigen::VectorXd& x, bool derivatives) {
  if (cacheValid_ && (cacheHasDerivatives_ || !derivatives) && x.size() == cachedX_.size() && x == cachedX_) return;
  const double D = t_.duration(x);
  forEach(static_cast<int>(t_.points.all.size()), [&](int p, ModelData& data) {
    evaluatePoint(t_.model, t_.points.all[p], x, D, derivatives, data, values_[p]);
  });
  cachedX_ = x;
  cacheValid_ = true;
  cacheHasDerivatives_ = derivatives;
}

PointState PointEvaluator::state(int p, double D, ModelData& data) const {
  const PointValues& v = values_[p];
  const Eigen::VectorXd* inverseDynamics = t_.points.all[p].forceVariables.empty() ? nullptr : &v.inverseDynamics;
  return PointState{t_.pointTime(p, D), v.q, v.qd, v.qdd, v.tau, t_.model, data, inverseDynamics};
}

}  // namespace spacetime
