// Orbit solvers of the compiled model systems of dimension 6 (compiled_orbit_instances.h).
#include "numerics/compiled_orbit_instances.h"

BRISTLEBOT_COMPILED_ORBIT(6)
