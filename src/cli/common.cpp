#include "cli/command.h"
#include "emit/output_file.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>

namespace bristlebot::cli {

namespace fs = std::filesystem;

int parse_order(const std::string& text) {
    static const std::regex integer(R"(\d+)");
    if (!std::regex_match(text, integer))
        throw UsageError("--order must be a non-negative integer (got '" + text + "')");
    // Beyond this a run is impractical even in double (time grows like K^3.4,
    // docs/benchmarks.md), so a typo gets an error instead of a hang.
    constexpr int max_order = 2000;
    if (text.size() > 4 || std::stoi(text) > max_order)
        throw UsageError("--order " + text + " is too large (at most " + std::to_string(max_order) + ")");
    return std::stoi(text);
}

void write_output(const std::string& path, const std::string& text, bool force) {
    if (path == "-") {
        std::cout << text;
        std::cout.flush();
        return;
    }
    check_output_path(path, force);
    const fs::path target(path);
    const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
    const fs::path tmp = dir / ("." + target.filename().string() + ".tmp");
    {
        std::ofstream out(tmp, std::ios::binary);
        if (!out) throw UsageError("cannot write " + path + ": permission denied or invalid path");
        out << text;
        if (!out) {
            std::error_code ec;
            fs::remove(tmp, ec);
            throw UsageError("cannot write " + path);
        }
    }
    std::error_code ec;
    fs::rename(tmp, target, ec);
    if (ec) {
        fs::remove(tmp, ec);
        throw UsageError("cannot write " + path + ": " + ec.message());
    }
}

}  // namespace bristlebot::cli
