#!/bin/sh
# bristlebot radius on the command line: the known radius of the test model
# in the table and in the JSON, byte-identical output across runs, and one
# error line with exit status 2 on bad input (order too small for the
# estimators, a parameter without a value, a malformed value, a series whose
# Pade approximants are all singular).
B="$1"
fail=0
check() { if eval "$2"; then echo "PASS: $1"; else echo "FAIL: $1"; fail=1; fi; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

"$B" radius --model modulated_pole --at a=3/2 --order 40 --digits 30 > "$tmp/t1"
"$B" radius --model modulated_pole --at a=3/2 --order 40 --digits 30 > "$tmp/t2"
check "table names the series and the three estimators" "grep -q 'mean(x)' $tmp/t1 && grep -q 'Domb-Sykes' $tmp/t1 && grep -q 'Pade pole' $tmp/t1"
check "Domb-Sykes extrapolation of mean(x) gives 1.5000" "grep 'mean(x) ' $tmp/t1 | grep -q '1.50000 +-'"
check "output byte-identical across runs" "cmp -s $tmp/t1 $tmp/t2"
"$B" radius --model modulated_pole --at a=3/2 --order 40 --digits 30 --json "$tmp/r.json"
check "JSON has a radius per series" "grep -q '\"radius\"' $tmp/r.json && grep -q '\"variable\": \"eta^2\"' $tmp/r.json"
# At the defaults (K = 100, 50 digits) the Pade pole of x is the proved radius a (docs/radius.md):
# summed in long double, the nearly cancelling harmonics at tau = pi/4 left noise that gave a
# stable spurious pole 5 % inside (1.42723 for a = 3/2, 0.56379 for a = 3/5; issue 24, finding 5).
for a in 3/2 3/5; do
    want=$(awk -v f="$a" 'BEGIN { split(f, p, "/"); printf "%.5f", p[1] / p[2] }')
    "$B" radius --model modulated_pole --at a=$a > "$tmp/d"
    check "defaults, a = $a: Pade pole of x is $want" "grep '^  x ' $tmp/d | awk '{ exit !(\$8 == \"$want\") }'"
done

errors() {  # description, then the arguments
    what="$1"; shift
    "$B" radius "$@" > "$tmp/out" 2> "$tmp/err"; rc=$?
    check "$what: exit 2, one error line" "[ $rc -eq 2 ] && [ \$(wc -l < $tmp/err) -eq 1 ] && grep -q '^bristlebot: error:' $tmp/err"
}
errors "order too small" --model modulated_pole --at a=3/2 --order 10
errors "parameter without a value" --at xi=2
errors "malformed value" --model modulated_pole --at a=abc
printf 'model terminating "x = 1 + eta^2"\nsmall eta\nunknown x = 1\nequation x - 1 - eta^2\nvelocity x\n' > "$tmp/terminating.model"
errors "Pade approximants all singular" --model "$tmp/terminating.model" --order 30
exit $fail
