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
// A rational function p/q in one form whatever GiNaC's internal order: the
// numerator expanded, the denominator split into its irreducible factors
// (GiNaC's factor(): primitive, unique up to sign, which the printer
// normalizes). The engine's series have this form by construction (their
// denominators are products of basis factors); the reversal series comes
// from normal(), which leaves the split of a denominator into factors to
// the order of its gcd computations, i.e. to hash values.
GiNaC::ex canonical_quotient(const GiNaC::ex& e);

}  // namespace bristlebot
