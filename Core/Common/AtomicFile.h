#pragma once
/// @file Writing a whole file so that readers see either the old contents or the new, never a
/// half-written file (results, summary.json, trajectories).
#include <string>

namespace spacetime {

/// Writes contents to path atomically: the text goes to a new temporary file in the same
/// folder (named "<path>.tmp-<pid>-<n>"), which is flushed to disk and then renamed over path.
/// If anything fails, the temporary file is removed and an existing file at path is left
/// untouched. The new file gets the usual permissions (0666 minus the umask).
/// Throws Error (naming the path and the system's reason) if the folder does not exist or is
/// not writable, the disk is full, or path cannot be replaced (e.g. it is a folder).
void writeFileAtomically(const std::string& path, const std::string& contents);

}  // namespace spacetime
