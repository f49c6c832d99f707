// Issue 25: the symbolic ring writes the JSON texts of its series straight
// from the FLINT form (series/coefficient_text.h, SeriesTable::texts()).
// Every text must be byte-identical to the GiNaC route, canonical_string of
// the series' GiNaC expressions (SeriesTable::map()), with the same
// harmonics listed: checked on the gallery's models, symbolic, and with
// some parameters at a value (the symbolic ring then holds fewer
// variables). The JSON of the whole document is compared too.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include "emit/json_writer.h"
#include "engine/derivation.h"
#include "model/canonical_print.h"

#include <memory>
#include <string>

using namespace bristlebot;

namespace {

// Number of coefficients compared; fails on the first difference.
std::size_t compare_routes(const std::string& model_name, int order, const std::string& at) {
    auto model = std::make_shared<const Model>(
        Model::from_file(std::string(BRISTLEBOT_DERIVATIONS_DIR) + "/" + model_name + ".model"));
    DerivationOptions o;
    o.order = order;
    o.reversal = false;
    const Derivation d = derive(model, ParameterPoint::parse(at, *model), o);
    INFO(model_name << " K=" << order << " at '" << at << "' ring " << d.ring);
    const SeriesTable::TextMap* texts = d.series.texts();
    if (d.ring != "symbolic") {
        CHECK(texts == nullptr);
        return 0;
    }
    REQUIRE(texts != nullptr);
    // The texts were written before map() was read (no GiNaC of the series
    // yet): now the GiNaC route.
    std::size_t compared = 0;
    for (const auto& name : d.series_names) {
        const auto& orders = d.series.at(name);
        const auto& written = texts->at(name);
        REQUIRE(orders.size() == written.size());
        for (std::size_t j = 0; j < orders.size(); ++j) {
            REQUIRE(orders[j].size() == written[j].size());
            for (std::size_t h = 0; h < orders[j].size(); ++h) {
                INFO(name << " order " << j << " harmonic " << orders[j][h].k);
                CHECK(orders[j][h].k == written[j][h].k);
                CHECK(canonical_string(orders[j][h].cos) == written[j][h].cos);
                CHECK(canonical_string(orders[j][h].sin) == written[j][h].sin);
                compared += 2;
            }
        }
    }
    return compared;
}

}  // namespace

TEST_CASE("gallery_symbolic") {
    std::size_t n = 0;
    n += compare_routes("bristlebot", 5, "");
    n += compare_routes("bristlebot_forced", 4, "");
    n += compare_routes("bristlebot_transverse", 3, "");
    n += compare_routes("duffing", 5, "");
    n += compare_routes("modulated_pole", 3, "");
    n += compare_routes("pendulum", 5, "");
    n += compare_routes("shaken_floor", 4, "");
    n += compare_routes("twoleg", 3, "");
    MESSAGE(n << " coefficients compared");
    CHECK(n > 250);
}

TEST_CASE("partly_numeric") {
    std::size_t n = 0;
    n += compare_routes("bristlebot", 5, "tan_alpha=3/4");
    n += compare_routes("bristlebot", 5, "lambda=1/2,c=1/3");
    n += compare_routes("shaken_floor", 4, "c=1/3");
    MESSAGE(n << " coefficients compared");
    CHECK(n > 100);
}

// The JSON document (the writer's route) against the GiNaC route's strings,
// leaf by leaf: the same bytes.
TEST_CASE("json_document") {
    auto model = std::make_shared<const Model>(
        Model::from_file(std::string(BRISTLEBOT_DERIVATIONS_DIR) + "/bristlebot.model"));
    DerivationOptions o;
    o.order = 4;
    const Derivation d = derive(model, ParameterPoint::parse("", *model), o);
    const std::string fast = to_json(d).dump(1);
    Derivation slow = d;  // a copy whose texts are withheld: the writer falls back to map()
    slow.series.texts_on_first_read([](SeriesTable::TextMap&) { return false; });
    CHECK(slow.series.texts() == nullptr);
    CHECK(to_json(slow).dump(1) == fast);
}
