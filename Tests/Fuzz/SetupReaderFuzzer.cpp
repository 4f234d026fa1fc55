/// libFuzzer harness: a setup file read as the tool reads it (readSetup, into a registry with the
/// core's components and the built-in plugins). An InputError or Error is the expected answer to
/// bad input; a crash, a sanitizer report, any other exception or a hang is a bug.
#include <cstddef>
#include <cstdint>

#include "Core/Common/Error.h"
#include "Core/Component/Registry.h"
#include "Core/Tool/CoreComponents.h"
#include "Core/Tool/SpacetimeTool.h"
#include "Tests/Fuzz/FuzzInput.h"

namespace {
spacetime::Registry& registry() {
  static spacetime::Registry* r = [] {
    auto* made = new spacetime::Registry;  // never freed: the plugins' components live until exit
    spacetime::registerCoreComponents(*made);
    made->loadBuiltins();
    return made;
  }();
  return *r;
}
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  spacetime::fuzz::silenceLogging();
  registry();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = spacetime::fuzz::writeInput(data, size, "setup.xml");
  try {
    spacetime::readSetup(path, registry());
  } catch (const spacetime::Error&) {
  }
  return 0;
}
