// The growth of the harmonics with the order. Every node of an
// ExpressionGraph is a power series in the small parameter whose order-m
// coefficient is a trigonometric polynomial; its highest harmonic is
// bounded by R*m for m >= 1, where R, the growth rate of the model, is
// found from the graph alone. Each node gets a bound on its order-0
// harmonics (c0) and an affine bound for the orders m >= v >= 1,
//   harmonics of the order-m coefficient <= r*m + o,
// v its valuation there: c0 = 0 for a constant, (r, o, v) = (0, 0, 1) for
// the small parameter, c0 = k for cos/sin(k tau), c0 = 0 and (R, 0, 1) for
// a model function (its order-0 value is a constant). A sum takes the
// largest c0 and, at the largest rate r, the largest offset (a bound
// (q, o, v) with q <= r is (r, o - (r - q) v, v)); a product's order m is
// x_0 y_m + x_m y_0 + sum x_i y_(m-i), whose harmonics add; an elementary
// function of an argument s without order-0 term is built at order m from
// products of s_(m_1) ... s_(m_n) with sum m_i = m, so n <= m/v_s.
// Every function's order-m coefficient is solved from (or, for an ansatz,
// is) the order-m coefficient of a root, so R is the least fixed point of
// R = max over the roots of r_root(R), provided no root depends on tau at
// order 0 (then the zero-order operator has constant coefficients).
//
// Why it matters: harmonic k of a function at order j reaches harmonic 0 at
// order K only through products with coefficients of total order K - j,
// which shift harmonics by at most R*(K - j). So the means through order K
// (the mean velocity, and from it the reversal series) need harmonic k of
// order j only where k <= R*(K - j): see PerturbationEngine::want_means_only.
#pragma once

#include "engine/expression_graph.h"

#include <optional>

namespace bristlebot {

// R, or nothing when the graph admits no such bound (tau at order 0 in a
// root, or no fixed point within the model's harmonic limits).
std::optional<long> harmonic_growth_rate(const ExpressionGraph& graph);

// For the means-only solve with rate R: per node, how far above R (K - j)
// its order-j harmonics can still reach a wanted harmonic of a root
// (k <= R (K - j)), or nothing where the node is kept whole. Harmonic k of
// node a, multiplied by a node b whose harmonics at order m are at most
// R m + s_b (s_b = max over m of the bound minus R m), lands at least at
// k - R m - s_b on order j + m; so a needs S_a = max over its consumers n
// of S_n + s_b (sums pass S_n through; roots have S = 0). Products with a
// cofactor whose harmonics grow faster than R, and the elementary
// functions and everything under them, are kept whole.
std::vector<std::optional<long>> harmonic_allowances(const ExpressionGraph& graph, long R);

}  // namespace bristlebot
