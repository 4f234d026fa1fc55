/// A test-only "plugin" built for another plugin ABI: it exports the entry point by hand (not
/// with SPACETIME_PLUGIN), registers nothing and answers ABI version 999, so the host must
/// refuse it with an error naming both versions.
namespace spacetime {
class Registry;
}

extern "C" __attribute__((visibility("default"))) int spacetime_plugin_register(spacetime::Registry*,
                                                                                 int /*hostAbiVersion*/) {
  return 999;
}
