// map_in_processes (src/physical/process_map.h): the results of child
// processes in index order whatever the number of workers, the smallest
// failing index's error with its kind and message, and a worker that dies
// reported as an InternalError.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include "base/errors.h"
#include "physical/process_map.h"

#include <unistd.h>

#include <string>

using namespace bristlebot;

namespace {
// A result that depends only on i, of varying length (some empty, some
// larger than a pipe's buffer).
std::string value(std::size_t i) { return std::string(i % 7 == 0 ? 0 : (i * 977) % 100000, char('a' + i % 26)); }
}  // namespace

TEST_CASE("results_in_order") {
    for (unsigned workers : {1u, 2u, 3u, 8u}) {
        std::size_t last_progress = 0;
        const auto r = map_in_processes(40, workers, value, [&](std::size_t done) { last_progress = done; });
        REQUIRE(r.size() == 40);
        for (std::size_t i = 0; i < r.size(); ++i) CHECK(r[i] == value(i));
        CHECK(last_progress == 40);
    }
    CHECK(map_in_processes(0, 4, value).empty());
}

TEST_CASE("smallest_failure") {
    const auto f = [](std::size_t i) -> std::string {
        if (i == 13) throw NumericFailure("no orbit at point 13");
        if (i == 5) throw ModelError("singular at point 5");
        if (i == 30) throw UsageError("bad point 30");
        return value(i);
    };
    for (unsigned workers : {1u, 2u, 4u}) {
        bool caught = false;
        try {
            map_in_processes(40, workers, f);
        } catch (const ModelError& e) {
            caught = std::string(e.what()) == "singular at point 5";
        }
        CHECK_MESSAGE(caught, "workers = " << workers);
    }
    CHECK_THROWS_AS(map_in_processes(20, 3,
                                     [](std::size_t i) -> std::string {
                                         if (i == 17) throw NumericFailure("late");
                                         return "x";
                                     }),
                    NumericFailure);
}

TEST_CASE("dead_worker") {
    CHECK_THROWS_AS(map_in_processes(10, 2,
                                     [](std::size_t i) -> std::string {
                                         if (i == 3) ::_exit(9);
                                         return "x";
                                     }),
                    InternalError);
}
