// The printed formulas of Cicconofri & DeSimone that the engine's checks
// contradict (docs/errata.md; each is a ctest case), for the LaTeX
// document's errata section of the models that declare
// `errata cicconofri_desimone` (derivations/bristlebot*.model).
#pragma once

#include "emit/latex_document.h"

#include <vector>

namespace bristlebot::app {

std::vector<Erratum> paper_errata();

}  // namespace bristlebot::app
