#!/usr/bin/env python3
"""Writes the small textures the validation scenes use (run with the tools venv):
scenes/textures/sky.exr, a 64x32 lat-long sky with a gradient and a small bright sun, and
scenes/textures/checker.png, a 64x64 sRGB checkerboard with a colour ramp."""
import pathlib

import mitsuba as mi
import numpy as np

mi.set_variant("scalar_rgb")
out = pathlib.Path(__file__).resolve().parent.parent / "scenes/textures"
out.mkdir(parents=True, exist_ok=True)

h, w = 32, 64
theta = (np.arange(h) + 0.5) / h * np.pi
phi = (np.arange(w) + 0.5) / w * 2 * np.pi
T, P = np.meshgrid(theta, phi, indexing="ij")
sky = np.zeros((h, w, 3), np.float32)
up = np.clip(np.cos(T), 0, 1)[..., None]
sky += (0.2 + 0.8 * up) * np.array([0.35, 0.5, 0.9], np.float32)
sky[T > np.pi / 2] = [0.15, 0.12, 0.1]
# The sun: a few pixels 40 degrees above the horizon.
d = np.hypot(T - np.radians(50), (P - np.pi / 2) * np.sin(T))
sky[d < 0.12] = [60, 55, 45]
mi.Bitmap(sky, mi.Bitmap.PixelFormat.RGB).write(str(out / "sky.exr"))

n = 64
y, x = np.mgrid[0:n, 0:n]
checker = ((x // 8 + y // 8) % 2).astype(np.float32)
rgb = np.stack([0.2 + 0.7 * checker, 0.2 + 0.5 * x / n, 0.8 - 0.6 * checker * y / n], -1)
img = (np.clip(rgb, 0, 1) * 255 + 0.5).astype(np.uint8)
mi.Bitmap(img, mi.Bitmap.PixelFormat.RGB).write(str(out / "checker.png"))
