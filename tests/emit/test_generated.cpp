// Every generated function against the engine's exact value (CLN, 30
// digits) at three rational parameter points; relative error < 1e-13
// (absolute for exact zeros). Also the truncated reconstructions. One
// doctest case per generated order; a failed value is printed with 17 digits.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include "emit/cpp_code.h"

#include "bristlebot_order2.h"
#include "bristlebot_order4.h"
#include "bristlebot_order6.h"

#include <cln/float.h>
#include <cln/rational.h>
#include <cln/dfloat.h>
#include <cln/real.h>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>

using namespace bristlebot;
using GiNaC::ex;

namespace {

const std::vector<std::map<std::string, GiNaC::numeric>> points = {
    {{"xi", {2}}, {"lambda", {1, 2}}, {"omega", {2}}, {"c", {1, 3}}, {"tan_alpha", {3, 4}}},
    {{"xi", {3, 10}}, {"lambda", {7, 5}}, {"omega", {1, 2}}, {"c", {-2, 5}}, {"tan_alpha", {1, 3}}},
    {{"xi", {5, 4}}, {"lambda", {3}}, {"omega", {3, 2}}, {"c", {1, 2}}, {"tan_alpha", {2}}},
};

double exact_value(const Derivation& d, const ex& e, const GiNaC::exmap& subs) {
    GiNaC::Digits = 30;
    const ex v = e.subs(subs).evalf();
    if (!GiNaC::is_a<GiNaC::numeric>(v)) throw std::runtime_error("not numeric: " + std::string());
    (void)d;
    return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
}

bool close(double got, double want, double tol) {
    if (want == 0) return std::fabs(got) <= tol;
    return std::fabs(got - want) <= tol * std::fabs(want);
}

template <class Params, class Entry, class Coeffs>
void check(int order, const std::string& at, const Entry* entries, std::size_t count,
           bool (*set)(Params&, const char*, double), Coeffs (*coefficients)(const Params&),
           double (*theta)(const Coeffs&, double, double), double (*theta_dot)(const Coeffs&, double, double)) {
    auto model = std::make_shared<const Model>(Model::from_file(BRISTLEBOT_DERIVATIONS_DIR "/bristlebot.model"));
    DerivationOptions opts;
    opts.order = order;
    const Derivation d = derive(model, ParameterPoint::parse(at, *model), opts);
    const auto expected = cpp_entries(d);
    REQUIRE_MESSAGE(expected.size() == count,
                    "order " << order << ": " << count << " generated entries, engine has " << expected.size());
    double worst = 0;
    for (const auto& point : points) {
        Params p;
        GiNaC::exmap subs;
        for (const auto& [name, value] : point) {
            // The generated code sees the double nearest to the rational; compare
            // against the exact value at that double (evaluation error only).
            const double v = value.to_double();
            if (set(p, name.c_str(), v)) subs[model->symbols().at(name)] = GiNaC::numeric(cln::rational(cln::cl_DF(v)));
        }
        for (std::size_t i = 0; i < count; ++i) {
            if (expected[i].first != entries[i].name) {
                FAIL_CHECK("order " << order << ": entry " << i << " is " << entries[i].name << ", expected "
                                    << expected[i].first);
                continue;
            }
            const double want = exact_value(d, expected[i].second, subs);
            const double got = entries[i].function(p);
            const double err = want == 0 ? std::fabs(got) : std::fabs(got - want) / std::fabs(want);
            worst = std::max(worst, err);
            if (!close(got, want, 1e-13)) {
                char line[200];
                std::snprintf(line, sizeof line, "order %d %s: generated %.17g exact %.17g (error %.3g)", order,
                              entries[i].name, got, want, err);
                FAIL_CHECK(line);
            }
        }
        // Reconstruction of theta and its derivative at eta = 1/10, tau = 7/10.
        const Coeffs c = coefficients(p);
        const GiNaC::numeric eta(1, 10), tau(7, 10);
        ex sum = 0, dsum = 0;
        const auto& orders = d.series.at("theta");
        for (std::size_t j = 0; j < orders.size(); ++j)
            for (const Harmonic& h : orders[j]) {
                const ex ck = GiNaC::cos(h.k * tau), sk = GiNaC::sin(h.k * tau);
                sum += GiNaC::pow(eta, j) * (h.cos * ck + h.sin * sk);
                dsum += GiNaC::pow(eta, j) * h.k * (h.sin * ck - h.cos * sk);
            }
        const double want = exact_value(d, sum, subs), dwant = exact_value(d, dsum, subs);
        const double got = theta(c, 0.1, 0.7), dgot = theta_dot(c, 0.1, 0.7);
        char line[200];
        std::snprintf(line, sizeof line, "order %d theta(eta, tau): %.17g vs %.17g, theta_dot %.17g vs %.17g", order,
                      got, want, dgot, dwant);
        CHECK_MESSAGE((close(got, want, 1e-13) && close(dgot, dwant, 1e-12)), line);
    }
    std::printf("order %d%s: %zu functions checked at %zu points, worst relative error %.3g\n", order,
                at.empty() ? " (symbolic)" : (" at " + at).c_str(), count, points.size(), worst);
}

}  // namespace

namespace g = bristlebot::generated;

TEST_CASE("bristlebot_order2") {
    check<g::bristlebot_order2::Parameters>(2, "", g::bristlebot_order2::entries, g::bristlebot_order2::entry_count,
                                            g::bristlebot_order2::set_parameter, g::bristlebot_order2::coefficients,
                                            g::bristlebot_order2::theta, g::bristlebot_order2::theta_dot);
}
TEST_CASE("bristlebot_order4") {
    check<g::bristlebot_order4::Parameters>(4, "", g::bristlebot_order4::entries, g::bristlebot_order4::entry_count,
                                            g::bristlebot_order4::set_parameter, g::bristlebot_order4::coefficients,
                                            g::bristlebot_order4::theta, g::bristlebot_order4::theta_dot);
}
TEST_CASE("bristlebot_order6") {
    check<g::bristlebot_order6::Parameters>(6, BRISTLEBOT_ORDER6_AT, g::bristlebot_order6::entries,
                                            g::bristlebot_order6::entry_count, g::bristlebot_order6::set_parameter,
                                            g::bristlebot_order6::coefficients, g::bristlebot_order6::theta,
                                            g::bristlebot_order6::theta_dot);
}
