"""Rays through alpha-masked and blended surfaces: the bake's occlusion and bounce queries with holes.

A MASK material is a hole wherever its coverage is below its cutoff, and a BLEND material lets a
ray through with probability ``1 - alpha`` (:mod:`prtkit.mesh.alpha` states the rules).

**Occlusion rays** (the shadow pass: is anything solid in the way?) take the **filter** route where
it is available: one Embree 4 occlusion query per ray, in a scene whose cut-out faces (MASK / BLEND
materials that can have holes) carry an occlusion filter that rejects each hit on a hole inside the
traversal (:mod:`prtkit.baking.embree_filter`: embreex exposes no filter callbacks, so prtkit binds
the Embree 4 library embreex ships with ctypes and compiles the callback with numba).  Where that
library cannot be loaded, :func:`occluded` falls back to the **re-trace** route
(:func:`occluded_retrace`, logged once): the scene is split into its solid and cut-out faces, one
occlusion query against the solid faces settles every ray they block, a second one against the
cut-out faces frees the rays that miss them all, and only the rays left are traced through the
cut-out faces alone, layer by layer, restarting :data:`RESTART_SCALE` x the scene's diagonal past
each hole (at most :data:`MAX_LAYERS` holes per ray, far more than any foliage stack a ray crosses).
:data:`ROUTE` forces the re-trace route (benchmarks, tests).

Both routes block the same rays, with one exception the filter gets right and re-tracing does not:
a solid cut-out hit closer than the restart distance behind a hole (two cards that cross each
other) is skipped by the re-trace route (``benchmarks/bench_alpha.py`` counts them: a few rays in a
million).  ``bench_alpha`` measures the speed (docs/bake.md has the table): the filter route halves
the masked shadow bake (courtyard 1.19 x its opaque bake, canopy 2.12 x, against 2.57 x and
4.26 x re-tracing); what is left is Embree's traversal past the holes, not the coverage lookups.

**Closest-hit rays** (bounces: which solid point does the ray reach?) re-trace through the full
scene (:func:`intersect`): a ray that lands on a hole starts again just past it.

Determinism.  A BLEND decision needs a random number per ray and surface crossed.  Occlusion rays
(both routes) hash it from ``(seed, ray id, face id)`` (:func:`prtkit.baking.embree_filter.blend_uniform`):
Embree calls filters in no defined order along a ray, so the number cannot depend on the
crossing's rank.  Closest-hit rays hash ``(seed, ray id, layer)`` (:func:`uniform`), the layer being
well defined there.  The ray id is ``row * samples + sample``: the same bake gives the same bytes
whatever the chunking or the number of threads.
"""

from __future__ import annotations

import hashlib
import os

import numpy as np

from ..mesh.alpha import holes_at_faces
from . import embree_filter
from .embree_filter import MAX_LAYERS, blend_uniform

#: How occlusion rays pass holes: "filter" (Embree 4 occlusion filter where it loads, the default)
#: or "retrace" (always re-trace; benchmarks and tests compare the two).
ROUTE = "filter"
#: Restart distance past a hole, as a fraction of the scene's bounding-box diagonal (as the ray offset).
RESTART_SCALE = 1e-5

_SPLIT_CACHE: dict[tuple, tuple] = {}
_FILTER_CACHE: dict[tuple, object] = {}


def ray_ids(start: int, n_rows: int, samples: int, traced: np.ndarray) -> np.ndarray:
    """(n_rows * len(traced),) uint64 global ids ``row * samples + sample`` of a chunk's rays
    (row-major, as :func:`prtkit.baking.work.world_rays` lays them out)."""
    rows = np.arange(start, start + n_rows, dtype=np.uint64)[:, None]
    return (rows * np.uint64(samples) + np.asarray(traced, dtype=np.uint64)[None, :]).reshape(-1)


def uniform(seed: int, ids: np.ndarray, layer: int) -> np.ndarray:
    """(N,) float64 uniform in [0, 1): splitmix64 of ``(seed, id, layer)`` (Steele et al. 2014)."""
    with np.errstate(over="ignore"):
        z = (np.asarray(ids, dtype=np.uint64) * np.uint64(MAX_LAYERS + 1) + np.uint64(layer)
             + np.uint64(seed & 0xFFFFFFFF) * np.uint64(0x9E3779B97F4A7C15))
        z = z + np.uint64(0x9E3779B97F4A7C15)
        z = (z ^ (z >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
        z = (z ^ (z >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
        z = z ^ (z >> np.uint64(31))
    return (z >> np.uint64(11)).astype(np.float64) * (1.0 / 9007199254740992.0)


def _geometry_key(scene) -> tuple:
    """What the cached split and filtered scenes depend on: the geometry (``scene.key``, the mesh
    hash) and which faces are cut-outs - the same mesh may carry other materials in the same process."""
    return scene.key, hashlib.blake2b(np.packbits(scene.cutout_faces).tobytes(), digest_size=16).hexdigest()


def _split_scenes(scene):
    """``(solid Embree scene or None, cut-out Embree scene, cut-out face ids (K,) int64)``, cached per process."""
    key = _geometry_key(scene)
    hit = _SPLIT_CACHE.get(key)
    if hit is not None:
        return hit
    from embreex import rtcore_scene as rtcs
    from embreex.mesh_construction import TriangleMesh

    cut = scene.cutout_faces
    pos = np.ascontiguousarray(scene.positions, dtype=np.float32)

    def build(face_ids):
        s = rtcs.EmbreeScene()
        TriangleMesh(s, pos, np.ascontiguousarray(scene.faces[face_ids], dtype=np.int32))
        return s

    cut_ids = np.flatnonzero(cut)
    solid_ids = np.flatnonzero(~cut)
    out = (build(solid_ids) if solid_ids.size else None, build(cut_ids), cut_ids)
    _SPLIT_CACHE.clear()
    _SPLIT_CACHE[key] = out
    return out


def intersect(scene, es, o: np.ndarray, w: np.ndarray, ids: np.ndarray, seed: int) -> dict:
    """Closest **solid** hit of each ray: Embree's ``output=1`` dict (``primID`` -1 for a miss,
    ``u``, ``v``, ``Ng``, ``tfar`` measured from the original origin) with holes passed through.

    o, w : (N, 3) float32 origins and unit directions; es : the scene's Embree scene;
    ids : (N,) uint64 ray ids (:func:`ray_ids`).
    """
    r = es.run(o, w, output=1)
    r = {k: np.array(v) for k, v in r.items()}
    eps = np.float32(RESTART_SCALE * scene.diagonal)
    travelled = np.zeros(len(o), dtype=np.float32)
    todo = np.flatnonzero(r["primID"] >= 0)
    for layer in range(MAX_LAYERS + 1):
        todo = todo[scene.cutout_faces[r["primID"][todo]]]
        if todo.size == 0:
            break
        through = holes_at_faces(scene.materials, scene.faces, scene.uvs, r["primID"][todo], r["u"][todo],
                                 r["v"][todo], uniform(seed, ids[todo], layer))
        todo = todo[through]
        if todo.size == 0:
            break
        if layer == MAX_LAYERS:            # too many layers: blocked by the last one
            break
        travelled[todo] = r["tfar"][todo] + eps          # tfar counts from the original origin
        o2 = np.ascontiguousarray(o[todo] + travelled[todo, None] * w[todo])
        r2 = es.run(o2, np.ascontiguousarray(w[todo]), output=1)
        for k in r:
            r[k][todo] = r2[k]
        r["tfar"][todo] += travelled[todo]
        todo = todo[r2["primID"] >= 0]
    return r


def occluded(scene, o: np.ndarray, w: np.ndarray, ids: np.ndarray, seed: int, threads: int = 1) -> np.ndarray:
    """(N,) int: -1 where nothing solid is in the way, else 0 (Embree's ``OCCLUDED`` convention).

    One filtered Embree 4 occlusion query per ray (:mod:`prtkit.baking.embree_filter`) where the
    library loads, else :func:`occluded_retrace`; both give the same answer for every ray, but for
    a solid cut-out hit closer than the restart distance behind a hole, which only the filter sees.
    o, w : (N, 3) float32 origins and unit directions; ids : (N,) uint64 ray ids (:func:`ray_ids`).
    """
    fs = filtered_scene(scene) if ROUTE == "filter" else None
    if fs is None:
        return occluded_retrace(scene, o, w, ids, seed)
    return fs.occluded(o, w, ids, seed, scene.materials, scene.uvs, threads=threads)


def filtered_scene(scene):
    """The scene's :class:`~prtkit.baking.embree_filter.FilteredScene` (cached per process), or None."""
    key = _geometry_key(scene) + (os.getpid(),)       # a forked worker builds its own (its own device)
    if key in _FILTER_CACHE:
        return _FILTER_CACHE[key]
    fs = embree_filter.filtered_scene(scene.positions, scene.faces, scene.cutout_faces)
    _FILTER_CACHE.clear()
    _FILTER_CACHE[key] = fs
    return fs


def occluded_retrace(scene, o: np.ndarray, w: np.ndarray, ids: np.ndarray, seed: int) -> np.ndarray:
    """(N,) int: -1 where nothing solid is in the way, else 0 (Embree's ``OCCLUDED`` convention).

    The re-trace route: the solid faces answer first with one occlusion query; the rays they leave
    free are traced through the cut-out faces alone, layer by layer (see the module docstring).
    """
    solid, cut_es, cut_ids = _split_scenes(scene)
    out = np.full(len(o), -1, dtype=np.int64)
    if solid is not None:
        out[solid.run(o, w, query="OCCLUDED") >= 0] = 0
    # rays that miss every cut-out face are settled without a closest-hit query (both occlusion
    # queries run on the whole batch: cheaper than gathering the rays the solid faces left free)
    free = np.flatnonzero((out < 0) & (cut_es.run(o, w, query="OCCLUDED") >= 0))
    if free.size == 0:
        return out
    of, wf = np.ascontiguousarray(o[free]), np.ascontiguousarray(w[free])
    r = cut_es.run(of, wf, output=1)
    prim, u, v, t = np.array(r["primID"]), np.array(r["u"]), np.array(r["v"]), np.array(r["tfar"])
    eps = np.float32(RESTART_SCALE * scene.diagonal)
    travelled = np.zeros(len(free), dtype=np.float32)
    todo = np.flatnonzero(prim >= 0)
    for layer in range(MAX_LAYERS + 1):
        if todo.size == 0:
            break
        face = cut_ids[prim[todo]]
        # BLEND: the number of (ray, face), as the filter route draws it (order-free along the ray)
        through = holes_at_faces(scene.materials, scene.faces, scene.uvs, face, u[todo], v[todo],
                                 blend_uniform(seed, ids[free[todo]], face))
        out[free[todo[~through]]] = 0
        todo = todo[through]
        if todo.size == 0 or layer == MAX_LAYERS:
            out[free[todo]] = 0
            break
        travelled[todo] += t[todo] + eps
        r2 = cut_es.run(np.ascontiguousarray(of[todo] + travelled[todo, None] * wf[todo]),
                        np.ascontiguousarray(wf[todo]), output=1)
        prim[todo], u[todo], v[todo], t[todo] = r2["primID"], r2["u"], r2["v"], r2["tfar"]
        todo = todo[r2["primID"] >= 0]
    return out
