#include "check/residual_check.h"

#include "engine/expression_graph.h"
#include "series/scoped_digits.h"
#include "series/zero_test.h"

#include <cmath>
#include <sstream>

namespace bristlebot {

using namespace GiNaC;

namespace {

// sum_j small^j x_j(tau) with e^{ik tau} = z^k.
ex laurent(const std::vector<HarmonicList>& orders, const symbol& small, const symbol& z, std::size_t K) {
    ex sum = 0;
    for (std::size_t j = 0; j <= K && j < orders.size(); ++j)
        for (const Harmonic& h : orders[j]) {
            const ex zk = pow(z, h.k), zmk = pow(z, -h.k);
            const ex term = h.k == 0 ? h.cos : h.cos * (zk + zmk) / 2 + h.sin * (zk - zmk) / (2 * I);
            sum += pow(small, static_cast<int>(j)) * term;
        }
    return sum;
}

ex d_dtau(const ex& e, const symbol& z) { return expand(I * z * e.diff(z)); }

// Polynomial arithmetic in the small parameter, truncated after order K.
// (GiNaC's own series() drops terms of products whose factors start at
// positive order, as seen on this model at order 6, so it is not used.)
class Truncated {
public:
    Truncated(const symbol& small, std::size_t K) : small_(small), K_(static_cast<int>(K)) {}

    ex operator()(const ex& e) const {
        if (is_a<add>(e)) {
            ex sum = 0;
            for (const ex& t : e) sum += (*this)(t);
            return cut(sum);
        }
        if (is_a<mul>(e)) {
            ex prod = 1;
            for (const ex& f : e) prod = cut(prod * (*this)(f));
            return prod;
        }
        if (is_a<power>(e) && is_a<numeric>(e.op(1)) && ex_to<numeric>(e.op(1)).is_pos_integer()) {
            const ex base = (*this)(e.op(0));
            ex prod = 1;
            for (long i = 0; i < ex_to<numeric>(e.op(1)).to_long(); ++i) prod = cut(prod * base);
            return prod;
        }
        const bool elementary =
            is_ex_the_function(e, sin) || is_ex_the_function(e, cos) || is_ex_the_function(e, exp) ||
            is_ex_the_function(e, log) || is_ex_the_function(e, tan) || is_ex_the_function(e, atan) ||
            is_ex_the_function(e, sinh) || is_ex_the_function(e, cosh) || is_ex_the_function(e, tanh);
        if (is_a<power>(e) || elementary) {
            // f(x0 + s) = sum_n f^(n)(x0) s^n / n!, s = x - x0 = O(small): K
            // terms suffice. The derivatives are GiNaC's, of f(t) at t = x0.
            const ex x = (*this)(e.op(0));
            const ex x0 = x.subs(small_ == 0);
            const ex s = expand(x - x0);
            const symbol t("t");
            // The same function of t (its one argument replaced).
            ex f = is_a<power>(e) ? pow(t, e.op(1)) : e.subs(e.op(0) == t);
            if (s.is_zero()) return f.subs(t == x0);
            ex sum = 0, power = 1;
            numeric factorial = 1;
            for (int n = 0; n <= K_; ++n) {
                if (n > 0) {
                    power = cut(power * s);
                    factorial *= n;
                    f = f.diff(t);
                }
                sum += f.subs(t == x0) / factorial * power;
            }
            return cut(sum);
        }
        return e;
    }

private:
    ex cut(const ex& e) const {
        const ex x = expand(e);
        ex out = 0;
        for (int i = 0; i <= K_; ++i) out += x.coeff(small_, i) * pow(small_, i);
        return out;
    }
    const symbol& small_;
    int K_;
};

}  // namespace

ResidualReport check_residual(const Derivation& d) {
    const Model& m = *d.model;
    const ExpressionGraph graph(m);
    const symbol z("z");
    const std::size_t K = static_cast<std::size_t>(d.order);
    exmap series_of;
    for (const auto& f : m.functions()) {
        ex x = laurent(d.series.at(f.name), m.small(), z, K);
        for (int deriv = 0; deriv <= std::max(2, m.max_derivative(f.name)); ++deriv) {
            series_of[m.derivative_symbol(f.name, deriv)] = x;
            x = d_dtau(x, z);
        }
    }
    for (const auto& c : m.constants()) {
        ex x = 0;
        const auto& coefficients = d.constants.at(c.name);
        for (std::size_t j = 0; j <= K && j < coefficients.size(); ++j)
            x += coefficients[j] * pow(m.small(), static_cast<int>(j));
        series_of[c.symbol] = x;
    }
    // Exact rings: every coefficient must vanish exactly. Floating rings (the
    // engine checks each order against a sound rounding bound itself): a
    // residual counts as zero when it is below tol * (1 + the largest
    // coefficient of the series), tol = 2^-30 in double, 10^(10 - digits)
    // with CLN floats, a loose bound that still catches any wrong term.
    const bool floating = d.ring.rfind("complex<double>", 0) == 0 || d.ring.rfind("cln-float", 0) == 0;
    double tolerance = 0;
    long digits = ScopedDigits::for_double;
    if (floating) {
        double largest = 0;
        for (const auto& [name, orders] : d.series)
            for (const auto& list : orders)
                for (const Harmonic& h : list)
                    for (const ex& c : {h.cos, h.sin}) {
                        const ex v = c.evalf();
                        if (is_a<numeric>(v)) largest = std::max(largest, abs(ex_to<numeric>(v)).to_double());
                    }
        double tol = std::ldexp(1.0, -30);
        if (d.ring.rfind("cln-float(", 0) == 0) {
            tol = std::max(std::pow(10.0, 10.0 - std::stod(d.ring.substr(10))), 1e-300);
            // The residual's constants (sin(1)) evaluated beyond the ring's digits.
            digits = std::max<long>(digits, std::stol(d.ring.substr(10)) + 10);
        }
        tolerance = tol * (1 + largest);
    }
    const ScopedDigits precision(digits);
    auto is_zero = [&](const ex& c) {
        // A proof (series/zero_test.h): exact where the coefficient is
        // rational, an identity or a rigorous enclosure where it holds
        // sin(1) and the like; undecidable ones are refused.
        if (!floating) return proved_zero(c, {}, "a residual coefficient");
        const ex v = c.evalf();
        return is_a<numeric>(v) && abs(ex_to<numeric>(v)).to_double() <= tolerance;
    };
    ResidualReport report;
    auto check = [&](const ex& model_expr, const std::string& what, int min_harmonic) {
        if (!report.ok) return;
        // Explicit forcing harmonics sin(k tau), cos(k tau) in terms of z as well.
        exmap harmonics;
        harmonics[sin(m.tau())] = (z - pow(z, -1)) / (2 * I);
        harmonics[cos(m.tau())] = (z + pow(z, -1)) / 2;
        harmonics[sin(wild(0) * m.tau())] = (pow(z, wild(0)) - pow(z, -wild(0))) / (2 * I);
        harmonics[cos(wild(0) * m.tau())] = (pow(z, wild(0)) + pow(z, -wild(0))) / 2;
        const ex e = model_expr.subs(harmonics, subs_options::algebraic).subs(d.point.substitutions()).subs(series_of);
        const ex s = Truncated(m.small(), K)(e);
        for (std::size_t j = 0; j <= K; ++j) {
            const ex c = expand(s.coeff(m.small(), static_cast<int>(j)));
            ++report.checked_orders;
            const int top = c.degree(z), bottom = c.ldegree(z);
            for (int k = bottom; k <= top; ++k) {
                if (std::abs(k) < min_harmonic) continue;
                if (!is_zero(c.coeff(z, k))) {
                    std::ostringstream msg;
                    msg << what << " has a nonzero coefficient at order " << j << ", harmonic " << k << ": "
                        << normal(c.coeff(z, k));
                    report.ok = false;
                    report.failure = msg.str();
                    return;
                }
            }
        }
    };
    for (std::size_t i = 0; i < m.equations().size(); ++i)
        check(graph.equation_expression(i), "equation " + std::to_string(i + 1), 0);
    for (const auto& t : m.tunings())
        check(graph.output_expression(t.output), "tuned output " + t.output, t.min_harmonic);
    return report;
}

}  // namespace bristlebot
