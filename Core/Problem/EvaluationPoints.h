#pragma once
/// @file The times at which the transcription evaluates the motion, and the few variables each
/// one touches.
#include <vector>

#include <Eigen/Dense>

#include "Core/Problem/Constraint.h"
#include "Core/Problem/Objective.h"
#include "Core/Problem/TrajectoryParameterization.h"
#include "Core/Problem/TranscriptionTimes.h"
#include "Core/Problem/VariableLayout.h"

namespace spacetime {

/// A nonzero of a point's kinematic maps P, V, A: `input` is the row of the stacked
/// (q, q', q''), 0 .. 3n - 1.
struct MapEntry {
  int input, col;
  double value;
};

/// The entry as it enters q, q' = V x / D or q'' = A x / D^2 (the variables are in normalized time).
inline double scaledEntry(const MapEntry& e, double D, int n) {
  const int block = e.input / n;
  return block == 0 ? e.value : block == 1 ? e.value / D : e.value / (D * D);
}

/// A time at which the motion is evaluated: an evaluation point of the parameterization, or a
/// time a point constraint names. Its kinematics are dense blocks over the few variables it
/// touches (`cols`): q = P x[cols], q' = V x[cols] / D, q'' = A x[cols] / D^2 (D = tf - t0).
struct EvaluationPoint {
  double s = 0;
  /// At a phase boundary, which phase the point belongs to (TrajectoryParameterization::evaluationSides()).
  Side side = Side::Either;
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
  /// Where the actuated coordinates' forces are variables (TranscriptionOptions): each such
  /// coordinate and its variable's column among `cols` (after every other column). Terms see
  /// tau_coordinate = x[cols[column]] here, and ActuatorForceDefinition's rows hold it to inverse dynamics.
  struct ForceVariable {
    int coordinate, column;
  };
  std::vector<ForceVariable> forceVariables;
  /// The column of coordinate i's force variable, or -1 where tau_i is inverse dynamics.
  int forceVariableColumn(int i) const {
    for (const ForceVariable& f : forceVariables)
      if (f.coordinate == i) return f.column;
    return -1;
  }
};

/// Two evaluation points adjacent in time, for objectives' pair terms: the union of their
/// columns and where each point's columns sit in it (-1: a column the pair terms do not meet).
struct AdjacentPair {
  int a = 0, b = 0;
  double ds = 0;  // s_b - s_a
  std::vector<int> cols;
  std::vector<int> localA, localB;
};

/// Every point of the transcription: the parameterization's evaluation points first (k = 0 ..
/// numEvaluation - 1, so that path terms index them directly), then one per time a point
/// constraint names.
struct TranscriptionPoints {
  std::vector<EvaluationPoint> all;
  int numEvaluation = 0;
  std::vector<std::vector<int>> ofConstraint;  ///< per constraint, the points it is bound to
  std::vector<AdjacentPair> pairs;             ///< when an objective has pair terms
};

/// Whether the evaluation points need tau: some integrand or pair term, or some path constraint, reads it.
bool evaluationPointsNeedTau(int numCoordinates, const std::vector<Objective*>& objectives,
                             const std::vector<Constraint*>& constraints);

/// Builds the points: their maps, the marker forces the constraints apply there, the force
/// variables of the evaluation points that need tau (the layout's forceVariableCoordinates()),
/// the constraints' points and the adjacent pairs. Throws InputError for a constraint's time
/// outside the interval.
TranscriptionPoints buildPoints(int numCoordinates, const TrajectoryParameterization& parameterization,
                                const TranscriptionTimes& times, const std::vector<Objective*>& objectives,
                                const std::vector<Constraint*>& constraints, const VariableLayout& layout);

}  // namespace spacetime
