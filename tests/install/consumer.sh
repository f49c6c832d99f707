#!/usr/bin/env bash
# The installed library as another project sees it: `cmake --install` into a
# temporary prefix, configure and build examples/cpp against it with
# find_package(bristlebot CONFIG), run it, and compare its exact mean
# velocities with the CLI's JSON at the same point (exact strings, j = 0..4).
# Also checks the pkg-config file and that the installed headers compile alone.
# Usage: consumer.sh BUILD_DIR SOURCE_DIR BRISTLEBOT
set -euo pipefail
build=$1 src=$2 bristlebot=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" >/dev/null
for f in lib/cmake/bristlebot/bristlebotConfig.cmake lib/pkgconfig/bristlebot.pc include/bristlebot/engine/derivation.h \
         include/bristlebot/base/errors.h lib/libbristlebot_engine.a bin/bristlebot share/bristlebot/derivations/bristlebot.model; do
  [ -e "$tmp/prefix/$f" ] || { echo "FAIL: $f not installed"; exit 1; }
done
[ ! -e "$tmp/prefix/include/bristlebot/cli" ] || { echo "FAIL: CLI headers installed"; exit 1; }
# The example compiles without a warning at the project's level (-Werror; the
# installed headers are a package's, included as system headers).
cmake -S "$src/examples/cpp" -B "$tmp/consumer" -DCMAKE_PREFIX_PATH="$tmp/prefix" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_FLAGS="${CXXFLAGS:-} -Wall -Wextra -Wpedantic -Wshadow -Werror" >/dev/null
cmake --build "$tmp/consumer" >/dev/null
at="xi=2,lambda=1/2,tan_alpha=3/4,c=1/3"
"$tmp/consumer/mean_velocity" "$at" > "$tmp/library.txt"
"$bristlebot" derive --order 4 --at "$at" --json - |
  python3 -c 'import json,sys; [print(j, e["exact"]) for j, e in enumerate(json.load(sys.stdin)["mean_velocity"])]' > "$tmp/cli.txt"
cut -d' ' -f1,2 "$tmp/library.txt" > "$tmp/library_exact.txt"
if ! diff -u "$tmp/cli.txt" "$tmp/library_exact.txt"; then
  echo "FAIL: the library's mean velocity differs from the CLI's"; exit 1
fi
grep -q '^2 -3/13 ' "$tmp/library.txt" || { echo "FAIL: mean(w_2) is not the paper's w* = -3/13"; exit 1; }
PKG_CONFIG_PATH="$tmp/prefix/lib/pkgconfig" pkg-config --cflags --libs bristlebot | grep -q -- "-lbristlebot_engine" ||
  { echo "FAIL: pkg-config bristlebot"; exit 1; }
cat "$tmp/library.txt"
echo "consumer project: 1 passed, 0 failed"
