#pragma once
/// @file The Hessian of the Lagrangian, per point over its columns, per adjacent pair over their
/// union, and a free final time's row.
#include <functional>
#include <vector>

#include <Eigen/Dense>

#include "Core/Problem/ChainRule.h"
#include "Core/Problem/DynamicsCurvature.h"
#include "Core/Problem/HessianPattern.h"
#include "Core/Problem/NonlinearProgram.h"
#include "Core/Problem/PointEvaluation.h"
#include "Core/Problem/Transcription.h"

namespace spacetime {

/// Per pair of adjacent points, for pair terms' Hessians.
struct PairHessian {
  Eigen::MatrixXd L, inputs, H;
  std::vector<int> used;  // the inputs L has entries in
  Eigen::MatrixXd usedL, usedInputs;
};

/// Per point: every term's local second derivatives over the point's inputs u = (q, q', q'',
/// tau), summed, then carried to the columns once, Hx = G^T Lin G with G = du / d x[cols]; with
/// the exact Hessian, plus the curvature of mu^T tau (mu: the Lagrangian's weight on tau there).
class HessianAssembly {
 public:
  /// `bindingWorkspaces`: the Jacobian's per-binding workspaces (ConstraintAssembly's), shared.
  HessianAssembly(const Transcription& transcription, PointEvaluator& evaluator,
                  std::vector<PointGradient>& bindingWorkspaces);
  const HessianPattern& pattern() const { return pattern_; }
  void setKind(NonlinearProgram::HessianKind kind) { kind_ = kind; }
  /// The Lagrangian's gradient at a point x (objectiveFactor times the objective's, plus the
  /// multipliers' combination of the Jacobian's rows): for a free final time's row.
  using LagrangianGradient = std::function<Eigen::VectorXd(const Eigen::VectorXd& x)>;
  void values(const Eigen::VectorXd& x, double objectiveFactor, const Eigen::VectorXd& multipliers,
              const LagrangianGradient& lagrangianGradient, Eigen::VectorXd& values);

 private:
  bool exact() const { return kind_ == NonlinearProgram::HessianKind::Exact; }
  void objectiveCurvature(int k, double D, double objectiveFactor, ModelData& data);
  void pairTauWeights(double D, double objectiveFactor);
  void multiPointTauWeights(double D, const Eigen::VectorXd& multipliers);
  void pointCurvature(int pi, double D, const Eigen::VectorXd& multipliers, ModelData& data);
  void carryToColumns(const EvaluationPoint& p, PointHessian& w) const;
  void addPairCurvature(const Objective& o, double D, double objectiveFactor, Eigen::VectorXd& values);
  void finalTimeColumn(const Eigen::VectorXd& x, const LagrangianGradient& lagrangianGradient,
                       Eigen::VectorXd& values);

  const Transcription& t_;
  PointEvaluator& evaluator_;
  std::vector<PointGradient>& bindingJacobians_;
  HessianPattern pattern_;
  NonlinearProgram::HessianKind kind_ = NonlinearProgram::HessianKind::GaussNewton;
  // Workspaces, per point, per binding (its multipliers) and per adjacent pair.
  std::vector<PointHessian> pointHessians_;
  std::vector<Eigen::VectorXd> bindingMultipliers_;
  std::vector<PairHessian> pairHessians_;
};

}  // namespace spacetime
