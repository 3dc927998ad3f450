#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Installs exactly the Debian packages SSR-ZSON needs to build, test, benchmark and package.
# Idempotent: installs only what is missing and runs `apt-get update` only when an install fails
# for want of package lists (or, with --arm64, when the arm64 lists are missing).
#   --dev    adds tools used by the browser test (chromium) and by `make fuzz` (clang with
#            libFuzzer from libclang-rt-14-dev)
#   --arm64  adds the arm64 cross-build of the planner stack (make arm64-test): the cross compiler,
#            qemu-user, and the :arm64 libraries through Debian multiarch. This changes the system:
#            it registers the arm64 architecture with dpkg, and the :arm64 libraries must have the
#            same version as the host's, so apt may upgrade host packages such as libc6.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  cmake ninja-build ccache g++ pkg-config dpkg-dev file strace
  libeigen3-dev libembree-dev nlohmann-json3-dev libyaml-cpp-dev libcli11-dev
  libspdlog-dev libfmt-dev libcurl4-openssl-dev libcpp-httplib-dev libcairo2-dev
  libnanoflann-dev libtbb-dev libtinygltf-dev zlib1g-dev libboost-graph-dev libgtest-dev libgmock-dev libbenchmark-dev
  pybind11-dev python3-dev python3-pybind11 python3-numpy python3-pytest
  # scripts/count-room-layouts.py reads YAML.
  python3-yaml
  # The wheel (scripts/build-wheel.sh) with Debian's own tooling, and the venvs that test it.
  python3-build python3-setuptools python3-wheel python3-venv
  # ROS 1 (ros/, docs/ros.md): roscpp, message headers, generators, rosbag, the master and rospy
  # with its message modules for the `ros` tests; the tools docs/ros.md uses (roscore, roslaunch,
  # rostopic, rosbag, rviz).
  libroscpp-dev libstd-msgs-dev libgeometry-msgs-dev libsensor-msgs-dev libnav-msgs-dev
  libvisualization-msgs-dev librosbag-dev python3-genmsg python3-gencpp python3-genpy
  python3-rosmaster python3-rospy python3-std-msgs python3-geometry-msgs python3-sensor-msgs python3-nav-msgs
  python3-roslaunch python3-rostopic python3-rosbag rviz
  libgif-dev
  # Slurm 22.05 and munge: the single-node cluster of scripts/slurm-cluster.sh for the `slurm`
  # test and `ssrzson sweep` (docs/cluster.md).
  slurm-wlm slurmctld slurmd slurm-client munge
  # ROS 2 over DDS (ros/ros2, docs/ros2.md): Fast DDS and its IDL generator for the node and the
  # bridge, Cyclone DDS with idlc for the interoperability test client.
  libfastrtps-dev fastddsgen cyclonedds-dev cyclonedds-tools
)
# The planner stack's libraries for arm64 (core, mapping, reasoning, planning, their tests and
# benchmarks). Header-only packages of architecture `all` (nlohmann-json3-dev, libnanoflann-dev)
# serve both architectures. libyaml-cpp-dev is not Multi-Arch: same in Debian 12, so installing
# its :arm64 build would remove the host's; it is unpacked into build/arm64-deps instead.
arm64_packages=(
  crossbuild-essential-arm64 qemu-user
  libfmt-dev:arm64 libspdlog-dev:arm64 libcurl4-openssl-dev:arm64 libboost-dev:arm64
  libgtest-dev:arm64 libgmock-dev:arm64 libcpp-httplib-dev:arm64 libbenchmark-dev:arm64
  libyaml-cpp0.7:arm64
)
arm64_unpacked=(libyaml-cpp-dev:arm64 libyaml-cpp0.7:arm64)
arm64_dir=build/arm64-deps

arm64=0
for arg in "$@"; do
  case "$arg" in
    --dev) packages+=(chromium clang libclang-rt-14-dev) ;;
    --arm64) arm64=1; packages+=("${arm64_packages[@]}") ;;
    *) echo "install-deps: unknown option $arg (use --dev, --arm64)" >&2; exit 2 ;;
  esac
done

sudo=""
if [[ $(id -u) -ne 0 ]]; then sudo="sudo"; fi
as_root() {
  if [[ -n "$sudo" ]] && ! command -v sudo >/dev/null; then
    echo "install-deps: need root or sudo for: $*" >&2; exit 1
  fi
  $sudo "$@"
}
export DEBIAN_FRONTEND=noninteractive
apt_opts=(-q -o DPkg::Lock::Timeout=600)

if [[ $arm64 -eq 1 ]]; then
  if ! dpkg --print-foreign-architectures | grep -qx arm64; then
    echo "install-deps: registering the arm64 architecture with dpkg"
    as_root dpkg --add-architecture arm64
  fi
  if ! apt-cache show libfmt-dev:arm64 >/dev/null 2>&1; then
    as_root apt-get update "${apt_opts[@]}"
  fi
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [[ ${#missing[@]} -eq 0 ]]; then
  echo "install-deps: all ${#packages[@]} packages present"
else
  echo "install-deps: installing ${missing[*]}"
  if ! as_root apt-get install -y "${apt_opts[@]}" --no-install-recommends "${missing[@]}"; then
    echo "install-deps: refreshing package lists and retrying"
    as_root apt-get update "${apt_opts[@]}"
    as_root apt-get install -y "${apt_opts[@]}" --no-install-recommends "${missing[@]}"
  fi
fi

if [[ $arm64 -eq 1 ]]; then
  # Unpacked (not installed) arm64 packages, for the arm64 preset's CMAKE_PREFIX_PATH.
  stamp="$arm64_dir/.unpacked"
  want=$(for p in "${arm64_unpacked[@]}"; do apt-cache policy "$p" | awk -v p="$p" '/Candidate:/ {print p "=" $2}'; done)
  if [[ ! -f "$stamp" || "$(cat "$stamp")" != "$want" ]]; then
    echo "install-deps: unpacking ${arm64_unpacked[*]} into $arm64_dir"
    rm -rf "$arm64_dir" && mkdir -p "$arm64_dir/debs"
    (cd "$arm64_dir/debs" && apt-get download -q "${arm64_unpacked[@]}")
    for deb in "$arm64_dir"/debs/*.deb; do dpkg-deb -x "$deb" "$arm64_dir"; done
    echo "$want" > "$stamp"
  fi
fi
