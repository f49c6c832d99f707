// Determinant and adjugate of a small square matrix over any commutative
// ring whose elements support +, - and * (GiNaC expressions, the engine's
// coefficient rings): Laplace expansion along the first row, which needs no
// division, so the same code serves exact, symbolic and floating elements.
// The harmonic operators are 1x1 to 4x4, where this is cheaper than
// elimination and, being division-free, exact in every ring.
#pragma once

#include <cassert>
#include <cstddef>
#include <vector>

namespace bristlebot {

template <class T>
using SquareMatrix = std::vector<std::vector<T>>;

// Every row as long as the matrix is tall (checked by assert in Debug builds).
template <class T>
bool is_square(const SquareMatrix<T>& L) {
    for (const auto& row : L)
        if (row.size() != L.size()) return false;
    return true;
}

// det of the submatrix of L on the given rows and columns (same count).
template <class T>
T minor_determinant(const SquareMatrix<T>& L, const std::vector<std::size_t>& rows,
                    const std::vector<std::size_t>& cols, const T& zero) {
    assert(rows.size() == cols.size() && "a minor takes as many rows as columns");
    if (rows.empty()) return zero;
    if (rows.size() == 1) return L[rows[0]][cols[0]];
    T det = zero;
    const std::vector<std::size_t> rest(rows.begin() + 1, rows.end());
    for (std::size_t c = 0; c < cols.size(); ++c) {
        std::vector<std::size_t> sub;
        for (std::size_t cc = 0; cc < cols.size(); ++cc)
            if (cc != c) sub.push_back(cols[cc]);
        const T term = L[rows[0]][cols[c]] * minor_determinant(L, rest, sub, zero);
        det = c % 2 ? det - term : det + term;
    }
    return det;
}

template <class T>
T determinant(const SquareMatrix<T>& L, const T& zero) {
    assert(is_square(L));
    std::vector<std::size_t> all(L.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
    return minor_determinant(L, all, all, zero);
}

// adj(L)_{ij} = (-1)^{i+j} det(L without row j and column i), so that
// L adj(L) = det(L) I.
template <class T>
SquareMatrix<T> adjugate(const SquareMatrix<T>& L, const T& zero, const T& one) {
    assert(is_square(L));
    const std::size_t n = L.size();
    SquareMatrix<T> adj(n, std::vector<T>(n, zero));
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j) {
            std::vector<std::size_t> rows, cols;
            for (std::size_t r = 0; r < n; ++r)
                if (r != j) rows.push_back(r);
            for (std::size_t c = 0; c < n; ++c)
                if (c != i) cols.push_back(c);
            const T minor = n == 1 ? one : minor_determinant(L, rows, cols, zero);
            adj[i][j] = (i + j) % 2 ? zero - minor : minor;
        }
    return adj;
}

}  // namespace bristlebot
