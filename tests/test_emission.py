"""Emissive surfaces: a lit window lights the floor in front of it, whatever the environment.

Oracle: a window quad at height h faces down onto a floor and emits radiance L_e through the part of
its emissive texture that is white (the middle half of its width, u in [1/4, 3/4]).  The light it
sends to a floor point, before the floor's albedo, is

    emission_p = (1/pi) int L_e(x(w)) cos(theta) dw = L_e * F_p,

F_p the form factor from the differential floor area to the white rectangle (parallel planes,
closed form in tests/test_alpha_masks.py).  The bake's estimator is L_e times a binomial mean over
S cosine-distributed rays, so its standard deviation is at most L_e sqrt(F (1 - F) / S); the
tolerance is 5 of those plus 1e-3 L_e for float32.  The emitter is black (albedo 0), so no
interreflection adds to the floor.  L_e = emissiveFactor 1 x KHR_materials_emissive_strength 3.
"""

from __future__ import annotations

import numpy as np
import pytest

import prtkit
from prtkit.errors import InputError

from gltf_scenes import GltfBuilder, grid
from test_alpha_masks import rect_ff, run_cli

H = 0.3
STRENGTH = 3.0
S = 1024


def window_texture(n=64):
    """(n, n, 3) uint8: white in the columns u in [1/4, 3/4], black elsewhere (sRGB 255 / 0)."""
    img = np.zeros((n, n, 3), np.uint8)
    img[:, n // 4:3 * n // 4] = 255
    return img


def write_scene(path, facing_floor=True, corrupt_texture=False):
    g = GltfBuilder()
    fp, ff, _ = grid(12, 12, size=(0.9, 0.9))
    floor = g.mesh([dict(positions=fp, faces=ff, normals=np.tile([0, 1, 0], (len(fp), 1)),
                         material=g.material("floor", (0.5, 0.5, 0.5, 1)))], name="floor")
    wp, wf, wuv = grid(8, 1, size=(1.0, 1.0), center=(0.0, H, 0.0))
    if corrupt_texture:
        view = g._view(b"this is not an image")
        g.doc.setdefault("images", []).append({"bufferView": view, "mimeType": "image/png", "name": "window.png"})
        img = len(g.doc["images"]) - 1
    else:
        img = g.image(window_texture())
    tex = g.texture(img)
    win = g.material("window", (0.0, 0.0, 0.0, 1))
    g.doc["materials"][win].update({"emissiveFactor": [1.0, 1.0, 1.0], "emissiveTexture": {"index": tex},
                                    "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": STRENGTH}}})
    g.doc.setdefault("extensionsUsed", []).append("KHR_materials_emissive_strength")
    faces = wf[:, [0, 2, 1]] if facing_floor else wf
    normal = [0, -1, 0] if facing_floor else [0, 1, 0]
    w = g.mesh([dict(positions=wp, faces=faces, normals=np.tile(normal, (len(wp), 1)),
                     uv0=np.column_stack([wuv[:, 0], 1 - wuv[:, 1]]), material=win)], name="window")
    g.node(floor)
    g.node(w)
    g.save(path)
    return path


@pytest.fixture(scope="module")
def window(tmp_path_factory):
    path = write_scene(tmp_path_factory.mktemp("emission") / "window.glb")
    return prtkit.bake(path, order=2, samples=S, bounces=1, workers=1)


def test_a_lit_window_gives_the_floor_the_form_factor_irradiance(window):
    b = window
    on = np.abs(b.positions[:, 1]) < 1e-6
    p = b.positions[on].astype(np.float64)
    F = rect_ff(p, -0.25, 0.25, -0.5, 0.5, H)
    got = b.arrays["emission"][on].astype(np.float64)
    tol = STRENGTH * (5 * np.sqrt(np.maximum(F * (1 - F), 1.0 / S) / S) + 1e-3)
    for c in range(3):
        assert np.all(np.abs(got[:, c] - STRENGTH * F) <= tol), np.max(np.abs(got[:, c] - STRENGTH * F) / tol)
    # the window itself: its own emission where the texture is white, nothing where it is black
    win = ~on
    u = b.positions[win, 0].astype(np.float64) + 0.5
    white = (u > 0.3) & (u < 0.7)
    black = (u < 0.2) | (u > 0.8)
    assert white.sum() >= 6 and black.sum() >= 6
    assert np.allclose(b.arrays["emitted"][win][white], STRENGTH, rtol=1e-6)
    assert np.allclose(b.arrays["emitted"][win][black], 0.0, atol=1e-7)
    assert np.all(b.arrays["emitted"][on] == 0)


def test_the_bounce_carries_the_windows_light_back_to_it(window):
    """The window's own rows get, after one bounce, the floor's reflected emission:
    (1/pi) int_floor a e0(x) cos(theta_p) cos(theta_x) / r^2 dA with e0 = L_e F (closed form), by a
    midpoint quadrature.  The estimator's values Y lie in [0, a max(e0)], so Var Y <= a max(e0) E[Y]."""
    b = window
    win = np.abs(b.positions[:, 1] - H) < 1e-6
    p = b.positions[win].astype(np.float64)
    n = 240
    c = (np.arange(n) + 0.5) / n * 0.9 - 0.45
    X, Z = np.meshgrid(c, c)
    x = np.column_stack([X.ravel(), np.zeros(n * n), Z.ravel()])
    e0 = STRENGTH * rect_ff(x, -0.25, 0.25, -0.5, 0.5, H)
    d = x[None, :, :] - p[:, None, :]                       # from the window point to the floor
    r2 = np.sum(d * d, axis=2)
    cos_p = -d[..., 1] / np.sqrt(r2)                       # the window faces -y
    cos_x = cos_p                                           # the floor faces +y: the same angle
    want = 0.5 * np.sum(e0[None, :] * cos_p * cos_x / r2, axis=1) * (0.9 / n) ** 2 / np.pi
    got = b.arrays["emission"][win, 0].astype(np.float64)
    var = 0.5 * e0.max() * want / S                         # Var Y <= max(Y) E[Y] for 0 <= Y <= max(Y)
    tol = 5 * np.sqrt(var) + 0.01 * want
    assert np.all(np.abs(got - want) <= tol), np.max(np.abs(got - want) / tol)
    tol_mean = 5 * np.sqrt(var.sum()) / len(var) + 0.01 * want.mean()
    assert abs(got.mean() - want.mean()) <= tol_mean, (got.mean(), want.mean(), tol_mean)
    assert want.mean() > 5 * tol_mean                       # a visible effect, not noise


def test_relighting_adds_the_emitters_light_in_any_environment(window):
    b = window
    dark = np.zeros((4, 3))
    want = b.albedo.astype(np.float64) * b.arrays["emission"] + b.arrays["emitted"]
    assert np.allclose(b.exit_radiance(dark), want, rtol=1e-5, atol=1e-7)
    sky = np.zeros((4, 3))
    sky[0] = 2.0 * np.sqrt(np.pi)
    lit = b.exit_radiance(sky)
    assert np.allclose(lit - b.exit_radiance(dark), lit - want, atol=1e-6)
    assert np.all(lit[np.abs(b.positions[:, 1]) < 1e-6] > want[np.abs(b.positions[:, 1]) < 1e-6])


def test_a_window_facing_away_lights_nothing_and_plain_scenes_store_no_emission(tmp_path):
    away = prtkit.bake(write_scene(tmp_path / "away.glb", facing_floor=False), order=2, samples=64, workers=1)
    on = np.abs(away.positions[:, 1]) < 1e-6
    assert np.all(away.arrays["emission"][on] == 0)
    g = GltfBuilder()
    fp, ff, _ = grid(2, 2)
    g.node(g.mesh([dict(positions=fp, faces=ff, material=g.material("floor", (0.5, 0.5, 0.5, 1)))]))
    g.save(tmp_path / "plain.glb")
    plain = prtkit.bake(tmp_path / "plain.glb", order=2, samples=16, workers=1)
    assert "emission" not in plain.arrays and "emitted" not in plain.arrays


def test_an_unreadable_emissive_texture_is_refused_naming_the_material(tmp_path, capsys):
    path = write_scene(tmp_path / "bad.glb", corrupt_texture=True)
    with pytest.raises(InputError, match=r"window\.png.*material 'window' emissiveTexture.*cannot be decoded"):
        prtkit.bake(path, order=2, samples=16, workers=1)
    out = tmp_path / "out.prt"
    code, err = run_cli(["bake", str(path), "-o", str(out), "--samples", "16"], capsys)
    assert code == 2, err
    assert "window" in err and "Traceback" not in err and len(err.strip().splitlines()) == 1
    assert not out.exists() and list(tmp_path.iterdir()) == [path]


def test_the_renderer_draws_emitters_with_their_emission(window):
    from prtkit.render.renderer import Renderer

    b = window
    r = Renderer(b, width=96, height=72)
    img = r.render(np.zeros((4, 3)))
    fid = r.raster.face_id
    win_faces = np.flatnonzero(b.face_material == b.face_material.max())
    on_win = np.isin(fid, win_faces) & (fid >= 0)
    assert on_win.sum() > 50
    # the emitted radiance of the pixel's own point: STRENGTH on the white middle, 0 on the black sides
    assert np.isclose(np.percentile(img[on_win][:, 0], 95), STRENGTH, rtol=1e-4)
    assert np.percentile(img[on_win][:, 0], 5) < 1e-3
    # the floor, unlit by the environment, shows the window's light times its albedo 0.5
    on_floor = r.mask & ~on_win
    assert img[on_floor].max() > 0.1 and img[on_floor].max() <= 0.5 * b.arrays["emission"].max() * 1.001


def test_the_bundle_and_its_gltf_export_carry_the_emission(window, tmp_path):
    import json

    from prtkit.bundle import load
    from prtkit.export import export_gltf
    from prtkit.mesh.gltf import read_gltf

    window.save(tmp_path / "w.prt")
    back = load(tmp_path / "w.prt")
    assert np.array_equal(back.arrays["emission"], window.arrays["emission"])
    assert np.array_equal(back.exit_radiance(np.zeros((4, 3))), window.exit_radiance(np.zeros((4, 3))))
    export_gltf(back, tmp_path / "w.glb", raw=True)
    m = [x for x in read_gltf(tmp_path / "w.glb").materials if x.name == "window"][0]
    assert np.allclose(m.emissive, STRENGTH) and m.emissive_texture is not None
    data = (tmp_path / "w.glb").read_bytes()
    n = int.from_bytes(data[12:16], "little")
    doc = json.loads(data[20:20 + n])
    prim = doc["meshes"][0]["primitives"][0]
    acc = doc["accessors"][prim["attributes"]["_PRT_EMISSION"]]
    assert (acc["count"], acc["type"]) == (len(window.positions), "VEC3")
    assert "KHR_materials_emissive_strength" in doc["extensionsUsed"]


def test_texel_rows_get_the_same_form_factor_irradiance(tmp_path):
    n = 256
    b = prtkit.bake(write_scene(tmp_path / "w.glb"), order=2, samples=n, bounces=0, workers=1, texels=32)
    p = b.sample_positions.astype(np.float64)
    on = np.abs(p[:, 1]) < 1e-6
    assert on.sum() > 100
    F = rect_ff(p[on], -0.25, 0.25, -0.5, 0.5, H)
    got = b.arrays["emission"][on, 1].astype(np.float64)
    tol = STRENGTH * (5 * np.sqrt(np.maximum(F * (1 - F), 1.0 / n) / n) + 1e-3)
    assert np.all(np.abs(got - STRENGTH * F) <= tol), np.max(np.abs(got - STRENGTH * F) / tol)


def test_the_emission_is_the_same_whatever_the_chunking_or_memory_route(tmp_path, monkeypatch):
    from prtkit.baking import emission

    path = write_scene(tmp_path / "w.glb")
    kept = prtkit.bake(path, order=2, samples=64, bounces=2, workers=1)
    monkeypatch.setattr(emission, "MAX_KEPT_RAYS", 0)          # re-trace for every bounce
    monkeypatch.setattr(emission, "RAYS_PER_CHUNK", 64 * 7)     # chunks of 7 rows
    retraced = prtkit.bake(path, order=2, samples=64, bounces=2, workers=1, chunk_size=5)
    assert kept.arrays["emission"].tobytes() == retraced.arrays["emission"].tobytes()


def test_the_renderer_adds_the_emitters_light_to_glossy_rows_too(window, tmp_path):
    """A glossy bake of the same scene, in the dark: its rows' exit radiance is albedo x emission +
    emitted (what Bundle.exit_radiance gives), so the renderer's floor matches the diffuse bundle's."""
    from prtkit.render.renderer import Renderer

    path = write_scene(tmp_path / "window.glb")
    g = prtkit.bake(path, order=2, samples=S, bounces=1, workers=1, glossy=True)
    dark = np.zeros((4, 3))
    want = g.albedo.astype(np.float64) * g.arrays["emission"] + g.arrays["emitted"]
    rd = Renderer(window, width=96, height=72)
    rg = Renderer(g, width=96, height=72)
    img_d, img_g = rd.render(dark), rg.render(dark)
    floor = rg.mask & np.isin(rg.raster.face_id, np.flatnonzero(g.face_material == g.face_material.min()))
    assert floor.sum() > 300 and img_g[floor].max() > 0.1
    # both bakes see the same window through the same rays: equal to float32 rounding
    assert np.allclose(img_g[floor], img_d[floor], rtol=1e-4, atol=1e-5)
    assert np.allclose(g.exit_radiance(dark, view_dirs=np.tile([0.0, 1.0, 0.0], (len(g.positions), 1))), want,
                       rtol=1e-5, atol=1e-7)
    # and the window shows its own L_e once (sharp per pixel), as the diffuse bundle draws it
    win = rg.mask & ~floor
    assert win.sum() > 50 and np.isclose(np.percentile(img_g[win][:, 0], 95), STRENGTH, rtol=1e-4)
    assert np.allclose(img_g[rg.mask], img_d[rg.mask], rtol=1e-4, atol=1e-5)


def test_the_directional_option_adds_the_emitters_light_like_the_renderer(tmp_path):
    """A glossy texel bake of the window scene (flat normals: the directional shading is the
    texel's own cosine lobe) in the dark: albedo x emission on the floor and the window's own L_e,
    as the scalar renderer draws the same rows."""
    from prtkit.render.camera import Camera
    from prtkit.mesh import load_mesh
    from prtkit.render.directional import DirectionalView
    from prtkit.render.raster import project_vertices, rasterize_mesh
    from prtkit.render.renderer import Renderer

    path = write_scene(tmp_path / "window.glb")
    g = prtkit.bake(path, order=2, samples=256, bounces=0, workers=1, glossy=True, texels=48)
    assert "emission" in g.arrays
    cam = Camera(position=(0.0, 1.2, 1.3), target=(0.0, 0.0, 0.0), fov=50.0)
    W, H = 96, 72
    raster = rasterize_mesh(g.positions, g.faces, cam, W, H)
    view = DirectionalView(g, load_mesh(str(path)), raster,
                           project_vertices(g.positions, cam.view_projection(W, H)))
    dark = np.zeros((4, 3))
    img = view.render(dark)
    ref = Renderer(g, width=W, height=H, camera=cam).render(dark)
    m = raster.mask
    assert img[m].max() > 0.1
    assert np.percentile(np.abs(img[m] - ref[m]), 99) < 2e-3 * max(float(ref[m].max()), 1.0)
