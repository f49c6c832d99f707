// Benchmark of the emitters and the generated code (not a test):
// evaluations per second of the generated mean velocity (order 4,
// symbolic) and of theta(eta, tau) (order 6), and the time to emit the
// order-6 LaTeX and C++ (derivation time reported separately). Medians.
#include "emit/cpp_code.h"
#include "emit/latex_document.h"

#include "bristlebot_order4.h"
#include "bristlebot_order6.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <vector>

namespace {

using clock_type = std::chrono::steady_clock;

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

// Median over `repeats` of evaluations per second of n calls.
double rate(int repeats, long n, const std::function<double(long)>& body) {
    std::vector<double> r;
    volatile double sink = 0;
    // Calibrate n so one repeat takes about 0.2 s.
    for (long m = 16;; m *= 4) {
        const auto t0 = clock_type::now();
        sink = sink + body(m);
        const double s = std::chrono::duration<double>(clock_type::now() - t0).count();
        if (s > 0.02 || m > n) { n = std::max<long>(16, static_cast<long>(m * 0.2 / std::max(s, 1e-9))); break; }
    }
    for (int i = 0; i < repeats; ++i) {
        const auto t0 = clock_type::now();
        sink = sink + body(n);
        const double s = std::chrono::duration<double>(clock_type::now() - t0).count();
        r.push_back(n / s);
    }
    return median(r);
}

double seconds(int repeats, const std::function<void()>& body) {
    std::vector<double> t;
    for (int i = 0; i < repeats; ++i) {
        const auto t0 = clock_type::now();
        body();
        t.push_back(std::chrono::duration<double>(clock_type::now() - t0).count());
    }
    return median(t);
}

}  // namespace

int main() {
    namespace g4 = bristlebot::generated::order4;
    namespace g6 = bristlebot::generated::order6;
    g4::Parameters p{};
    g4::set_parameter(p, "xi", 2.0);
    g4::set_parameter(p, "lambda", 0.5);
    g4::set_parameter(p, "omega", 2.0);
    g4::set_parameter(p, "c", 1.0 / 3);
    g4::set_parameter(p, "tan_alpha", 0.75);
    const long n = 2000000;
    auto mv = [&](double (*f)(const g4::Parameters&)) {
        return rate(7, n, [&, f](long m) {
            double s = 0;
            g4::Parameters q = p;
            for (long i = 0; i < m; ++i) {
                q.xi = 2.0 + 1e-9 * static_cast<double>(i & 1023);
                s += f(q);
            }
            return s;
        });
    };
    std::printf("order 4 mean velocity <w_4> (double-double sums): %.3g evaluations/s\n", mv(&g4::mean_velocity_4));
    std::printf("order 4 mean velocity <w_4> (again, check)   : %.3g evaluations/s\n", mv(&g4::mean_velocity_4));
    std::printf("order 4 mean velocity <w_2> (closed form):        %.3g evaluations/s\n", mv(&g4::mean_velocity_2));
    std::printf("order 4 coefficients(p), all at once:              %.3g evaluations/s\n",
                rate(7, 20000, [&](long m) {
                    double s = 0;
                    g4::Parameters q = p;
                    for (long i = 0; i < m; ++i) {
                        q.xi = 2.0 + 1e-9 * static_cast<double>(i & 1023);
                        s += g4::coefficients(q).theta_cos[4][0];
                    }
                    return s;
                }));
    const g6::Coefficients c6 = g6::coefficients(g6::Parameters{});
    std::printf("order 6 theta(eta, tau) from coefficients (at %s): %.3g evaluations/s\n", BRISTLEBOT_ORDER6_AT,
                rate(7, n, [&](long m) {
                    double s = 0;
                    for (long i = 0; i < m; ++i) s += g6::theta(c6, 0.1, 1e-6 * static_cast<double>(i));
                    return s;
                }));

    using namespace bristlebot;
    auto model = std::make_shared<const Model>(Model::from_file(BRISTLEBOT_DERIVATIONS_DIR "/bristlebot.model"));
    DerivationOptions opts;
    opts.order = 6;
    Derivation d6;
    const double derive6 = seconds(3, [&] { d6 = derive(model, ParameterPoint::parse(BRISTLEBOT_ORDER6_AT, *model), opts); });
    std::size_t bytes = 0;
    const double latex6 = seconds(5, [&] { bytes = latex_document(d6).size(); });
    std::size_t cbytes = 0;
    const double cpp6 = seconds(5, [&] { const CppCode c = cpp_code(d6, "bristlebot_order6"); cbytes = c.header.size() + c.source.size(); });
    std::printf("order 6 at the point: derive %.3f s, LaTeX %.3f s (%zu bytes), C++ %.3f s (%zu bytes)\n", derive6, latex6, bytes,
                cpp6, cbytes);
    opts.order = 4;
    Derivation d4;
    const double derive4 = seconds(1, [&] { d4 = derive(model, ParameterPoint{}, opts); });
    const double latex4 = seconds(3, [&] { bytes = latex_document(d4).size(); });
    const double cpp4 = seconds(3, [&] { const CppCode c = cpp_code(d4, "bristlebot_order4"); cbytes = c.header.size() + c.source.size(); });
    std::printf("order 4 symbolic:     derive %.3f s, LaTeX %.3f s (%zu bytes), C++ %.3f s (%zu bytes)\n", derive4, latex4, bytes,
                cpp4, cbytes);
    return 0;
}
