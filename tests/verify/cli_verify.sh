#!/usr/bin/env bash
# bristlebot verify from the command line: a good run exits 0 with tables and
# deterministic JSON; eta = 1.5 (n(tau) <= 0) exits 2 with one error line.
set -u
bin="$1"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"  # load_model("bristlebot") would read a file of that name in the cwd (e.g. the build dir)
fails=0
pass() { echo "PASS: $1"; }
fail() { echo "FAIL: $1"; fails=$((fails + 1)); }
at="xi=2,lambda=1/2,tan_alpha=3/4,c=1/3"

"$bin" verify --order 2 --at "$at" --json "$work/a.json" >"$work/out" 2>"$work/err"; rc=$?
if [ $rc -eq 0 ] && grep -q "verify     passed" "$work/out"; then pass "verify --order 2 --at $at: exit 0"; else fail "verify --order 2: rc=$rc $(head -3 "$work/err")"; fi
grep -q '"ok": true' "$work/a.json" && pass "JSON says ok" || fail "JSON ok missing"
"$bin" verify --order 2 --at "$at" --no-reversal --eta 0.1,0.05 --json - >"$work/b1.json" 2>/dev/null
"$bin" verify --order 2 --at "$at" --no-reversal --eta 0.1,0.05 --json - >"$work/b2.json" 2>/dev/null
if cmp -s "$work/b1.json" "$work/b2.json" && [ -s "$work/b1.json" ]; then pass "JSON deterministic"; else fail "JSON differs between runs"; fi

expect_error() {  # description, fragment, args...
  local what="$1" fragment="$2"; shift 2
  "$bin" "$@" >"$work/out" 2>"$work/err"; local rc=$?
  local lines; lines=$(wc -l <"$work/err")
  if [ $rc -eq 2 ] && [ "$lines" -eq 1 ] && grep -q -- "$fragment" "$work/err"; then pass "$what: exit 2, one line: $(cat "$work/err")"
  else fail "$what: rc=$rc, $lines lines: $(head -3 "$work/err")"; fi
}
expect_error "eta 1.5 (n <= 0)" "n(tau) = .* <= 0" verify --order 2 --at "$at" --eta 1.5,1.2
expect_error "symbolic parameter" "numeric value for every parameter" verify --order 2 --at lambda=1/2,tan_alpha=3/4
expect_error "bad eta list" "--eta must be" verify --order 2 --eta 0.1,x
expect_error "increasing eta" "strictly decreasing" verify --order 2 --eta 0.05,0.1
echo "$( [ $fails -eq 0 ] && echo OK || echo FAILED ): $fails failure(s)"
[ $fails -eq 0 ]
