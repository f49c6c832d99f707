// The C++ that `bristlebot export --cpp` generated at build time for one
// gallery model (order 4, at the model's example point) against the
// periodic orbit of the model's own equations (src/verify/model_system.h):
// for a decreasing list of eta, the generated truncated series of every
// unknown over a period and the generated mean velocity, against the
// integrated orbit. The error is O(eta^5): each observed order must be
// >= 5 - 0.3 (verify's rule), with errors below the round-off floor
// (1e-11 of the size of the unknown) reported and not judged. Prints the
// table; one doctest case (the model's name), each judged order an assertion.
//
// Compiled once per model with GENERATED_HEADER, GALLERY_MODEL, GALLERY_AT,
// GALLERY_UNKNOWNS (U(x) U(y) ...), GALLERY_HAS_VELOCITY and GALLERY_ETA_SCALE.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include GENERATED_HEADER

#include "numerics/compiled_system.h"
#include "verify/model_convergence.h"
#include "verify/model_system.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

// The model-named namespace of the generated code (src/emit/cpp_code).
namespace gen = bristlebot::generated::GENERATED_NAMESPACE;
using namespace bristlebot;

namespace {

using SeriesFunction = double (*)(const gen::Parameters&, double, double);
struct Unknown {
    const char* name;
    SeriesFunction value;
};
#define U(n) Unknown{#n, static_cast<SeriesFunction>(&gen::n)},
const Unknown unknowns[] = {GALLERY_UNKNOWNS};
#undef U

}  // namespace

TEST_CASE(GALLERY_MODEL) {
    const int K = gen::order;
    std::vector<double> etas = {0.2, 0.1, 0.05, 0.025};
    for (double& eta : etas) eta *= GALLERY_ETA_SCALE;
    auto model = std::make_shared<const Model>(Model::from_file(BRISTLEBOT_DERIVATIONS_DIR "/" GALLERY_MODEL ".model"));
    const ParameterPoint point = ParameterPoint::parse(GALLERY_AT, *model);
    DerivationOptions dopt;
    dopt.order = K;
    dopt.reversal = false;
    // The derivation only supplies the given (ansatz) functions of the
    // integrated equations and the initial guess; every compared value
    // comes from the generated code.
    const Derivation d = derive(model, point, dopt);
    const verify::ModelSystem system(model);
    const gen::Parameters p{};
    const ShootingOptions shooting = verify::verify_shooting();

    struct Column {
        std::string name;
        std::vector<double> error;
    };
    std::vector<Column> columns;
    for (const Unknown& u : unknowns) columns.push_back({std::string(u.name) + " max", {}});
    if (GALLERY_HAS_VELOCITY) columns.push_back({"mean velocity", {}});
    double scale = 1.0;
    for (double eta : etas) {
        const CompiledRhs rhs = system.instantiate(d, eta, K);
        std::vector<double> guess;
        for (const auto& s : system.state())
            guess.push_back(verify::ModelSystem::truncated(d, s.function, eta, K).value(0.0, s.derivative));
        const CompiledOrbit o = find_compiled_orbit(rhs, guess, shooting);
        std::vector<double> results(rhs.results());
        std::vector<double> velocity;
        std::size_t c = 0;
        for (const Unknown& u : unknowns) {
            const std::size_t loc = system.locate(u.name);
            double err = 0;
            for (std::size_t s = 0; s < o.samples.size(); ++s) {
                rhs.evaluate(o.samples[s].data(), o.t[s], results.data());
                const double x = loc < rhs.state_dim ? o.samples[s][loc] : results[loc];
                scale = std::max(scale, std::abs(x));
                err = std::max(err, std::abs(x - u.value(p, eta, o.t[s])));
                if (model->velocity() && *model->velocity() == u.name) velocity.push_back(x);
            }
            columns[c++].error.push_back(err);
        }
#if GALLERY_HAS_VELOCITY  // a model without velocity exports no mean_velocity_sum
        columns[c].error.push_back(std::abs(periodic_mean(velocity) - gen::mean_velocity_sum(p, eta)));
#endif
    }

    const double floor = 1e-11 * scale, need = K + 1 - 0.3;
    std::printf(
        "generated C++ (%s, order %d at %s) vs the integrated orbit; observed order in parentheses,\n"
        "pass if >= %.1f; * = below the round-off floor %.1e (not judged)\n%-16s",
        GALLERY_MODEL, K, GALLERY_AT, need, floor, "quantity");
    for (double eta : etas) {
        char head[32];
        std::snprintf(head, sizeof head, "eta=%g", eta);
        std::printf(" %18s", head);
    }
    std::printf("\n");
    for (const Column& col : columns) {
        std::printf("%-16s", col.name.c_str());
        int judged = 0;
        for (std::size_t i = 0; i < etas.size(); ++i) {
            char cell[64];
            const bool low = !(col.error[i] > floor);
            int n = std::snprintf(cell, sizeof cell, "%.3e%s", col.error[i], low ? "*" : "");
            if (i > 0 && !low && col.error[i - 1] > floor) {
                const double order = std::log(col.error[i - 1] / col.error[i]) / std::log(etas[i - 1] / etas[i]);
                std::snprintf(cell + n, sizeof cell - std::size_t(n), " (%.2f)", order);
                ++judged;
                CHECK_MESSAGE(order >= need, col.name << ", eta " << etas[i - 1] << " -> " << etas[i]
                                                      << ": observed order " << order << ", need >= " << need);
            }
            std::printf(" %18s", cell);
        }
        std::printf("\n");
        CHECK_MESSAGE(judged >= 2, col.name << " has fewer than two observed orders above the floor");
    }
}
