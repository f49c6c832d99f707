// Helpers for the exact algebraic checks: each check prints what it
// verifies and whether it held; a failed check makes the program exit 1.
#pragma once

#include "engine/derivation.h"
#include "emit/json_writer.h"

#include <ginac/ginac.h>

#include <cstdlib>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <string>

namespace check {

inline int failures = 0;

inline void verify(bool ok, const std::string& what, const std::string& detail = "") {
    std::cout << (ok ? "PASS: " : "FAIL: ") << what << (detail.empty() || ok ? "" : "\n      " + detail) << "\n";
    if (!ok) ++failures;
}

// Exact equality of two expressions (as rational functions).
inline bool same(const GiNaC::ex& a, const GiNaC::ex& b) { return GiNaC::normal(a - b).is_zero(); }

inline void verify_equal(const GiNaC::ex& engine, const GiNaC::ex& expected, const std::string& what) {
    const bool ok = same(engine, expected);
    verify(ok, what, "engine:   " + bristlebot::exact_string(engine) + "\n      expected: " + bristlebot::exact_string(expected));
}

inline std::shared_ptr<const bristlebot::Model> bristlebot_model() {
    static auto m = std::make_shared<const bristlebot::Model>(
        bristlebot::Model::from_file(BRISTLEBOT_DERIVATIONS_DIR "/bristlebot.model"));
    return m;
}

inline bristlebot::Derivation derive_at(int K, const std::string& at = "", bool reversal = true) {
    bristlebot::DerivationOptions o;
    o.order = K;
    o.reversal = reversal;
    return bristlebot::derive(bristlebot_model(), bristlebot::ParameterPoint::parse(at, *bristlebot_model()), o);
}

// The forced route (the Appendix): f given, n unknown, series in r0.
inline std::shared_ptr<const bristlebot::Model> forced_model() {
    static auto m = std::make_shared<const bristlebot::Model>(
        bristlebot::Model::from_file(BRISTLEBOT_DERIVATIONS_DIR "/bristlebot_forced.model"));
    return m;
}

inline bristlebot::Derivation derive_forced(int K, const std::string& at, bool reversal = false) {
    bristlebot::DerivationOptions o;
    o.order = K;
    o.reversal = reversal;
    return bristlebot::derive(forced_model(), bristlebot::ParameterPoint::parse(at, *forced_model()), o);
}

// Symbols of the bristle-bot model by name.
inline GiNaC::ex sym(const std::string& name) { return bristlebot_model()->symbols().at(name); }

// Runs the named case from argv[1] (or all), returns the exit status.
inline int run(int argc, char** argv, const std::map<std::string, std::function<void()>>& cases) {
    const std::string only = argc > 1 ? argv[1] : "";
    bool found = false;
    for (const auto& [name, body] : cases) {
        if (!only.empty() && name != only) continue;
        found = true;
        std::cout << "== " << name << "\n";
        try {
            body();
        } catch (const std::exception& e) {
            verify(false, name + " threw", e.what());
        }
    }
    if (!found) {
        std::cerr << "no check named " << only << "\n";
        return 2;
    }
    std::cout << (failures ? "FAILED" : "OK") << "\n";
    return failures ? 1 : 0;
}

}  // namespace check
