"""The Embree 4 occlusion filter (prtkit.baking.embree_filter) against the re-trace route and analytic shadows.

* **Parity, ray by ray.**  The bake's own occlusion rays (captured from a bake of a floor under three
  stacked cut-out quads, so rays cross up to three layers) give the same answer through the filter
  and through the re-trace route (:func:`prtkit.baking.alpha.occluded_retrace`): exactly, for MASK
  (the decision depends only on the hit point) and for BLEND (both draw the random number of a
  crossing from ``(seed, ray id, face)``).
* **Analytic shadow.**  The checkerboard-masked quad of ``test_alpha_masks`` casts its closed-form
  shadow through either route; and two cut-out quads closer than the re-trace route's restart
  distance (a hole-everywhere quad just under the checkerboard) still cast the checkerboard's shadow
  through the filter, which sees every hit of the ray (tolerances as in ``test_alpha_masks``).
* **Determinism.**  Same bytes for 1 and 2 threads and any chunking.
* **Fallback.**  An Embree library that cannot be loaded gives the re-trace route's bake and one log line.
"""

from __future__ import annotations

import logging

import numpy as np
import pytest

import prtkit
import test_alpha_masks as tam
from gltf_scenes import GltfBuilder, grid
from prtkit.baking import alpha, embree_filter

S = tam.S


def stacked_scene(path, mode="MASK", alpha_value=1.0, heights=(0.1, 0.2, 0.3)):
    """A floor under quads at ``heights`` (each 1 x 1, shifted by a quarter check per layer so the
    holes of one layer lie over solid checks of the next), textured with the 4 x 4 checkerboard."""
    g = GltfBuilder()
    fp, ff, _ = grid(12, 12, size=(0.9, 0.9))
    g.node(g.mesh([dict(positions=fp, faces=ff, normals=np.tile([0, 1, 0], (len(fp), 1)),
                        material=g.material("floor", (0.5, 0.5, 0.5, 1)))], name="floor"))
    tex = g.texture(g.image(tam.checker_alpha()), 33071, 33071)
    leaf = g.material("leaf", (0.6, 0.6, 0.6, alpha_value), texture=tex, double_sided=True)
    g.doc["materials"][leaf]["alphaMode"] = mode
    for k, h in enumerate(heights):
        qp, qf, quv = grid(1, 1, size=(1.0, 1.0), center=(0.0625 * k, h, 0.0))
        g.node(g.mesh([dict(positions=qp, faces=qf[:, [0, 2, 1]], normals=np.tile([0, -1, 0], (len(qp), 1)),
                            uv0=np.column_stack([quv[:, 0], 1 - quv[:, 1]]), material=leaf)], name=f"leaf{k}"))
    g.save(path)
    return path


def captured_rays(path, samples=256):
    """The occlusion rays of a shadow-only bake: ``(scene arrays, o, w, ids, seed)`` of all chunks."""
    got = []
    real = alpha.occluded

    def spy(scene, o, w, ids, seed, **kw):
        got.append((scene, o.copy(), w.copy(), ids.copy(), seed))
        return real(scene, o, w, ids, seed, **kw)

    alpha.occluded = spy
    try:
        prtkit.bake(path, order=2, samples=samples, bounces=0, workers=1)
    finally:
        alpha.occluded = real
    sc = got[0][0]
    return (sc, np.concatenate([g[1] for g in got]), np.concatenate([g[2] for g in got]),
            np.concatenate([g[3] for g in got]), got[0][4])


def filter_route(sc):
    fs = alpha.filtered_scene(sc)
    assert fs is not None, embree_filter.unavailable_reason()
    return fs


@pytest.fixture(autouse=True)
def _default_route():
    alpha.ROUTE = "filter"
    yield
    alpha.ROUTE = "filter"


@pytest.mark.parametrize("mode", ["MASK", "BLEND"])
def test_the_filter_blocks_exactly_the_rays_the_retrace_route_blocks(tmp_path, mode):
    sc, o, w, ids, seed = captured_rays(stacked_scene(tmp_path / "s.glb", mode, alpha_value=1.0 if mode == "MASK"
                                                      else 0.5))
    got = filter_route(sc).occluded(o, w, ids, seed, sc.materials, sc.uvs)
    ref = alpha.occluded_retrace(sc, o, w, ids, seed)
    assert np.array_equal(got, ref), int((got != ref).sum())
    # the scene exercises the layers: some rays pass holes of every quad, some are stopped under them
    up = o[:, 1] < 0.05
    assert 0.05 < np.mean(got[up] == 0) < 0.95


@pytest.mark.parametrize("route", ["filter", "retrace"])
def test_the_checkerboard_mask_casts_its_analytic_shadow_through_either_route(tmp_path, route):
    alpha.ROUTE = route
    alpha._FILTER_CACHE.clear()
    tam.test_checkerboard_mask_casts_the_analytic_checkerboard_shadow(tam.write_scene(tmp_path / "m.glb"), 0)
    assert (route == "filter") == any(v is not None for v in alpha._FILTER_CACHE.values())


def test_a_hole_just_in_front_of_a_solid_check_does_not_hide_it(tmp_path):
    """Quad A (alpha 0 everywhere: all hole) lies a tenth of the re-trace route's restart distance
    under the checkerboard quad B; the filter still sees B, so the floor gets B's analytic shadow."""
    path = tmp_path / "near.glb"
    g = GltfBuilder()
    fp, ff, _ = grid(12, 12, size=(0.9, 0.9))
    g.node(g.mesh([dict(positions=fp, faces=ff, normals=np.tile([0, 1, 0], (len(fp), 1)),
                        material=g.material("floor", (0.5, 0.5, 0.5, 1)))], name="floor"))
    diag = np.sqrt(1.0 ** 2 + tam.H ** 2 + 1.0 ** 2)
    d = 0.1 * alpha.RESTART_SCALE * diag
    clear = np.array(tam.checker_alpha())
    clear[..., 3] = 0
    for name, img, h in (("hole", clear, tam.H - d), ("leaf", tam.checker_alpha(), tam.H)):
        tex = g.texture(g.image(img), 33071, 33071)
        m = g.material(name, (0.6, 0.6, 0.6, 1.0), texture=tex, double_sided=True)
        g.doc["materials"][m]["alphaMode"] = "MASK"
        qp, qf, quv = grid(1, 1, size=(1.0, 1.0), center=(0.0, h, 0.0))
        g.node(g.mesh([dict(positions=qp, faces=qf[:, [0, 2, 1]], normals=np.tile([0, -1, 0], (len(qp), 1)),
                            uv0=np.column_stack([quv[:, 0], 1 - quv[:, 1]]), material=m)], name=name))
    g.save(path)
    b = prtkit.bake(path, order=2, samples=S, bounces=0, workers=1)
    p, got = tam.floor_fraction(b, b.transfer)
    expected = 1.0 - sum(tam.rect_ff(p, *r, tam.H) for r in tam.solid_checks())
    tol = 5 * np.sqrt(np.maximum(expected * (1 - expected), 1.0 / S) / S) + 1e-3
    assert np.all(np.abs(got - expected) <= tol), np.max(np.abs(got - expected) / tol)


def test_threads_and_chunking_give_the_same_bytes(tmp_path):
    path = stacked_scene(tmp_path / "b.glb", "BLEND", alpha_value=0.5)
    sc, o, w, ids, seed = captured_rays(path, samples=64)
    fs = filter_route(sc)
    one = fs.occluded(o, w, ids, seed, sc.materials, sc.uvs, threads=1)
    two = fs.occluded(o, w, ids, seed, sc.materials, sc.uvs, threads=2)
    assert one.tobytes() == two.tobytes()
    half = len(o) // 3                               # a batch split anywhere answers each ray alike
    parts = np.concatenate([fs.occluded(o[a:b], w[a:b], ids[a:b], seed, sc.materials, sc.uvs)
                            for a, b in ((0, half), (half, len(o)))])
    assert parts.tobytes() == one.tobytes()
    kw = dict(order=2, samples=64, bounces=0, workers=1)
    assert prtkit.bake(path, **kw).transfer.tobytes() == prtkit.bake(path, chunk_size=7, **kw).transfer.tobytes()


def test_without_the_embree_library_the_bake_retraces_and_says_so_once(tmp_path, caplog, monkeypatch):
    path = stacked_scene(tmp_path / "s.glb")
    kw = dict(order=2, samples=64, bounces=0, workers=1)
    alpha.ROUTE = "retrace"
    ref = prtkit.bake(path, **kw).transfer
    alpha.ROUTE = "filter"
    monkeypatch.setattr(embree_filter, "LIBRARY_PATH", str(tmp_path / "no-such-libembree4.so.4"))
    embree_filter._reset_for_tests()
    alpha._FILTER_CACHE.clear()
    try:
        with caplog.at_level(logging.WARNING, logger="prtkit.baking.embree_filter"):
            got = prtkit.bake(path, **kw).transfer
            prtkit.bake(path, chunk_size=50, **kw)
        lines = [r.getMessage() for r in caplog.records if r.name == "prtkit.baking.embree_filter"]
        assert len(lines) == 1 and "no-such-libembree4" in lines[0] and "re-tracing" in lines[0]
        assert got.tobytes() == ref.tobytes()
    finally:
        monkeypatch.undo()
        embree_filter._reset_for_tests()
        alpha._FILTER_CACHE.clear()
    assert filter_route(captured_rays(path, samples=16)[0]) is not None


def test_a_pool_of_workers_forked_after_an_in_process_bake_gives_the_same_bytes(tmp_path):
    """Worker processes are forked: each makes its own Embree device and filtered scene."""
    path = stacked_scene(tmp_path / "b.glb", "BLEND", alpha_value=0.5)
    kw = dict(order=2, samples=64, bounces=0, chunk_size=40)
    one = prtkit.bake(path, workers=1, **kw)
    assert alpha._FILTER_CACHE                      # the parent holds a filtered scene now
    two = prtkit.bake(path, workers=2, **kw)
    assert one.transfer.tobytes() == two.transfer.tobytes()
