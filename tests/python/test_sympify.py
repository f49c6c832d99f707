"""bristlebot.sympify's one-pass reader (python/bristlebot/_ginac_syntax.py)
against sympy's own parser: the same expression, structurally, for every exact
string of a symbolic derivation and of one at a point (irrational constants),
and the fallback for text outside GiNaC's printed syntax."""
import sympy

import bristlebot
from bristlebot import _ginac_syntax


def strings(d):
    out = [str(v) for key in ("mean_velocity", "omega_inv", "forcing_amplitude", "eta_of_r0") for v in getattr(d, key)]
    for orders in d.series.values():
        for order in orders:
            for h in order:
                out += [str(h.cos), str(h.sin)]
    out += [str(v) for v in d.first_order_forcing.values()]
    return out


def reference(text, names):
    loc = {n: sympy.Symbol(n) for n in names}
    loc["Pi"] = sympy.pi
    loc.pop("lambda", None)
    loc["lambda__b"] = sympy.Symbol("lambda")
    import re
    return sympy.sympify(re.sub(r"\blambda\b", "lambda__b", text), locals=loc)


def check(d):
    names = set(d.parameters) | {d.small_parameter}
    texts = strings(d)
    assert len(texts) > 20
    for text in texts:
        fast = _ginac_syntax.parse(text, dict({n: sympy.Symbol(n) for n in names}, Pi=sympy.pi, I=sympy.I))
        assert fast == reference(text, names), text


def test_symbolic_order_3_equals_sympys_parser():
    check(bristlebot.derive(order=3))


def test_point_with_irrational_constants():
    d = bristlebot.derive(order=4, at={"xi": 2, "lambda": "1/2", "tan_alpha": "3/4", "c": "1/3"})
    assert str(d.forcing_amplitude[1]) == "1/2*sqrt(541/832)"
    check(d)
    assert bristlebot.sympify(d.forcing_amplitude[1]) == sympy.sqrt(sympy.Rational(541, 832)) / 2


def test_outside_the_syntax_falls_back():
    # '**' is not GiNaC's printed syntax: the reader refuses, sympify's parser reads it.
    try:
        _ginac_syntax.parse("x**2", {"x": sympy.Symbol("x")})
        raise AssertionError("the one-pass reader accepted '**'")
    except ValueError:
        pass
    assert bristlebot.sympify("x**2", ["x"]) == sympy.Symbol("x") ** 2
