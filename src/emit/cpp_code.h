// C++ source for a Derivation: a header and a source file depending only
// on the standard library, in namespace bristlebot::generated::<model>_order<K>
// (so that several models, and several orders of one model, link together).
// Every coefficient, the mean velocity terms, the reversal corrections,
// the reversion eta(r0), rho/phi and truncated reconstructions of every
// series (value and tau-derivative) become plain double functions; each
// function evaluates its expression with common subexpressions (powers,
// denominator factors) computed once into locals, every polynomial in
// Horner form with a first-order bound on its rounding error, and in
// double-double only where that bound exceeds 2^-46 of the value. The
// text is canonical: terms, factors and locals in an order that does not
// depend on GiNaC's hash values, so the output is byte-identical per run.
#pragma once

#include "engine/derivation.h"

#include <string>
#include <utility>
#include <vector>

namespace bristlebot {

struct CppCode {
    std::string header, source;
};

// basename: file stem; the source includes "<basename>.h".
CppCode cpp_code(const Derivation& d, const std::string& basename);

// The scalar functions emitted (C++ function name, exact expression), in
// the order of the generated `entries` table.
std::vector<std::pair<std::string, GiNaC::ex>> cpp_entries(const Derivation& d);
// Namespace of the generated code (below bristlebot::generated):
// <model>_order<K>, the model's name made a C++ identifier.
std::string cpp_namespace(const Derivation& d);
// The file stem `bristlebot export --cpp` uses without --basename.
std::string cpp_default_basename(const Model& model, int order);
// name as a C++ identifier: every run of characters other than letters and
// digits becomes one '_' (never "__", which C++ reserves); a leading digit
// or an empty result gets the prefix "model_".
std::string cpp_identifier(const std::string& name);

}  // namespace bristlebot
