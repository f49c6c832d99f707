// Deterministic printing of GiNaC expressions. GiNaC orders the terms of
// sums and products by hash values that depend on type-info addresses, so
// its own printer can order terms differently from run to run. Here terms
// and factors are sorted by their printed text: the same expression always
// prints the same bytes, in GiNaC's input syntax (so it parses back).
#pragma once

#include <ginac/ginac.h>

#include <string>

namespace bristlebot {

std::string canonical_string(const GiNaC::ex& e);

}  // namespace bristlebot
