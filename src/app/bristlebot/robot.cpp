#include "app/bristlebot/robot.h"

#include "model/parameter_point.h"  // UsageError

#include <cmath>
#include <cstdio>
#include <utility>

namespace bristlebot::physical {

namespace {
std::string shortest(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}
}  // namespace

const std::map<std::string, QuantityInfo>& quantity_table() {
    static const std::map<std::string, QuantityInfo> table = {
        {"M", {"M", "kg", "body mass", &Robot::M, true}},
        {"L", {"L", "m", "leg (bristle) length", &Robot::L, true}},
        {"alpha", {"alpha", "deg|rad", "rest angle of the legs from the vertical", &Robot::alpha, true}},
        {"k", {"k", "N m/rad", "rotational stiffness of the legs", &Robot::k, true}},
        {"mu", {"mu", "s/m", "friction coefficient (T = -mu N Xdot)", &Robot::mu, true}},
        {"g", {"g", "m/s^2", "gravity", &Robot::g, false}},
        {"m_e", {"m_e", "kg", "eccentric mass of the motor", &Robot::m_e, true}},
        {"e", {"e", "m", "eccentricity of the motor mass", &Robot::e, true}},
        {"body_length", {"body_length", "m", "body length", &Robot::body_length, true}},
    };
    return table;
}

void validate(const Robot& r) {
    for (const auto& [name, q] : quantity_table()) {
        const double v = r.*q.field;
        if (name == "alpha") continue;
        if (!std::isfinite(v) || !(v > 0))
            throw UsageError("robot quantity " + name + " (" + q.meaning + ", " + q.unit +
                             ") must be a positive number" + (v == 0 ? " (missing or zero)" : ""));
    }
    if (!std::isfinite(r.alpha) || !(r.alpha > 0) || !(r.alpha < M_PI / 2))
        throw UsageError("robot quantity alpha (rest angle of the legs) must lie in (0, 90) degrees");
    // A value many orders of magnitude away from any robot is a typo or a
    // unit error, and its scales overflow double (L = 1e-300 gives r0 = inf).
    for (const auto& [name, q] : quantity_table()) {
        const double v = r.*q.field;
        if (name == "alpha") continue;
        if (!(v >= kSmallestQuantity && v <= kLargestQuantity))
            throw UsageError("robot quantity " + name + " = " + shortest(v) + " " + q.unit +
                             " is outside the range this program accepts (1e-12 .. 1e12 in SI units)");
    }
    const std::pair<const char*, double> scales[] = {
        {"eps = M g L sin(alpha)/k", robot_eps(r)},
        {"r0 = m_e e k/(M^2 g L^2 cos^2 alpha)", robot_r0(r)},
        {"c = eps/r0^2", robot_eps(r) / (robot_r0(r) * robot_r0(r))},
        {"sqrt(k/M)/(L cos alpha)", unit_omega_frequency(r)},
        {"lambda = mu g L cos(alpha)/sqrt(k/M)", robot_lambda_at_unit_omega(r)}};
    for (const auto& [what, v] : scales)
        if (!std::isfinite(v) || !(v > 0) || v > 1e100 || v < 1e-100)
            throw UsageError("the robot's scale " + std::string(what) + " = " + shortest(v) +
                             " is not a usable number: check the robot's quantities and their units");
}

PhysicalParams robot_at(const Robot& r, double Omega) {
    PhysicalParams p;
    p.M = r.M;
    p.g = r.g;
    p.L = r.L;
    p.alpha = r.alpha;
    p.k = r.k;
    p.mu = r.mu;
    p.Omega = Omega;
    p.m_e_e = r.m_e * r.e;
    return p;
}

double unit_omega_frequency(const Robot& r) { return std::sqrt(r.k / r.M) / (r.L * std::cos(r.alpha)); }
double robot_eps(const Robot& r) { return r.M * r.g * r.L * std::sin(r.alpha) / r.k; }
double robot_r0(const Robot& r) {
    const double c = std::cos(r.alpha);
    return r.m_e * r.e * r.k / (r.M * r.M * r.g * r.L * r.L * c * c);
}
double robot_lambda_at_unit_omega(const Robot& r) { return r.mu * r.g / unit_omega_frequency(r); }

}  // namespace bristlebot::physical
