#include "Core/Trajectory/Trajectory.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>

#include "Core/Common/Error.h"
#include "Core/Common/Text.h"

namespace spacetime {
namespace {
std::string describe(const std::string& name) {
  return name.empty() ? std::string("trajectory") : "trajectory '" + name + "'";
}

bool isTimeLabel(const std::string& label) {
  std::string lower = label;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return lower == "time";
}
}  // namespace

Trajectory::Trajectory(std::vector<std::string> labels) : labels_(std::move(labels)) {
  std::set<std::string> seen;
  for (const auto& label : labels_) {
    if (label.empty()) throw Error("trajectory column label is empty");
    if (std::any_of(label.begin(), label.end(), [](unsigned char c) { return std::isspace(c); }))
      throw Error("trajectory column label '" + label + "' contains white space");
    if (isTimeLabel(label))
      throw Error("trajectory column label '" + label + "' is reserved for the time column");
    if (!seen.insert(label).second) throw Error("trajectory column label '" + label + "' appears twice");
  }
}

int Trajectory::columnIndex(const std::string& label) const {
  const auto it = std::find(labels_.begin(), labels_.end(), label);
  if (it == labels_.end())
    throw Error(describe(name) + " has no column '" + label + "'" + didYouMean(label, labels_));
  return static_cast<int>(it - labels_.begin());
}

bool Trajectory::hasColumn(const std::string& label) const {
  return std::find(labels_.begin(), labels_.end(), label) != labels_.end();
}

void Trajectory::appendRow(double time, const Eigen::VectorXd& values) {
  if (values.size() != numColumns())
    throw Error(describe(name) + ": row has " + std::to_string(values.size()) + " values, expected " +
                std::to_string(numColumns()));
  if (!std::isfinite(time)) throw Error(describe(name) + ": time " + formatDouble(time) + " is not finite");
  if (!times_.empty() && !(time > times_.back()))
    throw Error(describe(name) + ": time " + formatDouble(time) + " does not increase (previous time " +
                formatDouble(times_.back()) + ")");
  times_.push_back(time);
  data_.insert(data_.end(), values.data(), values.data() + values.size());
}

void Trajectory::checkColumn(int j) const {
  if (j < 0 || j >= numColumns())
    throw Error(describe(name) + ": column index " + std::to_string(j) + " out of range (" +
                std::to_string(numColumns()) + " columns)");
}

void Trajectory::checkRow(int i) const {
  if (i < 0 || i >= numRows())
    throw Error(describe(name) + ": row index " + std::to_string(i) + " out of range (" +
                std::to_string(numRows()) + " rows)");
}

Eigen::VectorXd Trajectory::column(int j) const {
  checkColumn(j);
  Eigen::VectorXd out(numRows());
  for (int i = 0; i < numRows(); ++i) out[i] = data_[static_cast<size_t>(i) * labels_.size() + j];
  return out;
}

Eigen::VectorXd Trajectory::column(const std::string& label) const { return column(columnIndex(label)); }

Eigen::VectorXd Trajectory::row(int i) const {
  checkRow(i);
  return Eigen::Map<const Eigen::VectorXd>(data_.data() + static_cast<size_t>(i) * labels_.size(),
                                           numColumns());
}

double Trajectory::value(int i, int j) const {
  checkRow(i);
  checkColumn(j);
  return data_[static_cast<size_t>(i) * labels_.size() + j];
}

double Trajectory::interpolate(int col, double t) const {
  checkColumn(col);
  if (times_.empty()) throw Error(describe(name) + " has no rows to interpolate");
  if (std::isnan(t)) throw Error(describe(name) + ": cannot interpolate at time NaN");
  if (t <= times_.front()) return value(0, col);
  if (t >= times_.back()) return value(numRows() - 1, col);
  // First time > t; the segment is [hi - 1, hi].
  const int hi = static_cast<int>(std::upper_bound(times_.begin(), times_.end(), t) - times_.begin());
  const int lo = hi - 1;
  const double t0 = times_[lo], t1 = times_[hi];
  const double v0 = value(lo, col), v1 = value(hi, col);
  const double s = (t - t0) / (t1 - t0);
  return v0 + s * (v1 - v0);
}

}  // namespace spacetime
