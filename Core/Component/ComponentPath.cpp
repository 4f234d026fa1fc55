#include "Core/Component/ComponentPath.h"

#include "Core/Common/Text.h"

namespace spacetime {

namespace {

void collectComponentPaths(const Component& c, const std::string& prefix, std::vector<std::string>& out) {
  for (const PropertyBase* p : c.properties()) {
    const auto* held = dynamic_cast<const ComponentPropertyBase*>(p);
    if (!held) continue;
    for (const Component* child : held->components()) {
      const std::string path = prefix + p->name() + (held->isList() ? "/" + child->name() : "");
      out.push_back(path);
      collectComponentPaths(*child, path + "/", out);
    }
  }
}

}  // namespace

std::vector<std::string> componentPaths(const Component& c, const std::string& prefix) {
  std::vector<std::string> out;
  collectComponentPaths(c, prefix, out);
  return out;
}

Component* componentAt(const Component& c, const std::string& path) {
  const size_t slash = path.find('/');
  const auto* held = dynamic_cast<const ComponentPropertyBase*>(c.findProperty(path.substr(0, slash)));
  if (!held) return nullptr;
  std::string rest = slash == std::string::npos ? "" : path.substr(slash + 1);
  Component* child = nullptr;
  if (held->isList()) {
    const size_t next = rest.find('/');
    const std::string name = rest.substr(0, next);
    for (Component* item : held->components())
      if (item->name() == name) child = item;
    rest = next == std::string::npos ? "" : rest.substr(next + 1);
  } else if (!held->components().empty()) {
    child = held->components()[0];
  }
  if (!child || rest.empty()) return child;
  return componentAt(*child, rest);
}

std::string componentPathHint(const Component& c, const std::string& path) {
  const std::vector<std::string> paths = componentPaths(c);
  std::string hint = didYouMean(path, paths);
  for (const std::string& candidate : paths)
    if (hint.empty() && candidate.size() > path.size() &&
        candidate.compare(candidate.size() - path.size() - 1, std::string::npos, "/" + path) == 0)
      hint = " (did you mean '" + candidate + "'?)";
  if (hint.empty()) hint = paths.empty() ? "; it holds none" : "; its components: " + joinNames(paths);
  return hint;
}

}  // namespace spacetime
