// C++ source for a Derivation: a header and a source file depending only
// on the standard library, in namespace bristlebot::generated::order<K>.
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
// Namespace of the generated code (below bristlebot::generated).
std::string cpp_namespace(const Derivation& d);

}  // namespace bristlebot
