#!/usr/bin/env python3
"""Mitsuba 3's side of `radiant converge`: renders SCENE at the given sample counts (a fresh
seed each) with the scalar_rgb variant (or --variant), times mi.render alone (for the llvm
variants after an untimed render at the same count, so kernel compilation is left out), and
writes renderer,integrator,spp,seconds,relmse rows, relMSE corrected by the reference variance."""
import argparse
import time

import mitsuba as mi
import numpy as np


def series(variant, scene_file, defines, ref_file, var_file, ref_spp, spps=None, budget=None):
    """(spp, seconds, relMSE) at each of `spps`, or at 1, 2, 4... spp until `budget` seconds."""
    mi.set_variant(variant)
    ref = np.array(mi.Bitmap(str(ref_file)), dtype=np.float64)[..., :3]
    var = np.array(mi.Bitmap(str(var_file)), dtype=np.float64)[..., :3] / ref_spp
    scene = mi.load_file(str(scene_file), **defines)
    rng = np.random.default_rng(77)
    rows, total = [], 0.0
    counts = iter(spps) if spps else (1 << k for k in range(17))
    for spp in counts:
        if budget is not None and total >= budget:
            break
        if variant.startswith("llvm"):
            mi.render(scene, spp=spp, seed=1)
        seed = int(rng.integers(1 << 20, 1 << 31))
        start = time.perf_counter()
        img = np.array(mi.render(scene, spp=spp, seed=seed), dtype=np.float64)[..., :3]
        seconds = time.perf_counter() - start
        rows.append((spp, seconds, float(np.mean(((img - ref) ** 2 - var) / (ref + 0.01) ** 2))))
        total += seconds
    return rows, scene.integrator().class_name().lower().replace("integrator", "") or "path"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("scene")
    ap.add_argument("--ref", required=True)
    ap.add_argument("--ref-var", required=True)
    ap.add_argument("--ref-spp", type=int, required=True, help="samples per pixel of the reference")
    ap.add_argument("--spp", required=True, help="comma-separated sample counts")
    ap.add_argument("--variant", default="scalar_rgb")
    ap.add_argument("-o", "--output", required=True)
    ap.add_argument("-D", action="append", default=[], help="name=value")
    args = ap.parse_args()
    defines = dict(d.split("=", 1) for d in args.D)
    rows, name = series(args.variant, args.scene, defines, args.ref, args.ref_var, args.ref_spp,
                        spps=[int(s) for s in args.spp.split(",")])
    with open(args.output, "w") as out:
        out.write("renderer,integrator,spp,seconds,relmse\n")
        for spp, seconds, err in rows:
            out.write(f"mitsuba-{args.variant},{name},{spp},{seconds:.4f},{err:.6g}\n")
            print(f"mitsuba {args.variant} {spp:6d} spp {seconds:8.3f} s  relMSE {err:.4g}")


if __name__ == "__main__":
    main()
