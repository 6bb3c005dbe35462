"""Every call of the module, on small renders."""
import struct

import numpy as np
import pytest

import radiant


@pytest.fixture(scope="module")
def small(cornell):
    return radiant.load_file(cornell, res=32, spp=4)


def test_load_file_params(small):
    assert (small.width, small.height, small.spp, small.integrator) == (32, 32, 4, "path")
    assert "cornell-box.xml" in repr(small)


def test_load_string(source):
    s = radiant.load_string('<scene version="3.0.0"><default name="w" value="8"/>'
                            '<sensor type="perspective"><film type="hdrfilm">'
                            '<integer name="width" value="$w"/><integer name="height" value="4"/>'
                            '</film></sensor></scene>', w=16)
    assert (s.width, s.height) == (16, 4)


def test_render_another_sensor():
    film = ('<film type="hdrfilm"><integer name="width" value="{}"/>'
            '<integer name="height" value="4"/></film>')
    s = radiant.load_string('<scene version="3.0.0"><emitter type="constant"/>'
                            f'<sensor type="perspective">{film.format(8)}</sensor>'
                            f'<sensor type="orthographic">{film.format(6)}</sensor></scene>')
    assert radiant.render(s, spp=1).width == 8
    assert radiant.render(s, spp=1, sensor=1).width == 6
    with pytest.raises(radiant.SceneError, match="the scene has 2"):
        radiant.render(s, spp=1, sensor=2)


def test_render_image(small):
    img = radiant.render(small, spp=2, seed=5, threads=1)
    assert img.channels == ["R", "G", "B"] and img.shape == (32, 32, 3)
    assert (img.width, img.height) == (32, 32)
    md = img.metadata
    assert md["radiant:spp"] == "2" and md["radiant:seed"] == "5"
    assert md["radiant:integrator"] == "path" and md["radiant:interrupted"] == "false"
    assert small.spp == 4, "a render's spp must not stay on the scene"
    a = np.asarray(img)
    assert a.dtype == np.float32 and a.shape == (32, 32, 3) and a.mean() > 0


def test_same_seed_same_bits_any_threads(small):
    a = np.asarray(radiant.render(small, seed=3, threads=1))
    b = np.asarray(radiant.render(small, seed=3, threads=2))
    c = np.asarray(radiant.render(small, seed=4, threads=2))
    assert np.array_equal(a, b) and not np.array_equal(a, c)


def test_buffer_is_not_a_copy(small):
    img = radiant.render(small)
    a, b = np.asarray(img), np.asarray(img)
    assert np.shares_memory(a, b)
    a[0, 0, 0] = 123.0
    assert b[0, 0, 0] == 123.0 and memoryview(img)[0, 0, 0] == 123.0
    d = np.from_dlpack(img)
    assert np.shares_memory(d, a) and d.shape == (32, 32, 3)
    assert img.__dlpack_device__() == (1, 0)


def test_integrator_override(small):
    img = radiant.render(small, integrator="direct")
    assert img.metadata["radiant:integrator"] == "direct"
    assert small.integrator == "path"


def test_progress_and_stop(small):
    seen = []
    radiant.render(small, progress=seen.append)
    assert seen and seen[-1] == 1.0 and seen == sorted(seen)
    for integrator in ("ptracer", "sppm"):
        seen = []
        radiant.render(small, spp=1, integrator=integrator, progress=seen.append)
        assert seen and seen[-1] == 1.0, integrator
    img = radiant.render(small, spp=64, progress=lambda f: False)
    assert img.metadata["radiant:interrupted"] == "true"
    assert np.asarray(img).shape == (32, 32, 3)


def test_progress_exception_propagates(small):
    def boom(f):
        raise RuntimeError("from progress")
    with pytest.raises(RuntimeError, match="from progress"):
        radiant.render(small, progress=boom)


def test_budgets(small):
    # The budgets of the progressive loop: time stops before a pass that would end late,
    # target_error after the pass whose estimated relMSE is below it; spp stays the cap.
    timed = radiant.render(small, spp=1 << 20, time=0.5)
    assert timed.metadata["radiant:stopped_by"] == "time"
    assert int(timed.metadata["radiant:spp"]) < 1 << 20
    err = radiant.render(small, spp=1 << 20, target_error=0.05)
    assert err.metadata["radiant:stopped_by"] == "error"
    assert float(err.metadata["radiant:error_estimate"]) <= 0.05
    capped = radiant.render(small, spp=8, target_error=1e-9)
    assert capped.metadata["radiant:stopped_by"] == "spp"
    assert capped.metadata["radiant:spp"] == "8"


def test_repr_png(small):
    png = radiant.render(small)._repr_png_()
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    assert struct.unpack(">II", png[16:24]) == (32, 32)


def test_write_read(small, tmp_path):
    img = radiant.render(small)
    radiant.write(tmp_path / "a.exr", img)
    back = radiant.read(tmp_path / "a.exr")
    assert back.channels == img.channels
    assert np.array_equal(np.asarray(back), np.asarray(img))
    assert back.metadata["radiant:spp"] == "4"
    radiant.write(str(tmp_path / "a.png"), img, view="filmic")
    png = radiant.read(tmp_path / "a.png")
    assert png.shape == (32, 32, 3) and np.asarray(png).max() <= 1.0
    radiant.write(tmp_path / "b.exr", np.ones((4, 5, 3), np.float32))
    assert radiant.read(tmp_path / "b.exr").shape == (4, 5, 3)


def test_image_from_array():
    img = radiant.Image(np.zeros((2, 3, 2)), channels=["a", "b"], metadata={"k": "v"})
    assert img.channels == ["a", "b"] and img.metadata == {"k": "v"} and img.shape == (2, 3, 2)
    assert radiant.Image(np.zeros((2, 3))).channels == ["Y"]
    with pytest.raises(ValueError, match="name the 5 channels"):
        radiant.Image(np.zeros((2, 3, 5)))


def test_compare(source):
    s = radiant.load_file(str(source / "scenes/validation/caustic.xml"))
    moment = radiant.load_string(
        open(source / "scenes/validation/caustic.xml").read().replace(
            '<integrator type="path">',
            '<integrator type="moment"><integrator type="path">').replace(
            "</integrator>", "</integrator></integrator>", 1),
        base_dir=str(source / "scenes/validation"))
    ref, ref_var = (str(source / "scenes/refs" / f) for f in ("caustic.exr", "caustic-var.exr"))
    good = radiant.compare(radiant.render(moment, spp=64), ref, ref_var=ref_var)
    assert good.passed and good.pixels_ok and good.global_ok and good.test_noise == "own"
    assert 0 <= good.relmse < 1 and good.pass_fraction > 0.99 and "pass" in good.summary.lower()
    assert good.p_values.shape[:2] == (64, 64) and good.difference.shape == (64, 64, 3)
    dark = np.asarray(radiant.render(s, spp=64)) * 0.8
    bad = radiant.compare(radiant.Image(dark, metadata={"radiant:spp": "64"}), ref,
                          ref_var=ref_var)
    assert not bad.passed and bad.bias < 0 and bad.global_p < 0.01
    assert "CompareResult" in repr(bad)


def test_converge(source):
    ref, var = (str(source / "scenes/refs" / f) for f in ("caustic.exr", "caustic-var.exr"))
    s = radiant.load_file(str(source / "scenes/validation/caustic.xml"))
    res = radiant.converge(s, ref, var, integrators=["path", "sppm"], budget=0.5, max_spp=8)
    assert set(res) == {"path", "sppm"}
    for series in res.values():
        assert isinstance(series.seconds, np.ndarray) and series.spp.dtype == np.int64
        assert list(series.spp) == [1, 2, 4, 8][:len(series.spp)] and len(series.spp) >= 1
        assert (series.seconds > 0).all() and np.isfinite(series.relmse).all()
    path = res["path"]
    assert path.relmse[0] > path.relmse[-1] or len(path.spp) == 1


def test_converge_matches_program(source, program, tmp_path):
    """The same seeds as `radiant converge`: the same relMSE at each sample count."""
    import csv
    import subprocess
    scene = str(source / "scenes/validation/caustic.xml")
    ref, var = (str(source / "scenes/refs" / f) for f in ("caustic.exr", "caustic-var.exr"))
    subprocess.run([program, "converge", scene, "--ref", ref, "--ref-var", var, "--integrators",
                    "path", "--max-spp", "4", "--budget", "100", "-o", str(tmp_path)],
                   check=True, capture_output=True)
    rows = list(csv.DictReader(open(tmp_path / "radiant.csv")))
    res = radiant.converge(scene, ref, var, budget=100, max_spp=4)["path"]
    assert [int(r["spp"]) for r in rows] == list(res.spp) == [1, 2, 4]
    for r, e in zip(rows, res.relmse):
        assert float(r["relmse"]) == pytest.approx(e, rel=1e-5)


def test_plugins():
    ps = radiant.plugins()
    names = {p.name: p for p in ps}
    assert names["path"].kind == "integrator" and names["diffuse"].kind == "bsdf"
    assert names["sphere"].kind == "shape" and all(p.description for p in ps)
    assert len(ps) == len(names) > 40


def test_compare_sample_counts(source):
    """Explicit sample counts replace the metadata's: a mean without a variance of its own is
    judged with the reference's noise at the render's count."""
    ref, var = (str(source / "scenes/refs" / f) for f in ("caustic.exr", "caustic-var.exr"))
    img = np.asarray(radiant.read(ref))
    r = radiant.compare(img, ref, ref_var=var, test_spp=64, ref_spp=1024)
    assert r.test_noise == "from_reference" and r.passed
    assert radiant.compare(img, ref, ref_var=var).test_noise == "ignored"


def test_converge_progress_and_stop(source):
    ref, var = (str(source / "scenes/refs" / f) for f in ("caustic.exr", "caustic-var.exr"))
    seen = []
    res = radiant.converge(str(source / "scenes/validation/caustic.xml"), ref, var,
                           budget=0.2, max_spp=4, progress=seen.append)
    assert seen and all(0 <= f <= 1 for f in seen) and len(res["path"].spp) >= 1
    res = radiant.converge(str(source / "scenes/validation/caustic.xml"), ref, var,
                           integrators=["path", "direct"], budget=5, progress=lambda f: False)
    assert sum(len(s.spp) for s in res.values()) < 10
