#pragma once
/// @file The times of a forward-dynamics replay: where it compares, where it must not step
/// across, where it restarts.
#include <vector>

namespace spacetime {

/// The times of one replay over [t0, tf], each list ascending and without near duplicates.
struct ReplayGrid {
  /// Where the replay restarts from the solution's state, inside (t0, tf).
  std::vector<double> restarts;
  /// Where replayed and solution q are compared: t0, t0 + step, ..., tf, with every restart
  /// time on it.
  std::vector<double> outputTimes;
  /// Times the integrator never steps across (the forcing may jump there): the motion's
  /// breakpoints, the restarts and the constraints' discontinuity times inside (t0, tf), then tf.
  std::vector<double> breakpoints;
};

/// The grid of a replay over [t0, tf] with output step `step` (s, positive): `restartTimes` are
/// the restarts asked for, `discontinuities` the times at which the forcing may jump (restarts
/// too when `restartAtDiscontinuities`), `motionBreakpoints` the motion's own sample times.
/// Times outside (t0, tf) are dropped.
ReplayGrid makeReplayGrid(double t0, double tf, double step, const std::vector<double>& restartTimes,
                          const std::vector<double>& discontinuities, bool restartAtDiscontinuities,
                          const std::vector<double>& motionBreakpoints);

/// `times` sorted, without near duplicates (within 1e-12 relative), strictly inside (lo, hi).
std::vector<double> timesInside(std::vector<double> times, double lo, double hi);

}  // namespace spacetime
