#!/usr/bin/env python3
"""Median wall time per iteration of batch runs, per map, team size and strategy, as CSV.

Usage: scripts/time_per_iteration.py CELLS.csv DIR... > time_per_iteration.csv

CELLS.csv: lines "map,cells,reachable_cells" (map names as in the sweep's map files, e.g.
"stage_hospital"); `discoverage bench --map MAP --iterations 1` prints both counts. DIR: batch
directories (runs.csv). Output columns: map,cells,reachable_cells,team_size,strategy,runs,
ms_per_iteration (median over the runs of wall_time_s / iterations). Wall times include whatever
else the machine was doing while the batch ran.
"""
import csv
import statistics
import sys
from collections import defaultdict
from pathlib import Path


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    cells = {}
    with open(sys.argv[1], newline="") as f:
        for line, row in enumerate(csv.reader(f), start=1):
            if len(row) != 3:
                sys.exit(f"{sys.argv[1]}:{line}: expected map,cells,reachable_cells")
            # Batch run ids and map columns spell '_' as '-'.
            cells[row[0].replace("_", "-")] = (int(row[1]), int(row[2]))
    times = defaultdict(list)
    for d in sys.argv[2:]:
        path = Path(d) / "runs.csv"
        with path.open(newline="") as f:
            for row in csv.DictReader(f):
                its = int(row["iterations"])
                if its <= 0:
                    continue
                key = (row["map"], int(row["team_size"]), row["strategy"])
                times[key].append(1000.0 * float(row["wall_time_s"]) / its)
    out = csv.writer(sys.stdout, lineterminator="\n")
    out.writerow(["map", "cells", "reachable_cells", "team_size", "strategy", "runs", "ms_per_iteration"])
    for (m, n, s), t in sorted(times.items(), key=lambda kv: (cells.get(kv[0][0], (0, 0))[1], kv[0])):
        if m not in cells:
            sys.exit(f"{sys.argv[1]}: no line for map {m!r}")
        c, r = cells[m]
        out.writerow([m, c, r, n, s, len(t), f"{statistics.median(t):.4f}"])


if __name__ == "__main__":
    main()
