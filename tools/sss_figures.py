#!/usr/bin/env python3
"""The subsurface validation's numbers and figures (docs/validation.md): a dipole render
against the volpath ground truth of scenes/validation/sss-volpath*.xml.

    .venv/bin/python tools/sss_figures.py VOLPATH.exr DIPOLE.exr OUT_PREFIX

Prints relMSE (radiant compare's: squared difference over (ref + 0.01)^2) and the per-channel
bias over the sphere (pixels whose centre ray hits it), the rest and the whole image, and
writes OUT_PREFIX-volpath.png and OUT_PREFIX-dipole.png (sRGB, 4x nearest) and
OUT_PREFIX-difference.png, the relative difference of luminance.
"""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import mitsuba as mi
import numpy as np

mi.set_variant("scalar_rgb")

# The scenes' camera (fov 30 along x) and sphere.
ORIGIN, TARGET, UP = np.array([0, 12, 30.0]), np.array([0, 3.5, 0.0]), np.array([0, 1, 0.0])
CENTER, RADIUS = np.array([0, 4.02, 0.0]), 4.0


def load(path):
    return np.array(mi.Bitmap(path), dtype=np.float64)[..., :3]


def srgb(x):
    x = np.clip(x, 0, 1)
    return np.where(x <= 0.0031308, 12.92 * x, 1.055 * x ** (1 / 2.4) - 0.055)


def sphere_mask(h, w):
    f = (TARGET - ORIGIN) / np.linalg.norm(TARGET - ORIGIN)
    s = np.cross(f, UP)
    s /= np.linalg.norm(s)
    u = np.cross(s, f)
    t = np.tan(np.radians(30) / 2)
    mask = np.zeros((h, w), bool)
    oc = ORIGIN - CENTER
    for y in range(h):
        for x in range(w):
            d = f + (2 * (x + 0.5) / w - 1) * t * s + (1 - 2 * (y + 0.5) / h) * t * u
            d /= np.linalg.norm(d)
            b = d @ oc
            disc = b * b - (oc @ oc - RADIUS * RADIUS)
            mask[y, x] = disc > 0 and -b - np.sqrt(disc) > 0
    return mask


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("volpath")
    ap.add_argument("dipole")
    ap.add_argument("out")
    a = ap.parse_args()
    v, d = load(a.volpath), load(a.dipole)
    mask = sphere_mask(*v.shape[:2])
    for name, m in (("sphere", mask), ("rest", ~mask), ("all", np.ones_like(mask))):
        rel = np.mean((d[m] - v[m]) ** 2 / (v[m] + 0.01) ** 2)
        bias = 100 * (d[m].sum(0) / v[m].sum(0) - 1)
        total = 100 * (d[m].sum() / v[m].sum() - 1)
        print(f"{name:7s} {m.sum():5d} pixels  relMSE {rel:.3g}  bias R/G/B "
              f"{bias[0]:+.1f}% / {bias[1]:+.1f}% / {bias[2]:+.1f}%  overall {total:+.1f}%")
    for img, name in ((v, "volpath"), (d, "dipole")):
        big = np.repeat(np.repeat(srgb(img), 4, 0), 4, 1)
        plt.imsave(f"{a.out}-{name}.png", (big * 255 + 0.5).astype(np.uint8))
    lum = np.array([0.212671, 0.715160, 0.072169])
    rel = (d @ lum - v @ lum) / np.maximum(v @ lum, 1e-4)
    fig, ax = plt.subplots(figsize=(3.4, 3.0))
    im = ax.imshow(rel, cmap="RdBu", vmin=-0.6, vmax=0.6, interpolation="nearest")
    ax.axis("off")
    fig.colorbar(im, ax=ax).set_label("(dipole - volpath) / volpath")
    fig.tight_layout()
    fig.savefig(f"{a.out}-difference.png", dpi=100)


if __name__ == "__main__":
    main()
