#pragma once
/// @file The fuzz input as a file: the readers take a path, not bytes.
#include <stdlib.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include <spdlog/spdlog.h>

namespace spacetime::fuzz {

/// A folder of this process's own, removed at exit. It holds nothing but the input, so a
/// relative path in the input names no file, and two harnesses running at once do not collide.
class InputFolder {
 public:
  InputFolder() {
    std::string pattern = (std::filesystem::temp_directory_path() / "spacetime-fuzz-XXXXXX").string();
    if (!mkdtemp(pattern.data())) abort();
    path_ = pattern;
  }
  ~InputFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// Writes the input to the file `name` (its extension chooses the reader) and returns its path.
inline std::string writeInput(const uint8_t* data, size_t size, const std::string& name) {
  static const InputFolder folder;
  const std::string path = (folder.path() / name).string();
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) abort();
  return path;
}

/// The readers' info lines (a model's skipped elements) would flood the fuzzer's output.
inline void silenceLogging() { spdlog::set_level(spdlog::level::off); }

}  // namespace spacetime::fuzz
