#pragma once
/// @file Which one-sided limit an instant means where the motion may jump.

namespace spacetime {

/// Which side of an instant is meant where the motion's accelerations and the forces may jump: at
/// a phase boundary (a touchdown, a takeoff), which the mesh makes a knot. Before is the limit
/// from earlier times (the end of the phase before), After the limit from later times (the start
/// of the phase after). Either: where the two agree, which is everywhere else; a query with
/// Either at a boundary gets After. Positions and speeds never jump.
enum class Side { Either, Before, After };

}  // namespace spacetime
