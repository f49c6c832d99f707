// Sub-commands of the bristlebot program. Each registers its options on a
// CLI11 sub-app and returns a runner; errors are reported by main as one
// line with exit status 2 (UsageError, EngineError, NumericFailure, ...).
#pragma once

#include "app/request_cost.h"
#include "emit/output_file.h"
#include "engine/derivation.h"
#include "model/model_library.h"

#include <CLI/CLI.hpp>

#include <chrono>
#include <functional>
#include <memory>
#include <string>

namespace bristlebot::cli {

using Runner = std::function<int()>;

Runner add_derive_command(CLI::App& app);
Runner add_export_command(CLI::App& app);
Runner add_verify_command(CLI::App& app);
Runner add_radius_command(CLI::App& app);
Runner add_sweep_command(CLI::App& app);

// Shared helpers.
int parse_order(const std::string& text);
// A short printable excerpt of user input for an error message.
std::string excerpt(const std::string& text);

// The cost guard of app/request_cost.h in the command line's words (--yes).
using app::estimated_derive_seconds;
void check_cost(const std::string& request, double seconds, bool yes);

// Progress of a long derivation on stderr: one line per order, redrawn in
// place, only when stderr is a terminal and the run has lasted over a
// second; cleared when the object goes away.
class OrderProgress {
public:
    OrderProgress();
    ~OrderProgress();
    OrderProgress(const OrderProgress&) = delete;
    OrderProgress& operator=(const OrderProgress&) = delete;
    // Installs the reporting callback into options (if stderr is a terminal).
    void attach(DerivationOptions& options);
    // True if progress is shown (stderr is a terminal): a phase without
    // per-order reports may print one line of its own, cleared at the end.
    bool enabled() const { return enabled_; }
    void mark_drawn() { drawn_ = true; }
    // Erases the progress line (before the summary is printed on the same terminal).
    void clear();

private:
    bool enabled_, drawn_ = false;
    std::chrono::steady_clock::time_point start_;
};

}  // namespace bristlebot::cli
