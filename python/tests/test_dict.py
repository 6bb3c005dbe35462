"""load_dict: Mitsuba 3's dict conventions, and every validation scene as a dict renders the same
bits as its file."""
import numpy as np
import pytest

import radiant
from conftest import SOURCE
from scene_dict import scene_dict


def _list_scenes():
    """Each distinct (file, -D overrides, integrator) of scenes/validation/list.txt."""
    seen = {}
    for line in open(SOURCE / "scenes/validation/list.txt"):
        f = line.split()
        if not f or f[0].startswith("#"):
            continue
        defines = dict(t.split("=", 1) for t in f[2:] if not t.startswith("!"))
        integrator = next((t.split("=", 1)[1] for t in f[2:] if t.startswith("!integrator=")),
                          "volpath" if "!volpath" in f else None)
        key = (f[1], tuple(sorted(defines.items())), integrator)
        seen.setdefault(key, f[0])
    return [pytest.param(k, id=name) for k, name in seen.items()]


@pytest.mark.parametrize("entry", _list_scenes())
def test_dict_renders_like_file(entry):
    file, defines, integrator = entry
    path = str(SOURCE / file)
    from_file = radiant.load_file(path, **dict(defines))
    from_dict = radiant.load_dict(scene_dict(path, **dict(defines)))
    a = np.asarray(radiant.render(from_file, spp=4, seed=7, integrator=integrator))
    b = np.asarray(radiant.render(from_dict, spp=4, seed=7, integrator=integrator))
    assert a.shape == b.shape and a.any()
    assert np.array_equal(a.view(np.uint32), b.view(np.uint32))


def _tiny(**extra):
    d = {
        "type": "scene",
        "integrator": {"type": "path", "max_depth": 3},
        "sensor": {
            "type": "perspective",
            "fov": 40.0,
            "to_world": radiant.ScalarTransform4f.look_at(origin=[0, 0, 4], target=[0, 0, 0],
                                                          up=[0, 1, 0]),
            "film": {"type": "hdrfilm", "width": 16, "height": 12},
            "sampler": {"type": "independent", "sample_count": 4},
        },
        "light": {"type": "constant", "radiance": {"type": "rgb", "value": [1.0, 0.9, 0.8]}},
        "mat": {"type": "diffuse", "reflectance": {"type": "rgb", "value": 0.5}},
        "ball": {"type": "sphere", "center": [0, 0, 0], "radius": 1.0,
                 "bsdf": {"type": "ref", "id": "mat"}},
    }
    d.update(extra)
    return d


def test_load_dict_conventions():
    s = radiant.load_dict(_tiny())
    assert (s.width, s.height, s.spp, s.integrator) == (16, 12, 4, "path")
    img = np.asarray(radiant.render(s))
    assert img.shape == (12, 16, 3) and img[6, 8].sum() > 0


def test_transforms_compose_like_mitsuba():
    """ScalarTransform4f calls multiply on the right: translate(t).scale(s) scales first."""
    T = radiant.ScalarTransform4f
    a = radiant.load_dict(_tiny(box={"type": "cube", "to_world": T().translate([1.2, 0.7, 1]).scale(
        0.3).rotate([0, 1, 0], 30)}))
    b = radiant.load_dict(_tiny(box={"type": "cube", "to_world": T.translate([1.2, 0.7, 1]) @ T.scale(
        [0.3, 0.3, 0.3]) @ T.rotate([0, 1, 0], 30)}))
    m = np.array([[0.3, 0, 0, 1.2], [0, 0.3, 0, 0.7], [0, 0, 0.3, 1], [0, 0, 0, 1]])
    c = radiant.load_dict(_tiny(box={"type": "cube", "to_world": m}))
    d = radiant.load_dict(_tiny(box={"type": "cube", "to_world": T(m)}))
    ia, ib = np.asarray(radiant.render(a)), np.asarray(radiant.render(b))
    ic, id_ = np.asarray(radiant.render(c)), np.asarray(radiant.render(d))
    assert np.array_equal(ia, ib) and np.array_equal(ic, id_) and not np.array_equal(ia, ic)
    assert "translate" in repr(T().translate([1, 2, 3]))


def test_spectrum_entries():
    s = radiant.load_dict(_tiny(light={"type": "constant",
                                       "radiance": {"type": "spectrum", "value": 1.0}}))
    assert np.asarray(radiant.render(s)).mean() > 0
    s = radiant.load_dict(_tiny(light={"type": "constant", "radiance": {
        "type": "spectrum", "value": [(400.0, 1.0), (700.0, 2.0)]}}))
    assert np.asarray(radiant.render(s)).mean() > 0


def test_dict_errors_name_the_entry():
    with pytest.raises(radiant.SceneError, match=r"dict\['ball'\]\['radius'\]"):
        radiant.load_dict(_tiny(ball={"type": "sphere", "radius": "big"}))
    with pytest.raises(radiant.SceneError, match=r"dict\['ball'\].*unused|dict\['ball'\].*radus"):
        radiant.load_dict(_tiny(ball={"type": "sphere", "radus": 1.0}))
    with pytest.raises(radiant.SceneError, match=r"dict\['ball'\]: .*sphere"):
        radiant.load_dict(_tiny(ball={"type": "spheer"}))
    with pytest.raises(radiant.SceneError, match="unknown id 'nope'"):
        radiant.load_dict(_tiny(ball={"type": "sphere", "bsdf": {"type": "ref", "id": "nope"}}))


@pytest.mark.parametrize("scene, error, match", [
    ([], TypeError, "expected a dict"),
    ({"type": "sphere"}, ValueError, "'type': 'scene'"),
    ({"type": "scene", "x": 1}, ValueError, r"dict\['x'\]: a scene holds objects"),
    ({"type": "scene", "x": {"radius": 1}}, ValueError, r"a scene holds objects"),
    ({"type": "scene", "s": {"type": "sphere", "center": [1, 2]}}, ValueError, "3 numbers"),
    ({"type": "scene", "s": {"type": "sphere", "center": object()}}, TypeError, "cannot use"),
    ({"type": "scene", "s": {"type": "sphere", 3: 1}}, TypeError, "keys must be str"),
    ({"type": "scene", "s": {"type": "sphere", "bsdf": {"type": "ref"}}}, ValueError, "'id'"),
    ({"type": "scene", "s": {"type": "sphere", "c": {"type": "rgb", "v": 1}}}, ValueError,
     "unexpected key"),
])
def test_dict_misuse(scene, error, match):
    with pytest.raises(error, match=match):
        radiant.load_dict(scene)


def test_base_dir_resolves_file_names(source, tmp_path, monkeypatch):
    checker = {"type": "diffuse", "reflectance": {"type": "bitmap",
                                                  "filename": "textures/checker.png"}}
    s = radiant.load_dict(_tiny(mat=checker), base_dir=source / "scenes")
    assert np.asarray(radiant.render(s)).mean() > 0
    monkeypatch.chdir(tmp_path)
    with pytest.raises(radiant.SceneError, match=r"dict\['mat'\]\['reflectance'\].*checker.png"):
        radiant.load_dict(_tiny(mat=checker))
