#include "numerics/orbit_linear_algebra.h"

// Eigen 3.4's triangular kernels trip a GCC 12 -Wmaybe-uninitialized false positive.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#pragma GCC diagnostic pop

namespace bristlebot {

Eigen::VectorXcd eigenvalues(const Eigen::MatrixXd& m) { return Eigen::EigenSolver<Eigen::MatrixXd>(m, false).eigenvalues(); }

namespace {
Eigen::ColPivHouseholderQR<Eigen::MatrixXd> decompose(const Eigen::MatrixXd& m) {
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(m);
    qr.setThreshold(kRankThreshold);
    return qr;
}
}  // namespace

LeastSquaresStep least_squares_step(const Eigen::MatrixXd& m, const Eigen::VectorXd& rhs) {
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr = decompose(m);
    LeastSquaresStep out;
    out.rank = int(qr.rank());
    if (out.rank == int(m.cols())) out.solution = qr.solve(rhs);
    return out;
}

int numerical_rank(const Eigen::MatrixXd& m) { return int(decompose(m).rank()); }

}  // namespace bristlebot
