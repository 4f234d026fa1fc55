#pragma once
/// @file The time tolerance the contact constraints (ContactPhase, NonPenetration) compare their
/// intervals' ends with.

namespace spacetime {

/// Points on an interval's ends belong to it. Far below the nanosecond per second of motion by
/// which a solution file writes the limit from before a phase boundary (SolutionOutput.cpp), so
/// that sample falls inside the phase, as the parameterization's accelerations there do.
inline constexpr double kPhaseTimeTolerance = 1e-12;

}  // namespace spacetime
