#!/usr/bin/env python3
"""Mitsuba 3's side of `radiant converge`: renders SCENE at the given sample counts (a fresh
seed each) with the scalar_rgb variant (or --variant), times mi.render alone, and writes
renderer,integrator,spp,seconds,relmse rows, relMSE corrected by the reference variance."""
import argparse
import glob
import os
import time

import numpy as np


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
    if "llvm" in args.variant and "DRJIT_LIBLLVM_PATH" not in os.environ:
        # Dr.Jit's LLVM backend needs libLLVM; Debian's libllvm15 (or 14) package has it.
        found = sorted(glob.glob("/usr/lib/x86_64-linux-gnu/libLLVM-1[45].so.1"), reverse=True)
        if found:
            os.environ["DRJIT_LIBLLVM_PATH"] = found[0]
    import mitsuba as mi

    mi.set_variant(args.variant)
    ref = np.array(mi.Bitmap(args.ref), dtype=np.float64)[..., :3]
    var = np.array(mi.Bitmap(args.ref_var), dtype=np.float64)[..., :3] / args.ref_spp
    defines = dict(d.split("=", 1) for d in args.D)
    rng = np.random.default_rng(77)
    scene = mi.load_file(args.scene, **defines)
    with open(args.output, "w") as out:
        out.write("renderer,integrator,spp,seconds,relmse\n")
        for spp in (int(s) for s in args.spp.split(",")):
            start = time.perf_counter()
            img = np.array(mi.render(scene, spp=spp, seed=int(rng.integers(1 << 20, 1 << 31))), dtype=np.float64)[..., :3]
            seconds = time.perf_counter() - start
            err = np.mean(((img - ref) ** 2 - var) / (ref + 0.01) ** 2)
            name = scene.integrator().class_().name().lower().replace("integrator", "") or "path"
            out.write(f"mitsuba-{args.variant},{name},{spp},{seconds:.4f},{err:.6g}\n")
            print(f"mitsuba {args.variant} {spp:6d} spp {seconds:8.3f} s  relMSE {err:.4g}", flush=True)


if __name__ == "__main__":
    main()
