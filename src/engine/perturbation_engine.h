// PerturbationEngine<Ring>: the order-by-order solution of a Model as
// power series in its small parameter. At order j the unknowns (and the
// tuned ansatz harmonics) enter linearly through the zero-order operator,
// so each order is: evaluate the graph with the order-j unknowns set to
// zero (the right-hand side), solve harmonic by harmonic in closed form,
// store, and evaluate again. The second evaluation doubles as a check:
// the equations (and tuned outputs) must vanish exactly at order j.
#pragma once

#include "engine/graph_evaluator.h"
#include "base/errors.h"
#include "solve/harmonic_operator.h"

#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace bristlebot {

// Errors of the engine on a user's model (singular operator, zero-order
// values that do not solve the model) are ModelErrors.
using EngineError = ModelError;

template <class Ring>
class PerturbationEngine {
public:
    using Elem = typename Ring::Elem;
    using Poly = TrigPoly<Ring>;

    PerturbationEngine(const ExpressionGraph& graph, Ring ring)
        : graph_(graph), ring_(std::move(ring)), operator_(graph), evaluator_(graph_, ring_) {
        const Model& m = graph.model();
        functions_.resize(m.functions.size());
        for (std::size_t f = 0; f < m.functions.size(); ++f)
            if (!m.functions[f].unknown) ansatz_mask_.emplace(f, graph.dependencies(graph.ansatz(static_cast<int>(f))));
    }

    // Solves orders up to K (continuing from where the last call stopped).
    void solve_to(std::size_t K) {
        while (order_ < static_cast<long>(K)) step();
    }
    long order() const { return order_; }

    const Ring& ring() const { return ring_; }
    const ExpressionGraph& graph() const { return graph_; }
    const HarmonicOperator& harmonic_operator() const { return operator_; }
    // Coefficient of small^j of model function f (unknown or ansatz).
    const Poly& function(std::size_t f, std::size_t j) const { return functions_[f][j]; }
    const Poly& output(const std::string& name, std::size_t j) const {
        return evaluator_.coefficient(graph_.output(name), j);
    }
    const Poly& equation(std::size_t i, std::size_t j) const {
        return evaluator_.coefficient(graph_.equations()[i], j);
    }

private:
    void step() {
        const std::size_t j = static_cast<std::size_t>(++order_);
        const Model& m = graph_.model();
        for (std::size_t f = 0; f < m.functions.size(); ++f) {
            functions_[f].resize(j + 1);
            if (m.functions[f].unknown) {
                functions_[f][j] = j == 0 ? constant_poly(m.functions[f].zero_order) : Poly();
            } else {
                evaluator_.evaluate(j, functions_, &ansatz_mask_.at(f));
                functions_[f][j] = evaluator_.coefficient(graph_.ansatz(static_cast<int>(f)), j);
            }
        }
        evaluator_.evaluate(j, functions_);
        if (j > 0) solve_order(j);
        check_order(j);
    }

    Poly constant_poly(const GiNaC::ex& value) const {
        Poly p;
        p.at(0) = ring_.constant(value);
        p.trim();
        return p;
    }

    // Harmonics present in the order-j right-hand side.
    std::size_t harmonic_count(std::size_t j) const {
        std::size_t n = 0;
        for (std::size_t i = 0; i < graph_.equations().size(); ++i) n = std::max(n, equation(i, j).size());
        for (const auto& t : graph_.model().tunings) n = std::max(n, output(t.output, j).size());
        return n;
    }

    void solve_order(std::size_t j) {
        const std::size_t count = harmonic_count(j);
        // The order-j increments of every function: the graph's coefficients
        // at order j change only linearly in them (see GraphEvaluator::correct).
        typename GraphEvaluator<Ring>::FunctionSeries delta(functions_.size(), std::vector<Poly>(j + 1));
        for (std::size_t k = 0; k < count; ++k) {
            const int kk = static_cast<int>(k);
            const OperatorLayout layout = operator_.layout(kk);
            std::vector<Elem> rhs;
            bool all_zero = true;
            for (std::size_t i = 0; i < graph_.equations().size(); ++i) rhs.push_back(equation(i, j)[k]);
            for (const auto& name : layout.tuned_outputs) rhs.push_back(output(name, j)[k]);
            for (const Elem& r : rhs) all_zero = all_zero && Ring::is_zero(r);
            if (all_zero) continue;
            const Solver& s = solver(kk);
            for (std::size_t c = 0; c < layout.columns.size(); ++c) {
                Elem x = Ring::zero();
                for (std::size_t r = 0; r < rhs.size(); ++r)
                    if (!Ring::is_zero(rhs[r]) && !Ring::is_zero(s.numerator[c][r])) x = x - s.numerator[c][r] * rhs[r];
                if (Ring::is_zero(x)) continue;
                const std::size_t f = static_cast<std::size_t>(layout.columns[c]);
                const Elem value = Ring::reduce(x * s.inverse_denominator);
                functions_[f][j].at(k) = functions_[f][j][k] + value;
                delta[f][j].at(k) = value;
            }
        }
        for (auto& f : functions_) f[j].trim();
        for (auto& f : delta) f[j].trim();
        evaluator_.correct(j, delta);
    }

    void check_order(std::size_t j) const {
        if (!Ring::exact) return;
        for (std::size_t i = 0; i < graph_.equations().size(); ++i)
            if (!equation(i, j).is_zero())
                throw EngineError("internal check failed: equation " + std::to_string(i + 1) +
                                  " does not vanish at order " + std::to_string(j) +
                                  (j == 0 ? " (the zero-order values do not solve the model)" : ""));
        for (const auto& t : graph_.model().tunings) {
            const Poly& o = output(t.output, j);
            for (std::size_t k = static_cast<std::size_t>(t.min_harmonic); k < o.size(); ++k)
                if (!Ring::is_zero(o[k]))
                    throw EngineError("internal check failed: tuning of " + t.function + " leaves harmonic " +
                                      std::to_string(k) + " of " + t.output + " at order " + std::to_string(j));
        }
    }

    struct Solver {
        std::vector<std::vector<Elem>> numerator;
        Elem inverse_denominator;
    };

    const Solver& solver(int k) {
        auto it = solvers_.find(k);
        if (it != solvers_.end()) return it->second;
        if constexpr (!Ring::exact) return solvers_.emplace(k, numeric_solver(k)).first->second;
        const HarmonicOperator::Inverse inv = operator_.inverse(k);
        Solver s;
        const GiNaC::ex q = inv.denominator.subs(value_map()).normal();
        if (q.is_zero()) {
            std::ostringstream msg;
            msg << "the linear operator at harmonic " << k << " is singular at this parameter point (det = "
                << inv.determinant << ")";
            throw EngineError(msg.str());
        }
        s.inverse_denominator = ring_.constant(1 / inv.denominator);
        for (unsigned c = 0; c < inv.numerator.rows(); ++c) {
            s.numerator.emplace_back();
            for (unsigned r = 0; r < inv.numerator.cols(); ++r) s.numerator.back().push_back(ring_.constant(inv.numerator(c, r)));
        }
        return solvers_.emplace(k, std::move(s)).first->second;
    }

    // Floating rings: L(k) evaluated entry by entry, inverted as adj(L)/det
    // in the ring (the exact rings keep the symbolic closed form, which the
    // floating ones would only round; this skips a symbolic 3x3 inverse and
    // its normalization per harmonic, ~10% of a K = 200 run).
    Solver numeric_solver(int k) const {
        const GiNaC::matrix Lk = operator_.matrix(k);
        const std::size_t n = Lk.rows();
        std::vector<std::vector<Elem>> L(n, std::vector<Elem>(n));
        for (std::size_t r = 0; r < n; ++r)
            for (std::size_t c = 0; c < n; ++c) L[r][c] = ring_.constant(Lk(static_cast<unsigned>(r), static_cast<unsigned>(c)));
        std::vector<std::size_t> all(n);
        for (std::size_t i = 0; i < n; ++i) all[i] = i;
        const Elem det = determinant(L, all, all);
        if (Ring::is_zero(det))
            throw EngineError("the linear operator at harmonic " + std::to_string(k) + " is singular at this parameter point");
        Solver s;
        s.inverse_denominator = ring_.constant(1 / Ring::to_ex(det));
        s.numerator.assign(n, std::vector<Elem>(n, Ring::zero()));
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = 0; j < n; ++j) {
                // adj(L)_{ij} = (-1)^{i+j} det(L without row j and column i)
                std::vector<std::size_t> rows, cols;
                for (std::size_t r = 0; r < n; ++r) if (r != j) rows.push_back(r);
                for (std::size_t c = 0; c < n; ++c) if (c != i) cols.push_back(c);
                const Elem minor = n == 1 ? ring_.rational(1, 1) : determinant(L, rows, cols);
                s.numerator[i][j] = (i + j) % 2 ? Ring::zero() - minor : minor;
            }
        return s;
    }

    // Determinant of the submatrix of L on the given rows and columns
    // (Laplace expansion along the first row: the operators are 2x2 to 4x4).
    static Elem determinant(const std::vector<std::vector<Elem>>& L, const std::vector<std::size_t>& rows,
                            const std::vector<std::size_t>& cols) {
        if (rows.size() == 1) return L[rows[0]][cols[0]];
        Elem det = Ring::zero();
        const std::vector<std::size_t> rest(rows.begin() + 1, rows.end());
        for (std::size_t c = 0; c < cols.size(); ++c) {
            std::vector<std::size_t> sub;
            for (std::size_t cc = 0; cc < cols.size(); ++cc) if (cc != c) sub.push_back(cols[cc]);
            const Elem term = L[rows[0]][cols[c]] * determinant(L, rest, sub);
            det = c % 2 ? det - term : det + term;
        }
        return det;
    }

    GiNaC::exmap value_map() const { return ring_values(ring_); }
    template <class R>
    static GiNaC::exmap ring_values(const R& r) { return r.values(); }

    const ExpressionGraph& graph_;
    Ring ring_;
    HarmonicOperator operator_;
    GraphEvaluator<Ring> evaluator_;
    typename GraphEvaluator<Ring>::FunctionSeries functions_;
    std::map<std::size_t, std::vector<bool>> ansatz_mask_;
    std::map<int, Solver> solvers_;
    long order_ = -1;
};

}  // namespace bristlebot
