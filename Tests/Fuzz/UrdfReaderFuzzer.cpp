/// libFuzzer harness: a URDF model read and built (Model::load: readUrdf, which runs urdfdom,
/// then Model::build). An InputError or Error is the expected answer to bad input; a crash, a
/// sanitizer report, any other exception or a hang is a bug.
#include <cstddef>
#include <cstdint>

#include "Core/Common/Error.h"
#include "Core/Model/Model.h"
#include "Tests/Fuzz/FuzzInput.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  spacetime::fuzz::silenceLogging();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = spacetime::fuzz::writeInput(data, size, "model.urdf");
  try {
    spacetime::Model::load(path);
  } catch (const spacetime::Error&) {
  }
  return 0;
}
