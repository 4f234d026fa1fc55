#pragma once
/// @file IpoptSolver's generic option list: any of Ipopt's registered options, by name, checked
/// against Ipopt's own registry (Ipopt::RegisteredOptions) before the solve.
#include <string>
#include <vector>

#include "Core/Component/Property.h"

namespace Ipopt {
class OptionsList;
}

namespace spacetime {

/// `<options>` of an IpoptSolver, written as
///
///     <options>
///         <option name="mu_strategy" value="adaptive"/>
///         <option name="max_cpu_time" value="30"/>
///     </options>
///
/// Reading is strict like every property: each child must be an `<option>` with exactly the
/// attributes `name` and `value` (and nothing inside), no name twice, no text; anything else is
/// an InputError at that child's line. What the names and values mean is checked by
/// validateAgainstIpopt() (IpoptSolver::validate, i.e. right after reading and before solving):
/// that needs Ipopt's registry, which a property cannot know about.
class IpoptOptionList : public PropertyBase {
 public:
  struct Entry {
    std::string name;
    std::string value;
    SourceLocation source;  ///< the <option> element (empty file when set in code)
  };

  IpoptOptionList(Component* owner, std::string name, std::string doc);

  const std::vector<Entry>& entries() const { return entries_; }
  /// Adds (or replaces) an option in code; validateAgainstIpopt() checks it like a read one.
  void set(const std::string& name, const std::string& value);
  void clear() { entries_.clear(); }

  std::string typeDescription() const override { return "list of <option name=\"...\" value=\"...\"/>"; }
  void read(const tinyxml2::XMLElement& element, XmlContext& context) override;
  void write(tinyxml2::XMLElement& parent, tinyxml2::XMLDocument& document) const override;

  /// Checks every entry against Ipopt's registered options: the name must be one (else "unknown
  /// Ipopt option" with a "did you mean"), the value must parse as the option's type (number,
  /// integer or one of its listed strings) within its registered bounds, and `linear_solver` must
  /// be mumps (Debian's Ipopt has no other; ma97 aborts the process, stack.md pitfall 6).
  /// `reserved` lists Ipopt options the solver sets from typed properties, as pairs (Ipopt name,
  /// property name): naming one here is an error pointing to the property, so that one setting
  /// never has two places. Throws InputError located at the offending <option>.
  void validateAgainstIpopt(const std::vector<std::pair<std::string, std::string>>& reserved) const;
  /// Sets every entry on Ipopt's options by its registered type. Call after validateAgainstIpopt().
  /// Throws Error when Ipopt refuses one anyway.
  void applyTo(Ipopt::OptionsList& options) const;

 private:
  InputError errorAt(const Entry& entry, const std::string& message) const;
  std::vector<Entry> entries_;
};

}  // namespace spacetime
