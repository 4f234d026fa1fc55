#pragma once
/// @file The registry (factory): XML tag -> component type, for every kind, and the loading of
/// plugin libraries that add to it.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "Core/Component/Component.h"

namespace spacetime {

/// Maps each XML tag to a factory for its component type.
///
/// Built-in components (Plugins/) are registered exactly as an outside plugin's are: by the
/// library's exported entry point (see Plugin.h), loaded with loadLibrary().
class Registry {
 public:
  using Factory = std::function<std::unique_ptr<Component>()>;
  struct Entry {
    std::string typeName;  ///< XML tag
    std::string kind;      ///< "Objective", "Constraint", ...
    std::string doc;       ///< one line
    std::string library;   ///< the library that registered it
    Factory create;
    std::shared_ptr<const Component> prototype;  ///< a default instance, for docs and templates
  };

  /// The process's registry, the one the tool and the Python module fill. It starts empty: each
  /// entry point registers the core's components (registerCoreComponents, Core/Tool/CoreComponents.h)
  /// and loads the built-ins, so that this layer knows nothing of the tool above it.
  static Registry& global();

  /// Registers T (default-constructible) under T's typeName(). Throws Error if the tag is taken.
  template <class T>
  void add(std::string doc) {
    add([] { return std::unique_ptr<Component>(new T()); }, std::move(doc));
  }
  void add(Factory factory, std::string doc);

  /// The entry for a tag, or nullptr.
  const Entry* find(const std::string& typeName) const;
  /// A new default instance of the tag. Throws Error (with "did you mean") when unknown.
  std::unique_ptr<Component> create(const std::string& typeName) const;
  /// Tags, sorted; of one kind if `kind` is not empty.
  std::vector<std::string> typeNames(const std::string& kind = "") const;
  /// Kinds that have at least one registered type, sorted.
  std::vector<std::string> kinds() const;

  /// Loads a plugin library and lets it register its components. Loading the same file twice
  /// does nothing. Throws Error when the file cannot be loaded, has no entry point, or was
  /// built for another plugin ABI version.
  void loadLibrary(const std::string& path);
  /// Loads the built-in components (libspacetime_plugins next to the core library).
  void loadBuiltins();
  /// Libraries loaded so far.
  const std::vector<std::string>& libraries() const { return libraries_; }

 private:
  std::map<std::string, Entry> entries_;
  std::vector<std::string> libraries_;
  std::string loadingLibrary_ = "(in code)";
};

}  // namespace spacetime
