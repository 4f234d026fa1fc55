#pragma once
#include "Core/Problem/Objective.h"

namespace spacetime {

/// The final time, J = tf (seconds): minimum-time problems (Moco's MocoFinalTimeGoal). An
/// endpoint term only: it has no integral part and needs no inverse dynamics. Meaningful with a
/// free final time (`final_time_bounds`); with a fixed one it is a constant.
///
/// Properties: only `weight` (J = weight * tf).
class FinalTime : public Objective {
 public:
  std::string typeName() const override { return "FinalTime"; }

  bool hasIntegral() const override { return false; }
  bool integrandUsesTau() const override { return false; }
  /// tf.
  double endpoint(double initialTime, double finalTime) const override;
  /// d tf / d tf = 1.
  double endpointDerivative(double initialTime, double finalTime) const override;
};

}  // namespace spacetime
