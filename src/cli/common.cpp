#include "cli/command.h"
#include "app/request_cost.h"
#include "emit/output_file.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace bristlebot::cli {

namespace fs = std::filesystem;

int parse_order(const std::string& text) {
    // Beyond this a run is impractical even in double (time grows like K^3.4,
    // docs/benchmarks.md), so a typo gets an error instead of a hang.
    constexpr int max_order = 2000;
    const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
    if (!digits) throw UsageError("--order must be a non-negative integer (got '" + excerpt(text) + "')");
    const std::size_t first = std::min(text.find_first_not_of('0'), text.size() - 1);
    if (text.size() - first > 4 || std::stoi(text.substr(first)) > max_order)
        throw UsageError("--order " + excerpt(text) + " is too large (at most " + std::to_string(max_order) + ")");
    return std::stoi(text.substr(first));
}

void check_cost(const std::string& request, double seconds, bool yes) {
    app::check_cost(request, seconds, yes, app::kCommandLine);
}

OrderProgress::OrderProgress() : enabled_(isatty(fileno(stderr)) != 0), start_(std::chrono::steady_clock::now()) {}

OrderProgress::~OrderProgress() { clear(); }

void OrderProgress::clear() {
    if (drawn_) std::fprintf(stderr, "\r%*s\r", 70, "");
    std::fflush(stderr);
    drawn_ = false;
}

void OrderProgress::attach(DerivationOptions& options) {
    if (!enabled_) return;
    options.progress = [this](const char* stage, int j, int K) {
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
        if (elapsed < 1.0) return;
        std::fprintf(stderr, "\r%-8s order %d of %d done, %.1f s   ", stage, j, K, elapsed);
        std::fflush(stderr);
        drawn_ = true;
    };
}

std::string excerpt(const std::string& text) {
    // At most 40 printable characters of what the user wrote: a 100 000-digit
    // option or a binary file is not echoed whole.
    std::string s;
    for (const char c : text) {
        if (s.size() >= 40) return s + "...";
        s += (c >= 0x20 && c < 0x7f) ? c : '?';
    }
    return s;
}

}  // namespace bristlebot::cli
