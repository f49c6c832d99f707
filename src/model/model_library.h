// The model library: where model files (and the example robot files under
// robots/) are looked up when the user names them instead of giving a path.
// The directories, in order: $BRISTLEBOT_DERIVATIONS, the source tree's
// derivations/, the installed share/bristlebot/derivations/. Shared by the
// command line and the Python module, so a name means the same file in both.
#pragma once

#include "model/model.h"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace bristlebot {

// The directories searched for a bare name, in order of precedence.
std::vector<std::filesystem::path> derivations_dirs();

// A path (contains '/' or ends in .model) is read as is; a bare name NAME is
// DIR/NAME.model for the first directory of derivations_dirs() that has it,
// never the current directory. UsageError if not found, ModelError if malformed.
std::shared_ptr<const Model> load_model(const std::string& path_or_name);

// A robot file (`sweep --robot`, Python's sweep(robot)): a path (contains '/'
// or ends in .json) as is; a bare name NAME is DIR/robots/NAME.json for the
// first directory of derivations_dirs() that has it. UsageError if not found.
std::string robot_file_path(const std::string& path_or_name);

}  // namespace bristlebot
