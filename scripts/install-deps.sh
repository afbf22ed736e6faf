#!/usr/bin/env bash
# Installs every Debian package carrot needs to build, test and plot. Safe to re-run:
# only missing packages are fetched. Needs root (or sudo) on Debian 12.
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build ccache pkg-config
  libeigen3-dev            # linear algebra
  libalglib-dev            # QP solver (minqp) for the linear MPC
  coinor-libipopt-dev      # NLP solver: reference QP timing, nonlinear MPC
  libompl-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  libyaml-cpp-dev          # scenario and parameter files
  libcli11-dev             # command line
  libspdlog-dev libfmt-dev # logging
  nlohmann-json3-dev       # JSON output
  libgtest-dev libgmock-dev libbenchmark-dev
  libopenblas0-pthread     # fast BLAS for Eigen users and LibTorch
  libhdf5-dev              # demonstration datasets (HDF5, C++ API)
  libtorch-dev             # the learned subgoal policy (LibTorch 1.13)
  libmujoco-dev libqhull-dev  # the full-body walker (MuJoCo 2.2; its CMake config names qhull's headers)
  libosmesa6-dev liblodepng-dev  # offscreen frames of the full-body walker (software GL, PNG)
  python3-matplotlib       # figures (scripts/carrot_plot.py, compiled into carrot)
  python3-pil              # GIF animations of MuJoCo frames (carrot plot frames DIR --out F.gif)
  python3-markdown         # tables of report.html
  pybind11-dev python3-dev python3-numpy  # the Python module (docs/python.md)
  python3-yaml             # scenario dicts from Python
  python3-h5py             # reading demonstration files (examples/demo_coverage.py, docs/dataset.md)
  python3-torch python3-onnx  # carrot export (TorchScript check, ONNX exporter and checker)
  zlib1g-dev               # compressed episode data in carrot view's pages
  nodejs chromium          # the viewer: bundled with npm + esbuild, tested in headless Chromium
  clang-14 libclang-rt-14-dev llvm-14  # libFuzzer harnesses (scripts/fuzz.sh): compiler, fuzzer runtime, llvm-symbolizer
)
# npm comes with some nodejs builds and is Debian's own package otherwise.
command -v npm >/dev/null 2>&1 || PACKAGES+=(npm)

missing=()
for package in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" \
    || missing+=("$package")
done

if ((${#missing[@]} == 0)); then
  echo "carrot: all ${#PACKAGES[@]} packages already installed"
  exit 0
fi

SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
echo "carrot: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
