#include "Plugins/Solvers/IpoptOptions.h"

#include <IpIpoptApplication.hpp>
#include <IpRegOptions.hpp>
#include <tinyxml2.h>

#include <cmath>

#include "Core/Common/Text.h"
#include "Core/Component/Component.h"
#include "Core/Component/XmlIO.h"

namespace spacetime {

namespace {

/// Ipopt's registry of options: every option its algorithm, linear solvers and output know.
/// An IpoptApplication registers them all when constructed (no console journalist: nothing is
/// printed); one is kept for the process, since the list never changes.
const Ipopt::RegisteredOptions::RegOptionsList& registeredOptions() {
  static const Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication(false);
  return app->RegOptions()->RegisteredOptionsList();
}

std::vector<std::string> registeredNames() {
  std::vector<std::string> names;
  for (const auto& [name, option] : registeredOptions()) names.push_back(name);
  return names;
}

/// "a number > 0", "an integer in [0, 12]", ...
std::string expectedValue(const Ipopt::RegisteredOption& o) {
  if (o.Type() == Ipopt::OT_String) {
    std::vector<std::string> values;
    for (const auto& s : o.GetValidStrings())
      if (s.value_ != "*") values.push_back(s.value_);
    return values.empty() ? "a string" : "one of " + joinNames(values);
  }
  const bool integer = o.Type() == Ipopt::OT_Integer;
  std::string out = integer ? "an integer" : "a number";
  if (o.HasLower())
    out += std::string(!integer && o.LowerStrict() ? " > " : " >= ") +
           (integer ? std::to_string(o.LowerInteger()) : formatDouble(o.LowerNumber()));
  if (o.HasUpper())
    out += std::string(o.HasLower() ? " and" : "") + (!integer && o.UpperStrict() ? " < " : " <= ") +
           (integer ? std::to_string(o.UpperInteger()) : formatDouble(o.UpperNumber()));
  return out;
}

}  // namespace

IpoptOptionList::IpoptOptionList(Component* owner, std::string name, std::string doc)
    : PropertyBase(owner, std::move(name), std::move(doc), Required::No) {}

void IpoptOptionList::set(const std::string& name, const std::string& value) {
  for (Entry& e : entries_)
    if (e.name == name) {
      e.value = value;
      markSet();
      return;
    }
  entries_.push_back({name, value, {}});
  markSet();
}

void IpoptOptionList::read(const tinyxml2::XMLElement& element, XmlContext& context) {
  recordSource(element, context);
  if (const auto* a = element.FirstAttribute())
    throw context.error(element, "unexpected attribute '" + std::string(a->Name()) + "' on <" + name() +
                                     ">; it holds <option name=\"...\" value=\"...\"/> elements only");
  for (const auto* node = element.FirstChild(); node; node = node->NextSibling())
    if (const auto* text = node->ToText())
      if (!trim(text->Value()).empty())
        throw context.error(element, "unexpected text '" + trim(text->Value()) + "' inside <" + name() +
                                         ">; it holds <option name=\"...\" value=\"...\"/> elements only");
  std::vector<Entry> read;
  for (const auto* child = element.FirstChildElement(); child; child = child->NextSiblingElement()) {
    const std::string tag = child->Name();
    if (tag != "option")
      throw context.error(*child, "unexpected element <" + tag + "> in <" + name() +
                                      ">; expected <option name=\"...\" value=\"...\"/>" + didYouMean(tag, {"option"}));
    for (const auto* a = child->FirstAttribute(); a; a = a->Next()) {
      const std::string attribute = a->Name();
      if (attribute != "name" && attribute != "value")
        throw context.error(*child, "unknown attribute '" + attribute +
                                        "' on <option>; expected name and value" +
                                        didYouMean(attribute, {"name", "value"}));
    }
    if (child->FirstChildElement())
      throw context.error(*child->FirstChildElement(), "unexpected element <" +
                                                           std::string(child->FirstChildElement()->Name()) +
                                                           "> inside <option>; it has attributes only");
    if (child->GetText() && !trim(child->GetText()).empty())
      throw context.error(*child, "unexpected text '" + trim(child->GetText()) +
                                      "' inside <option>; write the value as value=\"...\"");
    const char* optionName = child->Attribute("name");
    const char* value = child->Attribute("value");
    if (!optionName || trim(optionName).empty())
      throw context.error(*child, "<option> without a name attribute; expected <option name=\"...\" value=\"...\"/>");
    if (!value) throw context.error(*child, "<option name=\"" + std::string(optionName) + "\"> without a value attribute");
    const std::string key = trim(optionName);
    for (const Entry& e : read)
      if (e.name == key)
        throw context.error(*child, "Ipopt option '" + key + "' given twice (first at line " +
                                        std::to_string(e.source.line) + ")");
    read.push_back({key, trim(value), SourceLocation{context.file(), child->GetLineNum(), context.path() + "/option"}});
  }
  entries_ = std::move(read);
  markSet();
}

void IpoptOptionList::write(tinyxml2::XMLElement& parent, tinyxml2::XMLDocument& document) const {
  auto* e = document.NewElement(name().c_str());
  for (const Entry& entry : entries_) {
    auto* option = document.NewElement("option");
    option->SetAttribute("name", entry.name.c_str());
    option->SetAttribute("value", entry.value.c_str());
    e->InsertEndChild(option);
  }
  parent.InsertEndChild(e);
}

InputError IpoptOptionList::errorAt(const Entry& entry, const std::string& message) const {
  if (entry.source.file.empty() && entry.source.line == 0) return error(message);
  return InputError(entry.source.file, entry.source.line, entry.source.elementPath, message);
}

void IpoptOptionList::validateAgainstIpopt(const std::vector<std::pair<std::string, std::string>>& reserved) const {
  const auto& registry = registeredOptions();
  for (const Entry& e : entries_) {
    if (e.name == "linear_solver" && e.value != "mumps")
      throw errorAt(e, "Ipopt option linear_solver: '" + e.value +
                           "' is not available in this Ipopt build (Debian's has MUMPS only); expected mumps");
    if (e.name == "linear_system_scaling" && e.value == "mc19")  // else Invalid_Option at the solve
      throw errorAt(e, "Ipopt option linear_system_scaling: 'mc19' needs HSL's MC19, which this Ipopt build does "
                       "not have; expected none or slack-based");
    for (const auto& [ipoptName, property] : reserved)
      if (e.name == ipoptName)
        throw errorAt(e, "Ipopt option '" + e.name + "' is set by IpoptSolver's <" + property +
                             "> property; give it there instead of in <" + name() + ">");
    const auto found = registry.find(e.name);
    if (found == registry.end())
      throw errorAt(e, "unknown Ipopt option '" + e.name + "'" + didYouMean(e.name, registeredNames()));
    const Ipopt::RegisteredOption& option = *found->second;
    bool valid = false;
    switch (option.Type()) {
      case Ipopt::OT_Number: {
        const auto v = parseDouble(e.value);
        valid = v && !std::isnan(*v) && option.IsValidNumberSetting(*v);
        break;
      }
      case Ipopt::OT_Integer: {
        const auto v = parseInt(e.value);
        valid = v && option.IsValidIntegerSetting(*v);
        break;
      }
      case Ipopt::OT_String: valid = !e.value.empty() && option.IsValidStringSetting(e.value); break;
      case Ipopt::OT_Unknown: valid = false; break;
    }
    if (!valid)
      throw errorAt(e, "Ipopt option " + e.name + ": '" + e.value + "' is not valid; expected " + expectedValue(option));
  }
}

void IpoptOptionList::applyTo(Ipopt::OptionsList& options) const {
  const auto& registry = registeredOptions();
  for (const Entry& e : entries_) {
    const auto found = registry.find(e.name);
    bool ok = false;
    if (found != registry.end()) {
      switch (found->second->Type()) {
        case Ipopt::OT_Number: ok = options.SetNumericValue(e.name, *parseDouble(e.value)); break;
        case Ipopt::OT_Integer: ok = options.SetIntegerValue(e.name, *parseInt(e.value)); break;
        case Ipopt::OT_String: ok = options.SetStringValue(e.name, e.value); break;
        case Ipopt::OT_Unknown: break;
      }
    }
    if (!ok) throw errorAt(e, "Ipopt rejected option " + e.name + " = '" + e.value + "'");
  }
}

}  // namespace spacetime
