// Closed-form results quoted from Cicconofri & DeSimone, used as reference
// values by the numerics tests (a = cos^2(alpha)/(sin^2(alpha) omega^2) = 1/(t^2 omega^2)).
#pragma once

#include <array>
#include <cmath>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <Eigen/Dense>
#pragma GCC diagnostic pop

namespace bristlebot::paper {

inline double a_coeff(double alpha, double omega) {
    const double t = std::tan(alpha);
    return 1.0 / (t * t * omega * omega);
}

// Appendix: DG0(q0) for the unperturbed (eps = 0, f = 0) forced system.
inline Eigen::Matrix3d DG0(double xi, double lambda, double alpha, double omega) {
    const double a = a_coeff(alpha, omega);
    Eigen::Matrix3d J;
    J << 0, 1, 0, -a, -a * xi, -a * xi, 0, -lambda, -lambda;
    return J;
}

// Monic cubic x^3 + p2 x^2 + p1 x + p0, stored {p2, p1, p0}.
using Cubic = std::array<double, 3>;

// As printed in the Appendix: x^3 + a(lambda+xi) x^2 + x + a lambda.
inline Cubic char_poly_as_printed(double xi, double lambda, double alpha, double omega) {
    const double a = a_coeff(alpha, omega);
    return {a * (lambda + xi), 1.0, a * lambda};
}

// det(x I - DG0) expanded by hand: x^3 + (lambda + a xi) x^2 + a x + a lambda.
inline Cubic char_poly_of_DG0(double xi, double lambda, double alpha, double omega) {
    const double a = a_coeff(alpha, omega);
    return {lambda + a * xi, a, a * lambda};
}

inline Eigen::Vector3cd cubic_roots(const Cubic& p) {
    Eigen::Matrix3d companion;
    companion << -p[0], -p[1], -p[2], 1, 0, 0, 0, 1, 0;
    return Eigen::EigenSolver<Eigen::Matrix3d>(companion, false).eigenvalues();
}

// Eq. (coeffone): first-order periodic solution for n = 1 + eta sin(tau).
struct FirstOrder {
    double theta_c, theta_s, w_c, w_s;
};
inline FirstOrder first_order(double xi, double lambda) {
    const double d = xi - lambda, D = 1.0 + d * d;
    return {-xi / D, (1.0 - lambda * d) / D, lambda * d / D, -lambda / D};
}

// Eq. (meanv): mean(w) = eta^2 w* + O(eta^3).
inline double w_star(double xi, double lambda) {
    const double d = xi - lambda;
    return -0.5 * d / (1.0 + d * d);
}

}  // namespace bristlebot::paper
