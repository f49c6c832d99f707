#!/usr/bin/env bash
# Benchmark of the exact rings (docs/benchmarks.md, issue 13): `derive`
# symbolic (K = 2..10 up to MAX_SYMBOLIC) and at a rational point (K = 16,
# 32, 64 up to MAX_POINT, with and without the reversal series), and
# `derive --order 200 --numeric`; wall time, user time and peak RSS from
# /usr/bin/time, the terms of the numerator of mean(w_K) from the summary.
# With a second binary (the code before the FLINT rings) both run in the
# same minutes, alternately, each command REPEATS times (median reported).
# Usage: bench_rings.sh NEW_BINARY [OLD_BINARY]
# Environment: MAX_SYMBOLIC (8), MAX_POINT (64), MAX_POINT_REVERSAL (32), REPEATS (3),
#              OLD_MAX_SYMBOLIC (6), OLD_MAX_POINT_REVERSAL (16), TIMEOUT seconds per run (900).
set -u
new=$1
old=${2:-}
max_symbolic=${MAX_SYMBOLIC:-8}
max_point=${MAX_POINT:-64}
max_point_reversal=${MAX_POINT_REVERSAL:-32}
repeats=${REPEATS:-3}
old_max_symbolic=${OLD_MAX_SYMBOLIC:-6}
old_max_point_reversal=${OLD_MAX_POINT_REVERSAL:-16}
limit=${TIMEOUT:-900}
point=xi=3/2,lambda=1/2,tan_alpha=3/4,c=1/3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# one BINARY ARGS...: prints "wall user rss_mib terms" of one run
one() {
    local bin=$1; shift
    if ! timeout "$limit" /usr/bin/time -f "%e %U %M" -o "$tmp/time" "$bin" derive "$@" > "$tmp/out" 2> "$tmp/err"; then
        echo "timeout/failed - - -"
        return
    fi
    local terms
    terms=$(grep -o 'mean(w_[0-9]*) *<[0-9]*-term' "$tmp/out" | tail -1 | grep -o '<[0-9]*' | tr -d '<')
    read -r wall user rss < "$tmp/time"
    echo "$wall $user $(awk -v k="$rss" 'BEGIN { printf "%.0f", k / 1024 }') ${terms:-1}"
}

# row LABEL ALLOW_OLD ARGS...: medians over the repeats
row() {
    local label=$1 allow_old=$2; shift 2
    local n=() o=() i
    for ((i = 0; i < repeats; ++i)); do
        n+=("$(one "$new" "$@")")
        if [ -n "$old" ] && [ "$allow_old" = 1 ]; then o+=("$(one "$old" "$@")"); fi
    done
    median() { printf '%s\n' "$@" | sort -n -k1,1 | sed -n "$(( ($# + 1) / 2 ))p"; }
    local mn mo="not run"
    mn=$(median "${n[@]}")
    [ ${#o[@]} -gt 0 ] && mo=$(median "${o[@]}")
    printf '%-34s | now: %-28s | before: %s\n' "$label" "$mn" "$mo"
}

echo "columns: wall s, user s, peak RSS MiB, terms of the numerator of mean(w_K) (median of $repeats; load: $(cut -d' ' -f1-3 /proc/loadavg))"
for K in 2 4 6 8 10; do
    [ "$K" -le "$max_symbolic" ] || continue
    allow=$([ "$K" -le "$old_max_symbolic" ] && echo 1 || echo 0)
    row "symbolic K=$K --no-reversal" "$allow" --order "$K" --no-reversal --yes
done
for K in 16 24 32 64; do
    [ "$K" -le "$max_point" ] || continue
    row "point K=$K --no-reversal" 1 --order "$K" --no-reversal --at "$point" --yes
    [ "$K" -le "$max_point_reversal" ] || continue
    allow=$([ "$K" -le "$old_max_point_reversal" ] && echo 1 || echo 0)
    row "point K=$K with reversal" "$allow" --order "$K" --at "$point" --yes
done
row "numeric K=200" 1 --order 200 --numeric --at xi=2,lambda=1/2,tan_alpha=3/4,c=1/3
