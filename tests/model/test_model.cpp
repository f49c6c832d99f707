// The model language (src/model) and the engine's new functions: statements
// in any order, long input, immutability, exact coefficients of models
// built from exp, log, sqrt, sin and rational powers of unknowns against
// the Taylor coefficients of their closed-form solutions (computed here by
// GiNaC's series expansion, independently of the engine), the floating
// rings' per-order check, and TrigPoly's accessors.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include "base/errors.h"
#include "check/residual_check.h"
#include "engine/derivation.h"
#include "model/canonical_print.h"
#include "model/model.h"
#include "series/rings.h"
#include "series/trig_poly.h"

#include <fstream>
#include <sstream>

using namespace bristlebot;
using namespace GiNaC;

namespace {

std::shared_ptr<const Model> load(const std::string& text) {
    return std::make_shared<const Model>(Model::from_text(text, "test.model"));
}

Derivation run(const std::shared_ptr<const Model>& m, int K, const std::string& at = "",
               RingKind ring = RingKind::Automatic) {
    DerivationOptions o;
    o.order = K;
    o.ring = ring;
    o.reversal = false;
    return derive(m, ParameterPoint::parse(at, *m), o);
}

const symbol& zsym() {
    static const symbol z("z");
    return z;
}

// x_j(tau) of the engine as a Laurent polynomial in z = e^{i tau}.
ex engine_laurent(const Derivation& d, const std::string& name, int j) {
    const symbol& z = zsym();
    ex sum = 0;
    for (const Harmonic& h : d.series.at(name)[static_cast<std::size_t>(j)]) {
        if (h.k == 0)
            sum += h.cos;
        else
            sum += h.cos * (pow(z, h.k) + pow(z, -h.k)) / 2 + h.sin * (pow(z, h.k) - pow(z, -h.k)) / (2 * I);
    }
    return expand(sum);
}

// The coefficient of small^j of a closed form f(small, cos tau, sin tau),
// by GiNaC's own series expansion, as a Laurent polynomial in z.
ex closed_form_laurent(const ex& f, const symbol& small, const symbol& c, const symbol& s, int j) {
    const ex series_j = series_to_poly(f.series(small == 0, j + 1)).coeff(small, j);
    const symbol& z = zsym();
    return expand(series_j.subs(lst{c == (z + 1 / z) / 2, s == (z - 1 / z) / (2 * I)}));
}

void check_closed_form(const Derivation& d, const std::string& name, const ex& f, const symbol& small, const symbol& c,
                       const symbol& s, int K) {
    for (int j = 0; j <= K; ++j) {
        const ex engine = engine_laurent(d, name, j);
        const ex expected = closed_form_laurent(f, small, c, s, j);
        INFO(name, " at order ", j, ": engine ", canonical_string(engine), ", closed form ",
             canonical_string(expected));
        CHECK(normal(engine - expected).is_zero());
    }
}

// x = log(1 + eta cos(tau)/a), u = exp(x): x' = -eta sin(tau) exp(-x)/a,
// exp(x) = 1 + eta cos(tau)/a; L(k) = [[ik + 1, 0], [-1, 1]].
const char* exp_log_model = R"(
model explog "x = log(1 + eta cos(tau)/a), u = 1 + eta cos(tau)/a"
small eta
parameter a > 0
unknown x = 0
unknown u = 1
equation x' + eta*sin(tau)*exp(-x)/a + exp(x) - 1 - eta*cos(tau)/a
equation log(u) - x
)";

// y = sqrt(1 + eta cos tau): y' = -eta sin(tau)/(2y), y^2 = 1 + eta cos tau;
// v = y^-3, w = y^(1/2), p = asin(eta cos(tau)/2).
const char* powers_model = R"(
model powers "y = sqrt(1 + eta cos tau) and functions of it"
small eta
unknown y = 1
unknown v = 1
unknown w = 1
unknown p = 0
equation y' + eta*sin(tau)/(2*y) + y^2 - 1 - eta*cos(tau)
equation v - (y^2)^(-3/2)
equation w - sqrt(y)
equation sin(p) - eta*cos(tau)/2
)";

}  // namespace

TEST_CASE("parser_any_order") {
    // The bristle-bot with its statements in reverse order (tune before its
    // ansatz and output, velocity before its function, lets after use).
    std::ifstream in(BRISTLEBOT_DERIVATIONS_DIR "/bristlebot.model");
    std::stringstream buf;
    buf << in.rdbuf();
    std::vector<std::string> statements;
    std::string line, pending;
    std::istringstream lines(buf.str());
    while (std::getline(lines, line)) {
        if (line.empty() || line[0] == '#') continue;
        pending += line + "\n";
        if (line.back() != '\\') statements.push_back(pending), pending.clear();
    }
    std::string reversed;
    for (auto it = statements.rbegin(); it != statements.rend(); ++it) reversed += *it;
    const auto original =
        std::make_shared<const Model>(Model::from_file(BRISTLEBOT_DERIVATIONS_DIR "/bristlebot.model"));
    const auto shuffled = load(reversed);
    const std::string at = "xi=2,lambda=1/2,tan_alpha=3/4,c=1/3";
    const Derivation a = run(original, 4, at), b = run(shuffled, 4, at);
    REQUIRE(a.mean_velocity.size() == 5);
    for (std::size_t j = 0; j < 5; ++j) CHECK(normal(a.mean_velocity[j] - b.mean_velocity[j]).is_zero());
    // w* = -3/13 at this point (README, the paper's mean velocity).
    CHECK(a.mean_velocity[2] == numeric(-3, 13));
}

TEST_CASE("parser_long_line") {
    // A 50 KB equation (once a stack overflow in std::regex) reads and solves.
    std::string eq = "equation x' + x - eta*cos(tau)";
    while (eq.size() < 50000) eq += " + x - x";
    const auto m = load("model long\nsmall eta\nunknown x = 0\n" + eq + "\n");
    const Derivation d = run(m, 1);
    CHECK(d.cos_coefficient("x", 1, 1) == numeric(1, 2));
    CHECK(d.sin_coefficient("x", 1, 1) == numeric(1, 2));
}

TEST_CASE("parser_immutable") {
    const auto m = load(
        "model m\nsmall eta\nparameter a > 0\nexample a=3/2\nunknown x = 0\nequation x''' + x' + a*x - eta*cos(tau)\n");
    CHECK(m->example_point() == "a=3/2");
    CHECK(m->max_derivative("x") == 3);
    CHECK(m->derivative_symbol("x", 3).get_name() == "x__d3");
    CHECK(m->max_derivative("x") == 3);  // independent of what was asked before
    CHECK_THROWS_AS(m->derivative_symbol("x", 4), InternalError);
    const auto low = load("model m\nsmall eta\nunknown x = 0\nequation x' + x - eta*cos(tau)\n");
    CHECK(low->max_derivative("x") == 2);
    CHECK(low->user_string(low->derivative_symbol("x", 1) * 2) == "'2*x''");
}

TEST_CASE("closed_form_linear") {
    // x' + x = eta cos tau: x = eta (cos tau + sin tau)/2 exactly.
    const auto m = load("model lin\nsmall eta\nunknown x = 0\nequation x' + x - eta*cos(tau)\n");
    const Derivation d = run(m, 4);
    const symbol& eta = m->small();
    const symbol c("c"), s("s");
    check_closed_form(d, "x", eta * (c + s) / 2, eta, c, s, 4);
}

TEST_CASE("closed_form_exp_log") {
    const auto m = load(exp_log_model);
    const int K = 5;
    const Derivation d = run(m, K);  // symbolic in a
    CHECK(d.ring == "symbolic");
    const symbol& eta = m->small();
    const ex a = m->symbols().at("a");
    const symbol c("c"), s("s");
    check_closed_form(d, "x", log(1 + eta * c / a), eta, c, s, K);
    check_closed_form(d, "u", 1 + eta * c / a, eta, c, s, K);
    // and exactly at a rational point
    const Derivation e = run(m, K, "a=3/2");
    CHECK(e.ring == "exact");
    check_closed_form(e, "x", log(1 + eta * c * numeric(2, 3)), eta, c, s, K);
}

TEST_CASE("closed_form_powers") {
    const auto m = load(powers_model);
    const int K = 6;
    const Derivation d = run(m, K);
    CHECK(d.ring == "exact");
    const symbol& eta = m->small();
    const symbol c("c"), s("s");
    const ex base = 1 + eta * c;
    check_closed_form(d, "y", sqrt(base), eta, c, s, K);
    check_closed_form(d, "v", pow(base, numeric(-3, 2)), eta, c, s, K);
    check_closed_form(d, "w", pow(base, numeric(1, 4)), eta, c, s, K);
    check_closed_form(d, "p", asin(eta * c / 2), eta, c, s, K);
}

TEST_CASE("numeric_ring_check") {
    // The floating rings solve the same models and pass their per-order
    // check; their values agree with the exact ones to ~1e-13.
    for (const char* text : {exp_log_model, powers_model}) {
        const auto m = load(text);
        const std::string at = m->parameters().empty() ? "" : "a=3/2";
        const Derivation exact = run(m, 8, at);
        for (RingKind ring : {RingKind::Double, RingKind::Float}) {
            const Derivation num = run(m, 8, at, ring);
            for (const auto& name : exact.series_names)
                for (int j = 0; j <= 8; ++j)
                    for (int k = 0; k <= 8; ++k) {
                        const double e = exact.value(exact.cos_coefficient(name, j, k));
                        const double n = num.value(num.cos_coefficient(name, j, k));
                        CHECK(std::abs(e - n) <= 1e-13 * (1 + std::abs(e)));
                    }
        }
    }
}

TEST_CASE("numeric_wrong_zero_order") {
    // unknown x = 1 does not solve x' + a x - eta cos tau at order 0: every
    // ring says so (once --numeric printed numbers).
    const auto m = load("model w\nsmall eta\nparameter a > 0\nunknown x = 1\nequation x' + a*x - eta*cos(tau)\n");
    for (RingKind ring : {RingKind::Automatic, RingKind::Double, RingKind::Float}) {
        try {
            run(m, 3, "a=2", ring);
            FAIL("no error");
        } catch (const ModelError& e) {
            const std::string what = e.what();
            const std::string value = ring == RingKind::Automatic ? "'2'" : "'2.0'";  // a*x at a = 2, x = 1
            CHECK(what == "test.model:5: the zero-order values do not solve this equation (its order-0 value is " +
                              value + ", not 0)");
        }
    }
    // A floating ring's check is not fooled by rounding: a model whose
    // coefficients are not representable in binary passes to order 40.
    const auto ok = load(
        "model ok\nsmall eta\nparameter a > 0\nunknown x = 1/a\nequation x' + (a + eta*cos(tau))*x - 1 - "
        "eta*sin(tau)*x^2\n");
    CHECK_NOTHROW(run(ok, 40, "a=3/7", RingKind::Double));
}

TEST_CASE("residual_check_new_functions") {
    // The independent check (series substitution) handles exp, log, sqrt,
    // sin and rational powers too.
    for (const char* text : {exp_log_model, powers_model}) {
        const auto m = load(text);
        const Derivation d = run(m, 4);
        const ResidualReport r = check_residual(d);
        INFO(r.failure);
        CHECK(r.ok);
        CHECK(r.checked_orders > 0);
    }
}

TEST_CASE("trig_poly_access") {
    TrigPoly<ComplexDoubleRing> p;
    p.grow_to(2) = 3.0;
    CHECK(p.size() == 3);
    CHECK(p[2] == std::complex<double>(3.0));
    CHECK(p[7] == std::complex<double>(0.0));
    CHECK(&p[7] == &p[9]);  // one shared zero: reads never copy or grow
    CHECK(p.size() == 3);
    CHECK(p.at(2) == std::complex<double>(3.0));
    CHECK_THROWS_AS(p.at(3), InternalError);
}
