#!/usr/bin/env python3
"""Plots relMSE against seconds (log-log), one line per renderer and integrator, from the CSVs
of `radiant converge`, and prints the time each takes to reach relMSE 1e-2 and 1e-3
(log-log interpolation; '>' means not reached within the run)."""
import argparse
import csv
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def time_to(points, target):
    for (t0, e0), (t1, e1) in zip(points, points[1:]):
        if e0 > target >= e1 and e0 > 0 and e1 > 0:
            a = (math.log(target) - math.log(e0)) / (math.log(e1) - math.log(e0))
            return math.exp(math.log(t0) + a * (math.log(t1) - math.log(t0)))
    if points and points[0][1] <= target:
        return points[0][0]
    return None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("csv", nargs="+")
    ap.add_argument("-o", "--output", required=True)
    ap.add_argument("--title", default="")
    args = ap.parse_args()
    series = {}
    for f in args.csv:
        for row in csv.DictReader(open(f)):
            key = f"{row['renderer']} {row['integrator']}"
            series.setdefault(key, []).append((float(row["seconds"]), float(row["relmse"])))
    plt.figure(figsize=(6, 4.5))
    for key, pts in series.items():
        pts = [p for p in pts if p[0] > 0 and p[1] > 0]
        plt.loglog([p[0] for p in pts], [p[1] for p in pts], "o-", label=key, markersize=3)
        reach = []
        for target in (1e-2, 1e-3):
            t = time_to(pts, target)
            reach.append(f"{t:.3g} s" if t else f"> {pts[-1][0]:.3g} s")
        print(f"{key}: relMSE 1e-2 in {reach[0]}, 1e-3 in {reach[1]}")
    plt.xlabel("render seconds")
    plt.ylabel("relMSE (reference variance removed)")
    plt.title(args.title)
    plt.grid(True, which="both", alpha=0.3)
    plt.legend()
    plt.tight_layout()
    plt.savefig(args.output, dpi=120)


if __name__ == "__main__":
    main()
