#pragma once
/// @file The motion and inverse dynamics at every point for one x, on the evaluation threads.
#include <functional>
#include <memory>
#include <vector>

#include <Eigen/Dense>

#include "Core/Common/WorkerPool.h"
#include "Core/Model/Model.h"
#include "Core/Problem/PointState.h"
#include "Core/Problem/Transcription.h"

namespace spacetime {

/// The motion and inverse dynamics at a point, and their derivatives.
/// With force variables at the point (EvaluationPoint::forceVariables), tau holds them where they
/// are, inverseDynamics the motion's, and the derivatives below are inverse dynamics' throughout.
struct PointValues {
  Eigen::VectorXd q, qd, qdd, tau;
  Eigen::VectorXd inverseDynamics;     // only at a point with force variables
  Eigen::MatrixXd M, dTauDq, dTauDqd;  // of inverse dynamics; d / d q'' = M
  std::vector<MarkerForce> forces;     // the point's marker forces at x
  Eigen::MatrixXd dTauDx;              // tau's direct dependence on x[cols] (through the forces)
  // Scratch, kept per point so that evaluating it allocates nothing after the first time.
  Eigen::VectorXd xs;
  std::vector<Eigen::Matrix<double, Eigen::Dynamic, 3>> dTauDF;  // per force, d tau / dF
};

/// Point p's q, q', q'' from its maps at x and duration D; with tau, inverse dynamics there (and
/// with `derivatives` its exact Jacobian in (q, q', q'', F): Model::inverseDynamicsJacobian),
/// and tau's force variables where the point has them.
void evaluatePoint(const Model& model, const EvaluationPoint& p, const Eigen::VectorXd& x, double D, bool derivatives,
                   ModelData& data, PointValues& v);

/// Every point's PointValues at one x at a time (cached), and the threads that compute them: a
/// WorkerPool of numThreads() threads, one ModelData each; block 0 runs on the calling thread.
class PointEvaluator {
 public:
  explicit PointEvaluator(const Transcription& transcription);
  ~PointEvaluator();

  /// 0: one per hardware core.
  void setNumThreads(int numThreads);
  int numThreads() const { return static_cast<int>(threadData_.size()); }
  /// nullptr with one thread.
  WorkerPool* threads() { return workers_.get(); }
  /// Runs work(i, data) for i in [0, count) on numThreads() threads, contiguous blocks each, each
  /// thread with its own ModelData. Rethrows the first failure.
  void forEach(int count, const std::function<void(int, ModelData&)>& work);

  /// Every point at x (nothing when x is the cached one with at least these derivatives).
  void evaluate(const Eigen::VectorXd& x, bool derivatives);
  const PointValues& values(int p) const { return values_[p]; }
  /// The ModelData for terms called on the calling thread.
  ModelData& callerData() const { return *data_; }
  /// What a term sees at point p at duration D.
  PointState state(int p, double D, ModelData& data) const;
  PointState state(int p, double D) const { return state(p, D, *data_); }

 private:
  const Transcription& t_;
  std::vector<PointValues> values_;
  Eigen::VectorXd cachedX_;
  bool cacheValid_ = false;
  bool cacheHasDerivatives_ = false;
  std::unique_ptr<ModelData> data_;
  std::vector<std::unique_ptr<ModelData>> threadData_;
  std::unique_ptr<WorkerPool> workers_;  // threadData_.size() threads, the caller's included (last: stopped first)
};

}  // namespace spacetime
