/// libFuzzer harness: a .sto trajectory read (readSto), with the degrees-to-radians conversion of
/// the columns a model would call rotational. An InputError or Error is the expected answer to
/// bad input; a crash, a sanitizer report, any other exception or a hang is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "Core/Common/Error.h"
#include "Core/Trajectory/StoFile.h"
#include "Tests/Fuzz/FuzzInput.h"

namespace {
/// Some columns rotational and some not, as a model's would be, so both kinds are read.
bool isRotational(const std::string& label) { return label.find("/value") != std::string::npos; }
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = spacetime::fuzz::writeInput(data, size, "trajectory.sto");
  try {
    spacetime::readSto(path, isRotational);
  } catch (const spacetime::Error&) {
  }
  return 0;
}
