#include "physical/progress_bar.h"

#include <cstdio>

namespace bristlebot::physical {

ProgressBar::ProgressBar(bool enabled, std::size_t total)
    : enabled_(enabled), total_(total ? total : 1), start_(std::chrono::steady_clock::now()) {}

void ProgressBar::update(std::size_t done) {
    if (!enabled_ || done == last_) return;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (elapsed < 1.0) return;
    last_ = done;
    constexpr int width = 40;
    const int filled = static_cast<int>(width * done / total_);
    std::fprintf(stderr, "\r[%-*.*s] %3zu%% %5.1f s", width, filled,
                 "========================================", 100 * done / total_, elapsed);
    std::fflush(stderr);
    drawn_ = true;
}

void ProgressBar::finish() {
    if (drawn_) std::fprintf(stderr, "\r%*s\r", 60, "");
    drawn_ = false;
}

}  // namespace bristlebot::physical
