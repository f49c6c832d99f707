// Variational<System>: the flow x' = f(x,t) augmented with the first
// variational equation Phi' = Df(x,t) Phi, Phi(0) = I, so that after one period
// Phi(T) is the monodromy matrix D_q s(q, T). Df Phi is obtained by evaluating
// the system's scalar-generic RHS on Dual<n> numbers seeded with the rows of Phi
// (forward-mode AD): exact to rounding and with no hand-derived Jacobian that
// could drift from the RHS.
//
// Augmented state layout: z = (x_0..x_{n-1}, Phi row-major).
#pragma once

#include <array>
#include <cstddef>
#include <string>

#include "numerics/dual.h"

namespace bristlebot {

template <class System>
class Variational {
public:
    static constexpr std::size_t n = System::dim;
    static constexpr std::size_t dim = n * (n + 1);
    using State = std::array<double, dim>;
    using BaseState = typename System::State;

    explicit Variational(const System& sys) : sys_(sys) {}

    void operator()(const State& z, State& dz, double t) const {
        std::array<Dual<n>, n> x, f;
        for (std::size_t i = 0; i < n; ++i) {
            x[i].v = z[i];
            for (std::size_t j = 0; j < n; ++j) x[i].d[j] = z[n + i * n + j];
        }
        sys_(x, f, t);
        for (std::size_t i = 0; i < n; ++i) {
            dz[i] = f[i].v;
            for (std::size_t j = 0; j < n; ++j) dz[n + i * n + j] = f[i].d[j];
        }
    }

    static State augment(const BaseState& x) {
        State z{};
        for (std::size_t i = 0; i < n; ++i) {
            z[i] = x[i];
            z[n + i * n + i] = 1.0;
        }
        return z;
    }
    static BaseState base(const State& z) {
        BaseState x{};
        for (std::size_t i = 0; i < n; ++i) x[i] = z[i];
        return x;
    }

    double normal_force(const State& z, double t) const { return sys_.normal_force(base(z), t); }
    double period() const { return sys_.period(); }
    std::string describe() const { return "variational equations of the " + sys_.describe(); }

private:
    const System& sys_;
};

// Jacobian Df(x, t) of any scalar-generic system, by forward-mode AD
// (row-major n x n). Used by tests to compare against the paper's DG0.
template <class System>
std::array<double, System::dim * System::dim> rhs_jacobian(const System& sys, const typename System::State& x0,
                                                           double t) {
    constexpr std::size_t n = System::dim;
    std::array<Dual<n>, n> x, f;
    for (std::size_t i = 0; i < n; ++i) {
        x[i].v = x0[i];
        x[i].d[i] = 1.0;
    }
    sys(x, f, t);
    std::array<double, n * n> J{};
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j) J[i * n + j] = f[i].d[j];
    return J;
}

}  // namespace bristlebot
