// Golden files of the exact rings: `derive --json` as written by the code
// before the FLINT rings (commit 6ecb225, SparsePolynomial/CLN numerators,
// the second symbolic derivation for omega_inv), at two rational points,
// with omega symbolic, and fully symbolic (K = 4, 6).
// These files detect CHANGE, not error: they were produced by the program
// itself, so they only assert that a rewrite of the arithmetic computes
// the same exact values (the independent checks of those values are
// check_paper and check_residual). Each case derives in process and
// compares with the golden document: byte-identical passes at once;
// otherwise every string must be equal or, parsed with GiNaC, differ from
// the golden one by exactly zero (a change of canonical form only), and
// every other leaf must be equal.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include "emit/json_writer.h"
#include "engine/derivation.h"

#include <cstdio>
#include <memory>
#include <string>

using namespace bristlebot;
using json = nlohmann::ordered_json;

namespace {

std::string gunzip(const std::string& path) {
    const std::string command = "gzip -dc '" + path + "'";
    std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
    REQUIRE(pipe);
    std::string out;
    char buffer[65536];
    std::size_t n;
    while ((n = std::fread(buffer, 1, sizeof buffer, pipe.get())) > 0) out.append(buffer, n);
    return out;
}

// Number of leaves that differ in value; `where` names the first.
void compare(const json& now, const json& golden, const std::string& path, GiNaC::parser& reader,
             std::size_t& differences, std::string& where) {
    auto differ = [&] {
        if (differences++ == 0) where = path;
    };
    if (now.type() != golden.type() || now.size() != golden.size()) return differ();
    if (now.is_object()) {
        auto g = golden.begin();
        for (auto n = now.begin(); n != now.end(); ++n, ++g) {
            if (n.key() != g.key()) return differ();
            compare(n.value(), g.value(), path + "/" + n.key(), reader, differences, where);
        }
    } else if (now.is_array()) {
        for (std::size_t i = 0; i < now.size(); ++i)
            compare(now[i], golden[i], path + "/" + std::to_string(i), reader, differences, where);
    } else if (now.is_string()) {
        const std::string a = now.get<std::string>(), b = golden.get<std::string>();
        if (a == b) return;
        try {
            if (!GiNaC::normal(reader(a) - reader(b)).is_zero()) differ();
        } catch (const std::exception&) {
            differ();  // not an expression: the strings had to be equal
        }
    } else if (now != golden) {
        differ();
    }
}

void check_golden(const std::string& name, const std::string& at, int order, bool reversal) {
    auto model = std::make_shared<const Model>(Model::from_file(BRISTLEBOT_DERIVATIONS_DIR "/bristlebot.model"));
    DerivationOptions o;
    o.order = order;
    o.reversal = reversal;
    const Derivation d = derive(model, ParameterPoint::parse(at, *model), o);
    const std::string now = to_json(d).dump(1) + "\n";
    const std::string golden = gunzip(GOLDEN_DIR "/" + name + ".json.gz");
    REQUIRE(!golden.empty());
    if (now == golden) return;
    GiNaC::parser reader;
    std::size_t differences = 0;
    std::string where;
    compare(json::parse(now), json::parse(golden), "", reader, differences, where);
    INFO("first difference at " << where);
    CHECK(differences == 0);
}

const char* P1 = "xi=3/2,lambda=1/2,tan_alpha=3/4,c=1/3";
const char* P2 = "xi=2,lambda=1/2,tan_alpha=3/4,c=1/3";

}  // namespace

TEST_CASE("point1_order8") { check_golden("p1_K8", P1, 8, true); }
TEST_CASE("point1_order16") { check_golden("p1_K16", P1, 16, true); }
TEST_CASE("point1_order32") { check_golden("p1_K32_norev", P1, 32, false); }
TEST_CASE("point2_order8") { check_golden("p2_K8", P2, 8, true); }
TEST_CASE("point2_order24") { check_golden("p2_K24_norev", P2, 24, false); }
TEST_CASE("omega_symbolic_order6") { check_golden("omega_K6", "lambda=1/2,tan_alpha=3/4,c=1/3", 6, true); }
TEST_CASE("symbolic_order4") { check_golden("sym_K4", "", 4, true); }
TEST_CASE("symbolic_order6") { check_golden("sym_K6_norev", "", 6, false); }
