// A progress bar on stderr, drawn only when enabled (the caller passes
// isatty(stderr)) and only once the run has lasted longer than one second,
// so short or redirected runs print nothing.
#pragma once

#include <chrono>
#include <cstddef>

namespace bristlebot::physical {

class ProgressBar {
public:
    ProgressBar(bool enabled, std::size_t total);
    void update(std::size_t done);
    void finish();  // clears the line if anything was drawn

private:
    bool enabled_, drawn_ = false;
    std::size_t total_, last_ = static_cast<std::size_t>(-1);
    std::chrono::steady_clock::time_point start_;
};

}  // namespace bristlebot::physical
