#include "emit/output_file.h"

#include "model/parameter_point.h"  // UsageError

#include <filesystem>

namespace bristlebot {

namespace fs = std::filesystem;

void check_output_path(const std::string& path, bool force) {
    if (path == "-") return;
    const fs::path target(path);
    if (fs::exists(target) && !force) throw UsageError("output file " + path + " exists (use --force to overwrite)");
    const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
    if (!fs::is_directory(dir)) throw UsageError("cannot write " + path + ": directory " + dir.string() + " does not exist");
}

}  // namespace bristlebot
