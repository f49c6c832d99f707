#!/usr/bin/env bash
# The main job: install, build, derive the bristle-bot to order 4 with all
# parameters symbolic, self-check it at a rational point, export it as LaTeX and
# C++, verify the series against direct integration, print the summaries.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)"
out=build/main-job
mkdir -p "$out"
echo "== derive (order 4, all parameters symbolic)"
./build/bristlebot derive --order 4 --json "$out/bristlebot_order4.json" --force
./build/bristlebot derive --order 4
echo "== self-check at a rational point (residual of the full equations through order 6)"
./build/bristlebot derive --order 6 --at xi=2,lambda=1/2,tan_alpha=3/4,c=1/3 --check | tail -1
echo "== export"
./build/bristlebot export --order 4 --latex "$out/bristlebot_order4.tex" --force
./build/bristlebot export --order 4 --cpp "$out/cpp_order4" --force
(cd "$out" && pdflatex -halt-on-error -interaction=nonstopmode bristlebot_order4.tex >/dev/null && echo "wrote $out/bristlebot_order4.pdf")
echo "== verify (order 4 at xi=2, lambda=1/2, tan_alpha=3/4, c=1/3)"
./build/bristlebot verify --order 4
echo "== sweep (toothbrush-head robot, derivations/robots/toothbrush.json: series orders 2..4 and direct simulation)"
./build/bristlebot sweep --robot derivations/robots/toothbrush.json --from 40 --to 100 --points 13 --order 4 --simulate \
  --csv "$out/toothbrush_sweep.csv" --plot "$out/toothbrush_sweep.svg" --force
