#include "Tests/Support/GaitRealism.h"

#include <cmath>
#include <fstream>
#include <numeric>
#include <sstream>
#include <stdexcept>

namespace spacetime::test {

GaitCurves readWinterStride(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  const double weight = 56.7 * 9.81;
  GaitCurves c;
  std::string line;
  bool header = true;
  int lineNumber = 0;
  while (std::getline(in, line)) {
    ++lineNumber;
    if (line.empty() || line[0] == '#') continue;
    if (header) {  // percent,ankle_deg,knee_deg,hip_deg,grf_x_N,grf_y_N
      header = false;
      continue;
    }
    std::stringstream s(line);
    std::vector<double> v;
    for (std::string field; std::getline(s, field, ',');) v.push_back(std::stod(field));
    if (v.size() != 6) throw std::runtime_error(path + ":" + std::to_string(lineNumber) + ": expected 6 values");
    c.percent.push_back(v[0]);
    c.ankle.push_back(v[1]);
    c.knee.push_back(v[2]);
    c.hip.push_back(v[3]);
    c.forceX.push_back(v[4] / weight);
    c.forceY.push_back(v[5] / weight);
  }
  if (c.percent.size() < 2) throw std::runtime_error(path + ": no data rows");
  return c;
}

double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  const double n = static_cast<double>(a.size());
  const double ma = std::accumulate(a.begin(), a.end(), 0.0) / n, mb = std::accumulate(b.begin(), b.end(), 0.0) / n;
  double sab = 0, saa = 0, sbb = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : 0;
}

double rmsDifference(const std::vector<double>& a, const std::vector<double>& b) {
  double sum = 0;
  for (size_t i = 0; i < a.size(); ++i) sum += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(sum / static_cast<double>(a.size()));
}

bool VerticalForceShape::personLike() const {
  return firstPeak >= 1.0 && firstPeak <= 1.35 && secondPeak >= 1.0 && secondPeak <= 1.35 && trough < 0.95;
}

VerticalForceShape verticalForceShape(const std::vector<double>& percent, const std::vector<double>& force,
                                      double stancePercent) {
  VerticalForceShape shape;
  size_t first = 0, second = 0;
  bool haveFirst = false, haveSecond = false;
  for (size_t i = 0; i < percent.size(); ++i) {
    if (percent[i] > stancePercent) break;
    if (percent[i] <= stancePercent / 2) {
      if (!haveFirst || force[i] > force[first]) first = i, haveFirst = true;
    } else if (!haveSecond || force[i] > force[second]) {
      second = i, haveSecond = true;
    }
  }
  if (!haveFirst || !haveSecond) return shape;
  shape.firstPeak = force[first];
  shape.secondPeak = force[second];
  shape.trough = force[first];
  for (size_t i = first; i <= second; ++i) shape.trough = std::min(shape.trough, force[i]);
  return shape;
}

}  // namespace spacetime::test
