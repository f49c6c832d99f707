// The radius of convergence in eta of a derived model at a numeric point:
// for the mean velocity (a series in eta^2 when it is even) and for every
// unknown function of tau, the root test, the Domb-Sykes (or Mercer-Roberts)
// extrapolation and the nearest stable Pade pole, each with its settling
// error, and the leading-order physical bound of the ansatz functions
// (for the bristle-bot n = 1 + eta sin tau > 0 needs eta < 1).
#pragma once

#include "resum/radius_estimators.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace bristlebot::resum {

struct SeriesRadius {
    std::string name;      // "mean(w)", "theta", "w"
    std::string sequence;  // what the root test and Domb-Sykes saw
    int stride = 1;
    RadiusEstimate root, ratio, pade;
    const RadiusEstimate& best() const;  // the ok estimate with the smallest settling error
};

struct PhysicalBound {
    std::string function;  // the ansatz, e.g. "n"
    double eta = 0;        // n_0 + eta n_1(tau) > 0 for all tau iff eta < this
};

struct RadiusReport {
    std::string model, ring;
    int order = 0;
    std::vector<std::pair<std::string, std::string>> parameters;  // name, exact value
    std::string small = "eta";  // the model's small parameter
    std::vector<SeriesRadius> series;
    std::vector<PhysicalBound> bounds;
};

// Number of tau samples for the Pade poles of the unknown functions.
constexpr int kTauSamples = 8;

// Throws UsageError if the derivation is too short for the estimators and
// PadeError if every Pade approximant of the mean velocity is singular.
RadiusReport analyse_radius(const Derivation& d);

std::string format_table(const RadiusReport& r);
nlohmann::ordered_json to_json(const RadiusReport& r);

}  // namespace bristlebot::resum
