#pragma once
/// @file The objective and its gradient: integrals over the evaluation points, pair terms over
/// adjacent points, endpoint terms in tf.
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "Core/Problem/ChainRule.h"
#include "Core/Problem/PointEvaluation.h"
#include "Core/Problem/Transcription.h"

namespace spacetime {

class ObjectiveAssembly {
 public:
  ObjectiveAssembly(const Transcription& transcription, PointEvaluator& evaluator)
      : t_(transcription), evaluator_(evaluator) {}
  /// Each objective's weighted value at x, in objective order.
  std::vector<double> terms(const Eigen::VectorXd& x);
  /// The gradient of their sum: each point's chain rule in parallel, then the sums in point order
  /// (the same for any number of threads).
  void gradient(const Eigen::VectorXd& x, Eigen::VectorXd& gradient);
  /// The first term value or local gradient entry that was NaN or infinite at a point whose
  /// inputs were finite (the term's own doing, not the model's), by component and time; empty
  /// while there was none.
  const std::string& firstNonFinite() const { return firstNonFinite_; }

 private:
  void noteNonFinite(const Objective& o, double value, const PointState& point, const char* what = "");
  void addIntegralGradient(const Objective& o, double D, Eigen::VectorXd& gradient);
  void addPairGradient(const Objective& o, double D, Eigen::VectorXd& gradient);
  const Transcription& t_;
  PointEvaluator& evaluator_;
  std::vector<PointGradient> pointGradients_;  // per evaluation point, kept between calls
  std::string firstNonFinite_;
};

}  // namespace spacetime
