#!/usr/bin/env bash
# Every model's numeric outputs are byte-identical from run to run: verify
# --model (the model's own equations compiled to bytecode and integrated),
# derive --numeric (floating coefficient rings) and radius. GiNaC orders
# terms, and orients sums inside products, by hash values that follow
# addresses (ASLR), so each run of the program is a new draw; a last-bit
# difference anywhere shows up as a differing JSON number.
# Usage: model_determinism.sh BRISTLEBOT [RUNS]
set -u
bin="$1"
runs="${2:-10}"
. "$(dirname "$0")/../support/harness.sh"

same_every_run() {  # description, highest accepted exit status, args... (JSON on stdout)
  local what="$1" max_rc="$2"; shift 2
  local run rc
  for run in $(seq 1 "$runs"); do
    "$bin" "$@" >"$work/out$run.json" 2>"$work/err"
    rc=$?
    if [ "$rc" -gt "$max_rc" ] || [ ! -s "$work/out$run.json" ]; then
      fail "$what: run $run exit $rc: $(head -2 "$work/err")"
      return
    fi
    if [ "$run" -gt 1 ] && ! cmp -s "$work/out1.json" "$work/out$run.json"; then
      fail "$what: run $run differs from run 1: $(diff "$work/out1.json" "$work/out$run.json" | head -4 | tr '\n' ' ')"
      return
    fi
  done
  pass "$what: $runs runs byte-identical"
}

# bristlebot and bristlebot_forced declare no example point: the paper's point.
for spec in bristlebot_forced:xi=2,lambda=1/2,omega=2,tan_alpha=3/4,c=1/3 shaken_floor bristlebot_transverse pendulum \
            duffing twoleg bristlebot:xi=2,lambda=1/2,tan_alpha=3/4,c=1/3; do
  model="${spec%%:*}"
  at=()
  [ "$spec" != "$model" ] && at=(--at "${spec#*:}")
  # verify's exit status 1 (an order judged short of its prediction at the
  # default etas, e.g. a k = 3 harmonic of the transverse motor at eta = 0.2)
  # still comes with the whole report: what is compared here is its bytes.
  same_every_run "verify --model $model --order 1" 1 verify --model "$model" "${at[@]}" --order 1 --json -
  same_every_run "verify --model $model --order 4" 1 verify --model "$model" "${at[@]}" --order 4 --json -
  same_every_run "derive --model $model --numeric" 0 derive --model "$model" "${at[@]}" --order 6 --numeric --json -
  same_every_run "radius --model $model" 0 radius --model "$model" "${at[@]}" --order 24 --json -
done

finish
