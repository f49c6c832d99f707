// Solvability conditions of a resonant order (Lindstedt-Poincare). At a
// resonant harmonic k, L(k) = 0, so the order-j equations leave their
// harmonic-k components R to the unknowns that enter them linearly: the
// constants' coefficients and the kernel components of a lower order.
// With their effects as the columns of a real matrix A (one row per real
// component: the cos and sin parts of every equation at every resonant k),
// the conditions are A u = -R. This file solves them in any coefficient
// ring: it picks as many rows as there are unknowns whose minor is nonzero
// and returns -A_rows^{-1} as adj/det. The rows left out are the conditions
// the solution must satisfy as well (the engine checks them: at order 1
// they test the zero-order values the model gives).
//
// The decision that a minor is zero is a proof (series/zero_test.h): the
// exact rings decide it with `is_zero`, which proves (exact arithmetic, or
// the zero test for the symbolic ring's transcendental atoms). A floating
// ring makes no zero decision of its own: it takes the rows an exact run
// chose at the same point (invert_solvability_rows) and only refuses when
// its minor there is below its rounding error (a precision too short).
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

namespace detail {
template <class Ring>
SquareMatrix<typename Ring::Elem> solvability_minor(const std::vector<std::vector<typename Ring::Elem>>& columns,
                                                    const std::vector<std::size_t>& rows) {
    const std::size_t n = columns.size();
    SquareMatrix<typename Ring::Elem> A(n, std::vector<typename Ring::Elem>(n, Ring::zero()));
    for (std::size_t r = 0; r < n; ++r)
        for (std::size_t c = 0; c < n; ++c) A[r][c] = columns[c][rows[r]];
    return A;
}
template <class Ring>
SolvabilityInverse<Ring> solvability_inverse(const Ring& ring, const SquareMatrix<typename Ring::Elem>& A,
                                             const typename Ring::Elem& det, const std::vector<std::size_t>& rows) {
    const std::size_t n = A.size();
    SolvabilityInverse<Ring> out;
    const SquareMatrix<typename Ring::Elem> adj = adjugate(A, Ring::zero(), ring.rational(1, 1));
    const typename Ring::Elem inverse = ring.constant(-1 / Ring::to_ex(det));
    out.rows = rows;
    out.S.assign(n, std::vector<typename Ring::Elem>(n, Ring::zero()));
    for (std::size_t c = 0; c < n; ++c)
        for (std::size_t r = 0; r < n; ++r)
            if (!Ring::is_zero(adj[c][r])) out.S[c][r] = Ring::reduce(adj[c][r] * inverse);
    return out;
}
}  // namespace detail

// Exact rings. columns[c][r]: the effect of unknown c on condition r;
// is_zero(x) proves x = 0 (or x != 0). The rows: the first n-subset of the
// conditions, in lexicographic order, whose minor is proved nonzero.
// Returns nothing when every minor is proved zero.
template <class Ring, class IsZero>
std::optional<SolvabilityInverse<Ring>> invert_solvability(const Ring& ring,
                                                            const std::vector<std::vector<typename Ring::Elem>>& columns,
                                                            std::size_t conditions, IsZero is_zero) {
    const std::size_t n = columns.size();
    if (n == 0) return SolvabilityInverse<Ring>();
    if (conditions < n) return std::nullopt;
    std::vector<std::size_t> pick(n);
    for (std::size_t i = 0; i < n; ++i) pick[i] = i;
    while (true) {
        const auto A = detail::solvability_minor<Ring>(columns, pick);
        const typename Ring::Elem det = determinant(A, Ring::zero());
        if (!is_zero(det)) return detail::solvability_inverse(ring, A, det, pick);
        // The next n-subset of 0..conditions-1 in lexicographic order.
        std::size_t i = n;
        while (i > 0 && pick[i - 1] == conditions - n + i - 1) --i;
        if (i == 0) return std::nullopt;
        ++pick[i - 1];
        for (std::size_t t = i; t < n; ++t) pick[t] = pick[t - 1] + 1;
    }
}

// Floating rings: the rows an exact run proved to have a nonzero minor.
// Returns nothing when this ring's minor is below the rounding error of a
// determinant of its size (|det| <= 64 n u prod_r ||row_r||_1): the minor
// is not 0 (proved), but this precision cannot tell it from 0.
template <class Ring, class Magnitude>
std::optional<SolvabilityInverse<Ring>> invert_solvability_rows(
    const Ring& ring, const std::vector<std::vector<typename Ring::Elem>>& columns,
    const std::vector<std::size_t>& rows, double unit_roundoff, Magnitude magnitude) {
    const std::size_t n = columns.size();
    if (n == 0) return SolvabilityInverse<Ring>();
    if (rows.size() != n) return std::nullopt;
    const auto A = detail::solvability_minor<Ring>(columns, rows);
    double hadamard = 1;
    for (std::size_t r = 0; r < n; ++r) {
        double row = 0;
        for (std::size_t c = 0; c < n; ++c) row += magnitude(A[r][c]);
        hadamard *= row;
    }
    const typename Ring::Elem det = determinant(A, Ring::zero());
    if (Ring::is_zero(det) || magnitude(det) <= 64.0 * static_cast<double>(n) * unit_roundoff * hadamard)
        return std::nullopt;
    return detail::solvability_inverse(ring, A, det, rows);
}

}  // namespace bristlebot
