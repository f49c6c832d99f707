// Solvability conditions of a resonant order (Lindstedt-Poincare). At a
// resonant harmonic k, L(k) = 0, so the order-j equations leave their
// harmonic-k components R to the unknowns that enter them linearly: the
// constants' coefficients and the kernel components of a lower order.
// With their effects as the columns of a real matrix A (one row per real
// component: the cos and sin parts of every equation at every resonant k),
// the conditions are A u = -R. This file solves them in any coefficient
// ring: it picks as many rows as there are unknowns whose minor is nonzero
// (an exact decision in the exact rings; in the floating ones a determinant
// below the rounding level of its terms counts as zero, and the engine
// refuses), and returns -A_rows^{-1} as adj/det. The rows left out are the
// conditions the solution must satisfy as well (the engine checks them:
// at order 1 they test the zero-order values the model gives).
#pragma once

#include "solve/adjugate.h"

#include <ginac/ginac.h>

#include <cmath>
#include <optional>
#include <vector>

namespace bristlebot {

template <class Ring>
struct SolvabilityInverse {
    using Elem = typename Ring::Elem;
    std::vector<std::size_t> rows;     // the conditions solved for
    std::vector<std::vector<Elem>> S;  // u = S R_rows (S = -A_rows^{-1})
};

// columns[c][r]: the effect of unknown c on condition r. scale(x) is |x| in
// the floating rings (for the singularity threshold) and unused otherwise.
// Returns nothing when no choice of rows gives a nonzero minor.
template <class Ring, class Magnitude>
std::optional<SolvabilityInverse<Ring>> invert_solvability(const Ring& ring,
                                                            const std::vector<std::vector<typename Ring::Elem>>& columns,
                                                            std::size_t conditions, double unit_roundoff,
                                                            Magnitude magnitude) {
    using Elem = typename Ring::Elem;
    const std::size_t n = columns.size();
    SolvabilityInverse<Ring> out;
    if (n == 0) return out;
    if (conditions < n) return std::nullopt;
    // Rows by lexicographic choice: the first n-subset with a nonzero minor
    // (conditions and unknowns are a handful, so this is cheap).
    std::vector<std::size_t> pick(n);
    for (std::size_t i = 0; i < n; ++i) pick[i] = i;
    while (true) {
        SquareMatrix<Elem> A(n, std::vector<Elem>(n, Ring::zero()));
        double hadamard = 1;
        for (std::size_t r = 0; r < n; ++r) {
            double row = 0;
            for (std::size_t c = 0; c < n; ++c) {
                A[r][c] = columns[c][pick[r]];
                if constexpr (!Ring::exact) row += magnitude(A[r][c]);
            }
            hadamard *= row;
        }
        const Elem det = determinant(A, Ring::zero());
        bool singular = Ring::is_zero(det);
        if constexpr (!Ring::exact)
            singular = singular || magnitude(det) <= 64.0 * static_cast<double>(n) * unit_roundoff * hadamard;
        if (!singular) {
            const SquareMatrix<Elem> adj = adjugate(A, Ring::zero(), ring.rational(1, 1));
            const Elem inverse = ring.constant(-1 / Ring::to_ex(det));
            out.rows = pick;
            out.S.assign(n, std::vector<Elem>(n, Ring::zero()));
            for (std::size_t c = 0; c < n; ++c)
                for (std::size_t r = 0; r < n; ++r)
                    if (!Ring::is_zero(adj[c][r])) out.S[c][r] = Ring::reduce(adj[c][r] * inverse);
            return out;
        }
        // The next n-subset of 0..conditions-1 in lexicographic order.
        std::size_t i = n;
        while (i > 0 && pick[i - 1] == conditions - n + i - 1) --i;
        if (i == 0) return std::nullopt;
        ++pick[i - 1];
        for (std::size_t t = i; t < n; ++t) pick[t] = pick[t - 1] + 1;
    }
}

}  // namespace bristlebot
