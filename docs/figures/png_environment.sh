#!/usr/bin/env bash
# The packages a PNG figure's bytes depend on (gnuplot's pngcairo terminal and
# the font it names), one "package version" a line; "package (none)" if absent.
for p in gnuplot-nox gnuplot-data libcairo2 libpango-1.0-0 libpangocairo-1.0-0 libpangoft2-1.0-0 \
         libharfbuzz0b libfreetype6 libfontconfig1 libpixman-1-0 libpng16-16 zlib1g fonts-dejavu-core; do
  v=$(dpkg-query -W -f='${Version}' "$p" 2>/dev/null || true)
  echo "$p ${v:-(none)}"
done
