#!/usr/bin/python3
"""Writes a free square text map of N x N cells at 0.1 m (all '.'), for memory measurements.

    scripts/make_free_map.py 2048 /tmp/free2048.txt
"""
import sys


def main() -> None:
    if len(sys.argv) != 3:
        sys.exit("usage: make_free_map.py N OUT.txt")
    n = int(sys.argv[1])
    if n < 1:
        sys.exit("make_free_map.py: error: N must be a positive whole number of cells")
    row = "." * n + "\n"
    with open(sys.argv[2], "w", encoding="ascii") as out:
        out.write(f"; A free map of {n} x {n} cells at 0.1 m.\nresolution: 0.1\norigin: 0 0\n")
        for _ in range(n):
            out.write(row)


if __name__ == "__main__":
    main()
