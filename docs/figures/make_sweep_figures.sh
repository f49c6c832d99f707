#!/usr/bin/env bash
# Regenerates the figures of docs/physical.md (run from the repository root:
# bash docs/figures/make_sweep_figures.sh build/bristlebot). The gnuplot
# scripts (with their inline data) are written beside the images
# (sweep_*.gp): `gnuplot` plus a terminal/output line re-renders them.
set -eu
bin="${1:-build/bristlebot}"
out=docs/figures
"$bin" sweep --robot derivations/robots/toothbrush.json --from 20 --to 120 --points 51 --order 6 --simulate --force \
  --csv $out/sweep_toothbrush.csv --plot $out/sweep_toothbrush.svg --plot-script $out/sweep_toothbrush.gp
"$bin" sweep --robot derivations/robots/toothbrush.json --from 20 --to 120 --points 51 --order 6 --simulate --force \
  --plot $out/sweep_toothbrush.png
"$bin" sweep --robot derivations/robots/lab_robot.json --from 3 --to 14 --points 45 --order 6 --simulate --force \
  --csv $out/sweep_lab_robot.csv --plot $out/sweep_lab_robot.svg --plot-script $out/sweep_lab_robot.gp
"$bin" sweep --robot derivations/robots/lab_robot.json --from 3 --to 14 --points 45 --order 6 --simulate --force \
  --plot $out/sweep_lab_robot.png
"$bin" verify --order 4 --force --plot $out/sweep_verify_order4.svg >/dev/null
"$bin" verify --order 4 --force --plot $out/sweep_verify_order4.png >/dev/null
