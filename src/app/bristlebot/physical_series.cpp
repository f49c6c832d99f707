#include "app/bristlebot/physical_series.h"

#include <cstring>

#include "model/parameter_point.h"
#include "numerics/numeric_failure.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>
#include <string>

namespace bristlebot::physical {

namespace {

// Shortest decimal that reads back as the same double (for messages).
std::string decimal(double v) {
    char buf[40];
    for (int digits = 15; digits <= 17; ++digits) {
        std::snprintf(buf, sizeof buf, "%.*g", digits, v);
        if (std::strtod(buf, nullptr) == v) break;
    }
    return buf;
}

// The simplest fraction p/q within relative distance rel of v (continued
// fraction convergents), exact. The exact reversal run's cost grows with the
// size of its rational inputs; a 17-digit decimal makes it ~2x slower than a
// convergent with the same accuracy in double.
GiNaC::numeric nearby_fraction(double v, double rel, const std::string& what) {
    const double x = std::fabs(v);
    long long p0 = 0, q0 = 1, p1 = 1, q1 = 0;  // convergents p_{k-1}/q_{k-1}, p_k/q_k
    double r = x;
    for (int k = 0; k < 40; ++k) {
        const double a = std::floor(r);
        if (a > 1e15 || static_cast<double>(q1) * a > 1e15) break;
        const long long ai = static_cast<long long>(a);
        const long long p2 = ai * p1 + p0, q2 = ai * q1 + q0;
        p0 = p1, q0 = q1, p1 = p2, q1 = q2;
        if (std::fabs(static_cast<double>(p1) / static_cast<double>(q1) - x) <= rel * x || r == a) break;
        r = 1.0 / (r - a);
    }
    if (q1 == 0 || std::fabs(static_cast<double>(p1) / static_cast<double>(q1) - x) > rel * x)
        return exact_decimal(v, what);
    const GiNaC::numeric f = GiNaC::numeric(static_cast<long>(p1)) / GiNaC::numeric(static_cast<long>(q1));
    return v < 0 ? -f : f;
}

double min_over_period(const Derivation& d, const std::string& name, double s) {
    const auto it = d.series.find(name);
    if (it == d.series.end()) return std::numeric_limits<double>::quiet_NaN();
    // Decimal harmonics of sum_j s^j x_j (k = 0: the constant, in cos).
    std::vector<std::pair<int, std::pair<double, double>>> h;
    for (std::size_t j = 0; j < it->second.size(); ++j) {
        const double sj = std::pow(s, static_cast<double>(j));
        for (const Harmonic& k : it->second[j]) h.push_back({k.k, {sj * d.value(k.cos), sj * d.value(k.sin)}});
    }
    constexpr int samples = 512;
    double lo = std::numeric_limits<double>::infinity();
    for (int i = 0; i < samples; ++i) {
        const double tau = 2 * M_PI * i / samples;
        double x = 0;
        for (const auto& [k, cs] : h)
            x += (k == 0 ? cs.first : cs.first * std::cos(k * tau) + cs.second * std::sin(k * tau));
        lo = std::min(lo, x);
    }
    return lo;
}

// Amplitude sum_k |(cos_k, sin_k)| of s^j x_j for the highest nonzero j, over that of s x_1.
double tail_ratio(const Derivation& d, const std::string& name, double s) {
    const auto it = d.series.find(name);
    if (it == d.series.end() || it->second.size() < 2) return 0;
    const auto amplitude = [&](std::size_t j) {
        double a = 0;
        for (const Harmonic& k : it->second[j]) a += std::hypot(d.value(k.cos), d.value(k.sin));
        return std::pow(s, static_cast<double>(j)) * a;
    };
    std::size_t last = it->second.size() - 1;
    while (last > 1 && amplitude(last) == 0) --last;
    return last > 1 ? amplitude(last) / amplitude(1) : 0;
}

}  // namespace

double SeriesAtPoint::vbar(int K) const {
    double sum = 0;
    for (int j = 0; j <= K && j < static_cast<int>(mean_w.size()); ++j)
        sum += std::pow(r0, j) * mean_w[static_cast<std::size_t>(j)];
    return velocity_scale * sum;
}

namespace {
// The fields of a SeriesAtPoint in one order, for both directions.
template <class Visit>
void fields(SeriesAtPoint& s, Visit&& visit) {
    for (double* x : {&s.Omega, &s.normalized.xi, &s.normalized.lambda, &s.normalized.omega, &s.normalized.alpha,
                      &s.normalized.eps, &s.r0, &s.c, &s.eta_leading, &s.min_n, &s.velocity_scale, &s.n_tail_ratio})
        visit(*x);
}
}  // namespace

std::string series_bytes(const SeriesAtPoint& s_in) {
    SeriesAtPoint s = s_in;
    std::string out;
    auto put = [&](double x) { out.append(reinterpret_cast<const char*>(&x), sizeof x); };
    fields(s, put);
    const double count = static_cast<double>(s.mean_w.size());
    put(count);
    for (double w : s.mean_w) put(w);
    return out;
}

SeriesAtPoint series_from_bytes(const std::string& bytes) {
    SeriesAtPoint s;
    std::size_t at = 0;
    auto get = [&](double& x) {
        if (at + sizeof x > bytes.size()) throw InternalError("a worker's series at a point is truncated");
        std::memcpy(&x, bytes.data() + at, sizeof x);
        at += sizeof x;
    };
    fields(s, get);
    double count = 0;
    get(count);
    s.mean_w.resize(static_cast<std::size_t>(count));
    for (double& w : s.mean_w) get(w);
    if (at != bytes.size()) throw InternalError("a worker's series at a point has trailing bytes");
    return s;
}

SeriesAtPoint series_at(const std::shared_ptr<const Model>& forced_model, const Robot& robot, double Omega, int order) {
    SeriesAtPoint s;
    s.Omega = Omega;
    const PhysicalParams p = robot_at(robot, Omega);
    s.normalized = normalize(p);
    s.r0 = forcing_r0(p);
    s.c = s.normalized.eps / (s.r0 * s.r0);
    s.velocity_scale = s.normalized.eps * p.L * std::cos(p.alpha) * Omega;
    for (const auto& [what, v] : {std::pair<const char*, double>{"lambda", s.normalized.lambda},
                                  {"omega", s.normalized.omega},
                                  {"c", s.c},
                                  {"r0", s.r0},
                                  {"tan(alpha)", std::tan(p.alpha)}})
        if (!std::isfinite(v) || !(v > 0))
            throw NumericFailure("at f = " + decimal(Omega / (2 * M_PI)) + " Hz the normalized parameter " + what +
                                 " = " + decimal(v) + " is not a finite positive number: check the robot's quantities");
    // Each double as the shortest decimal that reads back as it (exact_decimal).
    const ParameterPoint point = ParameterPoint::from_doubles(
        {{"lambda", s.normalized.lambda}, {"omega", s.normalized.omega}, {"tan_alpha", std::tan(p.alpha)}, {"c", s.c}},
        *forced_model);
    DerivationOptions opt;
    opt.order = order;
    opt.ring = RingKind::Double;
    opt.reversal = false;
    const Derivation d = derive(forced_model, point, opt);
    for (const GiNaC::ex& m : d.mean_velocity) s.mean_w.push_back(d.value(m));
    s.min_n = min_over_period(d, "n", s.r0);
    s.n_tail_ratio = tail_ratio(d, "n", s.r0);
    // rho_omega: f's first harmonic is omega^2 rho eta at leading order; here it is omega^2 r0,
    // and the forced n_1 has amplitude 1/rho (n = 1 + eta sin(...)).
    const double n1c = d.value(d.cos_coefficient("n", 1, 1)), n1s = d.value(d.sin_coefficient("n", 1, 1));
    s.eta_leading = s.r0 * std::hypot(n1c, n1s);
    return s;
}

void check_forced_model(const Model& m) {
    // What series_at reads: the forced route's r0-series of n, w at
    // (lambda, omega, tan_alpha, c). The tuned route (series in eta, with a
    // forcing output) runs too, but gives a different expansion at the same
    // numbers: refuse it rather than print its values as the robot's.
    const bool forced = m.small().get_name() == "r0" && !m.forcing() && m.velocity() && m.function("n") &&
                        m.function("n")->unknown && m.parameter_symbol("lambda") && m.parameter_symbol("omega") &&
                        m.parameter_symbol("c") && m.parameter_symbol("tan_alpha");
    if (!forced)
        throw UsageError("model '" + m.name() +
                         "' cannot be used by sweep: it needs the forced route (small parameter r0, " +
                         "f = omega^2 r0 sin(tau) given, n unknown), e.g. --model bristlebot_forced");
}

ReversalPrediction predict_reversal(const std::shared_ptr<const Model>& forced_model, const Robot& robot) {
    ReversalPrediction r;
    r.Omega_leading = unit_omega_frequency(robot);
    r.r0 = robot_r0(robot);
    r.eps = robot_eps(robot);
    const double c = r.eps / (r.r0 * r.r0);
    // omega symbolic, lambda at omega = 1: exact (symbolic-in-omega) run; order 6 gives delta_2, delta_4.
    // Inputs within 1e-14 of the robot's values (far below the series' own
    // truncation error), as small fractions: see nearby_fraction.
    const ParameterPoint point =
        ParameterPoint::from_values({{"lambda", nearby_fraction(robot_lambda_at_unit_omega(robot), 1e-14, "lambda")},
                                     {"tan_alpha", nearby_fraction(std::tan(robot.alpha), 1e-14, "tan_alpha")},
                                     {"c", nearby_fraction(c, 1e-14, "c")}},
                                    *forced_model);
    DerivationOptions opt;
    opt.order = 6;
    const Derivation d = derive(forced_model, point, opt);
    if (d.omega_inv.size() < 5) throw NumericFailure("the engine gave no reversal series through r0^4");
    r.delta2 = d.value(d.omega_inv[2]);
    r.delta4 = d.value(d.omega_inv[4]);
    const double r2 = r.r0 * r.r0;
    r.Omega_2 = r.Omega_leading * (1 + r2 * r.delta2);
    r.Omega_4 = r.Omega_leading * (1 + r2 * r.delta2 + r2 * r2 * r.delta4);
    // 1 + r0^2 delta_2 + r0^4 delta_4 <= 0 means the corrections are not small:
    // r0 is far outside the series' range and there is no reversal to predict.
    for (const auto& [what, v] : {std::pair<const char*, double>{"leading", r.Omega_leading},
                                  {"through r0^2", r.Omega_2},
                                  {"through r0^4", r.Omega_4}})
        if (!std::isfinite(v) || !(v > 0))
            throw NumericFailure(std::string("the predicted reversal frequency (") + what + ") is " +
                                 decimal(v / (2 * M_PI)) + " Hz, not a positive frequency: r0 = " + decimal(r.r0) +
                                 " is too large for the series (lower m_e*e or stiffen the legs)");
    return r;
}

}  // namespace bristlebot::physical
