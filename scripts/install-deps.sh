#!/usr/bin/env bash
# Installs the Debian packages DryCell needs, only those that are missing.
# Called by `make test`, `make validate` and `make bench`; safe to run again.
set -euo pipefail
pkgs=(cmake g++ make libeigen3-dev libfccp-dev libtomlplusplus-dev libcli11-dev
      libgtest-dev libbenchmark-dev nlohmann-json3-dev gnuplot-nox poppler-utils git)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
