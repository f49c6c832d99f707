// The sweep figure: mean speed vbar [mm/s] against motor frequency [Hz], one
// curve per series order K = 2, 4, ..., the simulated points (dimensional
// model) as markers, the series' reversal frequency Omega_inv/(2 pi) as a
// vertical line (and the simulated sign change, if any, as a second one).
#pragma once

#include "app/bristlebot/sweep.h"

#include <string>

namespace bristlebot::physical {

// The gnuplot script with inline data (no terminal/output lines).
std::string sweep_gnuplot_script(const SweepResult& result);

}  // namespace bristlebot::physical
