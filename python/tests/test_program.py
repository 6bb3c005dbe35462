"""radiant.render gives the program's EXR bit for bit at the same seed."""
import subprocess

import numpy as np
import pytest

import radiant


@pytest.mark.parametrize("scene, defines, integrator", [
    ("scenes/cornell-box.xml", {"res": "32"}, None),
    ("scenes/validation/caustic.xml", {}, "sppm"),
    ("scenes/validation/textured.xml", {"max_depth": "3"}, None),
])
def test_render_equals_program(source, program, tmp_path, scene, defines, integrator):
    path = str(source / scene)
    out = tmp_path / "out.exr"
    cmd = [program, "render", path, "--spp", "4", "--seed", "11", "-q", "-o", str(out)]
    for k, v in defines.items():
        cmd += ["-D", f"{k}={v}"]
    if integrator:
        cmd += ["--integrator", integrator]
    subprocess.run(cmd, check=True)
    exr = radiant.read(out)
    img = radiant.render(radiant.load_file(path, **defines), spp=4, seed=11,
                         integrator=integrator)
    assert exr.channels == img.channels
    assert np.array_equal(np.asarray(exr).view(np.uint32), np.asarray(img).view(np.uint32))
    for key in ("radiant:spp", "radiant:seed", "radiant:integrator", "radiant:version"):
        assert exr.metadata[key] == img.metadata[key]
