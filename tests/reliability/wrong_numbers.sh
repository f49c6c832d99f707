#!/usr/bin/env bash
# Issue 26 "wrong numbers with exit 0" and issue 23 "precision and rings",
# one group per class. Every refusal: exit status 2, exactly one line on
# stderr; every valid input: the right numbers against a closed form; the
# nondeterminism class: byte-identical output over repeated runs.
set -u
bin="$1"
. "$(dirname "$0")/../support/harness.sh"
runs="${2:-5}"

# Every run of the same command gives the same stdout, stderr and status.
same_every_run() {  # description, args...
  local what="$1"; shift
  "$bin" "$@" >"$work/first.out" 2>"$work/first.err"; local rc0=$? rc i
  for i in $(seq 2 "$runs"); do
    "$bin" "$@" >"$work/again.out" 2>"$work/again.err"; rc=$?
    if [ "$rc" -ne "$rc0" ] || ! cmp -s "$work/first.out" "$work/again.out" || ! cmp -s "$work/first.err" "$work/again.err"; then
      fail "$what: run $i differs from run 1 (status $rc0 / $rc): $(head -c 200 "$work/again.err")"; return
    fi
  done
  pass "$what: $runs runs byte-identical (status $rc0)"
}

# --- 1. The zero test as a proof: L(0) = sin(a)^2 + cos(a)^2 - 1 = 0 exactly.
cat >"$work/degenerate.model" <<'M'
model degenerate "operator with L(0) = sin(a)^2 + cos(a)^2 - 1"
small eta
parameter a > 0
unknown x = 0
equation (sin(a)^2 + cos(a)^2 - 1)*x + x' + x^2 - eta*cos(tau)
velocity x
M
expect_error "degenerate L(0) at a=1, exact" "det L(0)" derive --model "$work/degenerate.model" --order 3 --at a=1
grep -q "undetermined\|harmonic 0" "$work/err" || fail "degenerate L(0): the message names harmonic 0: $(cat "$work/err")"
expect_error "degenerate L(0), symbolic" "for every parameter value" derive --model "$work/degenerate.model" --order 3
expect_error "degenerate L(0) at a=1, --numeric" "det L(0)" derive --model "$work/degenerate.model" --order 3 --at a=1 --numeric
expect_error "degenerate L(0) at a=1, --digits 30" "det L(0)" derive --model "$work/degenerate.model" --order 3 --at a=1 --numeric --digits 30
expect_error "degenerate L(0) at a=1, --check" "det L(0)" derive --model "$work/degenerate.model" --order 3 --at a=1 --check
same_every_run "degenerate L(0) at a=1" derive --model "$work/degenerate.model" --order 3 --at a=1
same_every_run "degenerate L(0) at a=1 --numeric" derive --model "$work/degenerate.model" --order 3 --at a=1 --numeric

# The same operator plus x: L(0) = sin(a)^2 + cos(a)^2 = 1, so the model is
# x' + x + x^2 = eta cos(tau): x_1 = (cos + sin)/2, mean(x_2) = -1/(2 D (D^2 + 1)) = -1/4.
sed 's/cos(a)^2 - 1)\*x/cos(a)^2)*x/' "$work/degenerate.model" >"$work/pythagoras.model"
for ring in "" "--numeric" "--numeric --digits 30"; do
  # shellcheck disable=SC2086
  if "$bin" derive --model "$work/pythagoras.model" --order 3 --at a=1 $ring --check --json "$work/p.json" --force 2>"$work/err" &&
     python3 - "$work/p.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
m2 = d["mean_velocity"][2]["value"]
assert abs(m2 + 0.25) <= 1e-15, m2
h = {e["k"]: e for e in d["series"]["x"][1]}
assert abs(h[1]["cos_value"] - 0.5) <= 1e-15 and abs(h[1]["sin_value"] - 0.5) <= 1e-15, h
PY
  then pass "sin(1)^2 + cos(1)^2 = 1 ${ring:-exact}: mean(x_2) = -1/4, x_1 = (cos + sin)/2"
  else fail "sin(1)^2 + cos(1)^2 = 1 ${ring:-exact}: $(head -2 "$work/err")"; fi
done
same_every_run "sin(1)^2 + cos(1)^2 = 1, JSON" derive --model "$work/pythagoras.model" --order 4 --at a=1 --json -
same_every_run "sin(1)^2 + cos(1)^2 = 1, --numeric JSON" derive --model "$work/pythagoras.model" --order 4 --at a=1 --numeric --json -

# --- 2. --numeric and a wrong zero-order value under cancellation: the
# 10^20 terms vanish identically, so the zero-order root is 1001/1000, not 1.
cat >"$work/cancel.model" <<'M'
model cancel "large cancelling terms"
small eta
unknown x = 1
equation x' + x - 1001/1000 + 10^20*(x + 1)^2 - 10^20*(x^2 + 2*x + 1) - eta*cos(tau)
velocity x
M
expect_error "x0 = 1 with cancelling 10^20 terms, --numeric" "zero-order values do not solve" derive --model "$work/cancel.model" --order 2 --numeric
expect_error "x0 = 1 with cancelling 10^20 terms, --digits 20" "zero-order values do not solve" derive --model "$work/cancel.model" --order 2 --numeric --digits 20
expect_error "x0 = 1 with cancelling 10^20 terms, exact" "zero-order values do not solve" derive --model "$work/cancel.model" --order 2
sed 's/unknown x = 1$/unknown x = 1001\/1000/' "$work/cancel.model" >"$work/cancel_right.model"
if "$bin" derive --model "$work/cancel_right.model" --order 1 --json "$work/c.json" 2>"$work/err" &&
   python3 - "$work/c.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
h = {e["k"]: e for e in d["series"]["x"][1]}
assert h[1]["cos"] == "1/2" and h[1]["sin"] == "1/2", h  # x_1 = (cos + sin)/2 of x' + x = cos(tau)
PY
then pass "x0 = 1001/1000: exact x_1 = (cos + sin)/2"; else fail "x0 = 1001/1000: $(head -2 "$work/err")"; fi

# --- 3. A parameter derived by the reversal elimination is checked against its range.
cat >"$work/rev.model" <<'M'
model rev "reversal whose derived parameter leaves its range"
small eta
parameter mu > 0
parameter nu real
unknown x = 0
equation x'' + x' + nu*x + x^2 - eta*cos(tau)
velocity x
reversal mu at 1 with nu = -mu^2
M
expect_error "mu derived as sqrt(-2) from nu = -mu^2" "mu = " derive --model "$work/rev.model" --order 2 --at nu=2
grep -q "must be > 0\|not real" "$work/err" || fail "derived mu: the message names the range: $(cat "$work/err")"
sed 's/^parameter nu real/parameter nu > 0/; s/^reversal .*/reversal mu at 3 with nu = mu - 2/' "$work/rev.model" >"$work/rev2.model"
expect_error "nu derived as -1 from nu = mu - 2" "nu = -1" derive --model "$work/rev2.model" --order 2 --at mu=1
grep -q "must be > 0" "$work/err" || fail "derived nu: the message names the range: $(cat "$work/err")"
# The reversal's own leading point is checked when the model is read: at mu = 1, nu = -mu^2 = -1 < 0.
sed 's/^parameter nu real/parameter nu > 0/' "$work/rev.model" >"$work/rev3.model"
expect_error "reversal point outside the range" "outside its declared range nu > 0" derive --model "$work/rev3.model" --order 2

# A forcing whose function has no first harmonic: no amplitude series, said so.
cat >"$work/noforce.model" <<'M'
model noforce "forcing with no first harmonic"
small eta
parameter k > 0
unknown x = 0
equation x' + k*x - eta*cos(2*tau)
forcing x scale 1
M
expect_error "forcing without a first harmonic" "no first harmonic" derive --model "$work/noforce.model" --order 2 --at k=1

# A model without parameters: numeric as it stands (values in the JSON, --numeric, radius).
cat >"$work/noparam.model" <<'M'
model noparam "x' + x + x^2 = eta cos(tau)"
small eta
unknown x = 0
equation x' + x + x^2 - eta*cos(tau)
velocity x
M
if "$bin" derive --model "$work/noparam.model" --order 2 --json "$work/np.json" 2>"$work/err" &&
   "$bin" derive --model "$work/noparam.model" --order 2 --numeric --json "$work/npn.json" 2>>"$work/err" &&
   python3 - "$work/np.json" "$work/npn.json" <<'PY'
import json, sys
for f in sys.argv[1:]:
    d = json.load(open(f))
    assert abs(d["mean_velocity"][2]["value"] + 0.25) <= 1e-15, d["mean_velocity"]  # -1/(2 D (D^2+1)), D = 1
PY
then pass "model without parameters: mean(x_2) = -1/4 in the JSON, exact and --numeric"
else fail "model without parameters: $(head -2 "$work/err")"; fi
if "$bin" radius --model "$work/noparam.model" --order 30 >"$work/out" 2>"$work/err"; then
  pass "radius of a model without parameters runs"
else fail "radius of a model without parameters: $(head -2 "$work/err")"; fi

# --- 4. Precision and rings.
# Too few digits to resolve det L(k): a precision message, not a resonance.
"$bin" derive --order 30 --numeric --digits 5 --at xi=2,lambda=1/2,tan_alpha=3/4,c=1/3 >"$work/out" 2>"$work/err"
check_error "--digits 5 at order 30" "too short" $?
grep -q "resonance\|undetermined" "$work/err" && fail "--digits 5: blames the model: $(cat "$work/err")"
for dg in 1 3; do
  "$bin" derive --order 30 --numeric --digits "$dg" --at xi=2,lambda=1/2,tan_alpha=3/4,c=1/3 >"$work/out" 2>"$work/err"
  rc=$?
  if [ "$rc" -eq 2 ] && [ "$(wc -l <"$work/err")" -eq 1 ] && ! grep -q "resonance\|undetermined" "$work/err" && grep -q "digits" "$work/err"; then
    pass "--digits $dg: a precision message: $(cat "$work/err")"
  else fail "--digits $dg: rc=$rc $(head -2 "$work/err")"; fi
done
# A missing parameter is named.
cat >"$work/helmholtz.model" <<'M'
model helmholtz "x'' + mu x' + x + gamma x^2 = eta cos(tau)"
small eta
parameter mu > 0
parameter gamma real
unknown x = 0
equation x'' + mu*x' + x + gamma*x^2 - eta*cos(tau)
velocity x
M
expect_error "verify with gamma missing" "none for gamma" verify --model "$work/helmholtz.model" --order 2 --at mu=1/2
expect_error "--numeric with gamma missing" "none for gamma" derive --model "$work/helmholtz.model" --order 2 --at mu=1/2 --numeric
# --numeric: no imaginary noise on real quantities, no round-off digits.
"$bin" derive --order 4 --numeric --at xi=2,lambda=1/2,tan_alpha=3/4,c=1/3 >"$work/out" 2>"$work/err"
if [ $? -eq 0 ] && ! grep -q '\*I' "$work/out" && ! grep -qE '[0-9]{17}' "$work/out" && grep -q "mean(w_2) *-0.230769230769" "$work/out"; then
  pass "--numeric summary: mean(w_2) = -3/13 to 12 digits, no imaginary parts, no round-off digits"
else fail "--numeric summary: $(cat "$work/out" "$work/err" | head -20)"; fi
"$bin" derive --order 200 --numeric --at xi=2,lambda=1/2,tan_alpha=3/4,c=1/3 --json "$work/n200.json" >"$work/out" 2>"$work/err"
if [ $? -eq 0 ] && ! grep -q '\*I' "$work/out" && python3 - "$work/n200.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
assert all("I" not in r["exact"] for r in d["forcing_amplitude"]), "imaginary noise in r_j"
PY
then pass "--numeric order 200: the amplitudes r_j are real"; else fail "--numeric order 200: $(grep -m2 'I' "$work/out")"; fi
# The reversal series under --numeric: said, not silently dropped.
if grep -q "reversal   not computed" "$work/err" && python3 - "$work/n200.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
assert d["omega_inv"] or d.get("omega_inv_note"), "omega_inv dropped without a note"
PY
then pass "--numeric: the reversal series is computed or its absence is said"; else fail "--numeric drops the reversal silently"; fi

# --- 5. The summary. A model without velocity (the Duffing gallery model at
# its example point mu = 1/2, kappa = 2, nu = 1): its harmonics per order;
# x_1 = Re(a e^{i tau}), a = 1/(kappa - 1 + i mu) = 4/5 - 2i/5, so cos_1 = 4/5, sin_1 = 2/5.
"$bin" derive --model duffing --order 4 >"$work/out" 2>"$work/err"
if [ $? -eq 0 ] && grep -qE '^  x_1 +k=1: 4/5, 2/5$' "$work/out" && grep -qE '^  x_3 +k=1: ' "$work/out"; then
  pass "summary without velocity at a point: x_1 k=1: 4/5, 2/5"
else fail "summary without velocity at a point: $(cat "$work/out" "$work/err" | head -12)"; fi
# Symbolically: sizes for long coefficients, never an empty section.
sed '/^example/d' "$(dirname "$0")/../../derivations/duffing.model" >"$work/duffing_symbolic.model"
"$bin" derive --model "$work/duffing_symbolic.model" --order 3 >"$work/out" 2>"$work/err"
if [ $? -eq 0 ] && grep -qE '^  x_1 +k=1: ' "$work/out" && grep -qE '^  x_3 +k=1: .*terms>' "$work/out"; then
  pass "summary without velocity, symbolic: term counts"
else fail "summary without velocity, symbolic: $(cat "$work/out" "$work/err" | head -12)"; fi
# A velocity whose means all vanish (order 1): one line that says so, not an empty header.
"$bin" derive --model "$work/noparam.model" --order 1 >"$work/out" 2>"$work/err"
if [ $? -eq 0 ] && grep -A1 '^mean velocity' "$work/out" | grep -q "all 0 through order 1"; then
  pass "all-zero means: said in one line"
else fail "all-zero means: $(cat "$work/out" "$work/err" | head -8)"; fi
# A long exact value says where it is whole; a rational says it is one.
"$bin" derive --order 40 --at xi=2,lambda=1/2,tan_alpha=3/4,c=1/3 --no-reversal >"$work/out" 2>"$work/err"
if [ $? -eq 0 ] && grep -q "a rational of .* digits; whole in --json" "$work/out" && ! grep -q "1-term numerator" "$work/out"; then
  pass "long rationals: described as rationals, with where they are whole"
else fail "long rationals: $(grep -m3 'mean(w_40)\|error' "$work/out" "$work/err")"; fi
# The transverse model's headline mean(w_2) (164 characters) is printed whole.
"$bin" derive --model bristlebot_transverse --order 2 --at lambda=1/2,tan_alpha=3/4,c=1/3 >"$work/out" 2>"$work/err"
if [ $? -eq 0 ] && grep -E '^  mean\(w_2\)' "$work/out" | grep -qv "characters"; then
  pass "transverse mean(w_2) printed whole"
else fail "transverse mean(w_2): $(grep -m2 'mean(w_2)\|error' "$work/out" "$work/err")"; fi

finish
