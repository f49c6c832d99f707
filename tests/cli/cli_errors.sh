#!/usr/bin/env bash
# Bad input gets one clear error line on stderr and exit status 2, never a
# crash or an uncaught exception; --help works for the program and each
# sub-command; the same command twice gives byte-identical JSON.
set -u
bin="$1"
. "$(dirname "$0")/../support/harness.sh"

expect_error "unknown parameter" "unknown parameter 'mu'" derive --order 2 --at mu=1
expect_error "alpha >= pi/2" "alpha must lie in (0, pi/2)" derive --order 2 --at alpha=1.6
expect_error "alpha <= 0" "alpha must lie in (0, pi/2)" derive --order 2 --at alpha=0
expect_error "lambda <= 0" "lambda must be > 0" derive --order 2 --at lambda=-1
expect_error "xi <= 0" "xi must be > 0" derive --order 2 --at xi=0
expect_error "omega <= 0" "omega must be > 0" derive --order 2 --at omega=-1/2
expect_error "negative order" "--order must be a non-negative integer" derive --order -1
expect_error "huge order" "--order 100000 is too large" derive --order 100000
expect_error "non-integer order" "--order must be a non-negative integer" derive --order 2.5
expect_error "malformed number" "malformed number for xi" derive --order 2 --at xi=2..5
expect_error "zero denominator" "zero denominator" derive --order 2 --at xi=1/0
expect_error "malformed --at" "expected NAME=VALUE" derive --order 2 --at xi
expect_error "unknown option" "error" derive --order 2 --frobnicate
expect_error "unknown sub-command" "error" frobnicate
expect_error "output is a directory" "is a directory" derive --order 1 --json "$work"
expect_error "unknown route" "route" derive --order 2 --route sideways
expect_error "route and model" "either --route or --model" derive --order 2 --route forced --model bristlebot
expect_error "unwritable output" "cannot write" derive --order 1 --json /nonexistent-dir/x.json

# A long path gives up its middle, not the message: with a model 105 bytes
# deep, the unknown-statement message (about 200 bytes after the path) keeps
# its end, and the whole line stays within the 280 bytes of message_line.
deep="$work/$(printf 'deep_directory_%02d/' 1 2 3 4 5)"
mkdir -p "$deep" && printf 'model m\nfrobnicate the widget\n' >"$deep/m.model"
expect_error "long path: the message's end survives" "unknown statement 'frobnicate' (statements: model, .*, reversal, errata, example)\$" derive --model "$deep/m.model" --order 2
if [ "$(head -1 "$work/err" | wc -c)" -le 300 ] && grep -q '\.\.\.' "$work/err"; then pass "long path: the line is shortened in the path"; else fail "long path: $(wc -c <"$work/err") bytes: $(cat "$work/err")"; fi
rm -rf "$work/deep_directory_01"

expect_error "export without a format" "needs --latex FILE or --cpp DIR" export --order 2
expect_error "export to a missing directory" "cannot write" export --order 2 --latex /nonexistent-dir/x.tex
touch "$work/exists.tex"
expect_error "export over an existing file" "exists" export --order 2 --latex "$work/exists.tex"
if [ ! -s "$work/exists.tex" ] && [ -z "$(ls "$work" | grep -v -e '^exists.tex$' -e '^out$' -e '^err$')" ]; then
  pass "refused export leaves the existing file untouched and no temporary file behind"
else
  fail "refused export changed files: $(ls "$work")"
fi
expect_error "export unknown option" "error" export --order 2 --pdf x.pdf

for cmd in "" derive export verify sweep; do
  if "$bin" $cmd --help >"$work/help" 2>&1 && grep -q -- "--help" "$work/help"; then pass "bristlebot $cmd --help"; else fail "bristlebot $cmd --help"; fi
done

"$bin" derive --order 4 --at xi=2,lambda=1/2,tan_alpha=3/4,c=1/3 --json "$work/a.json" 2>/dev/null
"$bin" derive --order 4 --at xi=2,lambda=1/2,tan_alpha=3/4,c=1/3 --json "$work/b.json" 2>/dev/null
if [ -s "$work/a.json" ] && cmp -s "$work/a.json" "$work/b.json"; then pass "same command twice gives byte-identical JSON (point)"; else fail "JSON differs between runs (point)"; fi
"$bin" derive --order 3 --json "$work/c.json" 2>/dev/null
"$bin" derive --order 3 --json "$work/d.json" 2>/dev/null
if [ -s "$work/c.json" ] && cmp -s "$work/c.json" "$work/d.json"; then pass "same command twice gives byte-identical JSON (symbolic)"; else fail "JSON differs between runs (symbolic)"; fi
# Floating rings: the graph is compiled in canonical operand order, so even
# the rounding is the same on every run (GiNaC's own order follows ASLR).
for run in 1 2 3; do "$bin" derive --order 40 --at xi=2,lambda=1/2,tan_alpha=3/4,c=1/3 --numeric --json "$work/n$run.json" 2>/dev/null; done
if [ -s "$work/n1.json" ] && cmp -s "$work/n1.json" "$work/n2.json" && cmp -s "$work/n1.json" "$work/n3.json"; then pass "--numeric: three runs give byte-identical JSON"; else fail "--numeric JSON differs between runs"; fi
# verify: numbers from exact expressions are rounded from 40 digits, so the
# integration starts from the same doubles and the report is byte-identical.
for run in 1 2 3 4 5; do "$bin" verify --order 2 --json "$work/v$run.json" >/dev/null 2>&1; done
if [ -s "$work/v1.json" ] && cmp -s "$work/v1.json" "$work/v2.json" && cmp -s "$work/v1.json" "$work/v3.json" && cmp -s "$work/v1.json" "$work/v4.json" && cmp -s "$work/v1.json" "$work/v5.json"; then pass "verify --json: five runs give byte-identical reports"; else fail "verify --json differs between runs"; fi
# The JSON carries the documented keys and omega = 2 derived from xi/lambda.
if python3 - "$work/a.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
keys = ["order", "parameters", "series", "mean_velocity", "omega_inv", "forcing_amplitude", "eta_of_r0"]
assert all(k in d for k in keys), keys
assert d["order"] == 4 and d["parameters"]["omega"]["exact"] == "2"
assert set(d["series"]) >= {"theta", "w", "n", "f"} and len(d["series"]["theta"]) == 5
assert d["mean_velocity"][2]["exact"] == "-3/13" and abs(d["mean_velocity"][2]["value"] + 3/13) < 1e-16
assert d["omega_inv"][0]["exact"] == "1"
PY
then pass "JSON layout: documented keys, omega = sqrt(xi/lambda) = 2, mean_velocity[2] = -3/13"; else fail "JSON layout"; fi
# The forced route: same layout, series in r0. Its mean(w_2) is the tuned
# w* = -3/13 divided by rho_omega^2 = r_1^2 = 541/3328: -768/541.
"$bin" derive --route forced --order 4 --at xi=2,lambda=1/2,tan_alpha=3/4,c=1/3 --json "$work/f.json" 2>/dev/null
if python3 - "$work/a.json" "$work/f.json" <<'PY'
import json, sys
from fractions import Fraction
t, f = (json.load(open(p)) for p in sys.argv[1:3])
assert t["small_parameter"] == "eta" and f["small_parameter"] == "r0"
assert "eta_of_r0" not in f and "forcing_amplitude" not in f
assert set(f["series"]) == {"theta", "w", "n"} and len(f["series"]["n"]) == 5
rho2 = Fraction(541, 3328)
assert abs(t["forcing_amplitude"][1]["value"] ** 2 - float(rho2)) < 1e-15
assert Fraction(f["mean_velocity"][2]["exact"]) == Fraction(t["mean_velocity"][2]["exact"]) / rho2
assert f["omega_inv"][2]["exact"] == t["omega_inv"][2]["exact"]
PY
then pass "--route forced: JSON in r0, mean(w_2) = w*/rho_omega^2 = -768/541, same delta_2"; else fail "--route forced JSON"; fi

finish
