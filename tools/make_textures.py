#!/usr/bin/env python3
"""Writes the small textures the validation scenes use (run with the tools venv):
scenes/textures/sky.exr, a 64x32 lat-long sky with a gradient and a small bright sun, and
scenes/textures/checker.png, a 64x64 sRGB checkerboard with a colour ramp, and the 32x32
heightmap.png, normalmap.png and opacity.png of the wrapper-BSDF scene (normal-bump.xml); for
compat-emitters.xml: slide.png, a 16x8 sRGB picture that reads differently mirrored (the
projector's and the spot's image orientation), and glow.exr, an 8x4 linear radiance
pattern up to 6 for a textured area light."""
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

# Bump and normal maps, 32x32, periodic so that they tile and close around a sphere's seam.
n = 32
t = (np.arange(n) + 0.5) / n
U, V = np.meshgrid(t, t, indexing="xy")
# heightmap.png (grey, read raw): an egg crate of 4x4 bumps, heights in [0, 1].
height = 0.5 + 0.5 * np.cos(2 * np.pi * 4 * U) * np.cos(2 * np.pi * 4 * V)
img = (height * 255 + 0.5).astype(np.uint8)[..., None]
mi.Bitmap(img, mi.Bitmap.PixelFormat.Y).write(str(out / "heightmap.png"))
# normalmap.png (RGB, read raw): tangent-space normals (n + 1) / 2 of a 3x2 wave pattern,
# tilted up to about 35 degrees.
dx = -0.7 * np.cos(2 * np.pi * 3 * U) * np.sin(2 * np.pi * 2 * V)
dy = -0.5 * np.sin(2 * np.pi * 3 * U) * np.cos(2 * np.pi * 2 * V)
nrm = np.stack([dx, dy, np.ones_like(dx)], -1)
nrm /= np.linalg.norm(nrm, axis=-1, keepdims=True)
img = ((nrm + 1) / 2 * 255 + 0.5).astype(np.uint8)
mi.Bitmap(img, mi.Bitmap.PixelFormat.RGB).write(str(out / "normalmap.png"))
# opacity.png (grey, sRGB): opaque, with a 2x2 grid of round holes and a half-opaque band.
d = np.hypot((U * 2) % 1 - 0.5, (V * 2) % 1 - 0.5)
opacity = np.clip((d - 0.22) / 0.06, 0, 1)
opacity[(V > 0.45) & (V < 0.55)] = 0.5
img = (opacity * 255 + 0.5).astype(np.uint8)[..., None]
mi.Bitmap(img, mi.Bitmap.PixelFormat.Y).write(str(out / "opacity.png"))

# slide.png (sRGB, 16x8): a blue field with a red "L" in the top-left quarter and a yellow bar
# along the bottom right; nothing about it is symmetric.
sl = np.zeros((8, 16, 3), np.float32)
sl[...] = [0.15, 0.25, 0.8]
sl[1:6, 2] = [0.95, 0.1, 0.1]
sl[5, 2:6] = [0.95, 0.1, 0.1]
sl[6:8, 9:15] = [0.95, 0.85, 0.1]
sl[2:4, 11:13] = [1, 1, 1]
img = (sl * 255 + 0.5).astype(np.uint8)
mi.Bitmap(img, mi.Bitmap.PixelFormat.RGB).write(str(out / "slide.png"))
# glow.exr (linear, 8x4): a warm ramp with two hot cells.
gy, gx = np.mgrid[0:4, 0:8].astype(np.float32)
glow = np.stack([0.5 + 0.4 * gx, 0.4 + 0.3 * gy, 1.5 - 0.15 * gx], -1)
glow[1, 2] = [6, 5, 2]
glow[2, 6] = [1, 3, 6]
mi.Bitmap(glow.astype(np.float32), mi.Bitmap.PixelFormat.RGB).write(str(out / "glow.exr"))
