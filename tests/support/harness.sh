# Shared by the shell tests of the command line (source it after setting
# bin=PATH-TO-bristlebot): a private temporary directory $work, removed on
# exit; pass/fail, which print one line and count; expect_error, the rule
# for bad input (exit status 2, exactly one line on stderr, containing the
# expected fragment, never strerror's "Success"); finish, the summary line
# and the script's exit status.
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fails=0; passes=0
pass() { echo "PASS: $1"; passes=$((passes + 1)); }
fail() { echo "FAIL: $1"; fails=$((fails + 1)); }

# description, expected stderr fragment, args... (stdout to $work/out, stderr to $work/err)
expect_error() {
  local what="$1" fragment="$2"; shift 2
  "$bin" "$@" >"$work/out" 2>"$work/err"
  check_error "$what" "$fragment" $?
}
# description, expected stderr fragment, exit status of a run whose stderr is in $work/err
check_error() {
  local what="$1" fragment="$2" rc="$3" lines; lines=$(wc -l <"$work/err")
  if [ "$rc" -eq 2 ] && [ "$lines" -eq 1 ] && grep -q -- "$fragment" "$work/err" && ! grep -q "Success" "$work/err"; then
    pass "$what: exit 2, one line: $(cat "$work/err")"
  else
    fail "$what: rc=$rc, $lines stderr lines: $(head -3 "$work/err")"
  fi
}

finish() {
  echo "$passes passed, $fails failed"
  [ "$fails" -eq 0 ]
}
