#!/usr/bin/env bash
# Installs the Debian packages heptaplan needs, and only those that are missing.
set -euo pipefail
packages=(cmake g++ make libeigen3-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
          libgtest-dev libgmock-dev libbenchmark-dev
          libpagmo-dev libtbb-dev  # the path search's optimizers; parallel lanes
          libnlopt-dev           # local solvers on exact gradients (L-BFGS, SLSQP): the structured path search, objective: time
          libboost-dev           # Boost.Geometry (headers): the R-tree of the broad phase
          libompl-dev            # bench/ompl: the OMPL baseline (RRTConnect) heptaplan is compared with
          python3 python3-yaml   # python: the independent checker, tools/check_result.py
          pybind11-dev python3-pybind11 python3-dev python3-numpy  # the Python module (python/)
          python3-pytest python3-matplotlib python3-distributed   # its tests, heptaplan.plot, heptaplan.study
          pkg-config libcairo2-dev libfontconfig-dev fonts-dejavu-core  # PNG figures (cairo)
          chromium               # tests only: report.html played in a headless browser
          clang libfuzzer-14-dev libclang-rt-14-dev)  # `make fuzz` (libFuzzer, clang's sanitizers)
# `make` runs this every time, so the check is one dpkg-query for all packages (~20 ms; one per
# package took ~0.3 s) and apt-get runs only when something is missing.
command -v dpkg-query >/dev/null || { echo "not Debian: install the equivalents of: ${packages[*]}"; exit 0; }
installed=" $(dpkg-query -W -f='${Package}:${db:Status-Abbrev} ' "${packages[@]}" 2>/dev/null || true) "
missing=()
for p in "${packages[@]}"; do
  [[ $installed == *" $p:ii "* ]] || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "installing missing packages: ${missing[*]}"
sudo=""; [ "$(id -u)" -eq 0 ] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
