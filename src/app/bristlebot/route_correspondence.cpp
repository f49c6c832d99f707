#include "app/bristlebot/route_correspondence.h"

#include <stdexcept>

namespace bristlebot {

using namespace GiNaC;

namespace {

const ex& symbol_named(const Model& m, const std::string& name) {
    const auto it = m.symbols().find(name);
    if (it == m.symbols().end() || !is_a<symbol>(it->second))
        throw std::invalid_argument("model " + m.name() + " has no parameter " + name);
    return it->second;
}

// Harmonic k of `name` at every order in cos - i sin form.
std::vector<ex> complex_harmonic(const Derivation& d, const std::string& name, int k) {
    if (!d.series.count(name)) throw std::invalid_argument("model " + d.model->name() + " has no series " + name);
    std::vector<ex> z;
    for (int j = 0; j <= d.order; ++j) z.push_back(d.cos_coefficient(name, j, k) - I * d.sin_coefficient(name, j, k));
    return z;
}

}  // namespace

RouteCorrespondence::RouteCorrespondence(const Derivation& tuned, const Derivation& forced, const std::string& ordering)
    : tuned_(tuned), forced_(forced), K_(std::min(tuned.order, forced.order)), c_forced_symbol_(ordering + "_forced") {
    const Model& mt = *tuned.model;
    const Model& mf = *forced.model;
    if (!mt.forcing()) throw std::invalid_argument("model " + mt.name() + " declares no forcing output");
    if (K_ < 1) throw std::invalid_argument("route correspondence needs order >= 1");
    c_tuned_ = symbol_named(mt, ordering);
    // The forced derivation's symbols become the tuned model's, except the
    // ordering constant, which is a different number (c' = c/Q).
    for (const auto& p : mf.parameters())
        forced_to_tuned_[p.symbol] = p.name == ordering ? ex(c_forced_symbol_) : symbol_named(mt, p.name);
    for (const auto& a : mf.angles()) forced_to_tuned_[a.tan_symbol] = symbol_named(mt, a.tan_symbol.get_name());

    const ex scale = mt.forcing_scale().subs(tuned.point.substitutions());
    PowerSeries A(K_ - 1), B(K_ - 1);  // A/eta, B/eta
    for (int j = 1; j <= K_; ++j) {
        A[j - 1] = normal(tuned.cos_coefficient(*mt.forcing(), j, 1) / scale);
        B[j - 1] = normal(tuned.sin_coefficient(*mt.forcing(), j, 1) / scale);
    }
    Q_ = A * A + B * B;
    P_ = (B + A * I).normalized();
    c_forced_ = Q_.inverse() * ex(c_tuned_);
}

PowerSeries RouteCorrespondence::in_eta(const std::vector<ex>& z, int k) const {
    PowerSeries total(K_);
    for (int j = 0; j <= K_; ++j) {
        const ex zj = normal(z[static_cast<std::size_t>(j)].subs(forced_to_tuned_));
        if (zj.is_zero()) continue;
        if ((j - k) % 2 != 0)
            throw std::domain_error("forced harmonic " + std::to_string(k) + " at order " + std::to_string(j) +
                                    " breaks the r0 -> -r0 parity: the correspondence would need sqrt(Q)");
        if (j == 0) {
            if (zj.has(c_forced_symbol_))
                throw std::domain_error("zero-order forced solution depends on the ordering constant");
            total[0] += zj;
            continue;
        }
        // eta^j Q^((j-k)/2) P^k Z_j(c/Q): the factor is known through eta^(K-1),
        // so after the shift by j >= 1 it is exact through eta^K.
        const PowerSeries factor =
            Q_.pow((j - k) / 2) * P_.pow(k) * evaluate_polynomial(zj, c_forced_symbol_, c_forced_);
        total = total + PowerSeries(factor.coefficients(), K_).shifted(j);
    }
    return total.normalized();
}

PowerSeries RouteCorrespondence::forced_harmonic(const std::string& name, int k) const {
    return in_eta(complex_harmonic(forced_, name, k), k);
}

PowerSeries RouteCorrespondence::forced_mean_velocity() const {
    std::vector<ex> m(forced_.mean_velocity.begin(), forced_.mean_velocity.end());
    m.resize(static_cast<std::size_t>(forced_.order) + 1, 0);
    return in_eta(m, 0);
}

PowerSeries RouteCorrespondence::tuned_harmonic(const std::string& name, int k) const {
    return PowerSeries(complex_harmonic(tuned_, name, k), K_).normalized();
}

PowerSeries RouteCorrespondence::tuned_mean_velocity() const {
    return PowerSeries(std::vector<ex>(tuned_.mean_velocity.begin(), tuned_.mean_velocity.end()), K_).normalized();
}

}  // namespace bristlebot
