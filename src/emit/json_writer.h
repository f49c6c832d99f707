// The machine-readable form of a Derivation (the layout documented in
// README.md): exact strings in GiNaC's input syntax, and decimal values
// when every parameter is numeric.
#pragma once

#include "engine/derivation.h"

#include <nlohmann/json.hpp>

#include <string>

namespace bristlebot {

nlohmann::ordered_json to_json(const Derivation& d);
// GiNaC input syntax of e; the inverse of GiNaC's parser.
std::string exact_string(const GiNaC::ex& e);

}  // namespace bristlebot
