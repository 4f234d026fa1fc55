#pragma once
/// @file Sizes refused at their line before anything is allocated for them: a typo's 10^9 mesh
/// intervals, a list of 10^6 numbers or a model of 10^5 bodies would otherwise exhaust memory or
/// run for days before failing. Each limit is far above any real use and can be raised:
/// `spacetime-tool --limit NAME=N`.
#include <string>

namespace spacetime {

struct InputLimits {
  int intervals = 20000;      ///< "intervals": a parameterization's mesh (num_intervals, num_segments, max_intervals)
  int listLength = 100000;    ///< "list-length": the values of one list property
  int bodies = 2000;          ///< "bodies": the bodies (links) of a model
};

/// The limits in force in this process (the command line's --limit sets them before reading).
InputLimits& inputLimits();

/// Sets one limit from "NAME=N" (NAME one of intervals, list-length, bodies; N a positive
/// integer). Throws Error naming the allowed names, or the bad value.
void setInputLimit(const std::string& assignment);

/// The end of a limit's error message, e.g. "above the limit of 20000 intervals (raise it with
/// --limit intervals=N)"; `unit` names what is counted.
std::string limitText(int limit, const char* unit, const char* name);

}  // namespace spacetime
