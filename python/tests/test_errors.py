"""Scene errors carry the program's one line; misuse raises TypeError or ValueError."""
import subprocess

import numpy as np
import pytest

import radiant

BAD = ('<scene version="3.0.0">\n  <shape type="sphere">\n'
       '    <float name="radius" value="x"/>\n  </shape>\n</scene>\n')


def test_scene_error_is_the_programs_line(tmp_path, program):
    f = tmp_path / "bad.xml"
    f.write_text(BAD)
    with pytest.raises(radiant.SceneError) as e:
        radiant.load_file(f)
    msg = str(e.value)
    assert msg.startswith(f"{f}:3:") and "\n" not in msg
    r = subprocess.run([program, "render", str(f), "-q"], capture_output=True, text=True)
    assert r.stderr.strip() == f"radiant: error: {msg}"
    assert isinstance(e.value, radiant.Error) and isinstance(e.value, RuntimeError)


def test_scene_errors(tmp_path):
    with pytest.raises(radiant.SceneError, match="cannot read scene file"):
        radiant.load_file(tmp_path / "missing.xml")
    with pytest.raises(radiant.SceneError, match=r"<string>:1:\d+: .*unknown element <shpe>"):
        radiant.load_string('<scene version="3.0.0"><shpe/></scene>')
    with pytest.raises(radiant.SceneError, match="undefined parameter"):
        radiant.load_string('<scene version="3.0.0"><shape type="sphere">'
                            '<float name="radius" value="$r"/></shape></scene>')


def test_read_error(tmp_path):
    with pytest.raises(radiant.Error, match="missing.exr"):
        radiant.read(tmp_path / "missing.exr")


@pytest.fixture(scope="module")
def scene(cornell):
    return radiant.load_file(cornell, res=8, spp=1)


@pytest.mark.parametrize("call, error, match", [
    (lambda s: radiant.load_file(3), TypeError, "path"),
    (lambda s: radiant.load_file("x.xml", res=[1]), TypeError, "res="),
    (lambda s: radiant.load_string(b"<scene/>"), TypeError, "xml must be a str"),
    (lambda s: radiant.render("scene.xml"), TypeError, "radiant.Scene"),
    (lambda s: radiant.render(s, spp=0), ValueError, "spp must be at least 1"),
    (lambda s: radiant.render(s, spp=2.5), TypeError, "spp must be an integer"),
    (lambda s: radiant.render(s, seed=-1), ValueError, "seed"),
    (lambda s: radiant.render(s, threads=-2), ValueError, "threads"),
    (lambda s: radiant.render(s, threads=True), TypeError, "threads"),
    (lambda s: radiant.render(s, integrator=3), TypeError, "plugin name"),
    (lambda s: radiant.render(s, integrator="nope"), radiant.SceneError, "nope"),
    (lambda s: radiant.render(s, progress=1), TypeError, "callable"),
    (lambda s: radiant.render(s, time=-1), ValueError, "positive"),
    (lambda s: radiant.render(s, time="1"), TypeError, "number"),
    (lambda s: radiant.render(s, sppp=4), TypeError, "sppp"),
    (lambda s: radiant.write("x.exr", 3), TypeError, "image"),
    (lambda s: radiant.write("x.exr", np.zeros((2, 2, 3)), view=1), TypeError, "view"),
    (lambda s: radiant.write("/nonexistent/x.exr", np.zeros((2, 2, 3))), radiant.Error, "x.exr"),
    (lambda s: radiant.write("x.tiff2", np.zeros((2, 2, 3))), radiant.Error, "tiff2"),
    (lambda s: radiant.read(None), TypeError, "path"),
    (lambda s: radiant.compare(1, 2), TypeError, "compare: test"),
    (lambda s: radiant.compare(np.zeros((2, 2, 3)), np.zeros((3, 3, 3))), radiant.Error, "siz"),
    (lambda s: radiant.converge(s, np.zeros((2, 2, 3)), np.zeros((2, 2, 3)), integrators="path"),
     TypeError, "list"),
    (lambda s: radiant.converge(s, np.zeros((2, 2, 3)), np.zeros((2, 2, 3)), integrators=[]),
     ValueError, "empty"),
    (lambda s: radiant.converge(s, np.zeros((2, 2, 3)), np.zeros((2, 2, 3)), budget=0),
     ValueError, "budget"),
    (lambda s: radiant.Image(np.zeros(3)), ValueError, "shape"),
    (lambda s: radiant.Image("pixels"), (TypeError, ValueError), "."),
])
def test_misuse(scene, call, error, match):
    with pytest.raises(error, match=match):
        call(scene)
