#!/usr/bin/python3
"""A map whose origin is rotated must be refused (run_rotated_map_test.sh): publishes a latched
rotated map and expects the explore node's latched ~status to say "map refused: rotated origin",
then the same map unrotated, after which the status must leave the refusal ("waiting for poses":
this test publishes no tf)."""

import math
import os
import sys

import rospy
from nav_msgs.msg import OccupancyGrid
from std_msgs.msg import String


def grid(yaw):
    m = OccupancyGrid()
    m.header.frame_id = "map"
    m.info.resolution = 0.1
    m.info.width, m.info.height = 20, 10
    m.info.origin.orientation.z = math.sin(0.5 * yaw)
    m.info.origin.orientation.w = math.cos(0.5 * yaw)
    m.data = [0] * 200
    return m


def main():
    rospy.init_node("rotated_map")
    seen = []
    rospy.Subscriber("discoverage_explore/status", String, lambda m: seen.append(m.data))
    pub = rospy.Publisher("map", OccupancyGrid, queue_size=1, latch=True)

    def wait_for(pred, what):
        start = rospy.get_time()
        while not rospy.is_shutdown() and rospy.get_time() - start < 20.0:
            if seen and pred(seen[-1]):
                return True
            rospy.sleep(0.05)
        print("rotated map: status %r, expected %s" % (seen[-1:] or None, what))
        return False

    pub.publish(grid(0.3))
    ok = wait_for(lambda s: s == "map refused: rotated origin", "the refusal")
    if ok:
        pub.publish(grid(0.0))
        ok = wait_for(lambda s: s == "waiting for poses", "'waiting for poses'")
    print("rotated map: statuses %s" % " -> ".join(dict.fromkeys(seen)))
    sys.stdout.flush()
    os._exit(0 if ok else 1)


if __name__ == "__main__":
    main()
