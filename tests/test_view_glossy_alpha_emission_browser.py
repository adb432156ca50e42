"""The viewer discards masked pixels and draws emitters in *glossy* bundles too (headless chromium).

Scene: tests/test_view_alpha_emission_browser.py's floor, masked leaf card (4 x 4 checkerboard
alpha, ``alphaMode: MASK``) and emissive window, baked **glossy** (order 2, one bounce) per vertex
(one Phong BRDF: the viewer's vertex rows shade Phong) and per texel (the scene's own per-row glTF
GGX lobes), compressed with CPCA keeping the raw matrices.  A glossy row relights to exit radiance
(the albedo inside the BRDF), so the emitters' constant light enters as ``albedo x emission`` of
the row (:func:`prtkit.relight.terms.emission_exit_radiance`) and an emitter's own ``L_e`` is added
per pixel.  The oracle is ``prtkit.render.Renderer`` (holes discarded, ``L_e`` per pixel) of the
bundle without its ``emission`` array, plus ``albedo x emission`` of the rows interpolated (vertex
rows) or filtered through the lightmap stencil (texel rows), tone-mapped: what the viewer must
show whether or not ``prtkit render`` itself adds the glossy row term.  What is proved, per pixel
within tests/test_view_browser.py's tolerances (display-linear, mean 2.5e-3, p99 6e-3), the
card's check borders left out (an 8-bit vs float64 alpha tie, as in the diffuse test):

* CPCA and raw, lobe per texel / vertex (prtkit.render's recipe): the whole view, the card's holes
  (the floor behind), its solid checks and the window each match;
* a black environment, lobe per pixel and per vertex: only the emitters' terms show (the lobe of
  zero light is zero in both recipes), and the floor the window lights is bright;
* sensitivity: the same oracle with the card opaque is far off on the holes, and without the row
  term far off on the floor the window lights (so dropping the mask or the emission fails).
"""

from __future__ import annotations

import numpy as np
import pytest

import prtkit

from external import launched_chromium
from test_view_alpha_emission_browser import CAMERA, SIZE, light, region_diff, regions, write_scene
from test_view_browser import CHROMIUM_ARGS, MEAN_TOL, P99_TOL, Viewer, compare

pytestmark = [pytest.mark.browser]
CPU_MODE = {"cpca": "compressed", "raw": "raw"}


@pytest.fixture(scope="module")
def browser():
    with launched_chromium(CHROMIUM_ARGS) as b:        # skips without a browser; fails under CI=true
        yield b


@pytest.fixture(scope="module", params=["vertex", "texel"])
def scene(request, browser, tmp_path_factory):
    d = tmp_path_factory.mktemp(f"glossy_alpha_emission_{request.param}")
    kw = dict(texels=48) if request.param == "texel" else {}
    raw = prtkit.bake(write_scene(d / "scene.glb"), order=2, samples=64, bounces=1, glossy=True, workers=1, **kw)
    b = prtkit.compress(raw, clusters=4, pca=2, keep_raw=True)
    if request.param == "vertex":       # the viewer's vertex rows shade one Phong lobe
        b.arrays.pop("roughness", None)
        b.arrays.pop("metallic", None)
        b.meta["brdf"] = {"model": "phong", "exponent": 12.0, "specular": [0.3, 0.3, 0.3]}
    p = d / "scene.prt"
    b.save(p)
    b = prtkit.load(p)
    assert b.kind == "glossy" and "emission" in b.arrays and b.materials[1].alpha_mode == "MASK"
    v = Viewer(browser, p, size=SIZE)
    yield b, v
    v.close()


def camera():
    from prtkit.render import Camera

    return Camera(**CAMERA)


def show(v: Viewer, l, mode: str, per_pixel: bool) -> np.ndarray:
    cam = camera()
    v.js("""([c, l, m, pp]) => { prtkit.setBackground(false); prtkit.setToneMap('aces'); prtkit.setExposure(0);
            prtkit.setCamera(c); prtkit.setLightCoeffs(l); prtkit.setLightRotation([1,0,0,0,1,0,0,0,1]);
            prtkit.setMode(m); prtkit.setGlossyPerPixel(pp); }""",
         [{"position": list(cam.position), "target": list(cam.target), "up": list(cam.up), "fov": cam.fov,
           "near": cam.near, "far": cam.far}, l.reshape(-1).tolist(), mode, per_pixel])
    return v.image()


def without(bundle, *names, meta=None):
    return prtkit.Bundle(meta or bundle.meta, {k: a for k, a in bundle.arrays.items() if k not in names})


def oracle(bundle, l, mode: str, *, row_term: bool = True, opaque_card: bool = False):
    """(ACES display-linear image, renderer): prtkit.render without the row term, plus the rows'
    albedo x emission through the renderer's own interpolation / stencil (module docstring)."""
    from prtkit.render import Renderer, tonemap
    from texel_scenes import pixel_stencil

    meta = bundle.meta
    if opaque_card:
        mats = [dict(m) for m in meta["materials"]]
        mats[1]["alpha_mode"] = "OPAQUE"
        mats[1].pop("alpha_cutoff", None)
        meta = dict(meta, materials=mats)
    r = Renderer(without(bundle, "emission", meta=meta), camera(), SIZE[0], SIZE[1])
    img = r.render(l, mode=mode).astype(np.float64)
    if row_term:
        rows = bundle.albedo.astype(np.float64) * bundle.arrays["emission"].astype(np.float64)
        if bundle.layout == "texel":
            sidx, swt = pixel_stencil(bundle, r.raster)
            img[r.mask] += np.einsum("nk,nkc->nc", swt, rows[sidx])
        else:
            img += r.raster.interpolate(rows)
    return tonemap(img, "aces"), r


def no_console_errors(v):
    assert not [m for m in v.console if m[0] in ("error", "pageerror")], v.console


@pytest.mark.parametrize("mode", ["cpca", "raw"])
def test_masked_card_and_window_match_the_oracle(scene, mode):
    from scipy.ndimage import binary_erosion

    b, v = scene
    no_console_errors(v)
    l = light()
    gpu = show(v, l, mode, False)
    img, r = oracle(b, l, CPU_MODE[mode])
    solid, hole, window, border = regions(b, r)
    assert solid.sum() > 800 and hole.sum() > 800 and window.sum() > 800, (solid.sum(), hole.sum(), window.sum())
    mean, p99 = compare(gpu, img, r.mask & ~border)
    print(f"{b.layout} {mode}: mean {mean:.2e}, p99 {p99:.2e}")
    assert mean < MEAN_TOL and p99 < P99_TOL, (b.layout, mode, mean, p99)
    for name, sel in (("holes", hole & ~border), ("solid checks", solid & ~border), ("window", window)):
        m2, q2 = region_diff(gpu, img, binary_erosion(sel, iterations=1))
        print(f"{b.layout} {mode} {name}: mean {m2:.2e}, p99 {q2:.2e}")
        assert m2 < MEAN_TOL and q2 < P99_TOL, (b.layout, mode, name, m2, q2)
    # the mask matters: with the card opaque the oracle is far off on its holes
    img_opaque = oracle(b, l, CPU_MODE[mode], opaque_card=True)[0]
    assert region_diff(gpu, img_opaque, hole & ~border)[0] > 10 * MEAN_TOL
    assert 0.4 < hole.sum() / (hole.sum() + solid.sum()) < 0.6
    no_console_errors(v)


@pytest.mark.parametrize("per_pixel", [False, True], ids=["lobe-per-row", "lobe-per-pixel"])
def test_emitters_alone_light_the_scene_in_a_black_environment(scene, per_pixel):
    from prtkit.render import decode_srgb

    b, v = scene
    l = np.zeros((4, 3))
    gpu = show(v, l, "raw", per_pixel)
    img, r = oracle(b, l, "raw")
    solid, hole, window, border = regions(b, r)
    mean, p99 = compare(gpu, img, r.mask & ~border)
    print(f"{b.layout} black, per pixel {per_pixel}: mean {mean:.2e}, p99 {p99:.2e}")
    assert mean < MEAN_TOL and p99 < P99_TOL, (b.layout, per_pixel, mean, p99)
    lit = decode_srgb(gpu.astype(np.float64) / 255.0)
    floor = r.mask & ~window & ~solid & ~border & (img.max(axis=2) > 0.05)
    assert floor.sum() > 2000 and lit[floor].max() > 0.2, (floor.sum(), lit[floor].max())
    # the row term matters: without it the oracle is black where the viewer shows the window's light
    dark = oracle(b, l, "raw", row_term=False)[0]
    assert region_diff(gpu, dark, floor)[0] > 10 * MEAN_TOL
    no_console_errors(v)
