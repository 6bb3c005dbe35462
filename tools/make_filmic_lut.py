#!/usr/bin/env python3
"""Writes core/ocio/luts/filmic.spi1d, the tone curve of radiant's `filmic` view.

Input: the log2 allocation of scene-linear values that config.ocio applies, log2(x) in
[LO, HI] mapped to [0, 1]. Output: display-encoded sRGB. The curve is the ACES filmic fit of
Narkowicz (2015), applied after an exposure that maps scene 0.18 to display mid grey.
"""
import math
import pathlib

LO, HI = -12.4739, 12.5261
N = 4096


def aces_fit(x):
    a, b, c, d, e = 2.51, 0.03, 2.43, 0.59, 0.14
    return min(max((x * (a * x + b)) / (x * (c * x + d) + e), 0.0), 1.0)


def srgb_encode(v):
    return 12.92 * v if v <= 0.0031308 else 1.055 * v ** (1 / 2.4) - 0.055


def main():
    out = pathlib.Path(__file__).resolve().parent.parent / "core/ocio/luts/filmic.spi1d"
    lines = ["Version 1", "From 0.0 1.0", f"Length {N}", "Components 1", "{"]
    for i in range(N):
        t = i / (N - 1)
        x = 0.0 if i == 0 else 2.0 ** (LO + t * (HI - LO))
        lines.append(f"    {srgb_encode(aces_fit(0.6 * x)):.7f}")
    lines.append("}")
    out.write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
