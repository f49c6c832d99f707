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
  texlive-latex-base texlive-latex-recommended texlive-latex-extra poppler-utils gnuplot-nox >/dev/null
