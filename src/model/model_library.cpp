#include "model/model_library.h"

#include "base/errors.h"

#include <cstdlib>

namespace bristlebot {

namespace fs = std::filesystem;

std::vector<fs::path> derivations_dirs() {
    std::vector<fs::path> dirs;
    if (const char* env = std::getenv("BRISTLEBOT_DERIVATIONS")) dirs.emplace_back(env);
    dirs.emplace_back(BRISTLEBOT_DERIVATIONS_DIR);
    dirs.emplace_back(BRISTLEBOT_INSTALLED_DERIVATIONS_DIR);
    return dirs;
}

std::shared_ptr<const Model> load_model(const std::string& path_or_name) {
    // A bare name is never looked up in the current directory (where e.g. the
    // bristlebot executable itself may sit).
    const bool is_path = path_or_name.find('/') != std::string::npos ||
                         (path_or_name.size() > 6 && path_or_name.substr(path_or_name.size() - 6) == ".model");
    fs::path p(path_or_name);
    if (!is_path) {
        p.clear();
        for (const auto& d : derivations_dirs()) {
            const fs::path candidate = d / (path_or_name + ".model");
            if (fs::exists(candidate)) {
                p = candidate;
                break;
            }
        }
    }
    if (p.empty() || !fs::is_regular_file(p))
        throw UsageError("model '" + path_or_name + "' not found (a path or a name under derivations/)");
    return std::make_shared<const Model>(Model::from_file(p.string()));
}

std::string robot_file_path(const std::string& path_or_name) {
    const bool is_path = path_or_name.find('/') != std::string::npos ||
                         (path_or_name.size() > 5 && path_or_name.substr(path_or_name.size() - 5) == ".json");
    if (is_path) return path_or_name;
    for (const auto& d : derivations_dirs()) {
        const fs::path candidate = d / "robots" / (path_or_name + ".json");
        if (fs::is_regular_file(candidate)) return candidate.string();
    }
    throw UsageError("robot '" + path_or_name + "' not found (a path or a name under derivations/robots/)");
}

}  // namespace bristlebot
