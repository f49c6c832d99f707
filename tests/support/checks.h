// Numeric checks for the doctest suites (numerics, verify, physical): every
// check prints "PASS: <what> | <values>" or "FAIL: <what> | <values>" (the
// log shows what was verified with which numbers) and is a doctest
// assertion, so a failed one fails its test case and the run.
#pragma once

#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

namespace bristlebot::testing {

// ok: the assertion; what: the claim; values: the numbers behind it.
inline bool check(bool ok, const std::string& what, const std::string& values = "") {
    std::printf("%s: %s%s%s\n", ok ? "PASS" : "FAIL", what.c_str(), values.empty() ? "" : " | ", values.c_str());
    std::fflush(stdout);
    CHECK_MESSAGE(ok, what << (values.empty() ? "" : " | " + values));
    return ok;
}

// v with 6 significant digits.
inline std::string num(double v) {
    std::ostringstream os;
    os.precision(6);
    os << v;
    return os.str();
}
inline std::string fmt(const char* name, double v) { return std::string(name) + "=" + num(v); }

// |got - want| <= tol, reported with both values.
inline bool near(double got, double want, double tol, const std::string& what) {
    const double err = std::abs(got - want);
    return check(err <= tol, what,
                 fmt("got", got) + ", " + fmt("want", want) + ", " + fmt("err", err) + ", " + fmt("tol", tol));
}
inline bool less(double got, double bound, const std::string& what) {
    return check(got < bound, what, fmt("value", got) + " < " + fmt("bound", bound));
}
inline bool within(double got, double lo, double hi, const std::string& what) {
    return check(got >= lo && got <= hi, what, fmt("value", got) + " in [" + num(lo) + ", " + num(hi) + "]");
}

}  // namespace bristlebot::testing
