#!/usr/bin/env bash
# A model constant that is irrational at the point (sqrt(a) at a = 2): the
# exact rings refuse it with one line that names the constant and the way
# out; derive --numeric gives the closed-form value; verify, which works in
# doubles anyway, derives the series in 40-digit floats and passes.
#   x'' + x'/2 + s x + x^2 = eta cos(tau), s = sqrt(a):
#   x_1 = Re(e^{i tau}/L(1)), L(1) = s - 1 + i/2, and the order-2 mean
#   s mean(x_2) + <x_1^2> = 0 gives mean(x_2) = -1/(2 s |L(1)|^2).
set -u
bin="$1"
. "$(dirname "$0")/../support/harness.sh"

cat >"$work/sq.model" <<'M'
model sq "oscillator with a sqrt(a) spring"
small eta
parameter a > 0
unknown x = 0
equation x'' + x'/2 + sqrt(a)*x + x^2 - eta*cos(tau)
velocity x
M

expect_refusal() {  # description, constant, args...
  local what="$1" constant="$2"; shift 2
  "$bin" "$@" >"$work/out" 2>"$work/err"
  local rc=$? lines; lines=$(wc -l <"$work/err")
  if [ "$rc" -eq 2 ] && [ "$lines" -eq 1 ] && [ ! -s "$work/out" ] && grep -qF "model 'sq': the constant $constant is not a rational function" "$work/err" &&
     grep -qF -- "--numeric" "$work/err"; then
    pass "$what: exit 2, one line: $(cat "$work/err")"
  else
    fail "$what: rc=$rc, $lines stderr lines: $(head -3 "$work/err")"
  fi
}
expect_refusal "derive (exact ring) at a=2" "sqrt(2)" derive --model "$work/sq.model" --order 2 --at a=2
expect_refusal "derive (symbolic ring)" "sqrt(a)" derive --model "$work/sq.model" --order 2
expect_refusal "export at a=2" "sqrt(2)" export --model "$work/sq.model" --order 2 --at a=2 --latex "$work/sq.tex"
[ -e "$work/sq.tex" ] && fail "export left a file behind"

if "$bin" derive --model "$work/sq.model" --order 4 --at a=2 --numeric --json "$work/n.json" 2>"$work/err" &&
   python3 - "$work/n.json" <<'PY'
import json, math, sys
d = json.load(open(sys.argv[1]))
s = math.sqrt(2)
expected = -1 / (2 * s * ((s - 1) ** 2 + 0.25))
got = d["mean_velocity"][2]["value"]
assert abs(got - expected) < 1e-14 * abs(expected), (got, expected)
assert d["mean_velocity"][1]["value"] == 0
PY
then pass "derive --numeric at a=2: mean(x_2) = -1/(2 sqrt2 ((sqrt2-1)^2 + 1/4))"; else fail "derive --numeric at a=2: $(head -2 "$work/err")"; fi

for run in 1 2; do "$bin" verify --model "$work/sq.model" --order 3 --at a=2 --json "$work/v$run.json" >/dev/null 2>"$work/err"; echo $? >"$work/rc$run"; done
if [ "$(cat "$work/rc1")" -eq 0 ] && python3 - "$work/v1.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
assert d["ok"] and d["predicted_order"] == 4
orders = [o for e in d["errors"] if e["quantity"] == "mean(x)" for o in e["order"] if o is not None]
assert len(orders) == 3 and min(orders) >= 3.7, orders
PY
then pass "verify --model at a=2, K = 3: passed, mean(x) orders >= 3.7"; else fail "verify --model at a=2: rc=$(cat "$work/rc1") $(head -2 "$work/err")"; fi
if cmp -s "$work/v1.json" "$work/v2.json"; then pass "verify at a=2: byte-identical twice"; else fail "verify at a=2 differs between runs"; fi

finish
