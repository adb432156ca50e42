"""The viewer's directional option: a glossy SH texel bundle shaded with the per-pixel normal map
(headless chromium, WebGL2 through SwiftShader).

Scene: tests/test_normal_maps.py's unit floor (surface normal +Y, base colour 0.8) whose normal map
tilts every shading normal 30 degrees toward +X (the tangent, increasing u), and the same floor
with a map tilted toward both +X and +Y of the tangent frame (so the bitangent's sign matters),
baked per texel as glossy transfer (the incident radiance per texel; order 3, 16 x 16 texels, no
shadows) and compressed with CPCA keeping the raw matrices.  The server finds the normal map in
the bake's source scene (prtkit.view.directional: corner tangents, normal-map UVs, the map itself).
What is proved, per pixel against the oracle ``prtkit.render.directional`` (``DirectionalView``:
what ``render_directional`` / ``prtkit render --directional`` draw; ``albedo x sum_l A_l c_lm
y_lm(n_s)``, A_l = 1, 2/3, 1/4 of the clamped cosine over pi) for the same camera and lighting,
within tests/test_view_browser.py's tolerances (display-linear, eroded covered pixels: mean
2.5e-3, 99th percentile 6e-3), CPCA and raw:

* the page offers the option (and only then: a glossy texel bundle without a normal map does not);
* with it on, the page's image is the oracle's;
* sensitivity: the same oracle with the normal map ignored (the flat surface normal) is far from
  the page's image (mean > 10x the tolerance), so a viewer that dropped the normal map fails.
"""

from __future__ import annotations

import numpy as np
import pytest

import prtkit

from external import launched_chromium
from test_normal_maps import TEXELS, TILT_30_RGB, floor_glb
from test_view_browser import CHROMIUM_ARGS, MEAN_TOL, P99_TOL, Viewer, compare, test_light

pytestmark = [pytest.mark.browser]
SIZE = (96, 96)
CAM = dict(position=(0.0, 1.6, 1e-3), target=(0.0, 0.0, 0.0), up=(0.0, 0.0, -1.0), fov=30.0)
MAPS = {"tilt-x": TILT_30_RGB, "tilt-xy": (150, 200, 220)}


@pytest.fixture(scope="module")
def browser():
    with launched_chromium(CHROMIUM_ARGS) as b:        # skips without a browser; fails under CI=true
        yield b


@pytest.fixture(scope="module", params=list(MAPS))
def scene(request, browser, tmp_path_factory):
    from prtkit.mesh import load_mesh

    d = tmp_path_factory.mktemp(f"directional_{request.param}")
    glb = floor_glb(d / "floor.glb", rgb=MAPS[request.param])
    raw = prtkit.bake(glb, order=3, samples=64, texels=TEXELS, bounces=0, workers=1, glossy=True, shadows=False)
    b = prtkit.compress(raw, clusters=2, pca=2, keep_raw=True)
    p = d / "floor.prt"
    b.save(p)
    b = prtkit.load(p)
    v = Viewer(browser, p, size=SIZE)
    yield b, load_mesh(glb), v
    v.close()


def light() -> np.ndarray:
    """An order-3 coloured lighting from the side and above (bands 0-2: the cosine's band 2 counts)."""
    return test_light(3)


def show(v: Viewer, l, mode: str) -> np.ndarray:
    from prtkit.render import Camera

    cam = Camera(**CAM)
    v.js("""([c, l, m]) => { prtkit.setBackground(false); prtkit.setToneMap('aces'); prtkit.setExposure(0);
            prtkit.setCamera(c); prtkit.setLightCoeffs(l); prtkit.setLightRotation([1,0,0,0,1,0,0,0,1]);
            prtkit.setMode(m); prtkit.setDirectional(true); }""",
         [{"position": list(cam.position), "target": list(cam.target), "up": list(cam.up), "fov": cam.fov,
           "near": cam.near, "far": cam.far}, l.reshape(-1).tolist(), mode])
    return v.image()


def oracle(bundle, mesh, l, mode: str, *, flat: bool = False):
    """(ACES display-linear image, mask) of prtkit.render.directional for the test's camera;
    ``flat``: the normal map ignored (every pixel's normal the surface's, +Y)."""
    from prtkit.render import Camera, tonemap
    from prtkit.render.directional import DirectionalView, cosine_zonal
    from prtkit.render.raster import project_vertices, rasterize_mesh
    from prtkit.sh import basis

    cam = Camera(**CAM)
    W, H = SIZE
    raster = rasterize_mesh(bundle.positions, bundle.faces, cam, W, H)
    view = DirectionalView(bundle, mesh, raster, project_vertices(bundle.positions, cam.view_projection(W, H)))
    if flat:
        A = cosine_zonal(bundle.order)[np.repeat(np.arange(bundle.order), 2 * np.arange(bundle.order) + 1)]
        view.weighted_basis = basis(bundle.order, np.tile([0.0, 1.0, 0.0], (len(view.normals), 1))) * A
    img = view.render(l, use_compressed=mode == "cpca")
    return tonemap(img, "aces"), raster.mask


def test_the_page_offers_the_directional_option(scene):
    b, _, v = scene
    assert not [m for m in v.console if m[0] in ("error", "pageerror")], v.console
    assert v.js("prtkit.directionalPossible()") is True
    assert v.js("document.getElementById('directional').parentElement.hidden") is False


@pytest.mark.parametrize("mode", ["cpca", "raw"])
def test_directional_matches_render_directional(scene, mode):
    b, mesh, v = scene
    l = light()
    gpu = show(v, l, mode)
    img, mask = oracle(b, mesh, l, mode)
    assert mask.sum() > 0.9 * mask.size
    mean, p99 = compare(gpu, img, mask)
    print(f"directional {mode}: mean {mean:.2e}, p99 {p99:.2e}")
    assert mean < MEAN_TOL and p99 < P99_TOL, (mode, mean, p99)
    # the normal map matters: the flat normal's picture is far from the page's
    flat, _ = oracle(b, mesh, l, mode, flat=True)
    fm, _ = compare(gpu, flat, mask)
    print(f"  against the flat normal: mean {fm:.2e}")
    assert fm > 10 * MEAN_TOL, fm
    assert not [m for m in v.console if m[0] in ("error", "pageerror")], v.console


def test_no_option_without_a_normal_map(browser, tmp_path):
    """A glossy texel bundle whose scene has no normal map gets no directional option."""
    from test_directional_cli import _strip_normal_map

    glb = floor_glb(tmp_path / "flat.glb")
    _strip_normal_map(glb)
    b = prtkit.bake(glb, order=2, samples=16, texels=16, bounces=0, workers=1, glossy=True, shadows=False)
    p = tmp_path / "flat.prt"
    b.save(p)
    v = Viewer(browser, p, size=SIZE)
    try:
        assert v.js("prtkit.directionalPossible()") is False
        assert v.js("document.getElementById('directional').parentElement.hidden") is True
        with pytest.raises(Exception, match="normal-mapped"):
            v.js("prtkit.setDirectional(true)")
    finally:
        v.close()
