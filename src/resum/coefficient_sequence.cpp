#include "resum/coefficient_sequence.h"

#include <cmath>
#include <cstdlib>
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

CoefficientSequence point_sequence(const Derivation& d, const std::string& series, long double tau) {
    CoefficientSequence s;
    std::ostringstream name;
    name << series << "(tau=" << static_cast<double>(tau) << ")";
    s.name = name.str();
    for (const HarmonicList& order : d.series.at(series)) {
        long double v = 0, scale = 0;
        for (const Harmonic& h : order) {
            const long double c = to_long_double(h.cos), si = to_long_double(h.sin);
            v += c * std::cos(h.k * tau) + si * std::sin(h.k * tau);
            scale += std::fabs(c) + std::fabs(si);
        }
        // Cancellation down to the rounding of cos/sin (e.g. at a node of
        // every harmonic) leaves noise, not a coefficient.
        s.b.push_back(std::fabs(v) <= 1e-16L * scale ? 0.0L : v);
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
