#!/usr/bin/python3
"""Round trip of `bristlebot export --sympy/--mathematica/--matlab` (issue 15).

Run by Debian's /usr/bin/python3 (python3-sympy).
  sympy:       every coefficient of the export equals the one of `derive --json`
               exactly: at two rational points (order 4) as sympy Rationals,
               and symbolically at order 2 (cancel/simplify of the difference).
  mathematica: the .wl file's brackets, braces, parentheses and comments
               balance; every definition is read back by sympy's Wolfram
               parser and equals the JSON coefficient exactly.
  matlab:      with octave-cli, the order-2 symbolic functions are evaluated
               at both points at once (parameters as 1x2 arrays) and agree
               with the JSON values to 1e-12 relative; without Octave, the
               files' parentheses balance and every operator is elementwise.
  every export is byte-identical when written twice.
Usage: check_formula_exports.py BRISTLEBOT WORKDIR [OCTAVE_CLI]
"""
import filecmp
import importlib.util
import json
import os
import re
import shutil
import subprocess
import sys

import sympy
from sympy.parsing.mathematica import parse_mathematica
from sympy.parsing.sympy_parser import parse_expr, standard_transformations

BRISTLEBOT, WORK = sys.argv[1], sys.argv[2]
OCTAVE = sys.argv[3] if len(sys.argv) > 3 and sys.argv[3] else None
POINTS = ["xi=2,lambda=1/2,tan_alpha=3/4,c=1/3", "xi=3/10,lambda=7/5,omega=1/2,c=-2/5,tan_alpha=1/3"]
failures = 0


def check(ok, what):
    global failures
    print(("PASS: " if ok else "FAIL: ") + what)
    if not ok:
        failures += 1


def run(*args):
    r = subprocess.run([BRISTLEBOT, *args], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("bristlebot %s failed (%d): %s" % (" ".join(args), r.returncode, r.stderr))


def export(tag, order, at, out):
    os.makedirs(out, exist_ok=True)
    args = ["export", "--order", str(order)] + (["--at", at] if at else [])
    run(*args, "--sympy", out + "/m.py", "--mathematica", out + "/m.wl", "--matlab", out + "/matlab", "--force")
    run("derive", "--order", str(order), *(["--at", at] if at else []), "--json", out + "/d.json", "--force")
    # Determinism: a second export, byte for byte.
    again = out + "/again"
    os.makedirs(again, exist_ok=True)
    run(*args, "--sympy", again + "/m.py", "--mathematica", again + "/m.wl", "--matlab", again + "/matlab", "--force")
    same = filecmp.cmp(out + "/m.py", again + "/m.py", shallow=False) and filecmp.cmp(out + "/m.wl", again + "/m.wl", shallow=False)
    for f in sorted(os.listdir(out + "/matlab")):
        same = same and filecmp.cmp(out + "/matlab/" + f, again + "/matlab/" + f, shallow=False)
    check(same, "%s: the sympy, Wolfram and MATLAB exports are byte-identical when written twice" % tag)
    with open(out + "/d.json") as f:
        return json.load(f)


def load_module(path, name):
    spec = importlib.util.spec_from_file_location(name, path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def json_coefficients(doc):
    """flat name -> GiNaC-syntax string, in the names of the C++/sympy exports."""
    out = {}
    for name, orders in doc["series"].items():
        for j, harmonics in enumerate(orders):
            for h in harmonics:
                out["%s_%d_cos_%d" % (name, j, h["k"])] = h["cos"]
                if h["k"] > 0:
                    out["%s_%d_sin_%d" % (name, j, h["k"])] = h["sin"]
    for key, stem in [("mean_velocity", "mean_velocity_"), ("forcing_amplitude", "forcing_amplitude_"),
                      ("eta_of_r0", "eta_of_r0_"), ("omega_inv", "omega_inv_")]:
        for j, e in enumerate(doc.get(key, [])):
            out[stem + str(j)] = e["exact"]
    first = doc.get("first_order_forcing", {"rho_omega": "0", "phi_omega": "0"})
    out["rho"], out["phi"] = first["rho_omega"], first["phi_omega"]
    return out


def parse_ginac(text, symbols):
    # GiNaC syntax: ^ for powers; `lambda` is a Python keyword.
    text = re.sub(r"\blambda\b", "lambda_", text.replace("^", "**"))
    local = {("lambda_" if k == "lambda" else k): v for k, v in symbols.items()}
    local.update({"atan2": sympy.atan2, "sqrt": sympy.sqrt, "Pi": sympy.pi, "abs": sympy.Abs})
    return parse_expr(text, local_dict=local, transformations=standard_transformations)


def equal(a, b, rational_point):
    if rational_point and b.is_Rational:
        return a.is_Rational and a == b
    d = sympy.cancel(sympy.together(a - b))
    return d == 0 or sympy.simplify(d) == 0


def symbols_of(mod):
    s = dict(mod.parameters)
    s[str(mod.small)] = mod.small
    return s


def compare(tag, exported, doc, symbols, rational_point):
    expected = json_coefficients(doc)
    check(set(exported) == set(expected),
          "%s: the export has exactly the JSON's %d coefficients (%d exported)" % (tag, len(expected), len(exported)))
    bad = [n for n in expected if n in exported and not equal(sympy.sympify(exported[n]), parse_ginac(expected[n], symbols), rational_point)]
    check(not bad, "%s: every coefficient equals the JSON's exactly%s" % (tag, (" (differ: %s)" % bad[:5]) if bad else ""))


def wolfram_balanced(text):
    stack, i = [], 0
    pairs = {")": "(", "]": "[", "}": "{"}
    while i < len(text):
        if text.startswith("(*", i):
            end = text.find("*)", i + 2)
            if end < 0:
                return False
            i = end + 2
            continue
        ch = text[i]
        if ch == '"':
            end = text.find('"', i + 1)
            if end < 0:
                return False
            i = end + 1
            continue
        if ch in "([{":
            stack.append(ch)
        elif ch in ")]}":
            if not stack or stack.pop() != pairs[ch]:
                return False
        i += 1
    return not stack


def check_wolfram(tag, path, doc, mod, rational_point):
    text = open(path).read()
    check(wolfram_balanced(text), "%s: Wolfram file: brackets, braces, parentheses, strings and comments balance" % tag)
    code = re.sub(r"\(\*.*?\*\)", "", text, flags=re.S)
    check("_" not in re.sub(r'"[^"]*"', "", code), "%s: Wolfram file: no '_' outside strings (it would be a pattern)" % tag)
    check(re.search(r"\d\.\d", code) is None, "%s: Wolfram file: no decimal numbers (exact rationals only)" % tag)
    # Coefficient definitions: <model>Order<K>["name"] = ...; (not ...Series["f"]).
    defs = dict(re.findall(r'^[a-z]\w*Order\d+\["(\w+)"\] = (.*);$', text, flags=re.M))
    # Wolfram symbols back to the model's names (tan_alpha <- tanAlpha).
    back = {}
    for name, sym in symbols_of(mod).items():
        camel = re.sub(r"_(\w)", lambda m: m.group(1).upper(), name)
        back[sympy.Symbol(camel)] = sym
    # sympy's Wolfram parser cannot name a symbol `lambda` (a Python keyword).
    back[sympy.Symbol("lambdaX")] = back.pop(sympy.Symbol("lambda"), sympy.Symbol("lambda"))
    exported = {n: parse_mathematica(re.sub(r"\blambda\b", "lambdaX", rhs)).xreplace(back) for n, rhs in defs.items()}
    compare(tag + " (Wolfram read back by sympy.parsing.mathematica)", exported, doc, symbols_of(mod), rational_point)


def check_matlab(tag, dirname, docs):
    files = sorted(os.listdir(dirname))
    check(len(files) == 3, "%s: MATLAB: three function files (%s)" % (tag, ", ".join(files)))
    for f in files:
        body = "\n".join(l for l in open(os.path.join(dirname, f)).read().splitlines() if not l.lstrip().startswith("%"))
        depth, ok = 0, True
        for ch in body:
            depth += ch == "("
            depth -= ch == ")"
            ok = ok and depth >= 0
        check(ok and depth == 0, "%s: MATLAB %s: parentheses balance" % (tag, f))
        # Strings and exact scalar literals (3/4) aside, every operator is elementwise.
        plain = re.sub(r"\(\d+/\d+\)", "", re.sub(r"'[^']*'", "", body))
        check(re.search(r"(?<![.])[*/^]", plain) is None, "%s: MATLAB %s: every *, / and ^ is elementwise" % (tag, f))
    if not OCTAVE:
        print("SKIP: %s: octave-cli not found, MATLAB files checked by syntax only" % tag)
        return
    coeffs = [n for n in sorted(json_coefficients(docs[0]))]
    stem = [f for f in files if f.endswith("_coefficients.m")][0][:-2]
    params = {}
    for doc in docs:
        for name, v in doc["parameters"].items():
            params.setdefault(name, []).append(v["value"])
    script = "addpath('%s');\np = struct();\n" % dirname
    for name, values in params.items():
        script += "p.%s = [%s];\n" % (name, " ".join("%.17g" % v for v in values))
    script += "c = %s(p);\nnames = fieldnames(c);\n" % stem
    script += "for i = 1:numel(names)\n  v = c.(names{i});\n  printf('%s %d %d %.17g %.17g\\n', names{i}, size(v, 1), size(v, 2), v(1), v(2));\nend\n"
    r = subprocess.run([OCTAVE, "--quiet", "--no-gui", "--eval", script], capture_output=True, text=True)
    check(r.returncode == 0, "%s: octave-cli evaluates %s (exit %d%s)" % (tag, stem, r.returncode, (": " + r.stderr.strip()[:300]) if r.returncode else ""))
    if r.returncode:
        return
    got = {}
    for line in r.stdout.splitlines():
        name, rows, cols, a, b = line.split()
        got[name] = (int(rows), int(cols), float(a), float(b))
    check(set(got) == set(coeffs), "%s: Octave gives every coefficient (%d of %d)" % (tag, len(got), len(coeffs)))
    check(all(v[0] == 1 and v[1] == 2 for v in got.values()), "%s: Octave: every coefficient has the parameters' 1x2 shape" % tag)
    worst = 0.0
    for n in coeffs:
        for i, doc in enumerate(docs):
            want = float(sympy.N(parse_ginac(json_coefficients(doc)[n], {}), 30))
            have = got.get(n, (0, 0, float("nan"), float("nan")))[2 + i]
            err = abs(have - want) / max(abs(want), 1e-300) if want != 0 else abs(have)
            worst = max(worst, err)
    check(worst < 1e-12, "%s: Octave values equal the JSON at both points (worst relative error %.3g < 1e-12)" % (tag, worst))


shutil.rmtree(WORK, ignore_errors=True)
# Order 4 at two rational points: exact rational equality.
for i, at in enumerate(POINTS):
    out = "%s/point%d" % (WORK, i + 1)
    doc = export("order 4 at " + at, 4, at, out)
    mod = load_module(out + "/m.py", "export_point%d" % (i + 1))
    check(mod.order == 4 and not mod.parameters, "order 4 at %s: the module has order 4 and no free parameter" % at)
    compare("sympy, order 4 at " + at, mod.coefficients, doc, symbols_of(mod), True)
    check_wolfram("order 4 at " + at, out + "/m.wl", doc, mod, True)
# Order 2, every parameter symbolic: symbolic equality; MATLAB/Octave at both points.
out = WORK + "/symbolic"
doc = export("order 2 symbolic", 2, "", out)
mod = load_module(out + "/m.py", "export_symbolic")
check(sorted(mod.parameters) == ["c", "lambda", "omega", "tan_alpha", "xi"],
      "order 2 symbolic: the module declares the symbols c, lambda, omega, tan_alpha, xi")
compare("sympy, order 2 symbolic", mod.coefficients, doc, symbols_of(mod), False)
check_wolfram("order 2 symbolic", out + "/m.wl", doc, mod, False)
truncated = mod.truncated("theta")
check(sympy.simplify(truncated.subs(mod.small, 0) - 1) == 0, "order 2 symbolic: truncated('theta') at eta = 0 is theta_0 = 1")
docs = []
for i, at in enumerate(POINTS):
    run("derive", "--order", "2", "--at", at, "--json", "%s/d2_%d.json" % (WORK, i), "--force")
    docs.append(json.load(open("%s/d2_%d.json" % (WORK, i))))
check_matlab("order 2 symbolic", out + "/matlab", docs)
print("%d failures" % failures)
sys.exit(1 if failures else 0)
