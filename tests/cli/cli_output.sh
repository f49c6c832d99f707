#!/usr/bin/env bash
# Output paths (src/emit/output_file.h): a character device or a FIFO is
# written in place and stays what it was; a full device or a full stdout is
# exit 2 with one line; /dev/null-like devices need no --force; every output
# path is checked before any work (same file twice, a directory, a stem that
# escapes the --cpp directory, a directory that takes no files); gnuplot's
# output never reaches stdout. Device nodes are made with mknod in a private
# temporary directory, never under /dev.
set -u
bin="$1"; robots="$2"
. "$(dirname "$0")/../support/harness.sh"

dev="$work/dev"; mkdir "$dev"
if mknod "$dev/null" c 1 3 2>/dev/null && mknod "$dev/full" c 1 7 && mknod "$dev/full.svg" c 1 7 && mknod "$dev/null.svg" c 1 3; then
  have_nodes=1
else
  have_nodes=0; fail "mknod needs root (CI runs as root): device cases not run"
fi
mkfifo "$dev/fifo"

if [ "$have_nodes" = 1 ]; then
  "$bin" derive --order 2 --json "$dev/null" >/dev/null 2>"$work/err"; rc=$?
  [ "$rc" -eq 0 ] && [ -c "$dev/null" ] && pass "--json to a null device without --force: exit 0, still a character device" \
    || fail "--json null device: rc=$rc, $(ls -l "$dev/null") $(cat "$work/err")"
  "$bin" derive --order 2 --json "$dev/null" --force >/dev/null 2>&1; rc=$?
  [ "$rc" -eq 0 ] && [ -c "$dev/null" ] && pass "--json null device --force: still a character device" || fail "null device --force: rc=$rc"
  expect_error "--json to a full device" "No space left on device" derive --order 2 --json "$dev/full" --force
  [ -c "$dev/full" ] && pass "full device still a character device" || fail "full device replaced: $(ls -l "$dev/full")"
  [ -z "$(ls -A "$dev" | grep -v -e '^null' -e '^full' -e '^fifo$')" ] && pass "no temporary file left beside the devices" \
    || fail "files left: $(ls -A "$dev")"
  "$bin" derive --order 2 --json - >"$dev/full" 2>"$work/err"; check_error "derive --json - with stdout full" "No space left" $?
  "$bin" derive --order 2 >"$dev/full" 2>"$work/err"; check_error "derive summary with stdout full" "standard output: No space" $?
  "$bin" export --order 2 --latex - >"$dev/full" 2>"$work/err"; check_error "export --latex - with stdout full" "No space left" $?
  "$bin" radius --order 30 >"$dev/full" 2>"$work/err"; check_error "radius table with stdout full" "No space left" $?
  expect_error "sweep --plot to a full device" "No space left" sweep --robot "$robots/toothbrush.json" --from 30 --to 60 --points 3 --plot "$dev/full.svg"
  "$bin" sweep --robot "$robots/toothbrush.json" --from 30 --to 60 --points 3 --plot "$dev/null.svg" >"$work/out" 2>"$work/err"; rc=$?
  if [ "$rc" -eq 0 ] && [ -c "$dev/null.svg" ] && ! grep -q "svg" "$work/out"; then pass "sweep --plot to a null device: exit 0, no SVG on stdout"
  else fail "sweep --plot null device: rc=$rc $(head -c 300 "$work/out")"; fi
fi

# A FIFO: written in place (a reader gets the bytes; it stays a FIFO).
"$bin" derive --order 2 --json "$work/regular.json" 2>/dev/null
cat "$dev/fifo" >"$work/from_fifo" &
reader=$!
"$bin" derive --order 2 --json "$dev/fifo" 2>"$work/err"; rc=$?
wait "$reader"
if [ "$rc" -eq 0 ] && [ -p "$dev/fifo" ] && cmp -s "$work/from_fifo" "$work/regular.json"; then
  pass "--json to a FIFO: the reader gets the same bytes as a regular file; still a FIFO"
else
  fail "--json FIFO: rc=$rc $(ls -l "$dev/fifo") $(cat "$work/err")"
fi

# Checked before any work: nothing is written.
tb="$robots/toothbrush.json"
expect_error "--csv and --plot-script the same file" "name the same file" sweep --robot "$tb" --from 30 --to 60 --points 3 \
  --csv "$work/same.txt" --plot-script "$work/same.txt"
[ ! -e "$work/same.txt" ] && pass "no CSV left behind" || fail "CSV left behind"
expect_error "--csv - and --plot-script -" "name the same file" sweep --robot "$tb" --from 30 --to 60 --points 3 --csv - --plot-script -
expect_error "--csv and --plot-script via different spellings" "name the same file" sweep --robot "$tb" --from 30 --to 60 --points 3 \
  --csv "$work/s2.txt" --plot-script "$work/./s2.txt"
expect_error "--latex and the --cpp header the same file" "name the same file" export --order 2 --latex "$work/x.h" --cpp "$work" --basename x
[ ! -e "$work/x.h" ] && [ ! -e "$work/x.cpp" ] && pass "export refused before writing" || fail "export wrote files"
expect_error "--basename with .." "--basename must be a file stem" export --order 2 --cpp "$work/cpp" --basename ../escape
expect_error "--basename with a slash" "--basename must be a file stem" export --order 2 --cpp "$work/cpp" --basename a/b
[ ! -e "$work/escape.h" ] && pass "nothing written outside --cpp" || fail "escape.h written"
expect_error "--json is a directory" "is a directory" derive --order 1 --json "$work"
expect_error "--json is a directory, --force" "is a directory" derive --order 1 --json "$work" --force
expect_error "--plot in a directory that takes no files" "cannot write /proc/x.svg" sweep --robot "$tb" --from 30 --to 60 --points 3 --plot /proc/x.svg
[ ! -s "$work/out" ] && pass "nothing on stdout for the refused /proc plot" || fail "stdout: $(head -c 200 "$work/out")"
expect_error "--json in a directory that takes no files" "cannot write /proc/x.json" derive --order 1 --json /proc/x.json
if [ "$(id -u)" -ne 0 ]; then
  mkdir "$work/ro"; chmod 555 "$work/ro"
  expect_error "unwritable directory" "Permission denied" derive --order 1 --json "$work/ro/x.json"
else
  echo "NOTE: running as root; the unwritable directory is /proc (above), permission bits do not bind root"
fi
"$bin" derive --order 2 --json /proc/self/fd/1 >"$work/stdout.json" 2>/dev/null; rc=$?
[ "$rc" -eq 0 ] && cmp -s "$work/stdout.json" "$work/regular.json" && pass "--json /proc/self/fd/1 (stdout) into a fresh file: written in place, no --force" \
  || fail "--json /proc/self/fd/1: rc=$rc"

finish
