#pragma once
/// @file Reading and writing OpenSim .sto/.mot files.
///
/// Format (both OpenSim 4's TimeSeriesTable/STOFileAdapter and its legacy Storage class):
///
///     solution                 <- optional name line (only as the first line, has no '=')
///     version=1                <- header key=value lines, in any order
///     nRows=21
///     nColumns=3               <- counts the time column
///     inDegrees=no
///     endheader
///     time    /x    /y         <- labels, tab (or white space) separated, "time" first
///     0       0     0          <- one row per time
///
/// Checked against OpenSim 4.6 by Tests/CrossCheck/check_sto_with_opensim.py. Note that
/// OpenSim itself writes fewer digits than a double holds (STOFileAdapter 16 significant
/// digits, Storage.print "%16.8lf"), so only files written by writeSto round-trip exactly.
#include <functional>
#include <string>

#include "Core/Trajectory/Trajectory.h"

namespace spacetime {

/// Reads an OpenSim .sto or .mot file, in the OpenSim 4 TimeSeriesTable format or the legacy
/// Storage format.
///
/// Header: every line up to "endheader". The first line, if it has no '=', is the name
/// (Trajectory::name; may be empty). "key=value" lines: version (ignored), nRows and
/// nColumns (checked against the data when present), inDegrees=yes|no, DataType (must be
/// double); every other key goes to Trajectory::metadata (keys and values trimmed). Other
/// lines are ignored. Then the label line (blank lines skipped) whose first label is "time",
/// then rows of white-space separated numbers (blank lines skipped; "nan", "inf" accepted).
///
/// @param path  the file.
/// @param isRotational  says whether a column holds a rotational value, speed or
///   acceleration. When the file says inDegrees=yes and isRotational is given, those columns
///   are converted to radians (times pi/180) and the result has inDegrees=false; without it
///   nothing is converted and the result has inDegrees=true.
/// @throws Error if the file cannot be opened.
/// @throws InputError (path, line) for: no "endheader" (line = last line); a bad nRows,
///   nColumns, inDegrees or DataType value (its line); no label line, first label not
///   "time", a duplicate or otherwise invalid label, nColumns not matching the labels, or no
///   data rows (the label line); a row with the wrong number of fields, an unparsable
///   number, a non-finite or non-increasing time (that row's line); nRows not matching the
///   number of rows (the nRows line).
Trajectory readSto(const std::string& path, const std::function<bool(const std::string&)>& isRotational = {});

/// Writes a trajectory as an OpenSim 4 .sto file that both TimeSeriesTable (STOFileAdapter)
/// and the legacy Storage class read: the name line, "version=1", "nRows=N", "nColumns=M"
/// (M counts time), "inDegrees=no" (yes if trajectory.inDegrees), the metadata lines
/// "key=value", "endheader", the tab-separated labels "time\t...", then tab-separated rows
/// in shortest round-trip form, so readSto gives back the same doubles bit for bit.
/// The file is written atomically (writeFileAtomically): an existing file is replaced
/// whole or not at all.
/// Non-finite values are written as "nan"/"inf"/"-inf"; readSto reads them back, but OpenSim
/// 4.6 does not (TimeSeriesTable reads "inf" as NaN; Storage stops reading at the first
/// "nan"/"inf" row), so only finite trajectories are portable to OpenSim.
/// @throws Error if the trajectory has no rows; if the name has a newline or '=' or is
///   "endheader"; if a metadata key is empty, has '=', white space at its ends, a newline or
///   is one the format reserves (version, nRows, nColumns, inDegrees, DataType, endheader,
///   header); if a value has a newline or white space at its ends (it would not read back);
///   or if the file cannot be written (folder missing or unwritable, disk full, path is a
///   folder).
void writeSto(const Trajectory& trajectory, const std::string& path);
/// The text writeSto writes, for a file written together with others (writeFilesAtomically);
/// `path` is only named in its errors, which are writeSto's but for the file's own.
std::string stoText(const Trajectory& trajectory, const std::string& path);

}  // namespace spacetime
