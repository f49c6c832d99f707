// A Derivation as MATLAB/Octave functions (`bristlebot export --matlab DIR`),
// vectorized: every operation is elementwise (.*, ./, .^), so parameters,
// eta and tau may be arrays of one size (or scalars). Files, for the stem
// S = <model>_order<K> (as the C++ export):
//   S_coefficients.m   c = S_coefficients(p): p a struct of the symbolic
//                      parameters, c a struct of every coefficient (flat
//                      names as in the C++ export: c.theta_2_sin_2, ...)
//   S_series.m         x = S_series(c, f, eta, tau): the truncated series f
//   S_mean_velocity.m  v = S_mean_velocity(c, eta): sum_j eta^j <v_j>
// Rational numbers become double quotients (3/4).
#pragma once

#include "engine/derivation.h"

#include <string>
#include <utility>
#include <vector>

namespace bristlebot {

// The file names matlab_export writes, in its order (to check the output
// paths before deriving).
std::vector<std::string> matlab_file_names(const Model& model, int order);
// (file name, contents) in a fixed order.
std::vector<std::pair<std::string, std::string>> matlab_export(const Derivation& d);

}  // namespace bristlebot
