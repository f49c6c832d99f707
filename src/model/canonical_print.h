// Deterministic printing of GiNaC expressions. GiNaC orders the terms of
// sums and products by hash values that depend on type-info addresses, so
// its own printer can order terms differently from run to run. Here terms
// and factors are sorted by their printed text: the same expression always
// prints the same bytes, in GiNaC's input syntax (so it parses back), or
// as LaTeX.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <utility>

namespace bristlebot {

std::string canonical_string(const GiNaC::ex& e);
// The same canonical order, typeset as LaTeX math (fractions, \sqrt, TeX
// names of symbols): for the LaTeX document.
std::string canonical_latex(const GiNaC::ex& e);
// The operands of e (terms of a sum, factors of a product) sorted by their
// canonical text: a traversal order that does not depend on hash values.
GiNaC::exvector canonical_operands(const GiNaC::ex& e);
// The sign convention for a sum inside a product (GiNaC may store a sum a
// as a or as -(-a)): +1 or -1, its sign at a fixed generic point. Printers
// negate a sum of sign -1 and move the sign into the coefficient.
int canonical_sum_sign(const GiNaC::ex& sum);
// e split as it is written: the factors of a product with a negative numeric
// exponent form the denominator, the rest the numerator. For the engine's
// coefficients (RationalFunction::to_ex: numerator times negative powers of
// the basis factors, already reduced) this is their quotient, without the
// gcds numer_denom would compute.
std::pair<GiNaC::ex, GiNaC::ex> written_quotient(const GiNaC::ex& e);

}  // namespace bristlebot
