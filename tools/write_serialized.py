#!/usr/bin/env python3
"""Writes Mitsuba's .serialized mesh format (as documented in Mitsuba 3's serialized plugin):
per mesh an uncompressed header (uint16 0x041C, uint16 version) and a zlib stream holding the
flags (uint32), the name (version 4 only, null-terminated utf-8), vertex and triangle counts
(uint64), positions, then normals, uvs and colours where the flags say so, and uint32
triangle indices; the file ends with the offset of each mesh (uint64 in version 4, uint32 in
version 3) and the mesh count (uint32). Everything is little endian.

As a module: write(path, meshes, version=4), each mesh a dict with "positions" (list of
(x, y, z)), "indices" (list of (i, j, k)) and optionally "normals", "uvs", "colors", "name",
"double" (store floats in double precision) and "face_normals" (flag 0x0010).
Run as a script, it writes the meshes of the `compat-shapes` validation scene:
scenes/meshes/shapes.serialized (a tetrahedron with vertex normals, then a double-precision
bumpy grid with uvs and no normals) and scenes/meshes/lowpoly.obj (a 6x4 UV sphere without
normals, so the reader computes them).
"""
import struct
import sys
import zlib
from pathlib import Path

HAS_NORMALS, HAS_UVS, HAS_COLORS, FACE_NORMALS = 0x0001, 0x0002, 0x0008, 0x0010
SINGLE, DOUBLE = 0x1000, 0x2000


def mesh_bytes(mesh, version):
    dp = mesh.get("double", False)
    flags = DOUBLE if dp else SINGLE
    for key, bit in (("normals", HAS_NORMALS), ("uvs", HAS_UVS), ("colors", HAS_COLORS)):
        if mesh.get(key):
            flags |= bit
    if mesh.get("face_normals"):
        flags |= FACE_NORMALS
    fmt = "<d" if dp else "<f"
    body = struct.pack("<I", flags)
    if version == 4:
        body += mesh.get("name", "mesh").encode("utf-8") + b"\0"
    body += struct.pack("<QQ", len(mesh["positions"]), len(mesh["indices"]))
    for key in ("positions", "normals", "uvs", "colors"):
        for row in mesh.get(key) or []:
            for v in row:
                body += struct.pack(fmt, v)
    for tri in mesh["indices"]:
        body += struct.pack("<III", *tri)
    return struct.pack("<HH", 0x041C, version) + zlib.compress(body)


def write(path, meshes, version=4):
    out, offsets = b"", []
    for mesh in meshes:
        offsets.append(len(out))
        out += mesh_bytes(mesh, version)
    for off in offsets:
        out += struct.pack("<Q" if version == 4 else "<I", off)
    out += struct.pack("<I", len(meshes))
    Path(path).write_bytes(out)


def tetrahedron():
    p = [(1, 1, 1), (1, -1, -1), (-1, 1, -1), (-1, -1, 1)]
    return {"positions": p, "indices": [(0, 1, 2), (0, 3, 1), (0, 2, 3), (1, 3, 2)],
            "name": "tetrahedron"}


def bumpy_quad(n=8):
    """An n x n grid over [-1, 1]^2 with a bump, uvs, double precision and no normals (the
    reader computes them)."""
    import math
    pos, uvs, idx = [], [], []
    for j in range(n + 1):
        for i in range(n + 1):
            x, y = -1 + 2 * i / n, -1 + 2 * j / n
            pos.append((x, y, 0.4 * math.exp(-2 * (x * x + y * y))))
            uvs.append((i / n, j / n))
    for j in range(n):
        for i in range(n):
            a = j * (n + 1) + i
            idx += [(a, a + 1, a + n + 2), (a, a + n + 2, a + n + 1)]
    return {"positions": pos, "uvs": uvs, "indices": idx, "double": True, "name": "bump"}


def lowpoly_obj(path, segments=6, rings=4):
    """One vertex per pole and `segments` per inner ring, so that no two vertices share a
    position (Assimp would merge them where Mitsuba's OBJ reader does not)."""
    import math
    lines = ["v 0 0 1"]
    for j in range(1, rings):
        t = math.pi * j / rings
        for i in range(segments):
            p = 2 * math.pi * (i + 0.5 * (j % 2)) / segments
            lines.append(f"v {math.sin(t) * math.cos(p):.6f} {math.sin(t) * math.sin(p):.6f} "
                         f"{math.cos(t):.6f}")
    bottom = 2 + (rings - 1) * segments
    lines.append("v 0 0 -1")

    def ring(j, i):  # OBJ index of vertex i of inner ring j (1-based rings)
        return 2 + (j - 1) * segments + i % segments

    for i in range(segments):
        lines.append(f"f 1 {ring(1, i)} {ring(1, i + 1)}")
        lines.append(f"f {bottom} {ring(rings - 1, i + 1)} {ring(rings - 1, i)}")
    for j in range(1, rings - 1):
        for i in range(segments):
            a, b, c, d = ring(j, i), ring(j, i + 1), ring(j + 1, i), ring(j + 1, i + 1)
            lines.append(f"f {a} {c} {d}")
            lines.append(f"f {a} {d} {b}")
    Path(path).write_text("\n".join(lines) + "\n")


def main():
    folder = Path(sys.argv[1]) if len(sys.argv) > 1 else \
        Path(__file__).resolve().parent.parent / "scenes" / "meshes"
    out = folder / "shapes.serialized"
    lowpoly_obj(folder / "lowpoly.obj")
    tet = tetrahedron()
    # Flat-shaded normals given per vertex would be wrong for a tetrahedron; give the
    # normalized positions (a smooth tetrahedron) so the normals are visible in the image.
    tet["normals"] = [tuple(c / 3 ** 0.5 for c in v) for v in tet["positions"]]
    write(out, [tet, bumpy_quad()])
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
