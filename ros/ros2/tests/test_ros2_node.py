#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""ssrzson_ros2 (Fast DDS) against the Cyclone DDS client (cyclone_client.cpp), on a ROS_DOMAIN_ID
of its own so parallel tests and other ROS 2 systems on the machine do not see each other.
  interop    a /way_point within 3 s of the first scan
  malformed  every malformed sample counted on /ssr/status, the node still running and planning
  way_pose   a 180 deg sensor (lidar_fov_deg:=180): a /way_pose, a rotation about z in the map frame
  latency N  (not a ctest) prints the node's added latency in lockstep
The node must exit cleanly on SIGINT afterwards."""
import os
import signal
import subprocess
import sys
import tempfile

import ros2_env

def main():
    mode = sys.argv[1]
    env, profile = ros2_env.private_domain()
    params = ["-p", "cycle_hz:=5"]
    if mode == "malformed":
        params += ["-p", "scan_qos:=default"]  # the 10 MB cloud is sent reliably
    if mode == "way_pose":
        params += ["-p", "lidar_fov_deg:=180"]
    if mode == "latency":
        params = ["-p", "lockstep:=true"]
    with tempfile.TemporaryFile() as log:
        node = subprocess.Popen([os.environ["SSR_ROS2_NODE"], "--ros-args"] + params, stdout=log, stderr=log,
                                env=env)
        client = subprocess.run([os.environ["SSR_ROS2_CLIENT"]] + sys.argv[1:], env=env, timeout=240)
        alive = node.poll() is None
        if alive:
            node.send_signal(signal.SIGINT)
            try:
                node.wait(timeout=20)
            except subprocess.TimeoutExpired:
                node.kill()
                node.wait()
        log.seek(0)
        output = log.read().decode(errors="replace")
        problems = []
        if client.returncode != 0:
            problems.append("the Cyclone DDS client failed (%d)" % client.returncode)
        if not alive:
            problems.append("ssrzson_ros2 died during the test (exit %s)" % node.returncode)
        elif node.returncode != 0:
            problems.append("ssrzson_ros2 did not exit cleanly on SIGINT (%s)" % node.returncode)
        if mode == "malformed" and "dropped" not in output:
            problems.append("ssrzson_ros2 never warned about what it dropped")
        if problems:
            print("FAIL: " + "; ".join(problems) + "\n---- ssrzson_ros2 output ----\n" + output[-6000:], file=sys.stderr)
            sys.exit(1)
        print(output[-1500:])
    os.unlink(profile)
    print("1 passed, 0 failed")


if __name__ == "__main__":
    main()
