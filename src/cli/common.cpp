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

std::shared_ptr<const Model> load_model(const std::string& path_or_name) {
    // A path (contains '/' or ends in .model) is taken as is; a bare name is
    // looked up in the model directories, never in the current directory
    // (where e.g. the bristlebot executable itself may sit).
    const bool is_path = path_or_name.find('/') != std::string::npos ||
                         (path_or_name.size() > 6 && path_or_name.substr(path_or_name.size() - 6) == ".model");
    fs::path p(path_or_name);
    if (!is_path) {
        p.clear();
        // A bare name: look in $BRISTLEBOT_DERIVATIONS, the source tree, the install tree.
        std::vector<fs::path> dirs;
        if (const char* env = std::getenv("BRISTLEBOT_DERIVATIONS")) dirs.emplace_back(env);
        dirs.emplace_back(BRISTLEBOT_DERIVATIONS_DIR);
        dirs.emplace_back(BRISTLEBOT_INSTALLED_DERIVATIONS_DIR);
        for (const auto& d : dirs) {
            const fs::path candidate = d / (path_or_name + ".model");
            if (fs::exists(candidate)) {
                p = candidate;
                break;
            }
        }
    }
    if (p.empty() || !fs::is_regular_file(p)) throw UsageError("model '" + path_or_name + "' not found (a path or a name under derivations/)");
    return std::make_shared<const Model>(Model::from_file(p.string()));
}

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
