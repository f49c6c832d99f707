// HarmonicOperator: the linear problem that every order of the expansion
// poses, restricted to one harmonic e^{ik tau}. Differentiating the model
// at its zero-order solution gives, for each equation row and unknown
// column, L(k) = sum_m (d expr / d f^{(m)})|_0 (ik)^m; harmonics k at or
// above a tuning bound add the tuned ansatz columns and the tuned output
// rows. The closed-form inverse is adj(L)/det(L), written over the real
// denominator |det L|^2 so that the coefficient rings never divide by a
// complex number.
#pragma once

#include "engine/expression_graph.h"

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace bristlebot {

struct OperatorLayout {
    std::vector<int> columns;                // model function indices
    std::vector<std::string> tuned_outputs;  // extra rows after the equations
};

class HarmonicOperator {
public:
    explicit HarmonicOperator(const ExpressionGraph& graph);

    OperatorLayout layout(int k) const;
    // L(k), exact, in the model's symbols.
    GiNaC::matrix matrix(int k) const;
    // conj(det) adj(L) and |det|^2, both polynomial when L is.
    struct Inverse {
        GiNaC::matrix numerator;
        GiNaC::ex denominator;
        GiNaC::ex determinant;
    };
    Inverse inverse(int k) const;

private:
    const ExpressionGraph& graph_;
    std::vector<int> unknowns_;
    // coefficient_[row expr][function][m]
    std::vector<GiNaC::ex> row_ex_;
    std::vector<std::vector<std::vector<GiNaC::ex>>> coefficient_;
    std::vector<int> tuning_row_;   // row index of each tuning's output
    std::vector<int> tuning_fn_;    // function index of each tuning
    std::vector<int> tuning_min_;
};

}  // namespace bristlebot
