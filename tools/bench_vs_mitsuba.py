#!/usr/bin/env python3
"""Time to error, radiant beside Mitsuba 3, on the scenes of scenes/validation/list.txt.

    .venv/bin/python tools/bench_vs_mitsuba.py [NAME...] [--budget 40] [--threads 2] [-o DIR]

Each scene that Mitsuba renders with the integrator the file names (not !radiant-ref, !whitted
or !integrator=... entries, nor !ref=... duplicates; the NOT_TIMED ones below only when named)
is rendered at its list settings at doubling
sample counts, each count with a fresh seed, until a renderer has spent --budget seconds on it:
radiant (`radiant converge`), Mitsuba scalar_rgb and Mitsuba llvm_ad_rgb (its kernels compiled by
an untimed render at the same count first, so the timing excludes compilation). The error is the
relMSE against the scene's committed reference, corrected by the reference's own variance, as
`radiant converge` computes it. The seconds to relMSE 1e-2 and 1e-3 are interpolated log-log
between the two counts around the target (a '~' marks one extrapolated from the nearest count
with error proportional to 1/time). Then scenes/cornell-box.xml as committed (256x256) is
rendered at --cornell-spp for samples per second. The table (Markdown) goes to stdout and DIR.

A second table splits each ratio into its two causes: over the sample counts of at least 64
that both renderers reached, the geometric means of radiant's seconds over Mitsuba's (throughput)
and of radiant's relMSE over Mitsuba's (the estimator's variance) at the same count.
"""
import argparse
import math
import os
import pathlib
import subprocess
import time

import mitsuba as mi
import numpy as np

from converge_mitsuba import series

ROOT = pathlib.Path(__file__).resolve().parent.parent
RADIANT = ROOT / "build/bin/radiant"
TARGETS = (1e-2, 1e-3)
VARIANTS = ("scalar_rgb", "llvm_ad_rgb")


# List scenes that the script renders only when named: their time to error measures no light
# transport.
NOT_TIMED = {
    "radiancemeter": "one-pixel sensor",
    "irradiancemeter": "one-pixel sensor",
    "distant": "one-pixel sensor",
    "filter-mitchell": "negative filter lobes",
    "filter-catmullrom": "negative filter lobes",
    "filter-lanczos": "negative filter lobes",
}
NOT_TIMED_WHY = (
    "a one-pixel sensor renders in 0.1-2 ms, which is each renderer's per-call overhead "
    "(llvm_ad_rgb's kernel launch alone is about 1.8 ms); with negative filter lobes neighbouring "
    "pixels share samples of either sign, and the relMSE corrected by the reference's per-pixel "
    "variance no longer falls steadily with time")


def read_list():
    """name -> (file, defines) of the scenes both renderers render with the same integrator."""
    scenes = {}
    skip = ("!radiant-ref", "!whitted", "!integrator=", "!ref=")
    for line in (ROOT / "scenes/validation/list.txt").read_text().splitlines():
        line = line.split("#")[0].split()
        if line and not any(f.startswith(skip) for f in line[2:]):
            defines = dict(kv.split("=", 1) for kv in line[2:] if not kv.startswith("!"))
            scenes[line[0]] = (line[1], defines)
    return scenes


def reference(name):
    ref = ROOT / f"scenes/refs/{name}.exr"
    var = ROOT / f"scenes/refs/{name}-var.exr"
    spp = int(mi.Bitmap(str(ref)).metadata()["mitsuba:spp"])
    return ref, var, spp


def run_radiant(name, file, defines, budget, threads, out):
    ref, var, _ = reference(name)
    cmd = [str(RADIANT), "converge", str(ROOT / file), "--ref", str(ref), "--ref-var", str(var),
           "--budget", str(budget), "--threads", str(threads), "-o", str(out / name)]
    for k, v in defines.items():
        cmd += ["-D", f"{k}={v}"]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    rows = (out / name / "radiant.csv").read_text().splitlines()[1:]
    return [(int(r.split(",")[2]), float(r.split(",")[3]), float(r.split(",")[4])) for r in rows]


def run_mitsuba(variant, name, file, defines, budget):
    ref, var, ref_spp = reference(name)
    return series(variant, ROOT / file, defines, ref, var, ref_spp, budget=budget)[0]


def time_to(rows, target):
    """Seconds to `target` relMSE, and whether it was extrapolated. A count timed at 0 s (a
    one-pixel sensor: the CSV's resolution is 0.1 ms) is no end of a log-log interpolation."""
    for i, (_, t, e) in enumerate(rows):
        if e <= target and i > 0 and rows[i - 1][2] > target and e > 0 and rows[i - 1][1] > 0:
            t0, e0 = rows[i - 1][1], rows[i - 1][2]
            f = math.log(e0 / target) / math.log(e0 / e)
            return math.exp(math.log(t0) + f * math.log(t / t0)), False
    # Nearest count: the last if the target was never reached, else the first below it.
    below = [r for r in rows if r[2] <= target]
    _, t, e = below[0] if below else rows[-1]
    return t * max(e, 1e-12) / target, True


def equal_spp(mine, theirs):
    """Geometric means of the seconds and relMSE ratios at the counts (>= 64) both reached."""
    other = {spp: (t, e) for spp, t, e in theirs}
    pairs = [(t / other[spp][0], e / other[spp][1]) for spp, t, e in mine
             if spp >= 64 and spp in other and t > 0 and e > 0 and other[spp][1] > 0]
    if not pairs:
        return "-", "-"
    return tuple(f"{math.exp(np.mean(np.log([p[k] for p in pairs]))):.2f}" for k in (0, 1))


def fmt(t):
    return f"{'~' if t[1] else ''}{t[0]:.3g}"


def cornell_rate(spp, threads):
    """Samples per second on scenes/cornell-box.xml as committed, per renderer."""
    scene = ROOT / "scenes/cornell-box.xml"
    rates = {}
    out = pathlib.Path(os.environ.get("TMPDIR", "/tmp")) / "bench_cornell.exr"
    start = time.perf_counter()
    subprocess.run([str(RADIANT), "render", str(scene), "--spp", str(spp), "--threads",
                    str(threads), "-q", "-o", str(out)], check=True)
    seconds = time.perf_counter() - start
    pixels = 256 * 256
    rates["radiant (process, with loading)"] = pixels * spp / seconds
    for variant in VARIANTS:
        mi.set_variant(variant)
        s = mi.load_file(str(scene))
        if variant.startswith("llvm"):
            mi.render(s, spp=spp, seed=1)
        start = time.perf_counter()
        mi.render(s, spp=spp, seed=2)
        rates[f"mitsuba {variant}"] = pixels * spp / (time.perf_counter() - start)
    return rates


def main():
    scenes = read_list()
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("names", nargs="*", help="scenes (default: every eligible one)")
    ap.add_argument("--budget", type=float, default=40, help="seconds per renderer and scene")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--cornell-spp", type=int, default=64)
    ap.add_argument("-o", "--output", default="build/bench-vs-mitsuba")
    args = ap.parse_args()
    out = pathlib.Path(args.output)
    out.mkdir(parents=True, exist_ok=True)
    head = ["scene"] + [f"{r} s to {t:g}" for t in TARGETS
                        for r in ("radiant", "scalar", "llvm")] + \
        [f"radiant/{v} at {t:g}" for t in TARGETS for v in ("scalar", "llvm")]
    lines = ["| " + " | ".join(head) + " |", "|" + " --- |" * len(head)]
    ratios = {(t, v): [] for t in TARGETS for v in ("scalar", "llvm")}
    eq_head = ["scene", "seconds radiant/scalar", "relMSE radiant/scalar",
               "seconds radiant/llvm", "relMSE radiant/llvm"]
    eq_lines = ["| " + " | ".join(eq_head) + " |", "|" + " --- |" * len(eq_head)]
    for name in args.names or [n for n in scenes if n not in NOT_TIMED]:
        file, defines = scenes[name]
        rows = {"radiant": run_radiant(name, file, defines, args.budget, args.threads, out)}
        for variant in VARIANTS:
            rows[variant] = run_mitsuba(variant, name, file, defines, args.budget)
        cells, rcells = [name], []
        for target in TARGETS:
            times = {k: time_to(v, target) for k, v in rows.items()}
            cells += [fmt(times["radiant"]), fmt(times["scalar_rgb"]), fmt(times["llvm_ad_rgb"])]
            for short, variant in (("scalar", "scalar_rgb"), ("llvm", "llvm_ad_rgb")):
                ratio = times["radiant"][0] / times[variant][0]
                ratios[(target, short)].append(ratio)
                rcells.append(f"{ratio:.2f}")
        lines.append("| " + " | ".join(cells + rcells) + " |")
        print(lines[-1], flush=True)
        eq = [name]
        for variant in VARIANTS:
            eq += equal_spp(rows["radiant"], rows[variant])
        eq_lines.append("| " + " | ".join(eq) + " |")
    geo = ["geometric mean"] + [""] * 6 + [
        f"{math.exp(np.mean(np.log(ratios[(t, v)]))):.2f}" for t in TARGETS
        for v in ("scalar", "llvm")]
    lines.append("| " + " | ".join(geo) + " |")
    if not args.names:
        skipped = ", ".join(f"{n} ({why})" for n, why in NOT_TIMED.items() if n in scenes)
        lines += ["", f"Not timed unless named: {skipped}: {NOT_TIMED_WHY}."]
    lines += ["", "At equal sample counts (geometric means over the counts >= 64 both reached):",
              ""] + eq_lines
    rates = cornell_rate(args.cornell_spp, args.threads)
    lines += ["", f"scenes/cornell-box.xml (256x256, {args.cornell_spp} spp), samples/s:", ""]
    lines += [f"- {k}: {v / 1e6:.3f} M" for k, v in rates.items()]
    text = "\n".join(lines) + "\n"
    (out / "table.md").write_text(text)
    print(text)


if __name__ == "__main__":
    main()
