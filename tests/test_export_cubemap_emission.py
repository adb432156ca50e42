"""Emitters in cube-map (all-frequency) exports: the decoder and the three.js page add their light.

Scene: a floor (base colour 0.6) in front of a vertical window (base colour 0.2) that emits
radiance 3 (factor 1 x ``KHR_materials_emissive_strength`` 3) through the white middle half of its
emissive texture (tests/test_view_alpha_emission_browser.py's window, without the masked card),
baked in ``cubemap:8`` per vertex (one bounce, RGB transfer) and per texel (32 x 32 atlas), and
exported raw and in every storage.  The bake stores the window's constant light per row
(``emission``, before albedo) and each row's own emission (``emitted``); the oracle is
:meth:`prtkit.Bundle.exit_radiance`, ``albedo * (T . l + emission) + emitted``.

* **Decoder** (:mod:`prtkit.export.pixel_runtime`, the file alone): ``emission_rows`` reads back
  the bundle's ``emission`` bit for bit (vertex attribute ``_PRT_EMISSION``, texel rows the atlas
  ``emission_map`` at each row's own texel), and ``exit_radiance(l, albedo, emitted)`` equals
  ``Bundle.exit_radiance`` within each storage's rounding bound of the transfer product
  (tests/test_export_pixel_basis.py, per row) times the albedo, plus 8 float64 ulps of the sum
  (the two sides add the same float32 numbers in another order).  Without the term the floor in
  front of the window is off by far more than that bound.
* **Page** (examples/threejs, no server): the rows it draws, ``E + emission``, times the albedo
  plus ``emitted`` equal ``Bundle.exit_radiance`` within 1e-5 of the frame's largest value per
  channel (tests/test_export_allfreq_browser.py's bound: float32 accessors and products); its
  picture equals ``prtkit.render.Renderer``'s (exposure 1/4, nothing clips) on interior pixels
  within the example page's tolerance (99.5th percentile <= 2/255, at most 0.5 % above 6/255), and
  the CPU picture without the emitters' terms is far off on the lit floor and on the window: the
  agreement is not an accident.
"""

from __future__ import annotations

import functools
import http.server
import shutil
import threading

import numpy as np
import pytest

import prtkit
from prtkit.export import export_gltf, read_pixel_basis_gltf

from gltf_scenes import GltfBuilder, grid
from test_emission import window_texture
from test_export_pixel_basis import U64, _float64_bound, _hmatrix_bound, _wavelet_bound

N = 8
STRENGTH = 3.0
STORAGES = ("raw", "cpca", "wavelet", "hmatrix")
LAYOUTS = ("vertex", "texel")
W, H = 192, 144
CAM = dict(position=(0.05, 1.25, 1.45), target=(0.0, 0.3, -0.25), fov=55.0, near=0.2, far=10.0)
EXPOSURE = 0.25
#: The environment is the default map times this: its light on the floor stays beside the window's.
ENV_SCALE = 0.5


def write_scene(path):
    """The floor and the window of the module docstring, as a .glb."""
    g = GltfBuilder()
    fp, ff, _ = grid(16, 16, size=(2.0, 2.0))
    floor = g.mesh([dict(positions=fp, faces=ff, normals=np.tile([0, 1, 0], (len(fp), 1)),
                         material=g.material("floor", (0.6, 0.6, 0.6, 1)))], name="floor")
    wp, wf, wuv = grid(8, 2, size=(0.9, 0.6), center=(0.45, 0.35, -0.7), axis="z")
    win = g.material("window", (0.2, 0.2, 0.2, 1))
    g.doc["materials"][win].update({"emissiveFactor": [1.0, 1.0, 1.0],
                                    "emissiveTexture": {"index": g.texture(g.image(window_texture(16)))},
                                    "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": STRENGTH}}})
    g.doc.setdefault("extensionsUsed", []).append("KHR_materials_emissive_strength")
    window = g.mesh([dict(positions=wp, faces=wf, normals=np.tile([0, 0, 1], (len(wp), 1)),
                          uv0=np.column_stack([wuv[:, 0], 1 - wuv[:, 1]]), material=win)], name="window")
    g.node(floor)
    g.node(window)
    g.save(path)
    return path


@pytest.fixture(scope="module")
def bundles(tmp_path_factory):
    glb = write_scene(tmp_path_factory.mktemp("cubemap_emission") / "scene.glb")
    raw = {"vertex": prtkit.bake(glb, basis=f"cubemap:{N}", samples=64, bounces=1, workers=1),
           "texel": prtkit.bake(glb, basis=f"cubemap:{N}", samples=32, bounces=1, texels=32, workers=1)}
    out = {}
    for layout, b in raw.items():
        assert "emission" in b.arrays and "emitted" in b.arrays, layout
        out[layout, "raw"] = b
        out[layout, "cpca"] = prtkit.compress(b, method="cpca", clusters=4, pca=3)
        out[layout, "wavelet"] = prtkit.compress(b, method="wavelet", keep=0.1)
        out[layout, "hmatrix"] = prtkit.compress(b, method="hmatrix", tolerance=0.01)
    return out


@pytest.fixture(scope="module")
def exports(bundles, tmp_path_factory):
    d = tmp_path_factory.mktemp("cubemap_emission_exports")
    out = {}
    for (layout, storage), b in bundles.items():
        out[layout, storage] = d / f"{layout}_{storage}.glb"
        export_gltf(b, out[layout, storage], raw=storage == "raw")
    return out


def environment():
    from prtkit.envmap import load_envmap

    return ENV_SCALE * load_envmap("default")


@pytest.fixture(scope="module")
def light():
    """The (scaled) default environment turned, as texel-mean radiance (6 N^2, 3)."""
    from prtkit.envmap import project_cubemap_basis
    from scipy.spatial.transform import Rotation

    R = Rotation.from_euler("yx", [37.0, 11.0], degrees=True).as_matrix()
    return project_cubemap_basis(environment(), N, rotation=R)


def _transfer_bound(b, scene, storage, l):
    """Per-row rounding bound of the decoder's T . l against the bundle's (test_export_pixel_basis)."""
    if storage == "wavelet":
        return _wavelet_bound(scene, l, None)
    if storage == "hmatrix":
        return _hmatrix_bound(scene, l)
    return _float64_bound(b, storage, l)


def _lit_floor(b):
    """Rows on the floor that the window lights noticeably."""
    y = b.sample_positions[:, 1] if b.layout == "texel" else b.positions[:, 1]
    return (np.abs(y) < 1e-6) & (b.arrays["emission"][:, 0] > 0.05)


# ---------------------------------------------------------------------------- decoder
@pytest.mark.parametrize("layout", LAYOUTS)
@pytest.mark.parametrize("storage", STORAGES)
def test_the_decoder_adds_the_emitters_light_like_the_bundle(bundles, exports, light, layout, storage):
    b = bundles[layout, storage]
    scene = read_pixel_basis_gltf(exports[layout, storage])
    assert scene.has_emission and scene.storage == storage and scene.layout == layout
    named = {"map": "atlas.emission_map"} if layout == "texel" else {"attribute": "_PRT_EMISSION"}
    assert named.items() <= scene.info["emission"].items()
    em = b.arrays["emission"].astype(np.float64)
    np.testing.assert_array_equal(scene.emission_rows(), em)          # float32 carried exactly
    albedo, emitted = b.albedo.astype(np.float64), b.arrays["emitted"].astype(np.float64)
    got = scene.exit_radiance(light, albedo, emitted)
    want = b.exit_radiance(light)
    E = scene.irradiance(light, emission=False)
    mag = albedo * (np.abs(E) + em) + np.abs(emitted)
    bound = albedo * _transfer_bound(b, scene, storage, light) + 8 * U64 * mag
    err = np.abs(got - want)
    assert np.all(err <= bound), (layout, storage, float((err - bound).max()), float(bound.max()))
    print(f"{layout} {storage}: max |decoder - bundle| {err.max():.2e} (bound {bound.max():.2e}), "
          f"max B {np.abs(want).max():.3f}")
    np.testing.assert_array_equal(scene.irradiance(light), E + em)
    # the term matters: without it the floor in front of the window is far off
    lit = _lit_floor(b)
    assert np.count_nonzero(lit) > 20
    dropped = albedo * E + emitted
    assert (np.abs(dropped - want)[lit].min(axis=0) > 1e3 * bound[lit].max(axis=0)).all()
    assert np.abs(dropped - want)[lit].min() > 0.02


def test_the_decoder_without_emitters_is_unchanged(tmp_path):
    from test_export_pixel_basis import _scene

    b = prtkit.bake(_scene(tmp_path / "s.glb"), basis="cubemap:4", samples=16, workers=1)
    assert "emission" not in b.arrays
    export_gltf(b, tmp_path / "s.glb", raw=True)
    scene = read_pixel_basis_gltf(tmp_path / "s.glb")
    assert not scene.has_emission and "emission" not in scene.info
    l = np.random.default_rng(1).uniform(0.0, 2.0, (6 * 16, 3))
    np.testing.assert_array_equal(scene.irradiance(l), scene.irradiance(l, emission=False))
    np.testing.assert_array_equal(scene.emission_rows(), np.zeros((b.n_rows, 3)))


# ---------------------------------------------------------------------------- three.js page
class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


#: The page's exports: wavelet vertex rows, CPCA texel rows (no row map), wavelet texel rows (row map).
PAGE_CASES = (("vertex", "wavelet"), ("texel", "cpca"), ("texel", "wavelet"))


@pytest.fixture(scope="module")
def site(bundles, exports, tmp_path_factory):
    """A static site: the example page, the exports and the environment (.hdr), and a browser."""
    from external import launched_chromium, require_chromium, require_node_module
    from prtkit.envmap import write_image

    from test_export_allfreq_browser import ARGS, EXAMPLE

    chromium = require_chromium()
    require_node_module("three", "build", "three.module.js")
    root = tmp_path_factory.mktemp("cubemap_emission_site")
    for name in ("index.html", "main.js", "prt.js", "cubemap.js"):
        shutil.copy(EXAMPLE / name, root / name)
    shutil.copytree(EXAMPLE / "allfreq", root / "allfreq")
    (root / "node_modules").symlink_to(EXAMPLE / "node_modules")
    write_image(root / "env.hdr", environment())
    for case in PAGE_CASES:
        shutil.copy(exports[case], root / f"{case[0]}_{case[1]}.glb")
    handler = functools.partial(_QuietHandler, directory=str(root))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    with launched_chromium(ARGS, chromium) as br:
        yield br, f"http://127.0.0.1:{server.server_address[1]}", root / "env.hdr"
    server.shutdown()
    server.server_close()


def _page(browser, url, query):
    """The example page at W x H with ``query``; (page, console messages) once it is ready."""
    messages = []
    page = browser.new_page(viewport={"width": W, "height": H}, device_scale_factor=1)
    page.on("console", lambda m: messages.append((m.type, m.text)))
    page.on("pageerror", lambda e: messages.append(("pageerror", str(e))))
    page.goto(f"{url}/index.html?{query}&w={W}&h={H}")
    page.wait_for_function("window.prtExample && (window.prtExample.ready || window.prtExample.error)", timeout=60_000)
    return page, messages


def _rot_y(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])       # three.js makeRotationY


@pytest.mark.browser
@pytest.mark.parametrize("case", PAGE_CASES, ids=lambda c: f"{c[0]}-{c[1]}")
def test_the_page_draws_the_emitters_like_prtkit_render(bundles, site, case):
    from prtkit.envmap import project_cubemap_basis, read_image
    from prtkit.render import Camera, Renderer, encode_srgb

    from test_export_allfreq_browser import _image, _rel

    br, url, env_path = site
    b = bundles[case]
    yaw = 0.9
    cam = ",".join(f"{v:.9g}" for v in (*CAM["position"], *CAM["target"], CAM["fov"], CAM["near"], CAM["far"]))
    page, messages = _page(br, url, f"model={case[0]}_{case[1]}.glb&env=env.hdr&terms=all&yaw={yaw}"
                                    f"&exposure={EXPOSURE}&cam={cam}")
    try:
        state = page.evaluate("({error: prtExample.error, emission: !!prtExample.cubemap.emission})")
        assert state["error"] is None, state["error"]
        assert state["emission"]
        assert [m for m in messages if m[0] in ("error", "pageerror")] == []
        l = project_cubemap_basis(read_image(env_path), N, rotation=_rot_y(yaw))
        want = b.exit_radiance(l)
        albedo, emitted = b.albedo.astype(np.float64), b.arrays["emitted"].astype(np.float64)
        frame = page.evaluate("(a) => prtExample.pixelFrame(a)", yaw)
        rows = np.array(frame["rows"]).reshape(-1, 3)
        assert rows.shape == (b.n_rows, 3)
        rel = _rel(albedo * rows + emitted, want)
        print(f"{case}: page rows vs Bundle.exit_radiance {rel:.2e} of the largest value per channel")
        assert rel <= 1e-5
        E = np.array(frame["E"]).reshape(-1, 3)                      # the engine's T . l alone
        assert _rel(albedo * E + emitted, want) > 1e-2

        img = _image(page).astype(np.float64)
        camera = Camera(**CAM)

        def cpu(bundle):
            r = Renderer(bundle, camera, W, H)
            lin = r.render(l, exposure=float(np.log2(EXPOSURE))).astype(np.float64)
            return encode_srgb(np.clip(lin, 0.0, 1.0)) * 255.0, lin, r

        ref, lin, r = cpu(b)
        assert lin.max() < 1.0                                       # nothing clips
        mask = r.mask
        inner = mask.copy()
        inner[1:-1, 1:-1] &= mask[:-2, 1:-1] & mask[2:, 1:-1] & mask[1:-1, :-2] & mask[1:-1, 2:]
        inner[[0, -1], :] = inner[:, [0, -1]] = False
        fm = b.face_material
        window = mask & (fm[np.maximum(r.raster.face_id, 0)] == 1)
        assert inner.sum() > 10000 and (window & inner).sum() > 500
        err = np.abs(img - ref)[inner].max(axis=-1)
        print(f"{case}: {inner.sum()} interior pixels, 99.5th pct {np.percentile(err, 99.5):.2f}/255, "
              f"max {err.max():.2f}/255, {np.mean(err > 6.0) * 100:.3f} % above 6/255")
        assert np.percentile(err, 99.5) <= 2.0 and np.mean(err > 6.0) <= 0.005
        # Sensitivity: the CPU picture without the emitters' light and emission is far off there.
        mats = [dict(m) for m in b.meta["materials"]]
        for m in mats:
            m.pop("emissive", None)
            m.pop("emissive_texture", None)
        dark = prtkit.Bundle(dict(b.meta, materials=mats),
                             {k: a for k, a in b.arrays.items() if k not in ("emission", "emitted")})
        alt, _, _ = cpu(dark)
        d = np.abs(img - alt).max(axis=-1)
        lit_floor = inner & ~window & (ref.max(axis=-1) - alt.max(axis=-1) > 10)
        assert lit_floor.sum() > 500 and d[lit_floor].mean() > 10
        assert d[window & inner].mean() > 20
    finally:
        page.close()
