// The cost of a request, estimated before it starts, and the one refusal
// every interface gives beyond the limit (README, "Limits"): the command
// line's `derive`, `export`, `verify`, `radius`, `sweep` and the Python
// module's derive() and verify() share these estimates, the limit and the
// override (--yes, yes=True). The estimates come from the measured growth of
// the engine on the bristle-bot (docs/benchmarks.md; one core of the
// reference machine).
#pragma once

#include "app/surface.h"
#include "engine/derivation.h"

#include <string>

namespace bristlebot::app {

// Seconds of one derive() with these options, at a point where every
// parameter has a value (numeric_point) or not.
double estimated_derive_seconds(const DerivationOptions& options, bool numeric_point);
// The same for `model`: the reversal series is counted only for a model that
// has one (a reversal statement and a velocity), as derive() computes it.
double estimated_derive_seconds(const Model& model, DerivationOptions options, bool numeric_point);
// Seconds of the residual self-check (`derive --check`) of such a derivation.
double estimated_check_seconds(int order, bool numeric_point);
// Seconds of `verify` at order K (every parameter numeric): the series, the
// three orders more that choose the default eta ladder (if chosen), and the
// integrations, with the paper's hand-written systems (paper_systems).
double estimated_verify_seconds(int order, bool choose_ladder, bool paper_systems);

// Requests estimated beyond this need the override.
constexpr double kCostLimitSeconds = 120;
// UsageError naming the request and its estimate if seconds > kCostLimitSeconds and !yes.
void check_cost(const std::string& request, double seconds, bool yes, const Surface& surface);

}  // namespace bristlebot::app
