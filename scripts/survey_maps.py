#!/usr/bin/env python3
"""Runs `discoverage run` on every ROS map under the given folders for several team sizes and
strategies, and prints a markdown table of the outcomes (status, explored fraction, iterations to
90/99/100 %, time per iteration).

Usage: scripts/survey_maps.py [--bin build/release/apps/discoverage] [--out runs/survey]
                              [--robots 1 4] [--strategies discoverage mindist] [--jobs 1] FOLDER...
"""
import argparse
import concurrent.futures
import json
import pathlib
import subprocess
import sys


def run_one(binary, yaml, robots, strategy, out_root, extra):
    out = out_root / f"{yaml.stem}-{strategy}-{robots}r"
    cmd = [binary, "run", "--map", str(yaml), "--robots", str(robots), "--strategy", strategy,
           "--seed", "1", "--out", str(out), "--overwrite", "-q"] + extra
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        return dict(map=yaml.stem, robots=robots, strategy=strategy, error=proc.stderr.strip())
    s = json.loads((out / "summary.json").read_text())
    s.update(map=yaml.stem, robots=robots, strategy=strategy)
    return s


def fmt(v):
    return "–" if v is None else str(v)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("folders", nargs="+", type=pathlib.Path)
    ap.add_argument("--bin", default="build/release/apps/discoverage")
    ap.add_argument("--out", default="runs/survey", type=pathlib.Path)
    ap.add_argument("--robots", nargs="+", type=int, default=[1, 4])
    ap.add_argument("--strategies", nargs="+", default=["discoverage", "mindist"])
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--extra", nargs=argparse.REMAINDER, default=[], help="further flags for `run`")
    args = ap.parse_args()
    maps = sorted(p for f in args.folders for p in f.glob("*.yaml"))
    tasks = [(m, r, s) for m in maps for r in args.robots for s in args.strategies]
    results = []
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        futures = [pool.submit(run_one, args.bin, m, r, s, args.out, args.extra) for m, r, s in tasks]
        for i, fut in enumerate(concurrent.futures.as_completed(futures), 1):
            res = fut.result()
            results.append(res)
            print(f"[{i}/{len(tasks)}] {res['map']} {res['strategy']} {res['robots']}r: "
                  f"{res.get('status', 'ERROR ' + res.get('error', ''))}", file=sys.stderr, flush=True)
    results.sort(key=lambda r: (r["map"], r["robots"], r["strategy"]))
    print("| map | robots | strategy | status | explored | it. 90 % | it. 99 % | it. 100 % | iterations | ms/iteration |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for r in results:
        if "error" in r:
            print(f"| {r['map']} | {r['robots']} | {r['strategy']} | error: {r['error'][:80]} | | | | | | |")
            continue
        to = r["iterations_to"]
        ms = 1000.0 * r["wall_time_s"] / max(r["iterations"], 1)
        print(f"| {r['map']} | {r['robots']} | {r['strategy']} | {r['status']} | {100 * r['explored_fraction']:.2f} % "
              f"| {fmt(to['90'])} | {fmt(to['99'])} | {fmt(to['100'])} | {r['iterations']} | {ms:.2f} |")
    bad = [r for r in results if "error" in r or r["status"] != "complete" or r["explored_fraction"] < 0.99]
    print(f"\n{len(results) - len(bad)} of {len(results)} runs complete with explored fraction >= 0.99", file=sys.stderr)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
