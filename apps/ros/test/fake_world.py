#!/usr/bin/python3
"""A tiny world for the explore node's integration test (run by run_ros_test.sh).

Two robots in a 5 m x 3 m two-room map (a wall with a door), 0.1 m cells, origin (-1.0, -0.5):
the world publishes the team's map (latched nav_msgs/OccupancyGrid on /map, then
map_msgs/OccupancyGridUpdate windows on /map_updates), the robots' poses on /tf
(map -> robot_i/base_link) and senses a disk of SENSOR_RANGE with line of sight. Robots are
driven either by robot_i/cmd_vel (unicycle integration) or, with --mode move_base, by a stand-in
move_base action server per robot that drives straight at the goal, ABORTS the first goal of
robot_0 and holds robot_1's first goal without moving (the node must blacklist both, the second
after its progress_timeout).

Checks (exit status 0 only when all hold):
  * the explored free area reaches 99 % of the free area and the node's latched ~status says
    "complete", within --timeout seconds;
  * no robot ever entered an obstacle cell (a move into one is refused and counted);
  * cmd_vel mode: while the world is frozen, the node's ~decisions equal those of dc::Controller
    (the reference program) for the same map and poses, bit for bit, and
    ~resume false makes ~status 'paused' with every cmd_vel zero, ~resume true 'exploring' again;
  * move_base mode: both failed goals show up in the node's blacklist markers, and after
    ~clear_blacklist no region is blacklisted any more.
"""

import argparse
import math
import os
import subprocess
import sys
import threading

import rospy
from geometry_msgs.msg import TransformStamped, Twist
from map_msgs.msg import OccupancyGridUpdate
from nav_msgs.msg import OccupancyGrid
from std_msgs.msg import Bool, Float64MultiArray, String
from tf2_msgs.msg import TFMessage
from visualization_msgs.msg import MarkerArray

W, H, RES, OX, OY = 50, 30, 0.1, -1.0, -0.5
SENSOR_RANGE = 1.0  # [m], the node is given the same range
ROBOTS = ["robot_0", "robot_1"]
STARTS = [(-0.5, 0.5, 0.0), (-0.5, 1.8, 0.0)]  # [m, m, rad]
RATE = 20.0  # [Hz] world steps


def build_truth():
    t = [[0] * W for _ in range(H)]
    for y in range(H):
        for x in range(W):
            if x in (0, W - 1) or y in (0, H - 1):
                t[y][x] = 100
            if x == 25 and not 12 <= y <= 17:  # the wall between the rooms, a door of 0.6 m
                t[y][x] = 100
    return t


def cell_of(px, py):
    return int(math.floor((px - OX) / RES)), int(math.floor((py - OY) / RES))


class World:
    def __init__(self, args):
        self.args = args
        self.truth = build_truth()
        self.belief = [[-1] * W for _ in range(H)]
        self.poses = [list(s) for s in STARTS]
        self.cmd = [(0.0, 0.0, rospy.Time(0)) for _ in ROBOTS]
        self.frozen = False
        self.collisions = 0
        self.status = ""
        self.decisions = None
        self.decisions_stamp = rospy.Time(0)
        self.blacklisted = 0
        self.blacklist_now = 0
        self.lock = threading.Lock()
        self.free_total = sum(1 for row in self.truth for v in row if v == 0)

        self.map_pub = rospy.Publisher("map", OccupancyGrid, queue_size=1, latch=True)
        self.update_pub = rospy.Publisher("map_updates", OccupancyGridUpdate, queue_size=10)
        self.tf_pub = rospy.Publisher("/tf", TFMessage, queue_size=10)
        self.resume_pub = rospy.Publisher("discoverage_explore/resume", Bool, queue_size=1,
                                          latch=True)
        rospy.Subscriber("discoverage_explore/status", String, self.on_status)
        rospy.Subscriber("discoverage_explore/decisions", Float64MultiArray, self.on_decisions)
        rospy.Subscriber("discoverage_explore/frontiers", MarkerArray, self.on_markers)
        for i, name in enumerate(ROBOTS):
            rospy.Subscriber(name + "/cmd_vel", Twist, self.on_cmd, callback_args=i)
        self.servers = []
        if args.mode == "move_base":
            self.start_move_base()

    # --- callbacks -------------------------------------------------------------------------
    def on_status(self, msg):
        self.status = msg.data

    def on_decisions(self, msg):
        with self.lock:
            self.decisions = list(msg.data)
            self.decisions_stamp = rospy.Time.now()

    def on_markers(self, msg):
        now = 0
        for m in msg.markers:
            if m.ns == "blacklist":
                now = len(m.points)
        self.blacklisted = max(self.blacklisted, now)
        self.blacklist_now = now

    def on_cmd(self, msg, i):
        with self.lock:
            self.cmd[i] = (msg.linear.x, msg.angular.z, rospy.Time.now())

    # --- the stand-in navigation stack -----------------------------------------------------
    def start_move_base(self):
        import actionlib
        from move_base_msgs.msg import MoveBaseAction

        self.goals = [None for _ in ROBOTS]
        self.aborted_once = False
        self.stalled_once = False
        for i, name in enumerate(ROBOTS):
            server = actionlib.SimpleActionServer(
                name + "/move_base", MoveBaseAction,
                execute_cb=lambda goal, i=i: self.execute(i, goal), auto_start=False)
            server.start()
            self.servers.append(server)

    def execute(self, i, goal):
        server = self.servers[i]
        gx, gy = goal.target_pose.pose.position.x, goal.target_pose.pose.position.y
        if i == 0 and not self.aborted_once:
            self.aborted_once = True
            rospy.loginfo("fake move_base: aborting robot_0's first goal (%.2f, %.2f)", gx, gy)
            server.set_aborted()
            return
        stall = i == 1 and not self.stalled_once  # robot_1's first goal: accepted, never driven
        self.stalled_once = self.stalled_once or stall
        if stall:
            rospy.loginfo("fake move_base: holding robot_1's first goal (%.2f, %.2f)", gx, gy)
        with self.lock:
            self.goals[i] = None if stall else (gx, gy)
        rate = rospy.Rate(RATE)
        while not rospy.is_shutdown():
            if server.is_preempt_requested():
                with self.lock:
                    self.goals[i] = None
                server.set_preempted()
                return
            if stall:
                rate.sleep()
                continue
            with self.lock:
                x, y, _ = self.poses[i]
                if self.goals[i] is None:  # stuck: the move was refused
                    server.set_aborted()
                    return
            if math.hypot(gx - x, gy - y) < 0.03:
                with self.lock:
                    self.goals[i] = None
                server.set_succeeded()
                return
            rate.sleep()
        server.set_aborted()  # shutting down

    # --- the world -------------------------------------------------------------------------
    def visible(self, x0, y0, cx, cy):
        """Line of sight from (x0, y0) to the centre of cell (cx, cy): no obstacle in between."""
        tx, ty = OX + (cx + 0.5) * RES, OY + (cy + 0.5) * RES
        d = math.hypot(tx - x0, ty - y0)
        n = max(1, int(d / (RES * 0.25)))
        for k in range(n):
            px, py = x0 + (tx - x0) * k / n, y0 + (ty - y0) * k / n
            qx, qy = cell_of(px, py)
            if (qx, qy) != (cx, cy) and self.truth[qy][qx] == 100:
                return False
        return True

    def sense(self):
        """Reveals what the robots see; returns the changed window (x0, y0, x1, y1) or None."""
        box = None
        reach = int(SENSOR_RANGE / RES) + 1
        for x, y, _ in self.poses:
            rx, ry = cell_of(x, y)
            for cy in range(max(0, ry - reach), min(H, ry + reach + 1)):
                for cx in range(max(0, rx - reach), min(W, rx + reach + 1)):
                    if self.belief[cy][cx] != -1:
                        continue
                    tx, ty = OX + (cx + 0.5) * RES, OY + (cy + 0.5) * RES
                    if math.hypot(tx - x, ty - y) > SENSOR_RANGE or not self.visible(x, y, cx, cy):
                        continue
                    self.belief[cy][cx] = self.truth[cy][cx]
                    if box is None:
                        box = [cx, cy, cx, cy]
                    else:
                        box = [min(box[0], cx), min(box[1], cy), max(box[2], cx), max(box[3], cy)]
        return box

    def grid_message(self):
        m = OccupancyGrid()
        m.header.frame_id = "map"
        m.header.stamp = rospy.Time.now()
        m.info.resolution = RES
        m.info.width, m.info.height = W, H
        m.info.origin.position.x, m.info.origin.position.y = OX, OY
        m.info.origin.orientation.w = 1.0
        m.data = [v for row in self.belief for v in row]
        return m

    def publish_update(self, box):
        u = OccupancyGridUpdate()
        u.header.frame_id = "map"
        u.header.stamp = rospy.Time.now()
        u.x, u.y = box[0], box[1]
        u.width, u.height = box[2] - box[0] + 1, box[3] - box[1] + 1
        u.data = [self.belief[y][x] for y in range(box[1], box[3] + 1)
                  for x in range(box[0], box[2] + 1)]
        self.update_pub.publish(u)

    def publish_tf(self):
        msg = TFMessage()
        now = rospy.Time.now()
        for name, (x, y, yaw) in zip(ROBOTS, self.poses):
            t = TransformStamped()
            t.header.stamp = now
            t.header.frame_id = "map"
            t.child_frame_id = name + "/base_link"
            t.transform.translation.x, t.transform.translation.y = x, y
            t.transform.rotation.z, t.transform.rotation.w = math.sin(yaw / 2), math.cos(yaw / 2)
            msg.transforms.append(t)
        self.tf_pub.publish(msg)

    def move(self, dt):
        now = rospy.Time.now()
        with self.lock:
            for i, (x, y, yaw) in enumerate(self.poses):
                if self.args.mode == "cmd_vel":
                    v, w, stamp = self.cmd[i]
                    if (now - stamp).to_sec() > 0.5:  # a silent node stops the robot
                        v, w = 0.0, 0.0
                    yaw = math.atan2(math.sin(yaw + w * dt), math.cos(yaw + w * dt))
                    nx, ny = x + v * dt * math.cos(yaw), y + v * dt * math.sin(yaw)
                else:
                    goal = self.goals[i]
                    if goal is None:
                        continue
                    d = math.hypot(goal[0] - x, goal[1] - y)
                    step = min(d, 0.5 * dt)
                    yaw = math.atan2(goal[1] - y, goal[0] - x) if d > 1e-9 else yaw
                    nx, ny = x + step * math.cos(yaw), y + step * math.sin(yaw)
                cx, cy = cell_of(nx, ny)
                if self.truth[cy][cx] != 0:
                    self.collisions += 1
                    if self.args.mode == "move_base":
                        self.goals[i] = None  # the stand-in aborts a goal it cannot drive to
                    self.poses[i][2] = yaw
                    continue
                self.poses[i] = [nx, ny, yaw]

    def explored(self):
        known = sum(1 for y in range(H) for x in range(W)
                    if self.belief[y][x] == 0 and self.truth[y][x] == 0)
        return known / self.free_total

    # --- the equality check ----------------------------------------------------------------
    def check_decisions(self):
        """Freezes the world, waits for two fresh node decisions, compares the last with the
        reference. Returns an error text or None."""
        self.frozen = True
        # Updates sent before the node's subscription connected are lost (the latched map is the
        # first one): send the whole map again, as SLAM packages do every few seconds.
        self.map_pub.publish(self.grid_message())
        freeze = rospy.Time.now()
        deadline = freeze + rospy.Duration(5.0)
        rate = rospy.Rate(RATE)
        # The node sees every published update within a few ticks; decisions newer than 1 s
        # after the freeze were taken on the frozen map.
        while not rospy.is_shutdown() and rospy.Time.now() < deadline:
            self.publish_tf()
            rate.sleep()
            with self.lock:
                fresh = self.decisions_stamp > freeze + rospy.Duration(1.0)
                decisions = list(self.decisions) if fresh else None
            if decisions:
                break
        self.frozen = False
        if not decisions:
            return "no ~decisions from the node while frozen"
        n = len(decisions) // 10
        poses = [decisions[10 * i:10 * i + 3] for i in range(n)]
        for i, (x, y, yaw) in enumerate(poses):
            wx, wy, wyaw = self.poses[i]
            if abs(x - wx) > 1e-9 or abs(y - wy) > 1e-9 or \
                    abs(math.remainder(yaw - wyaw, 2 * math.pi)) > 1e-9:
                return "node pose %d (%r) is not the world's (%r)" % (i, (x, y, yaw), self.poses[i])
        a = self.args
        # As the node converts: per second times its period (1 / frequency), bit for bit.
        period = 1.0 / a.frequency
        text = "%r %r %r %r %r\n" % (SENSOR_RANGE, a.speed * period, a.turn * period,
                                      0.2, 0.5)
        text += "%d %d %r %r %r\n" % (W, H, RES, OX, OY)
        text += " ".join(str(v) for row in self.belief for v in row) + "\n"
        text += "%d\n" % n + "".join("%r %r %r\n" % tuple(p) for p in poses)
        if a.dump:
            with open(a.dump, "w") as f:
                f.write(text)
        out = subprocess.run([a.reference], input=text, capture_output=True, text=True, check=False)
        if out.returncode != 0:
            return "reference failed: " + out.stderr
        for i, line in enumerate(out.stdout.split("\n")[:n]):
            mode, heading, dist, gx, gy, fwd, turn = [float(v) for v in line.split()]
            node = decisions[10 * i:10 * i + 10]
            expected = [mode, heading, dist, gx, gy, fwd * a.frequency, turn * a.frequency]
            got = node[3:10]
            # Bit for bit: the node takes the map's float32 resolution as the decimal it stands
            # for (0.1, as here), poses reach the reference as the node used them, and a
            # controller warmed by update windows decides as a cold one fed the final map.
            if expected != got:
                return "robot %d: node decided %r, dc::Controller %r" % (i, got, expected)
        rospy.loginfo("fake world: node decisions equal dc::Controller's for %d robots: %s", n,
                      out.stdout.strip().replace("\n", " | "))
        return None

    def wait_for(self, condition, seconds):
        """Keeps the poses fresh while waiting up to `seconds` for condition(); its last value."""
        deadline = rospy.Time.now() + rospy.Duration(seconds)
        rate = rospy.Rate(RATE)
        while not rospy.is_shutdown() and rospy.Time.now() < deadline and not condition():
            self.publish_tf()
            rate.sleep()
        return condition()

    def check_pause(self):
        """~resume false stops every robot and says so; true goes on. An error text or None."""
        self.frozen = True
        self.resume_pub.publish(Bool(False))
        if not self.wait_for(lambda: self.status == "paused", 5.0):
            return "~resume false: status '%s', not 'paused'" % self.status
        self.wait_for(lambda: False, 0.5)
        with self.lock:
            moving = [i for i, (v, w, _) in enumerate(self.cmd) if v != 0.0 or w != 0.0]
        self.resume_pub.publish(Bool(True))
        resumed = self.wait_for(lambda: self.status == "exploring", 5.0)
        self.frozen = False
        if moving:
            return "paused, but robots %r still have a non-zero cmd_vel" % moving
        if not resumed:
            return "~resume true: status '%s', not 'exploring'" % self.status
        rospy.loginfo("fake world: paused and resumed")
        return None

    def check_clear_blacklist(self):
        """~clear_blacklist empties the blacklist (its markers go). An error text or None."""
        from std_srvs.srv import Empty
        try:
            rospy.wait_for_service("discoverage_explore/clear_blacklist", timeout=5.0)
            rospy.ServiceProxy("discoverage_explore/clear_blacklist", Empty)()
        except (rospy.ROSException, rospy.ServiceException) as e:
            return "~clear_blacklist failed: %s" % e
        if not self.wait_for(lambda: self.blacklist_now == 0, 5.0):
            return "after ~clear_blacklist %d regions are still blacklisted" % self.blacklist_now
        rospy.loginfo("fake world: blacklist cleared")
        return None

    def run(self):
        self.sense()
        self.map_pub.publish(self.grid_message())
        rate = rospy.Rate(RATE)
        start = rospy.Time.now()
        last_map = start
        checked = self.args.mode != "cmd_vel"
        failures = []
        while not rospy.is_shutdown():
            elapsed = (rospy.Time.now() - start).to_sec()
            if not checked and elapsed > 4.0:
                error = self.check_decisions() or self.check_pause()
                checked = True
                if error:
                    failures.append(error)
                    break
            self.move(1.0 / RATE)
            box = self.sense()
            if box:
                self.publish_update(box)
            if (rospy.Time.now() - last_map).to_sec() > 2.0:
                self.map_pub.publish(self.grid_message())
                last_map = rospy.Time.now()
            self.publish_tf()
            rate_explored = self.explored()
            if rate_explored >= 0.99 and self.status == "complete":
                break
            if elapsed > self.args.timeout:
                failures.append("timeout after %.0f s: %.1f %% explored, status '%s'" %
                                (elapsed, 100 * rate_explored, self.status))
                break
            rate.sleep()
        elapsed = (rospy.Time.now() - start).to_sec()
        if self.args.mode == "move_base" and not failures:
            error = self.check_clear_blacklist()
            if error:
                failures.append(error)
        if self.collisions:
            failures.append("%d moves into obstacles" % self.collisions)
        if self.args.mode == "move_base" and self.blacklisted < 2:
            failures.append("%d blacklisted regions; expected the aborted goal and the goal "
                            "without progress" % self.blacklisted)
        print("fake world (%s): %.1f %% explored in %.1f s, status '%s', %d collisions, "
              "%d blacklisted" % (self.args.mode, 100 * self.explored(), elapsed, self.status,
                                  self.collisions, self.blacklisted))
        for f in failures:
            print("FAIL: " + f)
        return 1 if failures else 0


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--mode", choices=["cmd_vel", "move_base"], default="cmd_vel")
    p.add_argument("--reference", required=True)
    p.add_argument("--timeout", type=float, default=120.0)
    p.add_argument("--frequency", type=float, required=True)  # the node's planner_frequency
    p.add_argument("--speed", type=float, required=True)      # its max_linear_speed [m/s]
    p.add_argument("--turn", type=float, required=True)       # its max_angular_speed [rad/s]
    p.add_argument("--dump", default="")  # write the reference's input here (debugging)
    args = p.parse_args(rospy.myargv()[1:])
    rospy.init_node("fake_world")
    status = World(args).run()
    sys.stdout.flush()
    # actionlib's server threads do not end with rospy: leave without waiting for them.
    rospy.signal_shutdown("done")
    os._exit(status)


if __name__ == "__main__":
    main()
