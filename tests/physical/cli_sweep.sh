#!/usr/bin/env bash
# bristlebot sweep: CSV and plot files are produced, non-empty, the CSV parses
# with the stated columns and is byte-identical across runs; bad input gives
# one error line naming the quantity and exit status 2.
set -u
bin="$1"; robots="$2"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fails=0
pass() { echo "PASS: $1"; }
fail() { echo "FAIL: $1"; fails=$((fails + 1)); }

expect_error() {  # description, expected stderr fragment, args...
  local what="$1" fragment="$2"; shift 2
  "$bin" "$@" >"$work/out" 2>"$work/err"
  local rc=$? lines; lines=$(wc -l <"$work/err")
  if [ "$rc" -eq 2 ] && [ "$lines" -eq 1 ] && grep -q -- "$fragment" "$work/err"; then
    pass "$what: exit 2, one line: $(cat "$work/err")"
  else
    fail "$what: rc=$rc, $lines stderr lines: $(head -3 "$work/err")"
  fi
}

tb="$robots/toothbrush.json"
"$bin" sweep --robot "$tb" --from 30 --to 110 --points 9 --order 4 --simulate --csv "$work/a.csv" --plot "$work/a.svg" >"$work/sum" 2>&1 \
  || fail "sweep run: $(cat "$work/sum")"
"$bin" sweep --robot "$tb" --from 30 --to 110 --points 9 --order 4 --simulate --csv "$work/b.csv" --plot "$work/b.png" --threads 1 >/dev/null 2>&1
for f in a.csv a.svg b.png; do
  if [ -s "$work/$f" ]; then pass "$f produced, $(wc -c <"$work/$f") bytes"; else fail "$f missing or empty"; fi
done
grep -q "<svg" "$work/a.svg" && pass "a.svg is SVG" || fail "a.svg is not SVG"
[ "$(head -c 4 "$work/b.png" | tail -c 3)" = "PNG" ] && pass "b.png is PNG" || fail "b.png is not PNG"
cmp -s "$work/a.csv" "$work/b.csv" && pass "CSV byte-identical (all cores vs --threads 1)" || fail "CSV differs between runs"
grep -q "simulated .* Hz" "$work/sum" && pass "summary reports the simulated sign change" || fail "no simulated reversal in summary"
if python3 - "$work/a.csv" <<'PY'
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
cols = ["f_Hz", "Omega_rad_per_s", "omega", "xi", "lambda", "eta_leading", "min_n_series", "vbar_order2_m_per_s",
        "vbar_order4_m_per_s", "vbar_order4_body_lengths_per_s", "vbar_sim_m_per_s", "vbar_sim_body_lengths_per_s",
        "sim_max_floquet", "sim_min_n", "status", "sim_status"]
assert list(rows[0].keys()) == cols, list(rows[0].keys())
assert len(rows) == 9
for r in rows:
    assert r.pop("status") == "ok" and r.pop("sim_status") == "ok"
    v = {k: float(x) for k, x in r.items()}
    assert all(math.isfinite(x) for x in v.values())
    assert abs(v["Omega_rad_per_s"] - 2 * math.pi * v["f_Hz"]) < 1e-9 * v["Omega_rad_per_s"]
    assert abs(v["xi"] - v["lambda"] * v["omega"] ** 2) < 1e-9 * v["xi"]
    assert abs(v["vbar_order4_body_lengths_per_s"] - v["vbar_order4_m_per_s"] / 0.025) < 1e-9 * abs(v["vbar_order4_m_per_s"]) + 1e-300
    assert v["sim_max_floquet"] < 1 and v["sim_min_n"] > 0 and v["min_n_series"] > 0
    assert abs(v["vbar_sim_m_per_s"] - v["vbar_order4_m_per_s"]) < 0.05 * abs(v["vbar_sim_m_per_s"]) + 1e-8
assert float(rows[0]["f_Hz"]) == 30 and float(rows[-1]["f_Hz"]) == 110
assert float(rows[0]["vbar_sim_m_per_s"]) > 0 > float(rows[-1]["vbar_sim_m_per_s"])
PY
then pass "CSV parses with the stated columns; values consistent; sign change between 30 and 110 Hz"; else fail "CSV content"; fi

# The committed sweep of docs/figures (made before the status columns existed, then given
# ",status,sim_status" / ",ok,ok" by sed): a sweep inside the model's regime keeps its CSV byte for
# byte, plus the status columns, and its gnuplot script unchanged.
root=$(dirname "$robots")/..
"$bin" sweep --robot "$tb" --from 20 --to 120 --points 51 --order 6 --simulate --csv "$work/doc.csv" --plot-script "$work/doc.gp" \
  >/dev/null 2>&1 || fail "docs sweep run"
cmp -s "$work/doc.csv" "$root/docs/figures/sweep_toothbrush.csv" && pass "docs/figures/sweep_toothbrush.csv reproduced byte for byte (with status columns)" \
  || fail "docs CSV differs: $(diff "$work/doc.csv" "$root/docs/figures/sweep_toothbrush.csv" | head -3 | cut -c1-200)"
cmp -s "$work/doc.gp" "$root/docs/figures/sweep_toothbrush.gp" && pass "docs/figures/sweep_toothbrush.gp reproduced byte for byte" \
  || fail "docs gnuplot script differs"

# The edge of the model: the lab robot from 1 to 2000 Hz leaves the ground above ~50 Hz. The table
# keeps every point: status column, empty speeds outside the regime, counts in the summary.
"$bin" sweep --robot "$robots/lab_robot.json" --from 1 --to 2000 --points 40 --csv "$work/edge.csv" --plot-script "$work/edge.gp" \
  >"$work/edge_sum" 2>"$work/edge_err"; rc=$?
[ "$rc" -eq 0 ] && pass "lab robot 1..2000 Hz: exit 0" || fail "lab robot 1..2000 Hz: rc=$rc $(cat "$work/edge_err")"
if python3 - "$work/edge.csv" "$work/edge_sum" "$work/edge.gp" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
summary = open(sys.argv[2]).read()
script = open(sys.argv[3]).read()
assert len(rows) == 40
assert list(rows[0].keys())[-1] == "status"
ok = [r for r in rows if r["status"] == "ok"]
bad = [r for r in rows if r["status"] != "ok"]
assert ok and bad, (len(ok), len(bad))
assert {r["status"] for r in bad} <= {"n_not_positive", "series_diverging"}
for r in ok:
    assert float(r["min_n_series"]) > 0 and r["vbar_order4_m_per_s"] != ""
for r in bad:
    # the reason is in the row: n <= 0 on the orbit, or a diverging series
    assert r["vbar_order2_m_per_s"] == r["vbar_order4_m_per_s"] == r["vbar_order4_body_lengths_per_s"] == ""
    assert r["f_Hz"] != "" and r["min_n_series"] != ""
    if r["status"] == "n_not_positive":
        assert float(r["min_n_series"]) <= 0
# the first point (1 Hz) is inside the regime, the last (2000 Hz) is not
assert rows[0]["status"] == "ok" and rows[-1]["status"] != "ok"
assert "%d of them outside the model's regime" % len(bad) in summary, summary
assert "series outside the model" in script
PY
then pass "lab robot 1..2000 Hz: valid and invalid rows kept, status column, empty values, counted in the summary, marked in the plot"
else fail "lab robot edge sweep content"; fi

# Bad input.
sed 's/"k": {[^}]*},//' "$tb" >"$work/nok.json"
expect_error "missing k" "quantity k " sweep --robot "$work/nok.json" --from 10 --to 20
expect_error "negative mass" "quantity M " sweep --robot "$tb" --set M=-0.01 --from 10 --to 20
expect_error "negative friction" "quantity mu " sweep --robot "$tb" --set mu=-4 --from 10 --to 20
expect_error "alpha = 95 deg" "alpha" sweep --robot "$tb" --set alpha_deg=95 --from 10 --to 20
expect_error "alpha = 0" "alpha" sweep --robot "$tb" --set alpha_deg=0 --from 10 --to 20
expect_error "alpha without unit" "alpha_deg" sweep --robot "$tb" --set alpha=0.3 --from 10 --to 20
expect_error "empty range" "empty or reversed" sweep --robot "$tb" --from 20 --to 20
expect_error "reversed range" "empty or reversed" sweep --robot "$tb" --from 40 --to 20
expect_error "negative frequency" "--from" sweep --robot "$tb" --from -5 --to 20
expect_error "feet leave the ground at every point" "no point of the sweep lies inside the model's regime: the normal force n" \
  sweep --robot "$tb" --from 200 --to 300 --points 5
expect_error "tuned-route model" "cannot be used by sweep" sweep --robot "$tb" --model bristlebot --from 10 --to 20
expect_error "unknown quantity" "unknown robot quantity 'mass'" sweep --robot "$tb" --set mass=1 --from 10 --to 20
expect_error "no robot" "quantity" sweep --from 10 --to 20
expect_error "bad plot extension" ".svg or .png" sweep --robot "$tb" --from 10 --to 20 --plot "$work/x.pdf"
expect_error "missing robot file" "cannot read robot file" sweep --robot "$work/none.json" --from 10 --to 20
echo '{"quantities": 3' >"$work/bad.json"
expect_error "malformed JSON" "not valid JSON" sweep --robot "$work/bad.json" --from 10 --to 20
expect_error "wrong unit" "unit must be kg" sweep --robot <(sed 's/"unit": "kg", "source": "3.0/"unit": "g", "source": "3.0/' "$tb") --from 10 --to 20

[ "$fails" -eq 0 ] && echo "all passed" || echo "$fails failed"
exit $((fails > 0))
