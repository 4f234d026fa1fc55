/// @file The extension module `spacetime._spacetime`; the package `spacetime` (spacetime/__init__.py)
/// re-exports it and adds what is easier written in Python.
#include <pybind11/pybind11.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "Bindings.h"
#include "Core/Component/Registry.h"
#include "Core/Tool/CoreComponents.h"
#include "Core/Version.h"

PYBIND11_MODULE(_spacetime, m) {
  m.doc() = "spacetime: predictive simulation of motion by spacetime trajectory optimization (C++ core).";
  m.attr("__version__") = SPACETIME_VERSION_STRING;
  // Log to stderr as spacetime-tool does (solver progress, model notes).
  if (!spdlog::get("spacetime")) {
    spdlog::set_default_logger(spdlog::stderr_color_mt("spacetime"));
    spdlog::set_pattern("[%l] %v");
  }
  // The core's components and the built-in ones, from libspacetime_plugins next to libspacetime
  // (as the tool does).
  spacetime::registerCoreComponents(spacetime::Registry::global());
  spacetime::Registry::global().loadBuiltins();
  spacetime::python::bindModel(m);
  spacetime::python::bindComponents(m);
  spacetime::python::bindStudy(m);
}
