#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# CI step for the Debian packages (make package-test): installs each package of build/release
# with dpkg -i, uses it, and removes them all with dpkg -r (cmake/SsrPackage.cmake, docs/packaging.md):
#   libssrzson-planner-dev  alone first: find_package(ssrzson COMPONENTS planning) in /usr with the
#                           simulator's -dev packages hidden (tests/consumer/planner_only_test.sh),
#                           pkg-config ssrzson-planner
#   libssrzson-sim-dev      tests/consumer builds against /usr with COMPONENTS planning sim eval
#   ssrzson                 the installed ssrzson --version and ssrzson demo in an empty directory
#   ssrzson-ros             roslaunch ssrzson ssrzson.launch brings the node up; it takes an
#                           instruction (rostopic pub) and says so on ssr/status (rostopic echo)
#   ssrzson-ros2            ssrzson_ros2 and ssrzson_sim_ros2 from /usr/bin run a lockstep episode
#                           over Fast DDS on a domain of their own
#   python3-ssrzson         /usr/bin/python3 imports ssrzson from /usr and runs an episode
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$PWD
version=$(sed -nE 's/^project\(ssrzson VERSION ([0-9.]+).*/\1/p' CMakeLists.txt)
arch=$(dpkg --print-architecture)
packages=(libssrzson-planner-dev libssrzson-sim-dev ssrzson ssrzson-ros ssrzson-ros2 python3-ssrzson)
deb() { echo "$repo/build/release/${1}_${version}_${arch}.deb"; }
for p in "${packages[@]}"; do
  [[ -f "$(deb "$p")" ]] || { echo "check-deb: $(deb "$p") not found; run make package first" >&2; exit 2; }
done
sudo=""
if [[ $(id -u) -ne 0 ]]; then sudo="sudo"; fi

# dpkg has no lock timeout of its own: wait (up to 10 min) while another apt/dpkg holds the lock.
dpkg_locked() {
  local tries=0 log
  log=$(mktemp)
  until $sudo dpkg "$@" >"$log" 2>&1; do
    if ! grep -q 'lock' "$log" || (( ++tries > 120 )); then cat "$log" >&2; rm -f "$log"; return 1; fi
    sleep 5
  done
  cat "$log"; rm -f "$log"
}
fail() { echo "check-deb: $*" >&2; exit 1; }
holds() {  # holds PACKAGE FILE...: each file belongs to PACKAGE
  local p=$1; shift
  for f in "$@"; do dpkg -S "$f" 2>/dev/null | grep -q "^$p:" || fail "$p does not hold $f"; done
}
install_deb() {
  echo "== check-deb: $(deb "$1")"
  dpkg-deb --field "$(deb "$1")" Package Version Architecture Depends
  dpkg_locked -i "$(deb "$1")"
}

work=$(mktemp -d)
roslaunch_pid=""
cleanup() {
  [[ -n "$roslaunch_pid" ]] && kill "$roslaunch_pid" 2>/dev/null && wait "$roslaunch_pid" 2>/dev/null
  rm -rf "$work"
}
trap cleanup EXIT
status=0
(
  cd "$work"
  launcher=()
  if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi

  install_deb libssrzson-planner-dev
  holds libssrzson-planner-dev /usr/include/ssr/planning/policy.hpp /usr/lib/libssr_planning.a \
        /usr/lib/cmake/ssrzson/ssrzsonConfig.cmake /usr/lib/pkgconfig/ssrzson-planner.pc
  ! dpkg -L libssrzson-planner-dev | grep -qE 'libssr_(sim|eval)\.a|ssrzsonSimTargets|/bin/' ||
    fail "libssrzson-planner-dev holds simulator files"
  bash "$repo/tests/consumer/planner_only_test.sh" /usr "$repo" "$work/planner-only"
  c++ -std=c++20 -O1 "$repo/tests/consumer/step_ssr.cpp" $(pkg-config --cflags --libs ssrzson-planner) -o step_pc
  ./step_pc > /dev/null

  install_deb libssrzson-sim-dev
  holds libssrzson-sim-dev /usr/lib/libssr_sim.a /usr/lib/cmake/ssrzson/ssrzsonSimTargets.cmake
  cmake -S "$repo/tests/consumer" -B consumer -G Ninja -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" \
        -DSSR_CONSUMER_COMPONENTS="planning;sim;eval" > consumer.log
  cmake --build consumer >> consumer.log || { cat consumer.log; exit 1; }
  ./consumer/step_ssr

  install_deb ssrzson
  [[ "$(command -v ssrzson)" == /usr/bin/ssrzson ]] || fail "ssrzson is not /usr/bin/ssrzson"
  ssrzson --version
  ssrzson demo --out demo
  [[ -s demo/topdown.png ]] || fail "the installed demo wrote no topdown.png"
  holds ssrzson /usr/share/ssrzson/configs/ssr.yaml /usr/share/ssrzson/data/generator/priors.yaml \
        /usr/share/ssrzson/data/generator/room-object-facts.tsv /usr/share/doc/ssrzson/NOTICE

  install_deb ssrzson-ros
  holds ssrzson-ros /usr/lib/ssrzson/ssrzson_ros /usr/lib/ssrzson/ssrzson_sim_ros /usr/share/ssrzson/package.xml \
        /usr/share/ssrzson/launch/ssrzson.launch /usr/share/ssrzson/rviz/ssrzson.rviz /usr/bin/ssrzson_ros
  [[ "$(readlink -f /usr/bin/ssrzson_sim_ros)" == /usr/lib/ssrzson/ssrzson_sim_ros ]] ||
    fail "/usr/bin/ssrzson_sim_ros does not lead to /usr/lib/ssrzson/ssrzson_sim_ros"
  ssrzson_sim_ros --help > /dev/null
  port=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
  export ROS_MASTER_URI=http://127.0.0.1:$port ROS_HOME=$work/ros-home
  unset ROS_PACKAGE_PATH
  roslaunch ssrzson ssrzson.launch > roslaunch.log 2>&1 &   # starts its own master on $port
  roslaunch_pid=$!
  # The node answers an instruction on ssr/status (latched); the first tries may come before the
  # master and the node are up.
  for _ in $(seq 12); do
    timeout 10 rostopic pub -1 /ssr/instruction std_msgs/String "data: 'Help me find the sofa'" > /dev/null 2>&1 || true
    timeout 5 rostopic echo -n 1 /ssr/status > status.log 2>&1 && break
    sleep 1
  done
  grep -q "new instruction" status.log ||
    { cat roslaunch.log status.log; fail "roslaunch ssrzson ssrzson.launch: the node did not take an instruction"; }
  kill "$roslaunch_pid"; wait "$roslaunch_pid" || true; roslaunch_pid=""
  echo "check-deb: roslaunch ssrzson ssrzson.launch: $(head -1 status.log | cut -c1-100)"

  install_deb ssrzson-ros2
  holds ssrzson-ros2 /usr/bin/ssrzson_ros2 /usr/bin/ssrzson_sim_ros2
  export ROS_DOMAIN_ID=$(( 100 + $$ % 100 ))
  ssrzson_ros2 --ros-args -p lockstep:=true -p scan_qos:=default > ros2-node.log 2>&1 &
  ros2_pid=$!
  timeout 120 ssrzson_sim_ros2 --scene "$repo/tests/data/scenes/two_rooms.json" --instruction "Where is the refrigerator?" \
      --start 1.0,5.5,0.3 --seed 3 --max-steps 10 --lockstep > ros2-episode.log 2>&1 ||
    { kill "$ros2_pid" 2>/dev/null || true; cat ros2-node.log ros2-episode.log; fail "ssrzson_sim_ros2 --lockstep with ssrzson_ros2 failed"; }
  kill -INT "$ros2_pid" 2>/dev/null || true; wait "$ros2_pid" || true
  grep -q "^outcome:" ros2-episode.log || { cat ros2-episode.log; fail "ssrzson_sim_ros2 printed no outcome"; }
  echo "check-deb: ssrzson_sim_ros2 + ssrzson_ros2: $(grep '^outcome:' ros2-episode.log | cut -c1-80)"

  install_deb python3-ssrzson
  holds python3-ssrzson /usr/lib/python3/dist-packages/ssrzson/__init__.py /usr/lib/python3/dist-packages/ssrzson/_version.py
  env -u PYTHONPATH /usr/bin/python3 -c "
import ssrzson
assert ssrzson.__file__ == '/usr/lib/python3/dist-packages/ssrzson/__init__.py', ssrzson.__file__
assert ssrzson.__version__ == '$version', ssrzson.__version__
print('check-deb: python3 -c import ssrzson:', ssrzson.__version__)"
  env -u PYTHONPATH /usr/bin/python3 "$repo/python/examples/episode.py" > episode.log
  grep -q "cycles;" episode.log || { cat episode.log; fail "python/examples/episode.py printed no result"; }
) || status=1
for ((i = ${#packages[@]} - 1; i >= 0; i--)); do
  if dpkg-query -W -f='${Status}' "${packages[i]}" 2>/dev/null | grep -q "install ok installed"; then
    dpkg_locked -r "${packages[i]}" > /dev/null
  fi
  if dpkg-query -W -f='${Status}' "${packages[i]}" 2>/dev/null | grep -q "install ok installed"; then
    echo "check-deb: ${packages[i]} still installed after dpkg -r" >&2; status=1
  fi
done
[[ $status -eq 0 ]] && echo "check-deb: ${packages[*]}: installed, used, removed: ok"
exit $status
