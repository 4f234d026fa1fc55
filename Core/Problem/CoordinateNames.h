#pragma once
/// @file Resolving coordinate names, and checking coordinate values, given in a setup against the model.
#include <string>
#include <vector>

#include "Core/Component/Property.h"

namespace spacetime {

class Model;
class Trajectory;

/// Indices of the named coordinates (by name or path). Throws the property's InputError, with a
/// "did you mean", for a name the model does not have, or for a name given twice.
std::vector<int> resolveCoordinates(const Model& model, const Property<std::vector<std::string>>& names);
/// All actuated coordinates when `names` is empty, else resolveCoordinates().
std::vector<int> resolveCoordinatesOrActuated(const Model& model, const Property<std::vector<std::string>>& names);
/// Throws `values`' InputError (at its element) when values[k] lies outside the model's range of
/// coordinate indices[k] (its .osim <range> or URDF limits; `what` says what the value is, e.g.
/// "value"). For an angle whose value read as degrees lies inside the range, the message asks
/// "did you mean radians?" and gives the value in radians.
void checkWithinRanges(const Model& model, const std::vector<int>& indices, const Property<std::vector<double>>& values,
                       const std::string& what);

/// Throws InputError at the file's row (`path`, Trajectory::rowLines) for the first value of a
/// clamped coordinate's column ("<coordinate path>/value") outside the model's range by more than
/// 1e-6 of max(1, |value|) (a solution.sto keeps its ranges to the solver's tolerance): a motion
/// the solve would have to leave at once, most often degrees where radians were meant (the
/// message says so when the value in radians lies within the range).
void checkTrajectoryWithinRanges(const Model& model, const Trajectory& trajectory, const std::string& path);

}  // namespace spacetime
