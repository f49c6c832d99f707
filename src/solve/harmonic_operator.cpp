#include "solve/harmonic_operator.h"

#include <stdexcept>

namespace bristlebot {

using namespace GiNaC;

HarmonicOperator::HarmonicOperator(const ExpressionGraph& graph) : graph_(graph) {
    const Model& m = graph.model();
    for (std::size_t f = 0; f < m.functions.size(); ++f)
        if (m.functions[f].unknown) unknowns_.push_back(static_cast<int>(f));
    for (std::size_t i = 0; i < m.equations.size(); ++i) row_ex_.push_back(graph.equation_expression(i));
    for (const auto& t : m.tunings) {
        tuning_row_.push_back(static_cast<int>(row_ex_.size()));
        row_ex_.push_back(graph.output_expression(t.output));
        tuning_fn_.push_back(m.function_index(t.function));
        tuning_min_.push_back(t.min_harmonic);
    }
    coefficient_.resize(row_ex_.size());
    for (std::size_t r = 0; r < row_ex_.size(); ++r) {
        coefficient_[r].resize(m.functions.size());
        for (std::size_t f = 0; f < m.functions.size(); ++f) {
            const int top = std::max(2, m.max_derivative(m.functions[f].name));
            for (int d = 0; d <= top; ++d)
                coefficient_[r][f].push_back(graph.linear_coefficient(row_ex_[r], static_cast<int>(f), d));
        }
    }
    if (m.equations.size() != unknowns_.size())
        throw std::runtime_error("model " + m.name + ": " + std::to_string(m.equations.size()) + " equations for " +
                                 std::to_string(unknowns_.size()) + " unknown functions");
}

OperatorLayout HarmonicOperator::layout(int k) const {
    OperatorLayout l;
    l.columns = unknowns_;
    for (std::size_t t = 0; t < tuning_fn_.size(); ++t)
        if (k >= tuning_min_[t]) {
            l.columns.push_back(tuning_fn_[t]);
            l.tuned_outputs.push_back(graph_.model().tunings[t].output);
        }
    return l;
}

matrix HarmonicOperator::matrix(int k) const {
    const OperatorLayout l = layout(k);
    std::vector<int> rows;
    for (std::size_t i = 0; i < graph_.model().equations.size(); ++i) rows.push_back(static_cast<int>(i));
    for (std::size_t t = 0; t < tuning_fn_.size(); ++t)
        if (k >= tuning_min_[t]) rows.push_back(tuning_row_[t]);
    GiNaC::matrix L(static_cast<unsigned>(rows.size()), static_cast<unsigned>(l.columns.size()));
    const ex ik = I * k;
    for (std::size_t r = 0; r < rows.size(); ++r)
        for (std::size_t c = 0; c < l.columns.size(); ++c) {
            const auto& coeffs = coefficient_[static_cast<std::size_t>(rows[r])][static_cast<std::size_t>(l.columns[c])];
            ex entry = 0;
            for (std::size_t d = 0; d < coeffs.size(); ++d) entry += d == 0 ? coeffs[0] : coeffs[d] * pow(ik, static_cast<int>(d));
            L(static_cast<unsigned>(r), static_cast<unsigned>(c)) = expand(entry);
        }
    return L;
}

HarmonicOperator::Inverse HarmonicOperator::inverse(int k) const {
    const GiNaC::matrix L = matrix(k);
    const unsigned n = L.rows();
    const ex det = expand(L.determinant());
    const ex det_conj = det.conjugate();
    GiNaC::matrix adj(n, n);
    for (unsigned i = 0; i < n; ++i)
        for (unsigned j = 0; j < n; ++j) {
            // adj(L)_{ij} = (-1)^{i+j} minor_{ji}
            GiNaC::matrix minor(n - 1, n - 1);
            for (unsigned r = 0, rr = 0; r < n; ++r) {
                if (r == j) continue;
                for (unsigned c = 0, cc = 0; c < n; ++c) {
                    if (c == i) continue;
                    minor(rr, cc++) = L(r, c);
                }
                ++rr;
            }
            const ex cof = n == 1 ? ex(1) : minor.determinant();
            adj(i, j) = expand(((i + j) % 2 ? -1 : 1) * cof * det_conj);
        }
    return Inverse{adj, expand(det * det_conj), det};
}

}  // namespace bristlebot
