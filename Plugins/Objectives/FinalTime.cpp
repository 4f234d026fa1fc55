#include "Plugins/Objectives/FinalTime.h"

namespace spacetime {

double FinalTime::endpoint(double /*initialTime*/, double finalTime) const { return finalTime; }

double FinalTime::endpointDerivative(double /*initialTime*/, double /*finalTime*/) const { return 1; }

}  // namespace spacetime
