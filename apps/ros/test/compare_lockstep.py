#!/usr/bin/python3
"""Compares a lock-step ROS run (run_lockstep_test.sh) with `discoverage run` of the same scenario.
Records the sim node's latched `sim_step` announcements (iteration, updates, x, y, yaw per robot:
the world's state at that iteration) and ~stats (explored fraction per iteration) until the world
reaches --iterations, then checks, against the reference run's directory: every robot's x, y and
heading at every iteration equal trajectories.csv (as its 17 significant digits print them, i.e.
bit for bit), and the first iteration at 99 % of the reachable area equals summary.json's
iterations_to["99"]. Creates --ready once subscribed, so the test starts the explore node only
then (the world does not step before it answers)."""

import argparse
import csv
import json
import os
import sys

import rospy
from std_msgs.msg import Float64MultiArray


def g17(v):
    return "%.17g" % v


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--ref", required=True)
    p.add_argument("--iterations", type=int, required=True)
    p.add_argument("--ready", required=True)
    p.add_argument("--timeout", type=float, default=120.0)
    args = p.parse_args(rospy.myargv()[1:])
    rospy.init_node("compare_lockstep")
    poses = {}      # iteration -> [x, y, yaw, ...]
    fraction = {}   # iteration -> explored fraction

    def on_step(m):
        poses[int(round(m.data[0]))] = list(m.data[2:])

    def on_stats(m):
        if len(m.data) >= 3:
            fraction[int(round(m.data[2]))] = m.data[0]

    step_sub = rospy.Subscriber("sim_step", Float64MultiArray, on_step, queue_size=None)
    stats_sub = rospy.Subscriber("discoverage_sim/stats", Float64MultiArray, on_stats,
                                 queue_size=None)
    start = rospy.get_time()
    while step_sub.get_num_connections() == 0 or stats_sub.get_num_connections() == 0:
        rospy.sleep(0.05)
        if rospy.get_time() - start > 30.0:
            print("lock-step: the sim node's topics never connected")
            os._exit(1)
    open(args.ready, "w").close()
    start = rospy.get_time()
    while not rospy.is_shutdown() and args.iterations not in poses:
        rospy.sleep(0.1)
        if rospy.get_time() - start > args.timeout:
            break
    wall = rospy.get_time() - start
    rospy.sleep(0.3)  # the last stats message

    with open(os.path.join(args.ref, "summary.json")) as f:
        summary = json.load(f)
    ref = {}
    with open(os.path.join(args.ref, "trajectories.csv")) as f:
        for row in csv.DictReader(f):
            ref.setdefault(int(row["iteration"]), []).extend([row["x"], row["y"], row["heading"]])
    ok = True
    reached = max(poses) if poses else -1
    if reached < args.iterations:
        print("lock-step: the world reached iteration %d of %d in %.0f s" %
              (reached, args.iterations, wall))
        ok = False
    compared = 0
    for k in sorted(ref):
        if k > args.iterations:
            break
        if k not in poses:
            print("lock-step: no announcement of iteration %d" % k)
            ok = False
            break
        got = [g17(v) for v in poses[k]]
        if got != ref[k]:
            print("lock-step: iteration %d differs:\n  ros        %s\n  reference  %s" %
                  (k, " ".join(got), " ".join(ref[k])))
            ok = False
            break
        compared += 1
    to99 = next((k for k in sorted(fraction) if fraction[k] >= 0.99 - 1e-9), None)
    ref99 = summary["iterations_to"]["99"]
    if to99 != ref99:
        print("lock-step: 99 %% after %s iterations, reference %s" % (to99, ref99))
        ok = False
    print("lock-step run: %d iterations in %.1f s, %d equal to the reference bit for bit, 99 %% "
          "after %s (reference %s)" % (reached, wall, compared, to99, ref99))
    sys.stdout.flush()
    os._exit(0 if ok else 1)


if __name__ == "__main__":
    main()
