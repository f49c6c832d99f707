#include "app/bristlebot/physical_map.h"

#include <cmath>
#include <sstream>

namespace bristlebot {

NormalizedParams normalize(const PhysicalParams& p) {
    const double s = std::sin(p.alpha), c = std::cos(p.alpha);
    NormalizedParams n;
    n.eps = p.M * p.g * p.L * s / p.k;
    n.xi = p.mu * p.M * p.g * p.L * p.L * c * c * p.Omega / p.k;
    n.lambda = p.mu * p.g / p.Omega;
    n.omega = p.Omega * p.L * c * std::sqrt(p.M / p.k);
    n.alpha = p.alpha;
    return n;
}

double forcing_r0(const PhysicalParams& p) {
    const double omega = normalize(p).omega;
    return p.m_e_e * p.Omega * p.Omega / (p.M * p.g * omega * omega);
}

PhysicalParams denormalize(const NormalizedParams& n, double r0, double M, double L, double g) {
    const double s = std::sin(n.alpha), c = std::cos(n.alpha);
    PhysicalParams p;
    p.M = M;
    p.L = L;
    p.g = g;
    p.alpha = n.alpha;
    p.k = M * g * L * s / n.eps;
    p.Omega = n.omega * std::sqrt(p.k / M) / (L * c);
    p.mu = n.lambda * p.Omega / g;
    p.m_e_e = r0 * M * M * g * L * L * c * c / p.k;
    return p;
}

std::array<double, 3> to_normalized_state(const PhysicalParams& p, const std::array<double, 3>& x) {
    const double eps = normalize(p).eps;
    const double vscale = eps * p.L * std::cos(p.alpha) * p.Omega;
    return {x[0] / eps, x[1] / (eps * p.Omega), x[2] / vscale};
}

std::array<double, 3> to_physical_state(const PhysicalParams& p, const std::array<double, 3>& q) {
    const double eps = normalize(p).eps;
    const double vscale = eps * p.L * std::cos(p.alpha) * p.Omega;
    return {q[0] * eps, q[1] * eps * p.Omega, q[2] * vscale};
}

double physical_velocity(const PhysicalParams& p, double w) {
    return normalize(p).eps * p.L * std::cos(p.alpha) * p.Omega * w;
}

std::string describe(const NormalizedParams& p) {
    std::ostringstream os;
    os.precision(10);
    os << "xi=" << p.xi << ", lambda=" << p.lambda << ", omega=" << p.omega << ", alpha=" << p.alpha
       << ", eps=" << p.eps;
    return os.str();
}

std::string describe(const PhysicalParams& p) {
    std::ostringstream os;
    os.precision(10);
    os << "M=" << p.M << ", g=" << p.g << ", L=" << p.L << ", alpha=" << p.alpha << ", k=" << p.k << ", mu=" << p.mu
       << ", Omega=" << p.Omega << ", m_e*e=" << p.m_e_e;
    return os.str();
}

}  // namespace bristlebot
