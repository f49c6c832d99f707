#include "engine/derivation.h"
#include "model/canonical_print.h"
#include "series/irrational_constant.h"

#include "series/scoped_digits.h"

#include "engine/derived_quantities.h"
#include "engine/perturbation_engine.h"
#include "series/coefficient_text.h"
#include "series/polynomial.h"
#include "solve/harmonic_operator.h"
#include "series/rings.h"
#include "series/zero_test.h"

#include <chrono>
#include <cmath>
#include <complex>
#include <set>
#include <optional>
#include <sstream>

namespace bristlebot {

using namespace GiNaC;

namespace {

// A reported coefficient: the symbolic ring holds transcendental constants
// (sin(1)) as variables, so a coefficient that is a nonzero polynomial in
// them may still be 0; that is decided as a proof (series/zero_test.h).
template <class Ring>
ex reported(const ex& x) {
    if (!Ring::exact || is_rational_expression(x)) return x;  // (floating rings: a float is not a proof either way)
    return proved_zero(x, {}, "a coefficient of the series") ? ex(0) : x;
}

template <class Ring>
HarmonicList harmonics(const Ring& ring, const TrigPoly<Ring>& p) {
    HarmonicList out;
    const auto i = ring.constant(I);
    for (std::size_t k = 0; k < p.size(); ++k) {
        if (Ring::is_zero(p[k])) continue;
        if (k == 0) {
            const ex mean = reported<Ring>(Ring::to_ex(Ring::real_part_times2(p[0]) * ring.rational(1, 2)));
            if (!mean.is_zero()) out.push_back({0, mean, 0});
        } else {
            // X_k = (cos_k - i sin_k)/2
            const ex c = reported<Ring>(Ring::to_ex(Ring::real_part_times2(p[k])));
            const ex s = reported<Ring>(Ring::to_ex(Ring::real_part_times2(i * p[k])));
            if (!c.is_zero() || !s.is_zero()) out.push_back({static_cast<int>(k), c, s});
        }
    }
    return out;
}

// The same harmonics as harmonics(), as canonical texts written from the
// symbolic ring's FLINT form where CoefficientText can (else through GiNaC,
// coefficient by coefficient).
std::vector<HarmonicText> harmonic_texts(const SymbolicRing& ring, const TrigPoly<SymbolicRing>& p,
                                         CoefficientText& writer) {
    using Ring = SymbolicRing;
    const auto text = [&](const Ring::Elem& x) {
        if (auto t = writer.text(x)) return std::move(*t);
        return canonical_string(reported<Ring>(Ring::to_ex(x)));
    };
    std::vector<HarmonicText> out;
    const auto i = ring.constant(I);
    for (std::size_t k = 0; k < p.size(); ++k) {
        if (Ring::is_zero(p[k])) continue;
        if (k == 0) {
            std::string mean = text(Ring::real_part_times2(p[0]) * ring.rational(1, 2));
            if (mean != "0") out.push_back({0, std::move(mean), "0"});
        } else {
            std::string c = text(Ring::real_part_times2(p[k]));
            std::string s = text(Ring::real_part_times2(i * p[k]));
            if (c != "0" || s != "0") out.push_back({static_cast<int>(k), std::move(c), std::move(s)});
        }
    }
    return out;
}

// Every function's and output's coefficients, kept in the ring (with a copy
// of the ring, which owns their denominator basis) and converted to GiNaC
// when the table is first read.
// The engine's function series are moved out (collect_series is the last
// reader of the engine): the table does not hold a second copy of them.
template <class Ring>
void collect_series(PerturbationEngine<Ring>& engine, Derivation& d) {
    const Model& m = *d.model;
    const std::size_t K = static_cast<std::size_t>(d.order);
    auto kept = std::make_shared<std::vector<std::pair<std::string, std::vector<TrigPoly<Ring>>>>>();
    const std::size_t functions = m.functions().size();
    kept->resize(functions + m.outputs().size());
    // The outputs first (copied: an output may read a function's series).
    for (std::size_t o = 0; o < m.outputs().size(); ++o) {
        auto& [name, orders] = (*kept)[functions + o];
        name = m.outputs()[o].name;
        for (std::size_t j = 0; j <= K; ++j) orders.push_back(engine.output(name, j));
    }
    for (std::size_t f = 0; f < functions; ++f) {
        auto& [name, orders] = (*kept)[f];
        name = m.functions()[f].name;
        for (std::size_t j = 0; j <= K; ++j) orders.push_back(engine.release_function(f, j));
    }
    for (const auto& [name, orders] : *kept) d.series_names.push_back(name);
    d.series.fill_on_first_read([kept, ring = engine.ring()](SeriesTable::Map& table) {
        for (const auto& [name, orders] : *kept) {
            auto& list = table[name];
            for (const auto& p : orders) list.push_back(harmonics(ring, p));
        }
    });
    if constexpr (std::is_same_v<Ring, SymbolicRing>) {
        d.series.texts_on_first_read([kept, ring = engine.ring()](SeriesTable::TextMap& table) {
            CoefficientText writer(ring.basis());
            for (const auto& [name, orders] : *kept) {
                auto& list = table[name];
                for (const auto& p : orders) {
                    list.push_back(harmonic_texts(ring, p, writer));
                    if (!writer.usable()) return false;
                }
            }
            return true;
        });
    }
}

// The forcing's first-harmonic amplitude r0 = (2/scale)|X_1(small)| and the
// reversion small(r0). |X_1|^2 = small^2 (p_0 + p_1 small + ...), so
// r0 = R small sqrt(1 + u(small)), R = (2/scale) sqrt(p_0).
template <class Ring>
void collect_forcing(const PerturbationEngine<Ring>& engine, Derivation& d) {
    const Model& m = *d.model;
    if (!m.forcing()) return;
    const Ring& ring = engine.ring();
    const std::size_t K = static_cast<std::size_t>(d.order);
    std::vector<typename Ring::Elem> X;  // X_1 of the forcing at orders 1..K, shifted to start at 0
    for (std::size_t j = 1; j <= K; ++j) {
        const int fi = m.function_index(*m.forcing());
        X.push_back(fi >= 0 ? engine.function(static_cast<std::size_t>(fi), j)[1] : engine.output(*m.forcing(), j)[1]);
    }
    if (X.empty()) return;  // order 0: no amplitude yet
    if (Ring::is_zero(X[0]) || reported<Ring>(Ring::to_ex(X[0])).is_zero())
        throw ModelError(m.source() + ": the forcing " + *m.forcing() +
                         " has no first harmonic at order 1, so its amplitude r0 = sum r_j " + m.small().get_name() +
                         "^j is not defined (r_1 = 0)");
    Coefficients<Ring> P(X.size(), Ring::zero());
    for (std::size_t a = 0; a < X.size(); ++a)
        for (std::size_t b = 0; a + b < X.size(); ++b) P[a + b] = P[a + b] + X[a] * Ring::conj(X[b]);
    // P_i = sum_{a+b=i} X_a conj(X_b) is real (the terms pair off as
    // conjugates): in a floating ring its imaginary part is round-off only.
    if constexpr (!Ring::exact)
        for (auto& p : P) p = Ring::real_part_times2(p) * ring.rational(1, 2);
    const auto inv_p0 = ring.constant(1 / Ring::to_ex(P[0]));
    Coefficients<Ring> u(P.size(), Ring::zero());
    for (std::size_t i = 1; i < P.size(); ++i) u[i] = P[i] * inv_p0;
    const Coefficients<Ring> s = sqrt_one_plus(ring, u);
    const ex p0 = Ring::to_ex(Ring::real_part_times2(P[0]) * ring.rational(1, 2));
    const ex R = 2 * sqrt(p0) / m.forcing_scale().subs(d.point.substitutions());
    d.forcing_amplitude.assign(K + 1, 0);
    for (std::size_t j = 1; j <= K; ++j) d.forcing_amplitude[j] = R * Ring::to_ex(s[j - 1]);
    d.rho = R;
    // First-order forcing a cos + b sin = A sin(tau - phi): b = A cos phi, a = -A sin phi.
    const ex a = Ring::to_ex(Ring::real_part_times2(X[0]));
    const ex b = Ring::to_ex(Ring::real_part_times2(ring.constant(I) * X[0]));
    d.phi = atan2(-a, b);
    // z = small*s(small) = r0/R, inverted: small = sum e_j z^j.
    Coefficients<Ring> g(K + 1, Ring::zero());
    for (std::size_t j = 1; j <= K; ++j) g[j] = s[j - 1];
    const Coefficients<Ring> e = revert_series(ring, g);
    d.eta_of_r0.assign(K + 1, 0);
    for (std::size_t j = 1; j <= K; ++j) d.eta_of_r0[j] = Ring::to_ex(e[j]) * pow(R, -static_cast<int>(j));
}

template <class Ring>
void collect_operators(const PerturbationEngine<Ring>& engine, Derivation& d) {
    const Model& m = *d.model;
    const HarmonicOperator& op = engine.harmonic_operator();
    for (int k = 0; k <= d.order; ++k) {
        matrix L = op.matrix(k);
        d.operators[k] = ex_to<matrix>(L.subs(d.point.substitutions()));
        const OperatorLayout layout = op.layout(k);
        if (layout.tuned_outputs.empty()) continue;
        // Response of the unknowns to a unit tuned harmonic with the tuning
        // rows dropped: -L_uu^{-1} L_un (complex); the paper's Theta_k acts
        // on (n^c, n^s) as [[Re g, Im g], [-Im g, Re g]] for X = (c - i s)/2.
        const unsigned nu = static_cast<unsigned>(m.equations().size());
        matrix Luu(nu, nu), Lun(nu, 1);
        for (unsigned r = 0; r < nu; ++r) {
            for (unsigned c = 0; c < nu; ++c) Luu(r, c) = L(r, c);
            Lun(r, 0) = L(r, nu);
        }
        const matrix g = Luu.inverse().mul(Lun).mul_scalar(-1);
        const ex g0 = normal(g(0, 0).subs(d.point.substitutions()));
        const ex re = normal(g0.real_part()), im = normal(g0.imag_part());
        d.tuning_response[k] = matrix(2, 2, lst{re, im, -im, re});
    }
}

// solve_to(K) one order at a time, reporting each.
template <class Engine>
void solve_reporting(Engine& engine, int K, const char* stage, const DerivationOptions& options) {
    for (int j = 0; j <= K; ++j) {
        engine.solve_to(static_cast<std::size_t>(j));
        if (options.progress) options.progress(stage, j, K);
    }
}

using SolvabilityRows = std::map<std::size_t, std::vector<std::size_t>>;

template <class Ring>
void run(const Ring& ring, Derivation& d, const DerivationOptions& options, const SolvabilityRows* rows = nullptr) {
    ExpressionGraph graph(*d.model);
    PerturbationEngine<Ring> engine(graph, ring);
    if (rows) engine.use_exact_solvability(*rows);
    solve_reporting(engine, d.order, "series", options);
    collect_forcing(engine, d);
    collect_operators(engine, d);
    const Model& m = *d.model;
    for (std::size_t c = 0; c < m.constants().size(); ++c) {
        auto& list = d.constants[m.constants()[c].name];
        for (int j = 0; j <= d.order; ++j)
            list.push_back(reported<Ring>(Ring::to_ex(
                Ring::real_part_times2(engine.constant(c, static_cast<std::size_t>(j))) * ring.rational(1, 2))));
    }
    if (m.velocity()) {
        const int v = m.function_index(*m.velocity());
        for (int j = 0; j <= d.order; ++j) {
            const auto& p = engine.function(static_cast<std::size_t>(v), static_cast<std::size_t>(j));
            d.mean_velocity.push_back(reported<Ring>(Ring::to_ex(Ring::real_part_times2(p[0]) * ring.rational(1, 2))));
        }
    }
    collect_series(engine, d);  // last: it moves the function series out of the engine
}

// The reversal parameter p, the parameter x eliminated through it, and the
// values of the others: the point of the reversal series.
exmap reversal_values(const Derivation& d, const Model& m, const symbol& p, const realsymbol& x) {
    exmap values = d.point.substitutions();
    values.erase(p);
    values[x] = m.reversal()->elimination.subs(values);
    return values;
}

// Velocity numerators/denominators with the model's relation substituted:
// the symbolic run's own mean velocities (p and x free), or a symbolic run
// in which p is free.
std::vector<std::pair<ex, ex>> velocity_for_reversal(const Derivation& d, const Model& m, const symbol& p,
                                                     const realsymbol& x, const DerivationOptions& options) {
    const exmap values = reversal_values(d, m, p, x);
    const bool reuse = d.ring == "symbolic" && !d.point.substitutions().count(p) && !d.point.substitutions().count(x);
    std::vector<std::pair<ex, ex>> out;
    if (reuse) {
        for (const ex& v : d.mean_velocity) {
            const auto [numerator, denominator] = written_quotient(v);
            out.emplace_back(expand(numerator.subs(values)), expand(denominator.subs(values)));
        }
        return out;
    }
    SymbolicRing ring(values);
    ExpressionGraph graph(m);
    PerturbationEngine<SymbolicRing> engine(graph, ring);
    engine.want_means_only(static_cast<std::size_t>(d.order));  // only the mean velocity is read
    solve_reporting(engine, d.order, "reversal", options);
    const int v = m.function_index(*m.velocity());
    for (int j = 0; j <= d.order; ++j) {
        const RationalFunction mean =
            engine.function(static_cast<std::size_t>(v), static_cast<std::size_t>(j))[0].real_part().canonical();
        out.emplace_back(mean.numerator(), expand(mean.denominator()));
    }
    return out;
}

// Taylor coefficients about p = at of every mean(w_j), at a point where all
// other parameters are rational: one derivation in the ring of truncated
// series in t = p - at. Order j needs its coefficients only through
// t^(K - j) (see reversal_series), so products of order j are truncated
// there: the high orders, where the products are many, are the cheap ones.
// Throws NotRationalAtPoint when the point is not rational.
std::vector<std::vector<ex>> velocity_taylor_at_point(const Derivation& d, const Model& m, const symbol& p,
                                                      const realsymbol& x) {
    const long K = d.order;
    const exmap point = reversal_values(d, m, p, x);
    ExpressionGraph graph(m);
    // The series variable is t = p - at. (Coefficient q of 1/D_k(p) has the
    // denominator D_k(at)^(q+1): each series carries its own scale, see
    // truncated_series.h.)
    const symbol t("t");
    exmap values = point;
    for (auto& [s, v] : values) v = v.subs(p == m.reversal()->at + t);
    values[p] = m.reversal()->at + t;
    TaylorRing ring(values, t, K + 1);
    PerturbationEngine<TaylorRing> engine(graph, ring);
    const std::size_t v = static_cast<std::size_t>(m.function_index(*m.velocity()));
    // How many coefficients order j needs. With L the leading order of the
    // velocity, P = K - L and d = omega_inv - at of valuation nu in the small
    // parameter, v_(L+i) enters omega_inv through order P only with its
    // coefficients q <= (P - i)/nu (see reversal_series). nu is the first
    // i >= 1 with v_(L+i)(at) != 0 (until then every delta_i vanishes), so it
    // is known once that order is solved; before, nu >= i is all that is
    // known. Orders up to L take every coefficient they could need (their
    // products feed every later order). For the bristle-bot the odd orders
    // vanish, nu = 2, and orders above 4 need half the coefficients.
    long leading = -1, valuation = 0;
    // The precision order i needs, as far as it is known when order j is
    // solved: before the valuation is known, that of order j bounds it.
    auto precision_at = [&](long i, long j) {
        if (leading < 0) return K - j + 1;
        const long P = K - leading;
        if (valuation == 0) {
            const long at = j - leading;
            return (P - at) / std::max<long>(at, 1) + 1;
        }
        return (P - (i - leading)) / valuation + 1;
    };
    // Only the means are wanted, and harmonic k of order j reaches them
    // first at order j + ceil(k/R): it is kept to the precision that order needs.
    const std::optional<long> rate = engine.want_means_only(static_cast<std::size_t>(K));
    long solving = 0;
    engine.on_solved([&](TruncatedSeries& value, std::size_t, std::size_t k) {
        if (!rate || *rate == 0 || k == 0) return;
        const long first_use = solving + (static_cast<long>(k) + *rate - 1) / *rate;
        value.truncate_to(std::max<long>(precision_at(first_use, solving), 1));
    });
    fmpq_t c;
    fmpq_init(c);
    for (long j = 0; j <= K; ++j) {
        solving = j;
        ring.set_precision(std::max<long>(precision_at(j, j), 2));
        engine.solve_to(static_cast<std::size_t>(j));
        const TruncatedSeries& mean = engine.function(v, static_cast<std::size_t>(j))[0];
        if (leading < 0) {
            if (!mean.is_zero()) leading = j;
        } else if (valuation == 0 && !mean.is_zero()) {
            mean.real_coefficient(c, 0);
            if (!fmpq_is_zero(c)) valuation = j - leading;
        }
    }
    std::vector<std::vector<ex>> taylor(static_cast<std::size_t>(K) + 1);
    for (long j = 0; j <= K; ++j) {
        const TruncatedSeries& mean = engine.function(v, static_cast<std::size_t>(j))[0];
        if (mean.is_zero()) continue;
        for (long q = 0; q < mean.precision() && q <= K - j + 1; ++q) {
            mean.real_coefficient(c, q);
            taylor[static_cast<std::size_t>(j)].push_back(numeric(to_cl_RA(c)));
        }
    }
    fmpq_clear(c);
    return taylor;
}

// The floating rings check the zero-order values against a bound on their
// rounding error, which large cancelling terms (10^20 (x + 1)^2 -
// 10^20 (x^2 + 2x + 1)) make as large as a wrong value's residual. Where the
// point's constants are exact (rational, or transcendental constants such as
// sin(1) that the symbolic ring holds as variables), order 0 is evaluated
// exactly first and its residual decided as a proof (series/zero_test.h).
// A constant the exact rings cannot hold (sqrt(2)) leaves the floating
// check alone, with its bound.
// A resonant model is solved exactly through order 3 (solve_to(2)): its
// solvability conditions' rank and rows are decided there as proofs, and
// the floating run takes those rows (returned; empty for a point the exact
// rings cannot hold, where the floating run of a resonant model refuses).
std::optional<SolvabilityRows> check_zero_order_exactly(const Model& m, const ParameterPoint& point) {
    try {
        ExpressionGraph graph(m);
        PerturbationEngine<SymbolicRing> engine(graph, SymbolicRing(point.numeric_substitutions()));
        engine.solve_to(m.resonant() ? 2 : 0);
        return engine.solvability_rows();
    } catch (const IrrationalConstant&) {
    }
    return std::nullopt;
}

// The floating rings' result through order min(K, 4) against the exact
// ring at the same point. The order-0 check above is exact; above it the
// floating engine bounds the rounding of each order's residual only, so a
// model whose large terms cancel (1e20 (x + 1)^2 - 1e20 (x^2 + 2x + 1))
// printed mean(x_2) = 0 for -1/60, with exit 0. The low orders are where
// such cancellation enters (every term of the model contributes by order
// 2-4), and the exact ring reaches them in milliseconds. A point the exact
// ring cannot take (sqrt(3) as a constant) is not checked this way.
void check_low_orders_exactly(const Model& m, const ParameterPoint& point, const Derivation& floating,
                              const DerivationOptions& options) {
    const int K = std::min(options.order, 4);
    if (K < 1) return;
    Derivation exact;
    exact.model = floating.model;
    exact.point = point;
    exact.order = K;
    DerivationOptions low;
    low.order = K;
    low.ring = RingKind::Symbolic;
    low.reversal = false;
    try {
        run(SymbolicRing(point.numeric_substitutions()), exact, low);
    } catch (const IrrationalConstant&) {
        return;
    } catch (const UndecidedZero&) {
        return;
    } catch (const NotRationalAtPoint&) {
        return;
    }
    const ScopedDigits precision(ScopedDigits::for_double);
    auto value = [](const ex& e) -> std::complex<double> {
        if (!is_rational_expression(e))
            if (const std::optional<std::complex<double>> c = certified_double(e)) return *c;
        const ex v = e.evalf();
        if (!is_a<numeric>(v)) return {std::nan(""), 0.0};
        return {ex_to<numeric>(v).real().to_double(), ex_to<numeric>(v).imag().to_double()};
    };
    double scale = 0;  // the largest exact coefficient through order j
    for (int j = 1; j <= K; ++j) {
        struct Worst {
            double difference = -1;
            std::string where;
            std::complex<double> got, want;
        } worst;
        for (const auto& [name, orders] : exact.series) {
            const auto it = floating.series.find(name);
            if (it == floating.series.end() || static_cast<std::size_t>(j) >= orders.size()) continue;
            std::set<int> ks;
            for (const Harmonic& h : orders[static_cast<std::size_t>(j)]) ks.insert(h.k);
            if (static_cast<std::size_t>(j) < it->second.size())
                for (const Harmonic& h : it->second[static_cast<std::size_t>(j)]) ks.insert(h.k);
            for (int k : ks)
                for (bool sine : {false, true}) {
                    const auto coefficient = [&](const Derivation& d) {
                        return sine ? d.sin_coefficient(name, j, k) : d.cos_coefficient(name, j, k);
                    };
                    const std::complex<double> want = value(coefficient(exact));
                    const std::complex<double> got = value(coefficient(floating));
                    scale = std::max(scale, std::abs(want));
                    const double difference = std::abs(got - want);
                    if (!(difference <= worst.difference))
                        worst = {difference, name + "_" + std::to_string(j) + ", " + (sine ? "sin " : "cos ") +
                                                 std::to_string(k) + "*tau",
                                 got, want};
                }
        }
        if (worst.difference <= 1e-6 * std::max(scale, 1e-300)) continue;
        std::ostringstream msg;
        msg.precision(6);
        msg << m.source() << ": the floating ring loses the digits of order " << j << " (" << worst.where << ": "
            << worst.got.real() << " against " << worst.want.real()
            << " in the exact ring), as where large terms of the model cancel; derive without --numeric, or with "
               "more --digits";
        throw EngineError(msg.str());
    }
}

bool rational_point(const Model& m, const ParameterPoint& pt) {
    for (const auto& p : m.parameters()) {
        const ex v = ex(p.symbol).subs(pt.substitutions());
        if (!is_a<numeric>(v) || !ex_to<numeric>(v).is_rational()) {
            // omega = sqrt(xi/lambda) may be irrational while omega^2 is rational.
            if (!is_a<numeric>(normal(pow(v, 2)))) return false;
        }
    }
    for (const auto& a : m.angles()) {
        const ex v = ex(a.tan_symbol).subs(pt.substitutions());
        if (!is_a<numeric>(v)) return false;
    }
    return true;
}

}  // namespace

namespace {
Derivation derive_in_rings(std::shared_ptr<const Model> model, const ParameterPoint& point,
                           const DerivationOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    Derivation d;
    d.model = model;
    d.point = point;
    d.order = options.order;
    const exmap& values = point.substitutions();
    RingKind kind = options.ring;
    if (kind == RingKind::Automatic) kind = rational_point(*model, point) ? RingKind::Exact : RingKind::Symbolic;
    switch (kind) {
        case RingKind::Exact:
            d.ring = "exact";
            try {
                run(ExactRing(values), d, options);
            } catch (const NotRationalAtPoint&) {
                d = Derivation();  // what the exact run filled in is discarded
                d.model = model;
                d.point = point;
                d.order = options.order;
                d.ring = "symbolic";
                run(SymbolicRing(values), d, options);
            }
            break;
        case RingKind::Symbolic:
        case RingKind::Automatic:
            d.ring = "symbolic";
            run(SymbolicRing(values), d, options);
            break;
        case RingKind::Double: {
            const auto rows = check_zero_order_exactly(*model, point);
            d.ring = "complex<double>";
            run(ComplexDoubleRing(point.numeric_substitutions()), d, options, rows ? &*rows : nullptr);
            check_low_orders_exactly(*model, point, d, options);
            break;
        }
        case RingKind::Float: {
            const auto rows = check_zero_order_exactly(*model, point);
            d.ring = "cln-float(" + std::to_string(options.digits) + ")";
            run(FloatRing(point.numeric_substitutions(), options.digits), d, options, rows ? &*rows : nullptr);
            check_low_orders_exactly(*model, point, d, options);
            break;
        }
    }
    if (options.reversal && model->reversal() && model->velocity() &&
        (kind == RingKind::Double || kind == RingKind::Float))
        d.omega_inv_omitted =
            "not computed in the floating rings (derive without --numeric computes it exactly)";
    if (options.reversal && model->reversal() && model->velocity() && kind != RingKind::Double &&
        kind != RingKind::Float) {
        const Reversal& r = *model->reversal();
        const realsymbol* p = model->parameter_symbol(r.parameter);
        const realsymbol* x = model->parameter_symbol(r.eliminated);
        if (p && x) {
            const bool symbolic_reuse = d.ring == "symbolic" && !values.count(*p) && !values.count(*x);
            bool done = false;
            if (!symbolic_reuse) {
                try {
                    d.omega_inv = reversal_series(velocity_taylor_at_point(d, *model, *p, *x), r.at);
                    done = true;
                } catch (const NotRationalAtPoint&) {
                }
            }
            if (!done) d.omega_inv = reversal_series(velocity_for_reversal(d, *model, *p, *x, options), *p, r.at);
        }
    }
    d.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return d;
}
}  // namespace

Derivation derive(std::shared_ptr<const Model> model, const ParameterPoint& point, const DerivationOptions& options) {
    try {
        return derive_in_rings(model, point, options);
    } catch (const IrrationalConstant& e) {
        throw IrrationalConstant(
            "model '" + model->name() + "': " + e.what() +
            (model->resonant()
                 ? "; the exact coefficient rings need rational constants, and a resonant model's solvability "
                   "conditions are decided in them (also for derive --numeric)"
                 : "; the exact coefficient rings need rational constants (derive --numeric works in floating point)"));
    }
}

namespace {
ex lookup(const Derivation& d, const std::string& name, int j, int k, bool sine) {
    auto it = d.series.find(name);
    if (it == d.series.end() || j < 0 || j >= static_cast<int>(it->second.size())) return 0;
    for (const Harmonic& h : it->second[static_cast<std::size_t>(j)])
        if (h.k == k) return sine ? h.sin : h.cos;
    return 0;
}
}  // namespace

ex Derivation::cos_coefficient(const std::string& name, int j, int k) const { return lookup(*this, name, j, k, false); }
ex Derivation::sin_coefficient(const std::string& name, int j, int k) const { return lookup(*this, name, j, k, true); }

double Derivation::value(const ex& e) const {
    const ScopedDigits precision(ScopedDigits::for_double);  // see scoped_digits.h
    const ex x = e.subs(point.numeric_substitutions());
    // Transcendental constants: rounded from a rigorous enclosure (evalf
    // would lose whatever cancels between the terms).
    if (!is_rational_expression(x))
        if (const std::optional<std::complex<double>> c = certified_double(x)) return c->real();
    const ex v = x.evalf();
    if (!is_a<numeric>(v)) throw UsageError("expression is not numeric at this point");
    return ex_to<numeric>(v).real().to_double();
}

}  // namespace bristlebot
