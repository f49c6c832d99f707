#include "resum/coefficient_sequence.h"

#include "series/scoped_digits.h"

#include <cmath>
#include <algorithm>
#include <cstdlib>
#include <map>
#include <sstream>
#include <stdexcept>

namespace bristlebot::resum {

long double to_long_double(const GiNaC::ex& e) {
    GiNaC::ex v = e;
    if (!GiNaC::is_a<GiNaC::numeric>(v)) v = GiNaC::evalf(v);
    if (!GiNaC::is_a<GiNaC::numeric>(v))
        throw std::runtime_error("coefficient is not a number (give every parameter a value)");
    const GiNaC::numeric n = GiNaC::ex_to<GiNaC::numeric>(v).real();
    if (n.is_rational()) {  // exact: the quotient of two long doubles is accurate enough
        std::ostringstream num, den;
        num << n.numer();
        den << n.denom();
        return std::strtold(num.str().c_str(), nullptr) / std::strtold(den.str().c_str(), nullptr);
    }
    std::ostringstream s;  // GiNaC prints every digit of a float, exponent as E
    s << n;
    return std::strtold(s.str().c_str(), nullptr);
}

long double CoefficientSequence::partial_sum(long double eta, std::size_t n_max) const {
    const long double x = stride == 2 ? eta * eta : eta;
    long double s = 0, p = 1;
    for (std::size_t n = 0; n < b.size() && n <= n_max; ++n, p *= x) s += b[n] * p;
    return s;
}

CoefficientSequence mean_sequence(const Derivation& d) {
    if (!d.model->velocity())
        throw UsageError("model '" + d.model->name() + "' has no velocity statement (no mean series)");
    std::vector<long double> a;
    for (const auto& e : d.mean_velocity) a.push_back(to_long_double(e));
    long double odd = 0, even = 0;
    for (std::size_t j = 0; j < a.size(); ++j) (j % 2 ? odd : even) = std::max(j % 2 ? odd : even, std::fabs(a[j]));
    CoefficientSequence s;
    s.name = "mean(" + *d.model->velocity() + ")";
    s.stride = odd <= 1e-30L * even ? 2 : 1;
    for (std::size_t j = 0; j < a.size(); j += static_cast<std::size_t>(s.stride)) s.b.push_back(a[j]);
    return s;
}

CoefficientSequence constant_sequence(const Derivation& d, const std::string& name) {
    std::vector<long double> a;
    for (const auto& e : d.constants.at(name)) a.push_back(to_long_double(e));
    long double odd = 0, even = 0;
    for (std::size_t j = 0; j < a.size(); ++j) (j % 2 ? odd : even) = std::max(j % 2 ? odd : even, std::fabs(a[j]));
    CoefficientSequence s;
    s.name = name;
    s.stride = odd <= 1e-30L * even ? 2 : 1;
    for (std::size_t j = 0; j < a.size(); j += static_cast<std::size_t>(s.stride)) s.b.push_back(a[j]);
    return s;
}

namespace {

// Decimal digits the coefficients of d carry: 16 for complex<double>, D for
// cln-float(D), exact otherwise (given as 1000).
int coefficient_digits(const Derivation& d) {
    if (d.ring == "complex<double>") return 16;
    if (d.ring.rfind("cln-float(", 0) == 0) return std::atoi(d.ring.c_str() + 10);
    return 1000;
}

}  // namespace

CoefficientSequence point_sequence(const Derivation& d, const std::string& series, long double tau) {
    CoefficientSequence s;
    std::ostringstream name;
    name << series << "(tau=" << static_cast<double>(tau) << ")";
    s.name = name.str();
    // The harmonics of order j nearly cancel at most tau: for 1/(a + eta cos tau) at
    // tau = pi/4 the sum is ~1e-14 of its terms at j = 100. Summed in long double that
    // leaves ~5 digits, noise that the Pade approximants fit with stable spurious poles
    // inside the radius (docs/radius.md). So a tau that is a multiple of pi/4 (all of
    // the estimator's) is summed in the coefficients' own precision, cos and sin at 60
    // digits, and only the sum is rounded to long double.
    const int digits = coefficient_digits(d);
    const long double quarters = tau / (M_PIl / 4);
    const bool exact_angle = std::fabs(quarters - std::round(quarters)) < 1e-12L && digits > 19;
    const int q = static_cast<int>(std::lround(quarters));
    // What survives the cancellation below the coefficients' precision is noise, not a coefficient.
    const long double floor = exact_angle ? std::pow(10.0L, -std::min(digits - 4, 4000)) : 1e-16L;
    ScopedDigits scoped(60);
    const auto as_number = [](const GiNaC::ex& e) { return GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e)).real(); };
    std::map<int, std::pair<GiNaC::numeric, GiNaC::numeric>> trig;  // k -> (cos k tau, sin k tau)
    for (const HarmonicList& order : d.series.at(series)) {
        long double v = 0, scale = 0;
        GiNaC::numeric sum = 0;
        for (const Harmonic& h : order) {
            const long double c = to_long_double(h.cos), si = to_long_double(h.sin);
            scale += std::fabs(c) + std::fabs(si);
            if (exact_angle) {
                auto it = trig.find(h.k);
                if (it == trig.end()) {
                    const GiNaC::ex angle = GiNaC::numeric(h.k * q, 4) * GiNaC::Pi;
                    it = trig.emplace(h.k, std::pair{as_number(GiNaC::cos(angle)), as_number(GiNaC::sin(angle))}).first;
                }
                sum += as_number(h.cos) * it->second.first + as_number(h.sin) * it->second.second;
            } else {
                v += c * std::cos(h.k * tau) + si * std::sin(h.k * tau);
            }
        }
        if (exact_angle) v = to_long_double(sum);
        s.b.push_back(std::fabs(v) <= floor * scale ? 0.0L : v);
    }
    return s;
}

CoefficientSequence harmonic_max_sequence(const Derivation& d, const std::string& series) {
    CoefficientSequence s;
    s.name = "max_k |" + series + "_j^k|";
    for (const HarmonicList& order : d.series.at(series)) {
        long double m = 0;
        for (const Harmonic& h : order) m = std::max(m, std::hypot(to_long_double(h.cos), to_long_double(h.sin)));
        s.b.push_back(m);
    }
    return s;
}

}  // namespace bristlebot::resum
