// Benchmark of the emitters and the generated code (not a test):
// evaluations per second of the generated mean velocity (order 4,
// symbolic) and of theta(eta, tau) (order 6, symbolic, coefficients at a
// point), and the time to emit the symbolic order-4 and order-6 LaTeX and
// C++ (derivation time reported separately). Medians.
#include "emit/cpp_code.h"
#include "emit/latex_document.h"

#include "bristlebot_order4.h"
#include "bristlebot_order6.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <utility>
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
        if (s > 0.02 || m > n) {
            n = std::max<long>(16, static_cast<long>(m * 0.2 / std::max(s, 1e-9)));
            break;
        }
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
    namespace g4 = bristlebot::generated::bristlebot_order4;
    namespace g6 = bristlebot::generated::bristlebot_order6;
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
    std::printf("order 4 mean velocity <w_4>:                       %.3g evaluations/s\n", mv(&g4::mean_velocity_4));
    std::printf("order 4 mean velocity <w_2> (closed form):        %.3g evaluations/s\n", mv(&g4::mean_velocity_2));
    std::printf("order 4 coefficients(p), all at once:              %.3g evaluations/s\n", rate(7, 20000, [&](long m) {
                    double s = 0;
                    g4::Parameters q = p;
                    for (long i = 0; i < m; ++i) {
                        q.xi = 2.0 + 1e-9 * static_cast<double>(i & 1023);
                        s += g4::coefficients(q).theta_cos[4][0];
                    }
                    return s;
                }));
    g6::Parameters p6{};
    for (const auto& [name, v] : {std::pair<const char*, double>{"xi", 2.0},
                                  {"lambda", 0.5},
                                  {"omega", 2.0},
                                  {"c", 1.0 / 3},
                                  {"tan_alpha", 0.75}})
        g6::set_parameter(p6, name, v);
    const g6::Coefficients c6 = g6::coefficients(p6);
    std::printf("order 6 theta(eta, tau) from coefficients:         %.3g evaluations/s\n", rate(7, n, [&](long m) {
                    double s = 0;
                    for (long i = 0; i < m; ++i) s += g6::theta(c6, 0.1, 1e-6 * static_cast<double>(i));
                    return s;
                }));
    std::printf("order 6 coefficients(p), all at once:              %.3g evaluations/s\n", rate(3, 100, [&](long m) {
                    double s = 0;
                    for (long i = 0; i < m; ++i) s += g6::coefficients(p6).theta_cos[6][0];
                    return s;
                }));

    using namespace bristlebot;
    auto model = std::make_shared<const Model>(Model::from_file(BRISTLEBOT_DERIVATIONS_DIR "/bristlebot.model"));
    DerivationOptions opts;
    for (int K : {4, 6}) {
        opts.order = K;
        Derivation d;
        const double derive_s = seconds(1, [&] { d = derive(model, ParameterPoint{}, opts); });
        std::size_t bytes = 0, cbytes = 0;
        const double latex_s = seconds(K == 6 ? 1 : 3, [&] { bytes = latex_document(d).size(); });
        const double cpp_s = seconds(K == 6 ? 1 : 3, [&] {
            const CppCode c = cpp_code(d, "bristlebot_order" + std::to_string(K));
            cbytes = c.header.size() + c.source.size();
        });
        std::printf("order %d symbolic: derive %.3f s, LaTeX %.3f s (%zu bytes), C++ %.3f s (%zu bytes)\n", K, derive_s,
                    latex_s, bytes, cpp_s, cbytes);
    }
    return 0;
}
