"""Alpha-masked bake benchmark (issue 23): a cut-out canopy over a floor, masked vs the same scene opaque.

    .venv/bin/python benchmarks/bench_alpha.py            # 256 samples
    .venv/bin/python benchmarks/bench_alpha.py --quick    # 64 samples, 30 % of the cards

Two scenes (:data:`SCENES`), each a floor (a 96 x 96 grid) with leaf cards (random quads, each two
triangles, double-sided) and a few opaque boxes: a **canopy** of 400 cards in a slab over the whole
floor (every floor ray crosses foliage: the worst case for re-tracing), and a **courtyard** of 120
cards in two plant beds inside four walls (the scene issue 23 describes); every card
carries a 64 x 64 RGBA texture whose alpha is a leaf silhouette (an ellipse with a notched edge:
about 60 % of the card is a hole).  The same GLB is written twice: ``alphaMode: MASK`` (cutoff 0.5)
and ``alphaMode: OPAQUE`` - the strongest baseline, the identical geometry, rays and chunking,
traced by the same Embree build with nothing to skip.

Figures, each the median of 3 interleaved runs (the machine is shared; load averages recorded):

* ``shadow``: bakes without bounces.  The masked bake's occlusion rays take the **filter** route
  (one Embree 4 occlusion query per ray, holes rejected inside the traversal by an occlusion filter:
  :mod:`prtkit.baking.embree_filter`); the same masked bake through the **re-trace** route
  (``prtkit.baking.alpha.ROUTE = "retrace"``: solid faces, cut-out faces, then layer by layer) is
  timed beside it as ``retrace_s``;
* ``bounce``: bakes with one bounce (closest-hit queries, re-traced past every hole).
* ``queries``: the occlusion queries alone, on the rays of the masked shadow bake (captured from
  it), best of 3 interleaved: the masked scene through the filter (1 and 2 threads) and through the
  re-trace route; the opaque scene through embreex (what the opaque bake runs) and through the
  filter route's own tracer with no filtered geometry (``same path``: the same ctypes/numba loop,
  the same robust Embree scene, minus the filter).

Goal (issue 23): masked bake / opaque bake <= 1.5 for each.  The goal compares **bakes**, each as
prtkit runs it (the opaque one through embreex): that is the cost a user sees.  The query figures
say where it comes from: ``filter / opaque (same path)`` is the filter's own price (its callbacks
and texture lookups), ``filter / opaque (embreex)`` the price against the shipped opaque tracer;
both are reported as ratios.  Writes ``benchmarks/out/bench_alpha.json``.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "benchmarks" / "out" / "bench_alpha.json"
sys.path.insert(0, str(ROOT / "src"))
sys.path.insert(0, str(ROOT / "benchmarks"))
sys.path.insert(0, str(ROOT / "tests"))

from benchlib import goal, load_avg, ratio  # noqa: E402


def leaf_alpha(n: int = 64) -> np.ndarray:
    """(n, n, 4) uint8 green card, alpha 255 inside a notched ellipse, 0 outside (about 40 % solid)."""
    y, x = (np.mgrid[0:n, 0:n] + 0.5) / n * 2 - 1
    r = np.sqrt((x / 0.55) ** 2 + (y / 0.95) ** 2) * (1 + 0.12 * np.sin(9 * np.arctan2(y, x)))
    img = np.zeros((n, n, 4), np.uint8)
    img[..., 1] = 160
    img[..., 3] = np.where(r < 1.0, 255, 0)
    return img


#: The two scenes: a dense canopy over the whole floor (every floor ray crosses foliage: the worst
#: case for re-tracing) and a courtyard (plants in two beds, opaque walls and boxes: the scene the
#: issue describes).  ``(cards, beds as (x, z, half extent), card heights)``.
SCENES = {
    "canopy": (400, [(0.0, 0.0, 1.6)], (0.6, 1.3)),
    "courtyard": (120, [(-1.1, -1.1, 0.5), (1.1, 0.9, 0.5)], (0.15, 0.8)),
}


def build(path: Path, scene: str, mode: str, quick: bool = False, seed: int = 0) -> dict:
    from gltf_scenes import GltfBuilder, grid

    cards, beds, (h0, h1) = SCENES[scene]
    cards = cards * 3 // 10 if quick else cards
    rng = np.random.default_rng(seed)
    g = GltfBuilder()
    fp, ff, _ = grid(96, 96, size=(4.0, 4.0))
    g.node(g.mesh([dict(positions=fp, faces=ff, normals=np.tile([0, 1, 0], (len(fp), 1)),
                        material=g.material("floor", (0.5, 0.5, 0.5, 1)))], name="floor"))
    tex = g.texture(g.image(leaf_alpha()), 33071, 33071)
    leaf = g.material("leaf", (0.3, 0.6, 0.2, 1), texture=tex, double_sided=True)
    g.doc["materials"][leaf]["alphaMode"] = mode
    if mode == "MASK":
        g.doc["materials"][leaf]["alphaCutoff"] = 0.5
    corners = np.array([[-0.5, 0, -0.5], [0.5, 0, -0.5], [0.5, 0, 0.5], [-0.5, 0, 0.5]]) * 0.35
    uv = np.array([[0, 1], [1, 1], [1, 0], [0, 0]], np.float64)      # glTF convention (v down)
    pos, faces, uvs = [], [], []
    for k in range(cards):
        a, b = rng.uniform(0, 2 * np.pi), rng.uniform(-0.9, 0.9)
        Rz = np.array([[np.cos(b), -np.sin(b), 0], [np.sin(b), np.cos(b), 0], [0, 0, 1]])
        Ry = np.array([[np.cos(a), 0, np.sin(a)], [0, 1, 0], [-np.sin(a), 0, np.cos(a)]])
        bx, bz, e = beds[k % len(beds)]
        c = np.array([bx + rng.uniform(-e, e), rng.uniform(h0, h1), bz + rng.uniform(-e, e)])
        pos.append(corners @ (Ry @ Rz).T + c)
        faces.append(np.array([[0, 2, 1], [0, 3, 2]]) + 4 * k)
        uvs.append(uv)
    g.node(g.mesh([dict(positions=np.concatenate(pos), faces=np.concatenate(faces), uv0=np.concatenate(uvs),
                        material=leaf)], name="canopy"))
    import trimesh

    box = trimesh.creation.box((0.3, 0.5, 0.3))
    bm = g.mesh([dict(positions=box.vertices, faces=box.faces, normals=box.vertex_normals,
                      material=g.material("box", (0.7, 0.7, 0.7, 1)))], name="box")
    for k in range(6):
        g.node(bm, translation=(rng.uniform(-1.5, 1.5), 0.25, rng.uniform(-1.5, 1.5)))
    if scene == "courtyard":                                   # four walls around the floor
        wall = trimesh.creation.box((4.0, 1.2, 0.1))
        wm = g.mesh([dict(positions=wall.vertices, faces=wall.faces, normals=wall.vertex_normals,
                          material=g.material("wall", (0.6, 0.55, 0.5, 1)))], name="wall")
        for ang, (x, z) in ((0.0, (0, -2.05)), (0.0, (0, 2.05)), (np.pi / 2, (-2.05, 0)), (np.pi / 2, (2.05, 0))):
            g.node(wm, translation=(x, 0.6, z), rotation=(0.0, np.sin(ang / 2), 0.0, np.cos(ang / 2)))
    g.save(path)
    return {"floor_vertices": int(len(fp)), "cards": cards, "card_triangles": 2 * cards, "boxes": 6,
            "walls": 4 if scene == "courtyard" else 0}


def bake_seconds(path: Path, samples: int, bounces: int) -> float:
    import prtkit

    t0 = time.perf_counter()
    prtkit.bake(path, order=3, samples=samples, bounces=bounces, workers=1)
    return time.perf_counter() - t0


def captured_rays(path: Path, samples: int):
    """``(scene arrays, o, w, ids, seed)``: the occlusion rays of a shadow-only bake of ``path``."""
    import prtkit
    from prtkit.baking import alpha

    got, real = [], alpha.occluded

    def spy(scene, o, w, ids, seed, **kw):
        got.append((scene, o.copy(), w.copy(), ids.copy(), seed))
        return real(scene, o, w, ids, seed, **kw)

    alpha.occluded = spy
    try:
        prtkit.bake(path, order=3, samples=samples, bounces=0, workers=1)
    finally:
        alpha.occluded = real
    return (got[0][0], np.concatenate([g[1] for g in got]), np.concatenate([g[2] for g in got]),
            np.concatenate([g[3] for g in got]), got[0][4])


def query_case(masked: Path, samples: int) -> dict:
    """Occlusion queries alone on the masked shadow bake's rays (see the module docstring)."""
    from prtkit.baking import alpha, embree_filter, work

    sc, o, w, ids, seed = captured_rays(masked, samples)
    fs = alpha.filtered_scene(sc)
    if fs is None:
        return {"skipped": embree_filter.unavailable_reason()}
    es = work.embree_scene(sc)                                      # all faces solid: the opaque scene
    same = embree_filter.filtered_scene(sc.positions, sc.faces, np.zeros(len(sc.faces), bool))
    fns = {"filter_s": lambda: fs.occluded(o, w, ids, seed, sc.materials, sc.uvs),
           "filter_2_threads_s": lambda: fs.occluded(o, w, ids, seed, sc.materials, sc.uvs, threads=2),
           "retrace_s": lambda: alpha.occluded_retrace(sc, o, w, ids, seed),
           "opaque_embreex_s": lambda: es.run(o, w, query="OCCLUDED"),
           "opaque_same_path_s": lambda: same.occluded(o, w, ids, seed, sc.materials, sc.uvs)}
    a, b = fns["filter_s"](), fns["retrace_s"]()
    res = {"rays": int(len(o)), "blocked_masked": float(np.mean(a == 0)),
           "blocked_opaque": float(np.mean(fns["opaque_embreex_s"]() >= 0)),
           "rays_differing_from_retrace": int(np.sum(a != b)),
           "note_differing": "re-trace restarts a ray 1e-5 x diagonal past a hole and skips a solid "
                             "cut-out hit closer than that (crossing cards); the filter sees every hit"}
    best = {k: float("inf") for k in fns}
    la0 = load_avg()
    for _ in range(3):
        for k, f in fns.items():
            t0 = time.perf_counter()
            f()
            best[k] = min(best[k], time.perf_counter() - t0)
    res.update(best)
    res["load_avg"] = [la0, load_avg()]
    return res


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="64 samples, 30 % of the cards")
    q = ap.parse_args(argv).quick
    samples = 64 if q else 256
    res: dict = {"machine": {"python": sys.version.split()[0], "platform": platform.platform(),
                             "cpus": os.cpu_count(), "load_avg_start": load_avg(),
                             "note": "shared machine: other jobs run at the same time; see load_avg per timing"},
                 "quick": q, "samples": samples}
    ratios, goals = [], []
    for scene in SCENES:
        res[scene] = scene_case(scene, q, samples, ratios, goals)
    res["ratios"], res["goals"] = ratios, goals
    res["machine"]["load_avg_end"] = load_avg()
    OUT.parent.mkdir(parents=True, exist_ok=True)
    OUT.write_text(json.dumps(res, indent=1))
    for scene in SCENES:
        for k in ("shadow", "bounce"):
            r = res[scene][k]
            extra = f", masked re-trace route {r['retrace_s']:.2f} s" if "retrace_s" in r else ""
            print(f"  {scene} {k}: masked {r['masked_s']:.2f} s, opaque {r['opaque_s']:.2f} s{extra}")
        q = res[scene]["queries"]
        if "rays" in q:
            print(f"  {scene} queries ({q['rays']} rays): filter {q['filter_s']:.2f} s (2 threads "
                  f"{q['filter_2_threads_s']:.2f}), re-trace {q['retrace_s']:.2f} s, opaque embreex "
                  f"{q['opaque_embreex_s']:.2f} s, opaque same path {q['opaque_same_path_s']:.2f} s")
    for g_ in goals:
        print(f"  goal {'met' if g_['met'] else 'MISSED'}: {g_['goal']}: {g_['value']:.4g} {g_['op']} {g_['target']}")
    print(f"wrote {OUT}")
    return 0


def scene_case(scene: str, q: bool, samples: int, ratios: list, goals: list) -> dict:
    """Masked and opaque bakes of one scene, shadow-only and with a bounce, interleaved."""
    res: dict = {}
    with tempfile.TemporaryDirectory() as d:
        masked, opaque = Path(d) / "masked.glb", Path(d) / "opaque.glb"
        res["scene"] = build(masked, scene, "MASK", q)
        build(opaque, scene, "OPAQUE", q)
        from prtkit.baking import alpha, embree_filter

        bake_seconds(masked, 16, 1)                        # warm-up: numba kernels, Embree, imports
        bake_seconds(masked, 16, 0)
        bake_seconds(opaque, 16, 1)
        for name, bounces in (("shadow", 0), ("bounce", 1)):
            tm, to, tr = [], [], []
            la0 = load_avg()
            for _ in range(3):                              # interleaved: the load hits all alike
                tm.append(bake_seconds(masked, samples, bounces))
                to.append(bake_seconds(opaque, samples, bounces))
                if bounces == 0:
                    alpha.ROUTE = "retrace"
                    try:
                        tr.append(bake_seconds(masked, samples, bounces))
                    finally:
                        alpha.ROUTE = "filter"
            m, o = statistics.median(tm), statistics.median(to)
            res[name] = {"masked_s": m, "opaque_s": o, "runs_masked": tm, "runs_opaque": to,
                         "bounces": bounces, "load_avg": [la0, load_avg()],
                         "occlusion_route": "filter" if embree_filter.unavailable_reason() is None else
                         f"retrace ({embree_filter.unavailable_reason()})"}
            if tr:
                res[name].update(retrace_s=statistics.median(tr), runs_retrace=tr)
                ratios.append(ratio(f"masked bake, re-trace route ({scene}, {name})", res[name]["retrace_s"],
                                    f"opaque bake ({scene}, {name})", o, what="seconds"))
            ratios.append(ratio(f"masked bake ({scene}, {name})", m, f"opaque bake ({scene}, {name})", o,
                                what="seconds"))
            goals.append(goal(f"alpha-masked bake <= 1.5 x the opaque bake ({scene}, {name})", m / o, "<=", 1.5,
                              figure=f"{scene} {name}: masked / opaque bake seconds"))
        q = res["queries"] = query_case(masked, samples)
        if "rays" in q:
            for k, label in (("opaque_embreex_s", "opaque scene, embreex occlusion"),
                             ("opaque_same_path_s", "opaque scene, the filter route's tracer without filter")):
                ratios.append(ratio(f"masked occlusion queries, filter ({scene})", q["filter_s"],
                                    f"{label} ({scene})", q[k], what="seconds, same rays"))
            ratios.append(ratio(f"masked occlusion queries, re-trace ({scene})", q["retrace_s"],
                                f"masked occlusion queries, filter ({scene})", q["filter_s"],
                                what="seconds, same rays"))
    return res


if __name__ == "__main__":
    raise SystemExit(main())
