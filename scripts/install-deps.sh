#!/usr/bin/env bash
# Debian packages the build, the tests and the documents need (run as root).
# When every one is installed already (a second run, or main-job.sh followed by
# test.sh) nothing is fetched: `apt-get update` alone takes tens of seconds.
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO=sudo
packages=(
  build-essential cmake pkg-config python3 ccache
  libginac-dev libcln-dev libflint-dev libmpfr-dev libeigen3-dev libboost-dev nlohmann-json3-dev libcli11-dev
  texlive-latex-base texlive-latex-recommended texlive-latex-extra poppler-utils gnuplot-nox
  # The PNG figures' font (src/physical/gnuplot.cpp; docs/figures/png-environment.txt).
  fonts-dejavu-core
  pybind11-dev python3-dev python3-numpy python3-pytest python3-sympy python3-matplotlib doctest-dev
  # The formula exports' round trip (ctest emit_formula_exports): Octave (254 MB
  # without recommends) evaluates the MATLAB files.
  octave
  # The libFuzzer targets (scripts/fuzz.sh, run by .ci/run): clang and its fuzzer runtime.
  clang-14 libclang-rt-14-dev
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} Debian packages are installed"
  exit 0
fi
echo "install-deps: installing ${#missing[@]} Debian packages: ${missing[*]}"
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
