"""The viewer's runtime sun casts shadows through alpha holes (headless chromium).

The time of day's sun (viewer/src/timeofday/) shadows with three.js DirectionalLight shadow maps,
drawn by three.js's own depth material; a ``alphaMode: MASK`` material tells it its coverage
(materials.js shadowCoverage), so a masked leaf lets the sun through its holes.

Scene: a floor (base colour 0.6, 2 x 2) and, 0.5 above it, a double-sided 0.8 x 0.8 card whose
base-colour alpha is tests/test_alpha_masks.py's 4 x 4 checkerboard (cutoff 0.5), baked per vertex
(order 2, one bounce, holes honoured by the bake) and compressed with ``sun_split``.  The sun is
nearly overhead (the equator at the March equinox, 12:07 UTC: elevation about 89.6 degrees), the
camera low under the card.  The oracle is analytic in the holes: ``prtkit.render`` with that sun
and the card made OPAQUE (a solid shadow) plus, on the floor pixels whose ray toward
the sun's centre leaves through a hole of the card (prtkit.mesh.alpha coverage at the hit's UV),
the sun's unblocked direct light ``albedo E max(0, n.s) / pi``.  What is proved, on the floor,
away from the shadow's check edges (+-2 px: a shadow map's PCF and rays differ there):

* the page's frame equals the oracle within tests/test_view_browser.py's tolerances
  (display-linear mean 2.5e-3, p99 6e-3), in the holes' light and in the solid checks' shadow;
* the part of the card's shadow footprint the page shows lit is the checkerboard's hole fraction
  (analytic 0.5 of the footprint; within 0.05), where a solid shadow would give 0;
* sensitivity: the CPU's solid shadow is far from the page in the holes;
* ``prtkit.render`` of the masked card (its sun rays pass the holes) equals the oracle too.
"""

from __future__ import annotations

import numpy as np
import pytest

import prtkit

from external import launched_chromium
from gltf_scenes import GltfBuilder, grid
from test_alpha_masks import checker_alpha
from test_view_alpha_emission_browser import region_diff
from test_view_browser import CHROMIUM_ARGS, MEAN_TOL, P99_TOL, Viewer

pytestmark = [pytest.mark.browser]
SIZE = (224, 192)
CARD_Y = 0.5
CAM = dict(position=(0.0, 0.42, 1.25), target=(0.0, 0.0, -0.1), fov=50.0, near=0.2, far=10.0)
NOON = dict(on=True, date="2026-03-20", minutes=12 * 60 + 7, latitude=0.0, longitude=0.0, utcOffset="+00:00")
EDGE_PX = 2


def write_scene(path):
    g = GltfBuilder()
    fp, ff, _ = grid(16, 16, size=(2.0, 2.0))
    floor = g.mesh([dict(positions=fp, faces=ff, normals=np.tile([0, 1, 0], (len(fp), 1)),
                         material=g.material("floor", (0.6, 0.6, 0.6, 1)))], name="floor")
    qp, qf, quv = grid(2, 2, size=(0.8, 0.8), center=(0.0, CARD_Y, 0.0))
    leaf = g.material("leaf", (0.3, 0.7, 0.2, 1.0), texture=g.texture(g.image(checker_alpha(texels=4)), 33071, 33071),
                      double_sided=True)
    g.doc["materials"][leaf]["alphaMode"] = "MASK"
    card = g.mesh([dict(positions=qp, faces=qf, normals=np.tile([0, 1, 0], (len(qp), 1)),
                        uv0=np.column_stack([quv[:, 0], 1 - quv[:, 1]]), material=leaf)], name="leaf")
    g.node(floor)
    g.node(card)
    g.save(path)
    return path


@pytest.fixture(scope="module")
def browser():
    with launched_chromium(CHROMIUM_ARGS) as b:        # skips without a browser; fails under CI=true
        yield b


@pytest.fixture(scope="module")
def scene(browser, tmp_path_factory):
    d = tmp_path_factory.mktemp("sun_alpha")
    raw = prtkit.bake(write_scene(d / "scene.glb"), order=2, samples=64, bounces=1, workers=1)
    b = prtkit.compress(raw, method="cpca", clusters=3, pca=3, sun_split=True)
    p = d / "scene.prt"
    b.save(p)
    b = prtkit.load(p)
    assert b.materials[1].alpha_mode == "MASK"
    v = Viewer(browser, p, size=SIZE)
    yield b, v
    v.close()


def through_holes(bundle, p, s) -> tuple[np.ndarray, np.ndarray]:
    """For floor points p (M, 3) and the sun's unit direction s: (under the card, through a hole),
    (M,) bool each - the ray p + t s meets the card's plane inside the card at a coverage below the
    cutoff (prtkit.mesh.alpha at the hit's UV, the card's UV affine in x, z)."""
    from prtkit.mesh.alpha import alpha_table, coverage_at_uv

    card = np.unique(bundle.faces[bundle.face_material == 1])
    cp, cuv = bundle.positions[card].astype(np.float64), bundle.uvs[card].astype(np.float64)
    A = np.column_stack([cp[:, 0], cp[:, 2], np.ones(len(cp))])
    fit = np.linalg.lstsq(A, cuv, rcond=None)[0]                                    # (3, 2)
    q = p + ((CARD_Y - p[:, 1]) / s[1])[:, None] * s[None, :]
    under = (np.abs(q[:, 0]) < 0.4) & (np.abs(q[:, 2]) < 0.4)
    uv = np.column_stack([q[:, 0], q[:, 2], np.ones(len(q))]) @ fit
    table, _ = bundle.material_table()
    at = alpha_table(table)
    cov = coverage_at_uv(at, np.ones(len(q), np.int64), uv)
    return under, under & (cov < at.cutoff[1])


def opaque_copy(bundle):
    """The bundle with every MASK / BLEND material made OPAQUE (a fresh Bundle: no cached tables)."""
    import copy

    from prtkit.bundle import Bundle

    meta = copy.deepcopy(dict(bundle.meta))
    for m in meta.get("materials") or []:
        m["alpha_mode"] = "OPAQUE"
    return Bundle(meta, dict(bundle.arrays))


def test_sun_shadow_map_has_the_cards_holes(scene):
    from prtkit.envmap import Sun, project, sky_environment
    from prtkit.relight.sun import visibility_at
    from prtkit.render import Camera, Renderer, decode_srgb, tonemap
    from scipy.ndimage import binary_dilation, binary_erosion

    b, v = scene
    cam = Camera(**CAM)
    st = v.js("async (s) => prtkit.setTimeOfDay(s)", NOON)
    v.js("""([c]) => { prtkit.setBackground(false); prtkit.setToneMap('aces'); prtkit.setCamera(c); prtkit.setMode('cpca');
                      prtkit.renderNow(); }""",
         [{"position": list(cam.position), "target": list(cam.target), "up": list(cam.up), "fov": cam.fov,
           "near": cam.near, "far": cam.far}])
    gpu = v.image()
    assert not [m for m in v.console if m[0] in ("error", "pageerror")], v.console
    ev = float(v.js("prtkit.exposure()"))
    sun = Sun(st["sun"]["direction"], st["sun"]["irradiance"])
    s = np.asarray(sun.direction, np.float64)
    assert s[1] > 0.999, s                                          # from above

    r = Renderer(b, cam, *SIZE)
    l = np.asarray(project(sky_environment(sun, 3.0, 0.3, height=64), b.order), np.float64)
    p, n = r.surface_points()
    # the solid shadow: the card's holes closed for the sun's rays (the same bundle made OPAQUE),
    # at this view's own pixels (the CPU frame with full disk rays, less what the holes let through)
    E = np.asarray(sun.irradiance, np.float64).reshape(1, 3)
    vis_solid = visibility_at(opaque_copy(b), p, n, sun, samples=16)
    vis_holes = visibility_at(b, p, n, sun, samples=16)
    solid_shadow = r.render(l, mode="compressed", sun=sun, sun_samples=16, sun_shadows="full").astype(np.float64)
    solid_shadow[r.mask] -= (vis_holes - vis_solid)[:, None] * E / np.pi * r.albedo[r.mask]
    floor = b.face_material[r.raster.face_id[r.mask]] == 0
    under, hole = through_holes(b, p, s)
    hole &= floor
    # the light the card's holes let through: the unshadowed direct term minus the CPU's (blocked)
    extra = r.sun_direct(sun, 16, "none") / np.pi - vis_solid[:, None] * E / np.pi
    oracle = solid_shadow.copy()
    oracle[r.mask] += np.where(hole[:, None], extra, 0.0) * r.albedo[r.mask]
    unblocked = solid_shadow.copy()                 # the floor as if the card cast no shadow at all
    unblocked[r.mask] += np.where(floor[:, None], extra, 0.0) * r.albedo[r.mask]
    scale = 2.0 ** ev
    want, cpu_solid = tonemap(oracle * scale, "aces"), tonemap(solid_shadow * scale, "aces")
    cpu_lit = tonemap(unblocked * scale, "aces")

    def image(sel):
        out = np.zeros(r.mask.shape, bool)
        out[r.mask] = sel
        return out

    H, U, F = image(hole), image(under & floor), image(floor)
    k = np.ones((2 * EDGE_PX + 1, 2 * EDGE_PX + 1), bool)
    edges = binary_dilation(H, k) & binary_dilation(U & ~H, k)               # check borders of the shadow
    edges |= binary_dilation(U, k) & binary_dilation(F & ~U, k)              # and of the footprint
    keep = binary_erosion(F, iterations=1) & ~edges
    assert (keep & H).sum() > 1500 and (keep & U & ~H).sum() > 1500, ((keep & H).sum(), (keep & U & ~H).sum())
    mean, p99 = region_diff(gpu, want, keep)
    print(f"sun through holes: mean {mean:.2e}, p99 {p99:.2e} over {int(keep.sum())} px")
    assert mean < MEAN_TOL and p99 < P99_TOL, (mean, p99)
    for name, sel in (("holes", keep & H), ("solid checks", keep & U & ~H)):
        m2, q2 = region_diff(gpu, want, sel)
        print(f"  {name}: mean {m2:.2e}, p99 {q2:.2e}")
        assert m2 < MEAN_TOL and q2 < P99_TOL, (name, m2, q2)
    # the lit part of the footprint is the checkerboard's hole fraction (a solid shadow: 0)
    g = decode_srgb(gpu.astype(np.float64) / 255.0).mean(axis=2)
    mid = 0.5 * (cpu_lit.mean(axis=2) + cpu_solid.mean(axis=2))
    foot = keep & U
    lit_fraction = float((g[foot] > mid[foot]).mean())
    analytic = float(H[foot].mean())
    print(f"  footprint lit fraction {lit_fraction:.3f}, analytic {analytic:.3f}")
    assert abs(analytic - 0.5) < 0.1 and abs(lit_fraction - analytic) < 0.05, (lit_fraction, analytic)
    # sensitivity: the CPU's solid shadow is far from the page in the holes
    assert region_diff(gpu, cpu_solid, keep & H)[0] > 10 * MEAN_TOL
    # and prtkit.render itself (its sun rays pass the holes, prtkit.relight.sun) is the oracle too
    cpu = tonemap(r.render(l, mode="compressed", sun=sun, sun_samples=16).astype(np.float64) * scale, "aces")
    d3 = np.abs(cpu - want)[keep]
    m3, q3 = float(d3.mean()), float(np.percentile(d3, 99))
    print(f"  prtkit.render vs the oracle: mean {m3:.2e}, p99 {q3:.2e}")
    assert m3 < MEAN_TOL and q3 < P99_TOL, (m3, q3)
    v.js("async (s) => prtkit.setTimeOfDay(s)", {"on": False})
