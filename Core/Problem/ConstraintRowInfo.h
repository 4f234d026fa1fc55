#pragma once
/// @file A constraint row described in the user's terms, for diagnostics.
#include <string>
#include <vector>

namespace spacetime {

/// Which component a row belongs to, the quantity it bounds, and when, in seconds on the
/// solution's own time axis (so a free final time's rows carry the solved times, not the guess's).
struct ConstraintRowInfo {
  std::string component;  ///< e.g. "GeneralizedForceBounds 'force_limit'"
  std::string quantity;   ///< e.g. "x generalized force"; may be empty
  std::vector<double> times;  ///< the row's point(s); none for a row without a time
  bool spansInterval = false;  ///< times = {begin, end} of the interval the row ties together
  /// A row of the parameterization's own (its defects and linkage): numerics, not the task.
  bool ofParameterization = false;
};

/// "GeneralizedForceBounds 'force_limit' at t = 0.94 s: x generalized force", or "... on t = 0.9 to
/// 0.94 s: ..." for an interval's row.
std::string constraintRowText(const ConstraintRowInfo& row);

}  // namespace spacetime
