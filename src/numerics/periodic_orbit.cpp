#include "numerics/periodic_orbit.h"

namespace bristlebot {

double periodic_mean(const std::vector<double>& v) {
    double s = 0.0;
    for (double x : v) s += x;
    return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

// The compiled model systems' instantiations, dimensions 1 .. kMaxCompiledDim, are in
// compiled_orbit_dim1.cpp .. compiled_orbit_dim6.cpp (compiled_orbit_instances.h).

}  // namespace bristlebot
