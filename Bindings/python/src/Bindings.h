#pragma once
/// @file The parts of the `spacetime._spacetime` extension module, bound in Module.cpp's order.
#include <pybind11/pybind11.h>

namespace spacetime::python {

/// spacetime.Model, Coordinate, Marker, Trajectory, read_sto, write_sto (BindModel.cpp).
void bindModel(pybind11::module_& m);
/// spacetime.Component, Objective, Constraint, SpacetimeTool, Result, Point, ProblemInfo, the
/// registry functions and the exceptions (BindComponents.cpp).
void bindComponents(pybind11::module_& m);
/// spacetime.SpacetimeStudy and load_study (BindStudy.cpp), after bindComponents.
void bindStudy(pybind11::module_& m);

}  // namespace spacetime::python
