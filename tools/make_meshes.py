#!/usr/bin/env python3
"""Writes the small meshes the validation scenes use: scenes/meshes/attribute-grid.ply, a
4x4-quad grid in the z = 0 plane ([-1, 1]^2, facing +Z, 32 triangles) with float vertex
colours (red, green, blue -> Mitsuba's "vertex_color") and float face colours (r, g, b ->
"face_color"). Planar, so Mitsuba's computed vertex normals equal radiant's face normals."""
import pathlib
import random

out = pathlib.Path(__file__).resolve().parent.parent / "scenes/meshes"
out.mkdir(parents=True, exist_ok=True)
rng = random.Random(5)
n = 4
verts, faces = [], []
for j in range(n + 1):
    for i in range(n + 1):
        u, v = i / n, j / n
        verts.append((2 * u - 1, 2 * v - 1, 0, 0.1 + 0.8 * u, 0.1 + 0.8 * v, 0.9 - 0.8 * u * v))
for j in range(n):
    for i in range(n):
        a, b = j * (n + 1) + i, j * (n + 1) + i + 1
        c, d = a + n + 1, b + n + 1
        for tri in ((a, b, d), (a, d, c)):
            faces.append((tri, tuple(round(rng.uniform(0.05, 0.95), 3) for _ in range(3))))
lines = ["ply", "format ascii 1.0", f"element vertex {len(verts)}"]
lines += [f"property float {p}" for p in ("x", "y", "z", "red", "green", "blue")]
lines += [f"element face {len(faces)}", "property list uchar int vertex_indices"]
lines += [f"property float {p}" for p in ("r", "g", "b")]
lines.append("end_header")
lines += [" ".join(f"{x:g}" for x in v) for v in verts]
lines += [f"3 {t[0]} {t[1]} {t[2]} {c[0]} {c[1]} {c[2]}" for t, c in faces]
(out / "attribute-grid.ply").write_text("\n".join(lines) + "\n")
