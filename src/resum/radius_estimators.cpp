#include "resum/radius_estimators.h"

#include "resum/pade.h"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <Eigen/Dense>
#pragma GCC diagnostic pop

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>

namespace bristlebot::resum {

namespace {

using Estimator = std::function<std::optional<long double>(const std::vector<long double>& b, int n)>;

// Least squares fit of y against the columns of X; the coefficients.
std::vector<long double> least_squares(const std::vector<std::vector<long double>>& X,
                                       const std::vector<long double>& y) {
    const int rows = static_cast<int>(y.size()), cols = static_cast<int>(X.size());
    Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic> A(rows, cols);
    Eigen::Matrix<long double, Eigen::Dynamic, 1> v(rows);
    for (int r = 0; r < rows; ++r) {
        v(r) = y[static_cast<std::size_t>(r)];
        for (int c = 0; c < cols; ++c) A(r, c) = X[static_cast<std::size_t>(c)][static_cast<std::size_t>(r)];
    }
    const Eigen::Matrix<long double, Eigen::Dynamic, 1> c = A.colPivHouseholderQr().solve(v);
    return std::vector<long double>(c.data(), c.data() + cols);
}

// Straight line y = alpha + beta / m through (m, y); returns alpha.
long double intercept_in_inverse_m(const std::vector<long double>& m, const std::vector<long double>& y) {
    std::vector<long double> one(m.size(), 1.0L), inv;
    for (long double v : m) inv.push_back(1 / v);
    return least_squares({one, inv}, y)[0];
}

// Radius in x from coefficients b_0..b_n, root test with envelope fit.
std::optional<long double> root_estimate(const std::vector<long double>& b, int n) {
    const int w = std::max(2, n / 8);  // envelope window: bridges the dips of an oscillating sequence
    std::vector<long double> one, m, logm, y;
    for (int k = n / 2; k + w <= n; ++k) {
        long double e = 0;
        for (int i = std::max(0, k - w); i <= k + w; ++i) e = std::max(e, std::fabs(b[static_cast<std::size_t>(i)]));
        if (!(e > 0)) continue;
        one.push_back(1);
        m.push_back(k);
        logm.push_back(std::log(static_cast<long double>(k)));
        y.push_back(std::log(e));
    }
    if (y.size() < 4) return std::nullopt;
    const auto c = least_squares({one, m, logm}, y);
    return std::exp(-c[1]);
}

std::optional<long double> ratio_estimate(const std::vector<long double>& b, int n, bool& complex_pair) {
    std::vector<long double> m, t;
    int positive = 0, negative = 0;
    for (int k = std::max(1, n / 2); k <= n; ++k) {
        const long double prev = b[static_cast<std::size_t>(k - 1)];
        if (prev == 0) continue;
        const long double r = b[static_cast<std::size_t>(k)] / prev;
        (r > 0 ? positive : negative)++;
        m.push_back(k);
        t.push_back(r);
    }
    if (t.size() < 4) return std::nullopt;
    complex_pair = positive > 0 && negative > 0;
    if (!complex_pair) {
        const long double alpha = intercept_in_inverse_m(m, t);
        return alpha == 0 ? std::nullopt : std::optional<long double>(1 / std::fabs(alpha));
    }
    m.clear();
    t.clear();
    for (int k = std::max(3, n / 2); k + 1 <= n; ++k) {
        auto B = [&](int i) { return b[static_cast<std::size_t>(i)]; };
        const long double num = B(k + 1) * B(k - 1) - B(k) * B(k);
        const long double den = B(k) * B(k - 2) - B(k - 1) * B(k - 1);
        if (den == 0) continue;
        m.push_back(k);
        t.push_back(std::sqrt(std::fabs(num / den)));
    }
    if (t.size() < 4) return std::nullopt;
    const long double alpha = intercept_in_inverse_m(m, t);
    return alpha > 0 ? std::optional<long double>(1 / alpha) : std::nullopt;
}

// The approximants [n - M/M] for the largest M <= n/2 that is not singular,
// and its neighbours [n-1-M/M], [n-M+1/M-1], [n-2-M/M]: the stable poles.
std::optional<long double> pade_estimate(const std::vector<long double>& b, int n) {
    std::vector<long double> head(b.begin(), b.begin() + n + 1);
    std::vector<std::vector<Complex>> poles;
    std::vector<Complex> zeros;
    int M = n / 2;
    for (; M >= 1; --M) {
        try {
            const Pade main = pade(head, n - M, M);
            poles.push_back(main.poles());
            zeros = main.zeros();
            break;
        } catch (const PadeError&) {
        }
    }
    if (poles.empty()) return std::nullopt;
    for (auto [L, MM] :
         {std::pair{n - 1 - M, M}, std::pair{n - M + 1, M - 1}, std::pair{n - 2 - M, M}, std::pair{n - M - 1, M - 1}}) {
        if (L < 0 || MM < 1) continue;
        try {
            poles.push_back(pade(head, L, MM).poles());
        } catch (const PadeError&) {
        }
    }
    std::vector<Complex> main = poles[0];
    std::sort(main.begin(), main.end(), [](const Complex& x, const Complex& y) { return std::abs(x) < std::abs(y); });
    for (const Complex& z : main) {
        if (!(std::abs(z) > 1e-12L)) continue;
        // A Froissart doublet: a pole cancelled by a zero next to it, the
        // approximant's way of fitting noise in the coefficients.
        bool doublet = false;
        for (const Complex& w : zeros) doublet = doublet || std::abs(w - z) < 1e-4L * std::abs(z);
        if (doublet) continue;
        int seen = 0;
        for (std::size_t a = 1; a < poles.size(); ++a)
            for (const Complex& w : poles[a])
                if (std::abs(w - z) < 1e-2L * std::abs(z)) {
                    ++seen;
                    break;
                }
        if (seen >= 2 || (seen >= 1 && poles.size() == 2)) return std::abs(z);
    }
    return std::nullopt;
}

// Runs an estimator at n = N/2, 5N/8, 3N/4, 7N/8, N; settles on the last.
RadiusEstimate settle(const std::string& method, int stride, int N,
                      const std::function<std::optional<long double>(int)>& at) {
    RadiusEstimate r;
    r.method = method;
    std::vector<double> values;
    for (int i = 4; i <= 8; ++i) {
        const int n = N * i / 8;
        const auto x = at(n);
        if (!x || !std::isfinite(static_cast<double>(*x)) || !(*x > 0)) continue;
        const double eta = static_cast<double>(stride == 2 ? std::sqrt(*x) : *x);
        r.history.emplace_back(n * stride, eta);
    }
    if (r.history.empty() || r.history.back().first != N * stride) {
        r.note = "no estimate at the highest order";
        return r;
    }
    r.ok = true;
    r.radius = r.history.back().second;
    // Spread of the estimates from the last three orders.
    for (std::size_t i = r.history.size() >= 3 ? r.history.size() - 3 : 0; i + 1 < r.history.size(); ++i)
        r.error = std::max(r.error, std::fabs(r.history[i].second - r.radius));
    if (r.history.size() < 2) r.error = std::numeric_limits<double>::infinity();
    return r;
}

int last_index(const CoefficientSequence& s) { return static_cast<int>(s.b.size()) - 1; }

}  // namespace

RadiusEstimate root_test(const CoefficientSequence& s) {
    return settle("root test", s.stride, last_index(s), [&](int n) { return root_estimate(s.b, n); });
}

RadiusEstimate domb_sykes(const CoefficientSequence& s) {
    bool pair = false, any_pair = false;
    RadiusEstimate r = settle("Domb-Sykes", s.stride, last_index(s), [&](int n) {
        auto x = ratio_estimate(s.b, n, pair);
        any_pair = any_pair || pair;
        return x;
    });
    if (pair)
        r.note = "ratios change sign: complex pair, Mercer-Roberts variant";
    else if (any_pair)
        r.note = "ratios changed sign at lower orders";
    return r;
}

RadiusEstimate pade_pole(const std::vector<CoefficientSequence>& samples) {
    RadiusEstimate best;
    best.method = "Pade pole";
    best.note = "no stable pole";
    for (const CoefficientSequence& s : samples) {
        // A sample where the function does not depend on eta (x(tau) = x_0 at a
        // node of every harmonic) has only rounding noise beyond b_0, whose
        // approximants have meaningless poles.
        long double head = 0, tail = 0;
        for (std::size_t n = 0; n < s.b.size(); ++n)
            (n == 0 ? head : tail) = std::max(n == 0 ? head : tail, std::fabs(s.b[n]));
        if (!(tail > 1e-30L * head)) continue;
        RadiusEstimate r = settle("Pade pole", s.stride, last_index(s), [&](int n) { return pade_estimate(s.b, n); });
        if (r.ok && (!best.ok || r.radius < best.radius)) {
            best = r;
            best.note = samples.size() > 1 ? "nearest over tau samples: " + s.name : "";
        }
    }
    return best;
}

}  // namespace bristlebot::resum
