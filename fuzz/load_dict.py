"""Fuzz target for the Python module's ``load_dict`` (atheris, libFuzzer's engine for Python).

The input drives the building of a nested dict scene from the plugins the module finds, the
parameter names the sources read, and every kind of value ``load_dict`` takes (numbers, strings,
points, 4x4 matrices, transforms, rgb, spectra, refs, nested objects), wrong kinds and odd
values among them. ``load_dict`` must load it or refuse it with the errors it documents
(SceneError, TypeError, ValueError); any other exception, or a crash in the native core, is a
finding.

    python fuzz/load_dict.py [libFuzzer options] [CORPUS or INPUT...]

tools/fuzz.sh runs it with the module's wheel (build/wheelhouse) and atheris in a venv.
"""
import math
import pathlib
import re
import sys

import atheris

with atheris.instrument_imports():
    import radiant
    from radiant import ScalarTransform4f

ROOT = pathlib.Path(__file__).resolve().parent.parent
PLUGINS = sorted(p.name for p in radiant.plugins()) + ["uniform", "d65", "blackbody", "srgb",
                                                       "regular", "irregular"]
PARAMS = sorted({m for d in ("core", "materials", "integrators", "plugins")
                 for f in (ROOT / d).rglob("*.[ch]pp")
                 for m in re.findall(r'get_[a-z_0-9]+(?:<[a-z_0-9]+>)?\("([a-z_0-9]+)"',
                                     f.read_text(errors="replace"))}) or ["radius"]
FLOATS = [0.0, -0.0, 1.0, -1.0, 0.5, 1e-30, 1e30, 3.4e38, 1e300, math.inf, -math.inf, math.nan]
EXPECTED = (radiant.SceneError, TypeError, ValueError)


def word(fdp, words):
    if fdp.ConsumeIntInRange(0, 7) == 0:
        return fdp.ConsumeUnicodeNoSurrogates(fdp.ConsumeIntInRange(0, 12))
    return words[fdp.ConsumeIntInRange(0, len(words) - 1)]


def number(fdp):
    k = fdp.ConsumeIntInRange(0, 3)
    if k == 0:
        return FLOATS[fdp.ConsumeIntInRange(0, len(FLOATS) - 1)]
    if k == 1:
        return fdp.ConsumeIntInRange(-(1 << 40), 1 << 40)
    return fdp.ConsumeFloat() if k == 2 else fdp.ConsumeRegularFloat()


def numbers(fdp, n):
    return [number(fdp) for _ in range(n)]


def transform(fdp):
    t = ScalarTransform4f()
    for _ in range(fdp.ConsumeIntInRange(0, 3)):
        k = fdp.ConsumeIntInRange(0, 4)
        if k == 0:
            t = t.translate(numbers(fdp, 3))
        elif k == 1:
            t = t.scale(number(fdp) if fdp.ConsumeBool() else numbers(fdp, 3))
        elif k == 2:
            t = t.rotate(numbers(fdp, 3), number(fdp))
        elif k == 3:
            t = t.look_at(numbers(fdp, 3), numbers(fdp, 3), numbers(fdp, 3))
        else:
            t = t @ ScalarTransform4f([numbers(fdp, 4) for _ in range(4)])
    return t


def value(fdp, depth):
    k = fdp.ConsumeIntInRange(0, 13)
    if k == 0:
        return fdp.ConsumeBool()
    if k in (1, 2):
        return number(fdp)
    if k == 3:
        return word(fdp, PLUGINS + PARAMS)
    if k == 4:
        return numbers(fdp, 3)
    if k == 5:
        return [numbers(fdp, 4) for _ in range(4)]
    if k == 6:
        return numbers(fdp, fdp.ConsumeIntInRange(0, 6))
    if k == 7:
        v = number(fdp) if fdp.ConsumeBool() else numbers(fdp, 3)
        return {"type": "rgb", "value": v}
    if k == 8:
        if fdp.ConsumeBool():
            return {"type": "spectrum", "value": number(fdp)}
        return {"type": "spectrum",
                "value": [(number(fdp), number(fdp)) for _ in range(fdp.ConsumeIntInRange(0, 4))]}
    if k == 9:
        return {"type": "ref", "id": word(fdp, PARAMS)}
    if k == 10:
        return transform(fdp)
    if k == 11 and depth < 6:
        return obj(fdp, depth + 1)
    if k == 12:
        return [None, b"\x00", 1j, object(), (), {}][fdp.ConsumeIntInRange(0, 5)]
    return fdp.ConsumeIntInRange(0, 1 << 20)


def obj(fdp, depth):
    d = {"type": word(fdp, PLUGINS)}
    for _ in range(fdp.ConsumeIntInRange(0, 5)):
        d[word(fdp, PARAMS)] = value(fdp, depth)
    if fdp.ConsumeIntInRange(0, 7) == 0:
        d["id"] = word(fdp, PARAMS) if fdp.ConsumeBool() else number(fdp)
    return d


def scene(fdp):
    if fdp.ConsumeIntInRange(0, 31) == 0:
        return value(fdp, 5)
    d = {"type": "scene" if fdp.ConsumeIntInRange(0, 15) else word(fdp, PLUGINS)}
    for i in range(fdp.ConsumeIntInRange(0, 6)):
        d[word(fdp, PARAMS) if fdp.ConsumeIntInRange(0, 3) == 0 else f"o{i}"] = (
            obj(fdp, 1) if fdp.ConsumeIntInRange(0, 7) else value(fdp, 1))
    return d


def test_one_input(data):
    fdp = atheris.FuzzedDataProvider(data)
    d = scene(fdp)
    try:
        radiant.load_dict(d, base_dir=str(ROOT / "scenes"))
    except EXPECTED:
        pass


if __name__ == "__main__":
    atheris.Setup(sys.argv, test_one_input)
    atheris.Fuzz()
