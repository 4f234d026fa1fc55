#include "Core/Study/StudyVariantSetup.h"

#include <tinyxml2.h>

#include <unistd.h>

#include <deque>
#include <filesystem>

#include "Core/Common/AtomicFile.h"
#include "Core/Common/Text.h"
#include "Core/Component/ComponentPath.h"
#include "Core/Component/PropertyText.h"
#include "Core/Component/Registry.h"
#include "Core/Component/XmlIO.h"
#include "Core/Model/Model.h"
#include "Core/Trajectory/StoFile.h"

namespace spacetime {

namespace {

const std::string kModelPrefix = "model:";

bool isModelPath(const std::string& path) { return path.rfind(kModelPrefix, 0) == 0; }

/// Puts one value into a setup property; throws InputError at the sweep.
void assignSetupProperty(SpacetimeTool& tool, const StudyAssignment& a, const std::string& folder) {
  const std::string& path = a.sweep->path.get();
  const size_t slash = path.rfind('/');
  const std::string componentPath = slash == std::string::npos ? "" : path.substr(0, slash);
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  Component* owner = componentPath.empty() ? &tool : componentAt(tool, componentPath);
  if (!owner)
    throw a.sweep->path.error("the setup has no component '" + componentPath + "'" + componentPathHint(tool, componentPath));
  PropertyBase* property = owner->findProperty(name);
  if (!property) {
    std::vector<std::string> names;
    for (const PropertyBase* p : owner->properties()) names.push_back(p->name());
    std::string hint = didYouMean(name, names);
    throw a.sweep->path.error("<" + owner->typeName() + " name=\"" + owner->name() + "\"> has no property '" + name +
                              "'" + (hint.empty() ? "; its properties: " + joinNames(names) : hint));
  }
  const bool holdsComponents = !propertyValueText(*property);
  const std::string problem = setPropertyFromText(*property, a.text, folder);
  if (!problem.empty())
    throw a.sweep->valuesProperty().error("the value '" + a.text + "' for " + path + ": expected " + problem +
                                          (holdsComponents ? ": a sweep varies one of their properties, by its path" : ""));
  try {
    owner->validate();
    tool.validate();
  } catch (const InputError& e) {
    throw a.sweep->valuesProperty().error("with the value '" + a.text + "' for " + path + ": " + e.message());
  }
}

/// The element of an .osim model at an OpenSim path (bodyset/head/mass): each name a component
/// found breadth first below the previous one (through OpenSim's <objects> lists), the last the
/// property's element. Throws InputError at the sweep, with the names there are.
tinyxml2::XMLElement& modelElement(tinyxml2::XMLDocument& document, const StudyAssignment& a,
                                   const std::string& modelFile) {
  tinyxml2::XMLElement* element = document.RootElement();
  if (element && std::string(element->Name()) == "OpenSimDocument") element = element->FirstChildElement("Model");
  if (!element) throw a.sweep->path.error("the model file " + modelFile + " has no <Model> (model: paths need an .osim model)");
  std::vector<std::string> names;
  std::string rest = a.sweep->path.get().substr(kModelPrefix.size());
  for (size_t slash; (slash = rest.find('/')) != std::string::npos; rest = rest.substr(slash + 1))
    names.push_back(rest.substr(0, slash));
  names.push_back(rest);
  for (size_t k = 0; k + 1 < names.size(); ++k) {
    std::deque<tinyxml2::XMLElement*> queue{element};
    std::vector<std::string> seen;
    tinyxml2::XMLElement* found = nullptr;
    while (!queue.empty() && !found) {
      tinyxml2::XMLElement* e = queue.front();
      queue.pop_front();
      for (auto* child = e->FirstChildElement(); child && !found; child = child->NextSiblingElement()) {
        const char* name = child->Attribute("name");
        if (name && names[k] == name) found = child;
        else if (name) seen.push_back(name);
        else queue.push_back(child);  // a container such as <objects>
      }
    }
    if (!found)
      throw a.sweep->path.error("the model " + modelFile + " has no component '" + names[k] + "' there" +
                                (didYouMean(names[k], seen).empty() ? "; there are: " + joinNames(seen)
                                                                    : didYouMean(names[k], seen)));
    element = found;
  }
  tinyxml2::XMLElement* property = element->FirstChildElement(names.back().c_str());
  if (!property) {
    std::vector<std::string> tags;
    for (auto* child = element->FirstChildElement(); child; child = child->NextSiblingElement()) tags.push_back(child->Name());
    throw a.sweep->path.error("<" + std::string(element->Name()) + "> of the model has no <" + names.back() + ">" +
                              didYouMean(names.back(), tags));
  }
  return *property;
}

/// Puts one value into the model document; a number (or list of numbers) stays one of as many.
void assignModelProperty(tinyxml2::XMLDocument& document, const StudyAssignment& a, const std::string& modelFile) {
  tinyxml2::XMLElement& element = modelElement(document, a, modelFile);
  const std::vector<std::string> old = splitWhitespace(element.GetText() ? element.GetText() : "");
  bool numeric = !old.empty();
  for (const std::string& word : old) numeric = numeric && parseDouble(word).has_value();
  const std::vector<std::string> given = splitWhitespace(a.text);
  if (numeric) {
    bool ok = given.size() == old.size();
    for (const std::string& word : given) ok = ok && parseDouble(word).has_value();
    if (!ok)
      throw a.sweep->valuesProperty().error("the value '" + a.text + "' for " + a.sweep->path.get() + ": expected " +
                                            (old.size() == 1 ? "a number" : std::to_string(old.size()) + " numbers") +
                                            ", as the model has ('" + joinNames(old, " ") + "')");
  }
  element.SetText(a.text.c_str());
}

/// The variant's model assignments applied to a copy of the model document; false when it has none.
bool editedModel(const SpacetimeTool& tool, const StudyVariant& variant, tinyxml2::XMLDocument& document) {
  bool any = false;
  const std::string modelFile = tool.model_file.resolved();
  for (const StudyAssignment& a : variant.assignments) {
    if (!isModelPath(a.sweep->path.get())) continue;
    if (!any) loadRootElement(document, modelFile, "model file");
    any = true;
    assignModelProperty(document, a, modelFile);
  }
  return any;
}

/// The setup with the variant's setup assignments put in (not its model's).
std::unique_ptr<SpacetimeTool> assignedSetup(const SpacetimeStudy& study, const StudyVariant& variant, Registry& registry) {
  std::unique_ptr<SpacetimeTool> tool = readSetup(study.setup_file.resolved(), registry);
  for (const StudyAssignment& a : variant.assignments)
    if (!isModelPath(a.sweep->path.get())) assignSetupProperty(*tool, a, study.folder());
  return tool;
}

/// The edited model built as the variant's task will build it (a value the model refuses, such
/// as a negative mass, is then an error at the sweep's values, before any task starts).
void checkEditedModel(const tinyxml2::XMLDocument& document, const Sweep& sweep, const std::string& text) {
  // Model::load reads files: a temporary one, like the variant's own copy in its folder.
  struct TemporaryFile {
    std::filesystem::path path;
    ~TemporaryFile() {
      std::error_code ignored;
      std::filesystem::remove(path, ignored);
    }
  } file{std::filesystem::temp_directory_path() / ("spacetime-study-check-" + std::to_string(::getpid()) + ".osim")};
  writeFileAtomically(file.path.string(), printDocument(document));
  try {
    Model::load(file.path.string());
  } catch (const InputError& e) {
    throw sweep.valuesProperty().error("with the value '" + text + "' for " + sweep.path.get() +
                                       ", the model is refused: " + e.message());
  }
}

}  // namespace

void checkStudyAssignments(const SpacetimeStudy& study, Registry& registry) {
  // One value at a time, so that an error names the value that causes it.
  for (const auto& sweep : study.sweeps.items())
    for (const std::string& text : sweep->valueTexts()) {
      StudyVariant variant;
      variant.assignments.push_back({sweep.get(), text});
      std::unique_ptr<SpacetimeTool> tool = assignedSetup(study, variant, registry);
      tinyxml2::XMLDocument document;
      if (editedModel(*tool, variant, document)) {
        checkEditedModel(document, *sweep, text);
        continue;
      }
      // Some values are refused only where the problem is built, against the model (a coordinate
      // that a bound names and the model has not): build it, as the variant's task would.
      try {
        tool->initialGuessMotion();
      } catch (const InputError& e) {
        throw sweep->valuesProperty().error("with the value '" + text + "' for " + sweep->path.get() +
                                            ", the problem cannot be built: " + e.what());
      }
    }
}

std::unique_ptr<SpacetimeTool> variantSetup(const SpacetimeStudy& study, const StudyVariant& variant,
                                            Registry& registry, const std::string& folder,
                                            const std::string& startFrom) {
  std::unique_ptr<SpacetimeTool> tool = assignedSetup(study, variant, registry);
  std::filesystem::create_directories(folder);
  tinyxml2::XMLDocument document;
  if (editedModel(*tool, variant, document)) {
    const std::string modelCopy = (std::filesystem::path(folder) / "model.osim").string();
    writeFileAtomically(modelCopy, printDocument(document));
    tool->model_file.set(modelCopy);
  }
  tool->results_directory.set(folder);
  if (variant.start >= 0 && study.multi_start.has()) {
    const std::unique_ptr<Model> model = Model::load(tool->model_file.resolved());
    const std::string guessFile = (std::filesystem::path(folder) / "initial_guess.sto").string();
    writeSto(study.multi_start->guessForStart(tool->initialGuessMotion(), *model, variant.start), guessFile);
    tool->initial_guess.set(guessFile);
  } else if (!startFrom.empty()) {
    tool->initial_guess.set(startFrom);
    tool->setInitialGuessNearSolution(true);
  }
  return tool;
}

}  // namespace spacetime
