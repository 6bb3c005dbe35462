"""Test helper: a Mitsuba 3 XML scene file as the nested dict that radiant.load_dict takes, so
that the tests can check that both load the same scene."""

import os
import re
import xml.etree.ElementTree as ET

import radiant

OBJECT_TAGS = {"bsdf", "emitter", "film", "integrator", "medium", "phase", "rfilter", "sampler",
               "sensor", "shape", "texture", "volume"}


def _numbers(s):
    return [float(x) for x in re.split(r"[\s,]+", s.strip()) if x]


def _vec3(e, default):
    if "value" in e.attrib:
        v = _numbers(e.get("value"))
        return v * 3 if len(v) == 1 else v
    return [float(e.get(a, default)) for a in "xyz"]


def _transform(e):
    t = radiant.ScalarTransform4f()
    # XML applies the first child first; ScalarTransform4f's calls multiply on the right.
    for op in reversed(list(e)):
        if op.tag == "translate":
            t = t.translate(_vec3(op, 0))
        elif op.tag == "scale":
            t = t.scale(_vec3(op, 1))
        elif op.tag == "rotate":
            t = t.rotate(_vec3(op, 0), float(op.get("angle")))
        elif op.tag == "lookat":
            t = t.look_at(_numbers(op.get("origin")), _numbers(op.get("target")),
                          _numbers(op.get("up", "0 1 0")))
        elif op.tag == "matrix":
            v = _numbers(op.get("value"))
            n = 4 if len(v) == 16 else 3
            m = [[1.0 if i == j else 0.0 for j in range(4)] for i in range(4)]
            for i in range(n):
                for j in range(n):
                    m[i][j] = v[i * n + j]
            t = t @ radiant.ScalarTransform4f(m)
        else:
            raise ValueError(f"unknown transform operation <{op.tag}>")
    return t


class _Converter:
    def __init__(self, folder, params):
        self.folder = folder
        self.params = dict(params)

    def sub(self, e):
        for k, v in e.attrib.items():
            e.set(k, re.sub(r"\$([A-Za-z0-9_]+)", lambda m: self.params[m.group(1)], v))

    def value(self, e):
        """(key, value) of a property or object element."""
        self.sub(e)
        tag, name = e.tag, e.get("name")
        if tag in OBJECT_TAGS or (tag == "spectrum" and e.get("type")):
            return name, self.obj(e)
        if tag == "ref":
            return name, {"type": "ref", "id": e.get("id")}
        if tag == "integer":
            return name, int(e.get("value"))
        if tag == "float":
            return name, float(e.get("value"))
        if tag == "boolean":
            return name, e.get("value") == "true"
        if tag == "string":
            v = e.get("value")
            if name == "filename" and not os.path.isabs(v):
                v = os.path.join(self.folder, v)
            return name, v
        if tag in ("point", "vector"):
            return name, _vec3(e, 0)
        if tag == "rgb":
            return name, {"type": "rgb", "value": _vec3(e, 0)}
        if tag == "transform":
            for op in e:
                self.sub(op)
            return name, _transform(e)
        raise ValueError(f"scene_dict: unsupported element <{tag}>")

    def obj(self, e):
        d = {"type": e.get("type")}
        if e.get("id"):
            d["id"] = e.get("id")
        counts = {}
        for c in e:
            key, value = self.value(c)
            if key is None:
                counts[c.tag] = counts.get(c.tag, 0) + 1
                key = f"{c.tag}_{counts[c.tag]}"
            d[key] = value
        return d

    def scene(self, root):
        d = {"type": "scene"}
        for c in root:
            if c.tag == "default":
                self.params.setdefault(c.get("name"), c.get("value"))
                continue
            self.sub(c)
            key = c.get("id") or f"{c.tag}_{len(d)}"
            d[key] = self.obj(c)
        return d


def scene_dict(path, **params):
    """The scene file at `path`, with `params` replacing its <default>s, as a load_dict dict."""
    root = ET.parse(path).getroot()
    return _Converter(os.path.dirname(os.path.abspath(path)), params).scene(root)
