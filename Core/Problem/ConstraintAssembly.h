#pragma once
/// @file The constraint values and their sparse Jacobian: the bindings' rows, the
/// multi-point bindings' rows, the linear rows.
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "Core/Problem/ChainRule.h"
#include "Core/Problem/PointEvaluation.h"
#include "Core/Problem/Transcription.h"

namespace spacetime {

/// The states a multi-point binding sees, one per point in times() order (on the calling thread).
std::vector<PointState> multiPointStates(const MultiPointBinding& binding, const PointEvaluator& evaluator,
                                         double duration);

class ConstraintAssembly {
 public:
  ConstraintAssembly(const Transcription& transcription, PointEvaluator& evaluator)
      : t_(transcription), evaluator_(evaluator) {}
  void values(const Eigen::VectorXd& x, Eigen::VectorXd& values);
  /// Entries in order: per binding its pattern, then the multi-point bindings', then the linear rows'.
  void jacobianStructure(std::vector<int>& rows, std::vector<int>& cols) const;
  /// Per binding in parallel, each into its own range of entries.
  void jacobianValues(const Eigen::VectorXd& x, Eigen::VectorXd& values);
  /// Per binding, its Jacobian's workspace (the Hessian's weight on tau uses it too: its shape is
  /// the binding's, so it is not reallocated as bindings of other row counts come and go).
  std::vector<PointGradient>& bindingWorkspaces() { return bindingJacobians_; }
  /// The first row value that was NaN or infinite where the motion was finite (the
  /// constraint's own doing, not the model's), by component and time; empty while there was none.
  const std::string& firstNonFinite() const { return firstNonFinite_; }

 private:
  void multiPointJacobianValues(double D, Eigen::VectorXd& values) const;
  /// Notes the first non-finite value of `rows` from the constraint at finite `states`.
  void noteNonFinite(const Constraint& c, const Eigen::Ref<const Eigen::VectorXd>& rows,
                     const std::vector<PointState>& states);
  std::string firstNonFinite_;
  const Transcription& t_;
  PointEvaluator& evaluator_;
  std::vector<PointGradient> bindingJacobians_;
};

}  // namespace spacetime
