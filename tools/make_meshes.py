#!/usr/bin/env python3
"""Writes the small meshes the validation scenes use: scenes/meshes/attribute-grid.ply, a
4x4-quad grid in the z = 0 plane ([-1, 1]^2, facing +Z, 32 triangles) with float vertex
colours (red, green, blue -> Mitsuba's "vertex_color") and float face colours (r, g, b ->
"face_color"). Planar, so Mitsuba's computed vertex normals equal radiant's face normals;
and scenes/meshes/uv-sphere.ply and sphere-nouv.ply (below)."""
import math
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

# scenes/meshes/uv-sphere.ply: a unit sphere of 24 x 12 quads in longitude and latitude with
# vertex normals (the positions) and texture coordinates u = longitude / 2pi, v = 1 - colatitude
# / pi (a seam of doubled vertices at u = 0 and 1), for the tangent-frame scenes. Each pole is
# a fan of one triangle per segment, so no triangle is degenerate in space or in uv.
n_u, n_v = 24, 12
verts, faces = [], []
for j in range(n_v + 1):
    theta = math.pi * j / n_v
    for i in range(n_u + 1):
        phi = 2 * math.pi * i / n_u
        p = (math.sin(theta) * math.cos(phi), math.cos(theta), -math.sin(theta) * math.sin(phi))
        verts.append((*p, *p, i / n_u, 1 - j / n_v))
for j in range(n_v):
    for i in range(n_u):
        a = j * (n_u + 1) + i
        b, c = a + 1, a + n_u + 1
        if j > 0:
            faces.append((a, c, b))
        if j < n_v - 1:
            faces.append((b, c, c + 1))
lines = ["ply", "format ascii 1.0", f"element vertex {len(verts)}"]
lines += [f"property float {p}" for p in ("x", "y", "z", "nx", "ny", "nz", "u", "v")]
lines += [f"element face {len(faces)}", "property list uchar int vertex_indices", "end_header"]
lines += [" ".join(f"{x:.7g}" for x in v) for v in verts]
lines += [f"3 {a} {b} {c}" for a, b, c in faces]
(out / "uv-sphere.ply").write_text("\n".join(lines) + "\n")
# scenes/meshes/sphere-nouv.ply: the same sphere without texture coordinates, where Mitsuba
# parametrises each triangle by its barycentrics (dp/du and dp/dv are its edges).
lines = [ln for ln in lines if ln not in ("property float u", "property float v")]
start = lines.index("end_header") + 1
for k in range(start, start + len(verts)):
    lines[k] = " ".join(lines[k].split()[:6])
(out / "sphere-nouv.ply").write_text("\n".join(lines) + "\n")
