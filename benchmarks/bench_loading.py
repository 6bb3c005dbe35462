#!/usr/bin/env python3
"""Loading a large binary PLY: radiant against Mitsuba 3 scalar_rgb on the same file, in one run.

    .venv/bin/python benchmarks/bench_loading.py [--triangles N] [--runs K] [--dir D]

Writes D/big.ply (benchmarks/make_big_ply.py: a displaced grid, no normals, so both renderers
compute vertex normals) and D/big.xml (the mesh under a constant emitter, 128x128, 16 spp), then
times, best of K runs each, wall time and peak resident memory of the whole process:
- `radiant info` (the file parsed and the mesh built; no BVH) and `radiant render` (with the
  BVH and 16 spp);
- Mitsuba's `load_file` (the mesh and its Embree BVH) and `load_file` + `render` at 16 spp.
Prints a Markdown table for docs/performance.md."""
import argparse
import os
import pathlib
import subprocess
import sys
import time

root = pathlib.Path(__file__).resolve().parent.parent
radiant = root / "build/bin/radiant"

SCENE = """<scene version="3.0.0">
  <integrator type="path"><integer name="max_depth" value="3"/></integrator>
  <sensor type="perspective">
    <float name="fov" value="40"/>
    <transform name="to_world"><lookat origin="0,-3,2" target="0,0,0" up="0,0,1"/></transform>
    <sampler type="independent"><integer name="sample_count" value="16"/></sampler>
    <film type="hdrfilm"><integer name="width" value="128"/><integer name="height" value="128"/>
      <rfilter type="box"/></film>
  </sensor>
  <shape type="ply"><string name="filename" value="big.ply"/><bsdf type="diffuse"/></shape>
  <emitter type="constant"/>
</scene>
"""

MITSUBA = """
import sys, mitsuba as mi
mi.set_variant("scalar_rgb")
s = mi.load_file(sys.argv[1])
if sys.argv[2] == "render":
    mi.render(s, spp=16)
"""


def run(cmd, cwd):
    """Wall seconds and peak RSS (MB) of one child process."""
    t = time.perf_counter()
    p = subprocess.Popen(cmd, cwd=cwd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, usage = os.wait4(p.pid, 0)
    wall = time.perf_counter() - t
    err = p.stderr.read().decode()
    p.returncode = os.waitstatus_to_exitcode(status)
    if p.returncode != 0:
        sys.exit(f"{' '.join(map(str, cmd))} failed ({p.returncode}): {err}")
    return wall, usage.ru_maxrss / 1024


def best(cmd, cwd, runs):
    results = [run(cmd, cwd) for _ in range(runs)]
    return min(r[0] for r in results), min(r[1] for r in results)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--triangles", type=int, default=10_000_000)
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--dir", default="/tmp/radiant-loading")
    a = ap.parse_args()
    d = pathlib.Path(a.dir)
    d.mkdir(parents=True, exist_ok=True)
    ply = d / "big.ply"
    if not ply.exists():
        subprocess.run([sys.executable, root / "benchmarks/make_big_ply.py", ply,
                        str(a.triangles)], check=True)
    (d / "big.xml").write_text(SCENE)
    (d / "mitsuba_load.py").write_text(MITSUBA)
    rows = [
        ("radiant info (no BVH)", [radiant, "info", "big.xml"]),
        ("radiant render, 16 spp", [radiant, "render", "-q", "big.xml", "-o", "radiant.exr"]),
        ("Mitsuba load_file (with BVH)", [sys.executable, "mitsuba_load.py", "big.xml", "load"]),
        ("Mitsuba load_file + render, 16 spp",
         [sys.executable, "mitsuba_load.py", "big.xml", "render"]),
    ]
    print(f"{ply.stat().st_size / 1e6:.0f} MB binary PLY, best of {a.runs}\n")
    print("| what | wall s | peak MB |\n| --- | --- | --- |")
    for name, cmd in rows:
        wall, mb = best(cmd, d, a.runs)
        print(f"| {name} | {wall:.2f} | {mb:.0f} |", flush=True)


if __name__ == "__main__":
    main()
