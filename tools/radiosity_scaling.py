#!/usr/bin/env python3
"""Scaling of the radiosity solvers on the Cornell box: solve time, links or form factors (rays
for stochastic Jacobi), and memory against the patch count, for hierarchical radiosity,
progressive refinement and stochastic Jacobi.

    .venv/bin/python tools/radiosity_scaling.py [--out docs/validation/radiosity-scaling.png]

Each point renders the scene (all bounces, max_depth=-1) with the radiosity integrator at an
8x8, 1-spp film, pinned to one core with taskset, and reads the solver's log line. Prints a
Markdown table and writes the plot.
"""
import argparse
import pathlib
import re
import subprocess
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

ROOT = pathlib.Path(__file__).resolve().parent.parent
LOG = re.compile(r"radiosity \((\w+)\): (\d+) patches, (\d+) elements, (\d+) links, (\d+) form "
                 r"factors, (\d+) \w+, residual ([\d.e+-]+) of the emitted power, ([\d.]+) s, "
                 r"([\d.]+) MiB")


def solve(binary, params):
    text = (ROOT / "scenes/cornell-box.xml").read_text()
    text = text.replace('<integrator type="path">', '<integrator type="radiosity">' + params)
    with tempfile.NamedTemporaryFile("w", suffix=".xml", dir=ROOT / "scenes", delete=False) as f:
        f.write(text)
    try:
        out = subprocess.run(["taskset", "-c", "0", str(binary), "render", f.name, "-D", "res=8",
                              "-D", "max_depth=-1", "--spp", "1", "-o", "/tmp/radiosity-scaling.exr"],
                             capture_output=True, text=True, check=True).stderr
    finally:
        pathlib.Path(f.name).unlink()
    m = LOG.search(out)
    if not m:
        raise RuntimeError(out)
    g = m.groups()
    return dict(solver=g[0], patches=int(g[1]), elements=int(g[2]), links=int(g[3]),
                form_factors=int(g[4]), iterations=int(g[5]), residual=float(g[6]),
                seconds=float(g[7]), mib=float(g[8]))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--binary", default=ROOT / "build/bin/radiant")
    ap.add_argument("--out", default=ROOT / "docs/validation/radiosity-scaling.png")
    args = ap.parse_args()
    runs = {
        "hierarchical, epsilon_bf 1e-4": ("hierarchical", "1e-4", [0.8, 0.4, 0.2, 0.1, 0.05, 0.025]),
        "hierarchical, epsilon_bf 1e-5": ("hierarchical", "1e-5", [0.8, 0.4, 0.2, 0.1, 0.05]),
        "progressive, residual 1e-2": ("progressive", None, [0.8, 0.4, 0.28, 0.2, 0.14, 0.1]),
        "stochastic Jacobi, residual 1e-2": ("stochastic", None, [0.8, 0.4, 0.2, 0.1, 0.05, 0.025]),
    }
    results = {}
    print("| solver | max_edge | patches | links | form factors | iterations | residual | "
          "solve s | MiB |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for label, (solver, eps, edges) in runs.items():
        results[label] = []
        for e in edges:
            p = f'<string name="solver" value="{solver}"/><float name="max_edge" value="{e}"/>'
            p += (f'<float name="epsilon_bf" value="{eps}"/>' if eps else
                  '<float name="residual" value="1e-2"/>')
            r = solve(args.binary, p)
            results[label].append(r)
            print(f"| {label} | {e} | {r['patches']} | {r['links']} | {r['form_factors']} | "
                  f"{r['iterations']} | {r['residual']:.1e} | {r['seconds']:.2f} | "
                  f"{r['mib']:.3f} |", flush=True)
    fig, ax = plt.subplots(1, 3, figsize=(13, 4))
    for label, rs in results.items():
        n = np.array([r["patches"] for r in rs], float)
        work = np.array([r["form_factors"] for r in rs], float)
        t = np.array([r["seconds"] for r in rs])
        mem = np.array([max(r["mib"], 1e-3) for r in rs])
        slope = np.polyfit(np.log(n[-3:]), np.log(work[-3:]), 1)[0]
        ax[0].loglog(n, work, "o-", label=f"{label} (slope {slope:.2f})")
        ax[1].loglog(n, t, "o-", label=label)
        ax[2].loglog(n, mem, "o-", label=label)
    n = np.logspace(2, 4.5)
    ax[0].loglog(n, n * n, "k:", label="n^2")
    ax[0].loglog(n, 20 * n, "k--", label="20 n")
    ax[0].axhline(36 * 36, color="grey", lw=0.8, label="k^2 (k = 36 input triangles)")
    ax[0].set_ylabel("form factors cast (stochastic: rays)")
    ax[1].set_ylabel("solve seconds (one core)")
    ax[2].set_ylabel("solver memory (MiB)")
    for a in ax:
        a.set_xlabel("patches (leaves)")
        a.grid(True, which="both", alpha=0.3)
    ax[0].legend(fontsize=7)
    ax[1].legend(fontsize=7)
    fig.suptitle("Radiosity scaling on the Cornell box (36 input triangles, all bounces)")
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)


if __name__ == "__main__":
    main()
