/// @file spacetime.load_study and variant_setup: what spacetime/study.py runs on Dask.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "Bindings.h"
#include "Core/Component/Registry.h"
#include "Core/Study/SpacetimeStudy.h"
#include "Core/Study/StudyVariantSetup.h"
#include "Core/Tool/SpacetimeTool.h"

namespace py = pybind11;

namespace spacetime::python {

namespace {

py::dict variantDict(const StudyVariant& v) {
  py::dict values;
  for (const StudyAssignment& a : v.assignments) values[py::str(a.sweep->path.get())] = a.text;
  py::dict d;
  d["index"] = v.index;
  d["name"] = v.name;
  d["values"] = values;
  d["start"] = v.start;
  d["previous"] = v.previous;
  return d;
}

const StudyVariant& variantAt(const std::vector<StudyVariant>& variants, int index) {
  if (index < 0 || index >= static_cast<int>(variants.size()))
    throw py::index_error("the study has " + std::to_string(variants.size()) + " variants, not one of index " +
                          std::to_string(index));
  return variants[static_cast<size_t>(index)];
}

}  // namespace

void bindStudy(py::module_& m) {
  py::class_<SpacetimeStudy, Component>(m, "SpacetimeStudy",
                                        "A study file: its setup, sweeps, multi-start; load_study() reads one.")
      .def_property_readonly(
          "variants",
          [](const SpacetimeStudy& s) {
            py::list out;
            for (const StudyVariant& v : s.variants()) out.append(variantDict(v));
            return out;
          },
          "Per variant: index, name (its folder), values ({sweep path: XML text}), start (-1: none), previous "
          "(continuation: the variant it starts from, -1: none).")
      .def_property_readonly("resolved_results_directory", &SpacetimeStudy::resolvedResultsDirectory)
      .def_property_readonly("resolved_setup_file", [](const SpacetimeStudy& s) { return s.setup_file.resolved(); })
      .def(
          "variant_setup",
          [](const SpacetimeStudy& s, int index, const std::string& folder, const std::string& startFrom) {
            return variantSetup(s, variantAt(s.variants(), index), Registry::global(), folder, startFrom);
          },
          py::arg("index"), py::arg("folder"), py::arg("start_from") = "",
          "The setup of variant `index`, its results directory `folder` (its model copy and multi-start guess "
          "written there); start_from: a solution.sto to start from instead of the setup's guess.");
  m.def(
      "load_study", [](const std::string& path) { return readStudy(path, Registry::global()); }, py::arg("path"),
      "Reads a study file strictly and checks every sweep's path and values against its setup.");
}

}  // namespace spacetime::python
