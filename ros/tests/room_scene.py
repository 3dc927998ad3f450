# SPDX-License-Identifier: Apache-2.0
"""A lidar scan of a 6 m x 5 m room with a 1 m open door in its east wall and a corridor wall
2 m beyond it, as sensor_msgs/PointCloud2 (float32 XYZ, like a real registered scan)."""
import struct

from nav_msgs.msg import Odometry
from sensor_msgs.msg import PointCloud2, PointField

ROOM = (0.0, 0.0, 6.0, 5.0)  # x0, y0, x1, y1
DOOR_Y = (2.0, 3.0)          # the gap in the east wall (x = 6)
CORRIDOR_X = 8.0             # wall beyond the door, y in [0, 5]
STEP = 0.05


def _line(x0, y0, x1, y1):
    n = max(1, int(round(max(abs(x1 - x0), abs(y1 - y0)) / STEP)))
    return [(x0 + (x1 - x0) * i / n, y0 + (y1 - y0) * i / n) for i in range(n + 1)]


def wall_points_2d():
    x0, y0, x1, y1 = ROOM
    pts = _line(x0, y0, x1, y0) + _line(x0, y1, x1, y1) + _line(x0, y0, x0, y1)
    pts += [p for p in _line(x1, y0, x1, y1) if not DOOR_Y[0] < p[1] < DOOR_Y[1]]
    pts += _line(CORRIDOR_X, y0, CORRIDOR_X, y1) + _line(x1, y0, CORRIDOR_X, y0) + _line(x1, y1, CORRIDOR_X, y1)
    return pts


def room_cloud(frame="map", stamp=None, shift=(0.0, 0.0)):
    """The room's scan, moved by `shift` (x, y) in the world."""
    points = [(x + shift[0], y + shift[1], z) for (x, y) in wall_points_2d() for z in (0.1, 0.5, 1.0, 1.5)]
    msg = PointCloud2()
    msg.header.frame_id = frame
    if stamp is not None:
        msg.header.stamp = stamp
    msg.height = 1
    msg.width = len(points)
    msg.fields = [PointField(n, 4 * i, PointField.FLOAT32, 1) for i, n in enumerate("xyz")]
    msg.point_step = 12
    msg.row_step = 12 * len(points)
    msg.is_dense = True
    msg.data = b"".join(struct.pack("<fff", *p) for p in points)
    return msg


def odometry(robot, z=0.5):
    """The sensor's pose at `robot` (x, y), height `z`, facing +x, in the map frame (stamp unset)."""
    odom = Odometry()
    odom.header.frame_id = "map"
    odom.child_frame_id = "sensor"
    odom.pose.pose.position.x, odom.pose.pose.position.y, odom.pose.pose.position.z = robot[0], robot[1], z
    odom.pose.pose.orientation.w = 1.0
    return odom


def inside_map(x, y):
    return ROOM[0] < x < CORRIDOR_X and ROOM[1] < y < ROOM[3]


def clearance(x, y):
    return min(((x - px) ** 2 + (y - py) ** 2) ** 0.5 for px, py in wall_points_2d())


def line_of_sight(a, b, margin=0.1):
    """True when no wall point lies within `margin` of the segment a-b."""
    ax, ay = a
    bx, by = b
    dx, dy = bx - ax, by - ay
    length2 = dx * dx + dy * dy or 1e-12
    for px, py in wall_points_2d():
        t = max(0.0, min(1.0, ((px - ax) * dx + (py - ay) * dy) / length2))
        if ((ax + t * dx - px) ** 2 + (ay + t * dy - py) ** 2) ** 0.5 < margin:
            return False
    return True
