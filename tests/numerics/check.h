// Minimal check reporter for the numerics tests: every assertion prints
// "PASS: <what>" or "FAIL: <what> (values)"; main returns the failure count.
#pragma once

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

namespace bristlebot::testing {

class Checker {
 public:
  // ok: the assertion; what: the claim; values: the numbers behind it.
  bool check(bool ok, const std::string& what, const std::string& values = "") {
    if (ok) {
      std::printf("PASS: %s%s%s\n", what.c_str(), values.empty() ? "" : " | ", values.c_str());
    } else {
      ++failures_;
      std::printf("FAIL: %s (%s)\n", what.c_str(), values.c_str());
    }
    std::fflush(stdout);
    return ok;
  }
  // |got - want| <= tol, reported with both values.
  bool near(double got, double want, double tol, const std::string& what) {
    const double err = std::abs(got - want);
    return check(err <= tol, what, fmt("got", got) + ", " + fmt("want", want) + ", " + fmt("err", err) + ", " + fmt("tol", tol));
  }
  bool less(double got, double bound, const std::string& what) {
    return check(got < bound, what, fmt("value", got) + " < " + fmt("bound", bound));
  }
  bool within(double got, double lo, double hi, const std::string& what) {
    return check(got >= lo && got <= hi, what, fmt("value", got) + " in [" + num(lo) + ", " + num(hi) + "]");
  }
  int result() const {
    std::printf("%s: %d failure(s)\n", failures_ ? "FAILED" : "OK", failures_);
    return failures_ == 0 ? 0 : 1;
  }

  static std::string num(double v) {
    std::ostringstream os;
    os.precision(6);
    os << v;
    return os.str();
  }
  static std::string fmt(const char* name, double v) { return std::string(name) + "=" + num(v); }

 private:
  int failures_ = 0;
};

}  // namespace bristlebot::testing
