// A frequency sweep of a physical robot: at N motor frequencies f_i
// (linearly spaced in [from, to] Hz, Omega = 2 pi f) the series' mean speed
// vbar_K for K = 2, 4, ..., order (physical_series.h) and, optionally, the mean
// speed of the periodic orbit of the dimensional model (eqs (one)-(three),
// integrated directly: DimensionalSystem + shooting).
//
// Threads: GiNaC is not thread-safe, so the series (one double-ring engine run
// per point, ~15 ms at K = 4) are derived on the calling thread; the
// simulations (pure Boost.Odeint/Eigen, each point owns its system and state)
// run on a pool of worker threads at the same time. Results are stored by
// point index, so the output does not depend on the scheduling.
#pragma once

#include "app/bristlebot/physical_series.h"

#include <functional>
#include <string>
#include <vector>

namespace bristlebot::physical {

struct SweepOptions {
    double from_hz = 0, to_hz = 0;
    int points = 0;
    int order = 4;
    bool simulate = false;
    unsigned threads = 0;   // 0: all cores
    bool progress = false;  // progress bar on stderr (after one second)
};

// Whether a point lies inside the model's regime. Points outside are kept as
// rows of the table with empty values (CSV), gaps and markers in the plot,
// and counts in the summary; only a sweep with no valid point is an error.
enum class PointStatus {
    Ok,
    NoContact,        // series: n_K(tau) <= 0 somewhere on the orbit (the feet leave the ground)
    Diverging,        // series: the last correction of n, r0^K n_K, is not smaller than the
                      // first, r0 n_1 (or vbar is not finite): beyond its radius of convergence
    NoPeriodicOrbit,  // simulation: no periodic orbit found (loss of contact, no convergence)
};
// The CSV spelling: ok, n_not_positive, series_diverging, no_periodic_orbit.
const char* status_name(PointStatus s);

struct SimulatedPoint {
    double vbar = 0;         // period mean of v [m/s]
    double max_floquet = 0;  // max |Floquet multiplier|
    double min_n = 0;        // min N/(M g) along the orbit
};

struct SweepRow {
    double f_hz = 0;
    SeriesAtPoint series;
    bool simulated = false;
    SimulatedPoint sim;
    PointStatus status = PointStatus::Ok;      // of the series
    PointStatus sim_status = PointStatus::Ok;  // of the simulation (with --simulate)
    std::string sim_failure;                   // why, when sim_status != Ok
};

struct SweepResult {
    Robot robot;
    SweepOptions options;
    ReversalPrediction reversal;
    std::vector<SweepRow> rows;
    // Root of the simulated vbar(Omega) between adjacent points of opposite sign
    // (TOMS 748); empty when not simulated or no sign change.
    std::vector<double> simulated_reversal_hz;
    double seconds = 0;

    // Rows whose series (or simulation) has this status.
    std::size_t count(PointStatus s) const;
    std::size_t count_simulated(PointStatus s) const;
};

// Most points a sweep may ask for (each costs one engine run, ~15 ms at K = 4).
constexpr int kMaxSweepPoints = 10000;

// UsageError unless from > 0, to > from, 2 <= points <= kMaxSweepPoints, order >= 2.
void check_sweep_options(const SweepOptions& options);

// Validates the range (from > 0, to > from, 2 <= points <= kMaxSweepPoints,
// order >= 2), the model (a forced-route model) and the robot; UsageError
// otherwise. Points outside the model's regime get a status (PointStatus);
// UsageError if no point at all is valid.
SweepResult run_sweep(const std::shared_ptr<const Model>& forced_model, const Robot& robot,
                      const SweepOptions& options);

// Periodic orbit of the dimensional model at Omega [rad/s]; thread-safe.
SimulatedPoint simulate(const Robot& robot, double Omega);
// Omega [rad/s] in [lo, hi] where the simulated vbar changes sign (requires a sign change).
double simulated_reversal(const Robot& robot, double Omega_lo, double Omega_hi);

// CSV with one header row (units in the column names), one row per point;
// the last column(s) are the status (and, with --simulate, sim_status), and a
// row outside the model's regime has empty value fields for what is invalid.
std::string sweep_csv(const SweepResult& result);
std::vector<std::string> sweep_csv_columns(const SweepResult& result);

}  // namespace bristlebot::physical
