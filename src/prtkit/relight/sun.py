"""A sharp runtime sun over precomputed sky and bounce light (the hybrid shipped engines use).

An SH (or cube-map) sun blurs: at order 5 a half-degree disk becomes a blob and its shadow a
smear.  Shipped engines (deferred radiance transfer volumes, sky occlusion) split the sun's light:

* its **direct** light is computed at runtime with a sharp shadow - here Embree occlusion rays
  from each row's point toward ``samples`` directions spread over the sun's disk (penumbra);
* its **bounce** light (what the scene reflects of it) and the whole **sky** come from the
  precomputed transfer, relit every frame as the sun moves.  Bounce light is smooth in the sun's
  direction, so the sun's projection at the bundle's own basis is enough for it.

For a diffuse row with albedo a, normal n and the bundle's transfer split into its shadowed
direct part ``T_d`` (``transfer_direct``) and its bounce part ``T_b = T - T_d``::

    L_o = a (T . l_env)  +  a (T_b . l_sun)  +  (a / pi) E_sun (1/K) sum_k V(s_k) max(0, n . s_k)

where ``l_env`` and ``l_sun`` are the environment and the sun in the bundle's basis, ``E_sun`` the
sun's RGB irradiance on a surface facing it and ``s_k`` the K disk samples.  The last term is the
same ``a/pi * irradiance`` the transfer's convention uses (B = albedo * (T @ l), with the 1/pi in
T), so an unshadowed surface facing the sun gets exactly ``a E / pi``.

A bundle baked with 0 bounces has no bounce part (T_b = 0).  A compressed bundle keeps its bounce
part when compressed with ``sun_split=True`` (:mod:`prtkit.compression.bounce`: the bounce rows in
the transfer's own clusters) or with the raw transfer (``keep_raw``); otherwise the sun's bounce
light cannot be formed and a one-line error says so.
"""

from __future__ import annotations

import functools

import numpy as np
from numba import njit

from ..errors import BundleKindError, InputError

__all__ = ["SUN_SAMPLES", "sun_visibility", "visibility_at", "disk_visibility", "sun_direct_irradiance",
           "bounce_irradiance", "sun_glossy_direct", "glossy_direct_at", "glossy_bounce_radiance", "check_sun",
           "sun_sh_coefficients", "check_samples", "ray_offset", "casts_shadows", "rays_toward", "disk_ray_sums",
           "lit_sums", "disk_cosines"]

#: Default disk samples per row for the sun's direct term (its penumbra).
SUN_SAMPLES = 16
#: Ray-origin offset as a fraction of the scene's bounding-box diagonal (the bake's rule,
#: :data:`prtkit.baking.work.OFFSET_SCALE`).
OFFSET_SCALE = 1e-4


def check_sun(sun):
    """``sun`` if it is a :class:`prtkit.envmap.Sun` (by its attributes), else InputError."""
    if not all(hasattr(sun, k) for k in ("direction", "irradiance", "disk_samples", "sh")):
        raise InputError(f"sun must be a prtkit.envmap.Sun(direction, irradiance, angular_diameter), "
                         f"got {type(sun).__name__}")
    return sun


def check_samples(samples) -> int:
    """``samples`` (disk rays per point) as an int in 1..4096, else a one-line InputError."""
    if isinstance(samples, bool) or not isinstance(samples, (int, np.integer)) or not 1 <= samples <= 4096:
        raise InputError(f"sun samples must be an integer in 1..4096, got {samples!r}")
    return int(samples)


@functools.lru_cache(maxsize=32)
def _cap_factors(order: int, angular_radius: float) -> np.ndarray:
    """``(order**2,)`` float64: the uniform cap's zonal coefficients over the band norms, one per
    coefficient (:func:`prtkit.envmap.lights.rotate_zh`'s factor), for a sun of this size."""
    from ..envmap.lights import _band_norm, cap_zh

    f = np.repeat(cap_zh(order, angular_radius) / _band_norm(order), 2 * np.arange(order) + 1)
    f.setflags(write=False)
    return f


def sun_sh_coefficients(sun, order: int) -> np.ndarray:
    """The sun's SH coefficients ``(order**2, 3)`` float64, bit for bit
    ``sun.sh(order).coeffs`` (:meth:`prtkit.envmap.Sun.sh`: the cap of radiance
    :attr:`~prtkit.envmap.Sun.radiance` about the sun's direction, rotated by the addition theorem
    ``c_lm = sqrt(4 pi / (2l+1)) z_l y_lm(d)``), without building an SHLight: the per-frame sun of a
    time-of-day relighting.  The cap's zonal factors are kept per (order, disk size); zeros at night."""
    from ..sh import check_order
    from ..sh.basis import basis_unchecked

    order = check_order(order)
    if sun.is_night:
        return np.zeros((order * order, 3))
    d = np.asarray(sun.direction, dtype=np.float64)
    d = d / float(np.linalg.norm(d))                    # a unit vector: basis() would accept it as is
    L = np.asarray(sun.radiance, dtype=np.float64)
    return np.outer(basis_unchecked(order, d) * _cap_factors(order, float(sun.angular_radius)), L)


def _embree(bundle):
    """The Embree scene of the bundle's triangles, built once per bundle (cached on it)."""
    key = (id(bundle.positions), id(bundle.faces))
    hit = bundle.__dict__.get("_sun_embree")
    if hit is None or hit[0] != key:
        from embreex import rtcore_scene as rtcs
        from embreex.mesh_construction import TriangleMesh

        scene = rtcs.EmbreeScene()
        if bundle.faces.shape[0]:
            TriangleMesh(scene, np.ascontiguousarray(bundle.positions, dtype=np.float32),
                         np.ascontiguousarray(bundle.faces, dtype=np.int32))
        hit = bundle.__dict__["_sun_embree"] = (key, scene)
    return hit[1]


class _CutoutScene:
    """The bundle's triangles with their MASK / BLEND materials, in the form the bake's alpha-aware
    queries read (:mod:`prtkit.baking.alpha`): a sun ray passes a hole (coverage below the cutoff)
    as the bake's shadow rays do, so foliage casts dappled shadows rather than solid cards."""

    def __init__(self, bundle, table, cut):
        self.positions = np.asarray(bundle.positions, dtype=np.float64)
        self.faces = np.asarray(bundle.faces, dtype=np.int64)
        self.materials, self.uvs, self.cutout_faces = table, bundle.uvs, cut
        self.diagonal = float(np.linalg.norm(self.positions.max(0) - self.positions.min(0)))
        self.key = ("sun", id(bundle.positions), id(bundle.faces))


def _cutouts(bundle):
    """The bundle's :class:`_CutoutScene`, or None when every face is solid (cached on the bundle)."""
    key = (id(bundle.positions), id(bundle.faces), id(bundle.arrays.get("face_material")))
    hit = bundle.__dict__.get("_sun_cutouts")
    if hit is None or hit[0] != key:
        from ..mesh.alpha import cutout_faces

        scene = None
        if "face_material" in bundle.arrays:
            table = bundle.material_table()[0]
            cut = cutout_faces(table)
            scene = None if cut is None else _CutoutScene(bundle, table, cut)
        hit = bundle.__dict__["_sun_cutouts"] = (key, scene)
    return hit[1]


def _occluded(bundle, o, d) -> np.ndarray:
    """(N,) int, >= 0 where a solid surface blocks the ray (Embree's ``OCCLUDED`` convention),
    holes of MASK / BLEND materials let through (ray ids are the rays' order: BLEND's
    transmission draws are the same for the same rays)."""
    cs = _cutouts(bundle)
    if cs is None:
        return np.asarray(_embree(bundle).run(o, d, query="OCCLUDED"))
    from ..baking import alpha

    return alpha.occluded(cs, o, d, np.arange(o.shape[0], dtype=np.uint64), 0)


def _closest(bundle, o, d) -> np.ndarray:
    """(N,) float64 distance to the closest solid hit (``inf`` for none), holes let through."""
    cs = _cutouts(bundle)
    if cs is None:
        hit = _embree(bundle).run(o, d, output=1)
        return np.where(np.asarray(hit["geomID"]) >= 0, np.asarray(hit["tfar"], dtype=np.float64), np.inf)
    from ..baking import alpha

    hit = alpha.intersect(cs, _embree(bundle), o, d, np.arange(o.shape[0], dtype=np.uint64), 0)
    return np.where(np.asarray(hit["primID"]) >= 0, np.asarray(hit["tfar"], dtype=np.float64), np.inf)


def sun_visibility(bundle, sun, *, samples: int = SUN_SAMPLES, seed: int = 0) -> np.ndarray:
    """Cosine-weighted visible fraction of the sun's disk at every row, ``(R,)`` float64
    (:func:`visibility_at` the rows' points and normals)."""
    return visibility_at(bundle, bundle.sample_positions, bundle.sample_normals, sun, samples=samples, seed=seed)


def visibility_at(bundle, points, normals, sun, *, samples: int = SUN_SAMPLES, seed: int = 0) -> np.ndarray:
    """Cosine-weighted visible fraction of the sun's disk at any surface points, ``(M,)`` float64.

    ``(1/K) sum_k V(s_k) max(0, n . s_k)`` over ``K = samples`` disk directions
    (:meth:`prtkit.envmap.Sun.disk_samples`) for ``points (M, 3)`` with unit ``normals (M, 3)``
    on the bundle's surface: 1 for an unoccluded surface facing the sun, the cosine of the sun's
    angle for a tilted one, 0 in full shadow or facing away.  A ray starts at
    ``p + eps n + eps max(0, n.s) s`` with ``eps = 1e-4 x`` the scene's diagonal (the bake's
    offset); any solid hit, front or back face, blocks it (a hole of a MASK / BLEND material lets
    the ray through, as in the bake: :mod:`prtkit.baking.alpha`).  A night sun (below the horizon) still casts
    rays: the caller decides that night has no direct light.  A bundle baked with ``shadows=False``
    casts no shadows: only the cosine is applied.
    """
    check_sun(sun)
    samples = check_samples(samples)
    S = np.asarray(sun.disk_samples(int(samples), seed=seed), dtype=np.float64)        # (K, 3)
    p = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    n = np.asarray(normals, dtype=np.float64).reshape(-1, 3)
    n = n / np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-30)
    cos = disk_cosines(n, S)                                                            # (M, K)
    lit = cos > 0
    # an unshadowed bake (shadows=False) says the scene casts no shadows: the sun's direct light
    # then has no occlusion either, as the rest of its lighting
    if not lit.any() or bundle.faces.shape[0] == 0 or bundle.meta.get("shadows") is False:
        return np.where(lit, cos, 0.0).mean(axis=1)
    occ, c, owner, _ = _trace_disk(bundle, p, n, S, cos)
    return _gather_visible(occ, c, owner, p.shape[0]) / S.shape[0]


def _trace_disk(bundle, p, n, S, cos):
    """Occlusion of every lit (point, disk sample) pair: ``(occ, cos, point, sample)`` per ray
    (``occ < 0``: unoccluded), point-major."""
    eps = ray_offset(bundle)
    count = int(np.count_nonzero(cos > 0))
    o = np.empty((count, 3), dtype=np.float32)
    d = np.empty((count, 3), dtype=np.float32)
    c = np.empty(count)
    owner = np.empty(count, dtype=np.int64)
    sample = np.empty(count, dtype=np.int64)
    _sun_rays(p, n, S, cos, eps, o, d, c, owner, sample)
    occ = _occluded(bundle, o, d) if count else np.zeros(0, np.int32)
    return occ, c, owner, sample


def ray_offset(bundle) -> float:
    """The shadow rays' origin offset ``eps``: :data:`OFFSET_SCALE` x the scene's bounding-box diagonal."""
    lo, hi = bundle.positions.min(axis=0).astype(np.float64), bundle.positions.max(axis=0).astype(np.float64)
    return OFFSET_SCALE * float(np.linalg.norm(hi - lo))


def casts_shadows(bundle) -> bool:
    """Whether the bundle's scene occludes the sun: it has triangles and was not baked ``shadows=False``."""
    return bool(bundle.faces.shape[0]) and bundle.meta.get("shadows") is not False


def rays_toward(bundle, points, normals, direction, cos, *, distance: bool = False, rows=None) -> np.ndarray:
    """One shadow ray per point toward the unit ``direction (3,)`` (e.g. the sun disk's centre),
    with the disk rays' origin rule ``p + eps n + eps cos s`` (``cos (M,)`` = n . direction > 0).

    Returns ``(M,)`` bool, True where the ray is blocked; with ``distance=True`` the float64 hit
    distance instead (``inf`` where unblocked).  ``points, normals (M, 3)`` float64, unit normals.
    ``rows``: only these points (indices into all three arrays), the result per row given."""
    p = np.ascontiguousarray(points, dtype=np.float64).reshape(-1, 3)
    n = np.ascontiguousarray(normals, dtype=np.float64).reshape(-1, 3)
    rows = np.arange(p.shape[0]) if rows is None else np.asarray(rows, dtype=np.int64)
    if rows.shape[0] == 0:
        return np.zeros(0) if distance else np.zeros(0, bool)
    s = np.asarray(direction, dtype=np.float64).reshape(3)
    o = np.empty((rows.shape[0], 3), np.float32)
    d = np.empty((rows.shape[0], 3), np.float32)
    _centre_rays(p, n, rows, s, np.ascontiguousarray(cos, dtype=np.float64), ray_offset(bundle), o, d)
    if not distance:
        return _occluded(bundle, o, d) >= 0
    return _closest(bundle, o, d)


def disk_ray_sums(bundle, points, normals, S, cos) -> np.ndarray:
    """``sum_k V(s_k) max(0, n . s_k)`` per point, ``(M,)`` float64 (:func:`visibility_at` before
    its division by K, the same rays and the same sums): ``S (K, 3)`` the disk samples, ``cos (M, K)``
    = ``normals @ S.T``, ``points, normals (M, 3)`` float64 with unit normals."""
    if not np.any(cos > 0):
        return np.zeros(cos.shape[0])
    occ, c, owner, _ = _trace_disk(bundle, points, normals, S, cos)
    return _gather_visible(occ, c, owner, cos.shape[0])


def disk_cosines(n, S, out=None) -> np.ndarray:
    """``n (M, 3) @ S (K, 3).T`` as ``(M, K)`` float64, each entry ``n_x s_x + n_y s_y + n_z s_z``
    in that order (no fused multiply-add): the cosines every sun estimator of this module uses, so
    the full and the adaptive estimators see the same bits.  ``out``: an ``(M, K)`` float64 buffer
    to write them into (a renderer keeps one per view)."""
    n = np.ascontiguousarray(n, dtype=np.float64)
    S = np.ascontiguousarray(S, dtype=np.float64)
    if out is None:
        out = np.empty((n.shape[0], S.shape[0]))
    _disk_cosines(n, S, out)
    return out


@njit(cache=True, nogil=True)
def _disk_cosines(n, S, out):  # pragma: no cover - compiled
    M, K = n.shape[0], S.shape[0]
    for i in range(M):
        for k in range(K):
            out[i, k] = n[i, 0] * S[k, 0] + n[i, 1] * S[k, 1] + n[i, 2] * S[k, 2]


@njit(cache=True, nogil=True)
def _centre_rays(p, n, rows, s, cos, eps, o, d):  # pragma: no cover - compiled
    """The rays of :func:`rays_toward` for points ``rows``: origin ``p + eps n + eps cos s`` and
    direction s, float32, written into ``o, d (len(rows), 3)``."""
    for j in range(rows.shape[0]):
        i = rows[j]
        for a in range(3):
            o[j, a] = p[i, a] + eps * n[i, a] + eps * cos[i] * s[a]
            d[j, a] = s[a]


@njit(cache=True)
def lit_sums(cos, rows):  # pragma: no cover - compiled
    """``sum_k max(0, cos[i, k])`` for each ``i`` in ``rows``, in sample order, ``(len(rows),)``: the
    sums :func:`disk_ray_sums` gives a point none of whose rays is blocked, bit for bit."""
    out = np.zeros(rows.shape[0])
    for j in range(rows.shape[0]):
        acc = 0.0
        for k in range(cos.shape[1]):
            if cos[rows[j], k] > 0.0:
                acc += cos[rows[j], k]
        out[j] = acc
    return out


def disk_visibility(bundle, points, normals, sun, *, samples: int = SUN_SAMPLES, seed: int = 0):
    """``(S (K, 3), cos (M, K), visible (M, K) bool)``: the disk samples, their cosines to each
    point's normal and whether each one reaches the sun (false facing away or occluded)."""
    check_sun(sun)
    samples = check_samples(samples)
    S = np.asarray(sun.disk_samples(int(samples), seed=seed), dtype=np.float64)
    p = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    n = np.asarray(normals, dtype=np.float64).reshape(-1, 3)
    n = n / np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-30)
    cos = disk_cosines(n, S)
    vis = cos > 0
    if vis.any() and bundle.faces.shape[0] and bundle.meta.get("shadows") is not False:
        occ, _, owner, sample = _trace_disk(bundle, p, n, S, cos)
        vis[owner, sample] = occ < 0
    return S, cos, vis


def sun_direct_irradiance(bundle, sun, *, samples: int = SUN_SAMPLES, seed: int = 0) -> np.ndarray:
    """The sun's direct irradiance on every row's surface, shadowed, ``(R, 3)`` float64 W m^-2
    (``E_sun x`` :func:`sun_visibility`); zero at night (sun at or below the horizon)."""
    check_sun(sun)
    E = np.asarray(sun.irradiance, dtype=np.float64).reshape(3)
    if getattr(sun, "is_night", False):
        return np.zeros((bundle.n_rows, 3))
    return sun_visibility(bundle, sun, samples=samples, seed=seed)[:, None] * E[None, :]


def bounce_irradiance(bundle, l: np.ndarray) -> np.ndarray:
    """``T_b . l = T . l - T_d . l`` per row and colour channel, before albedo, ``(R, 3)`` float64.

    ``l (n2, 3)``: a lighting vector in the bundle's basis.  0 for a bundle baked without bounces.
    BundleKindError when the bundle has bounces but no raw transfer to split (compressed without
    ``keep_raw``).
    """
    from ..storage import dot_channels

    if bundle.kind != "diffuse":
        raise BundleKindError("the sun's bounce light is formed for diffuse bundles; this bundle is glossy")
    if int(bundle.meta.get("bounces_run", bundle.meta.get("bounces", 0)) or 0) == 0:
        return np.zeros((bundle.n_rows, 3))
    a = bundle.arrays
    if ("transfer" not in a or "transfer_direct" not in a) and bundle.bounce_storage is not None:
        return bundle.bounce_storage.irradiance(l)          # the sun-split compression's bounce rows
    if "transfer" not in a or "transfer_direct" not in a:
        raise BundleKindError("the sun's bounce light needs the bundle's direct/bounce split (transfer and "
                              "transfer_direct): compress with sun_split=True (--sun-split) or keep_raw=True (--keep-raw)")
    total = bundle.raw_storage.irradiance(l)
    Td = a["transfer_direct"]
    out = np.empty((bundle.n_rows, 3))
    step = max(1, (32 << 20) // (8 * Td.shape[1] * Td.shape[2]))
    for s in range(0, bundle.n_rows, step):
        out[s:s + step] = dot_channels(Td[s:s + step].astype(np.float64), l)
    return total - out


@njit(cache=True)
def _sun_rays(p, n, S, cos, eps, o, d, c, owner, sample):  # pragma: no cover - compiled
    """Fill the rays of every lit (point, disk sample) pair, point-major: origin
    ``p + eps n + eps cos s`` and direction s (float32), its cosine and its point."""
    j = 0
    for i in range(p.shape[0]):
        for k in range(S.shape[0]):
            ck = cos[i, k]
            if ck > 0.0:
                for a in range(3):
                    o[j, a] = p[i, a] + eps * n[i, a] + eps * ck * S[k, a]
                    d[j, a] = S[k, a]
                c[j] = ck
                owner[j] = i
                sample[j] = k
                j += 1


@njit(cache=True)
def _gather_visible(occ, c, owner, m):  # pragma: no cover - compiled
    """Sum of the cosines of the unoccluded rays (``occ < 0``) per point, ``(m,)`` float64."""
    out = np.zeros(m)
    for j in range(occ.shape[0]):
        if occ[j] < 0:
            out[owner[j]] += c[j]
    return out


def sun_glossy_direct(bundle, sun, view_dirs, brdf, *, samples: int = SUN_SAMPLES, seed: int = 0) -> np.ndarray:
    """The sun's shadowed direct exit radiance toward ``view_dirs (R, 3)`` of a glossy bundle's
    rows, albedo included, ``(R, 3)`` float64; ``brdf`` a resolved :class:`prtkit.brdf.BRDF`
    (:func:`glossy_direct_at` the rows' points, normals and albedo)."""
    check_sun(sun)
    if getattr(sun, "is_night", False):
        return np.zeros((bundle.n_rows, 3))
    return glossy_direct_at(bundle, bundle.sample_positions, bundle.sample_normals, view_dirs, bundle.albedo,
                            sun, brdf, samples=samples, seed=seed)


def glossy_direct_at(bundle, points, normals, view_dirs, albedo, sun, brdf, *, samples: int = SUN_SAMPLES,
                     seed: int = 0) -> np.ndarray:
    """The sun's shadowed direct exit radiance at any surface points of ``bundle``, ``(M, 3)`` float64.

    ``points, normals, view_dirs (M, 3)`` (unit view directions, surface toward the viewer),
    ``albedo (M, 3)`` linear; ``brdf`` a resolved :class:`prtkit.brdf.BRDF`.  Shadow rays as
    :func:`disk_visibility`.  Per disk sample s_k (each carrying E/K of the irradiance, visible or not):

    * diffuse term (``brdf.diffuse``): ``albedo / pi * E max(0, n.s)``;
    * Phong: ``k_s E (e+1)/(2 pi) max(0, r.s)^e`` with r the mirror of v about n - the lobe of
      :mod:`prtkit.brdf.model`, which leaves the cosine out, so the disk's irradiance enters as is;
    * GGX: ``f_s(s, v) max(0, n.s) E`` with the Cook-Torrance GGX of :mod:`prtkit.brdf.model`.

    A night sun is not special-cased here (the callers give zero at night).
    """
    n = np.asarray(normals, dtype=np.float64).reshape(-1, 3)
    n = n / np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-30)
    M = n.shape[0]
    v = np.asarray(view_dirs, dtype=np.float64).reshape(M, 3)
    S, cos, vis = disk_visibility(bundle, points, n, sun, samples=samples, seed=seed)
    E = np.asarray(sun.irradiance, dtype=np.float64).reshape(1, 3) / S.shape[0]
    lit = np.where(vis, cos, 0.0)                                           # (M, K)
    out = np.zeros((M, 3))
    if brdf.diffuse:
        out += np.asarray(albedo, dtype=np.float64).reshape(M, 3) / np.pi * lit.sum(axis=1, keepdims=True) * E
    ks = np.broadcast_to(np.asarray(brdf.specular, dtype=np.float64), (3,))
    cos_o = np.einsum("rc,rc->r", n, v)
    if brdf.model == "phong":
        r = 2.0 * cos_o[:, None] * n - v
        lobe = (brdf.exponent + 1.0) / (2.0 * np.pi) * np.maximum(r @ S.T, 0.0) ** brdf.exponent
        out += ks[None, :] * np.where(vis, lobe, 0.0).sum(axis=1, keepdims=True) * E
    else:
        out += ggx_disk_specular(S, n, v, cos, vis, brdf.alpha, ks, E)
    return out


def ggx_disk_specular(S, n, v, cos, vis, a, f0, E) -> np.ndarray:
    """The GGX specular part of the sun's direct exit radiance at M points, ``(M, 3)`` float64.

    Summed over the K disk samples ``S (K, 3)``: ``f_s(s_k, v) cos_k V_k E / K`` with Cook-Torrance
    GGX (:mod:`prtkit.brdf.model`: D, height-correlated Smith G2, Schlick F).  ``n, v (M, 3)`` unit
    normals and views, ``cos (M, K)`` the samples' cosines, ``vis (M, K)`` bool visibility, ``a`` the
    GGX width (scalar or ``(M, 1)``), ``f0`` Schlick's F0 ((3,) or ``(M, 3)``), ``E (1, 3)`` the
    irradiance per sample (the sun's over K).  No specular where the view is below the surface.
    """
    from ..brdf.model import ggx_distribution, smith_g2

    f0 = np.asarray(f0, dtype=np.float64)
    cos_o = np.einsum("rc,rc->r", n, v)
    h = S[None, :, :] + v[:, None, :]
    h /= np.maximum(np.linalg.norm(h, axis=-1, keepdims=True), 1e-300)
    cos_h = np.einsum("rkc,rc->rk", h, n)
    v_h = np.einsum("rkc,rc->rk", h, v)
    up = vis & (cos_o[:, None] > 0)
    co = np.maximum(cos_o, 1e-12)[:, None]
    DG = ggx_distribution(cos_h, a) * smith_g2(np.maximum(cos, 1e-12), co, a) / (4.0 * co)     # f_s cos_i / F
    fres = (1.0 - v_h) ** 5
    out = np.zeros((n.shape[0], 3))
    for c in range(3):
        f0c = f0[..., c:c + 1] if f0.ndim == 2 else f0[c]
        out[:, c] = np.where(up, DG * (f0c + (1.0 - f0c) * fres), 0.0).sum(axis=1) * E[0, c]
    return out


def glossy_bounce_radiance(bundle, sun, view_dirs, **brdf) -> np.ndarray:
    """The sun's bounce light off a glossy bundle's rows toward ``view_dirs (R, 3)``, albedo and
    BRDF included, ``(R, 3)`` float64: the sun's SH projection through the bounce part
    ``M - M_direct`` of the transfer (:func:`prtkit.relight.glossy_exit_radiance`) - the raw
    matrices when the bundle keeps them, else the ``bounce_*`` rows of a sun-split compression
    (:mod:`prtkit.compression.bounce`, incident form, then the BRDF's response toward the views).
    Zero at night and for a bundle baked without bounces; BundleKindError when neither is there.
    ``**brdf``: the keyword BRDF parameters of :func:`~prtkit.relight.glossy_exit_radiance`.
    """
    from ..bundle import Bundle
    from .glossy import glossy_exit_radiance

    check_sun(sun)
    if getattr(sun, "is_night", False) or int(bundle.meta.get("bounces_run", bundle.meta.get("bounces", 0)) or 0) == 0:
        return np.zeros((bundle.n_rows, 3))
    a = bundle.arrays
    l_sun = bundle.lighting(sun.sh(bundle.order))
    keep = {k: v for k, v in a.items() if not k.startswith(("transfer", "cpca_", "exit_", "bounce_"))}
    if ("transfer" not in a or "transfer_direct" not in a) and bundle.bounce_storage is not None:
        # the sun-split compression's bounce rows (incident form, in the total's clusters) as the
        # clustered transfer of a bundle of their own: the glossy relight's CPCA route, BRDF,
        # per-row lobes and all, exactly as for the total
        meta = dict(bundle.meta, compression={"method": "cpca", "quantization": None, "glossy_form": "incident"})
        split = Bundle(meta, dict(keep, cpca_cluster=a["cpca_cluster"], cpca_weights=a["bounce_weights"],
                                  cpca_mean=a["bounce_mean"], cpca_basis=a["bounce_basis"]))
        return glossy_exit_radiance(split, l_sun, view_dirs, use_compressed=True, **brdf)
    if "transfer" not in a or "transfer_direct" not in a:
        raise BundleKindError("the sun's bounce light on a glossy bundle needs its raw transfer and transfer_direct: "
                              "relight the raw bundle, or compress with sun_split=True (--sun-split) or keep_raw=True")
    bounce = dict(a, transfer=(a["transfer"].astype(np.float64) - a["transfer_direct"]).astype(np.float32))
    meta = {k: v for k, v in bundle.meta.items() if k != "compression"}
    split = Bundle(meta, {k: v for k, v in bounce.items() if not k.startswith(("cpca_", "exit_", "bounce_"))})
    return glossy_exit_radiance(split, l_sun, view_dirs, use_compressed=False, **brdf)
