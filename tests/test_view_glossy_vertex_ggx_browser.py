"""The viewer shades glossy *vertex* rows with GGX lobes (headless chromium, WebGL2 through SwiftShader).

Scene: tests/test_texel_bake.py's ball over a floor, baked per vertex with glossy transfer (order 3,
64 samples, no bounces) and compressed with CPCA 6 x 4 keeping the raw matrices, in two variants:
per-row glTF materials (``roughness`` 0.2 to 0.7 along x and ``metallic`` 0.3 to 1 along z over the
ball, rough dielectric floor: the tables interpolated between roughness nodes) and one GGX BRDF
(``meta.brdf``, roughness 0.35, F0 0.5).  Each vertex evaluates its own lobe
(shaders/lobes.js ggxExit, the Kautz table at the view's elevation rotated to the world frame), as
``prtkit.render`` does per vertex before interpolating.  What is proved, per variant, CPCA and raw:

* the page's image equals ``prtkit.render``'s within tests/test_view_browser.py's tolerances
  (display-linear over eroded covered pixels: mean 2.5e-3, p99 6e-3) under a turned lighting;
* sensitivity: the CPU image of the same bundle shaded with a Phong lobe (what the viewer drew
  before) is far from the page's (p99 > 3x the tolerance), so dropping the GGX lobe fails.
"""

from __future__ import annotations

import numpy as np
import pytest

import prtkit
from external import launched_chromium
from test_view_browser import CHROMIUM_ARGS, MEAN_TOL, P99_TOL, Viewer, compare, test_light
from test_view_glossy_texels_browser import OBLIQUE, SIZE, TURN, show

pytestmark = [pytest.mark.browser]


@pytest.fixture(scope="module")
def browser():
    with launched_chromium(CHROMIUM_ARGS) as b:        # skips without a browser; fails under CI=true
        yield b


@pytest.fixture(scope="module", params=["rows", "one"], ids=["ggx-per-row", "ggx-one-brdf"])
def ball(request, browser, tmp_path_factory):
    from test_texel_bake import _ball_over_floor

    d = tmp_path_factory.mktemp("gvertex")
    raw = prtkit.bake(_ball_over_floor(d / "ball.glb"), order=3, samples=64, bounces=0, glossy=True, workers=1)
    b = prtkit.compress(raw, clusters=6, pca=4, keep_raw=True)
    p = b.positions.astype(np.float64)
    ball = p[:, 1] > 0.3
    if request.param == "rows":
        b.arrays["roughness"] = np.where(ball, 0.2 + 0.5 * np.clip(p[:, 0] + 0.5, 0, 1), 0.8).astype(np.float32)
        b.arrays["metallic"] = np.where(ball, 0.3 + 0.7 * np.clip(p[:, 2] + 0.5, 0, 1), 0.0).astype(np.float32)
    else:
        b.arrays.pop("roughness", None)
        b.arrays.pop("metallic", None)
        b.meta["brdf"] = {"model": "ggx", "roughness": 0.35, "specular": [0.5, 0.5, 0.5]}
    path = d / f"glossy_vertex_{request.param}.prt"
    b.save(path)
    b = prtkit.load(path)
    v = Viewer(browser, path, size=SIZE)
    yield b, v
    v.close()


@pytest.mark.parametrize("mode", ["cpca", "raw"])
def test_ggx_vertex_rows_match_cpu_renderer(ball, mode):
    from prtkit.render import Camera, Renderer
    from prtkit.sh import rotation

    b, v = ball
    assert b.kind == "glossy" and b.layout == "vertex"
    assert not [m for m in v.console if m[0] in ("error", "pageerror")], v.console
    cam = Camera(**OBLIQUE)
    l = test_light(b.order)
    lr = rotation(b.order, TURN) @ l
    r = Renderer(b, cam, *SIZE)
    cpu_mode = "compressed" if mode == "cpca" else "raw"
    cpu = r.render(lr, mode=cpu_mode, tonemap="aces")
    gpu = show(v, cam, l, TURN, mode, False)
    mean, p99 = compare(gpu, cpu, r.mask)
    print(f"GGX vertex {mode}: mean {mean:.2e}, p99 {p99:.2e}")
    assert mean < MEAN_TOL and p99 < P99_TOL, (mode, mean, p99)
    # sensitivity: the same bundle shaded with one Phong lobe (the viewer's old vertex recipe)
    phong = prtkit.Bundle(dict(b.meta, brdf={"model": "phong", "exponent": 32.0, "specular": [0.25, 0.25, 0.25]}),
                          {k: a for k, a in b.arrays.items() if k not in ("roughness", "metallic")})
    img_phong = Renderer(phong, cam, *SIZE).render(lr, mode=cpu_mode, tonemap="aces")
    pm, pq = compare(gpu, img_phong, r.mask)
    print(f"  against a Phong lobe: mean {pm:.2e}, p99 {pq:.2e}")
    assert pq > 3 * P99_TOL, pq
    assert not [m for m in v.console if m[0] in ("error", "pageerror")], v.console
