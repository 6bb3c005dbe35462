"""radiant: load Mitsuba 3 scenes, render them to NumPy, compare and converge from Python.

The functions are named as in Mitsuba 3 where the concept is the same (``load_file``,
``load_dict``, ``render``). Everything runs through the same core calls as the ``radiant``
program, with the plugins found where the program finds them (``RADIANT_PLUGIN_PATH``, then
the plugins installed beside the core).
"""

import collections
import os

import numpy as np

from . import _radiant
from ._dict import ScalarTransform4f, dict_to_xml
from ._radiant import CompareResult, Error, Image, Scene, SceneError

__version__ = _radiant.__version__
__all__ = [
    "CompareResult", "ConvergeSeries", "Error", "Image", "Plugin", "ScalarTransform4f", "Scene",
    "SceneError", "compare", "converge", "load_dict", "load_file", "load_string", "plugins",
    "read", "render", "write",
]

Plugin = collections.namedtuple("Plugin", "name kind description")
ConvergeSeries = collections.namedtuple("ConvergeSeries", "seconds spp relmse")


def _path(value, what):
    try:
        return os.fspath(value)
    except TypeError:
        raise TypeError(f"{what} must be a path (str or os.PathLike), got "
                        f"{type(value).__name__}") from None


def _defines(params):
    out = {}
    for name, value in params.items():
        if isinstance(value, bool):
            out[name] = "true" if value else "false"
        elif isinstance(value, (int, float, str)):
            out[name] = str(value)
        else:
            raise TypeError(f"scene parameter {name}={value!r}: expected a str, int, float or "
                            f"bool (it replaces a <default>)")
    return out


def _int(value, what, minimum):
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise TypeError(f"{what} must be an integer, got {type(value).__name__}")
    if value < minimum:
        raise ValueError(f"{what} must be at least {minimum}, got {value}")
    return int(value)


def _number(value, what):
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise TypeError(f"{what} must be a number, got {type(value).__name__}")
    if not value > 0:
        raise ValueError(f"{what} must be positive, got {value}")
    return float(value)


def load_file(path, **params):
    """Loads a Mitsuba 3 XML scene; keyword arguments replace its <default>s (``-D name=value``).

    Raises SceneError with the program's one-line message (file:line:col) when it does not load.
    """
    return _radiant.load_file(_path(path, "load_file: path"), _defines(params))


def load_string(xml, base_dir=None, **params):
    """Loads a scene from XML text; relative file names resolve against ``base_dir`` (default:
    the current folder)."""
    if not isinstance(xml, str):
        raise TypeError(f"load_string: xml must be a str, got {type(xml).__name__}")
    base = os.getcwd() if base_dir is None else _path(base_dir, "load_string: base_dir")
    return _radiant.load_string(xml, "<string>", base, _defines(params))


def load_dict(scene, base_dir=None):
    """Loads a scene given as nested dicts, with Mitsuba 3's ``load_dict`` conventions.

    ``{'type': 'scene', 'key': {'type': 'sphere', ...}, ...}``: every entry with a ``type`` is
    an object (the key is its name, and the id of a top-level object); ``{'type': 'rgb',
    'value': [r, g, b]}`` is a colour, ``{'type': 'spectrum', 'value': ...}`` a spectrum,
    ``{'type': 'ref', 'id': ...}`` a reference; ``to_world`` and other transforms are a
    ``ScalarTransform4f`` or a 4x4 matrix; a list of three numbers is a point or vector. Errors
    name the entry, e.g. ``dict['sphere']['bsdf']: ...``.
    """
    xml, where = dict_to_xml(scene, _radiant.plugin_kind)
    base = os.getcwd() if base_dir is None else _path(base_dir, "load_dict: base_dir")
    try:
        return _radiant.load_string(xml, "<dict>", base, {})
    except SceneError as e:
        raise SceneError(_locate(str(e), where)) from None


def _locate(message, where):
    """Replaces the generated XML's <dict>:line:col with the dict entry of that line."""
    prefix = "<dict>:"
    if not message.startswith(prefix):
        return message
    line, _, rest = message[len(prefix):].partition(":")
    _, _, rest = rest.partition(":")
    try:
        entry = where[int(line) - 1]
    except (ValueError, IndexError):
        return message
    return f"{entry}:{rest}"


def render(scene, spp=None, seed=0, threads=0, integrator=None, time=None, target_error=None,
           progress=None, sensor=0):
    """Renders ``scene`` and returns its developed film as an Image.

    ``spp`` and ``seed`` replace the sampler's for this render (``--spp``, ``--seed``),
    ``integrator`` (a plugin name) the scene's integrator, keeping the parameters the new one
    reads (``--integrator``). ``sensor`` picks which of the scene's sensors renders, from 0 in
    file order (``--sensor``, as ``mi.render(scene, sensor=i)``). ``threads`` 0 uses every core. ``progress(fraction)`` is called on
    this thread as the render goes; returning False stops it and returns the image so far
    (metadata ``radiant:interrupted`` is then "true"). Ctrl-C raises KeyboardInterrupt within a
    second and discards the image. The GIL is released while radiant's threads render.
    """
    if not isinstance(scene, Scene):
        raise TypeError(f"render: scene must be a radiant.Scene, got {type(scene).__name__}")
    spp = 0 if spp is None else _int(spp, "render: spp", 1)
    seed = _int(seed, "render: seed", 0)
    threads = _int(threads, "render: threads", 0)
    sensor = _int(sensor, "render: sensor", 0)
    if integrator is None:
        integrator = ""
    elif not isinstance(integrator, str) or not integrator:
        raise TypeError(f"render: integrator must be a plugin name, got {integrator!r}")
    if progress is not None and not callable(progress):
        raise TypeError(f"render: progress must be callable, got {type(progress).__name__}")
    return _radiant.render(scene, spp, seed, threads, integrator, sensor,
                           _number(time, "render: time"),
                           _number(target_error, "render: target_error"), progress)


def _image(value, what):
    if isinstance(value, Image):
        return value
    if isinstance(value, np.ndarray):
        return Image(value)
    if isinstance(value, (str, os.PathLike)):
        return read(value)
    raise TypeError(f"{what} must be a radiant.Image, a NumPy array or a path, got "
                    f"{type(value).__name__}")


def write(path, image, view="sRGB"):
    """Writes an Image (or a HxWxC float array) atomically: .exr linear with its metadata,
    .png/.jpg display-referred through OpenColorIO's ``view`` ("sRGB" or "filmic")."""
    if not isinstance(view, str):
        raise TypeError(f"write: view must be a str, got {type(view).__name__}")
    _radiant.write(_path(path, "write: path"), _image(image, "write: image"), view)


def read(path):
    """Reads an image file (EXR, PNG, JPEG, ...) into an Image with float channels."""
    return _radiant.read(_path(path, "read: path"))


def compare(test, ref, test_var=None, ref_var=None, test_spp=None, ref_spp=None):
    """The statistical test of ``radiant compare``: a render against a reference.

    Each image is an Image, an array or a file; a moment image (R,G,B,m2.R,m2.G,m2.B) carries
    its own variance, otherwise give the per-sample variance image. Sample counts default to the
    images' metadata (radiant:spp, mitsuba:spp). Returns a CompareResult (``.passed``,
    ``.relmse``, ``.pass_fraction``, ``.global_p``, ...).
    """
    def var(v, what):
        return None if v is None else _image(v, what)
    return _radiant.compare(_image(test, "compare: test"), var(test_var, "compare: test_var"),
                            _image(ref, "compare: ref"), var(ref_var, "compare: ref_var"),
                            0 if test_spp is None else _int(test_spp, "compare: test_spp", 1),
                            0 if ref_spp is None else _int(ref_spp, "compare: ref_spp", 1))


def converge(scene, ref, ref_var, integrators=("path",), budget=60, max_spp=65536, threads=0,
             progress=None):
    """Error against time at doubling sample counts, the series ``radiant converge`` writes.

    ``scene`` is a Scene or a scene file, ``ref``/``ref_var`` the reference's mean and
    per-sample variance (Images, arrays or files). Each integrator renders at 1, 2, 4, ... spp
    with the program's seeds until ``budget`` seconds are spent. Returns a dict from integrator
    name to ConvergeSeries(seconds, spp, relmse) of NumPy arrays.
    """
    if not isinstance(scene, Scene):
        scene = load_file(scene)
    if isinstance(integrators, str) or not all(isinstance(i, str) for i in integrators):
        raise TypeError("converge: integrators must be a list of plugin names")
    if not integrators:
        raise ValueError("converge: integrators is empty")
    if progress is not None and not callable(progress):
        raise TypeError(f"converge: progress must be callable, got {type(progress).__name__}")
    series, _ = _radiant.converge(scene, _image(ref, "converge: ref"),
                                  _image(ref_var, "converge: ref_var"), list(integrators),
                                  _number(budget, "converge: budget"),
                                  _int(max_spp, "converge: max_spp", 1),
                                  _int(threads, "converge: threads", 0), progress)
    out = {}
    for name, rows in series:
        a = np.array(rows, dtype=np.float64).reshape(-1, 3)
        out[name] = ConvergeSeries(seconds=a[:, 1], spp=a[:, 0].astype(np.int64),
                                   relmse=a[:, 2])
    return out


def plugins():
    """Every plugin on the search path: a list of Plugin(name, kind, description)."""
    return [Plugin(*p) for p in _radiant.plugins()]


def _image_dlpack(self, **kwargs):
    return np.asarray(self).__dlpack__(**kwargs)


def _image_dlpack_device(self):
    return np.asarray(self).__dlpack_device__()


def _image_repr_png(self):
    return self._png("sRGB")


def _image_repr(self):
    return (f"<radiant.Image {self.width}x{self.height} "
            f"channels={','.join(self.channels)}>")


# The pixels are the Image's own buffer: np.asarray and DLPack consumers see them without a copy.
Image.__dlpack__ = _image_dlpack
Image.__dlpack_device__ = _image_dlpack_device
Image._repr_png_ = _image_repr_png
Image.__repr__ = _image_repr
Image.shape = property(lambda self: (self.height, self.width, len(self.channels)))
