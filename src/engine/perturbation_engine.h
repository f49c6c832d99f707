// PerturbationEngine<Ring>: the order-by-order solution of a Model as
// power series in its small parameter. At order j the unknowns (and the
// tuned ansatz harmonics) enter linearly through the zero-order operator,
// so each order is: evaluate the graph with the order-j unknowns set to
// zero (the right-hand side), solve harmonic by harmonic in closed form,
// store, and correct the evaluation. The corrected evaluation doubles as a
// check, in every ring: the equations (and tuned outputs) must vanish at
// order j, exactly in the exact rings and, in the floating rings, to within
// a bound on the rounding error of their computation (check_order).
//
// Before solving order j, every harmonic that can occur up to that order is
// checked for resonance, whether or not the right-hand side happens to
// vanish there: the harmonics of order j are bounded by h*j, h the highest
// harmonic written in the model (at least 1: the fundamental of the 2pi
// period is always checked, so a free oscillation such as van der Pol's is
// diagnosed), and any harmonic present in the right-hand side is checked
// when it is solved. A singular L(k) means the 2pi-periodic solution is not
// unique (k > 0: resonance; k = 0: an undetermined mean); that is the
// model's error (ModelError), named with k and det L(k) in the model's symbols.
#pragma once

#include "base/errors.h"
#include "engine/graph_evaluator.h"
#include "engine/harmonic_growth.h"
#include "series/zero_test.h"
#include "solve/adjugate.h"
#include "solve/harmonic_operator.h"
#include "solve/solvability.h"

#include <cln/float.h>
#include <cln/real.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <vector>

namespace bristlebot {

// Errors of the engine on a user's model (singular operator, zero-order
// values that do not solve the model) are ModelErrors.
using EngineError = ModelError;

// Absolute values of a floating computation: the same graph evaluated on
// |inputs| and |constants| with every subtraction turned into an addition
// (the evaluator writes subtractions as additions of (-1)-scaled terms).
// By the standard forward error analysis, a value computed in floating
// point with at most d roundings of relative size u along any path from the
// inputs differs from its exact value (for the rounded inputs) by at most
// gamma_d * m, gamma_d = d u / (1 - d u), m its magnitude here.
class MagnitudeRing {
public:
    using Elem = double;
    explicit MagnitudeRing(GiNaC::exmap values) : values_(std::move(values)) {}
    static Elem zero() { return 0.0; }
    static bool is_zero(Elem x) { return x == 0.0; }
    static Elem conj(Elem x) { return x; }
    static void accumulate(Elem& acc, Elem x) { acc += x; }
    static void add_mul(Elem& acc, Elem x, Elem y) { acc += x * y; }
    static void add_mul_mirror(Elem& sum, Elem& mirror, Elem x, Elem y, bool) {
        sum += x * y;
        mirror += x * y;
    }
    static Elem real_part_times2(Elem x) { return 2.0 * x; }
    static Elem times_ik_power(Elem x, long k, int m) { return x * std::pow(std::fabs(static_cast<double>(k)), m); }
    Elem constant(const GiNaC::ex& e) const {
        const GiNaC::ex v = e.subs(values_).evalf();
        if (!GiNaC::is_a<GiNaC::numeric>(v))
            throw InternalError("a constant of the model is not numeric in the magnitude ring");
        return GiNaC::abs(GiNaC::ex_to<GiNaC::numeric>(v)).to_double();
    }
    Elem rational(long p, long q) const { return std::fabs(static_cast<double>(p) / static_cast<double>(q)); }
    static GiNaC::ex to_ex(Elem x) { return GiNaC::numeric(x); }
    static Elem reduce(Elem x) { return x; }
    static constexpr bool exact = false;

private:
    GiNaC::exmap values_;
};

inline double magnitude(const std::complex<double>& x) { return std::abs(x); }
inline double magnitude(const cln::cl_N& x) { return cln::double_approx(cln::abs(x)); }
template <class E>
double magnitude(const E&) {
    return 0.0;
}  // exact rings: not used

// The unit roundoff u of a floating ring (at least 1e-300, what a double
// can hold: a weaker check for --digits beyond ~300, never a false one).
template <class Ring>
double unit_roundoff(const Ring& ring) {
    if constexpr (std::is_same_v<typename Ring::Elem, std::complex<double>>)
        return std::ldexp(1.0, -53);
    else if constexpr (std::is_same_v<typename Ring::Elem, cln::cl_N>)
        return std::max(std::pow(10.0, 1.0 - static_cast<double>(ring.digits())), 1e-300);
    else
        return 0.0;
}

template <class Ring>
class PerturbationEngine {
public:
    using Elem = typename Ring::Elem;
    using Poly = TrigPoly<Ring>;

    PerturbationEngine(const ExpressionGraph& graph, Ring ring)
        : graph_(graph),
          ring_(std::move(ring)),
          operator_(graph.harmonic_operator()),
          evaluator_(graph_, ring_),
          magnitude_ring_(ring_.values()) {
        if constexpr (floating) magnitude_evaluator_.emplace(graph_, magnitude_ring_);
        const Model& m = graph.model();
        functions_.resize(graph.series_count());
        magnitudes_.resize(graph.series_count());
        for (std::size_t f = 0; f < m.functions().size(); ++f)
            if (!m.functions()[f].unknown)
                ansatz_mask_.emplace(f, graph.dependencies(graph.ansatz(static_cast<int>(f))));
        if constexpr (!Ring::exact) rounding_depth_ = longest_path();
    }

    // Solves orders up to K (continuing from where the last call stopped).
    // A resonant model solves order K + 1 as well: its conditions fix the
    // kernel components of order K (and the last coefficients of the
    // constants that enter one order late), so that orders 0..K are final.
    void solve_to(std::size_t K) {
        const long last = static_cast<long>(K) + (graph_.model().resonant() ? 1 : 0);
        while (order_ < last) step();
    }
    long order() const { return order_; }

    // Only the means (harmonic 0) of the functions through order K are
    // wanted: harmonic k of order j is solved only where k <= R (K - j), R
    // the model's harmonic growth rate (see harmonic_growth.h), since no
    // other harmonic reaches a mean through order K. The others stay zero
    // and the equations are checked at the solved harmonics only. Without a
    // bound R every harmonic is solved. Returns R.
    // Call before solving.
    std::optional<long> want_means_only(std::size_t K) {
        // A resonant model's zero order has harmonics: the growth rates
        // (which assume a constant zero order) do not apply; solve in full.
        if (graph_.model().resonant()) return std::nullopt;
        means_rate_ = harmonic_growth_rate(graph_);
        means_order_ = static_cast<long>(K);
        // The graph's nodes too are formed only up to the harmonics that
        // reach a wanted one (exact rings: the floating ones' rounding
        // bounds are not worth the bookkeeping).
        if constexpr (!floating)
            if (means_rate_)
                evaluator_.limit_harmonics(harmonic_allowances(graph_, *means_rate_), *means_rate_, means_order_);
        return means_rate_;
    }
    // Called on every solved value (function, order j, harmonic k) before it
    // is stored: e.g. to truncate it to the precision its uses need.
    void on_solved(std::function<void(Elem& value, std::size_t j, std::size_t k)> f) { on_solved_ = std::move(f); }

    const Ring& ring() const { return ring_; }
    const ExpressionGraph& graph() const { return graph_; }
    const HarmonicOperator& harmonic_operator() const { return operator_; }
    // Coefficient of small^j of model function f (unknown or ansatz).
    const Poly& function(std::size_t f, std::size_t j) const { return functions_[f][j]; }
    // Resonant models: the rows of the solvability conditions solved at
    // orders 1..3 (an exact ring's choice, each with a minor proved nonzero),
    // and, for a floating ring, the rows to use (from an exact run at the
    // same point); without them a floating ring refuses a resonant model.
    const std::map<std::size_t, std::vector<std::size_t>>& solvability_rows() const { return chosen_rows_; }
    void use_exact_solvability(const std::map<std::size_t, std::vector<std::size_t>>& rows) { exact_rows_ = rows; }
    // Coefficient of small^j of unknown constant c (Model::constants), j <= order().
    const Elem& constant(std::size_t c, std::size_t j) const {
        static const Elem zero = Ring::zero();
        const Poly& p = functions_[graph_.model().functions().size() + c][j];
        return p.size() ? p[0] : zero;
    }
    // Moves the coefficient out (it reads as zero afterwards): for the last
    // reader of a finished derivation, instead of a copy.
    Poly release_function(std::size_t f, std::size_t j) { return std::move(functions_[f][j]); }
    const Poly& output(const std::string& name, std::size_t j) const {
        return evaluator_.coefficient(graph_.output(name), j);
    }
    const Poly& equation(std::size_t i, std::size_t j) const {
        return evaluator_.coefficient(graph_.equations()[i], j);
    }

private:
    static constexpr bool floating = !Ring::exact;
    GraphEvaluator<MagnitudeRing>& majorant() { return *magnitude_evaluator_; }
    const GraphEvaluator<MagnitudeRing>& majorant() const { return *magnitude_evaluator_; }

    void step() {
        const std::size_t j = static_cast<std::size_t>(++order_);
        const Model& m = graph_.model();
        if (j == 0 && m.resonant()) setup_resonance();
        for (std::size_t c = 0; c < m.constants().size(); ++c) {
            const std::size_t f = m.functions().size() + c;
            functions_[f].resize(j + 1);
            magnitudes_[f].resize(j + 1);
            if (j == 0) {
                functions_[f][0] = constant_poly(m.constants()[c].zero_order);
                if constexpr (floating) magnitudes_[f][0] = magnitude_poly(functions_[f][0]);
            }
        }
        for (std::size_t f = 0; f < m.functions().size(); ++f) {
            functions_[f].resize(j + 1);
            magnitudes_[f].resize(j + 1);
            if (m.functions()[f].unknown) {
                functions_[f][j] = j == 0 ? zero_order_poly(m.functions()[f].zero_order) : Poly();
                if constexpr (floating)
                    magnitudes_[f][j] = j == 0 ? magnitude_poly(functions_[f][j]) : TrigPoly<MagnitudeRing>();
            } else {
                evaluator_.evaluate(j, functions_, &ansatz_mask_.at(f));
                functions_[f][j] = evaluator_.coefficient(graph_.ansatz(static_cast<int>(f)), j);
                if constexpr (floating) {
                    majorant().evaluate(j, magnitudes_, &ansatz_mask_.at(f));
                    magnitudes_[f][j] = majorant().coefficient(graph_.ansatz(static_cast<int>(f)), j);
                }
            }
        }
        evaluator_.evaluate(j, functions_);
        if constexpr (floating) majorant().evaluate(j, magnitudes_);
        if (j > 0) {
            check_resonances(j);
            if (m.resonant()) solve_solvability(j);
            solve_order(j);
        }
        check_order(j);
    }

    Poly constant_poly(const GiNaC::ex& value) const {
        Poly p;
        p.grow_to(0) = ring_.constant(value);
        p.trim();
        return p;
    }
    // An unknown's zero-order value, a trigonometric polynomial (a_k cos k tau
    // + b_k sin k tau -> X_k = (a_k - i b_k)/2).
    Poly zero_order_poly(const GiNaC::ex& value) const {
        const Model& m = graph_.model();
        if (!value.has(m.tau())) return constant_poly(value);
        Poly p;
        for (const auto& [k, ab] : m.harmonics_of(value))
            p.grow_to(static_cast<std::size_t>(k)) =
                ring_.constant(k == 0 ? ab.first : (ab.first - GiNaC::I * ab.second) / 2);
        p.trim();
        return p;
    }
    static TrigPoly<MagnitudeRing> magnitude_poly(const Poly& p) {
        TrigPoly<MagnitudeRing> r;
        for (std::size_t k = 0; k < p.size(); ++k)
            if (!Ring::is_zero(p[k])) r.grow_to(k) = magnitude(p[k]);
        return r;
    }

    // Harmonics present in the order-j right-hand side.
    std::size_t harmonic_count(std::size_t j) const {
        std::size_t n = 0;
        for (std::size_t i = 0; i < graph_.equations().size(); ++i) n = std::max(n, equation(i, j).size());
        for (const auto& t : graph_.model().tunings()) n = std::max(n, output(t.output, j).size());
        return n;
    }

    // The harmonics that can occur at order j: k <= max(1, h) * j.
    void check_resonances(std::size_t j) {
        const std::size_t h = std::max<std::size_t>(1, static_cast<std::size_t>(graph_.model().max_written_harmonic()));
        for (std::size_t k = 0; k <= h * j; ++k)
            if (!resonant_harmonic(k)) check_harmonic(static_cast<int>(k));
    }

    // In every ring, singular means det L(k) = 0 proved at the exact point
    // (series/zero_test.h), never a floating value or a normal form alone.
    void check_harmonic(int k) {
        if (checked_.count(k)) return;
        if constexpr (floating)
            solver(k);  // tests the determinant, and whether the precision suffices
        else if (determinant_vanishes(k))
            singular(k, operator_.determinant(k));
        checked_.insert(k);
    }

    // The floating rings' values are exact expressions too (the point's
    // numeric substitutions), so the decision is exact in every ring.
    bool determinant_vanishes(int k) const {
        const GiNaC::ex det = operator_.determinant(k, ring_.values());
        return proved_zero(det, {}, "det L(" + std::to_string(k) + ") at this parameter point");
    }

    [[noreturn]] void singular(int k, const GiNaC::ex& det) const {
        const Model& m = graph_.model();
        const bool identically = decide_zero(det) == ZeroVerdict::zero;
        const std::string where = identically ? "for every parameter value" : "at this parameter point";
        const std::string d = "det L(" + std::to_string(k) + ") = " + m.user_string(det) + " vanishes " + where;
        if (k == 0)
            throw EngineError(m.source() +
                              ": the mean of the solution is undetermined: the operator of harmonic 0 is singular (" +
                              d + ", so no term fixes the mean)");
        throw EngineError(m.source() + ": resonance at harmonic " + std::to_string(k) + ": " + d +
                          ", so the periodic solution is not unique (harmonics up to " +
                          std::to_string(std::max(1, m.max_written_harmonic())) + "*order are checked)" +
                          (m.resonant() ? "; a resonant harmonic needs 'normalize' statements for its kernel components"
                                        : ""));
    }

    void solve_order(std::size_t j) {
        const std::size_t count = harmonic_count(j);
        // The order-j increments of every function: the graph's coefficients
        // at order j change only linearly in them (see GraphEvaluator::correct).
        typename GraphEvaluator<Ring>::FunctionSeries delta(functions_.size(), std::vector<Poly>(j + 1));
        typename GraphEvaluator<MagnitudeRing>::FunctionSeries magnitude_delta(
            functions_.size(), std::vector<TrigPoly<MagnitudeRing>>(j + 1));
        for (std::size_t k = 0; k < count; ++k) {
            if (!wanted(j, k) || resonant_harmonic(k)) continue;
            const int kk = static_cast<int>(k);
            const OperatorLayout layout = operator_.layout(kk);
            std::vector<Elem> rhs;
            std::vector<double> rhs_magnitude;
            bool all_zero = true;
            for (std::size_t i = 0; i < graph_.equations().size(); ++i) {
                rhs.push_back(equation(i, j)[k]);
                if constexpr (floating) rhs_magnitude.push_back(majorant().coefficient(graph_.equations()[i], j)[k]);
            }
            for (const auto& name : layout.tuned_outputs) {
                rhs.push_back(output(name, j)[k]);
                if constexpr (floating) rhs_magnitude.push_back(majorant().coefficient(graph_.output(name), j)[k]);
            }
            for (const Elem& r : rhs) all_zero = all_zero && Ring::is_zero(r);
            if (all_zero) continue;
            const Solver& s = solver(kk);
            checked_.insert(kk);
            for (std::size_t c = 0; c < layout.columns.size(); ++c) {
                Elem x = Ring::zero();
                double bound = 0;
                for (std::size_t r = 0; r < rhs.size(); ++r) {
                    if (!Ring::is_zero(rhs[r]) && !Ring::is_zero(s.numerator[c][r])) x = x - s.numerator[c][r] * rhs[r];
                    if constexpr (floating) bound += s.numerator_magnitude[c][r] * rhs_magnitude[r];
                }
                if (Ring::is_zero(x)) continue;
                const std::size_t f = static_cast<std::size_t>(layout.columns[c]);
                Elem value = Ring::reduce(x * s.inverse_denominator);
                if (on_solved_) {
                    on_solved_(value, j, k);
                    if (Ring::is_zero(value)) continue;
                }
                functions_[f][j].grow_to(k) = functions_[f][j][k] + value;
                delta[f][j].grow_to(k) = value;
                if constexpr (floating) {
                    // |x| <= kappa sum_r |adj_cr| m(rhs_r) / |det| bounds the solved
                    // value and its rounding (kappa: see numeric_solver).
                    const double m = std::max(magnitude(value), bound * s.magnitude_scale);
                    magnitudes_[f][j].grow_to(k) = magnitudes_[f][j][k] + m;
                    magnitude_delta[f][j].grow_to(k) = m;
                }
            }
        }
        for (auto& f : functions_) f[j].trim();
        for (auto& f : delta) f[j].trim();
        evaluator_.correct(j, delta);
        if constexpr (floating) majorant().correct(j, magnitude_delta);
    }

    // Exact rings: every equation and tuned output harmonic is exactly zero.
    // Floating rings: |value| <= gamma * magnitude, with
    //   gamma = 8 (D + 4) (j + 1) M u,
    // D the longest path of the graph (roundings of chained nodes; the
    // recurrences of sin, exp, log and powers chain up to j + 1 orders), M the
    // most terms one coefficient can sum at order j ((j+1) factors of a
    // Cauchy product times 2(H+1) harmonic pairs, or the widest sum node),
    // u the unit roundoff: d = (D + 4) M bounds the roundings along any path
    // (the 4: constants, the solve's numerator, its scaling, the correction),
    // and the factor 8 covers complex products (|error| <= 2 sqrt 2 u |x||y|)
    // and gamma_d = d u / (1 - d u) for d u <= 1/2.
    void check_order(std::size_t j) const {
        const Model& m = graph_.model();
        double gamma = 0;
        if constexpr (floating) {
            const double H = static_cast<double>(std::max(1, m.max_written_harmonic())) * static_cast<double>(j + 1);
            const double M = std::max(static_cast<double>(widest_sum_), static_cast<double>(j + 1) * 2.0 * (H + 1.0));
            gamma =
                8.0 * static_cast<double>(rounding_depth_ + 4) * static_cast<double>(j + 1) * M * unit_roundoff(ring_);
        }
        auto nonzero = [&](const Elem& value, double size) {
            if constexpr (floating) {
                return magnitude(value) > gamma * size;
            } else {
                if (Ring::is_zero(value)) return false;
                // The symbolic ring holds a transcendental constant (sin(1))
                // as a variable: a nonzero polynomial in it may still be 0.
                const GiNaC::ex x = Ring::to_ex(value);
                return is_rational_expression(x) ||
                       !proved_zero(x, {}, "the order-" + std::to_string(j) + " residual of the model");
            }
        };
        for (std::size_t i = 0; i < graph_.equations().size(); ++i) {
            const Poly& e = equation(i, j);
            for (std::size_t k = 0; k < e.size(); ++k) {
                if (!wanted(j, k)) continue;
                const double size = floating ? majorant().coefficient(graph_.equations()[i], j)[k] : 0.0;
                if (!nonzero(e[k], size)) continue;
                const std::string at = m.source() + ":" + std::to_string(m.equation_line(i)) + ": ";
                if (j > 0 && resonant_harmonic(k)) unsolvable(i, j, k, e[k]);
                if (j == 0)
                    throw EngineError(at + "the zero-order values do not solve this equation (its order-0 value is " +
                                      m.user_string(zero_order_value(e)) + ", not 0)");
                std::ostringstream msg;
                msg << at << "equation " << (i + 1) << " does not vanish at order " << j << ", harmonic " << k;
                if (floating) msg << " (residual " << magnitude(e[k]) << ", bound " << gamma * size << ")";
                throw InternalError(msg.str());
            }
        }
        for (const auto& t : m.tunings()) {
            const Poly& o = output(t.output, j);
            for (std::size_t k = static_cast<std::size_t>(t.min_harmonic); k < o.size(); ++k) {
                if (!wanted(j, k)) continue;
                const double size = floating ? majorant().coefficient(graph_.output(t.output), j)[k] : 0.0;
                if (nonzero(o[k], size))
                    throw InternalError("tuning of " + t.function + " leaves harmonic " + std::to_string(k) + " of " +
                                        t.output + " at order " + std::to_string(j));
            }
        }
    }

    // --- Resonance (Lindstedt-Poincare; docs/engine.md, "Resonance") ---
    //
    // The resonant harmonics are those the normalizations name; at each
    // L(k) must vanish (every equation's harmonic-k component is then left
    // to the solvability conditions). The real conditions are the cos and
    // sin parts of every row at every resonant k (only cos at k = 0). The
    // unknowns of order j are
    //   the coefficient c_j of each constant with a given zero order,
    //   c_(j-1) of each constant without one (it enters with a factor of the
    //   small parameter),
    //   the kernel components of order j - 1 that no normalization fixes
    //   (from order 2 on: those of order 0 are the model's, checked at order 1).
    // Their effects on the conditions are measured on copies of the
    // evaluation (the conditions are linear in them: below), at orders 1, 2
    // and 3; from order 3 on the effect of each is the same at every order
    // (c_j through dE/dc at order 0, c_(j-1) and the kernel of order j-1
    // through dE/dc and dE/dx at order 1, which orders 0 and 1 fix), so the
    // matrix measured at order 3 serves every later order. At orders 1 and 2
    // a term quadratic in the unknowns could enter; the exact check of every
    // order (check_order) then finds the conditions unmet, as for any other
    // violated assumption, and the model is refused.
    struct Condition {
        std::size_t row;  // a row of L(k): an equation, then the tuned outputs
        std::size_t k;
        bool sine;
    };
    struct Unknown {
        std::size_t series;  // index into functions_ (functions, then constants)
        std::size_t k;
        bool sine;
        int delay;  // the coefficient solved at order j is that of order j - delay
        std::string name;
    };

    bool resonant_harmonic(std::size_t k) const { return resonant_.count(k) > 0; }

    // Exact rings: whether a minor of the solvability conditions vanishes, as
    // a proof (the symbolic ring holds sin(1) as a variable: a nonzero
    // polynomial in it may still be 0).
    bool solvability_zero(const Elem& x, std::size_t j) const {
        if (Ring::is_zero(x)) return true;
        const GiNaC::ex e = Ring::to_ex(x);
        return !is_rational_expression(e) &&
               proved_zero(e, {}, "a minor of the solvability conditions at order " + std::to_string(j));
    }

    std::string describe(std::size_t series, std::size_t k, bool sine) const {
        const Model& m = graph_.model();
        if (series >= m.functions().size()) return "constant " + m.constants()[series - m.functions().size()].name;
        const std::string trig = k == 0 ? "mean" : std::string(sine ? "sin(" : "cos(") +
                                                       (k == 1 ? "" : std::to_string(k) + "*") + "tau) component";
        return "the " + trig + " of " + m.functions()[series].name;
    }
    std::string list(const std::vector<Unknown>& u) const {
        std::string out;
        for (std::size_t i = 0; i < u.size(); ++i) out += (i ? ", " : "") + u[i].name;
        return out;
    }

    void setup_resonance() {
        const Model& m = graph_.model();
        for (const Normalization& n : m.normalizations()) resonant_.insert(static_cast<std::size_t>(n.harmonic));
        if (resonant_.empty())
            throw EngineError(m.source() + ": constant " + m.constants().front().name +
                              ": no 'normalize' statement names a resonant harmonic, so no solvability condition "
                              "can fix the constants");
        std::vector<Unknown> kernel;
        for (std::size_t k : resonant_) {
            const int kk = static_cast<int>(k);
            const GiNaC::matrix L = operator_.matrix(kk);
            for (unsigned r = 0; r < L.rows(); ++r)
                for (unsigned c = 0; c < L.cols(); ++c) {
                    // A proof at the exact point in every ring (series/zero_test.h).
                    const GiNaC::ex entry = L(r, c).subs(ring_.values());
                    const bool zero = proved_zero(entry, {}, "an entry of L(" + std::to_string(k) + ") at this parameter point");
                    if (!zero)
                        throw EngineError(m.source() + ": normalize: harmonic " + std::to_string(k) +
                                          " is not resonant: the zero-order operator L(" + std::to_string(k) +
                                          ") has the entry " + m.user_string(L(r, c)) +
                                          " (a normalization fixes a kernel component, which exists only where "
                                          "L(k) = 0)");
                }
            const OperatorLayout layout = operator_.layout(kk);
            for (std::size_t r = 0; r < L.rows(); ++r) {
                conditions_.push_back({r, k, false});
                if (k > 0) conditions_.push_back({r, k, true});
            }
            for (int f : layout.columns)
                for (bool sine : {false, true}) {
                    if (k == 0 && sine) continue;
                    bool fixed = false;
                    for (const Normalization& n : m.normalizations())
                        fixed = fixed || (m.function_index(n.function) == f && static_cast<std::size_t>(n.harmonic) == k &&
                                          n.sine == sine);
                    if (!fixed)
                        kernel.push_back({static_cast<std::size_t>(f), k, sine, 1,
                                          describe(static_cast<std::size_t>(f), k, sine)});
                }
        }
        for (const Normalization& n : m.normalizations()) {
            const int f = m.function_index(n.function);
            const auto cols = operator_.layout(n.harmonic).columns;
            if (std::find(cols.begin(), cols.end(), f) == cols.end())
                throw InternalError("normalized function is not a column of L(k)");
        }
        for (std::size_t c = 0; c < m.constants().size(); ++c) {
            const std::size_t series = m.functions().size() + c;
            const int delay = m.constants()[c].zero_order_given ? 0 : 1;
            first_unknowns_.push_back({series, 0, false, delay, describe(series, 0, false)});
        }
        later_unknowns_ = first_unknowns_;
        later_unknowns_.insert(later_unknowns_.end(), kernel.begin(), kernel.end());
        const std::size_t rows = conditions_.size(), n = later_unknowns_.size();
        std::string harmonics;
        for (std::size_t k : resonant_) harmonics += (harmonics.empty() ? "" : ", ") + std::to_string(k);
        const std::string count = std::to_string(rows) + " solvability condition" + (rows == 1 ? "" : "s") +
                                  " (harmonic" + (resonant_.size() == 1 ? " " : "s ") + harmonics + ") for " +
                                  std::to_string(n) + " unknown" + (n == 1 ? "" : "s") + " (" +
                                  list(later_unknowns_) + ")";
        if (n > rows)
            throw EngineError(m.source() + ": normalizations missing: " + count + ": add 'normalize' statements");
        // Fewer unknowns than conditions is allowed: a symmetry can make some
        // conditions hold identically (the sin(tau) conditions of a
        // conservative oscillator); the conditions left over are checked at
        // every order, and unmet ones refuse the model (unsolvable).
    }

    // The real condition values of order j from an evaluation.
    std::vector<Elem> condition_values(const GraphEvaluator<Ring>& ev, std::size_t j) const {
        const auto i = ring_.constant(GiNaC::I);
        std::vector<Elem> out;
        for (const Condition& c : conditions_) {
            const OperatorLayout layout = operator_.layout(static_cast<int>(c.k));
            const std::size_t eqs = graph_.equations().size();
            const int node =
                c.row < eqs ? graph_.equations()[c.row] : graph_.output(layout.tuned_outputs[c.row - eqs]);
            const Poly& p = ev.coefficient(node, j);
            const Elem x = c.k < p.size() ? p[c.k] : Ring::zero();
            out.push_back(Ring::real_part_times2(c.sine ? i * x : x));
        }
        return out;
    }

    // X_k of a real value u of component (k, sine): cos -> u/2, sin -> -i u/2, mean -> u.
    Elem harmonic_of(const Elem& u, std::size_t k, bool sine) const {
        if (k == 0) return u;
        return u * ring_.constant(sine ? -GiNaC::I / 2 : GiNaC::ex(1) / 2);
    }

    // Re-evaluates order j after the coefficients of order j - 1 (and j)
    // changed by delta: order j - 1 changes linearly (GraphEvaluator::correct;
    // order 0 is evaluated again), order j is evaluated again.
    template <class Evaluator, class Series>
    static void reevaluate(Evaluator& ev, std::size_t j, const Series& functions, const Series& delta) {
        if (j == 1)
            ev.evaluate(0, functions);
        else
            ev.correct(j - 1, delta);
        ev.evaluate(j, functions);
    }

    // The effect of each unknown on the conditions at order j (j = 1, 2, 3).
    std::vector<std::vector<Elem>> measure(std::size_t j, const std::vector<Unknown>& unknowns) const {
        const std::vector<Elem> base = condition_values(evaluator_, j);
        std::vector<std::vector<Elem>> columns;
        for (const Unknown& u : unknowns) {
            auto functions = functions_;
            typename GraphEvaluator<Ring>::FunctionSeries delta(functions_.size(), std::vector<Poly>(j + 1));
            const std::size_t slot = j - static_cast<std::size_t>(u.delay);
            const Elem unit = harmonic_of(ring_.rational(1, 1), u.k, u.sine);
            functions[u.series][slot].grow_to(u.k) = functions[u.series][slot][u.k] + unit;
            delta[u.series][slot].grow_to(u.k) = unit;
            GraphEvaluator<Ring> probe = evaluator_;
            if (slot == j)
                probe.evaluate(j, functions);
            else
                reevaluate(probe, j, functions, delta);
            const std::vector<Elem> moved = condition_values(probe, j);
            columns.emplace_back();
            for (std::size_t r = 0; r < base.size(); ++r) columns.back().push_back(Ring::reduce(moved[r] - base[r]));
        }
        return columns;
    }

    void solve_solvability(std::size_t j) {
        const Model& m = graph_.model();
        const std::vector<Unknown>& unknowns = j == 1 ? first_unknowns_ : later_unknowns_;
        if (j <= 3) {
            std::optional<SolvabilityInverse<Ring>> inverse;
            if constexpr (floating) {
                // The rows (and that their minor is nonzero) are decided by an
                // exact run at the same point (use_exact_solvability).
                const auto rows = exact_rows_.find(j);
                if (rows == exact_rows_.end())
                    throw EngineError(m.source() +
                                      ": a resonant model's solvability conditions are decided exactly, which a point "
                                      "with an irrational constant (sqrt(2)) does not allow: choose rational values");
                inverse = invert_solvability_rows(ring_, measure(j, unknowns), rows->second, unit_roundoff(ring_),
                                                  [](const Elem& x) { return magnitude(x); });
                if (!inverse)
                    throw NumericFailure(m.source() + ": the floating ring is too short for the solvability "
                                         "conditions at order " + std::to_string(j) +
                                         ": their minor is not 0 (proved exactly) but below its rounding error at " +
                                         precision_name() + "; use more --digits");
            } else {
                inverse = invert_solvability(ring_, measure(j, unknowns), conditions_.size(),
                                             [&](const Elem& x) { return solvability_zero(x, j); });
                if (inverse) chosen_rows_[j] = inverse->rows;
            }
            if (!inverse)
                throw EngineError(m.source() + ": the solvability conditions at order " + std::to_string(j) +
                                  " do not determine " + list(unknowns) +
                                  " (their matrix is singular: these unknowns do not enter the resonant harmonics "
                                  "independently)");
            inverse_ = std::move(*inverse);
        }
        if (unknowns.empty()) return;
        const std::vector<Elem> R = condition_values(evaluator_, j);
        std::vector<double> R_magnitude;
        if constexpr (floating) {
            for (const Condition& c : conditions_) {
                const std::size_t eqs = graph_.equations().size();
                const OperatorLayout layout = operator_.layout(static_cast<int>(c.k));
                const int node =
                    c.row < eqs ? graph_.equations()[c.row] : graph_.output(layout.tuned_outputs[c.row - eqs]);
                const auto& p = majorant().coefficient(node, j);
                R_magnitude.push_back(2.0 * (c.k < p.size() ? p[c.k] : 0.0));
            }
        }
        typename GraphEvaluator<Ring>::FunctionSeries delta(functions_.size(), std::vector<Poly>(j + 1));
        typename GraphEvaluator<MagnitudeRing>::FunctionSeries magnitude_delta(
            functions_.size(), std::vector<TrigPoly<MagnitudeRing>>(j + 1));
        bool lower = false, changed = false;
        for (std::size_t u = 0; u < unknowns.size(); ++u) {
            Elem value = Ring::zero();
            double bound = 0;
            for (std::size_t r = 0; r < inverse_.rows.size(); ++r) {
                const std::size_t row = inverse_.rows[r];
                if (!Ring::is_zero(R[row]) && !Ring::is_zero(inverse_.S[u][r])) value = value + inverse_.S[u][r] * R[row];
                if constexpr (floating) bound += magnitude(inverse_.S[u][r]) * R_magnitude[row];
            }
            if (Ring::is_zero(value)) continue;
            const Unknown& x = unknowns[u];
            const std::size_t slot = j - static_cast<std::size_t>(x.delay);
            const Elem h = Ring::reduce(harmonic_of(Ring::reduce(value), x.k, x.sine));
            functions_[x.series][slot].grow_to(x.k) = functions_[x.series][slot][x.k] + h;
            delta[x.series][slot].grow_to(x.k) = h;
            if constexpr (floating) {
                const double mag = std::max(magnitude(h), bound);
                magnitudes_[x.series][slot].grow_to(x.k) = magnitudes_[x.series][slot][x.k] + mag;
                magnitude_delta[x.series][slot].grow_to(x.k) = mag;
            }
            lower = lower || slot < j;
            changed = true;
        }
        if (!changed) return;
        for (auto& f : functions_) f[j].trim(), f[j - 1].trim();
        if (lower) {
            reevaluate(evaluator_, j, functions_, delta);
            if constexpr (floating) reevaluate(majorant(), j, magnitudes_, magnitude_delta);
            if (j == 1) check_order(0);  // a constant without a zero order must not enter order 0
        } else {
            evaluator_.correct(j, delta);
            if constexpr (floating) majorant().correct(j, magnitude_delta);
        }
    }

    // A condition that the solve leaves unmet: at order 1 the model's
    // zero-order values (an amplitude, a kernel component, a constant) are
    // wrong; later, the conditions contradict each other.
    [[noreturn]] void unsolvable(std::size_t i, std::size_t j, std::size_t k, const Elem& x) const {
        const Model& m = graph_.model();
        const auto im = ring_.constant(GiNaC::I);
        const GiNaC::ex cos_part = Ring::to_ex(Ring::real_part_times2(x));
        const GiNaC::ex sin_part = Ring::to_ex(Ring::real_part_times2(im * x));
        std::string what;
        const bool cos_nonzero = floating ? magnitude(Ring::real_part_times2(x)) > magnitude(Ring::real_part_times2(im * x))
                                          : !Ring::is_zero(Ring::real_part_times2(x));
        const GiNaC::ex value = k == 0 ? cos_part / 2 : cos_nonzero ? cos_part : sin_part;
        const std::string component = k == 0 ? "mean" : std::string(cos_nonzero ? "cos(" : "sin(") +
                                                          (k == 1 ? "" : std::to_string(k) + "*") + "tau) component";
        const std::string at = m.source() + ":" + std::to_string(m.equation_line(i)) + ": ";
        if (j == 1)
            throw EngineError(at + "the zero-order values do not satisfy the solvability condition at order 1: the " +
                              component + " of equation " + std::to_string(i + 1) + " is " + m.user_string(value) +
                              ", not 0 (a wrong zero-order amplitude or constant?)");
        throw EngineError(at + "inconsistent solvability conditions at order " + std::to_string(j) + ": the " +
                          component + " of equation " + std::to_string(i + 1) + " is " + m.user_string(value) +
                          " after the unknowns are solved, not 0 (the conditions are not linear in them, or "
                          "contradict each other)");
    }

    bool wanted(std::size_t j, std::size_t k) const {
        if (!means_rate_) return true;
        return static_cast<long>(j) <= means_order_ &&
               static_cast<long>(k) <= *means_rate_ * (means_order_ - static_cast<long>(j));
    }

    // The order-0 value of a residual as an expression (for messages).
    GiNaC::ex zero_order_value(const Poly& p) const {
        GiNaC::ex sum = 0;
        const GiNaC::symbol tau = graph_.model().tau();
        for (std::size_t k = 0; k < p.size(); ++k) {
            if (Ring::is_zero(p[k])) continue;
            const GiNaC::ex x = Ring::to_ex(p[k]);
            if (k == 0)
                sum += GiNaC::real_part(x);
            else
                sum += 2 * GiNaC::real_part(x) * cos(static_cast<int>(k) * tau) -
                       2 * GiNaC::imag_part(x) * sin(static_cast<int>(k) * tau);
        }
        return sum;
    }

    struct Solver {
        std::vector<std::vector<Elem>> numerator;
        Elem inverse_denominator;
        // Floating rings: |adj(L)| entries and kappa/|det|, kappa =
        // prod_r ||row_r(L)||_1 / |det| >= 1 (Hadamard), which bounds the
        // relative rounding of det and adj against their magnitudes.
        std::vector<std::vector<double>> numerator_magnitude;
        double magnitude_scale = 0;
    };

    const Solver& solver(int k) {
        auto it = solvers_.find(k);
        if (it != solvers_.end()) return it->second;
        if constexpr (!Ring::exact) return solvers_.emplace(k, numeric_solver(k)).first->second;
        if (determinant_vanishes(k)) singular(k, operator_.determinant(k));
        const HarmonicOperator::Inverse inv = operator_.inverse(k);
        Solver s;
        s.inverse_denominator = ring_.constant(1 / inv.denominator);
        for (unsigned c = 0; c < inv.numerator.rows(); ++c) {
            s.numerator.emplace_back();
            for (unsigned r = 0; r < inv.numerator.cols(); ++r)
                s.numerator.back().push_back(ring_.constant(inv.numerator(c, r)));
        }
        return solvers_.emplace(k, std::move(s)).first->second;
    }

    // Floating rings: L(k) evaluated entry by entry, inverted as adj(L)/det
    // in the ring (the exact rings keep the symbolic closed form, which the
    // floating ones would only round; this skips a symbolic 3x3 inverse and
    // its normalization per harmonic, ~10% of a K = 200 run). L(k) is
    // singular when det L(k) = 0 is proved at the exact point; a nonzero
    // determinant with |det| <= 64 n u prod_r ||row_r||_1 (the size of the
    // rounding error of a determinant that is zero) is a precision too low
    // for this harmonic, not a resonance of the model.
    Solver numeric_solver(int k) const {
        if (determinant_vanishes(k)) singular(k, operator_.determinant(k));
        const GiNaC::matrix Lk = operator_.matrix(k);
        const std::size_t n = Lk.rows();
        SquareMatrix<Elem> L(n, std::vector<Elem>(n));
        double hadamard = 1;
        for (std::size_t r = 0; r < n; ++r) {
            double row = 0;
            for (std::size_t c = 0; c < n; ++c) {
                L[r][c] = ring_.constant(Lk(static_cast<unsigned>(r), static_cast<unsigned>(c)));
                row += magnitude(L[r][c]);
            }
            hadamard *= row;
        }
        const Elem det = determinant(L, Ring::zero());
        const double size = magnitude(det);
        if (Ring::is_zero(det) || size <= 64.0 * static_cast<double>(n) * unit_roundoff(ring_) * hadamard) {
            // det L(k) is not 0 (proved above), but this ring cannot tell it from 0.
            throw NumericFailure(graph_.model().source() + ": the floating ring is too short for harmonic " +
                                 std::to_string(k) + ": det L(" + std::to_string(k) +
                                 ") is not 0 (proved exactly) but below its rounding error at " + precision_name() +
                                 "; use more --digits");
        }
        Solver s;
        s.inverse_denominator = ring_.constant(1 / Ring::to_ex(det));
        s.numerator = adjugate(L, Ring::zero(), ring_.rational(1, 1));
        s.numerator_magnitude.assign(n, std::vector<double>(n));
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t c = 0; c < n; ++c) s.numerator_magnitude[i][c] = magnitude(s.numerator[i][c]);
        s.magnitude_scale = std::max(1.0, hadamard / size) / size;
        return s;
    }

    std::string precision_name() const {
        if constexpr (std::is_same_v<Elem, cln::cl_N>)
            return std::to_string(ring_.digits()) + " digits";
        else
            return "double precision";
    }

    // Nodes on the longest path from an input to a root, and the widest sum.
    int longest_path() {
        const auto& nodes = graph_.nodes();
        std::vector<int> depth(nodes.size(), 1);
        int longest = 1;
        for (std::size_t i = 0; i < nodes.size(); ++i) {
            for (int a : nodes[i].args) depth[i] = std::max(depth[i], depth[static_cast<std::size_t>(a)] + 1);
            if (nodes[i].partner >= 0 && static_cast<std::size_t>(nodes[i].partner) < i)
                depth[i] = std::max(depth[i], depth[static_cast<std::size_t>(nodes[i].partner)] + 1);
            widest_sum_ = std::max(widest_sum_, nodes[i].args.size());
            longest = std::max(longest, depth[i]);
        }
        return longest;
    }

    const ExpressionGraph& graph_;
    Ring ring_;
    HarmonicOperator operator_;
    GraphEvaluator<Ring> evaluator_;
    typename GraphEvaluator<Ring>::FunctionSeries functions_;
    // Floating rings: the magnitudes of the same computation (MagnitudeRing).
    MagnitudeRing magnitude_ring_;
    std::optional<GraphEvaluator<MagnitudeRing>> magnitude_evaluator_;
    typename GraphEvaluator<MagnitudeRing>::FunctionSeries magnitudes_;
    int rounding_depth_ = 0;
    std::size_t widest_sum_ = 0;
    std::map<std::size_t, std::vector<bool>> ansatz_mask_;
    std::map<int, Solver> solvers_;
    // Resonance: the resonant harmonics, the conditions, the unknowns of
    // order 1 and of the later orders, and the current -A^{-1}.
    std::set<std::size_t> resonant_;
    std::vector<Condition> conditions_;
    std::vector<Unknown> first_unknowns_, later_unknowns_;
    SolvabilityInverse<Ring> inverse_;
    std::map<std::size_t, std::vector<std::size_t>> chosen_rows_, exact_rows_;
    std::set<int> checked_;
    long order_ = -1;
    std::optional<long> means_rate_;  // want_means_only: R and K
    long means_order_ = 0;
    std::function<void(Elem&, std::size_t, std::size_t)> on_solved_;
};

}  // namespace bristlebot
