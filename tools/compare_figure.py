#!/usr/bin/env python3
"""Side-by-side figure of two renders and their difference, with the mean ratio printed.

    .venv/bin/python tools/compare_figure.py TEST.exr REF.exr OUT.png [--labels A B]

Images are shown with the sRGB transfer curve after clamping to [0, 1]; the difference
(REF - TEST, luminance) uses a diverging colour map scaled to its 99th percentile.
"""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import mitsuba as mi
import numpy as np

mi.set_variant("scalar_rgb")


def load(path):
    return np.array(mi.Bitmap(path), dtype=np.float64)[..., :3]


def srgb(x):
    x = np.clip(x, 0, 1)
    return np.where(x <= 0.0031308, 12.92 * x, 1.055 * x ** (1 / 2.4) - 0.055)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("test")
    ap.add_argument("ref")
    ap.add_argument("out")
    ap.add_argument("--labels", nargs=2, default=["test", "reference"])
    a = ap.parse_args()
    t, r = load(a.test), load(a.ref)
    lum = np.array([0.212671, 0.715160, 0.072169])
    d = (r - t) @ lum
    scale = np.percentile(np.abs(d), 99) or 1.0
    fig, ax = plt.subplots(1, 3, figsize=(12, 4.3))
    ax[0].imshow(srgb(t))
    ax[0].set_title(a.labels[0])
    ax[1].imshow(srgb(r))
    ax[1].set_title(a.labels[1])
    im = ax[2].imshow(d, cmap="RdBu_r", vmin=-scale, vmax=scale)
    ax[2].set_title(f"{a.labels[1]} - {a.labels[0]}")
    fig.colorbar(im, ax=ax[2], fraction=0.046)
    for x in ax:
        x.axis("off")
    fig.tight_layout()
    fig.savefig(a.out, dpi=80)
    print(f"mean {a.labels[0]} / {a.labels[1]}: {t.mean() / r.mean():.4f}")


if __name__ == "__main__":
    main()
