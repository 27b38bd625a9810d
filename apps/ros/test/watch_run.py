#!/usr/bin/python3
"""Watches an end-to-end run (run_office_test.sh): the sim node's ~stats (explored fraction of the
reachable free area, cut moves) and the explore node's latched ~status. Exit 0 when the explored
fraction reaches --target and the status says "complete" within --timeout seconds of the first
stats message; with --home "x,y; x,y; ...", also only once every robot (its pose in the explore
node's ~decisions) is back within --home-tolerance of its start (return_to_init)."""

import argparse
import math
import os
import sys

import rospy
from std_msgs.msg import Float64MultiArray, String


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--target", type=float, default=0.99)
    p.add_argument("--timeout", type=float, default=150.0)
    p.add_argument("--home", default="")
    p.add_argument("--home-tolerance", type=float, default=0.15)
    args = p.parse_args(rospy.myargv()[1:])
    rospy.init_node("watch_run")
    state = {"explored": 0.0, "cut": 0.0, "status": "", "start": None, "t99": None,
             "poses": []}
    home = [tuple(float(v) for v in one.split(",")) for one in args.home.split(";") if one.strip()]

    def on_decisions(m):
        state["poses"] = [tuple(m.data[10 * i:10 * i + 2]) for i in range(len(m.data) // 10)]

    def at_home():
        return len(state["poses"]) == len(home) and all(
            math.hypot(x - hx, y - hy) <= args.home_tolerance
            for (x, y), (hx, hy) in zip(state["poses"], home))

    def on_stats(m):
        if state["start"] is None:
            state["start"] = rospy.Time.now()
        state["explored"], state["cut"] = m.data[0], m.data[1]
        if state["t99"] is None and m.data[0] >= args.target:
            state["t99"] = (rospy.Time.now() - state["start"]).to_sec()

    def on_status(m):
        state["status"] = m.data

    rospy.Subscriber("discoverage_sim/stats", Float64MultiArray, on_stats)
    rospy.Subscriber("discoverage_explore/status", String, on_status)
    if home:
        rospy.Subscriber("discoverage_explore/decisions", Float64MultiArray, on_decisions)
    rate = rospy.Rate(5)
    ok = False
    waited = 0.0
    while not rospy.is_shutdown():
        rate.sleep()
        waited += 0.2
        if state["start"] is None:
            if waited > 30.0:
                break
            continue
        elapsed = (rospy.Time.now() - state["start"]).to_sec()
        if state["t99"] is not None and state["status"] == "complete" and (not home or at_home()):
            ok = True
            break
        if elapsed > args.timeout:
            break
    print("office run: %.1f %% of the reachable area explored, %.0f %% after %s s, status '%s', "
          "%d cut moves%s" % (100 * state["explored"], 100 * args.target,
                              "%.1f" % state["t99"] if state["t99"] is not None else "-",
                              state["status"], state["cut"],
                              ", poses %s" % " ".join("(%.2f, %.2f)" % p for p in state["poses"])
                              if home else ""))
    sys.stdout.flush()
    os._exit(0 if ok else 1)


if __name__ == "__main__":
    main()
