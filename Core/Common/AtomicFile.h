#pragma once
/// @file Writing a whole file so that readers see either the old contents or the new, never a
/// half-written file (results, summary.json, trajectories).
#include <string>
#include <utility>
#include <vector>

namespace spacetime {

/// Writes contents to path atomically: the text goes to a new temporary file in the same
/// folder (named "<path>.tmp-<pid>-<n>"), which is flushed to disk and then renamed over path.
/// If anything fails, the temporary file is removed and an existing file at path is left
/// untouched. The new file gets the usual permissions (0666 minus the umask).
/// Throws Error (naming the path and the system's reason) if the folder does not exist or is
/// not writable, the disk is full, or path cannot be replaced (e.g. it is a folder).
void writeFileAtomically(const std::string& path, const std::string& contents);

/// Writes several files as one: each (path, contents) is written to its temporary file first,
/// and only when all are on disk are they renamed into place, one after the other, with a second
/// Ctrl-C held back until the last (SignalsHeldBack). A failure before the renames leaves every
/// path untouched. Throws Error as writeFileAtomically does.
void writeFilesAtomically(const std::vector<std::pair<std::string, std::string>>& files);

/// Checks that a file can be created in `folder`, or, if it does not exist yet, in its nearest
/// existing ancestor (where it would be created); creates and leaves nothing. For a failure
/// known before hours of work rather than after. Throws Error naming the folder and the
/// system's reason (read-only, no permission, a file in the way).
void checkWritableFolder(const std::string& folder);

}  // namespace spacetime
