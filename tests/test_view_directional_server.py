"""The server's payload for the viewer's directional option (prtkit.view.directional): a glossy SH
texel bundle of a normal-mapped scene gets the scene's corner tangents, normal-map UVs and normal
maps (the bake's source found beside the bundle, or ``--mesh``); other bundles get none, and
``--mesh`` on a bundle the option cannot shade is one line, exit status 2."""

from __future__ import annotations

import json

import numpy as np
import pytest

import prtkit
from test_directional_cli import _strip_normal_map
from test_normal_maps import TILT_30_RGB, floor_glb


def _bake(glb, *, glossy=True):
    return prtkit.bake(glb, order=2, samples=16, texels=16, bounces=0, workers=1, glossy=glossy, shadows=False)


def _scene(path, **kw):
    from prtkit.view.server import ViewData

    d = ViewData(path, include_default_env=False, **kw)
    return d, json.loads(d.scene_json)


def test_glossy_texel_bundle_of_a_normal_mapped_scene_gets_the_normal_map(tmp_path):
    from prtkit.mesh import load_mesh

    glb = floor_glb(tmp_path / "floor.glb")
    _bake(glb).save(tmp_path / "floor.prt")
    d, scene = _scene(tmp_path / "floor.prt")
    assert scene["directional"] == {"materials": [{"texture": "normalmap_0", "scale": 1.0, "wrap": ["repeat", "repeat"]}]}
    mesh = load_mesh(glb)
    A = scene["arrays"]
    assert A["corner_tangents"]["shape"] == [len(mesh.faces), 3, 4] and A["normalmap_0"]["dtype"] == "uint8"
    ct = np.frombuffer(d.arrays["corner_tangents"], "<f4").reshape(-1, 3, 4)
    np.testing.assert_array_equal(ct, mesh.corner_tangents.astype(np.float32))
    np.testing.assert_allclose(ct[..., :3], np.tile([1.0, 0.0, 0.0], ct.shape[:2] + (1,)), atol=1e-6)   # +u = +x
    nm = np.frombuffer(d.arrays["normalmap_0"], np.uint8).reshape(A["normalmap_0"]["shape"])
    assert (nm == np.array(TILT_30_RGB, np.uint8)).all()
    nuv = np.frombuffer(d.arrays["normal_uvs"], "<f4").reshape(-1, 2)
    np.testing.assert_array_equal(nuv, mesh.normal_uvs.astype(np.float32))


def test_no_payload_without_a_normal_map_or_for_diffuse_bundles(tmp_path):
    glb = floor_glb(tmp_path / "floor.glb")
    _bake(glb, glossy=False).save(tmp_path / "diffuse.prt")
    assert "directional" not in _scene(tmp_path / "diffuse.prt")[1]
    flat = floor_glb(tmp_path / "flat.glb")
    _strip_normal_map(flat)
    _bake(flat).save(tmp_path / "flat.prt")
    d, scene = _scene(tmp_path / "flat.prt")
    assert "directional" not in scene and "corner_tangents" not in d.arrays


@pytest.mark.parametrize("case", ["diffuse", "no-normal-map"])
def test_bad_mesh_is_one_line_exit_2(tmp_path, capsys, case):
    from prtkit.cli import main

    glb = floor_glb(tmp_path / "floor.glb")
    if case == "diffuse":
        _bake(glb, glossy=False).save(tmp_path / "b.prt")
        mesh, want = glb, "glossy SH texel bundle"
    else:
        _bake(glb).save(tmp_path / "b.prt")
        flat = floor_glb(tmp_path / "flat.glb")
        _strip_normal_map(flat)
        mesh, want = flat, "no normal map"
    capsys.readouterr()
    with pytest.raises(SystemExit) as exc:
        main(["view", str(tmp_path / "b.prt"), "--mesh", str(mesh)])
    err = capsys.readouterr().err
    assert exc.value.code == 2 and want in err and len(err.strip().splitlines()) == 1 and "Traceback" not in err, err
