#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""A lockstep ROS episode (ssrzson_sim_ros --lockstep + ssrzson_ros _lockstep:=true) equals
`ssrzson run` for the same scene, seed and planner: the same outcome block and the same
trajectory.json, step by step and bit for bit (timings aside). With `narrow`, the point cloud
comes from the 87 deg camera, so the robot also turns to the headings of /ssr/command."""
import os
import shutil
import sys

import lockstep_episode as le
import rostest_support as rt


def main():
    narrow = sys.argv[1:] == ["narrow"]
    work = le.temp_dir()
    try:
        cli_text = le.cli_run(os.path.join(work, "cli"), le.NARROW_RUN if narrow else ())
        with rt.Master():
            bridge, node = le.ros_run(os.path.join(work, "ros"), le.NARROW_RUN if narrow else (),
                                      node_params=le.NARROW_SENSOR if narrow else None)
            ros_text = bridge.stdout()
            node.stop()
        print("ssrzson run:\n" + cli_text + "\nssrzson_sim_ros --lockstep:\n" + ros_text)
        cli_lines, ros_lines = le.outcome_lines(cli_text), le.outcome_lines(ros_text)
        if cli_lines != ros_lines:
            rt.fail("outcome differs:\n%s\nvs\n%s" % ("\n".join(cli_lines), "\n".join(ros_lines)))
        a = le.comparable(os.path.join(work, "cli", "trajectory.json"))
        b = le.comparable(os.path.join(work, "ros", "trajectory.json"))
        if len(a["steps"]) < 5:
            rt.fail("the episode is too short to mean anything (%d steps)" % len(a["steps"]))
        if narrow and le.heading_turns(a) == 0:
            rt.fail("no step turned to a heading: the narrow case no longer tests headings")
        for i, (sa, sb) in enumerate(zip(a["steps"], b["steps"])):
            if sa != sb:
                rt.fail("step %d differs:\n run: %s\n ros: %s" % (i, sa, sb))
        if a != b:
            rt.fail("trajectory.json differs (final pose or metrics):\n%s\n%s" % (
                {k: a[k] for k in ("final_pose", "metrics", "termination")},
                {k: b[k] for k in ("final_pose", "metrics", "termination")}))
        print("%d steps identical, final pose %s" % (len(a["steps"]), a["final_pose"]))
    finally:
        shutil.rmtree(work, ignore_errors=True)
    print("1 passed, 0 failed")


if __name__ == "__main__":
    main()
