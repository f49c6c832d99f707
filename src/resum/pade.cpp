#include "resum/pade.h"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <Eigen/Dense>
#pragma GCC diagnostic pop

#include <cmath>
#include <string>

namespace bristlebot::resum {

using Matrix = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
using Vector = Eigen::Matrix<long double, Eigen::Dynamic, 1>;

namespace {
long double horner(const std::vector<long double>& c, long double x) {
    long double v = 0;
    for (std::size_t i = c.size(); i-- > 0;) v = v * x + c[i];
    return v;
}
}  // namespace

long double Pade::operator()(long double x) const { return horner(p, x) / horner(q, x); }
std::vector<Complex> Pade::poles() const { return polynomial_roots(q); }
std::vector<Complex> Pade::zeros() const { return polynomial_roots(p); }

Pade pade(const std::vector<long double>& b, int L, int M) {
    if (L < 0 || M < 0 || static_cast<int>(b.size()) < L + M + 1)
        throw PadeError("Pade [" + std::to_string(L) + "/" + std::to_string(M) + "] needs " +
                        std::to_string(L + M + 1) + " coefficients, the series has " + std::to_string(b.size()));
    auto coef = [&](int n) { return n < 0 ? 0.0L : b[static_cast<std::size_t>(n)]; };
    Pade r;
    r.q.assign(static_cast<std::size_t>(M) + 1, 0.0L);
    r.q[0] = 1;
    if (M > 0) {
        // Rows and columns scaled so that the system is not ill-conditioned
        // merely by the geometric growth of b_n.
        Matrix A(M, M);
        Vector rhs(M);
        for (int k = 1; k <= M; ++k) {
            for (int m = 1; m <= M; ++m) A(k - 1, m - 1) = coef(L + k - m);
            rhs(k - 1) = -coef(L + k);
        }
        Vector row = A.cwiseAbs().rowwise().maxCoeff().cwiseMax(1e-300L).cwiseInverse();
        A = row.asDiagonal() * A;
        rhs = row.asDiagonal() * rhs;
        Vector col = A.cwiseAbs().colwise().maxCoeff().transpose().cwiseMax(1e-300L).cwiseInverse();
        A = A * col.asDiagonal();
        const Eigen::ColPivHouseholderQR<Matrix> qr(A);
        const auto& R = qr.matrixR();
        const long double rmax = std::fabs(R(0, 0)), rmin = std::fabs(R(M - 1, M - 1));
        if (!(rmax > 0) || !(rmin > 1e-17L * rmax))
            throw PadeError("Pade [" + std::to_string(L) + "/" + std::to_string(M) +
                            "] is singular (Toeplitz system of rank < " + std::to_string(M) + ")");
        const Vector q = col.asDiagonal() * qr.solve(rhs);
        for (int m = 1; m <= M; ++m) r.q[static_cast<std::size_t>(m)] = q(m - 1);
    }
    r.p.assign(static_cast<std::size_t>(L) + 1, 0.0L);
    for (int n = 0; n <= L; ++n)
        for (int m = 0; m <= std::min(n, M); ++m)
            r.p[static_cast<std::size_t>(n)] += r.q[static_cast<std::size_t>(m)] * coef(n - m);
    return r;
}

std::vector<Complex> polynomial_roots(const std::vector<long double>& c) {
    std::size_t n = c.size();
    while (n > 0 && c[n - 1] == 0) --n;
    if (n <= 1) return {};
    const int d = static_cast<int>(n) - 1;
    Matrix C = Matrix::Zero(d, d);  // companion matrix of the monic polynomial
    for (int i = 1; i < d; ++i) C(i, i - 1) = 1;
    for (int i = 0; i < d; ++i) C(i, d - 1) = -c[static_cast<std::size_t>(i)] / c[n - 1];
    const Eigen::EigenSolver<Matrix> es(C, false);
    std::vector<Complex> roots;
    for (int i = 0; i < d; ++i) roots.push_back(es.eigenvalues()(i));
    return roots;
}

}  // namespace bristlebot::resum
