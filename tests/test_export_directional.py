"""``prtkit export --directional``: the glossy texel export with the normal maps an engine needs
(prtkit.export.directional) and its numpy decoder (prtkit.export.glossy_runtime).

Scene (:func:`bumpy_scene`): a 3 x 3 floor with a bumpy tangent-space normal map (repeated twice,
so its sampler wraps) and a ball without one resting on it, baked per texel as glossy (incident)
transfer, order 3, shadowed, then CPCA-compressed.  What is proved:

* the file carries the normal map bit for bit (PNG), the map's UVs (TEXCOORD_2, glTF's flip), the
  tangents with their handedness (TANGENT) and ``extras.prtkit.directional`` (the cosine's band
  weights A_l / pi = 1, 2/3, 1/4);
* from the file alone, the decoder's per-pixel irradiance given the pixels' lightmap UVs and
  normal-mapped normals equals :class:`prtkit.render.directional.DirectionalView`'s (the CLI's
  ``render --directional``) to float32 rounding (1e-5 of the image's peak), and differs from the
  flat-normal irradiance by far more (the normal map is not ignored);
* the glossy part of the file decodes as the plain glossy export does (bit for bit), the same inputs
  give the same bytes, the Khronos validator reports no error or warning;
* bad input is one line, exit status 2, nothing written.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

import prtkit
from prtkit.cli import main

ORDER = 3
CAM = ((2.4, 2.2, 3.0), (0.0, 0.3, 0.0), 45.0)


def bumpy_map(n: int = 64, seed: int = 3) -> np.ndarray:
    """(n, n, 3) uint8 tangent-space normal map of a tileable height field (sinusoid bumps)."""
    y, x = np.mgrid[0:n, 0:n] / n
    rng = np.random.default_rng(seed)
    h = np.zeros((n, n))
    for kx, ky, ph in zip(rng.integers(1, 4, 5), rng.integers(1, 4, 5), rng.uniform(0, 2 * np.pi, 5)):
        h += np.sin(2 * np.pi * (kx * x + ky * y) + ph) / (kx + ky)
    gy, gx = np.gradient(h * 0.08, 1.0 / n)
    nrm = np.stack([-gx, gy, np.ones_like(h)], axis=-1)               # +Y of the map: image up (v up)
    nrm /= np.linalg.norm(nrm, axis=-1, keepdims=True)
    return np.round((nrm + 1.0) * 0.5 * 255.0).astype(np.uint8)


def bumpy_scene(path):
    """The floor (normal-mapped, scale 0.9) and the ball (no normal map) as a GLB."""
    import trimesh

    from gltf_scenes import GltfBuilder, grid

    g = GltfBuilder()
    pos, faces, uv = grid(8, 8, size=(3.0, 3.0))
    tex = g.texture(g.image(bumpy_map()))
    m = g.material("stone", (0.7, 0.7, 0.7, 1.0))
    g.doc["materials"][m]["normalTexture"] = {"index": tex, "scale": 0.9}
    g.node(g.mesh([dict(positions=pos, faces=faces, normals=np.tile([0, 1, 0], (len(pos), 1)),
                        uv0=np.column_stack([uv[:, 0], 1 - uv[:, 1]]) * 2.0, material=m)], name="floor"))
    ball = trimesh.creation.icosphere(subdivisions=2, radius=0.5)
    g.node(g.mesh([dict(positions=ball.vertices, faces=ball.faces, normals=ball.vertex_normals,
                        material=g.material("ball", (0.8, 0.55, 0.35, 1.0)))], name="ball"), translation=(0.0, 0.5, 0.0))
    g.save(path)
    return path


def scene_light() -> np.ndarray:
    """An order-3 RGB lighting with a strong side lobe (so tilted normals shade differently)."""
    from prtkit.sh import basis

    l = np.zeros((ORDER * ORDER, 3))
    d = np.array([0.8, 0.5, 0.3]) / np.linalg.norm([0.8, 0.5, 0.3])
    y = basis(ORDER, d[None])[0]
    l += np.outer(y, [2.0, 1.8, 1.5]) * 2.0
    l[0] += [1.2, 1.3, 1.5]
    return l


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    d = tmp_path_factory.mktemp("dirx")
    glb = bumpy_scene(d / "bumpy.glb")
    raw = prtkit.bake(glb, order=ORDER, samples=32, texels=32, bounces=0, workers=1, glossy=True)
    b = prtkit.compress(raw, clusters=8, pca=4)
    b.save(d / "bumpy.prt")
    raw.save(d / "raw.prt")
    return d, prtkit.load(d / "bumpy.prt")


def _export(d, b, name="x.glb", **kw):
    from prtkit.export.directional import export_directional_gltf
    from prtkit.mesh import load_mesh

    return export_directional_gltf(b, load_mesh(d / "bumpy.glb"), d / name, **kw)


def _doc(path):
    import struct

    data = path.read_bytes()
    n = struct.unpack_from("<I", data, 12)[0]
    return json.loads(data[20:20 + n])


def test_file_carries_the_normal_map_uvs_and_tangents(built):
    import io

    from PIL import Image

    from prtkit.export.directional import vertex_normal_uvs, vertex_tangents
    from prtkit.export.glossy_runtime import _accessor_reader
    from prtkit.mesh import load_mesh

    d, b = built
    info = _export(d, b)
    dr = info["directional"]
    np.testing.assert_allclose(dr["cosine_band_weights"], [1.0, 2.0 / 3.0, 0.25], rtol=1e-12)
    assert dr["corner_tangent_spread_deg"] < 1e-3                 # the floor's frames are one per vertex
    mesh = load_mesh(d / "bumpy.glb")
    doc = _doc(d / "x.glb")
    mats = doc["materials"]
    mapped = [i for i, m in enumerate(mats) if "normalTexture" in m]
    assert mapped == dr["materials"] == [i for i, m in enumerate(mesh.materials) if m.normal_texture is not None]
    nt = mats[mapped[0]]["normalTexture"]
    assert nt["texCoord"] == 2 and nt["scale"] == pytest.approx(0.9)
    tex = doc["textures"][nt["index"]]
    assert doc["samplers"][tex["sampler"]]["wrapS"] == 10497 and doc["samplers"][tex["sampler"]]["minFilter"] == 9729
    import pygltflib

    g = pygltflib.GLTF2().load(str(d / "x.glb"))
    blob = g.binary_blob()
    view = doc["bufferViews"][doc["images"][tex["source"]]["bufferView"]]
    png = blob[view["byteOffset"]:view["byteOffset"] + view["byteLength"]]
    np.testing.assert_array_equal(np.asarray(Image.open(io.BytesIO(png)).convert("RGB")), bumpy_map())
    acc = _accessor_reader(d / "x.glb", g)
    prims = doc["meshes"][0]["primitives"]
    assert [("TANGENT" in p["attributes"]) for p in prims] == [p["material"] in mapped for p in prims]
    at = next(p["attributes"] for p in prims if p["material"] in mapped)
    t = acc(at["TANGENT"])
    assert len(t) == b.n_vertices
    np.testing.assert_array_equal(t, vertex_tangents(b, mesh))
    on_floor = mesh.face_material == mapped[0]
    floor = np.unique(b.faces[on_floor])
    np.testing.assert_allclose(t[floor], np.tile([1.0, 0.0, 0.0, 1.0], (len(floor), 1)), atol=1e-6)
    # the floor's corner tangents are one per vertex here: the per-vertex TANGENT is exact at every corner
    np.testing.assert_allclose(mesh.corner_tangents[on_floor], t[b.faces[on_floor].astype(np.int64)], atol=1e-6)
    uv = acc(at["TEXCOORD_2"])
    np.testing.assert_array_equal(uv, vertex_normal_uvs(b, mesh))
    corner_uv = mesh.normal_uvs[mesh.faces[on_floor]]                       # (F, 3, 2), v up
    np.testing.assert_allclose(uv[b.faces[on_floor].astype(np.int64)][..., 0], corner_uv[..., 0], atol=1e-6)
    np.testing.assert_allclose(uv[b.faces[on_floor].astype(np.int64)][..., 1], 1.0 - corner_uv[..., 1], atol=1e-6)


def _pixels(b, mesh, W=96, H=72):
    from prtkit.render import Camera
    from prtkit.render.directional import DirectionalView, pixel_normals
    from prtkit.render.raster import rasterize_mesh

    cam = Camera(position=CAM[0], target=CAM[1], fov=CAM[2])
    raster = rasterize_mesh(b.positions, b.faces, cam, W, H)
    view = DirectionalView(b, mesh, raster)
    fid = raster.face_id[raster.mask].astype(np.int64)
    bary = raster.bary[raster.mask].astype(np.float64)
    lm = np.einsum("pk,pkj->pj", bary, b.lightmap_uvs.astype(np.float64)[b.faces.astype(np.int64)[fid]])
    lm[:, 1] = 1.0 - lm[:, 1]                                        # as TEXCOORD_1 stores it
    N = np.einsum("pk,pkj->pj", bary, b.normals.astype(np.float64)[b.faces.astype(np.int64)[fid]])
    N /= np.linalg.norm(N, axis=1, keepdims=True)
    return view, raster, lm, pixel_normals(b, mesh, fid, bary), N


def test_decoder_equals_the_directional_renderer(built):
    from prtkit.export.glossy_runtime import directional_irradiance_from_export
    from prtkit.mesh import load_mesh

    d, b = built
    _export(d, b)
    mesh = load_mesh(d / "bumpy.glb")
    view, raster, lm, n, N = _pixels(b, mesh)
    l = scene_light()
    want = view.irradiance(l)[raster.mask].astype(np.float64)
    got = directional_irradiance_from_export(d / "x.glb", l, lm, n)
    peak = np.abs(want).max()
    assert raster.mask.sum() > 2000 and np.ptp(want[:, 0]) > 0.3 * peak
    err = np.abs(got - want).max()
    flat = directional_irradiance_from_export(d / "x.glb", l, lm, N)
    d_flat = np.abs(flat - want).max(axis=1)
    print(f"decoder vs DirectionalView: max {err / peak:.2e} of the peak; flat normals: p99 "
          f"{np.percentile(d_flat, 99) / peak:.3f}, median {np.median(d_flat) / peak:.3f} of the peak")
    assert err <= 1e-5 * peak
    assert np.percentile(d_flat, 90) > 1e3 * err and np.percentile(d_flat, 90) > 0.02 * peak


def test_glossy_part_unchanged_and_deterministic(built):
    from prtkit.export import export_gltf
    from prtkit.export.glossy_runtime import glossy_frame_from_export

    d, b = built
    _export(d, b, "a.glb", weights="snorm16")
    _export(d, prtkit.load(d / "bumpy.prt"), "b.glb", weights="snorm16")
    assert (d / "a.glb").read_bytes() == (d / "b.glb").read_bytes()
    export_gltf(b, d / "plain.glb", weights="snorm16")
    l = scene_light()
    np.testing.assert_array_equal(glossy_frame_from_export(d / "a.glb", l, camera_position=CAM[0]),
                                  glossy_frame_from_export(d / "plain.glb", l, camera_position=CAM[0]))
    info = _export(d, b, "c.gltf")
    assert [p.rsplit("/", 1)[-1] for p in info["files"]] == ["c.gltf", "c.bin"]
    export_gltf(b, d / "plain.gltf")
    np.testing.assert_array_equal(glossy_frame_from_export(d / "c.gltf", l, camera_position=CAM[0]),
                                  glossy_frame_from_export(d / "plain.gltf", l, camera_position=CAM[0]))


def test_khronos_validator(built):
    import subprocess

    from test_export_glossy import EXAMPLE, _validator

    node = _validator()
    d, b = built
    _export(d, b, "v.glb")
    proc = subprocess.run([node, str(EXAMPLE / "tools" / "validate.mjs"), str(d / "v.glb")], capture_output=True,
                          text=True, timeout=120, cwd=EXAMPLE)
    assert proc.returncode == 0, proc.stderr
    issues = json.loads(proc.stdout)["issues"]
    assert issues["numErrors"] == 0 and issues["numWarnings"] == 0, issues["messages"]
    assert {m["code"] for m in issues["messages"]} <= {"UNUSED_OBJECT"}


def test_cli_writes_the_directional_export(built, capsys):
    d, b = built
    capsys.readouterr()
    with pytest.raises(SystemExit) as exc:
        main(["export", str(d / "bumpy.prt"), "--directional", "-o", str(d / "cli.glb")])
    err = capsys.readouterr().err
    assert exc.value.code in (0, None), err
    assert "directional" in err and _doc(d / "cli.glb")["meshes"][0]["primitives"][0]["extras"]["prtkit"]["directional"]


@pytest.mark.parametrize("case", ["raw", "diffuse", "no-normal-map", "mesh-without-flag", "with-sun", "other-mesh"])
def test_bad_input_one_line(built, tmp_path, capsys, case):
    d, b = built
    if case == "diffuse":
        prtkit.compress(prtkit.bake(d / "bumpy.glb", order=2, samples=8, texels=32, bounces=0, workers=1),
                        clusters=2, pca=1).save(tmp_path / "diffuse.prt")
    if case == "no-normal-map":
        import trimesh

        trimesh.creation.box().export(tmp_path / "box.glb")
        prtkit.compress(prtkit.bake(tmp_path / "box.glb", order=2, samples=8, texels=32, bounces=0, workers=1,
                                    glossy=True), clusters=2, pca=1).save(tmp_path / "box.prt")
    if case == "other-mesh":
        import trimesh

        trimesh.creation.box().export(tmp_path / "other.glb")
    args = {
        "raw": [d / "raw.prt", "--directional"],
        "diffuse": [tmp_path / "diffuse.prt", "--directional", "--mesh", d / "bumpy.glb"],
        "no-normal-map": [tmp_path / "box.prt", "--directional", "--mesh", tmp_path / "box.glb"],
        "mesh-without-flag": [d / "bumpy.prt", "--mesh", d / "bumpy.glb"],
        "with-sun": [d / "bumpy.prt", "--directional", "--sun", "30,40"],
        "other-mesh": [d / "bumpy.prt", "--directional", "--mesh", tmp_path / "other.glb"],
    }[case]
    out = tmp_path / "bad.glb"
    capsys.readouterr()
    with pytest.raises(SystemExit) as exc:
        main(["export", *map(str, args), "-o", str(out)])
    err = capsys.readouterr().err
    lines = [x for x in err.strip().splitlines() if x.strip()]
    assert exc.value.code == 2 and len(lines) == 1 and "Traceback" not in err, err
    want = {"raw": "compress first", "diffuse": "glossy SH texel", "no-normal-map": "no normal map",
            "mesh-without-flag": "--directional", "with-sun": "--sun", "other-mesh": "mesh"}[case]
    assert want in lines[0], lines[0]
    assert not out.exists() and not list(tmp_path.glob("bad*"))
