#!/usr/bin/env bash
# Installs the Debian 12 packages srsplan needs, only those that are missing.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  ninja-build                       # the build tool (both cores busy across targets; make waits at each library)
  libeigen3-dev                     # linear algebra
  liburdfdom-dev liburdfdom-headers-dev libtinyxml2-dev  # URDF
  libassimp-dev                     # meshes (STL, OBJ, DAE)
  liborocos-kdl-dev libkdl-parser-dev  # the KDL baseline
  libnlopt-cxx-dev                  # SLSQP (the paper's optimisation problems, TRAC-IK)
  libompl-dev                       # constrained planning
  libfcl-dev                        # collision and distance queries
  libqhull-dev                      # convex hulls of the robot's links
  libbullet-dev                     # physics
  libyaml-cpp-dev                   # scenario files
  libcli11-dev                      # command line
  nlohmann-json3-dev                # JSON results (written and read back by tests)
  libgtest-dev libgmock-dev         # tests
  libbenchmark-dev                  # micro-benchmarks
  gnuplot-nox                       # plots
  libjs-three                       # three.js, inlined into report.html (the 3D replay)
  chromium                          # headless browser of the report's CTest (tests/report_browser_test.cpp)
  libpng-dev                        # that test decodes chromium's screenshot
  clang-14 libclang-rt-14-dev       # the fuzz targets: clang's libFuzzer and sanitizer runtimes (tools/fuzz.sh)
  pybind11-dev python3-dev          # the Python module (python/), built for Debian's /usr/bin/python3
  python3-numpy                     # its arrays
  python3-yaml                      # sweep files (python3 -m srsplan.sweep)
  python3-distributed python3-tqdm  # sweeps on Dask (local or a cluster), their progress bar
  python3-pytest                    # the module's tests (run by CTest)
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install_deps: installing ${missing[*]}"
sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -q
$sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
