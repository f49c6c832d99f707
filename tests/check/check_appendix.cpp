// The claims of the paper's Appendix, derived from the forced model file
// (derivations/bristlebot_forced.model) and the engine's harmonic
// operator, and proved for all xi, lambda, omega, tan(alpha) > 0:
//  - q0 = (theta, y, w) = (1, 0, 0) solves the unperturbed system (r0 = 0);
//  - DG0(q0) is the printed matrix;
//  - its characteristic polynomial is x^3 + (lambda + a xi) x^2 + a x + a lambda,
//    a = chi^2/(sigma^2 omega^2) (the printed one is erratum E3);
//  - Routh-Hurwitz: every p_j > 0 and p1 p2 - p0 p3 = a^2 xi > 0;
//  - the engine's L(k) has det L(k) = const * p(ik), and p(ik) != 0 for every
//    integer k, so each order's harmonic-balance problem has exactly one
//    2pi-periodic solution (the Appendix's uniqueness for small r0).
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include "check_util.h"

using namespace GiNaC;
using namespace check;

namespace {

const bristlebot::Model& forced() {
    static const bristlebot::Model m =
        bristlebot::Model::from_file(BRISTLEBOT_DERIVATIONS_DIR "/bristlebot_forced.model");
    return m;
}

ex S(const std::string& name) { return forced().symbols().at(name); }
ex D(const std::string& f, int m) { return forced().derivative_symbol(f, m); }

// 1/(tan(alpha)^2 omega^2) = chi^2/(sigma^2 omega^2).
ex a_coefficient() { return 1 / (pow(S("tan_alpha"), 2) * pow(S("omega"), 2)); }

// True if e, as a reduced rational function, has numerator and denominator
// whose monomials all carry positive coefficients: then e > 0 whenever its
// symbols are positive. (Sufficient, and enough for these expressions.)
bool positive_by_form(const ex& e) {
    const ex nd = numer_denom(normal(e));
    auto all_positive = [](const ex& p) {
        const ex x = expand(p);
        exvector terms;
        if (is_a<add>(x))
            terms.assign(x.begin(), x.end());
        else
            terms.push_back(x);
        for (const ex& term : terms) {
            ex coefficient = is_a<numeric>(term) ? term : ex(1);
            if (is_a<mul>(term))
                for (const ex& f : term)
                    if (is_a<numeric>(f)) coefficient = f;
            if (!ex_to<numeric>(coefficient).is_positive()) return false;
        }
        return true;
    };
    return all_positive(nd.op(0)) && all_positive(nd.op(1));
}

// Unperturbed equations (r0 = 0) with the angle through tan(alpha).
std::vector<ex> unperturbed_equations() {
    std::vector<ex> eqs;
    for (const ex& e : forced().equations())
        eqs.push_back(normal(forced().angles_to_tangent(e.subs(forced().small() == 0))));
    return eqs;
}

void equilibrium() {
    bool ok = true;
    for (const ex& e : unperturbed_equations()) {
        const ex at_q0 = e.subs(lst{D("theta", 0), D("theta", 1), D("theta", 2), D("w", 0), D("w", 1), D("n", 0)},
                                lst{1, 0, 0, 0, 0, 1});
        ok = ok && normal(at_q0).is_zero();
    }
    verify(ok, "q0 = (theta, y, w) = (1, 0, 0) with n = 1 solves the unperturbed (r0 = 0) equations");
}

// G0(theta, y, w): the equations solved for (theta'', w', n), linear in them.
matrix derive_DG0() {
    const ex Y = D("theta", 2), W = D("w", 1), N = D("n", 0);
    lst eqs;
    for (const ex& e : unperturbed_equations()) eqs.append(e == 0);
    const ex sol = lsolve(eqs, lst{Y, W, N});
    const ex theta = D("theta", 0), y = D("theta", 1), w = D("w", 0);
    const lst G{y, Y.subs(sol), W.subs(sol)};
    const lst q{theta, y, w};
    matrix J(3, 3);
    for (unsigned i = 0; i < 3; ++i)
        for (unsigned j = 0; j < 3; ++j)
            J(i, j) = normal(G.op(i).diff(ex_to<symbol>(q.op(j))).subs(lst{theta, y, w}, lst{1, 0, 0}));
    return J;
}

// Derived once per process; every case below uses it.
const matrix& jacobian_DG0() {
    static const matrix J = derive_DG0();
    return J;
}

void jacobian() {
    const ex a = a_coefficient(), xi = S("xi"), lambda = S("lambda");
    const matrix printed{{0, 1, 0}, {-a, -a * xi, -a * xi}, {0, -lambda, -lambda}};
    const matrix& J = jacobian_DG0();
    bool ok = true;
    for (unsigned i = 0; i < 3; ++i)
        for (unsigned j = 0; j < 3; ++j) ok = ok && same(J(i, j), printed(i, j));
    verify(
        ok,
        "DG0(q0) from the model equals the Appendix's printed matrix [[0,1,0],[-a,-a xi,-a xi],[0,-lambda,-lambda]]");
}

ex characteristic_polynomial(const symbol& x) {
    const matrix& J = jacobian_DG0();
    matrix M(3, 3);
    for (unsigned i = 0; i < 3; ++i)
        for (unsigned j = 0; j < 3; ++j) M(i, j) = (i == j ? ex(x) : ex(0)) - J(i, j);
    return normal(M.determinant());
}

void characteristic() {
    const symbol x("x");
    const ex a = a_coefficient(), xi = S("xi"), lambda = S("lambda");
    const ex p = characteristic_polynomial(x);
    verify_equal(p, pow(x, 3) + (lambda + a * xi) * pow(x, 2) + a * x + a * lambda,
                 "det(x Id - DG0) = x^3 + (lambda + a xi) x^2 + a x + a lambda");
    const ex printed = pow(x, 3) + a * (lambda + xi) * pow(x, 2) + x + a * lambda;
    const ex gap = normal(p - printed);
    verify(!gap.is_zero() && same(gap.subs(S("omega") == 1 / S("tan_alpha")), 0),
           "erratum E3: the printed polynomial differs, and agrees only when omega tan(alpha) = 1",
           "difference " + bristlebot::exact_string(gap));
}

void routh_hurwitz() {
    const symbol x("x");
    const ex nd = numer_denom(characteristic_polynomial(x));
    const ex p = expand(nd.op(0)), den = nd.op(1);
    const ex p3 = p.coeff(x, 3) / den, p2 = p.coeff(x, 2) / den, p1 = p.coeff(x, 1) / den, p0 = p.coeff(x, 0) / den;
    verify(positive_by_form(p3) && positive_by_form(p2) && positive_by_form(p1) && positive_by_form(p0),
           "every coefficient of the characteristic polynomial is positive for xi, lambda, omega, tan(alpha) > 0");
    const ex hurwitz = normal(p1 * p2 - p0 * p3);
    verify_equal(hurwitz, pow(a_coefficient(), 2) * S("xi"), "p1 p2 - p0 p3 = a^2 xi");
    verify(positive_by_form(hurwitz), "p1 p2 - p0 p3 > 0 for all xi, lambda, omega, tan(alpha) > 0: DG0 is Hurwitz");
}

// The engine's operator L(k) for the forced model at the zero-order
// solution has det L(k) proportional to p(ik), the factor independent of k.
void engine_operator() {
    const int K = 5;
    bristlebot::DerivationOptions o;
    o.order = K;
    o.reversal = false;
    auto model = std::make_shared<const bristlebot::Model>(forced());
    const auto d = bristlebot::derive(model, bristlebot::ParameterPoint::parse("", *model), o);
    const symbol x("x");
    const ex p = characteristic_polynomial(x);
    ex ratio0;
    bool proportional = true;
    for (int k = 0; k <= K; ++k) {
        const ex det = d.operators.at(k).determinant();
        const ex ratio = normal(det / p.subs(x == I * k));
        if (k == 0) ratio0 = ratio;
        proportional = proportional && same(ratio, ratio0) && !ratio.is_zero();
    }
    verify(proportional, "engine L(k), k = 0.." + std::to_string(K) + ": det L(k) = " +
                             bristlebot::exact_string(ratio0) + " * p(ik), p the characteristic polynomial of DG0");
    // p(ik) = Re + i Im with Im = k (a - k^2), Re = a lambda - (lambda + a xi) k^2.
    const realsymbol k("k");
    const ex pik = expand(p.subs(x == I * k));
    const ex re = expand(pik.real_part()), im = expand(pik.imag_part());
    const ex a = a_coefficient(), xi = S("xi"), lambda = S("lambda");
    const bool im_ok = same(im, k * (a - k * k));
    const bool re_at_0 = positive_by_form(re.subs(k == 0));
    const ex re_at_root = normal(re.subs(pow(k, 2) == a));
    verify(im_ok && re_at_0 && same(re_at_root, -pow(a, 2) * xi) && positive_by_form(-re_at_root),
           "p(ik) != 0 for every real k: Im p(ik) = k(a - k^2) vanishes only at k = 0 (Re = a lambda > 0) and "
           "k^2 = a (Re = -a^2 xi < 0): one periodic solution at every order");
}

}  // namespace

TEST_CASE("equilibrium") { equilibrium(); }
TEST_CASE("jacobian") { jacobian(); }
TEST_CASE("characteristic_polynomial") { characteristic(); }
TEST_CASE("routh_hurwitz") { routh_hurwitz(); }
TEST_CASE("engine_operator") { engine_operator(); }
