#include "Core/Component/Registry.h"

#include <dlfcn.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "Core/Common/Text.h"
#include "Core/Component/Plugin.h"

namespace spacetime {

Registry& Registry::global() {
  static Registry registry;
  return registry;
}

void Registry::add(Factory factory, std::string doc) {
  std::shared_ptr<const Component> prototype(factory().release());
  const std::string tag = prototype->typeName();
  if (entries_.count(tag))
    throw Error("component type '" + tag + "' registered twice (by " + entries_.at(tag).library +
                " and " + loadingLibrary_ + ")");
  entries_[tag] = Entry{tag, prototype->kind(), std::move(doc), loadingLibrary_, std::move(factory),
                        prototype};
}

const Registry::Entry* Registry::find(const std::string& typeName) const {
  const auto it = entries_.find(typeName);
  return it == entries_.end() ? nullptr : &it->second;
}

std::unique_ptr<Component> Registry::create(const std::string& typeName) const {
  const Entry* entry = find(typeName);
  if (!entry) {
    std::string hint = didYouMean(typeName, typeNames());
    if (hint.empty()) hint = "; registered types: " + joinNames(typeNames());
    throw Error("unknown component type '" + typeName + "'" + hint);
  }
  return entry->create();
}

std::vector<std::string> Registry::typeNames(const std::string& kind) const {
  std::vector<std::string> names;
  for (const auto& [tag, entry] : entries_)
    if (kind.empty() || entry.kind == kind) names.push_back(tag);
  return names;
}

std::vector<std::string> Registry::kinds() const {
  std::set<std::string> kinds;
  for (const auto& [tag, entry] : entries_) kinds.insert(entry.kind);
  return {kinds.begin(), kinds.end()};
}

void Registry::loadLibrary(const std::string& path) {
  std::error_code ec;
  const std::string canonical = std::filesystem::weakly_canonical(path, ec).string();
  if (std::find(libraries_.begin(), libraries_.end(), canonical) != libraries_.end()) return;
  if (!std::filesystem::exists(canonical))
    throw Error("plugin library '" + path + "' does not exist");
  // RTLD_GLOBAL: components' typeinfo must be shared with the core for dynamic_cast.
  void* handle = dlopen(canonical.c_str(), RTLD_NOW | RTLD_GLOBAL);
  if (!handle) throw Error("cannot load plugin library '" + path + "': " + dlerror());
  auto entry = reinterpret_cast<SpacetimePluginRegisterFunction>(
      dlsym(handle, SPACETIME_PLUGIN_ENTRY_POINT));
  if (!entry)
    throw Error("'" + path + "' is not a spacetime plugin: it exports no " +
                SPACETIME_PLUGIN_ENTRY_POINT + " function (use SPACETIME_PLUGIN in one .cpp)");
  // Libraries are never unloaded: their factories and prototypes stay in the registry.
  // A plugin that fails half way must leave the registry as it was, so a retry sees no
  // "registered twice" from its own first attempt.
  const auto entriesBefore = entries_;
  const std::string previous = loadingLibrary_;
  loadingLibrary_ = canonical;
  int pluginAbi = 0;
  try {
    pluginAbi = entry(this, SPACETIME_PLUGIN_ABI_VERSION);
  } catch (...) {
    loadingLibrary_ = previous;
    entries_ = entriesBefore;
    throw;
  }
  loadingLibrary_ = previous;
  if (pluginAbi != SPACETIME_PLUGIN_ABI_VERSION) {
    entries_ = entriesBefore;
    throw Error("plugin '" + path + "' was built for plugin ABI version " +
                std::to_string(pluginAbi) + ", but this spacetime has ABI version " +
                std::to_string(SPACETIME_PLUGIN_ABI_VERSION) + ": rebuild the plugin");
  }
  libraries_.push_back(canonical);
}

void Registry::loadBuiltins() {
  // The built-in plugin library sits next to the core library, in the build and install trees.
  Dl_info info;
  if (!dladdr(reinterpret_cast<void*>(&Registry::global), &info) || !info.dli_fname)
    throw Error("cannot locate the spacetime core library to find its built-in plugins");
  const auto folder = std::filesystem::path(info.dli_fname).parent_path();
  loadLibrary((folder / SPACETIME_PLUGIN_LIBRARY_NAME).string());
}

}  // namespace spacetime
