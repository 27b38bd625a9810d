#!/usr/bin/env python3
"""Markdown tables and a chart CSV from the runs.csv of a communication sweep.

Usage: scripts/communication_tables.py DIR [--ideal IDEAL_DIR] [--chart-csv OUT.csv]
                                       [--unlimited-x METRES]

Per strategy, message loss and communication range: complete runs and the mean explored
fraction at the end; the mean over every map, team size and start
of the iterations to 99 % of the reachable free area (it99; runs that never reached it are left
out and counted), the same relative to unlimited range for the same strategy and loss, and the
iterations until every robot's own map held 99 % (team_known_iteration). --chart-csv writes the
means as rows strategy,loss,comm_range_x,explored_percent,complete,it99,team_known for `discoverage plot`, with unlimited
range drawn at --unlimited-x (default 20) m. --ideal adds a first column from a batch of the same
maps, team sizes and starts under ideal communication. Reads columns by header name; never writes
into DIR.
"""
import argparse
import csv
import math
import sys
from collections import defaultdict
from pathlib import Path


def mean(values):
    return sum(values) / len(values) if values else math.nan


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dir")
    ap.add_argument("--chart-csv")
    ap.add_argument("--ideal")
    ap.add_argument("--unlimited-x", type=float, default=20.0)
    a = ap.parse_args()
    path = Path(a.dir) / "runs.csv"
    with path.open(newline="") as f:
        rows = list(csv.DictReader(f))
    ideal = {}
    if a.ideal:
        with (Path(a.ideal) / "runs.csv").open(newline="") as f:
            for r in csv.DictReader(f):
                ideal.setdefault(r["strategy"], []).append(r)
    if not rows or "comm_range_m" not in rows[0]:
        sys.exit(f"{path}: no runs with communication columns")
    it99, known, runs = defaultdict(list), defaultdict(list), defaultdict(int)
    explored, complete = defaultdict(list), defaultdict(int)
    strategies, losses, ranges = [], [], []
    for r in rows:
        key = (r["strategy"], float(r["comm_loss"]), float(r["comm_range_m"]))
        for value, seen in ((key[0], strategies), (key[1], losses), (key[2], ranges)):
            if value not in seen:
                seen.append(value)
        runs[key] += 1
        explored[key].append(float(r["explored_fraction"]))
        complete[key] += r["status"] == "complete"
        if r["it99"]:
            it99[key].append(int(r["it99"]))
        if r["team_known_iteration"]:
            known[key].append(int(r["team_known_iteration"]))
    ranges.sort(key=lambda c: -c)

    def label(c):
        return "∞" if math.isinf(c) else f"{c:g} m"

    def table(title, cell, ideal_cell=None):
        ideal_cell = ideal_cell if ideal else None
        print(f"\n{title}\n")
        head = ["ideal"] if ideal_cell else []
        print("| strategy | loss | " + " | ".join(head + [label(c) for c in ranges]) + " |")
        print("|---|---|" + "---|" * (len(ranges) + len(head)))
        for s in strategies:
            for p in losses:
                first = [ideal_cell(ideal.get(s, []))] if ideal_cell else []
                print(f"| {s} | {p:g} | " + " | ".join(first + [cell((s, p, c)) for c in ranges]) + " |")

    def count(values, key):
        missing = runs[key] - len(values[key])
        return f" ({missing} never)" if missing else ""

    # Pairs by condition (map, team size, start), so the ratio compares the same starts.
    def ratio(k):
        s, p, c = k
        by_cond = defaultdict(dict)
        for r in rows:
            if r["strategy"] == s and float(r["comm_loss"]) == p and r["it99"]:
                cond = (r["map"], r["team_size"], r["start_index"])
                by_cond[cond][float(r["comm_range_m"])] = int(r["it99"])
        pairs = [d[c] / d[math.inf] for d in by_cond.values() if c in d and math.inf in d]
        return f"{mean(pairs):.2f}" if pairs else "-"


    table("Complete runs of all runs, and the mean explored fraction of the reachable free area at the end:",
          lambda k: f"{complete[k]}/{runs[k]}, {100 * mean(explored[k]):.1f} %",
          lambda rs: f"{sum(r['status'] == 'complete' for r in rs)}/{len(rs)}, "
                     f"{100 * mean([float(r['explored_fraction']) for r in rs]):.1f} %")
    table("Mean iterations to 99 % explored (union of the team's maps):",
          lambda k: f"{mean(it99[k]):.0f}{count(it99, k)}" if it99[k] else "-",
          lambda rs: f"{mean([int(r['it99']) for r in rs if r['it99']]):.0f}")
    table("Relative to unlimited range (same strategy and loss), over the runs that reached 99 % in both:",
          lambda k: ratio(k))
    table("Mean iterations until every robot's own map held 99 %:",
          lambda k: f"{mean(known[k]):.0f}{count(known, k)}" if known[k] else "-")

    if a.chart_csv:
        with open(a.chart_csv, "w", newline="") as f:
            w = csv.writer(f, lineterminator="\n")
            w.writerow(["strategy", "loss", "comm_range_x", "explored_percent", "complete", "it99",
                        "team_known"])
            for s in strategies:
                for p in losses:
                    for c in ranges:
                        k = (s, p, c)
                        w.writerow([s, f"{p:g}", a.unlimited_x if math.isinf(c) else f"{c:g}",
                                    f"{100 * mean(explored[k]):.2f}", complete[k],
                                    f"{mean(it99[k]):.2f}" if it99[k] else "",
                                    f"{mean(known[k]):.2f}" if known[k] else ""])


if __name__ == "__main__":
    main()
