#include "Core/Verification/ReplayGrid.h"

#include <algorithm>
#include <cmath>

namespace spacetime {

std::vector<double> timesInside(std::vector<double> times, double lo, double hi) {
  const double eps = 1e-12 * std::max({1.0, std::abs(lo), std::abs(hi)});
  std::sort(times.begin(), times.end());
  std::vector<double> out;
  for (double t : times) {
    if (!(t > lo + eps && t < hi - eps)) continue;
    if (!out.empty() && t - out.back() <= eps) continue;
    out.push_back(t);
  }
  return out;
}

ReplayGrid makeReplayGrid(double t0, double tf, double step, const std::vector<double>& restartTimes,
                          const std::vector<double>& discontinuities, bool restartAtDiscontinuities,
                          const std::vector<double>& motionBreakpoints) {
  ReplayGrid grid;
  std::vector<double> restarts = restartTimes;
  if (restartAtDiscontinuities) restarts.insert(restarts.end(), discontinuities.begin(), discontinuities.end());
  grid.restarts = timesInside(restarts, t0, tf);

  std::vector<double> uniform;
  for (long k = 0; t0 + k * step < tf - 1e-9 * step; ++k) uniform.push_back(t0 + k * step);
  uniform.push_back(tf);
  uniform.insert(uniform.end(), grid.restarts.begin(), grid.restarts.end());
  const std::vector<double> inner = timesInside(uniform, t0, tf);
  grid.outputTimes.push_back(t0);
  grid.outputTimes.insert(grid.outputTimes.end(), inner.begin(), inner.end());
  grid.outputTimes.push_back(tf);

  std::vector<double> breakpoints = motionBreakpoints;
  breakpoints.insert(breakpoints.end(), grid.restarts.begin(), grid.restarts.end());
  breakpoints.insert(breakpoints.end(), discontinuities.begin(), discontinuities.end());
  grid.breakpoints = timesInside(breakpoints, t0, tf);
  grid.breakpoints.push_back(tf);
  return grid;
}

}  // namespace spacetime
