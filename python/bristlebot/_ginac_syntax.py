"""GiNaC's input syntax (the engine's exact strings) read into sympy in one pass.

sympy.sympify evaluates a sum of n terms as n - 1 binary additions, each of
which re-flattens and re-sorts the partial sum: quadratic in n, 14.6 s for the
symbolic order-4 bristle-bot (docs/python.md), and its left-to-right
products ask costly questions (see product()). This reader builds every sum
from its whole list of terms at once (sympy.Add(*terms)), which gives the same
canonical expression: sympy's flattening sorts the terms, so the result does not
depend on how they were grouped. Products, which have few factors, are formed
left to right as Python would (a number times a sum distributes only then). Grammar (GiNaC's printer, src/model/canonical_print):

    sum     := product (('+' | '-') product)*
    product := unary (('*' | '/') unary)*
    unary   := '-' unary | power
    power   := atom ('^' unary)?
    atom    := integer | decimal | NAME | NAME '(' sum (',' sum)* ')' | '(' sum ')'

Anything else raises ValueError, and bristlebot.sympify falls back to sympy's
own parser.
"""

import re

_TOKEN = re.compile(r"\s*(?:(?P<num>[0-9]+(?:\.[0-9]*)?(?:[eE][-+]?[0-9]+)?)|(?P<name>[A-Za-z_][A-Za-z_0-9]*)|(?P<op>[-+*/^(),]))")

_FUNCTIONS = {"sqrt": "sqrt", "sin": "sin", "cos": "cos", "tan": "tan", "exp": "exp", "log": "log",
              "atan": "atan", "asin": "asin", "acos": "acos", "sinh": "sinh", "cosh": "cosh", "tanh": "tanh",
              "abs": "Abs", "atan2": "atan2"}


def parse(text, names):
    """text as a sympy expression; `names` maps a name to its sympy object (symbols, Pi, I)."""
    import sympy

    tokens = []
    pos = 0
    text = text.strip()
    while pos < len(text):
        m = _TOKEN.match(text, pos)
        if not m or m.end() == pos:
            raise ValueError("unexpected character at %d" % pos)
        pos = m.end()
        kind = m.lastgroup
        tokens.append((kind, m.group(kind)))
    tokens.append(("end", None))
    i = 0

    def peek():
        return tokens[i]

    def take(value=None):
        nonlocal i
        tok = tokens[i]
        if value is not None and tok[1] != value:
            raise ValueError("expected %r" % value)
        i += 1
        return tok

    def sum_():
        terms = [product()]
        while peek()[1] in ("+", "-"):
            sign = take()[1]
            t = product()
            terms.append(-t if sign == "-" else t)
        return terms[0] if len(terms) == 1 else sympy.Add(*terms)

    def product():
        # The value of a * b / c evaluated left to right, as sympify does: sympy
        # distributes a number over a sum only in a two-factor product, so
        # Mul(*factors) could differ in form. Each step is the two-factor
        # product Mul(result, f) (x / f is Mul(x, Pow(f, -1)) in sympy), formed
        # without its cost where no number takes part: then Mul.flatten's
        # two-factor case does nothing but ask whether the first factor is
        # zero, which for a fresh product or sum walks every term (most of the
        # 12.5 s that sympify took on the symbolic order-4 bristle-bot), and its
        # general case unpacks a product operand, so Mul(*result.args, f) is the
        # same expression, and Mul(f, result) the same with the cheap question.
        result = unary()
        while peek()[1] in ("*", "/"):
            op = take()[1]
            f = unary()
            if op == "/":
                f = sympy.Pow(f, -1)
            if result.is_Rational or f.is_Rational:
                result = result * f
            elif result.is_Mul:
                result = sympy.Mul(*result.args, f)
            elif f.is_Mul:
                result = sympy.Mul(result, *f.args)
            else:
                result = sympy.Mul(f, result)
        return result

    def unary():
        if peek()[1] == "-":
            take()
            return -unary()
        return power()

    def power():
        base = atom()
        if peek()[1] == "^":
            take()
            return sympy.Pow(base, unary())
        return base

    def atom():
        kind, value = take()
        if kind == "num":
            if any(ch in value for ch in ".eE"):
                return sympy.Float(value)
            return sympy.Integer(value)
        if kind == "name":
            if peek()[1] == "(":
                if value not in _FUNCTIONS:
                    raise ValueError("unknown function %s" % value)
                take("(")
                args = [sum_()]
                while peek()[1] == ",":
                    take()
                    args.append(sum_())
                take(")")
                return getattr(sympy, _FUNCTIONS[value])(*args)
            if value in names:
                return names[value]
            raise ValueError("unknown name %s" % value)
        if value == "(":
            e = sum_()
            take(")")
            return e
        raise ValueError("unexpected %r" % value)

    result = sum_()
    if peek()[0] != "end":
        raise ValueError("trailing input")
    return result
