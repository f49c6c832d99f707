#include "numerics/compiled_system.h"

#include <cmath>
#include <utility>

namespace bristlebot {

double TrigSeries::value(double tau, int derivative) const {
    // d^m/dtau^m of cos(k tau) is k^m cos(k tau + m pi/2): rotate (a, b) a
    // quarter turn per derivative.
    double v = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k) {
        double ca = a[k], sb = k < b.size() ? b[k] : 0.0;
        if (ca == 0.0 && sb == 0.0) continue;
        if (k == 0) {
            if (derivative == 0) v += ca;
            continue;
        }
        const double kk = double(k);
        double scale = 1.0;
        for (int m = 0; m < derivative; ++m) {
            // (a cos + b sin)' = k (b cos - a sin)
            const double na = sb, nb = -ca;
            ca = na;
            sb = nb;
            scale *= kk;
        }
        v += scale * (ca * std::cos(kk * tau) + sb * std::sin(kk * tau));
    }
    return v;
}

void CompiledRhs::evaluate(const double* x, double tau, double* out) const {
    std::vector<double> regs(program.registers());
    fill_inputs(x, tau, regs.data());
    program.run(regs.data(), out);
}

namespace {

template <std::size_t N>
CompiledOrbit solve(const CompiledRhs& rhs, const std::vector<double>& guess, const ShootingOptions& options) {
    const CompiledSystem<N> sys(rhs);
    typename CompiledSystem<N>::State q{};
    for (std::size_t i = 0; i < N; ++i) q[i] = guess[i];
    const PeriodicOrbit<N> o = find_periodic_orbit(sys, q, options);
    CompiledOrbit out;
    out.period = o.period;
    out.q.assign(o.q.begin(), o.q.end());
    out.residual = o.residual;
    out.newton_iterations = o.newton_iterations;
    out.transient_periods = o.transient_periods;
    out.t = o.t;
    for (const auto& s : o.samples) out.samples.emplace_back(s.begin(), s.end());
    for (int i = 0; i < int(N); ++i) out.floquet_multipliers.push_back(o.floquet_multipliers(i));
    out.spectral_radius = o.spectral_radius();
    return out;
}

}  // namespace

CompiledOrbit find_compiled_orbit(const CompiledRhs& rhs, const std::vector<double>& guess,
                                  const ShootingOptions& options) {
    if (guess.size() != rhs.state_dim)
        throw NumericFailure("initial guess of the wrong dimension for the " + rhs.description);
    switch (rhs.state_dim) {
        case 1:
            return solve<1>(rhs, guess, options);
        case 2:
            return solve<2>(rhs, guess, options);
        case 3:
            return solve<3>(rhs, guess, options);
        case 4:
            return solve<4>(rhs, guess, options);
        case 5:
            return solve<5>(rhs, guess, options);
        case 6:
            return solve<6>(rhs, guess, options);
        default:
            throw NumericFailure("the " + rhs.description + " has " + std::to_string(rhs.state_dim) +
                                 " state variables; the integrator handles 1 to " + std::to_string(kMaxCompiledDim));
    }
}

}  // namespace bristlebot
