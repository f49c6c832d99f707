#include "app/bristlebot/ode_systems.h"

#include <cmath>
#include <sstream>

#include "numerics/numeric_failure.h"
#include "numerics/periodic_orbit_solver.h"

namespace bristlebot {

NGivenSystem::NGivenSystem(const NormalizedParams& p, NormalForce n, double period, std::size_t check_samples)
    : p_(p), n_(std::move(n)), period_(period), tan_alpha_(std::tan(p.alpha)) {
    // Checked up front: integrating through n <= 0 would either divide by zero
    // or silently produce a meaningless "solution" with the feet off the ground.
    for (std::size_t i = 0; i < check_samples; ++i) {
        const double tau = period_ * static_cast<double>(i) / static_cast<double>(check_samples);
        const double v = n_(tau);
        if (!(v > 0.0) || !std::isfinite(v)) {
            std::ostringstream os;
            os.precision(10);
            os << "normal force n(tau) = " << v << " <= 0 (or non-finite) at tau = " << tau
               << ": the feet leave the ground; the n-given model is invalid (" << bristlebot::describe(p_) << ")";
            throw NumericFailure(os.str());
        }
    }
}

std::string NGivenSystem::describe() const { return "n-given system (" + bristlebot::describe(p_) + ")"; }

ForcedSystem::ForcedSystem(const NormalizedParams& p, double r0) : p_(p), r0_(r0), tan_alpha_(std::tan(p.alpha)) {
    const double tw = tan_alpha_ * p.omega;
    t2_w2_ = tw * tw;
    eps_t_w2_ = p.eps * tan_alpha_ * p.omega * p.omega;
    f_amp_ = p.omega * p.omega * r0;
}

std::string ForcedSystem::describe() const {
    std::ostringstream os;
    os.precision(10);
    os << "forced system (" << bristlebot::describe(p_) << ", r0=" << r0_ << ")";
    return os.str();
}

std::string DimensionalSystem::describe() const { return "dimensional system (" + bristlebot::describe(p_) + ")"; }

DimensionalSystem::State DimensionalSystem::rest_state() const {
    // Contraction for the physically relevant eps = M g L sin(a)/k < 1.
    double phi = 0.0;
    for (int i = 0; i < 200; ++i) {
        const double next = p_.M * p_.g * p_.L * std::sin(p_.alpha + phi) / p_.k;
        if (std::abs(next - phi) < 1e-16) {
            phi = next;
            break;
        }
        phi = next;
    }
    return {phi, 0.0, 0.0};
}

std::array<double, 3> forced_rest_state(const NormalizedParams& p) {
    const double t = std::tan(p.alpha);
    double theta = 1.0;
    for (int i = 0; i < 200; ++i) {
        const double next = leg_factors(theta, p.eps, t).S;
        if (std::abs(next - theta) < 1e-16) {
            theta = next;
            break;
        }
        theta = next;
    }
    return {theta, 0.0, 0.0};
}

template PeriodicOrbit<2> find_periodic_orbit(const NGivenSystem&, const NGivenSystem::State&, const ShootingOptions&);
template PeriodicOrbit<3> find_periodic_orbit(const ForcedSystem&, const ForcedSystem::State&, const ShootingOptions&);
template PeriodicOrbit<3> find_periodic_orbit(const DimensionalSystem&, const DimensionalSystem::State&,
                                              const ShootingOptions&);

}  // namespace bristlebot
