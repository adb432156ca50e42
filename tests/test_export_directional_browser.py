"""The three.js page's directional mode (examples/threejs/glossy.js, ``shade=directional``) draws
``prtkit render --directional``'s picture.

Headless Chromium (SwiftShader) loads the example page with a ``prtkit export --directional``
file of tests/test_export_directional.py's scene (a bumpy normal-mapped floor, normalTexture scale
0.9 and a repeat sampler, and a ball without a normal map): the page samples the material's normal
map at TEXCOORD_2 in the fragment shader, builds the normal with the file's TANGENT and its w
handedness, and applies the cosine lobe (the file's A_l) to the lightmap stencil's incident SH,
times the material's base colour.  What is proved, on interior pixels (mask eroded by one pixel),
with tests/test_export_browser.py's tolerances (8-bit output, float32 GPU arithmetic, the few pixels
where two rasterisers pick different triangles): the page equals the CLI's linear .exr, encoded the
same way, 99.5th percentile <= 2/255 and at most 0.5 % of the pixels above 6/255; and the picture
with the normal map ignored (the interpolated vertex normal) is far from it (p99 > 4 x the
tolerance), so a page that dropped the map fails.
"""

from __future__ import annotations

import functools
import http.server
import shutil
import threading

import numpy as np
import pytest

import prtkit
from prtkit.cli import main
from prtkit.export.lighting_json import write_light_json

from external import launched_chromium
from test_export_browser import ARGS, EXAMPLE, _QuietHandler, _requirements, example_page
from test_export_directional import CAM, ORDER, bumpy_scene, scene_light

pytestmark = pytest.mark.browser
W, H = 160, 120
EXPOSURE = 0.5


@pytest.fixture(scope="module")
def served(tmp_path_factory):
    _requirements()
    root = tmp_path_factory.mktemp("site")
    for name in ("index.html", "main.js", "prt.js", "glossy.js"):
        shutil.copy(EXAMPLE / name, root / name)
    (root / "node_modules").symlink_to(EXAMPLE / "node_modules")
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), functools.partial(_QuietHandler, directory=str(root)))
    threading.Thread(target=server.serve_forever, daemon=True).start()
    yield root, f"http://127.0.0.1:{server.server_address[1]}"
    server.shutdown()
    server.server_close()


@pytest.fixture(scope="module")
def browser(served):
    with launched_chromium(ARGS, _requirements()) as b:
        yield b


def _inner(mask):
    inner = mask.copy()
    inner[1:-1, 1:-1] &= mask[:-2, 1:-1] & mask[2:, 1:-1] & mask[1:-1, :-2] & mask[1:-1, 2:]
    inner[[0, -1], :] = inner[:, [0, -1]] = False
    return inner


def _cli(argv, capsys):
    capsys.readouterr()
    with pytest.raises(SystemExit) as exc:
        main([str(a) for a in argv])
    err = capsys.readouterr().err
    assert exc.value.code in (0, None), err


def test_directional_page_matches_prtkit_render_directional(served, browser, capsys):
    from prtkit.mesh import load_mesh
    from prtkit.render import Camera, encode_srgb, read_image
    from prtkit.render.directional import DirectionalView
    from prtkit.render.raster import project_vertices, rasterize_mesh

    root, url = served
    glb = bumpy_scene(root / "bumpy.glb")
    raw = prtkit.bake(glb, order=ORDER, samples=32, texels=32, bounces=0, workers=1, glossy=True)
    prtkit.compress(raw, clusters=8, pca=4).save(root / "bumpy.prt")
    write_light_json(root / "light.json", scene_light())
    _cli(["export", root / "bumpy.prt", "--directional", "-o", root / "bumpy.glb.directional.glb"], capsys)
    pos, tgt = ",".join(f"{v:.9g}" for v in CAM[0]), ",".join(f"{v:.9g}" for v in CAM[1])
    _cli(["render", root / "bumpy.prt", "--directional", "--env", root / "light.json", "--camera-position", pos,
          "--target", tgt, "--fov", CAM[2], "--width", W, "--height", H, "--no-background", "--exposure", 0,
          "-o", root / "ref.exr"], capsys)
    ref = read_image(root / "ref.exr").astype(np.float64)
    camq = ",".join(f"{v:.9g}" for v in (*CAM[0], *CAM[1], CAM[2], 0.5, 20.0))
    img, state, messages = example_page(browser, url, f"model=bumpy.glb.directional.glb&light=light.json&exposure="
                                        f"{EXPOSURE}&cam={camq}&shade=directional", (W, H),
                                        "{error: prtExample.error, directional: prtExample.directional}")
    assert state["error"] is None, state["error"]
    assert state["directional"] is True
    assert [m for m in messages if m[0] in ("error", "pageerror")] == [], messages
    want = encode_srgb(np.clip(EXPOSURE * ref, 0.0, 1.0)).astype(np.float64) * 255.0
    inner = _inner(ref.sum(axis=-1) > 0)
    assert inner.sum() > 3000 and np.ptp(want[inner], axis=0).max() > 30
    err = np.abs(img.astype(np.float64) - want)[inner].max(axis=-1)
    p995, above = np.percentile(err, 99.5), np.mean(err > 6.0)
    # the same view with the normal map ignored: the vertex normal per pixel
    mesh = load_mesh(glb)
    mesh.corner_tangents = None
    b = prtkit.load(root / "bumpy.prt")
    cam = Camera(position=CAM[0], target=CAM[1], fov=CAM[2])
    raster = rasterize_mesh(b.positions, b.faces, cam, W, H)
    flat_img = DirectionalView(b, mesh, raster, project_vertices(b.positions, cam.view_projection(W, H))).render(scene_light())
    flat = encode_srgb(np.clip(EXPOSURE * flat_img, 0.0, 1.0)).astype(np.float64) * 255.0
    d_flat = np.abs(img.astype(np.float64) - flat)[inner].max(axis=-1)
    print(f"directional page vs prtkit render --directional: {inner.sum()} pixels, max {err.max():.1f}/255, "
          f"p99.5 {p995:.2f}/255, mean {err.mean():.3f}/255, {above * 100:.2f} % above 6/255; normal map "
          f"ignored: p99 {np.percentile(d_flat, 99):.1f}/255, median {np.median(d_flat):.1f}/255")
    assert p995 <= 2.0 and above <= 0.005
    assert np.percentile(d_flat, 99) > 4 * 2.0
