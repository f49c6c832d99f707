#include "numerics/resonant_orbit.h"

#include <cmath>

namespace bristlebot {

double fourier_coefficient(const std::vector<double>& x, int k, bool sine) {
    if (x.empty()) return 0.0;
    double s = 0.0;
    const double m = double(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
        const double kt = double(k) * kTwoPi * double(i) / m;
        s += x[i] * (sine ? std::sin(kt) : std::cos(kt));
    }
    return (k == 0 ? 1.0 : 2.0) * s / m;
}

// The compiled model systems' instantiations are in compiled_orbit_dim<N>.cpp
// (compiled_orbit_instances.h), with the periodic orbits that share their integrator.

}  // namespace bristlebot
