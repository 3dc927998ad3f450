#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""ssrzson_ros fails safe. With a rospy robot in the room of room_scene.py:
  - a cancelled (empty) or unusable instruction: a /way_point at the robot at once, and the reason
    on ssr/status;
  - a 1 km odometry jump (beyond the map's size limit): refused with a warning, the node keeps
    running and plans again around the new pose;
  - ~geofence_radius (0.2 m): no /way_point leaves the circle, although the planner would go farther;
  - /terrain_map: a ring of untraversable terrain 0.8 m around the robot keeps every /way_point
    inside it, where the same room without it gives way points beyond 1.0 m."""
import math
import os
import time

import rostest_support as rt
import room_scene

ROBOT = (2.0, 2.5)


class Robot:
    def __init__(self, rospy, node):
        from geometry_msgs.msg import PointStamped
        from nav_msgs.msg import Odometry
        from std_msgs.msg import String
        self.rospy, self.node, self.Odometry, self.String = rospy, node, Odometry, String
        self.odom_pub = rospy.Publisher("/state_estimation_at_scan", Odometry, queue_size=5)
        self.scan_pub = rospy.Publisher("/registered_scan", room_scene.PointCloud2, queue_size=5)
        self.terrain_pub = rospy.Publisher("/terrain_map", room_scene.PointCloud2, queue_size=1)
        self.instruction_pub = rospy.Publisher("/ssr/instruction", String, queue_size=5)
        self.way_points, self.statuses = [], []
        rospy.Subscriber("/way_point", PointStamped, self.way_points.append)
        rospy.Subscriber("/ssr/status", String, lambda m: self.statuses.append(m.data))
        pubs = (self.odom_pub, self.scan_pub, self.terrain_pub, self.instruction_pub)
        if not rt.wait_for(lambda: all(p.get_num_connections() > 0 for p in pubs) or not node.alive(), 60):
            rt.fail("ssrzson_ros did not subscribe", node)

    def step(self, at=ROBOT, shift=(0.0, 0.0)):
        m = self.Odometry()
        m.header.frame_id = "map"
        m.header.stamp = self.rospy.Time.now()
        m.pose.pose.position.x, m.pose.pose.position.y, m.pose.pose.position.z = at[0], at[1], 0.5
        m.pose.pose.orientation.w = 1.0
        self.odom_pub.publish(m)
        self.scan_pub.publish(room_scene.room_cloud("map", m.header.stamp, shift))
        if not self.node.alive():
            rt.fail("ssrzson_ros died", self.node)

    def drive(self, seconds, **step):
        """Keeps odometry and scans coming for `seconds`; returns the way points received meanwhile."""
        first = len(self.way_points)
        end = time.time() + seconds
        while time.time() < end:
            self.step(**step)
            time.sleep(0.2)
        return self.way_points[first:]

    def wait_status(self, text, timeout=30, first=None, **step):
        """The first status since index `first` (default: now) that contains `text`."""
        first = len(self.statuses) if first is None else first
        end = time.time() + timeout
        while time.time() < end:
            if any(text in s for s in self.statuses[first:]):
                return [s for s in self.statuses[first:] if text in s][0]
            self.step(**step)
            time.sleep(0.2)
        rt.fail("ssr/status never said %r (last: %r)" % (text, self.statuses[-1:]), self.node)

    def instruct(self, text):
        self.instruction_pub.publish(self.String(text))


def distance(w, p):
    return math.hypot(w.point.x - p[0], w.point.y - p[1])


def ring_cloud(centre, radius, intensity):
    """TARE's terrain map layout: float32 x, y, z, intensity."""
    import struct
    from sensor_msgs.msg import PointCloud2, PointField
    pts = [(centre[0] + radius * math.cos(a / 100.0 * 2 * math.pi), centre[1] + radius * math.sin(a / 100.0 * 2 * math.pi),
            0.0, intensity) for a in range(100)]
    msg = PointCloud2()
    msg.header.frame_id = "map"
    msg.height, msg.width = 1, len(pts)
    msg.fields = [PointField(n, 4 * i, PointField.FLOAT32, 1) for i, n in enumerate(("x", "y", "z", "intensity"))]
    msg.point_step, msg.row_step, msg.is_dense = 16, 16 * len(pts), True
    msg.data = b"".join(struct.pack("<ffff", *p) for p in pts)
    return msg


def hold_jump_and_terrain(rospy):
    node = rt.Process([os.environ["SSR_ROS_NODE"], "__name:=ssrzson_ros", "_cycle_hz:=5"])
    robot = Robot(rospy, node)
    robot.instruct("Help me find the toilet")
    if not any(distance(w, ROBOT) > 1.0 for w in robot.drive(4)):
        rt.fail("no /way_point beyond 1.0 m in the open room (the terrain check below would prove nothing)", node)

    for instruction, reason in (("", "instruction cancelled"), ("qwertyuiop", "instruction names no known object")):
        robot.drive(1)
        first, first_status = len(robot.way_points), len(robot.statuses)
        robot.instruct(instruction)
        status = robot.wait_status(reason, first=first_status)
        held = robot.way_points[first:]
        if not held or any(distance(w, ROBOT) > 1e-6 for w in held):
            rt.fail("after %r: way points %r, expected all at the robot" %
                    (instruction, [(w.point.x, w.point.y) for w in held]), node)
        if "holding position" not in status:
            rt.fail("ssr/status does not say the robot holds: %r" % status, node)
        print("held after %r: %s" % (instruction, status))

    robot.instruct("Help me find the toilet")
    robot.drive(1)
    far = (ROBOT[0] + 1000.0, ROBOT[1] + 1000.0)
    status = robot.wait_status("refused_pose", at=far, shift=(1000.0, 1000.0))
    print("after a 1 km jump: " + status)
    moved = [w for w in robot.drive(4, at=far, shift=(1000.0, 1000.0)) if distance(w, far) < 10]
    if not moved:
        rt.fail("no /way_point near the robot after the jump", node)

    robot.instruct("Help me find the toilet")  # a fresh map
    ring = ring_cloud(ROBOT, 0.8, 1.0)
    first = len(robot.way_points)
    end = time.time() + 5
    while time.time() < end:
        robot.terrain_pub.publish(ring)
        robot.step()
        time.sleep(0.2)
    # A way point of the jump above can still arrive after `first` on a loaded machine: it lies at
    # the far pose, not at this one.
    inside = [w for w in robot.way_points[first:] if distance(w, far) > 10.0]
    if not inside:
        rt.fail("no /way_point with the terrain ring", node)
    worst = max(distance(w, ROBOT) for w in inside)
    if worst > 0.8:
        rt.fail("a /way_point %.2f m from the robot crossed the untraversable ring (0.8 m)" % worst, node)
    print("terrain ring: %d way points, farthest %.2f m" % (len(inside), worst))
    if node.stop() not in (0, -2):
        rt.fail("ssrzson_ros exited with %s" % node.process.returncode, node)


def geofence(rospy):
    # roscpp reads only scalars from `_name:=value`; a list goes on the parameter server.
    rospy.set_param("/ssrzson_ros/geofence_centre", [2.0, 2.5])
    # 0.2 m: well inside the lookahead distance, so the planner's way points must be clipped.
    node = rt.Process([os.environ["SSR_ROS_NODE"], "__name:=ssrzson_ros", "_cycle_hz:=5", "_geofence_radius:=0.2"])
    robot = Robot(rospy, node)
    robot.instruct("Help me find the toilet")
    got = robot.drive(5)
    if not got:
        rt.fail("no /way_point inside the geofence", node)
    worst = max(distance(w, ROBOT) for w in got)
    if worst > 0.2 + 1e-9:
        rt.fail("a /way_point %.3f m from the fence centre left the 0.2 m geofence" % worst, node)
    # A way point on the fence's edge was clipped there, and the status must say so. (The planner
    # may spend the whole window turning to face a viewpoint, holding at the robot: then none is.)
    clipped = [w for w in got if abs(distance(w, ROBOT) - 0.2) < 1e-3]
    if clipped and not any("geofence" in s for s in robot.statuses):
        rt.fail("%d way points were clipped to the geofence but ssr/status never said so" % len(clipped), node)
    print("geofence: %d way points (%d clipped), farthest %.2f m from the centre" % (len(got), len(clipped), worst))
    rt.finish(rospy, node)


def main():
    with rt.Master():
        import rospy
        rospy.init_node("foreign_client", anonymous=True, disable_signals=True)
        hold_jump_and_terrain(rospy)
        geofence(rospy)
    print("1 passed, 0 failed")


if __name__ == "__main__":
    main()
