// The model library: where a model named on the command line (or in the C++
// and Python interfaces) is found. A path (it contains '/' or ends in .model)
// is read as it is; a bare name NAME is looked up as NAME.model in
// $BRISTLEBOT_DERIVATIONS, then the source tree's derivations/, then the
// installed share/bristlebot/derivations/ — never in the current directory
// (where e.g. the bristlebot executable itself may sit).
#pragma once

#include "model/model.h"

#include <memory>
#include <string>

namespace bristlebot {

// UsageError if no such model exists; the model file's own errors propagate.
std::shared_ptr<const Model> load_model(const std::string& path_or_name);

}  // namespace bristlebot
