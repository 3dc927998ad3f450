#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""Done-when test of issue 13: a rospy client publishes odometry, the scan of a room with an open
door and an instruction to a fresh ssrzson_ros; within 3 s a /way_point arrives that lies inside
the mapped area, in free space, in line of sight of the robot."""
import os
import time

import rostest_support as rt
import room_scene

ROBOT = (2.0, 2.5)
LIDAR_Z = 0.5


def main():
    with rt.Master():
        node = rt.Process([os.environ["SSR_ROS_NODE"], "__name:=ssrzson_ros"])
        import rospy
        from geometry_msgs.msg import PointStamped
        from nav_msgs.msg import Odometry
        from std_msgs.msg import String

        rospy.init_node("foreign_client", anonymous=True, disable_signals=True)
        odom_pub = rospy.Publisher("/state_estimation_at_scan", Odometry, queue_size=5)
        scan_pub = rospy.Publisher("/registered_scan", room_scene.PointCloud2, queue_size=5)
        instruction_pub = rospy.Publisher("/ssr/instruction", String, queue_size=1, latch=True)
        way_points = []
        rospy.Subscriber("/way_point", PointStamped, way_points.append)
        connected = lambda: all(p.get_num_connections() > 0 for p in (odom_pub, scan_pub, instruction_pub))
        if not rt.wait_for(lambda: connected() or not node.alive(), 60) or not node.alive():
            rt.fail("ssrzson_ros did not subscribe", node)

        start = time.time()
        instruction_pub.publish(String("Help me find the toilet"))
        odom = room_scene.odometry(ROBOT, LIDAR_Z)
        moved = lambda: [w for w in way_points if abs(w.point.x - ROBOT[0]) + abs(w.point.y - ROBOT[1]) > 0.05]
        while not moved() and time.time() - start < 3.0:
            stamp = rospy.Time.now()
            odom.header.stamp = stamp
            odom_pub.publish(odom)
            scan_pub.publish(room_scene.room_cloud("map", stamp))
            time.sleep(0.2)
        elapsed = time.time() - start
        if not moved():
            rt.fail("no /way_point away from the robot within 3 s (%d at the robot)" % len(way_points), node)
        wp = moved()[0]
        x, y = wp.point.x, wp.point.y
        print("first /way_point (%.2f, %.2f) in frame %s after %.2f s" % (x, y, wp.header.frame_id, elapsed))
        if wp.header.frame_id != "map":
            rt.fail("/way_point frame %r, expected map" % wp.header.frame_id, node)
        if not room_scene.inside_map(x, y):
            rt.fail("/way_point (%.2f, %.2f) is outside the mapped area" % (x, y), node)
        if room_scene.clearance(x, y) < 0.25:
            rt.fail("/way_point (%.2f, %.2f) is within 0.25 m of a wall" % (x, y), node)
        if not room_scene.line_of_sight(ROBOT, (x, y)):
            rt.fail("the straight line to /way_point (%.2f, %.2f) crosses a wall" % (x, y), node)
        rt.finish(rospy, node)
    print("1 passed, 0 failed")


if __name__ == "__main__":
    main()
