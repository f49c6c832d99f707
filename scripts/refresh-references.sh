#!/usr/bin/env bash
# Rewrites the committed reference outputs in derivations/reference/ (LaTeX
# and C++ for K = 2 and 4, all parameters symbolic) with the given bristlebot
# binary (default build/bristlebot). ctest case emit_references fails until
# they match the engine byte for byte; review the diff and commit it.
# Usage: scripts/refresh-references.sh [path/to/bristlebot]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bristlebot="${1:-$root/build/bristlebot}"
out="$root/derivations/reference"
mkdir -p "$out"
for K in 2 4; do
  "$bristlebot" export --order "$K" --latex "$out/bristlebot_order$K.tex" --cpp "$out" --force
done
git -C "$root" status --short -- derivations/reference || true
