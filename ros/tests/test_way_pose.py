#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""A robot whose point cloud covers 180 deg ahead (a front lidar): ssrzson_ros picks viewpoints
for one heading and publishes them on way_pose, a geometry_msgs/PoseStamped whose position is where
the path ends and whose orientation is the yaw to face there. A 360 deg lidar robot has no heading
to face and publishes none. Both nodes run side by side, each in its own namespace, on the same
room."""
import math
import os
import time

import rostest_support as rt
import room_scene

ROBOT = (2.0, 2.5)
LIDAR_Z = 0.5
NODES = {"front": ["_lidar_fov_deg:=180"], "lidar": []}


def main():
    with rt.Master():
        nodes = [rt.Process([os.environ["SSR_ROS_NODE"], "__name:=ssrzson_ros", "__ns:=" + ns] + args)
                 for ns, args in NODES.items()]
        import rospy
        from geometry_msgs.msg import PoseStamped
        from nav_msgs.msg import Odometry
        from std_msgs.msg import String

        rospy.init_node("foreign_client", anonymous=True, disable_signals=True)
        pubs, poses = {}, {}
        for ns in NODES:
            pubs[ns] = (rospy.Publisher("/%s/state_estimation_at_scan" % ns, Odometry, queue_size=5),
                        rospy.Publisher("/%s/registered_scan" % ns, room_scene.PointCloud2, queue_size=5),
                        rospy.Publisher("/%s/ssr/instruction" % ns, String, queue_size=1, latch=True))
            poses[ns] = []
            rospy.Subscriber("/%s/way_pose" % ns, PoseStamped, poses[ns].append)
        connected = lambda: all(p.get_num_connections() > 0 for trio in pubs.values() for p in trio)
        alive = lambda: all(n.alive() for n in nodes)
        if not rt.wait_for(lambda: connected() or not alive(), 60) or not alive():
            rt.fail("ssrzson_ros did not subscribe", *nodes)
        for _, _, instruction_pub in pubs.values():
            instruction_pub.publish(String("Help me find the toilet"))
        odom = room_scene.odometry(ROBOT, LIDAR_Z)
        start = time.time()
        while time.time() - start < 4.0:
            stamp = rospy.Time.now()
            odom.header.stamp = stamp
            for odom_pub, scan_pub, _ in pubs.values():
                odom_pub.publish(odom)
                scan_pub.publish(room_scene.room_cloud("map", stamp))
            time.sleep(0.2)
        if not alive():
            rt.fail("ssrzson_ros exited", *nodes)
        if not poses["front"]:
            rt.fail("no way_pose within 4 s from the front-lidar robot", *nodes)
        p = poses["front"][0]
        q = p.pose.orientation
        yaw = math.atan2(2 * q.w * q.z, 1 - 2 * q.z * q.z)
        print("first way_pose (%.2f, %.2f) yaw %.0f deg in frame %s; %d in all"
              % (p.pose.position.x, p.pose.position.y, math.degrees(yaw), p.header.frame_id, len(poses["front"])))
        if p.header.frame_id != "map":
            rt.fail("way_pose frame %r, expected map" % p.header.frame_id, *nodes)
        if abs(q.x) > 1e-9 or abs(q.y) > 1e-9 or abs(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w - 1) > 1e-9:
            rt.fail("way_pose orientation is not a unit rotation about z: %s" % q, *nodes)
        if not room_scene.inside_map(p.pose.position.x, p.pose.position.y):
            rt.fail("way_pose (%.2f, %.2f) is outside the mapped area" % (p.pose.position.x, p.pose.position.y), *nodes)
        if poses["lidar"]:
            rt.fail("%d way_pose from the 360 deg lidar robot, expected none" % len(poses["lidar"]), *nodes)
        rospy.signal_shutdown("done")
        for n in nodes:
            if n.stop() not in (0, -2):
                rt.fail("%s exited with %s" % (n.args[0], n.process.returncode), *nodes)
    print("2 passed, 0 failed")


if __name__ == "__main__":
    main()
