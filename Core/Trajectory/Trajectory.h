#pragma once
/// @file A trajectory: a strictly increasing time column plus named columns of doubles, the
/// in-memory form of an OpenSim .sto/.mot file (see StoFile.h for reading and writing).
#include <map>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace spacetime {

/// A table of values over time: one row per time, one column per label. The time column is
/// kept apart (times()) and is not one of the labels. Times are strictly increasing.
class Trajectory {
 public:
  Trajectory() = default;
  /// A trajectory with these columns (without "time") and no rows.
  /// Throws Error if a label is empty, contains white space (it could not be written to a
  /// .sto file and read back), is "time" (any case), or appears twice.
  explicit Trajectory(std::vector<std::string> labels);

  /// Number of rows (times).
  int numRows() const { return static_cast<int>(times_.size()); }
  /// Number of columns, without the time column.
  int numColumns() const { return static_cast<int>(labels_.size()); }
  /// The time of each row.
  const std::vector<double>& times() const { return times_; }
  /// The column labels, without "time".
  const std::vector<std::string>& labels() const { return labels_; }

  /// Index of the column with this label. Throws Error naming the trajectory, with a
  /// "did you mean" suggestion, if there is no such column.
  int columnIndex(const std::string& label) const;
  /// Whether a column has this label.
  bool hasColumn(const std::string& label) const;

  /// Appends a row. Throws Error if values.size() != numColumns(), if time is not finite, or
  /// if time is not strictly greater than the last row's time. Values may be any double
  /// (NaN marks missing data, as in OpenSim).
  void appendRow(double time, const Eigen::VectorXd& values);

  /// Column j over all rows. Throws Error if j is out of range.
  Eigen::VectorXd column(int j) const;
  /// The column with this label. Throws Error as columnIndex() does.
  Eigen::VectorXd column(const std::string& label) const;
  /// Row i (without its time). Throws Error if i is out of range.
  Eigen::VectorXd row(int i) const;
  /// The value at row i, column j. Throws Error if either is out of range.
  double value(int row, int col) const;

  /// Linear interpolation of column col at time t; clamped to the first/last value outside
  /// [times().front(), times().back()]. Throws Error if col is out of range, the trajectory
  /// has no rows, or t is NaN.
  double interpolate(int col, double t) const;

  /// The table's name: the first header line of a .sto file (e.g. "solution").
  std::string name;
  /// Extra header key=value lines, in key order (e.g. "solver" -> "ipopt"). Keys reserved
  /// by the file format (version, nRows, nColumns, inDegrees, DataType, endheader) are not
  /// kept here.
  std::map<std::string, std::string> metadata;
  /// True when the rotational values held are in degrees: the file said inDegrees=yes and
  /// the reader was not told which columns are rotational, so none were converted. False
  /// when the values are in SI units/radians (the normal case). writeSto writes it back as
  /// inDegrees=yes/no so a file's meaning survives a read and write.
  bool inDegrees = false;
  /// The file line of each row, for errors that name it (readSto fills it; empty when the
  /// table was built in memory).
  std::vector<int> rowLines;

 private:
  void checkColumn(int j) const;
  void checkRow(int i) const;

  std::vector<std::string> labels_;
  std::vector<double> times_;
  std::vector<double> data_;  // row-major, numRows() x numColumns()
};

}  // namespace spacetime
