#!/usr/bin/env bash
# The bristle-bot paper as one application (issue 11, item 4): only a model
# that declares `errata cicconofri_desimone` gets the paper's errata section
# and names (w*, Theta_2, rho_omega); any other model gets generic wording;
# an errata name no application provides is one line on stderr, exit 2.
# Usage: check_applications.sh BRISTLEBOT
set -u
bristlebot="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
failures=0
pass() { echo "PASS: $1"; }
fail() { echo "FAIL: $1"; failures=$((failures + 1)); }
has() { grep -qF -- "$2" "$1"; }

"$bristlebot" export --order 2 --latex "$work/bot.tex" 2>/dev/null || fail "export of the bristle-bot"
"$bristlebot" export --model modulated_pole --order 2 --latex "$work/pole.tex" 2>/dev/null || fail "export of modulated_pole"
has "$work/bot.tex" '\section{Errata}' && has "$work/bot.tex" 'E2: tuning condition' &&
  pass "bristle-bot LaTeX has the paper's errata section (E1-E3)" || fail "bristle-bot LaTeX lacks the errata section"
has "$work/bot.tex" "w^{*} = " && has "$work/bot.tex" '\Theta_' && has "$work/bot.tex" '\rho_{\omega}' &&
  pass "bristle-bot LaTeX uses the paper's names w*, Theta_k, rho_omega" || fail "bristle-bot LaTeX lacks the paper's names"
! has "$work/pole.tex" 'Errata' && ! has "$work/pole.tex" "the paper" && ! has "$work/pole.tex" 'w^{*}' &&
  pass "modulated_pole LaTeX: no errata section, no paper's names" || fail "modulated_pole LaTeX mentions the paper or errata"

"$bristlebot" derive --order 2 --at xi=2,lambda=1/2,tan_alpha=3/4,c=1/3 >"$work/bot.txt" 2>&1
"$bristlebot" derive --model modulated_pole --order 2 --at a=3/2 >"$work/pole.txt" 2>&1
has "$work/bot.txt" "mean velocity (mean of w_j; j = 2 is the paper's w*):" && has "$work/bot.txt" "phi_omega" &&
  pass "bristle-bot summary: j = 2 is the paper's w*, phi_omega" || fail "bristle-bot summary lost the paper's names"
has "$work/pole.txt" "mean velocity (mean of x_j):" && ! has "$work/pole.txt" "paper" &&
  pass "modulated_pole summary: generic wording" || fail "modulated_pole summary: $(grep 'mean velocity' "$work/pole.txt")"
"$bristlebot" derive --model bristlebot_forced --order 2 --at xi=2,lambda=1/2,tan_alpha=3/4,c=1/3 >"$work/forced.txt" 2>&1
! has "$work/forced.txt" "w*" &&
  pass "forced route (series in r0) is not labelled with the paper's w* (an eta^2 coefficient)" || fail "forced route labelled w*"

sed 's/^errata cicconofri_desimone$/errata no_such_paper/' "$(dirname "$0")/../../derivations/bristlebot.model" >"$work/bad.model"
"$bristlebot" export --model "$work/bad.model" --order 1 --latex "$work/bad.tex" 2>"$work/err.txt"
rc=$?
lines=$(wc -l <"$work/err.txt")
[ "$rc" -eq 2 ] && [ "$lines" -eq 1 ] && has "$work/err.txt" "bristlebot: error: model 'bristlebot' declares errata 'no_such_paper'" &&
  [ ! -e "$work/bad.tex" ] && pass "unknown errata name: one line, exit 2, no output file ($(cat "$work/err.txt"))" ||
  fail "unknown errata name: exit $rc, $lines lines: $(cat "$work/err.txt")"
echo "$failures failures"
exit $((failures > 0))
