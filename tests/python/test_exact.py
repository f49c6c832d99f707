# Exact coefficients: bristlebot.derive() against the command line's JSON,
# coefficient by coefficient as Fractions at two rational points, against
# the paper's closed forms, and the symbolic strings through sympy (the
# symbolic derivation at a point equals the exact-ring derivation there).
from fractions import Fraction

import pytest

import bristlebot
from conftest import cli_json

# Two rational points: omega derived (= 2) at the first, xi derived (= 3/4) at the second.
POINTS = [
    ({"xi": 2, "lambda": "1/2", "tan_alpha": Fraction(3, 4), "c": "1/3"}, "xi=2,lambda=1/2,tan_alpha=3/4,c=1/3"),
    ({"lambda": "1/3", "omega": "3/2", "tan_alpha": 2, "c": 0.2}, "lambda=1/3,omega=3/2,tan_alpha=2,c=1/5"),
]
K = 6


def exact_or_string(text):
    try:
        return Fraction(text)
    except ValueError:
        return text


@pytest.mark.parametrize("at,spec", POINTS)
def test_every_coefficient_equals_the_cli_json(at, spec):
    d = bristlebot.derive(order=K, at=at)
    text, doc = cli_json("derive", "--order", str(K), "--at", spec)
    assert d.to_json() == text  # the same document, byte for byte
    assert d.order == K and d.small_parameter == "eta" and d.numeric
    compared = 0
    for key in ("mean_velocity", "omega_inv", "forcing_amplitude", "eta_of_r0"):
        ours = getattr(d, key)
        assert len(ours) == len(doc[key]) > 0
        for j, (mine, theirs) in enumerate(zip(ours, doc[key])):
            assert mine == exact_or_string(theirs["exact"]), (key, j)
            assert getattr(d, key + "_values")[j] == theirs["value"]
            compared += 1
    # At a rational point the mean velocity and every harmonic are real rationals.
    assert all(isinstance(v, Fraction) for v in d.mean_velocity + d.omega_inv)
    assert set(d.series) == set(doc["series"]) == {"theta", "w", "n", "f"}
    for name, orders in doc["series"].items():
        assert len(d.series[name]) == K + 1
        for j, harmonics in enumerate(orders):
            mine = d.series[name][j]
            assert [h.k for h in mine] == [h["k"] for h in harmonics]
            for h, theirs in zip(mine, harmonics):
                assert isinstance(h.cos, Fraction) and isinstance(h.sin, Fraction)
                assert h.cos == Fraction(theirs["cos"]) and h.sin == Fraction(theirs["sin"])
                assert (h.cos_value, h.sin_value) == (theirs["cos_value"], theirs["sin_value"])
                compared += 2
    assert compared > 100
    # An irrational coefficient stays a string: r_1 = sqrt(...) here.
    assert isinstance(d.forcing_amplitude[1], str) and "sqrt" in d.forcing_amplitude[1]


@pytest.mark.parametrize("at,spec", POINTS)
def test_closed_forms_of_the_paper(at, spec):
    d = bristlebot.derive(order=4, at=at)
    xi, lam, t, c = (Fraction(d.parameters[n]) for n in ("xi", "lambda", "tan_alpha", "c"))
    # w* = -(xi - lambda) / (2 (1 + (xi - lambda)^2))   (the paper's mean velocity)
    assert d.mean_velocity[2] == -(xi - lam) / (2 * (1 + (xi - lam) ** 2))
    assert d.mean_velocity[0] == d.mean_velocity[1] == d.mean_velocity[3] == 0
    # delta_2 = c (2 tan^2 a - 1) / (2 tan a), independent of lambda (README)
    assert d.omega_inv[:3] == [1, 0, c * (2 * t * t - 1) / (2 * t)]
    # zero order: theta_0 = 0, n_0 = 1 (the rest state)
    assert d.series["n"][0] == [bristlebot.Harmonic(0, Fraction(1), 0, 1.0, 0.0)]


def test_symbolic_strings_through_sympy():
    sympy = pytest.importorskip("sympy")
    sym = bristlebot.derive(order=2)
    text, doc = cli_json("derive", "--order", "2")
    assert sym.to_json() == text and not sym.numeric
    assert sym.parameters["xi"] == "xi"
    s = sym.sympy()
    # Every string reads back exactly: the CLI's strings and ours give the same expression.
    for j, e in enumerate(doc["mean_velocity"]):
        assert sympy.simplify(s["mean_velocity"][j] - bristlebot.sympify(e["exact"])) == 0
    names = {n: sympy.Symbol(n) for n in ("xi", "lambda", "omega", "tan_alpha", "c")}
    xi, lam = names["xi"], names["lambda"]
    assert sympy.simplify(s["mean_velocity"][2] + (xi - lam) / (2 * (1 + (xi - lam) ** 2))) == 0
    # The symbolic series at a rational point equals the exact-ring derivation there.
    at = {"xi": Fraction(3, 4), "lambda": Fraction(1, 3), "omega": Fraction(3, 2), "tan_alpha": 2, "c": Fraction(1, 5)}
    exact = bristlebot.derive(order=2, at=at)
    subs = {names[n]: sympy.Rational(v.numerator, v.denominator) if isinstance(v, Fraction) else v for n, v in at.items()}
    checked = 0
    for name, orders in s["series"].items():
        for j, harmonics in enumerate(orders):
            assert [h.k for h in harmonics] == [h.k for h in exact.series[name][j]]
            for h, e in zip(harmonics, exact.series[name][j]):
                for mine, theirs in ((h.cos, e.cos), (h.sin, e.sin)):
                    value = sympy.nsimplify(sympy.simplify(mine.subs(subs)))
                    assert value == sympy.Rational(theirs.numerator, theirs.denominator), (name, j, h.k)
                    checked += 1
    assert checked >= 10
    for p, v in enumerate(s["omega_inv"]):
        assert sympy.simplify(v.subs(subs)) == sympy.Rational(str(exact.omega_inv[p]))


def test_numeric_ring_matches_the_exact_values():
    at = POINTS[0][0]
    exact = bristlebot.derive(order=6, at=at)
    num = bristlebot.derive(order=6, at=at, numeric=True)
    assert num.ring != exact.ring
    for a, b in zip(num.mean_velocity_values, exact.mean_velocity):
        assert a == pytest.approx(float(b), rel=1e-13, abs=1e-15)
    text, _ = cli_json("derive", "--order", "6", "--at", POINTS[0][1], "--numeric", "--digits", "30")
    assert bristlebot.derive(order=6, at=at, numeric=True, digits=30).to_json() == text


def test_resonant_constants():
    # Issue 22: .constants of a resonant model, exact, against published values
    # (van der Pol omega_2 = -1/16 by hand, omega_4 = 17/3072, omega_6 = 35/884736:
    # Andersen & Geer, SIAM J. Appl. Math. 42 (1982); Mathieu a_1 = 1 + q - q^2/8 - q^3/64:
    # DLMF 28.6.1), and the same document as the command line's JSON.
    d = bristlebot.derive(model="van_der_pol", order=6)
    assert d.constants["omega"] == [1, 0, Fraction(-1, 16), 0, Fraction(17, 3072), 0, Fraction(35, 884736)]
    assert list(d.constants_values["omega"]) == pytest.approx([float(x) for x in d.constants["omega"]], rel=1e-15)
    text, doc = cli_json("derive", "--model", "van_der_pol", "--order", "6")
    assert d.to_json() == text
    m = bristlebot.derive(model="mathieu", order=3)
    assert m.constants == {"a": [1, 1, Fraction(-1, 8), Fraction(-1, 64)]}
    assert bristlebot.derive(model="duffing", order=2).constants == {}
