"""Alpha masks in cube-map (all-frequency) exports: the three.js page discards them as glTF says.

Scene: a floor (base colour 0.6), a double-sided leaf card 0.35 above it whose base-colour alpha
is a 4 x 4 checkerboard (0 / 255, clamp-to-edge, ``alphaMode: MASK``, cutoff 0.5: the card of
tests/test_view_alpha_emission_browser.py) and, behind it, a vertical card with
``alphaMode: BLEND`` and base-colour alpha 0.5.  Baked in ``cubemap:8`` per vertex and per texel
(32 x 32 atlas, one bounce, RGB transfer), exported as wavelet vertex rows and CPCA texel rows.

* **MASK.**  The example page (examples/threejs/cubemap.js, three.js's GLTFLoader: ``alphaTest`` =
  ``alphaCutoff``) discards a pixel whose coverage, ``baseColorFactor.a x baseColorTexture.a`` at
  its UV, is below the cutoff, as the SH page (prt.js) does; the floor shows through the holes.
* **BLEND** is drawn opaque, as the SH page and ``prtkit.render`` draw it (no sorting of
  transparent layers).

Both are proved per pixel against ``prtkit.render.Renderer`` (what ``prtkit render`` draws; it
discards masked pixels and draws BLEND opaque) for the same camera and environment, exposure 1/2
so nothing clips, within the example page's tolerance (tests/test_export_materials.py: 99.5th
percentile <= 2/255, at most 0.5 % of pixels above 6/255), over pixels away from silhouettes and
from the card's check borders (the bilinear alpha crosses the cutoff exactly on a border, where the
GPU's 8-bit filtered alpha and the CPU's float64 one may fall on either side: a tie, like
rasteriser tie-breaking on edges).  Each is also shown to be sensitive: the CPU picture with the
leaf card OPAQUE is far from the page's on the holes, and the page's BLEND card is far from that
card alpha-blended over what lies behind it.
"""

from __future__ import annotations

import functools
import http.server
import shutil
import threading

import numpy as np
import pytest

import prtkit
from prtkit.export import export_gltf

from gltf_scenes import GltfBuilder, grid
from test_alpha_masks import checker_alpha
from test_export_cubemap_emission import _page, _QuietHandler, _rot_y

N = 8
W, H = 192, 144
CAM = dict(position=(0.05, 1.25, 1.45), target=(0.0, 0.3, -0.25), fov=55.0, near=0.2, far=10.0)
EXPOSURE = 0.5
BLEND_ALPHA = 0.5
#: The page's exports: wavelet vertex rows and CPCA texel rows (no row map).
PAGE_CASES = (("vertex", "wavelet"), ("texel", "cpca"))
#: Material order of the scene (bundle face_material indices).
FLOOR, LEAF, PANE = 0, 1, 2


def write_scene(path):
    """The floor, the masked leaf card and the BLEND pane of the module docstring, as a .glb."""
    g = GltfBuilder()
    fp, ff, _ = grid(16, 16, size=(2.0, 2.0))
    floor = g.mesh([dict(positions=fp, faces=ff, normals=np.tile([0, 1, 0], (len(fp), 1)),
                         material=g.material("floor", (0.6, 0.6, 0.6, 1)))], name="floor")
    qp, qf, quv = grid(2, 2, size=(0.8, 0.8), center=(-0.45, 0.35, 0.25))
    leaf = g.material("leaf", (0.3, 0.7, 0.2, 1.0), texture=g.texture(g.image(checker_alpha(texels=4)), 33071, 33071),
                      double_sided=True)
    g.doc["materials"][leaf]["alphaMode"] = "MASK"
    card = g.mesh([dict(positions=qp, faces=qf, normals=np.tile([0, 1, 0], (len(qp), 1)),
                        uv0=np.column_stack([quv[:, 0], 1 - quv[:, 1]]), material=leaf)], name="leaf")
    wp, wf, _ = grid(8, 2, size=(0.9, 0.6), center=(0.45, 0.35, -0.7), axis="z")
    pane = g.material("pane", (0.8, 0.3, 0.2, BLEND_ALPHA))
    g.doc["materials"][pane]["alphaMode"] = "BLEND"
    window = g.mesh([dict(positions=wp, faces=wf, normals=np.tile([0, 0, 1], (len(wp), 1)), material=pane)],
                    name="pane")
    for m in (floor, card, window):
        g.node(m)
    g.save(path)
    return path


@pytest.fixture(scope="module")
def bundles(tmp_path_factory):
    glb = write_scene(tmp_path_factory.mktemp("cubemap_alpha") / "scene.glb")
    vertex = prtkit.bake(glb, basis=f"cubemap:{N}", samples=64, bounces=1, workers=1)
    texel = prtkit.bake(glb, basis=f"cubemap:{N}", samples=32, bounces=1, texels=32, workers=1)
    out = {("vertex", "wavelet"): prtkit.compress(vertex, method="wavelet", keep=0.1),
           ("texel", "cpca"): prtkit.compress(texel, method="cpca", clusters=4, pca=3)}
    for b in out.values():
        assert [m.name for m in b.materials] == ["floor", "leaf", "pane"]
        assert (b.materials[LEAF].alpha_mode, b.materials[LEAF].alpha_cutoff) == ("MASK", 0.5)
        assert b.materials[PANE].alpha_mode == "BLEND"
    return out


@pytest.fixture(scope="module")
def site(bundles, tmp_path_factory):
    """A static site: the example page, the exports and the environment (.hdr), and a browser."""
    from external import launched_chromium, require_chromium, require_node_module
    from prtkit.envmap import load_envmap, write_image

    from test_export_allfreq_browser import ARGS, EXAMPLE

    chromium = require_chromium()
    require_node_module("three", "build", "three.module.js")
    root = tmp_path_factory.mktemp("cubemap_alpha_site")
    for name in ("index.html", "main.js", "prt.js", "cubemap.js"):
        shutil.copy(EXAMPLE / name, root / name)
    shutil.copytree(EXAMPLE / "allfreq", root / "allfreq")
    (root / "node_modules").symlink_to(EXAMPLE / "node_modules")
    write_image(root / "env.hdr", load_envmap("default"))
    for case, b in bundles.items():
        export_gltf(b, root / f"{case[0]}_{case[1]}.glb")
    handler = functools.partial(_QuietHandler, directory=str(root))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    with launched_chromium(ARGS, chromium) as br:
        yield br, f"http://127.0.0.1:{server.server_address[1]}", root / "env.hdr"
    server.shutdown()
    server.server_close()


def _with_material(b, i, **changes):
    """The bundle with material ``i``'s keys changed (None: removed)."""
    mats = [dict(m) for m in b.meta["materials"]]
    for k, v in changes.items():
        if v is None:
            mats[i].pop(k, None)
        else:
            mats[i][k] = v
    return prtkit.Bundle(dict(b.meta, materials=mats), b.arrays)


@pytest.mark.browser
@pytest.mark.parametrize("case", PAGE_CASES, ids=lambda c: f"{c[0]}-{c[1]}")
def test_the_page_discards_masked_pixels_like_prtkit_render(bundles, site, case):
    from prtkit.envmap import project_cubemap_basis, read_image
    from prtkit.render import Camera, Renderer, encode_srgb

    from test_export_allfreq_browser import _image
    from test_view_alpha_emission_browser import regions

    br, url, env_path = site
    b = bundles[case]
    yaw = 0.9
    cam = ",".join(f"{v:.9g}" for v in (*CAM["position"], *CAM["target"], CAM["fov"], CAM["near"], CAM["far"]))
    page, messages = _page(br, url, f"model={case[0]}_{case[1]}.glb&env=env.hdr&terms=all&yaw={yaw}"
                                    f"&exposure={EXPOSURE}&cam={cam}")
    try:
        state = page.evaluate("""({error: prtExample.error,
            masked: prtExample.cubemap.materials.map((m) => [m.name, !!m.defines.USE_ALPHA_MASK, m.transparent])})""")
        assert state["error"] is None, state["error"]
        assert [m for m in messages if m[0] in ("error", "pageerror")] == []
        assert sorted(state["masked"]) == [["floor", False, False], ["leaf", True, False], ["pane", False, False]]
        img = _image(page).astype(np.float64)
    finally:
        page.close()
    l = project_cubemap_basis(read_image(env_path), N, rotation=_rot_y(yaw))
    camera = Camera(**CAM)

    def cpu(bundle):
        r = Renderer(bundle, camera, W, H)
        lin = r.render(l, exposure=float(np.log2(EXPOSURE))).astype(np.float64)
        return encode_srgb(np.clip(lin, 0.0, 1.0)) * 255.0, lin, r

    ref, lin, r = cpu(b)
    assert lin.max() < 1.0                                           # nothing clips
    solid, hole, pane, border = regions(b, r)                        # material 2 here is the pane
    mask = r.mask
    inner = mask.copy()
    inner[1:-1, 1:-1] &= mask[:-2, 1:-1] & mask[2:, 1:-1] & mask[1:-1, :-2] & mask[1:-1, 2:]
    inner[[0, -1], :] = inner[:, [0, -1]] = False
    inner &= ~border
    assert inner.sum() > 10000 and (hole & inner).sum() > 500 and (solid & inner).sum() > 500
    assert (pane & inner).sum() > 500
    assert 0.4 < hole.sum() / (hole.sum() + solid.sum()) < 0.6        # half the card is hole
    err = np.abs(img - ref).max(axis=-1)
    for name, sel in (("all", inner), ("holes", hole & inner), ("solid checks", solid & inner),
                      ("BLEND pane", pane & inner)):
        e = err[sel]
        print(f"{case} {name}: {sel.sum()} pixels, 99.5th pct {np.percentile(e, 99.5):.2f}/255, "
              f"max {e.max():.2f}/255, {np.mean(e > 6.0) * 100:.3f} % above 6/255")
        assert np.percentile(e, 99.5) <= 2.0 and np.mean(e > 6.0) <= 0.005, (case, name)
    # Sensitivity, MASK: the CPU picture with the leaf card OPAQUE is far off on the holes.
    opaque, _, _ = cpu(_with_material(b, LEAF, alpha_mode="OPAQUE", alpha_cutoff=None))
    d = np.abs(img - opaque).max(axis=-1)[hole & inner]
    print(f"{case}: page vs the card drawn opaque, on the holes: mean {d.mean():.1f}/255")
    assert d.mean() > 10
    # Sensitivity, BLEND: the pane alpha-blended (in the page's sRGB framebuffer) over what lies
    # behind it (the CPU picture with the pane all hole: MASK, cutoff above its alpha) is far off.
    behind, _, _ = cpu(_with_material(b, PANE, alpha_mode="MASK", alpha_cutoff=1.0))
    blended = BLEND_ALPHA * ref + (1.0 - BLEND_ALPHA) * behind
    d = np.abs(img - blended).max(axis=-1)[pane & inner]
    print(f"{case}: page vs the pane blended, on the pane: mean {d.mean():.1f}/255")
    assert d.mean() > 10
