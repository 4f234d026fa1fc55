#pragma once
/// @file A walk's curves against a person's: the reference stride of Tests/data (Winter 2009,
/// Appendix A), correlation and RMS difference per curve, and the shape of the vertical ground
/// force (two peaks and the trough between them).
#include <string>
#include <vector>

namespace spacetime::test {

/// A stride's curves over the percent of the cycle from heel contact: joint angles in degrees
/// (ankle dorsiflexion, knee flexion, hip flexion positive), the ground force on one foot in body
/// weights (fore-aft positive forward, vertical up).
struct GaitCurves {
  std::vector<double> percent, ankle, knee, hip, forceX, forceY;
};

/// Reads Tests/data/winter2009_walking_stride.csv ('#' lines are comments; forces in N, divided
/// by the subject's weight, 56.7 kg x 9.81). Throws std::runtime_error for a missing or malformed file.
GaitCurves readWinterStride(const std::string& path);

/// Pearson's correlation of two equally long series (0 when either is constant).
double correlation(const std::vector<double>& a, const std::vector<double>& b);
/// The root mean square of a - b.
double rmsDifference(const std::vector<double>& a, const std::vector<double>& b);

/// The vertical ground force of one stance: its largest value in each half of the stance and the
/// smallest between the two peaks' times.
struct VerticalForceShape {
  double firstPeak = 0, trough = 0, secondPeak = 0;
  /// A person's walk: both peaks 1.0 to 1.35 body weights, the trough below 0.95.
  bool personLike() const;
};

/// The shape of `force` (body weights) over `percent`, the stance being [0, stancePercent].
VerticalForceShape verticalForceShape(const std::vector<double>& percent, const std::vector<double>& force,
                                      double stancePercent);

}  // namespace spacetime::test
