#!/usr/bin/env python3
"""One markdown table from the report.csv of one or more batch directories.

Usage: scripts/survey_table.py [--metric it99] [--candidate discoverage] [--baseline mindist]
                               [--exclude DIR:MAP]... DIR...

Per map and team size: runs and completed runs of each strategy, mean +- std of the metric, and the
paired difference candidate - baseline (mean and 95 % confidence interval, wins/ties/losses of the
candidate; a win is a lower value). Ends with a count of the groups where the interval lies below
zero (candidate faster), above zero (slower), or contains zero. Reads only what `discoverage report`
wrote (report.csv; run it first); never writes files.
"""
import argparse
import csv
import math
import sys
from pathlib import Path


def number(text):
    return float(text) if text not in ("", None) else math.nan


def load(dirs):
    rows = []
    for d in dirs:
        path = Path(d) / "report.csv"
        if not path.is_file():
            sys.exit(f"{path}: missing; run `discoverage report {d}` first")
        with path.open(newline="") as f:
            reader = csv.DictReader(f)
            for line, row in enumerate(reader, start=2):
                if row.get("section") not in ("summary", "paired"):
                    sys.exit(f"{path}:{line}: unexpected section {row.get('section')!r}")
                row["_dir"] = d
                rows.append(row)
    return rows


def fmt(value, digits=0):
    return "-" if math.isnan(value) else f"{value:.{digits}f}"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dirs", nargs="+", help="batch directories (with report.csv)")
    ap.add_argument("--metric", default="it99", help="report metric (it90, it99, it100, path_m)")
    ap.add_argument("--candidate", default="discoverage")
    ap.add_argument("--baseline", default="mindist")
    ap.add_argument("--exclude", action="append", default=[], metavar="DIR:MAP",
                    help="leave out MAP as reported in DIR (e.g. a map a partial batch only began)")
    a = ap.parse_args()

    excluded = {tuple(e.rsplit(":", 1)) for e in a.exclude}
    rows = [r for r in load(a.dirs) if (r["_dir"], r["map"]) not in excluded]
    summary, paired = {}, {}
    for r in rows:
        if r["metric"] != a.metric:
            continue
        key = (r["map"], int(r["team_size"]))
        if r["section"] == "summary":
            summary[key + (r["strategy"],)] = r
        elif r["strategy"] == a.candidate and r["baseline"] == a.baseline:
            paired[key] = r

    groups = sorted({k[:2] for k in summary}, key=lambda k: (k[1], k[0]))
    head = (f"| map | robots | runs | complete {a.baseline} / {a.candidate} | {a.metric} {a.baseline} "
            f"(mean ± sd) | {a.metric} {a.candidate} (mean ± sd) | paired {a.candidate} − {a.baseline} "
            f"[95 % CI] | W / T / L |")
    print(head)
    print("|" + "---|" * 8)
    below = above = inconclusive = 0
    for g in groups:
        b = summary.get(g + (a.baseline,))
        c = summary.get(g + (a.candidate,))
        p = paired.get(g)
        if b is None or c is None:
            continue
        runs = int(b["runs"])
        diff = f"{fmt(number(p['mean']), 1)} [{fmt(number(p['ci_low']), 1)}, {fmt(number(p['ci_high']), 1)}]" if p else "-"
        wtl = f"{p['wins']} / {p['ties']} / {p['losses']}" if p else "-"
        if p:
            lo, hi = number(p["ci_low"]), number(p["ci_high"])
            if hi < 0:
                below += 1
            elif lo > 0:
                above += 1
            else:
                inconclusive += 1
        print(f"| {g[0]} | {g[1]} | {runs} | {b['complete']} / {c['complete']} | "
              f"{fmt(number(b['mean']))} ± {fmt(number(b['std']))} | "
              f"{fmt(number(c['mean']))} ± {fmt(number(c['std']))} | {diff} | {wtl} |")
    print()
    print(f"{a.candidate} vs {a.baseline} on {a.metric}: interval below zero ({a.candidate} lower) in "
          f"{below} groups, above zero in {above}, containing zero in {inconclusive}.")


if __name__ == "__main__":
    main()
