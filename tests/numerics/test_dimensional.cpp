// The dimensional model (SI) against the normalized forced model through the
// paper's non-dimensionalization: parameter map identities, pointwise RHS
// equivalence, and equal periodic orbits / mean body speed after mapping.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include "support/checks.h"

#include <cmath>

#include "app/bristlebot/ode_systems.h"  // the hand-written systems; numerics/periodic_orbit.h

using namespace bristlebot;
using namespace bristlebot::testing;

namespace {
double rel(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }

PhysicalParams sample_robot() {
    PhysicalParams p;  // a 5 g robot with 1 cm legs, driven at ~1.2 x the inversion frequency
    p.M = 5e-3;
    p.L = 1e-2;
    p.alpha = 0.3;
    p.k = 1.5e-3;
    p.mu = 3.5;
    p.Omega = 70.0;
    p.m_e_e = 2e-6;
    return p;
}
}  // namespace

TEST_CASE("dimensional") {
    const PhysicalParams pp = sample_robot();
    const NormalizedParams np = normalize(pp);
    std::printf("  normalized: %s, r0=%.6g\n", describe(np).c_str(), forcing_r0(pp));

    // Parameter map.
    {
        const double s = std::sin(pp.alpha), ch = std::cos(pp.alpha);
        check(rel(np.eps, pp.M * pp.g * pp.L * s / pp.k) < 1e-15 && rel(np.lambda, pp.mu * pp.g / pp.Omega) < 1e-15,
              "eps = M g L sin(a)/k and lambda = mu g/Omega", describe(np));
        near(np.xi / np.lambda, np.omega * np.omega, 1e-13 * np.omega * np.omega, "identity xi/lambda = omega^2");
        PhysicalParams inv = pp;
        inv.Omega = std::sqrt(pp.k / pp.M) / (pp.L * ch);  // eq. (invform)
        near(normalize(inv).omega, 1.0, 1e-14, "Omega_inv = sqrt(k/M)/(L cos a) maps to omega = 1");
        near(forcing_r0(pp) * np.omega * np.omega * pp.M * pp.g, pp.m_e_e * pp.Omega * pp.Omega, 1e-18,
             "omega^2 r0 M g = m_e e Omega^2 (force amplitude)");
        const std::array<double, 3> x{0.11, -3.2, 0.004};
        const auto back = to_physical_state(pp, to_normalized_state(pp, x));
        less(std::max({rel(back[0], x[0]), rel(back[1], x[1]), rel(back[2], x[2])}), 1e-15, "state map round trip");
    }

    // Pointwise: d/dt of the physical state = Omega * scale * d/dtau of the normalized one.
    {
        const DimensionalSystem dim(pp);
        const ForcedSystem fs(np, forcing_r0(pp));
        const DimensionalSystem::State x{0.09, 1.7, -0.003};
        const double t = 0.0123;
        DimensionalSystem::State dx;
        ForcedSystem::State dq;
        dim(x, dx, t);
        fs(to_normalized_state(pp, x), dq, pp.Omega * t);
        const double vs = np.eps * pp.L * std::cos(pp.alpha) * pp.Omega;
        const double e =
            std::max({rel(dx[0], np.eps * pp.Omega * dq[0]), rel(dx[1], np.eps * pp.Omega * pp.Omega * dq[1]),
                      rel(dx[2], vs * pp.Omega * dq[2])});
        less(e, 1e-12, "dimensional RHS = mapped forced RHS (pointwise)");
        near(dim.normal_force(x, t), fs.normal_force(to_normalized_state(pp, x), pp.Omega * t), 1e-13,
             "N/(M g) = n (pointwise)");
    }

    // Periodic orbits of both models and the mean body speed.
    {
        const DimensionalSystem dim(pp);
        const ForcedSystem fs(np, forcing_r0(pp));
        const auto od = find_periodic_orbit(dim, dim.rest_state());
        const auto on = find_periodic_orbit(fs, forced_rest_state(np));
        less(od.residual, 1e-12, "dimensional: shooting residual < 1e-12");
        less(on.residual, 1e-12, "forced (mapped): shooting residual < 1e-12");
        less(od.spectral_radius(), 1.0, "dimensional: periodic orbit is stable");
        // Floquet multipliers are invariant under the (linear, diagonal) change of variables.
        double fm = 0;
        for (int i = 0; i < 3; ++i) {
            double best = 1e300;
            for (int j = 0; j < 3; ++j)
                best = std::min(best, std::abs(od.floquet_multipliers(i) - on.floquet_multipliers(j)));
            fm = std::max(fm, best);
        }
        less(fm, 1e-9, "same Floquet multipliers in both models");

        const double v_dim = od.mean[2], v_norm = physical_velocity(pp, on.mean[2]);
        std::printf("  mean body speed: dimensional %.15e m/s, normalized->SI %.15e m/s (mean w = %.6e)\n", v_dim,
                    v_norm, on.mean[2]);
        check(rel(v_dim, v_norm) < 1e-8, "mean body speed agrees to 1e-8 relative",
              fmt("v_dim", v_dim) + ", " + fmt("v_norm", v_norm) + ", " + fmt("rel", rel(v_dim, v_norm)));
        check(std::abs(v_dim) > 1e-7, "mean speed is non-trivial", fmt("v", v_dim));
        double worst = 0;
        const double scale[3] = {np.eps, np.eps * pp.Omega, np.eps * pp.L * std::cos(pp.alpha) * pp.Omega};
        for (std::size_t k = 0; k < od.samples.size(); ++k) {
            const auto m = to_physical_state(pp, on.samples[k]);
            for (int i = 0; i < 3; ++i) worst = std::max(worst, std::abs(m[i] - od.samples[k][i]) / scale[i]);
        }
        less(worst, 1e-10, "orbit samples agree after mapping (in units of eps, eps Omega, eps L cos(a) Omega)");
        double nmin = 1e300;
        for (const auto& s : od.samples) nmin = std::min(nmin, dim.normal_force(s, 0.0));
        check(nmin > 0.0, "feet stay on the ground along the orbit (min N/(Mg) > 0)", fmt("min_n", nmin));
    }
}
