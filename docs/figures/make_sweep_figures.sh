#!/usr/bin/env bash
# Regenerates the figures of docs/physical.md (run from the repository root:
# bash docs/figures/make_sweep_figures.sh build/bristlebot [OUT_DIR]). The gnuplot
# scripts (with their inline data) are written beside the images
# (sweep_*.gp): `gnuplot` plus a terminal/output line re-renders them.
# OUT_DIR (default docs/figures) is where the files go; ctest docs.figures writes
# them into a temporary directory and compares them with the committed ones.
# png-environment.txt records the Debian packages the PNGs were rendered with: the
# PNGs are the same bytes wherever those are the same (the CSV, SVG and .gp files
# everywhere).
set -eu
bin="${1:-build/bristlebot}"
out="${2:-docs/figures}"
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
bash "$(dirname "$0")/png_environment.sh" > $out/png-environment.txt
