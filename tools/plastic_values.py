#!/usr/bin/env python3
"""Prints the Mitsuba 3 values that tests/test_plastics.cpp compares with.

    .venv/bin/python tools/plastic_values.py

First MitsubaCases: eval, pdf and (for `plastic`) the specular sample at u1 = 0 of `plastic`
and `roughplastic` at a few local directions. Then MitsubaTables: `roughplastic`'s internal
reflectance and transmittance at cosines 1, 8, 32 and 50 / 63, recovered from its eval with a
nonlinear base of reflectance (0.5, 1, 1) and no specular lobe: the red/green ratio is
0.5 (1 - R_int) / (1 - R_int / 2), and green at normal incidence is T(1)^2 / (pi eta^2 (1 - R_int)).
"""
import math

import mitsuba as mi

mi.set_variant("scalar_rgb")
CTX = mi.BSDFContext()
DIRECTIONS = [(0.8, 0.3, 0.8, 0.3 + math.pi), (0.8, 0.3, 0.75, 0.35 + math.pi),
              (0.5, 1.0, 0.9, 2.0), (0.2, 0.0, 0.25, math.pi + 0.1), (0.95, 0.0, 0.3, 1.5)]
RGB = {"type": "rgb", "value": [0.2, 0.5, 0.8]}
CASES = [
    ("plastic", {}, ""),
    ("plastic", {"diffuse_reflectance": RGB, "nonlinear": True},
     '<rgb name="diffuse_reflectance" value="0.2, 0.5, 0.8"/><boolean name="nonlinear" value="true"/>'),
    ("plastic", {"int_ior": 1.9, "ext_ior": "water", "diffuse_reflectance": {"type": "rgb", "value": 0.7}},
     '<float name="int_ior" value="1.9"/><string name="ext_ior" value="water"/><rgb name="diffuse_reflectance" value="0.7"/>'),
    ("roughplastic", {}, ""),
    ("roughplastic", {"distribution": "ggx", "alpha": 0.3, "diffuse_reflectance": RGB, "nonlinear": True},
     '<string name="distribution" value="ggx"/><float name="alpha" value="0.3"/><rgb name="diffuse_reflectance" value="0.2, 0.5, 0.8"/><boolean name="nonlinear" value="true"/>'),
    ("roughplastic", {"alpha": 0.4, "int_ior": 1.9, "sample_visible": False},
     '<float name="alpha" value="0.4"/><float name="int_ior" value="1.9"/><boolean name="sample_visible" value="false"/>'),
    ("roughplastic", {"distribution": "ggx", "alpha": 0.05, "specular_reflectance": {"type": "rgb", "value": 0.6}},
     '<string name="distribution" value="ggx"/><float name="alpha" value="0.05"/><rgb name="specular_reflectance" value="0.6"/>'),
]
TABLES = [("beckmann", 0.05, 1.49), ("beckmann", 0.05, 0.8), ("beckmann", 0.1, 1.49),
          ("beckmann", 0.4, 1.49), ("beckmann", 0.4, 0.8), ("ggx", 0.05, 1.49), ("ggx", 0.05, 0.8),
          ("ggx", 0.1, 1.49), ("ggx", 0.4, 1.49), ("ggx", 0.4, 0.8)]


def direction(cos_theta, phi):
    s = math.sqrt(1 - cos_theta * cos_theta)
    return mi.Vector3f(s * math.cos(phi), s * math.sin(phi), cos_theta)


def cases():
    for kind, params, xml in CASES:
        bsdf = mi.load_dict(dict(type=kind, **params))
        print(f'    {{"{kind}", R"({xml})",\n     {{')
        for ci, pi, co, po in DIRECTIONS:
            si = mi.SurfaceInteraction3f()
            si.wi = direction(ci, pi)
            wo = direction(co, po)
            f, pdf = bsdf.eval(CTX, si, wo), bsdf.pdf(CTX, si, wo)
            bs, w = bsdf.sample(CTX, si, 0.0, mi.Point2f(0.5, 0.5))
            spec = (bs.pdf, w[1]) if kind == "plastic" else (0, 0)
            print(f"      {{{ci:.9g}, {pi:.9g}, {co:.9g}, {po:.9g}, "
                  f"{{{f[0]:.7g}, {f[1]:.7g}, {f[2]:.7g}}}, {pdf:.7g}, {spec[0]:.7g}, {spec[1]:.7g}}},")
        print("     }},")


def tables():
    for dist, alpha, ior in TABLES:
        bsdf = mi.load_dict({"type": "roughplastic", "distribution": dist, "alpha": alpha,
                             "int_ior": ior, "nonlinear": True,
                             "diffuse_reflectance": {"type": "rgb", "value": [0.5, 1, 1]},
                             "specular_reflectance": {"type": "rgb", "value": 0.0}})

        def f(ci):
            si = mi.SurfaceInteraction3f()
            si.wi = direction(ci, 0)
            return bsdf.eval(CTX, si, mi.Vector3f(0, 0, 1))

        q = f(1)[0] / f(1)[1]
        r_int = (1 - 2 * q) / (1 - q)
        eta = ior / 1.000277
        t1 = math.sqrt(f(1)[1] * (1 - r_int) * math.pi * eta * eta)
        t = [f(c)[1] / f(1)[1] * t1 for c in (1 / 63, 8 / 63, 32 / 63, 50 / 63)]
        print(f'    {{"{dist}", {alpha:g}, {ior:g}, {r_int:.6f}, {{{", ".join(f"{x:.6f}" for x in t)}}}}},')


if __name__ == "__main__":
    print("MitsubaCases:")
    cases()
    print("MitsubaTables:")
    tables()
