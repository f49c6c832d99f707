#!/usr/bin/env bash
# Behaviour at the edges that is not an error: verify --order 0 (errors at
# round-off) is "exact at this tolerance", not a failed slope; a derivation
# that runs over a second on a terminal shows its progress per order on
# stderr (and nothing when stderr is not a terminal); --yes runs a request
# beyond the cost limit.
set -u
bin="$1"; robots="$2"
. "$(dirname "$0")/../support/harness.sh"

"$bin" verify --order 0 --no-reversal >"$work/v0" 2>&1; rc=$?
if [ "$rc" -eq 0 ] && grep -q "exact at this tolerance" "$work/v0" && ! grep -q FAILED "$work/v0" && grep -q "verify     passed" "$work/v0"; then
  pass "verify --order 0: passed, orders at round-off reported as exact at this tolerance"
else
  fail "verify --order 0: rc=$rc $(grep -e FAILED -e exact "$work/v0" | head -3)"
fi
# Order 1 is not at round-off: its slopes are judged (no "exact" line).
"$bin" verify --order 1 --no-reversal >"$work/v1" 2>&1; rc=$?
if [ "$rc" -eq 0 ] && ! grep -q "exact at this tolerance" "$work/v1"; then pass "verify --order 1: slopes judged, passed"
else fail "verify --order 1: rc=$rc $(grep -e FAILED -e exact "$work/v1" | head -3)"; fi

# Progress on a terminal: stderr is a pseudo-terminal (python's pty), the run takes over a second.
python3 - "$bin" "$work/tty" <<'PY'
import os, pty, sys
pid, fd = pty.fork()
if pid == 0:
    # stdout to a file, stderr stays the terminal
    out = os.open(sys.argv[2] + ".stdout", os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
    os.dup2(out, 1)
    os.execv(sys.argv[1], [sys.argv[1], "derive", "--order", "300", "--numeric", "--at", "xi=2,lambda=1/2,tan_alpha=3/4,c=1/3"])
data = b""
while True:
    try:
        chunk = os.read(fd, 4096)
    except OSError:
        break
    if not chunk:
        break
    data += chunk
os.waitpid(pid, 0)
open(sys.argv[2], "wb").write(data)
PY
if grep -aq "series   order [0-9]* of 300 done" "$work/tty"; then pass "progress per order on a terminal: $(tr '\r' '\n' <"$work/tty" | grep -a "of 300" | tail -1)"
else fail "no progress on the terminal: $(head -c 200 "$work/tty")"; fi
"$bin" derive --order 300 --numeric --at xi=2,lambda=1/2,tan_alpha=3/4,c=1/3 >/dev/null 2>"$work/notty"
[ ! -s "$work/notty" ] && pass "no progress when stderr is not a terminal" || fail "stderr not empty: $(head -c 200 "$work/notty")"

# --yes: the cost is checked before the output paths, so without --yes the estimate answers and
# with --yes the next check (here a directory as --json) does: no request over the limit is cheap.
"$bin" derive --order 12 --json "$work" >/dev/null 2>"$work/no"; rc=$?
if [ "$rc" -eq 2 ] && grep -q "is estimated to take" "$work/no"; then pass "without --yes: refused by the estimate"
else fail "without --yes: rc=$rc $(cat "$work/no")"; fi
"$bin" derive --order 12 --yes --json "$work" >/dev/null 2>"$work/yes"; rc=$?
if [ "$rc" -eq 2 ] && grep -q "is a directory" "$work/yes"; then pass "--yes passes the cost check (the next check, the output path, answers)"
else fail "--yes: rc=$rc $(cat "$work/yes")"; fi

finish
