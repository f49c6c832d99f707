#!/bin/bash
# One case of the model-error corpus: runs `bristlebot derive --model FILE
# --order 3 [EXTRA...]` and asserts exit status 2 and exactly one line on
# stderr matching ^bristlebot: error: FILE<expected>$ (expected is an
# extended regex; FILE stands for the model's path), and nothing on stdout.
# usage: run_error_case.sh BRISTLEBOT FILE EXPECTED [EXTRA ARGS...]
set -u
bin=$1 file=$2 expected=$3
shift 3
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
timeout 20 "$bin" derive --model "$file" --order 3 "$@" >"$out/stdout" 2>"$out/stderr"
status=$?
fail() { echo "FAIL: $file: $*"; echo "--- stderr:"; cat "$out/stderr"; exit 1; }
[ "$status" -eq 2 ] || fail "exit status $status, expected 2"
[ "$(wc -l <"$out/stderr")" -eq 1 ] || fail "expected exactly one line on stderr"
[ -s "$out/stdout" ] && fail "unexpected output on stdout"
line=$(cat "$out/stderr")
line=${line//"$file"/FILE}
[[ "$line" =~ ^"bristlebot: error: FILE"$expected$ ]] || fail "message does not match: $expected"
echo "ok: $(basename "$file")"
