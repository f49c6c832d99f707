#!/usr/bin/env bash
# Debian packages the build, the tests and the documents need (run as root).
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO=sudo
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends \
  build-essential cmake pkg-config python3 \
  libginac-dev libcln-dev libflint-dev libeigen3-dev libboost-dev nlohmann-json3-dev libcli11-dev \
  texlive-latex-base texlive-latex-recommended texlive-latex-extra poppler-utils gnuplot-nox \
  pybind11-dev python3-dev python3-numpy python3-pytest python3-sympy python3-matplotlib doctest-dev >/dev/null
# The formula exports' round trip (ctest emit_formula_exports): Octave (254 MB
# without recommends) evaluates the MATLAB files.
$SUDO apt-get install -y -qq --no-install-recommends octave >/dev/null
