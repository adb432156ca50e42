"""The viewer draws glossy texel bundles (headless chromium, WebGL2 through SwiftShader).

Scene: tests/texel_scenes.py's sphere over a two-triangle floor, baked per texel with glossy
transfer (order 3, 128 samples, a coarse 32-texel atlas so that texels span several pixels) and
compressed with CPCA 8 x 4 keeping the raw matrices, in two variants: one grey channel without
bounces whose rows carry per-row glTF materials (``roughness`` / ``metallic``, varying
continuously over the ball: per-row GGX lobes with tables interpolated between roughness nodes),
and three channels with one bounce and one Phong BRDF.  Each texel holds the transferred incident
radiance L_r = M_r l; the page applies prtkit.relight's BRDF.  What is proved, per variant:

* the page loads the bundle with no console error and offers the CPCA and raw modes;
* **per texel** ("glossy lobe per pixel" off): the GPU image equals ``prtkit.render``'s (each
  texel's exit radiance toward the eye from its own sample point, then the lightmap stencil) within
  tests/test_view_browser.py's tolerances (display-linear over eroded covered pixels: mean 2.5e-3,
  p99 6e-3; the 8-bit output alone is up to 2e-3), CPCA and raw, under a turned lighting;
* **per pixel** (the default): the GPU image equals an independent numpy oracle built on
  ``prtkit.render``'s visibility buffer (for each stencil texel its L_r, albedo and lobe with the
  pixel's own interpolated normal toward the eye from its own interpolated point, through
  ``prtkit.brdf.response.build_response``) within the same tolerances, and differs from the
  per-texel image by more than 1.5 times the p99 tolerance (the test tells the two recipes apart);
* two lighting rotations give pictures far apart (mean > 5x, p99 > 10x the tolerances), and both
  match the CPU renderer.
"""

from __future__ import annotations

import numpy as np
import pytest

import prtkit
from external import launched_chromium
from test_view_browser import CHROMIUM_ARGS, MEAN_TOL, P99_TOL, Viewer, compare, test_light

pytestmark = [pytest.mark.browser]
SIZE = (224, 192)
OBLIQUE = dict(position=(2.2, 2.0, 3.2), target=(0.0, 0.4, 0.0), fov=45.0, near=0.5, far=20.0)
TURN = np.array([[0.0, 0, 1], [0, 1, 0], [-1, 0, 0]])          # 90 degrees about +Y


def glossy_texel_ball(directory, *, bounces: int, lobes: str):
    """(compressed glossy texel bundle read back from disk, its .prt path).

    ``lobes="rows"``: per-row glTF materials (docs/format.md ``roughness`` / ``metallic``), set
    here to vary continuously over the ball (roughness 0.2 to 0.7 along x, metallic 0.3 to 1 along
    z: hundreds of distinct values, so the GGX tables are interpolated between roughness nodes) and
    rough dielectric on the floor; ``lobes="phong"``: the arrays dropped, one Phong BRDF in meta.
    """
    from test_texel_bake import _ball_over_floor

    glb = _ball_over_floor(directory / "ball.glb")
    raw = prtkit.bake(glb, order=3, samples=128, texels=32, bounces=bounces, glossy=True, workers=1)
    b = prtkit.compress(raw, clusters=8, pca=4, keep_raw=True)
    p = b.sample_positions.astype(np.float64)
    ball = p[:, 1] > 0.3
    if lobes == "rows":
        b.arrays["roughness"] = np.where(ball, 0.2 + 0.5 * np.clip(p[:, 0] + 0.5, 0, 1), 0.8).astype(np.float32)
        b.arrays["metallic"] = np.where(ball, 0.3 + 0.7 * np.clip(p[:, 2] + 0.5, 0, 1), 0.0).astype(np.float32)
    else:
        b.arrays.pop("roughness", None)
        b.arrays.pop("metallic", None)
        b.meta["brdf"] = {"model": "phong", "exponent": 12.0, "specular": [0.5, 0.45, 0.4]}
    path = directory / f"glossy_texels_{lobes}.prt"
    b.save(path)
    return prtkit.load(path), path


@pytest.fixture(scope="module")
def browser():
    with launched_chromium(CHROMIUM_ARGS) as b:        # skips without a browser; fails under CI=true
        yield b


@pytest.fixture(scope="module", params=[(0, "rows"), (1, "phong")], ids=["grey-ggx-rows", "rgb-bounce-phong"])
def ball(request, tmp_path_factory):
    bounces, lobes = request.param
    return glossy_texel_ball(tmp_path_factory.mktemp("gtexel"), bounces=bounces, lobes=lobes)


@pytest.fixture(scope="module")
def viewer(browser, ball):
    v = Viewer(browser, ball[1], size=SIZE)
    yield v
    v.close()


#: Images already drawn in this module, keyed by (bundle file, mode, light rotation, per-pixel): the
#: rotation test's TURN pass is the per-texel CPCA case of the matching test, drawn once (the page
#: and the CPU renderer are deterministic for the same state; every assertion still runs on them).
_DRAWN: dict = {}


def drawn(v: Viewer, ball, cam, l, R, mode: str, per_pixel: bool) -> np.ndarray:
    """:func:`show`, drawn once per (bundle, mode, rotation, per-pixel) in this module."""
    key = ("gpu", str(ball[1]), mode, np.asarray(R, np.float64).tobytes(), per_pixel)
    if key not in _DRAWN:
        _DRAWN[key] = show(v, cam, l, R, mode, per_pixel)
    return _DRAWN[key]


def rendered(r, ball, light, R, mode: str) -> np.ndarray:
    """``r.render(light, mode=mode, tonemap="aces")`` once per (bundle, mode, rotation) in this module."""
    key = ("cpu", str(ball[1]), mode, np.asarray(R, np.float64).tobytes())
    if key not in _DRAWN:
        _DRAWN[key] = r.render(light, mode=mode, tonemap="aces")
    return _DRAWN[key]


def show(v: Viewer, cam, l, R, mode: str, per_pixel: bool) -> np.ndarray:
    v.js("""([c, l, R, m, pp]) => { prtkit.setBackground(false); prtkit.setToneMap('aces'); prtkit.setExposure(0);
            prtkit.setCamera(c); prtkit.setLightCoeffs(l); prtkit.setLightRotation(R); prtkit.setMode(m);
            prtkit.setGlossyPerPixel(pp); }""",
         [{"position": list(cam.position), "target": list(cam.target), "up": list(cam.up), "fov": cam.fov,
           "near": cam.near, "far": cam.far}, l.reshape(-1).tolist(), R.reshape(-1).tolist(), mode, per_pixel])
    return v.image()


def per_pixel_oracle(bundle, renderer, light, use_compressed: bool) -> np.ndarray:
    """(H, W, 3) ACES display-linear image of the per-pixel recipe, from prtkit.render's raster:
    for each of the 4 texels of the pixel's lightmap stencil, that texel's L_r, albedo and lobe
    (prtkit.relight.glossy.material_lobes, or the one BRDF) with the response of the pixel's own
    interpolated normal toward the eye from its own interpolated point; then the stencil weights."""
    from prtkit.brdf.per_row import RowLobes
    from prtkit.brdf.response import build_response
    from prtkit.relight import resolve_brdf
    from prtkit.relight.glossy import material_lobes
    from prtkit.render import tonemap
    from texel_scenes import pixel_stencil

    sidx, swt = pixel_stencil(bundle, renderer.raster)
    L = bundle.transferred_radiance(light, use_compressed=use_compressed)               # (R, 3, n2)
    lobes, brdf = material_lobes(bundle), resolve_brdf(bundle.meta)
    p, n = renderer.surface_points()
    v = np.asarray(renderer.camera.position, np.float64) - p
    v /= np.linalg.norm(v, axis=1, keepdims=True)
    acc = np.zeros((len(sidx), 3))
    for k in range(4):
        rows = sidx[:, k]
        sub = None if lobes is None else RowLobes(lobes.roughness[rows], lobes.f0[rows], lobes.diffuse_weight[rows])
        irr, spec = build_response(n, v, bundle.order, brdf, lobes=sub).apply(L[rows])
        acc += swt[:, k:k + 1] * (bundle.albedo.astype(np.float64)[rows] * irr + spec)
    out = np.zeros(renderer.mask.shape + (3,))
    out[renderer.mask] = acc
    return tonemap(out, "aces")


def test_glossy_texel_bundle_loads(viewer, ball):
    b, _ = ball
    assert b.kind == "glossy" and b.layout == "texel" and b.is_compressed and b.transfer is not None
    assert not [m for m in viewer.console if m[0] in ("error", "pageerror")], viewer.console
    assert set(viewer.js("prtkit.modes()")) == {"cpca", "raw"}
    aw, ah = b.atlas_size
    info = viewer.js("document.getElementById('info').textContent")
    assert f"{b.n_rows:,} texels ({aw}x{ah} atlas)" in info and "glossy" in info


@pytest.mark.parametrize("mode", ["cpca", "raw"])
def test_glossy_texels_match_cpu_renderer_per_texel_and_oracle_per_pixel(viewer, ball, mode):
    from prtkit.render import Camera, Renderer
    from prtkit.sh import rotation

    b, _ = ball
    cam = Camera(**OBLIQUE)
    l = test_light(b.order)
    lr = rotation(b.order, TURN) @ l
    r = Renderer(b, cam, *SIZE)
    cpu_mode = "compressed" if mode == "cpca" else "raw"
    cpu = rendered(r, ball, lr, TURN, cpu_mode)
    gpu_texel = drawn(viewer, ball, cam, l, TURN, mode, False)
    mean, p99 = compare(gpu_texel, cpu, r.mask)
    assert mean < MEAN_TOL and p99 < P99_TOL, ("per texel", mode, mean, p99)
    gpu_pixel = show(viewer, cam, l, TURN, mode, True)
    ref = per_pixel_oracle(b, r, lr, mode == "cpca")
    mean, p99 = compare(gpu_pixel, ref, r.mask)
    assert mean < MEAN_TOL and p99 < P99_TOL, ("per pixel", mode, mean, p99)
    # the comparison can tell the recipes apart: per pixel is not the per-texel (CPU) image
    assert compare(gpu_pixel, cpu, r.mask)[1] > 1.5 * P99_TOL       # measured 1.0e-2 (Phong) to 2.7e-2 (GGX)
    assert not [m for m in viewer.console if m[0] in ("error", "pageerror")], viewer.console


def test_light_rotation_changes_the_picture_and_still_matches(viewer, ball):
    from prtkit.render import Camera, Renderer, decode_srgb
    from prtkit.sh import rotation

    b, _ = ball
    cam = Camera(**OBLIQUE)
    l = test_light(b.order)
    r = Renderer(b, cam, *SIZE)
    imgs = []
    for R in (np.eye(3), TURN):
        gpu = drawn(viewer, ball, cam, l, R, "cpca", False)
        cpu = rendered(r, ball, rotation(b.order, R) @ l, R, "compressed")
        mean, p99 = compare(gpu, cpu, r.mask)
        assert mean < MEAN_TOL and p99 < P99_TOL, (mean, p99)
        imgs.append(decode_srgb(gpu.astype(np.float64) / 255.0))
    d = np.abs(imgs[0] - imgs[1])[r.mask]
    assert d.mean() > 5 * MEAN_TOL and np.percentile(d, 99) > 10 * P99_TOL     # measured 2.0e-2, ~0.2
