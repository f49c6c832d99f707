#!/usr/bin/env bash
# ctest docs.figures: docs/figures/make_sweep_figures.sh run into a temporary
# directory reproduces the committed figures. The CSV, SVG and gnuplot files
# must be the same bytes on every machine; the PNGs must be the same bytes when
# the rendering packages are those of docs/figures/png-environment.txt (else the
# PNG comparison is skipped, and the output says which package differs).
# Usage: check_figures.sh SOURCE_DIR BRISTLEBOT
set -eu
src="$1"
bin="$2"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$src"
bash docs/figures/make_sweep_figures.sh "$bin" "$tmp" >/dev/null
status=0
for f in sweep_toothbrush.csv sweep_toothbrush.svg sweep_toothbrush.gp sweep_lab_robot.csv sweep_lab_robot.svg \
         sweep_lab_robot.gp sweep_verify_order4.svg; do
  if ! cmp -s "$tmp/$f" "docs/figures/$f"; then
    echo "FAIL docs/figures/$f differs from what make_sweep_figures.sh writes now (regenerate and commit it)"
    status=1
  fi
done
if cmp -s "$tmp/png-environment.txt" docs/figures/png-environment.txt; then
  for f in sweep_toothbrush.png sweep_lab_robot.png sweep_verify_order4.png; do
    if ! cmp -s "$tmp/$f" "docs/figures/$f"; then
      echo "FAIL docs/figures/$f differs (same rendering packages as png-environment.txt)"
      status=1
    fi
  done
  [ "$status" -ne 0 ] || echo "figures: CSV, SVG, gnuplot scripts and PNGs byte-identical"
else
  echo "figures: PNG comparison skipped, the rendering packages differ from docs/figures/png-environment.txt:"
  diff docs/figures/png-environment.txt "$tmp/png-environment.txt" || true
  [ "$status" -ne 0 ] || echo "figures: CSV, SVG and gnuplot scripts byte-identical"
fi
exit $status
