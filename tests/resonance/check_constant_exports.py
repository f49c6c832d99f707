#!/usr/bin/env python3
"""The solved constants of a resonant model in every export (issue 22).

usage: check_constant_exports.py BRISTLEBOT WORKDIR

The expected values are independent of the engine:
  - van der Pol, omega(eps) = 1 - eps^2/16 + 17 eps^4/3072 + 35 eps^6/884736 + ...
    (omega_2 by hand, omega_4 and omega_6 as tabulated by Andersen & Geer,
    SIAM J. Appl. Math. 42 (1982) 678-693);
  - Mathieu a_1(q) = 1 + q - q^2/8 - q^3/64 - q^4/1536 + 11 q^5/36864 + ...
    (DLMF 28.6.1).
Each export is evaluated by its own system where this machine has it: the
C++ export compiled and run (g++), the sympy module imported, the MATLAB
files run in Octave (skipped, and said so, without octave); the Wolfram file
(no Wolfram kernel here) and the LaTeX document are read: their constant
definitions parsed as exact rationals; the LaTeX document is compiled with
pdflatex where installed. Exit 0 = every check passed.
"""
import os
import re
import shutil
import subprocess
import sys
from fractions import Fraction as Q

bristlebot, work = sys.argv[1], sys.argv[2]
os.makedirs(work, exist_ok=True)
failures = []

VDP = [Q(1), Q(0), Q(-1, 16), Q(0), Q(17, 3072), Q(0), Q(35, 884736)]
MATHIEU = [Q(1), Q(1), Q(-1, 8), Q(-1, 64), Q(-1, 1536), Q(11, 36864)]


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def run(cmd, **kw):
    r = subprocess.run(cmd, capture_output=True, text=True, **kw)
    if r.returncode != 0:
        sys.exit("command failed (%d): %s\n%s%s" % (r.returncode, " ".join(cmd), r.stdout, r.stderr))
    return r.stdout


def close(x, q, tol=4e-16):
    return abs(x - float(q)) <= tol * max(1.0, abs(float(q)))


def export(model, K, tag):
    d = os.path.join(work, tag)
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
    run([bristlebot, "export", "--model", model, "--order", str(K), "--cpp", d, "--sympy", os.path.join(d, tag + ".py"),
         "--mathematica", os.path.join(d, tag + ".wl"), "--matlab", os.path.join(d, "m"), "--latex",
         os.path.join(d, tag + ".tex"), "--force"])
    return d


for model, K, expected, name in (("van_der_pol", 6, VDP, "omega"), ("mathieu", 5, MATHIEU, "a")):
    tag = model
    d = export(model, K, tag)
    stem = "%s_order%d" % (model, K)

    # C++: compiled, constant_NAME(j, p) and constant_NAME_sum(p, eta).
    driver = os.path.join(d, "driver.cpp")
    with open(driver, "w") as f:
        f.write('#include "%s.h"\n#include <cstdio>\nusing namespace bristlebot::generated::%s;\n'
                "int main() {\n    Parameters p;\n" % (stem, stem))
        f.write("    for (int j = 0; j <= %d; ++j) std::printf(\"%%.17g\\n\", constant_%s(j, p));\n" % (K + 1, name))
        f.write("    std::printf(\"%%.17g\\n\", constant_%s_sum(p, 0.125));\n    return 0;\n}\n" % name)
    exe = os.path.join(d, "driver")
    run(["g++", "-std=c++17", "-O1", "-Wall", "-Wextra", "-Werror", "-I", d, driver, os.path.join(d, stem + ".cpp"),
         "-o", exe])
    values = [float(v) for v in run([exe]).split()]
    for j, q in enumerate(expected):
        check(close(values[j], q), "%s C++ constant_%s(%d) = %r, expected %s" % (model, name, j, values[j], q))
    check(values[K + 1] == 0.0, "%s C++ constant_%s(%d) beyond the order is 0" % (model, name, K + 1))
    exact_sum = sum(q * Q(1, 8) ** j for j, q in enumerate(expected))
    check(close(values[K + 2], exact_sum, 1e-15), "%s C++ constant_%s_sum(p, 1/8) = %r, expected %.17g" %
          (model, name, values[K + 2], float(exact_sum)))

    # sympy: constants[NAME][j], exact.
    sys.path.insert(0, d)
    mod = __import__(tag)
    sys.path.pop(0)
    import sympy
    got = mod.constants[name]
    check(len(got) == K + 1, "%s sympy constants['%s'] has %d coefficients" % (model, name, len(got)))
    for j, q in enumerate(expected):
        check(sympy.nsimplify(got[j]) == sympy.Rational(q.numerator, q.denominator) and got[j].is_Rational,
              "%s sympy constants['%s'][%d] = %s, expected %s" % (model, name, j, got[j], q))

    # Wolfram: HEAD["constant_NAME_j"] = <rational>; and HEADConstant["NAME"] = {...}.
    wl = open(os.path.join(d, tag + ".wl")).read()
    # The Wolfram head is the namespace without '_' (vanDerPolOrder6): read it from HEADOrder = K.
    head = re.search(r"^(\w+)Order = %d;$" % K, wl, re.M).group(1)
    for j, q in enumerate(expected):
        m = re.search(r'^%s\["constant_%s_%d"\] = ([-()0-9/ ]+);$' % (re.escape(head), name, j), wl, re.M)
        value = None
        if m:
            text = re.sub(r"(\d+)", r"Q(\1)", m.group(1))
            value = eval(text, {"Q": Q})
        check(value == q, "%s Wolfram constant_%s_%d = %s, expected %s" % (model, name, j, m and m.group(1), q))
    listed = ", ".join('%s["constant_%s_%d"]' % (head, name, j) for j in range(K + 1))
    check('%sConstant["%s"] = {%s};' % (head, name, listed) in wl, "%s Wolfram %sConstant[\"%s\"] lists c_0..c_%d" %
          (model, head, name, K))

    # MATLAB/Octave: c = STEM_coefficients(struct()); STEM_constant(c, NAME, eta).
    mdir = os.path.join(d, "m")
    check(os.path.exists(os.path.join(mdir, stem + "_constant.m")), "%s MATLAB %s_constant.m written" % (model, stem))
    octave = shutil.which("octave-cli") or shutil.which("octave")
    if octave:
        script = ("c = %s_coefficients(struct()); printf('%%.17g\\n', [%s]); printf('%%.17g\\n', %s_constant(c, '%s', 0.125));"
                  % (stem, " ".join("c.constant_%s_%d" % (name, j) for j in range(K + 1)), stem, name))
        out = run([octave, "--norc", "-q", "--eval", "addpath('%s'); %s" % (mdir, script)])
        mv = [float(v) for v in out.split()]
        for j, q in enumerate(expected):
            check(close(mv[j], q), "%s Octave c.constant_%s_%d = %r, expected %s" % (model, name, j, mv[j], q))
        check(close(mv[K + 1], exact_sum, 1e-15), "%s Octave %s_constant(c, '%s', 1/8) = %r" % (model, stem, name, mv[K + 1]))
    else:
        print("skip Octave: octave not installed (the MATLAB files are only checked to exist)")

    # LaTeX: the Constants section, NAME_{j} = value for the nonzero c_j.
    tex = open(os.path.join(d, tag + ".tex")).read()
    check("\\section{Constants}" in tex, "%s LaTeX has a Constants section" % model)
    sym = "\\" + name if name == "omega" else name
    for j, q in enumerate(expected):
        if q == 0:
            continue
        frac = ("%s" % abs(q.numerator)) if q.denominator == 1 else "\\frac{%d}{%d}" % (abs(q.numerator), q.denominator)
        line = "%s_{%d} &= %s%s" % (sym, j, "-" if q < 0 else "", frac)
        check(line in tex, "%s LaTeX line %s" % (model, line))
    if shutil.which("pdflatex"):
        r = subprocess.run(["pdflatex", "-halt-on-error", "-interaction=nonstopmode", tag + ".tex"], cwd=d,
                           capture_output=True, text=True, timeout=300)
        check(r.returncode == 0, "%s LaTeX document compiles with pdflatex" % model)
    else:
        print("skip pdflatex: not installed")

if failures:
    print("%d failed" % len(failures))
    sys.exit(1)
print("all passed")
