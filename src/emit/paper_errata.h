// The printed formulas of Cicconofri & DeSimone that the engine's checks
// contradict (docs/errata.md; each is a ctest case), for the LaTeX
// document's errata section. Empty for models other than the paper's.
#pragma once

#include "emit/latex_document.h"

#include <vector>

namespace bristlebot {

std::vector<Erratum> paper_errata(const Model& model);

}  // namespace bristlebot
