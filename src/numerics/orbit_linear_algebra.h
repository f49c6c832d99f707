// The dense linear algebra of the shooting solvers (periodic_orbit_solver.h,
// resonant_orbit_solver.h) on run-time-sized matrices, compiled once in
// orbit_linear_algebra.cpp. Eigen's eigenvalue and rank-revealing QR code is
// the costliest part of a solver's instantiation (about 14 CPU-seconds per
// translation unit at -O2, against 2 s for the integrator itself), and every
// unit instantiating a solver for its own system used to compile it again.
#pragma once

#include <Eigen/Core>

namespace bristlebot {

// The eigenvalues of a square matrix (Eigen::EigenSolver, no eigenvectors).
Eigen::VectorXcd eigenvalues(const Eigen::MatrixXd& m);

// The column-pivoted Householder QR of a matrix, with a rank threshold
// relative to the largest pivot: the least-squares Newton step of the
// resonant solver and the rank that says whether its conditions determine
// the unknowns.
struct LeastSquaresStep {
    int rank = 0;
    Eigen::VectorXd solution;  // argmin |m x - rhs|, meaningful when rank == m.cols()
};
inline constexpr double kRankThreshold = 1e-10;
LeastSquaresStep least_squares_step(const Eigen::MatrixXd& m, const Eigen::VectorXd& rhs);
int numerical_rank(const Eigen::MatrixXd& m);

}  // namespace bristlebot
