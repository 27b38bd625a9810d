#!/usr/bin/python3
"""Forest plot of paired differences of one strategy variant against others, per map and team size.

Usage: scripts/paired_forest.py --candidate A [--name TEXT] --panel METRIC:BASELINE [--panel ...] [--team N]
                               --out F.png DIR...

One panel per --panel: for every group (map x team size, from the runs.csv of the batch
directories), the mean paired difference candidate - baseline of METRIC over the starts both have,
with its 95 % Student-t interval, as in scripts/paired_table.py (which prints the same numbers as a
table). Lower is better; intervals wholly above zero are drawn red, wholly below green, others grey.
Needs matplotlib (Debian's python3-matplotlib; run with /usr/bin/python3).
"""
import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from paired_table import load, paired  # noqa: E402

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dirs", nargs="+")
    ap.add_argument("--candidate", required=True, help="strategy label (runs.csv column 'strategy')")
    ap.add_argument("--panel", action="append", required=True, metavar="METRIC:BASELINE",
                    help="e.g. it99:discoverage; repeat for more panels")
    ap.add_argument("--team", type=int, help="only the groups of this team size")
    ap.add_argument("--title", default="")
    ap.add_argument("--name", help="how the panels name the candidate (default: its label)")
    ap.add_argument("--out", required=True, help="PNG file to write")
    a = ap.parse_args()
    panels = []
    for p in a.panel:
        metric, sep, baseline = p.partition(":")
        if not sep or not metric or not baseline:
            sys.exit(f"paired_forest.py: error: --panel {p!r}: expected METRIC:BASELINE")
        panels.append((metric, baseline))
    fig, axes = plt.subplots(1, len(panels), figsize=(4.2 * len(panels), 0.8 + 0.28 * 60), sharey=True,
                             squeeze=False)
    labels = None
    for ax, (metric, baseline) in zip(axes[0], panels):
        runs, groups = load(a.dirs, metric)
        if a.team is not None:
            groups = [g for g in groups if g[1] == a.team]
        if not groups:
            sys.exit("paired_forest.py: error: no groups" + (f" of team size {a.team}" if a.team else ""))
        if labels is None:
            labels = [f"{m} ({n})" for m, n in groups]
            fig.set_size_inches(4.2 * len(panels), 1.2 + 0.28 * len(groups))
        for y, key in enumerate(groups):
            _, _, _, interval = paired(runs[key], a.candidate, baseline)
            if interval is None:
                continue
            m, h = interval
            colour = "tab:red" if m - h > 0 else ("tab:green" if m + h < 0 else "0.45")
            ax.errorbar([m], [y], xerr=[[h], [h]], fmt="o", color=colour, capsize=3, markersize=4)
        ax.axvline(0.0, color="black", linewidth=0.8)
        ax.set_title(f"{metric}\n{a.name or a.candidate} − {baseline}", fontsize=9)
        ax.set_xlabel("paired difference (lower is better)" if metric != "path_length_m"
                      else "paired difference [m] (lower is better)", fontsize=8)
        ax.tick_params(labelsize=8)
        ax.grid(axis="x", color="0.9")
    axes[0][0].set_yticks(range(len(labels)))
    axes[0][0].set_yticklabels(labels)
    axes[0][0].invert_yaxis()
    if a.title:
        fig.suptitle(a.title, fontsize=10)
    fig.tight_layout()
    out = Path(a.out)
    tmp = out.with_name(out.name + ".tmp.png")
    fig.savefig(tmp, dpi=110)
    tmp.replace(out)  # never a half-written picture under the final name


if __name__ == "__main__":
    main()
