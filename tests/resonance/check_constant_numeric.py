#!/usr/bin/env python3
"""--numeric and radius for the constants of a resonant model (issue 22).

usage: check_constant_numeric.py BRISTLEBOT

  - derive --numeric (complex double, and CLN floats at 40 digits) gives the
    constants of van der Pol and Mathieu: against the exact coefficients
    below (independent: van der Pol omega_2 = -1/16 by hand, omega_4 =
    17/3072, omega_6 = 35/884736 tabulated by Andersen & Geer, SIAM J. Appl.
    Math. 42 (1982) 678-693; Mathieu a_1 by DLMF 28.6.1), and against the
    exact derivation of the same model through order 16 (a second ring);
  - radius reports a row for the constant omega; its radius of convergence
    is that of Andersen & Geer (1982): the series of omega in eps^2
    converges for |eps^2| < 3.42 (their estimate from 164 terms: a pair of
    complex-conjugate singularities), i.e. |eps| < sqrt(3.42) = 1.849, here
    within 1 %.
Exit 0 = every check passed.
"""
import json
import subprocess
import sys
from fractions import Fraction as Q

bristlebot = sys.argv[1]
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def run(args):
    r = subprocess.run([bristlebot] + args, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("bristlebot %s failed (%d): %s%s" % (" ".join(args), r.returncode, r.stdout, r.stderr))
    return r.stdout


def constants(args):
    return json.loads(run(["derive"] + args + ["--json", "-"]))["constants"]


KNOWN = {"van_der_pol": ("omega", {0: Q(1), 1: Q(0), 2: Q(-1, 16), 3: Q(0), 4: Q(17, 3072), 5: Q(0),
                                   6: Q(35, 884736)}),
         "mathieu": ("a", {0: Q(1), 1: Q(1), 2: Q(-1, 8), 3: Q(-1, 64), 4: Q(-1, 1536), 5: Q(11, 36864)})}

for model, (name, known) in KNOWN.items():
    exact = constants(["--model", model, "--order", "16"])[name]
    check(len(exact) == 17, "%s exact: %d coefficients of %s" % (model, len(exact), name))
    for ring, extra, tol in (("complex double", [], 1e-13), ("cln-float(40)", ["--digits", "40"], 1e-30)):
        num = constants(["--model", model, "--order", "60", "--numeric"] + extra)[name]
        check(len(num) == 61, "%s %s: %d coefficients of %s" % (model, ring, len(num), name))
        for j, q in known.items():
            v = float(num[j]["value"])
            check(abs(v - float(q)) <= 1e-15 * max(1, abs(float(q))) + 1e-300,
                  "%s %s: %s_%d = %r, expected %s" % (model, ring, name, j, v, q))
        worst = 0.0
        for j in range(17):
            e, v = float(exact[j]["value"]), float(num[j]["value"])
            scale = max(abs(e), 1e-300)
            worst = max(worst, abs(v - e) / scale if e != 0 else abs(v))
        check(worst <= max(tol, 1e-13), "%s %s: orders 0..16 agree with the exact ring (worst relative %.1e)" %
              (model, ring, worst))

# radius of the constant's series: van der Pol omega, Andersen & Geer's 3.42.
report = json.loads(run(["radius", "--model", "van_der_pol", "--order", "80", "--json", "-"]))
rows = {s["name"]: s for s in report["series"]}
check("omega" in rows, "radius reports the constant omega (rows: %s)" % ", ".join(rows))
if "omega" in rows:
    s = rows["omega"]
    check(s["variable"] == "eta^2", "omega is a series in eps^2 (variable %s)" % s["variable"])
    r = s.get("radius")
    check(r is not None and abs(r - 3.42 ** 0.5) <= 0.01 * 3.42 ** 0.5,
          "radius of omega in eps = %s, Andersen & Geer sqrt(3.42) = %.4f" % (r, 3.42 ** 0.5))
table = run(["radius", "--model", "van_der_pol", "--order", "80"])
check(any(line.split()[:1] == ["omega"] for line in table.splitlines()), "the radius table has a row omega")

if failures:
    print("%d failed" % len(failures))
    sys.exit(1)
print("all passed")
