#!/usr/bin/env bash
# Installs everything leosim's build, tests and benchmarks need, from Debian 12 packages only.
# Idempotent: apt-get skips what is already installed. Run as root.
set -euo pipefail

if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps.sh: must run as root (it calls apt-get)" >&2
  exit 2
fi

packages=(
  # toolchain
  build-essential cmake ninja-build pkg-config git
  # render (openimageio-tools: OpenImageIOConfig.cmake references its binaries)
  libembree-dev libopenimageio-dev openimageio-tools libopenexr-dev libtinygltf-dev libeigen3-dev libtbb-dev libsleef-dev
  # detect (ximgproc lives in contrib); libopenblas0-pthread keeps LibTorch off the reference BLAS
  libopencv-dev libopencv-contrib-dev libtorch-dev libopenblas0-pthread
  # sim, config, CLI, infrastructure
  libyaml-cpp-dev libcli11-dev librandom123-dev libspdlog-dev libfmt-dev nlohmann-json3-dev
  # event files; ROS 1 bags (ROS's bag library, the std_msgs it builds on, its C++ message generator,
  # and its Python reader for the tests that check leosim's bags with an independent implementation)
  libhdf5-dev zlib1g-dev libflatbuffers-dev flatbuffers-compiler liblz4-dev
  librosbag-storage-dev libstd-msgs-dev libsensor-msgs-dev libgeometry-msgs-dev libtf2-msgs-dev python3-gencpp python3-rosbag
  # the messages' Python classes and ROS's Python generator, for the test that writes a bag the bench's way
  python3-sensor-msgs python3-geometry-msgs python3-tf2-msgs python3-genpy
  # `leosim report`'s pages inline Chart.js; their test loads them in headless Chromium
  libjs-chart.js chromium
  # tests and benchmarks; slurm-wlm and munge for the single-host cluster of tests/slurm/ and `leosim slurm --submit`
  libgtest-dev libgmock-dev libbenchmark-dev slurm-wlm munge
  # the fuzz targets of tests/fuzz/ (libFuzzer, ASan, UBSan come with clang's runtime); clang-tidy
  # and clang-format-14 for tests/lint/ (function sizes, the code's format)
  clang-14 libclang-rt-14-dev clang-tidy-14 clang-format-14
)

export DEBIAN_FRONTEND=noninteractive
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps.sh: all ${#packages[@]} packages already installed"
  exit 0
fi
echo "install-deps.sh: installing ${#missing[@]} packages: ${missing[*]}"
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
