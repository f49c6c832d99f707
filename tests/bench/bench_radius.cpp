// Benchmark of the numeric coefficient rings (issue 6; not a test): wall
// time (median of repeats) and peak resident memory of
// `derive --order K --numeric [--digits 50]` at the default point against K,
// and the growth exponents p in time ~ K^p, memory ~ K^q fitted (least
// squares in log-log) over the rows. Each derivation runs in a child
// process so that its peak RSS (wait4) is its own, not a running maximum.
// Usage: bench_radius [max_double_order] [max_float_order] [repeats]
#include "engine/derivation.h"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace bristlebot;

namespace {

struct Sample {
    double seconds = 0, peak_mib = 0;
};

// One derivation in a child process: its wall time (through a pipe) and peak RSS.
Sample measure(const std::shared_ptr<const Model>& model, const ParameterPoint& pt, const DerivationOptions& o) {
    int fd[2];
    if (pipe(fd) != 0) std::exit(1);
    const pid_t pid = fork();
    if (pid == 0) {
        close(fd[0]);
        const auto t0 = std::chrono::steady_clock::now();
        const Derivation d = derive(model, pt, o);
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (write(fd[1], &s, sizeof s) != sizeof s) _exit(1);
        _exit(d.mean_velocity.empty() ? 1 : 0);
    }
    close(fd[1]);
    Sample r;
    if (read(fd[0], &r.seconds, sizeof r.seconds) != sizeof r.seconds) r.seconds = NAN;
    close(fd[0]);
    int status = 0;
    rusage u{};
    wait4(pid, &status, 0, &u);
    r.peak_mib = static_cast<double>(u.ru_maxrss) / 1024.0;
    return r;
}

double slope(const std::vector<double>& x, const std::vector<double>& y) {
    double mx = 0, my = 0, sxy = 0, sxx = 0;
    for (std::size_t i = 0; i < x.size(); ++i) mx += std::log(x[i]) / x.size(), my += std::log(y[i]) / y.size();
    for (std::size_t i = 0; i < x.size(); ++i) {
        sxy += (std::log(x[i]) - mx) * (std::log(y[i]) - my);
        sxx += (std::log(x[i]) - mx) * (std::log(x[i]) - mx);
    }
    return sxy / sxx;
}

void series(const std::shared_ptr<const Model>& model, const ParameterPoint& pt, RingKind ring, int max_order,
            int repeats) {
    DerivationOptions o;
    o.reversal = false;
    o.ring = ring;
    o.digits = 50;
    const char* label = ring == RingKind::Double ? "complex<double>" : "cln-float(50)";
    std::vector<double> Ks, ts, ms;
    for (int K = 25; K <= max_order; K *= 2) {
        std::vector<double> times;
        double peak = 0;
        for (int r = 0; r < repeats; ++r) {
            o.order = K;
            const Sample s = measure(model, pt, o);
            times.push_back(s.seconds);
            peak = std::max(peak, s.peak_mib);
        }
        std::sort(times.begin(), times.end());
        const double median = times[times.size() / 2];
        std::printf("| %-15s | %4d | %9.3f s | %7.1f MiB |\n", label, K, median, peak);
        Ks.push_back(K);
        ts.push_back(median);
        ms.push_back(peak);
    }
    if (Ks.size() >= 2) {
        // Growth over the two highest orders (the lowest are dominated by start-up costs).
        const std::vector<double> k2(Ks.end() - 2, Ks.end()), t2(ts.end() - 2, ts.end()), m2(ms.end() - 2, ms.end());
        std::printf("| %-15s | growth | time ~ K^%.2f | memory ~ K^%.2f (last two rows) |\n", label, slope(k2, t2),
                    slope(k2, m2));
    }
}

}  // namespace

int main(int argc, char** argv) {
    const int max_double = argc > 1 ? std::atoi(argv[1]) : 200;
    const int max_float = argc > 2 ? std::atoi(argv[2]) : 100;
    const int repeats = argc > 3 ? std::atoi(argv[3]) : 3;
    const auto model = std::make_shared<const Model>(Model::from_file(BRISTLEBOT_DERIVATIONS_DIR "/bristlebot.model"));
    const ParameterPoint pt = ParameterPoint::parse("xi=2,lambda=1/2,tan_alpha=3/4,c=1/3", *model);
    std::printf(
        "numeric rings at xi=2, lambda=1/2, tan_alpha=3/4, c=1/3 (median of %d, peak RSS of the child process)\n",
        repeats);
    std::printf("| ring            |    K |    median   |   peak RSS  |\n|---|---|---|---|\n");
    series(model, pt, RingKind::Double, max_double, repeats);
    series(model, pt, RingKind::Float, max_float, repeats);
    return 0;
}
