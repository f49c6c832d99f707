// Sub-commands of the bristlebot program. Each registers its options on a
// CLI11 sub-app and returns a runner; errors are reported by main as one
// line with exit status 2 (UsageError, EngineError, NumericFailure, ...).
#pragma once

#include "emit/output_file.h"
#include "engine/derivation.h"
#include "model/model_library.h"

#include <CLI/CLI.hpp>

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

// Shared helpers. Models are looked up by name or path in src/model/model_library.h.
using bristlebot::load_model;
int parse_order(const std::string& text);
// Writes text to path atomically (temporary file + rename); "-" is stdout.
void write_output(const std::string& path, const std::string& text, bool force);

}  // namespace bristlebot::cli
