#pragma once
/// @file Components found by their path in a tree: property names and, in lists, component
/// names ("objectives/effort", "solver", "constraints/landing"). The Python bindings' component()
/// and a study's sweeps name components this way.
#include <string>
#include <vector>

#include "Core/Component/Component.h"

namespace spacetime {

/// The path of every component below `c` (depth first, in property order), each prefixed by `prefix`.
std::vector<std::string> componentPaths(const Component& c, const std::string& prefix = "");

/// The component at `path` below `c`, or nullptr when there is none.
Component* componentAt(const Component& c, const std::string& path);

/// What to say after "'<c>' has no component '<path>'": a near-miss ("did you mean"), a path that
/// ends in `path` (the bare name "effort" for "objectives/effort"), or the paths there are.
std::string componentPathHint(const Component& c, const std::string& path);

}  // namespace spacetime
