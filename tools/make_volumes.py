#!/usr/bin/env python3
"""Writes the committed Mitsuba .vol grids (binary format version 3, float32):

    .venv/bin/python tools/make_volumes.py

scenes/volumes/smoke.vol   32^3, one channel: a smoke-like blob (three overlapping Gaussian
                           puffs carved by smooth value noise), largest value 1, which
                           scenes/validation/media-hetero.xml scales to its density.
scenes/volumes/torus-sdf.vol  24^3, one channel: the signed distance to a torus (major radius
                           0.3, minor 0.12 in the unit cube), for scenes/validation/sdfgrid.xml.
tests/data/sphere-sdf.vol  16^3: the signed distance to a sphere of radius 0.35 at the cube's
                           centre, which tests/test_shapes.cpp compares with an analytic sphere.
scenes/volumes/colors.vol  8^3, three channels in [0.1, 0.9]: a colour field (a gradient per
                           axis bent by value noise), scenes/validation/texture-volume.xml's
                           reflectance.
tests/hard/volumes/zero.vol   4^3 zeros: a medium that is nowhere.
tests/hard/volumes/dense.vol  4^3, values 1 to 2: with scale 1e4, a nearly opaque grid.
tests/bad/data/*.vol          broken files that gridvolume must refuse (tests/bad/cases.txt):
                              truncated, oversized (bytes after the voxels), garbage (no
                              header), float16 (encoding 2), negative (a voxel below zero).

The layout is Mitsuba's: "VOL", version byte 3, int32 encoding 1, int32 x/y/z resolution, int32
channels, six float32 bounds, then data[((z * yres + y) * xres + x) * channels + c].
"""
import pathlib
import struct

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parent.parent


def write_vol(path, data, bbox=(0, 0, 0, 1, 1, 1)):
    """data: array of shape (z, y, x) or (z, y, x, channels)."""
    if data.ndim == 3:
        data = data[..., None]
    zres, yres, xres, channels = data.shape
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "wb") as f:
        f.write(b"VOL" + bytes([3]))
        f.write(struct.pack("<5i", 1, xres, yres, zres, channels))
        f.write(struct.pack("<6f", *bbox))
        f.write(np.ascontiguousarray(data, dtype="<f4").tobytes())
    print(f"{path.relative_to(ROOT)}: {xres}x{yres}x{zres}x{channels}")


def value_noise(n, cells, rng):
    """Smooth noise in [0, 1] on an n^3 grid: random values on a cells^3 lattice, trilinear
    with a smoothstep."""
    lattice = rng.random((cells + 1,) * 3)
    t = (np.arange(n) + 0.5) / n * cells
    i = np.minimum(t.astype(int), cells - 1)
    f = t - i
    f = f * f * (3 - 2 * f)
    out = 0
    for dz in (0, 1):
        for dy in (0, 1):
            for dx in (0, 1):
                w = (np.where(dz, f, 1 - f)[:, None, None] * np.where(dy, f, 1 - f)[None, :, None]
                     * np.where(dx, f, 1 - f)[None, None, :])
                out = out + w * lattice[np.ix_(i + dz, i + dy, i + dx)]
    return out


def smoke(n=32):
    rng = np.random.default_rng(11)
    c = (np.arange(n) + 0.5) / n
    z, y, x = np.meshgrid(c, c, c, indexing="ij")
    density = 0
    for (px, py, pz), r, w in [((0.45, 0.35, 0.5), 0.22, 1.0), ((0.6, 0.6, 0.45), 0.18, 0.8),
                               ((0.35, 0.7, 0.55), 0.14, 0.6)]:
        density = density + w * np.exp(-((x - px) ** 2 + (y - py) ** 2 + (z - pz) ** 2) / r**2)
    noise = 0.6 * value_noise(n, 4, rng) + 0.4 * value_noise(n, 8, rng)
    density = np.clip(density * (0.35 + noise) - 0.15, 0, None)
    return density / density.max()


def colors(n=8):
    rng = np.random.default_rng(5)
    c = (np.arange(n) + 0.5) / n
    z, y, x = np.meshgrid(c, c, c, indexing="ij")
    field = np.stack([x, y, 1 - z], axis=-1)
    field = 0.7 * field + 0.3 * np.stack([value_noise(n, 2, rng) for _ in range(3)], axis=-1)
    return 0.1 + 0.8 * np.clip(field, 0, 1)


def sdf(n, distance):
    """distance(x, y, z) sampled on the n^3 vertices of the unit cube's grid."""
    c = np.arange(n) / (n - 1)
    z, y, x = np.meshgrid(c, c, c, indexing="ij")
    return distance(x, y, z)


def torus(x, y, z):
    q = np.hypot(np.hypot(x - 0.5, z - 0.5) - 0.3, y - 0.5)
    return q - 0.12


def main():
    write_vol(ROOT / "scenes/volumes/torus-sdf.vol", sdf(24, torus))
    write_vol(ROOT / "tests/data/sphere-sdf.vol",
              sdf(16, lambda x, y, z: np.sqrt((x - .5)**2 + (y - .5)**2 + (z - .5)**2) - 0.35))
    write_vol(ROOT / "scenes/volumes/smoke.vol", smoke())
    write_vol(ROOT / "scenes/volumes/colors.vol", colors())
    write_vol(ROOT / "tests/hard/volumes/zero.vol", np.zeros((4, 4, 4)))
    write_vol(ROOT / "tests/hard/volumes/dense.vol",
              1 + np.random.default_rng(3).random((4, 4, 4)))
    bad = ROOT / "tests/bad/data"
    write_vol(bad / "oversized.vol", np.ones((2, 2, 2)))
    good = (bad / "oversized.vol").read_bytes()
    (bad / "oversized.vol").write_bytes(good + bytes(4))
    (bad / "truncated.vol").write_bytes(good[:-8])
    (bad / "garbage.vol").write_bytes(b"<?xml version='1.0'?>" + bytes(40))
    (bad / "float16.vol").write_bytes(good[:4] + struct.pack("<i", 2) + good[8:])
    negative = np.ones((2, 2, 2))
    negative[1, 0, 1] = -0.5
    write_vol(bad / "negative.vol", negative)


if __name__ == "__main__":
    main()
