#!/usr/bin/env python3
"""Writes the loading benchmark's mesh: a binary little-endian PLY of a displaced grid with
about TRIANGLES triangles (default 10 million), float x y z per vertex, no normals or
texture coordinates (so a loader computes vertex normals), and faces as `list uchar int`.

    .venv/bin/python benchmarks/make_big_ply.py OUT.ply [TRIANGLES]

docs/performance.md times `radiant info` and a 16-spp render of it against Mitsuba."""
import math
import sys

import numpy as np

out = sys.argv[1]
triangles = int(sys.argv[2]) if len(sys.argv) > 2 else 10_000_000
n = max(1, int(math.sqrt(triangles / 2)))  # quads per side
s = np.linspace(-1.0, 1.0, n + 1, dtype=np.float64)
x, y = np.meshgrid(s, s)
z = 0.05 * np.sin(9 * x) * np.cos(7 * y)
vertices = np.stack([x, y, z], axis=-1).astype("<f4").reshape(-1, 3)

row = np.arange(n, dtype=np.int64)
a = (row[:, None] * (n + 1) + row[None, :]).reshape(-1)
b, c, d = a + 1, a + n + 1, a + n + 2
faces = np.empty((2 * a.size,), dtype=[("count", "u1"), ("v", "<i4", (3,))])
faces["count"] = 3
faces["v"][0::2] = np.stack([a, b, d], axis=-1)
faces["v"][1::2] = np.stack([a, d, c], axis=-1)

with open(out, "wb") as f:
    f.write(
        (
            "ply\nformat binary_little_endian 1.0\n"
            f"element vertex {len(vertices)}\n"
            "property float x\nproperty float y\nproperty float z\n"
            f"element face {len(faces)}\n"
            "property list uchar int vertex_indices\nend_header\n"
        ).encode()
    )
    f.write(vertices.tobytes())
    f.write(faces.tobytes())
print(f"{out}: {len(vertices)} vertices, {len(faces)} triangles")
