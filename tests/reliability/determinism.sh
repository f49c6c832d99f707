#!/usr/bin/env bash
# derive --order 6 (all parameters symbolic, with the reversal series) N
# times: every JSON byte-identical to the first. GiNaC orders terms by hash
# values that follow address-space layout, so a form that is not canonical
# (issue 14: omega_inv[4] printed as (...)^(-1)*tan_alpha^(-2) in one run and
# (...*tan_alpha)^(-1)*tan_alpha^(-1) in another) shows up as a difference.
set -u
bin="$1"; runs="${2:-10}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for i in $(seq 1 "$runs"); do
  if ! "$bin" derive --order 6 --json "$work/run$i.json" 2>"$work/err$i"; then
    echo "FAIL: run $i: $(cat "$work/err$i")"; exit 1
  fi
  if ! cmp -s "$work/run1.json" "$work/run$i.json"; then
    echo "FAIL: run $i differs from run 1:"
    diff <(tr ',' '\n' <"$work/run1.json") <(tr ',' '\n' <"$work/run$i.json") | head -5 | cut -c1-300
    exit 1
  fi
done
python3 - "$work/run1.json" <<'PY' || { echo "FAIL: JSON content"; exit 1; }
import json, sys
d = json.load(open(sys.argv[1]))
assert d["order"] == 6 and len(d["omega_inv"]) >= 5, d["order"]
assert d["omega_inv"][0]["exact"] == "1"
assert all(x["exact"] for x in d["omega_inv"])
PY
echo "PASS: $runs runs of derive --order 6 give byte-identical JSON ($(wc -c <"$work/run1.json") bytes)"
