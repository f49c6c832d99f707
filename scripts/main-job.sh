#!/usr/bin/env bash
# The main job: install, build, derive the bristle-bot to order 4 with all
# parameters symbolic (with the exact self-check), and print the summary.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)"
./build/bristlebot derive --order 4 --check
