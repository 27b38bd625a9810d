#!/usr/bin/env python3
"""Paired comparison of two strategy variants from the runs.csv of one or more batch directories.

Usage: scripts/paired_table.py [--metric it99] --candidate A --baseline B DIR...

Per map and team size: mean +- std of the metric for both variants (complete runs for path_length_m,
runs that reached the milestone for it*), and the paired difference A - B over the starts both have
(mean with a 95 % Student-t interval, wins / ties / losses of A; lower is better). Ends with a
count of groups whose interval lies below zero, above zero, or contains zero. `discoverage report`
pairs every variant only against mindist; this pairs any two (e.g. a variant against discoverage).
Metrics: any numeric runs.csv column (it90, it99, it100, iterations, path_length_m), or the
difference of two (iterations-it99: the tail after 99 %). Never writes.
"""
import argparse
import csv
import math
import statistics
import sys
from collections import defaultdict
from pathlib import Path

# t(0.975, df) for df = 1..30; beyond, the 1/df interpolation toward 1.96 is within 0.002.
T975 = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160,
        2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056,
        2.052, 2.048, 2.045, 2.042]


def t975(df):
    return T975[df - 1] if df <= 30 else 1.960 + (2.042 - 1.960) * 30.0 / df


def value(row, metric):
    if "-" in metric:  # a difference of two columns, e.g. the tail iterations-it99
        first, second = metric.split("-", 1)
        a, b = value(row, first), value(row, second)
        return a - b if a is not None and b is not None else None
    if metric == "path_length_m" and row["status"] != "complete":
        return None
    text = row.get(metric, "")
    return float(text) if text not in ("", None) else None


def load(dirs, metric):
    """(map, team) -> start index -> strategy label -> metric value (None where missing), and the
    groups in the order first seen."""
    runs = defaultdict(dict)
    order = []
    for d in dirs:
        path = Path(d) / "runs.csv"
        if not path.is_file():
            sys.exit(f"{path}: missing")
        with path.open(newline="") as f:
            for row in csv.DictReader(f):
                key = (row["map"], int(row["team_size"]))
                if key not in runs:
                    order.append(key)
                runs[key].setdefault(row["start_index"], {})[row["strategy"]] = value(row, metric)
    return runs, sorted(order, key=lambda k: (k[1], k[0]))


def paired(starts, candidate, baseline):
    """The baseline's and candidate's values and the paired differences over the starts both have,
    and (mean, half width of the 95 % Student-t interval) of the differences, None for under 2."""
    base = [s[baseline] for s in starts.values() if s.get(baseline) is not None]
    cand = [s[candidate] for s in starts.values() if s.get(candidate) is not None]
    diffs = [s[candidate] - s[baseline] for s in starts.values()
             if s.get(candidate) is not None and s.get(baseline) is not None]
    interval = None
    if len(diffs) >= 2:
        interval = (statistics.mean(diffs),
                    t975(len(diffs) - 1) * statistics.stdev(diffs) / math.sqrt(len(diffs)))
    return base, cand, diffs, interval


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dirs", nargs="+")
    ap.add_argument("--metric", default="it99")
    ap.add_argument("--candidate", required=True, help="strategy label (runs.csv column 'strategy')")
    ap.add_argument("--baseline", required=True)
    a = ap.parse_args()
    runs, groups = load(a.dirs, a.metric)
    print(f"| map | robots | {a.metric} {a.baseline} | {a.metric} {a.candidate} | "
          f"paired {a.candidate} − {a.baseline} [95 % CI] | W / T / L |")
    print("|---|---|---|---|---|---|")
    below = above = neither = 0
    for key in groups:
        base, cand, diffs, interval = paired(runs[key], a.candidate, a.baseline)
        def ms(xs):
            if not xs:
                return "-"
            sd = statistics.stdev(xs) if len(xs) > 1 else 0.0
            return f"{statistics.mean(xs):.0f} ± {sd:.0f}" if a.metric != "path_length_m" else \
                f"{statistics.mean(xs):.1f} ± {sd:.1f}"
        if interval is not None:
            m, h = interval
            ci = f"{m:.1f} [{m - h:.1f}, {m + h:.1f}]"
            if m + h < 0:
                below += 1
            elif m - h > 0:
                above += 1
            else:
                neither += 1
        else:
            ci = "-"
        w = sum(x < 0 for x in diffs)
        t = sum(x == 0 for x in diffs)
        print(f"| {key[0]} | {key[1]} | {ms(base)} | {ms(cand)} | {ci} | {w} / {t} / {len(diffs) - w - t} |")
    print(f"\nInterval below zero ({a.candidate} lower) in {below} groups, above zero in {above}, "
          f"containing zero in {neither}.")


if __name__ == "__main__":
    main()
