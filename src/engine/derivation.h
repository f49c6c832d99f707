// Derivation: the exact result of running the engine on a model to order
// K at a parameter point: every coefficient of every series as a GiNaC
// expression in canonical form, plus the derived quantities (mean
// velocity, forcing amplitude and its reversion, reversal frequency).
// This is what the JSON, LaTeX and C++ emitters read.
#pragma once

#include "model/model.h"
#include "model/parameter_point.h"

#include <ginac/ginac.h>

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace bristlebot {

// x(tau) = sum_k (cos_k cos k tau + sin_k sin k tau); zero harmonics omitted.
struct Harmonic {
    int k;
    GiNaC::ex cos, sin;
};
using HarmonicList = std::vector<Harmonic>;

enum class RingKind { Automatic, Symbolic, Exact, Double, Float };

struct DerivationOptions {
    int order = 4;
    RingKind ring = RingKind::Automatic;
    unsigned digits = 50;  // Float ring precision
    bool reversal = true;  // derive omega_inv
    // Called after each order j = 0..K of each engine run (stage "series",
    // then "reversal" when the reversal needs a run of its own): progress
    // reports for long runs. Empty: not called.
    std::function<void(const char* stage, int j, int K)> progress;
};

// Function and output name -> its coefficient of small^j, j = 0..K. The
// table is converted to GiNaC on its first read: that conversion costs more
// than everything a summary prints (which reads none of it), 39% of a
// symbolic order-6 run.
// One harmonic as its canonical texts (canonical_string of cos and sin).
struct HarmonicText {
    int k;
    std::string cos, sin;
};

class SeriesTable {
public:
    using Map = std::map<std::string, std::vector<HarmonicList>>;
    using TextMap = std::map<std::string, std::vector<std::vector<HarmonicText>>>;
    // What writes the canonical texts of the table straight from the ring
    // (the symbolic ring, issue 25); it returns false where it cannot (then
    // texts() is null and the texts come from map()).
    void texts_on_first_read(std::function<bool(TextMap&)> fill) {
        texts_.clear();
        texts_pending_ = std::move(fill);
        have_texts_ = false;
    }
    // canonical_string of every coefficient of map(), the same harmonics,
    // without building map(); null if the ring has no such writer.
    const TextMap* texts() const {
        if (texts_pending_) {
            const auto fill = std::move(texts_pending_);
            texts_pending_ = nullptr;
            have_texts_ = fill(texts_);
            if (!have_texts_) texts_.clear();
        }
        return have_texts_ ? &texts_ : nullptr;
    }
    // What fills the table, run on the first read (by every copy that is
    // read before it is filled).
    void fill_on_first_read(std::function<void(Map&)> fill) {
        map_.clear();
        pending_ = std::move(fill);
    }
    const Map& map() const {
        if (pending_) {
            const auto fill = std::move(pending_);
            pending_ = nullptr;
            fill(map_);
        }
        return map_;
    }
    const std::vector<HarmonicList>& at(const std::string& name) const { return map().at(name); }
    std::size_t count(const std::string& name) const { return map().count(name); }
    Map::const_iterator find(const std::string& name) const { return map().find(name); }
    Map::const_iterator begin() const { return map().begin(); }
    Map::const_iterator end() const { return map().end(); }

private:
    mutable Map map_;
    mutable std::function<void(Map&)> pending_;
    mutable TextMap texts_;
    mutable std::function<bool(TextMap&)> texts_pending_;
    mutable bool have_texts_ = false;
};

struct Derivation {
    std::shared_ptr<const Model> model;
    ParameterPoint point;
    int order = 0;
    std::string ring;  // which coefficient ring ran
    // Function and output name -> per order j = 0..K.
    std::vector<std::string> series_names;
    SeriesTable series;
    std::vector<GiNaC::ex> mean_velocity;      // mean of velocity_j, j = 0..K
    // Each unknown constant of the model (Model::constants) -> its
    // coefficients c_0..c_K of small^0..small^K; empty without constants.
    std::map<std::string, std::vector<GiNaC::ex>> constants;
    std::vector<GiNaC::ex> forcing_amplitude;  // r_j, j = 0..K
    std::vector<GiNaC::ex> eta_of_r0;          // coefficient of r0^j in eta(r0)
    std::vector<GiNaC::ex> omega_inv;          // coefficient of eta^p in the reversal value
    bool omega_inv_exact = true;
    // Why omega_inv is empty although the model has a reversal and it was
    // asked for ("" when it was computed): the floating rings have no
    // Taylor ring for it. JSON "omega_inv_note".
    std::string omega_inv_omitted;
    GiNaC::ex rho = 0, phi = 0;  // first-order forcing = scale*rho*sin(tau - phi)
    // L(k) for the harmonics used, and for tuned harmonics the response
    // of the first unknown to the tuned ansatz (the paper's Theta_k).
    std::map<int, GiNaC::matrix> operators;
    std::map<int, GiNaC::matrix> tuning_response;
    double seconds = 0;

    // Coefficient lookup: "theta", order j, harmonic k -> cos/sin (0 if absent).
    GiNaC::ex cos_coefficient(const std::string& name, int j, int k) const;
    GiNaC::ex sin_coefficient(const std::string& name, int j, int k) const;
    // Decimal value of an exact expression at the point (only if all numeric).
    double value(const GiNaC::ex& e) const;
};

Derivation derive(std::shared_ptr<const Model> model, const ParameterPoint& point, const DerivationOptions& options);

}  // namespace bristlebot
