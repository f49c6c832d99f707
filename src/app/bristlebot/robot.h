// A physical bristle-bot in SI units: the quantities of the paper's
// dimensional model, eqs (one)-(three), plus the eccentric rotating mass of
// the motor, whose force is F_Omega(t) = m_e e Omega^2 sin(Omega t), and the
// body length (only used to report speeds in body lengths per second).
// Everything except the drive frequency Omega is a property of the robot;
// robot_at() fixes Omega and gives the numerics' PhysicalParams.
#pragma once

#include "app/bristlebot/physical_map.h"

#include <map>
#include <string>

namespace bristlebot::physical {

struct Robot {
    std::string name;
    double M = 0;                                // body mass [kg]
    double L = 0;                                // leg (bristle) length [m]
    double alpha = 0;                            // rest angle of the legs from the vertical [rad]
    double k = 0;                                // rotational stiffness of the legs [N m/rad]
    double mu = 0;                               // friction coefficient of T = -mu N Xdot [s/m]
    double g = 9.81;                             // gravity [m/s^2]
    double m_e = 0;                              // eccentric (unbalanced) mass of the motor [kg]
    double e = 0;                                // its eccentricity [m]
    double body_length = 0;                      // [m], for speeds in body lengths per second
    std::map<std::string, std::string> sources;  // quantity -> where the number comes from
};

// One entry of the table of quantities: the name used in robot files and on
// the command line, the unit, and what it is.
struct QuantityInfo {
    const char* name;
    const char* unit;
    const char* meaning;
    double Robot::*field;
    bool required;
};
const std::map<std::string, QuantityInfo>& quantity_table();

// Every quantity except alpha must lie in [1e-12, 1e12] (SI units): beyond
// that it is a typo or a unit error, and the scales below overflow.
constexpr double kSmallestQuantity = 1e-12, kLargestQuantity = 1e12;

// Throws UsageError naming the first quantity that is not finite and > 0,
// outside [kSmallestQuantity, kLargestQuantity], alpha outside (0, 90)
// degrees, or a derived scale (eps, r0, c, Omega at omega = 1, lambda) that
// is not a finite positive number within 1e-100 .. 1e100.
void validate(const Robot& r);

// The dimensional model's parameters at drive frequency Omega [rad/s].
PhysicalParams robot_at(const Robot& r, double Omega);
// Omega [rad/s] at which omega = 1: sqrt(k/M)/(L cos alpha), the paper's leading-order Omega_inv.
double unit_omega_frequency(const Robot& r);
// eps = M g L sin(alpha)/k and r0 = m_e e k/(M^2 g L^2 cos^2 alpha): both independent of Omega.
double robot_eps(const Robot& r);
double robot_r0(const Robot& r);
// lambda = mu g / Omega at omega = 1 (lambda = Lambda/omega, xi = Lambda omega along a sweep).
double robot_lambda_at_unit_omega(const Robot& r);

}  // namespace bristlebot::physical
