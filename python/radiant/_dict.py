"""Scenes as nested dicts (Mitsuba 3's load_dict conventions), written out as the XML the core's
parser reads, so that a dict scene and its file go through the same code."""

import numbers
import types
from xml.sax.saxutils import quoteattr

import numpy as np


class _chain:
    """A method that also works on the class, as Mitsuba's older static constructors did:
    ``ScalarTransform4f.translate(v)`` is ``ScalarTransform4f().translate(v)``."""

    def __init__(self, f):
        self.f = f
        self.__doc__ = f.__doc__

    def __get__(self, obj, cls):
        return types.MethodType(self.f, obj if obj is not None else cls())


def _vec3(v, what):
    if isinstance(v, numbers.Real) and not isinstance(v, bool):
        return [float(v)] * 3
    a = np.asarray(v, dtype=np.float64)
    if a.shape != (3,):
        raise ValueError(f"{what} needs 3 numbers, got {v!r}")
    return [float(x) for x in a]


def _num(x):
    return repr(float(x))


def _nums(v):
    return " ".join(_num(x) for x in v)


class ScalarTransform4f:
    """A transform built as in Mitsuba 3: each call multiplies on the right, so
    ``ScalarTransform4f().translate(t).scale(s)`` scales first, then translates."""

    def __init__(self, matrix=None):
        self._ops = []
        if matrix is not None:
            m = np.asarray(matrix, dtype=np.float64)
            if m.shape != (4, 4):
                raise ValueError(f"ScalarTransform4f needs a 4x4 matrix, got shape {m.shape}")
            self._ops.append(("matrix", m))

    def _then(self, op):
        t = ScalarTransform4f()
        t._ops = self._ops + [op]
        return t

    @_chain
    def translate(self, v):
        return self._then(("translate", _vec3(v, "translate")))

    @_chain
    def scale(self, v):
        return self._then(("scale", _vec3(v, "scale")))

    @_chain
    def rotate(self, axis, angle):
        """Rotation by ``angle`` degrees about ``axis``."""
        return self._then(("rotate", _vec3(axis, "rotate axis"), float(angle)))

    @_chain
    def look_at(self, origin, target, up=(0, 1, 0)):
        return self._then(("lookat", _vec3(origin, "look_at origin"),
                           _vec3(target, "look_at target"), _vec3(up, "look_at up")))

    def __matmul__(self, other):
        if not isinstance(other, ScalarTransform4f):
            return NotImplemented
        t = ScalarTransform4f()
        t._ops = self._ops + other._ops
        return t

    def __repr__(self):
        return "ScalarTransform4f(" + " @ ".join(op[0] for op in self._ops) + ")"

    def _xml(self):
        """The operations as <transform> children: the XML applies the first child first."""
        out = []
        for op in reversed(self._ops):
            if op[0] == "matrix":
                out.append(f'<matrix value="{_nums(op[1].ravel())}"/>')
            elif op[0] == "rotate":
                out.append(f'<rotate value="{_nums(op[1])}" angle="{_num(op[2])}"/>')
            elif op[0] == "lookat":
                out.append(f'<lookat origin="{_nums(op[1])}" target="{_nums(op[2])}" '
                           f'up="{_nums(op[3])}"/>')
            else:
                out.append(f'<{op[0]} value="{_nums(op[1])}"/>')
        return out


# Mitsuba's spectrum objects, written as <spectrum type=...> rather than as plugins.
_SPECTRUM_TYPES = {"uniform", "d65", "blackbody", "srgb", "regular", "irregular"}


class _Writer:
    def __init__(self, plugin_kind):
        self.plugin_kind = plugin_kind
        self.lines = []
        self.where = []

    def line(self, text, where):
        self.lines.append(text)
        self.where.append(where)

    def scene(self, d):
        if not isinstance(d, dict):
            raise TypeError(f"load_dict: expected a dict, got {type(d).__name__}")
        if d.get("type") != "scene":
            raise ValueError("load_dict: the top-level dict must have 'type': 'scene' (radiant "
                             "loads whole scenes)")
        self.line('<scene version="3.0.0">', "dict")
        for key, value in d.items():
            if key == "type":
                continue
            where = f"dict[{key!r}]"
            if not isinstance(key, str):
                raise TypeError(f"load_dict: {where}: keys must be str")
            if not isinstance(value, dict) or value.get("type") in (None, "rgb", "spectrum",
                                                                    "ref"):
                raise ValueError(f"load_dict: {where}: a scene holds objects (dicts with a "
                                 f"plugin 'type'), got {value!r}")
            self.object(None, value, where, value.get("id", key))
        self.line("</scene>", "dict")
        return "\n".join(self.lines) + "\n", self.where

    def object(self, name, d, where, id=None):
        kind_type = d.get("type")
        if not isinstance(kind_type, str):
            raise ValueError(f"load_dict: {where}: an object needs a 'type' (a plugin name)")
        try:
            tag = "spectrum" if kind_type in _SPECTRUM_TYPES else self.plugin_kind(kind_type)
        except Exception as e:
            raise type(e)(f"{where}: {e}") from None
        attrs = f"type={quoteattr(kind_type)}"
        if name is not None:
            attrs += f" name={quoteattr(name)}"
        if id is not None:
            if not isinstance(id, str):
                raise TypeError(f"load_dict: {where}['id'] must be a str")
            attrs += f" id={quoteattr(id)}"
        self.line(f"<{tag} {attrs}>", where)
        for key, value in d.items():
            if key in ("type", "id"):
                continue
            if not isinstance(key, str):
                raise TypeError(f"load_dict: {where}: keys must be str, got {key!r}")
            if kind_type == "srgb" and key == "color" and isinstance(value, (list, tuple,
                                                                             np.ndarray)):
                value = {"type": "rgb", "value": value}
            self.entry(key, value, f"{where}[{key!r}]")
        self.line(f"</{tag}>", where)

    def entry(self, key, value, where):
        n = quoteattr(key)
        if isinstance(value, dict):
            t = value.get("type")
            if t == "rgb":
                self.extra_keys(value, {"type", "value"}, where)
                v = value.get("value")
                self.line(f'<rgb name={n} value="{_nums(_vec3(v, where))}"/>', where)
            elif t == "spectrum":
                self.spectrum(n, value, where)
            elif t == "ref":
                self.extra_keys(value, {"type", "id"}, where)
                if not isinstance(value.get("id"), str):
                    raise ValueError(f"load_dict: {where}: a ref needs an 'id' (str)")
                self.line(f"<ref name={n} id={quoteattr(value['id'])}/>", where)
            else:
                self.object(key, value, where)
        elif isinstance(value, (bool, np.bool_)):
            self.line(f'<boolean name={n} value="{"true" if value else "false"}"/>', where)
        elif isinstance(value, (int, np.integer)):
            self.line(f'<integer name={n} value="{int(value)}"/>', where)
        elif isinstance(value, (float, np.floating)):
            self.line(f'<float name={n} value="{_num(value)}"/>', where)
        elif isinstance(value, str):
            self.line(f"<string name={n} value={quoteattr(value)}/>", where)
        elif isinstance(value, ScalarTransform4f):
            self.transform(n, value, where)
        elif isinstance(value, (list, tuple, np.ndarray)):
            a = np.asarray(value, dtype=np.float64)
            if a.shape == (3,):
                self.line(f'<point name={n} value="{_nums(a)}"/>', where)
            elif a.shape == (4, 4):
                self.transform(n, ScalarTransform4f(a), where)
            else:
                raise ValueError(f"load_dict: {where}: a list must be 3 numbers (a point or "
                                 f"vector) or a 4x4 matrix, got shape {a.shape}")
        else:
            raise TypeError(f"load_dict: {where}: cannot use a {type(value).__name__} as a "
                            f"scene parameter")

    def transform(self, n, t, where):
        self.line(f"<transform name={n}>", where)
        for op in t._xml():
            self.line(op, where)
        self.line("</transform>", where)

    def spectrum(self, n, d, where):
        self.extra_keys(d, {"type", "value", "filename"}, where)
        if "filename" in d:
            self.line(f"<spectrum name={n} filename={quoteattr(str(d['filename']))}/>", where)
            return
        v = d.get("value")
        if isinstance(v, numbers.Real) and not isinstance(v, bool):
            self.line(f'<spectrum name={n} value="{_num(v)}"/>', where)
            return
        try:
            pairs = ", ".join(f"{_num(w)}:{_num(x)}" for w, x in v)
        except (TypeError, ValueError):
            raise ValueError(f"load_dict: {where}: a spectrum's value is a number or a list of "
                             f"(wavelength, value) pairs") from None
        self.line(f'<spectrum name={n} value="{pairs}"/>', where)

    @staticmethod
    def extra_keys(d, allowed, where):
        extra = sorted(set(d) - allowed)
        if extra:
            raise ValueError(f"load_dict: {where}: unexpected key(s) {', '.join(extra)} in a "
                             f"'{d['type']}' entry")


def dict_to_xml(scene, plugin_kind):
    """The XML text of a dict scene, and for each of its lines the dict entry it came from."""
    return _Writer(plugin_kind).scene(scene)
