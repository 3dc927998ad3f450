# SPDX-License-Identifier: Apache-2.0
"""One lockstep episode over ROS (ssrzson_sim_ros + ssrzson_ros) and the same episode with
`ssrzson run`, for the lockstep and bag-replay tests."""
import json
import os
import subprocess
import tempfile

import rostest_support as rt

SCENE = os.path.join(os.environ.get("SSR_SOURCE_DIR", "."), "tests/data/scenes/two_rooms.json")
EPISODE = ["--scene", SCENE, "--instruction", "Where is the refrigerator?", "--start", "1.0,5.5,0.3", "--seed", "3",
           "--max-steps", "40"]
PLANNER = "ssr"
# The narrow case: the 87 deg, 10 m depth camera as the point cloud sensor, so the planner gives
# headings (Command::heading) that the robot must turn to; the node is told the same sensor.
NARROW_RUN = ["--set", "lidar.enabled=false", "--set", "camera.point_cloud=true"]
NARROW_SENSOR = {"lidar_fov_deg": 87, "lidar_range": 10}


def heading_turns(trajectory):
    """Steps that turned to a viewpoint's heading."""
    return sum(1 for step in trajectory["steps"] if step["reason"].startswith("face the viewpoint's heading"))


def outcome_lines(text):
    """The outcome block without wall-clock numbers and file notices."""
    return [line for line in text.splitlines()
            if line and not line.startswith("planning ms:") and not line.startswith("wrote ")]


def comparable(trajectory_file):
    """trajectory.json without timings."""
    with open(trajectory_file, encoding="utf-8") as f:
        t = json.load(f)
    t["metrics"].pop("planning_ms", None)
    for step in t["steps"]:
        step.pop("planner_ms", None)
    return t


def cli_run(out_dir, extra=()):
    result = subprocess.run([os.environ["SSR_CLI"], "run", "--planner", PLANNER, "--figures-every", "0", "--out",
                             out_dir] + EPISODE + list(extra), capture_output=True, text=True, timeout=120)
    if result.returncode != 0:
        raise RuntimeError("ssrzson run failed:\n" + result.stderr)
    return result.stdout


def ros_run(out_dir, extra_bridge_args=(), ready=lambda: True, node_params=None):
    """Node + bridge on the current master; the bridge starts once `ready()` (or after 10 s).
    `node_params` are more private parameters of the node. Returns the finished bridge and the
    still-running node."""
    params = ["_%s:=%s" % kv for kv in (node_params or {}).items()]
    node = rt.Process([os.environ["SSR_ROS_NODE"], "__name:=ssrzson_ros", "_lockstep:=true", "_planner:=" + PLANNER]
                      + params)
    rt.wait_for(ready, 10)
    bridge = rt.Process([os.environ["SSR_SIM_ROS"], "--lockstep", "--out", out_dir] + EPISODE + list(extra_bridge_args))
    try:
        bridge.process.wait(timeout=120)
    except subprocess.TimeoutExpired:
        bridge.stop()
        rt.fail("ssrzson_sim_ros did not finish", bridge, node)
    if bridge.process.returncode != 0:
        rt.fail("ssrzson_sim_ros exited with %d" % bridge.process.returncode, bridge, node)
    if not node.alive():
        rt.fail("ssrzson_ros died", node)
    return bridge, node


def temp_dir():
    return tempfile.mkdtemp(prefix="ssr-lockstep-")
