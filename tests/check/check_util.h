// Helpers for the exact algebraic checks (doctest): each check prints what
// it verifies and is a doctest assertion, so a failed one fails its case.
#pragma once

#include "engine/derivation.h"
#include "emit/json_writer.h"

#include <doctest/doctest.h>
#include <ginac/ginac.h>

#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>

namespace check {

inline void verify(bool ok, const std::string& what, const std::string& detail = "") {
    std::cout << (ok ? "PASS: " : "FAIL: ") << what << "\n";
    CHECK_MESSAGE(ok, what << (detail.empty() ? "" : "\n      " + detail));
}

// Exact equality of two expressions (as rational functions).
inline bool same(const GiNaC::ex& a, const GiNaC::ex& b) { return GiNaC::normal(a - b).is_zero(); }

inline void verify_equal(const GiNaC::ex& engine, const GiNaC::ex& expected, const std::string& what) {
    const bool ok = same(engine, expected);
    verify(ok, what,
           "engine:   " + bristlebot::exact_string(engine) + "\n      expected: " + bristlebot::exact_string(expected));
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

}  // namespace check
