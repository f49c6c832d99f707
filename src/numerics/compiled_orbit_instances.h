// The explicit instantiations of the compiled model systems' orbit solvers
// (compiled_system.h) for one dimension N: the periodic orbits, those with
// unknown constants (resonant_orbit.h) and the monodromy, in one translation
// unit per dimension because they integrate the same variational equations
// (one instantiation of the integrator per dimension, not two). One unit per
// N (compiled_orbit_dim1.cpp .. compiled_orbit_dim6.cpp) instead of all six in
// one: that single unit took 3-4 CPU-minutes at -O3, the longest step of a
// cold build; split, a 2-core build compiles them side by side.
// Their dense linear algebra (eigenvalues, QR) is compiled once, in
// orbit_linear_algebra.cpp, not in each of them.
// Include only from those files, after defining nothing else.
#pragma once

#include "numerics/compiled_system.h"
#include "numerics/periodic_orbit.h"
#include "numerics/periodic_orbit_solver.h"
#include "numerics/resonant_orbit_solver.h"

#define BRISTLEBOT_COMPILED_ORBIT(N)                                                                         \
    namespace bristlebot {                                                                                   \
    static_assert((N) >= 1 && (N) <= kMaxCompiledDim, "dimension outside 1..kMaxCompiledDim");               \
    template PeriodicOrbit<N> find_periodic_orbit(const CompiledSystem<N>&, const CompiledSystem<N>::State&, \
                                                  const ShootingOptions&);                                   \
    template ResonantOrbit find_resonant_orbit(const CompiledSystem<N>&, std::size_t,                        \
                                               const std::vector<FourierCondition>&,                         \
                                               const CompiledSystem<N>::State&, const ShootingOptions&);     \
    template Eigen::MatrixXd state_monodromy(const CompiledSystem<N>&, std::size_t,                          \
                                             const CompiledSystem<N>::State&, const IntegrationOptions&);    \
    }
