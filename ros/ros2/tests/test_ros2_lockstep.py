#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""A lockstep episode over ROS 2 (ssrzson_sim_ros2 --lockstep + ssrzson_ros2 -p lockstep:=true, on
Fast DDS) equals `ssrzson run` for the same scene, seed and planner: the same outcome block and the
same trajectory.json, step by step (timings aside), as the ROS 1 bridge's test (lockstep_episode.py)."""
import os
import shutil
import signal
import subprocess
import sys
import tempfile

import ros2_env

sys.path.insert(0, os.path.join(os.environ["SSR_SOURCE_DIR"], "ros", "tests"))
import lockstep_episode as le  # noqa: E402  (the episode and comparisons of the ROS 1 test)

STEP_PERIOD_S = 0.5  # the simulator's default step period (eval/run_options.hpp)
# ROS 2's vision_msgs/Detection3D has no source cloud, so the node cannot know a detection's pixel
# support (it does not down-weight any, node_inputs.hpp, nor judge its size by it); `ssrzson run` is
# told the same: no small-object weight, and a frame so large that no object fills it.
NO_SUPPORT = ["small_weight=1", "frame_pixels=1000000000"]


def fail(message, *logs):
    for name, text in logs:
        message += "\n---- %s ----\n%s" % (name, text[-4000:])
    print("FAIL: " + message, file=sys.stderr)
    sys.exit(1)


def main():
    env, profile = ros2_env.private_domain()
    work = tempfile.mkdtemp(prefix="ssr-ros2-lockstep-")
    max_steps = int(le.EPISODE[le.EPISODE.index("--max-steps") + 1])
    try:
        cli_text = le.cli_run(os.path.join(work, "cli"), ["--set"] + ["%s.%s" % (le.PLANNER, s) for s in NO_SUPPORT])
        with tempfile.TemporaryFile() as node_log:
            # The budget `ssrzson run` tells its planner (the bridge cannot set a ROS 2 node's parameters).
            node = subprocess.Popen([os.environ["SSR_ROS2_NODE"], "--ros-args", "-p", "lockstep:=true",
                                     "-p", "planner:=" + le.PLANNER, "-p", "scan_qos:=default",
                                     "-p", "set:=[%s]" % ",".join(NO_SUPPORT),
                                     "-p", "budget_cycles:=%d" % max_steps,
                                     "-p", "budget_seconds:=%g" % (max_steps * STEP_PERIOD_S)],
                                    stdout=node_log, stderr=node_log, env=env)
            bridge = subprocess.run([os.environ["SSR_SIM_ROS2"], "--lockstep", "--out", os.path.join(work, "ros")]
                                    + le.EPISODE, capture_output=True, text=True, env=env, timeout=240)
            alive = node.poll() is None
            if alive:
                node.send_signal(signal.SIGINT)
                node.wait(timeout=20)
            node_log.seek(0)
            node_text = node_log.read().decode(errors="replace")
        logs = [("ssrzson_sim_ros2", bridge.stdout + bridge.stderr), ("ssrzson_ros2", node_text)]
        if bridge.returncode != 0:
            fail("ssrzson_sim_ros2 exited with %d" % bridge.returncode, *logs)
        if not alive:
            fail("ssrzson_ros2 died during the episode", *logs)
        print("ssrzson run:\n" + cli_text + "\nssrzson_sim_ros2 --lockstep:\n" + bridge.stdout)
        a = le.comparable(os.path.join(work, "cli", "trajectory.json"))
        b = le.comparable(os.path.join(work, "ros", "trajectory.json"))
        if len(a["steps"]) < 5:
            fail("the episode is too short to mean anything (%d steps)" % len(a["steps"]))
        for i, (sa, sb) in enumerate(zip(a["steps"], b["steps"])):
            if sa != sb:
                fail("step %d differs:\n run: %s\n ros2: %s" % (i, sa, sb), *logs)
        cli_lines, ros_lines = le.outcome_lines(cli_text), le.outcome_lines(bridge.stdout)
        if cli_lines != ros_lines:
            fail("outcome differs:\n%s\nvs\n%s" % ("\n".join(cli_lines), "\n".join(ros_lines)), *logs)
        if a != b:
            fail("trajectory.json differs (final pose or metrics):\n%s\n%s" % (
                {k: a[k] for k in ("final_pose", "metrics", "termination")},
                {k: b[k] for k in ("final_pose", "metrics", "termination")}), *logs)
        print("%d steps identical, final pose %s" % (len(a["steps"]), a["final_pose"]))
    finally:
        shutil.rmtree(work, ignore_errors=True)
        os.unlink(profile)
    print("1 passed, 0 failed")


if __name__ == "__main__":
    main()
