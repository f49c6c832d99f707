// The notation of Cicconofri & DeSimone for the quantities the generic
// outputs derive: w^* (the eta^2 mean velocity), Theta_k (tuning matrices),
// rho_omega / phi_omega (first-harmonic force), eps = c eta^2. It applies
// to the models of the paper that expand in the paper's eta.
#pragma once

#include "app/application.h"

namespace bristlebot::app {

// The application "cicconofri_desimone": errata and notation.
Application cicconofri_desimone();

}  // namespace bristlebot::app
