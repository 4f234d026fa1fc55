#include "Core/Trajectory/StoFile.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cfloat>
#include <cstdlib>
#include <cmath>
#include <map>
#include <cstring>
#include <fstream>
#include <optional>
#include <set>

#include "Core/Common/Error.h"
#include "Core/Common/Text.h"
#include "Core/Common/AtomicFile.h"

namespace spacetime {
namespace {

std::string lowercase(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

/// Header keys that describe the file layout; never kept in (nor written from) metadata.
bool isReservedKey(const std::string& key) {
  static const std::set<std::string> reserved = {"version", "nrows", "ncolumns", "indegrees",
                                                 "datatype", "endheader", "header"};
  return reserved.count(lowercase(key)) > 0;
}

bool hasNewline(const std::string& text) { return text.find_first_of("\r\n") != std::string::npos; }

/// Reads lines, counting them (1-based) and dropping a trailing '\r' (files from Windows).
class LineReader {
 public:
  explicit LineReader(std::istream& in) : in_(in) {}
  bool next(std::string& line) {
    if (!std::getline(in_, line)) return false;
    ++number_;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  }
  int number() const { return number_; }

 private:
  std::istream& in_;
  int number_ = 0;
};

/// parseDouble, but also accepting numbers that underflow to a subnormal or zero (5e-324):
/// they are valid doubles, writeSto writes them and OpenSim reads them. Overflow (1e999)
/// is still refused.
std::optional<double> parseNumber(const std::string& text) {
  if (auto value = parseDouble(text)) return value;
  const std::string t = trim(text);
  if (t.empty()) return std::nullopt;
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(t.c_str(), &end);
  if (end != t.c_str() + t.size() || errno != ERANGE || std::fabs(value) >= DBL_MIN) return std::nullopt;
  return value;
}

/// An error at a line of the file being read.
InputError fileError(const std::string& path, int line, const std::string& message) {
  return InputError(path, line, "", message);
}

/// What the header (up to "endheader") says.
struct StoHeader {
  std::string name;
  std::map<std::string, std::string> metadata;
  bool inDegrees = false;
  std::optional<int> nRows, nColumns;
  int nRowsLine = 0;
};

/// Reads one "key=value" header line into `header`; throws InputError at `lineNumber` for a
/// layout key with a bad value.
void readHeaderEntry(const std::string& path, int lineNumber, const std::string& text, size_t equals,
                     StoHeader& header) {
  const std::string key = trim(text.substr(0, equals));
  const std::string value = trim(text.substr(equals + 1));
  const std::string lowerKey = lowercase(key);
  if (lowerKey == "version" || lowerKey == "header") {
    // Any version: both formats share the layout read here.
  } else if (lowerKey == "nrows") {
    header.nRows = parseInt(value);
    if (!header.nRows || *header.nRows < 0) throw fileError(path, lineNumber, "nRows='" + value + "' is not a row count");
    header.nRowsLine = lineNumber;
  } else if (lowerKey == "ncolumns") {
    header.nColumns = parseInt(value);
    if (!header.nColumns || *header.nColumns < 1)
      throw fileError(path, lineNumber, "nColumns='" + value + "' is not a column count");
  } else if (lowerKey == "indegrees") {
    const std::string v = lowercase(value);
    if (v == "yes" || v == "true") header.inDegrees = true;
    else if (v == "no" || v == "false") header.inDegrees = false;
    else throw fileError(path, lineNumber, "inDegrees='" + value + "': expected 'yes' or 'no'");
  } else if (lowerKey == "datatype") {
    if (value != "double")
      throw fileError(path, lineNumber, "DataType='" + value + "' is not supported: only columns of double are read");
  } else if (!key.empty()) {
    header.metadata[key] = value;
  }
}

/// Reads the header up to and including its "endheader" line. Throws InputError.
StoHeader readHeader(const std::string& path, LineReader& reader) {
  StoHeader header;
  std::string line;
  while (reader.next(line)) {
    const std::string text = trim(line);
    if (text == "endheader") return header;
    const auto equals = text.find('=');
    if (equals == std::string::npos) {
      if (reader.number() == 1) header.name = text;  // other free text lines (descriptions) are ignored
      continue;
    }
    readHeaderEntry(path, reader.number(), text, equals, header);
  }
  throw fileError(path, std::max(reader.number(), 1),
                  "no 'endheader' line: the header must end with a line 'endheader'");
}

/// Reads the column labels after the header (blank lines skipped) into an empty trajectory with
/// the header's name and metadata; `labelLine` gets the labels' line. Throws InputError.
Trajectory readColumnLabels(const std::string& path, LineReader& reader, const StoHeader& header, int& labelLine) {
  std::vector<std::string> fields;
  std::string line;
  while (fields.empty()) {
    if (!reader.next(line)) throw fileError(path, reader.number(), "no column labels after 'endheader'");
    fields = splitWhitespace(line);
  }
  labelLine = reader.number();
  if (lowercase(fields.front()) != "time")
    throw fileError(path, labelLine, "the first column must be 'time', found '" + fields.front() + "'");
  std::vector<std::string> labels(fields.begin() + 1, fields.end());
  std::set<std::string> seen;
  for (const auto& label : labels)
    if (!seen.insert(label).second) throw fileError(path, labelLine, "column label '" + label + "' appears twice");
  if (header.nColumns && *header.nColumns != static_cast<int>(fields.size()))
    throw fileError(path, labelLine,
                    "the header says nColumns=" + std::to_string(*header.nColumns) + " but there are " +
                        std::to_string(fields.size()) + " columns (with time)");
  Trajectory trajectory;
  try {
    trajectory = Trajectory(labels);
  } catch (const Error& e) {
    throw fileError(path, labelLine, e.what());
  }
  trajectory.name = header.name;
  trajectory.metadata = header.metadata;
  return trajectory;
}

/// Reads the data rows to the end of the file into `trajectory`, converting the columns
/// `rotational` from degrees. Throws InputError for a row of the wrong width, a value that is not
/// a number, or a time that is not finite or does not increase.
void readRows(const std::string& path, LineReader& reader, const std::vector<int>& rotational, Trajectory& trajectory) {
  const std::vector<std::string>& labels = trajectory.labels();
  const double degree = 3.14159265358979323846 / 180.0;
  Eigen::VectorXd values(static_cast<Eigen::Index>(labels.size()));
  double previousTime = 0;
  std::string line;
  while (reader.next(line)) {
    const std::vector<std::string> fields = splitWhitespace(line);
    if (fields.empty()) continue;
    const int number = reader.number();
    if (fields.size() != labels.size() + 1)
      throw fileError(path, number, "row has " + std::to_string(fields.size()) + " fields, expected " +
                                        std::to_string(labels.size() + 1) + " (time and " +
                                        std::to_string(labels.size()) + " columns)");
    const auto time = parseNumber(fields[0]);
    if (!time) throw fileError(path, number, "cannot read time '" + fields[0] + "' as a number");
    if (!std::isfinite(*time)) throw fileError(path, number, "time '" + fields[0] + "' is not finite");
    if (trajectory.numRows() > 0 && !(*time > previousTime))
      throw fileError(path, number, "time " + fields[0] + " does not increase (previous row's time is " +
                                        formatDouble(previousTime) + ")");
    for (size_t j = 0; j < labels.size(); ++j) {
      const auto v = parseNumber(fields[j + 1]);
      if (!v)
        throw fileError(path, number, "cannot read '" + fields[j + 1] + "' (column '" + labels[j] + "') as a number");
      values[static_cast<Eigen::Index>(j)] = *v;
    }
    for (int j : rotational) values[j] *= degree;
    trajectory.appendRow(*time, values);
    trajectory.rowLines.push_back(number);
    previousTime = *time;
  }
}

}  // namespace

Trajectory readSto(const std::string& path, const std::function<bool(const std::string&)>& isRotational) {
  std::ifstream in(path);
  if (!in) throw Error("cannot open trajectory file '" + path + "': " + std::strerror(errno));
  LineReader reader(in);
  const StoHeader header = readHeader(path, reader);
  int labelLine = 0;
  Trajectory trajectory = readColumnLabels(path, reader, header, labelLine);

  // Which columns to convert from degrees.
  std::vector<int> rotational;
  const std::vector<std::string>& labels = trajectory.labels();
  if (header.inDegrees && isRotational)
    for (int j = 0; j < static_cast<int>(labels.size()); ++j)
      if (isRotational(labels[j])) rotational.push_back(j);
  trajectory.inDegrees = header.inDegrees && !isRotational;

  readRows(path, reader, rotational, trajectory);
  if (trajectory.numRows() == 0) throw fileError(path, labelLine, "no data rows after the column labels");
  if (header.nRows && *header.nRows != trajectory.numRows())
    throw fileError(path, header.nRowsLine,
                    "the header says nRows=" + std::to_string(*header.nRows) + " but there are " +
                        std::to_string(trajectory.numRows()) + " data rows (is the file cut short?)");
  return trajectory;
}

std::string stoText(const Trajectory& trajectory, const std::string& path) {
  const std::string where = "cannot write trajectory '" + path + "': ";
  if (trajectory.numRows() == 0) throw Error(where + "the trajectory has no rows");
  const std::string& name = trajectory.name;
  if (hasNewline(name) || name.find('=') != std::string::npos || trim(name) == "endheader" || trim(name) != name)
    throw Error(where + "the name '" + name + "' cannot be a header line (no newline, '=', surrounding "
                        "white space, or 'endheader')");
  for (const auto& [key, value] : trajectory.metadata) {
    if (key.empty() || key.find('=') != std::string::npos || hasNewline(key) || trim(key) != key)
      throw Error(where + "metadata key '" + key + "' cannot be a header key (empty, '=', newline or "
                          "surrounding white space)");
    if (isReservedKey(key)) throw Error(where + "metadata key '" + key + "' is reserved by the file format");
    if (hasNewline(value) || trim(value) != value)
      throw Error(where + "metadata '" + key + "' has a value with a newline or surrounding white space");
  }

  std::string text;
  text.reserve(64 + static_cast<size_t>(trajectory.numRows()) * (trajectory.numColumns() + 1) * 24);
  text += name + "\n";
  text += "version=1\n";
  text += "nRows=" + std::to_string(trajectory.numRows()) + "\n";
  text += "nColumns=" + std::to_string(trajectory.numColumns() + 1) + "\n";
  text += std::string("inDegrees=") + (trajectory.inDegrees ? "yes" : "no") + "\n";
  for (const auto& [key, value] : trajectory.metadata) text += key + "=" + value + "\n";
  text += "endheader\n";
  text += "time";
  for (const auto& label : trajectory.labels()) text += "\t" + label;
  text += "\n";
  for (int i = 0; i < trajectory.numRows(); ++i) {
    text += formatDouble(trajectory.times()[i]);
    for (int j = 0; j < trajectory.numColumns(); ++j) {
      text += '\t';
      text += formatDouble(trajectory.value(i, j));
    }
    text += '\n';
  }
  return text;
}

void writeSto(const Trajectory& trajectory, const std::string& path) { writeFileAtomically(path, stoText(trajectory, path)); }

}  // namespace spacetime
