// Exact checks of the harmonic growth rate (engine/harmonic_growth.h) and
// of the engine's means-only solve that rests on it:
// - the rates of small models whose harmonics are known by hand;
// - the bound itself against the computed series: in every gallery model,
//   the highest harmonic of every function at order m is at most R*m;
// - the means-only solve against the full solve: every mean (harmonic 0
//   of every function and output) through order K is the same exact number.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include "check_util.h"

#include "engine/harmonic_growth.h"
#include "engine/perturbation_engine.h"
#include "series/rings.h"

#include <doctest/doctest.h>

#include <string>
#include <utility>
#include <vector>

namespace {

using namespace bristlebot;

Model inline_model(const std::string& equation, const std::string& extra = "") {
    return Model::from_text("model t \"test\"\nsmall eta\nparameter a > 0\nunknown x = 0\nunknown y = 0\nequation " +
                                equation + "\nequation y' + a*y - x^2\n" + extra,
                            "test.model");
}

long rate_of(const Model& m) {
    const ExpressionGraph graph(m);
    const auto R = harmonic_growth_rate(graph);
    REQUIRE(R.has_value());
    return *R;
}

// Gallery models at rational points (the exact ring).
std::vector<std::pair<std::string, std::string>> gallery() {
    return {{"bristlebot", "xi=3/2,lambda=1/2,omega=2,tan_alpha=3/4,c=1/3"},
            {"bristlebot_forced", "xi=2,lambda=1/2,omega=2,tan_alpha=3/4,c=1/3"},
            {"bristlebot_transverse", ""},
            {"duffing", ""},
            {"modulated_pole", "a=2"},
            {"pendulum", ""},
            {"shaken_floor", ""},
            {"twoleg", ""}};
}

std::shared_ptr<const Model> gallery_model(const std::string& name) {
    return std::make_shared<const Model>(Model::from_file(BRISTLEBOT_DERIVATIONS_DIR "/" + name + ".model"));
}

// The gallery, and a model whose harmonics grow three per order.
std::vector<std::pair<std::shared_ptr<const Model>, std::string>> test_models() {
    std::vector<std::pair<std::shared_ptr<const Model>, std::string>> models;
    for (const auto& [name, at] : gallery()) models.emplace_back(gallery_model(name), at);
    models.emplace_back(std::make_shared<const Model>(inline_model("x' + a*x - eta*cos(tau)^3 + eta*x^2*cos(2*tau)")),
                        "a=1");
    return models;
}

ExactRing ring_at(const Model& m, const std::string& at) {
    return ExactRing(ParameterPoint::parse(at.empty() ? m.example_point() : at, m).substitutions());
}

}  // namespace

TEST_CASE("growth_rates") {
    // Highest harmonic at order m, by hand: no tau at all: 0; eta cos(3 tau)
    // forces harmonic 3 at order 1 (3m at order m through x^2); cos(tau)^3
    // has harmonics 1 and 3; eta^2 cos(tau) gives harmonic 1 at order 2, m/2
    // at order m (the integer rate is 1); eta cos(tau) x shifts x by one
    // harmonic per order, as the forcing does.
    check::verify(rate_of(inline_model("x' + a*x - eta")) == 0, "no tau: rate 0");
    check::verify(rate_of(inline_model("x' + a*x - eta*cos(3*tau)")) == 3, "eta cos(3 tau): rate 3");
    check::verify(rate_of(inline_model("x' + a*x - eta*cos(tau)^3")) == 3, "eta cos(tau)^3: rate 3");
    check::verify(rate_of(inline_model("x' + a*x - eta^2*cos(tau)")) == 1, "eta^2 cos(tau): rate 1");
    check::verify(rate_of(inline_model("x' + a*x - eta*sin(tau) + eta*cos(tau)*x")) == 1,
                  "eta sin(tau) + eta cos(tau) x: rate 1");
    check::verify(rate_of(inline_model("x' + a*x - eta*sin(tau) + eta*cos(2*tau)*x")) == 2, "eta cos(2 tau) x: rate 2");
    check::verify(rate_of(inline_model("x' + a*x - exp(eta*cos(tau)) + 1")) == 1, "exp(eta cos(tau)): rate 1");
    check::verify(rate_of(Model::from_file(BRISTLEBOT_DERIVATIONS_DIR "/bristlebot.model")) == 1,
                  "bristle-bot (n = 1 + eta sin tau): rate 1");
    check::verify(rate_of(Model::from_file(BRISTLEBOT_DERIVATIONS_DIR "/duffing.model")) == 1, "Duffing: rate 1");
}

TEST_CASE("bound_holds") {
    const int K = 6;
    for (const auto& [m, at] : test_models()) {
        const std::string name = m->name();
        const ExpressionGraph graph(*m);
        const long R = *harmonic_growth_rate(graph);
        PerturbationEngine<ExactRing> engine(graph, ring_at(*m, at));
        engine.solve_to(K);
        bool ok = true, attained = false;
        std::string worst;
        for (std::size_t f = 0; f < m->functions().size(); ++f)
            for (std::size_t j = 1; j <= static_cast<std::size_t>(K); ++j) {
                const auto& p = engine.function(f, j);
                attained = attained || static_cast<long>(p.size()) - 1 == R * static_cast<long>(j);
                if (p.size() > 0 && static_cast<long>(p.size()) - 1 > R * static_cast<long>(j)) {
                    ok = false;
                    worst = m->functions()[f].name + " at order " + std::to_string(j) + " has harmonic " +
                            std::to_string(p.size() - 1);
                }
            }
        check::verify(ok, name + ": every function's harmonics at order m <= " + std::to_string(R) + " m", worst);
        check::verify(attained, name + ": and some function attains it");
    }
}

TEST_CASE("means_only_agree") {
    const std::size_t K = 7;
    for (const auto& [m, at] : test_models()) {
        const ExpressionGraph graph(*m);
        PerturbationEngine<ExactRing> full(graph, ring_at(*m, at));
        PerturbationEngine<ExactRing> means(graph, ring_at(*m, at));
        REQUIRE(means.want_means_only(K).has_value());
        full.solve_to(K);
        means.solve_to(K);
        bool same = true, skipped = false;
        for (std::size_t f = 0; f < m->functions().size(); ++f)
            for (std::size_t j = 0; j <= K; ++j) {
                const auto& a = full.function(f, j);
                const auto& b = means.function(f, j);
                const GiNaC::ex x = a.size() > 0 ? ExactRing::to_ex(a[0]) : GiNaC::ex(0);
                const GiNaC::ex y = b.size() > 0 ? ExactRing::to_ex(b[0]) : GiNaC::ex(0);
                same = same && check::same(x, y);
                skipped = skipped || b.size() < a.size();
            }
        for (const auto& o : m->outputs())
            for (std::size_t j = 0; j <= K; ++j) {
                const auto& a = full.output(o.name, j);
                const auto& b = means.output(o.name, j);
                same = same && check::same(a.size() > 0 ? ExactRing::to_ex(a[0]) : GiNaC::ex(0),
                                           b.size() > 0 ? ExactRing::to_ex(b[0]) : GiNaC::ex(0));
            }
        check::verify(same, m->name() + ": means through order 7 equal to the full solve's");
        // The restriction does something: high harmonics of high orders are left out.
        check::verify(skipped || m->max_written_harmonic() == 0, m->name() + ": the means-only solve skips harmonics");
    }
}
