#include "Core/Common/AtomicFile.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "Core/Common/Error.h"
#include "Core/Common/Interruption.h"

namespace spacetime {
namespace {
std::string reason(int error) { return std::strerror(error); }

std::string folderOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? std::string("/") : path.substr(0, slash);
}

/// Removes the temporary file and throws; keeps errno's message from the failed call.
[[noreturn]] void fail(int fd, const std::string& temporary, const std::string& path,
                       const std::string& what, int error) {
  if (fd >= 0) ::close(fd);
  ::unlink(temporary.c_str());
  throw Error("cannot write '" + path + "': " + what + ": " + reason(error));
}

/// Writes contents to a fresh temporary file next to path, flushed to disk; returns its name.
std::string stage(const std::string& path, const std::string& contents) {
  if (path.empty()) throw Error("cannot write a file with an empty name");
  const std::string folder = folderOf(path);
  struct stat info {};
  if (::stat(folder.c_str(), &info) != 0)
    throw Error("cannot write '" + path + "': folder '" + folder + "' does not exist");
  if (!S_ISDIR(info.st_mode)) throw Error("cannot write '" + path + "': '" + folder + "' is not a folder");
  if (::stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode))
    throw Error("cannot write '" + path + "': it is a folder");

  // A fresh name: pid + counter, retried if it happens to exist (O_EXCL).
  static std::atomic<unsigned> counter{0};
  std::string temporary;
  int fd = -1;
  for (int attempt = 0; fd < 0; ++attempt) {
    temporary = path + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
    fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && (errno != EEXIST || attempt > 100))
      throw Error("cannot write '" + path + "': cannot create a file in '" + folder + "': " + reason(errno));
  }

  const char* data = contents.data();
  size_t left = contents.size();
  while (left > 0) {
    const ssize_t written = ::write(fd, data, left);
    if (written < 0) {
      if (errno == EINTR) continue;
      fail(fd, temporary, path, "write failed", errno);
    }
    if (written == 0) fail(fd, temporary, path, "write failed", EIO);
    data += written;
    left -= static_cast<size_t>(written);
  }
  if (::fsync(fd) != 0) fail(fd, temporary, path, "flush to disk failed", errno);
  if (::close(fd) != 0) fail(-1, temporary, path, "close failed", errno);
  return temporary;
}
}  // namespace

void writeFileAtomically(const std::string& path, const std::string& contents) {
  const std::string temporary = stage(path, contents);
  if (::rename(temporary.c_str(), path.c_str()) != 0) fail(-1, temporary, path, "rename failed", errno);
}

void checkWritableFolder(const std::string& folder) {
  // The folder, or the nearest ancestor that exists (where the folder would be created).
  std::filesystem::path existing = std::filesystem::absolute(folder);
  std::error_code ec;
  while (!std::filesystem::exists(existing, ec) && existing.has_parent_path() && existing != existing.parent_path())
    existing = existing.parent_path();
  if (!std::filesystem::is_directory(existing, ec))
    throw Error("cannot write into '" + folder + "': '" + existing.string() + "' is not a folder");
  try {
    ::unlink(stage((existing / ".spacetime-write-probe").string(), "").c_str());
  } catch (const Error& e) {
    throw Error("cannot write into '" + folder + "': " + e.what());
  }
}

void writeFilesAtomically(const std::vector<std::pair<std::string, std::string>>& files) {
  std::vector<std::string> staged;
  try {
    for (const auto& [path, contents] : files) staged.push_back(stage(path, contents));
  } catch (const Error&) {
    for (const std::string& temporary : staged) ::unlink(temporary.c_str());
    throw;
  }
  // Renames within one folder do not fail for want of space; a second Ctrl-C waits for the last.
  const SignalsHeldBack held;
  for (size_t k = 0; k < files.size(); ++k)
    if (::rename(staged[k].c_str(), files[k].first.c_str()) != 0) {
      const int error = errno;
      for (size_t j = k; j < staged.size(); ++j) ::unlink(staged[j].c_str());
      throw Error("cannot write '" + files[k].first + "': rename failed: " + reason(error));
    }
}

}  // namespace spacetime
