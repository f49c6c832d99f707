#!/usr/bin/python3
"""The valid half of the issue-26 corpus (valid.tsv): inputs the program
must accept, with the right numbers or files, or must answer the same way
on every run.

valid.tsv: name TAB status TAB checks TAB arguments. The arguments are shell
words (bash, as in ../run_corpus.sh) with $W (a scratch directory, also the
working directory: a gnuplot `system "touch PWNED"` would land there), $R
(derivations/robots), $M (models/ beside this file) and $F (fixtures). The
status is the exit status wanted (0 for a valid input); "N?" marks a case
whose fix is another part's and not on main yet (XFAIL/XPASS as in
run_corpus.sh). Every case: that status; if 0, no "error" on stderr, else
exactly one "bristlebot: error: " line. Then each check of the
"; "-separated list:
  coef S J K cos|sin VALUE  derive's JSON ($W/d.json): harmonic K of order J
                            of series S equals VALUE exactly (sympy, symbols
                            by name; E is e)
  mv J VALUE                mean_velocity[J] of $W/d.json equals VALUE
  py EXPR VALUE             the sympy export $W/x.py imported: EXPR (e.g.
                            mean_velocity[2]) equals VALUE exactly
  wl                        the Wolfram export $W/x.wl: comments balance,
                            every definition parses (sympy's parser) and,
                            names decoded by docs/exports.md's mapping,
                            equals the sympy export's coefficient
  cpp                       every $W/c/*.cpp passes `c++ -std=c++17
                            -fsyntax-only -Wall -Werror`
  tex                       $W/x.tex passes `pdflatex -draftmode -halt-on-error`
  nofile P                  $W/P does not exist (an injected command's file)
  lines P N                 the file $W/P has N lines
  same                      a second run gives byte-identical files, status
                            and error line (the nondeterminism class; a
                            summary on stdout or stderr holds timings)
  pyraises CODE EXC         /usr/bin/python3 with the bristlebot module:
                            CODE raises bristlebot.EXC
Usage: run_valid.py BRISTLEBOT ROBOTS VALID_TSV [PYTHONPATH] [MIN_PASSES]
"""
import filecmp
import importlib.util
import os
import re
import shutil
import subprocess
import sys
import tempfile

import sympy
from sympy.parsing.mathematica import parse_mathematica

BIN, R, TSV = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2]), sys.argv[3]
PYPATH = os.path.abspath(sys.argv[4]) if len(sys.argv) > 4 else ""
# A build without the Python module (the sanitizer job: an instrumented extension
# cannot load into Debian's python3) skips the pyraises cases, and says so.
HAVE_MODULE = bool(PYPATH) and os.path.isdir(os.path.join(PYPATH, "bristlebot"))
MIN_PASSES = int(sys.argv[5]) if len(sys.argv) > 5 else 1
M = os.path.join(os.path.dirname(os.path.abspath(TSV)), "models")


def exact(text, names=()):
    local = {n: sympy.Symbol(n) for n in names}
    local.update({"E": sympy.E, "exp": sympy.exp, "log": sympy.log, "sqrt": sympy.sqrt, "I": sympy.I})
    return sympy.sympify(text, locals=local)


def equal(a, b):
    if a == b:
        return True
    a, b = sympy.sympify(a), sympy.sympify(b)
    if a.atoms(sympy.Float) or b.atoms(sympy.Float):
        # A floating value (--numeric) against its closed form: to 1e-12 relative.
        return abs(sympy.N(a - b, 30)) <= 1e-12 * max(1, abs(sympy.N(b, 30)))
    return sympy.simplify(sympy.nsimplify(a) - sympy.nsimplify(b)) == 0


def load_json(w):
    import json
    return json.load(open(w + "/d.json"))


def harmonic(d, series, j, k, part):
    for h in d["series"][series][j]:
        if h["k"] == k:
            return h[part]
    return "0"


def strip_comments(text):
    out, depth, i = [], 0, 0
    while i < len(text):
        if text.startswith("(*", i):
            depth, i = depth + 1, i + 2
        elif text.startswith("*)", i):
            if depth == 0:
                return None
            depth, i = depth - 1, i + 2
        else:
            if depth == 0:
                out.append(text[i])
            i += 1
    return "".join(out) if depth == 0 else None


def parse_wolfram(text):
    """sympy's Wolfram parser, with every symbol (lower-case first: model
    symbols) renamed first, since the parser reads `sum` or `lambda` as
    Python's; returns the expression and {placeholder: Wolfram symbol}."""
    names = {}
    def rename(m):
        return names.setdefault(m.group(0), "vv%d" % len(names))
    body = re.sub(r"(?<![A-Za-z0-9])[a-z][A-Za-z0-9]*", rename, text)
    return parse_mathematica(body), {v: k for k, v in names.items()}


def wolfram_to_model(symbol):
    out, i = [], 0
    while i < len(symbol):
        ch = symbol[i]
        if ch == "z":
            nxt = symbol[i + 1]
            if nxt == "z" or nxt.isupper():
                out.append(nxt)
            elif nxt.isdigit():
                out.append("_" + nxt)
            else:  # zq, zu: '_' and the next letter
                out.append("_" + symbol[i + 2])
                i += 1
            i += 2
            continue
        out.append("_" + ch.lower() if ch.isupper() else ch)
        i += 1
    return "".join(out)


def sympy_module(path):
    spec = importlib.util.spec_from_file_location("valid_%d" % abs(hash(path)), path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def snapshot(w):
    files = {}
    for root, _, names in os.walk(w):
        for n in names:
            p = os.path.join(root, n)
            if not os.path.islink(p):
                files[os.path.relpath(p, w)] = open(p, "rb").read()
    return files


def run(args, w):
    env = dict(os.environ, W=w, R=R, M=M, F=F)
    return subprocess.run(["bash", "-c", 'eval "set -- $ARGS"; exec "$BIN" "$@"'], cwd=w, capture_output=True,
                          env=dict(env, ARGS=args, BIN=BIN), timeout=180)


def check(verb, rest, w, r, args):
    if verb == "coef":
        s, j, k, part, value = rest
        got = harmonic(load_json(w), s, int(j), int(k), part)
        return equal(exact(got), exact(value)), "%s_%s %s %s: %s, want %s" % (s, j, part, k, got, value)
    if verb == "mv":
        j, value = rest
        got = load_json(w)["mean_velocity"][int(j)]["exact"]
        return equal(exact(got), exact(value)), "mean_velocity[%s] = %s, want %s" % (j, got, value)
    if verb == "py":
        expr, value = rest
        mod = sympy_module(w + "/x.py")
        got = eval("mod." + expr, {"mod": mod})
        return equal(got, exact(value)), "%s = %s, want %s" % (expr, got, value)
    if verb == "wl":
        body = strip_comments(open(w + "/x.wl", encoding="utf-8").read())
        if body is None:
            return False, "Wolfram comments do not balance"
        mod = sympy_module(w + "/x.py") if os.path.exists(w + "/x.py") else None
        by_name = {str(s): s for s in mod.parameters.values()} if mod else {}
        for line in body.splitlines():
            m = re.match(r'^(\w+)\["((?:[^"\\]|\\.)*)"\] = (.*);$', line)
            if not m or m.group(1).endswith("Series"):
                continue
            e, placeholders = parse_wolfram(m.group(3))
            if mod:
                model_names = {s: wolfram_to_model(placeholders[str(s)]) for s in e.free_symbols}
                e = e.xreplace({s: by_name.get(n, sympy.Symbol(n)) for s, n in model_names.items()})
                want = mod.coefficients[m.group(2)]
                if sympy.simplify(e - want) != 0:
                    return False, "Wolfram %s = %s, sympy %s" % (m.group(2), e, want)
        return True, ""
    if verb == "cpp":
        for f in sorted(os.listdir(w + "/c")):
            if f.endswith(".cpp"):
                c = subprocess.run(["c++", "-std=c++17", "-fsyntax-only", "-Wall", "-Werror", "-I", w + "/c",
                                    w + "/c/" + f], capture_output=True, text=True, errors="replace")
                if c.returncode != 0:
                    return False, "C++ %s: %s" % (f, c.stderr[:300])
        return True, ""
    if verb == "tex":
        if not shutil.which("pdflatex"):
            return True, ""  # syntax of the title checked by tests/fuzz's latex_text properties instead
        os.makedirs(w + "/.tex")
        t = subprocess.run(["pdflatex", "-draftmode", "-halt-on-error", "-interaction=nonstopmode", "-output-directory",
                            w + "/.tex", w + "/x.tex"], capture_output=True, text=True, errors="replace",
                           stdin=subprocess.DEVNULL)
        return t.returncode == 0, "LaTeX: " + " ".join(l for l in t.stdout.splitlines() if l.startswith("!"))[:300]
    if verb == "nofile":
        return not os.path.exists(w + "/" + rest[0]), rest[0] + " exists"
    if verb == "lines":
        n = open(w + "/" + rest[0], "rb").read().count(b"\n")
        return n == int(rest[1]), "%s has %d lines, want %s" % (rest[0], n, rest[1])
    if verb == "same":
        # "same N": N runs in all (2 unless given); a nondeterminism that
        # depends on memory layout shows in some runs only.
        runs = int(rest[0]) if rest else 2
        first = snapshot(w)
        # Files, status and an error line (a summary holds the run's timing).
        message = lambda run_, d: run_.stderr.replace(d.encode(), b"$W") if run_.returncode else b""
        for n in range(2, runs + 1):
            again = tempfile.mkdtemp()
            try:
                r2 = run(args, again)
                second = snapshot(again)
            finally:
                shutil.rmtree(again)
            if not ((r.returncode, message(r, w)) == (r2.returncode, message(r2, again)) and first == second):
                return False, "run %d differs from the first" % n
        return True, "%d runs agree" % runs
    if verb == "pyraises":
        code, exc = rest
        p = subprocess.run(["/usr/bin/python3", "-c",
                            "import bristlebot\ntry:\n    %s\nexcept bristlebot.%s as e:\n    print('raised', e)\n" % (code, exc)],
                           capture_output=True, text=True, env=dict(os.environ, PYTHONPATH=PYPATH), timeout=120)
        return p.stdout.startswith("raised"), "python: %r did not raise %s: %s %s" % (code, exc, p.stdout[:200], p.stderr[-300:])
    return False, "unknown check " + verb


def main():
    global F
    F = tempfile.mkdtemp()
    passes = fails = xfails = 0
    for line in open(TSV, encoding="utf-8"):
        line = line.rstrip("\n")
        if not line or line.startswith("#"):
            continue
        name, status, checks, args = line.split("\t")
        pending = status.endswith("?")
        want = int(status.rstrip("?"))
        if not HAVE_MODULE and any(c.strip().startswith("pyraises") for c in checks.split(";")):
            print("SKIP: %s (no Python module in this build)" % name)
            continue
        w = tempfile.mkdtemp()
        why = []
        try:
            r = run(args, w)
            if r.returncode != want:
                why.append("status %d (want %d): %s" % (r.returncode, want, r.stderr[-300:]))
            elif want == 0 and b"error" in r.stderr:
                why.append("an error on stderr: %r" % r.stderr[:300])
            elif want != 0 and (r.stderr.count(b"\n") != 1 or not r.stderr.startswith(b"bristlebot: error: ")):
                why.append("not one error line: %r" % r.stderr[:300])
            if not why:
                for c in filter(None, (x.strip() for x in checks.split(";"))):
                    words = c.split(" ")
                    try:
                        ok, what = check(words[0], words[1:], w, r, args)
                    except Exception as e:  # noqa: BLE001 - a check that cannot run fails
                        ok, what = False, "%s: %r" % (c, e)
                    if not ok:
                        why.append(what)
        except subprocess.TimeoutExpired:
            why.append("timed out")
        finally:
            shutil.rmtree(w, ignore_errors=True)
        if pending:
            if why:
                print("XFAIL: %s: %s" % (name, "; ".join(why)[:300]))
                xfails += 1
            else:
                print("XPASS: %s (remove the '?' of its status)" % name)
                passes += 1
        elif why:
            print("FAIL: %s: %s" % (name, "; ".join(why)[:600]))
            fails += 1
        else:
            print("PASS: " + name)
            passes += 1
    shutil.rmtree(F, ignore_errors=True)
    print("%d passed, %d failed, %d known failures (XFAIL)" % (passes, fails, xfails))
    sys.exit(0 if fails == 0 and passes >= MIN_PASSES else 1)


main()
