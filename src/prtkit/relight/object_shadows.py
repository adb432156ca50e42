"""Shadows of dynamic objects on the static scene: sphere occluders blocking the incident SH.

The static scene's transfer knows nothing of an object that moves through it.  Each dynamic
object is stood in for by a few **occluder spheres** (Ren et al. 2006, "Real-time soft shadows in
dynamic scenes using spherical harmonic exponentiation", section 4: a sphere set approximates the
moving geometry).  Seen from a receiver point p, a sphere of centre c and radius r blocks the cap
of directions within ``alpha = asin(r / |c - p|)`` of ``a = (c - p) / |c - p|``.  The light the
cap would have brought to a receiver of normal n is

    B = integral_cap L(p, w) max(0, n . w) dw                      (per colour channel)

with ``L(p, .)`` the incident radiance SH at p (the relit probes interpolated there, so the
light the sphere blocks is the scene's own light: sky where p sees sky, bounce where it sees a
wall).  The receiver keeps the fraction ``1 - B / E`` of its irradiance ``E`` (the same L
convolved with the clamped cosine), and the scene's own relit value (its bake, with its own
shadows and texture) is multiplied by that **shadow factor**.  The sphere is black: the light it
would reflect onto the receiver is left out.

**The cap integral** is a deterministic quadrature in the cap's own frame: Gauss-Legendre in
``t = cos theta`` on ``[cos alpha, 1]`` times uniform phi, weights summing to the cap's solid
angle ``2 pi (1 - cos alpha)``.  While the cap lies above the receiver's horizon the integrand is
a polynomial in w of degree at most m (L of order m, times the linear n . w): after the phi sum
(P azimuths are exact for trigonometric degree below P) it is a polynomial in t of degree <= m,
which T Gauss-Legendre nodes integrate exactly when 2T - 1 >= m.  Such caps take the fewest exact
nodes, :func:`exact_cap_nodes` (2 x 4 at order 3): float64 round-off.  A cap across the horizon,
where ``max(0, .)`` has a kink, takes :data:`CAP_NODES_T` x :data:`CAP_NODES_PHI` nodes and is
approximate (docs/objects.md gives the measured error).  For constant L above the horizon this is the sphere's form factor,
``B = pi L sin^2(alpha) cos(theta_a)``.

:func:`cap_blocked_irradiance` and :func:`shadow_factor` run this quadrature compiled
(:mod:`prtkit.relight.object_shadow_kernels`: one pass, parallel over receivers, each receiver
computed alone, so the bytes do not depend on the thread count); the vectorised numpy versions,
:func:`cap_blocked_irradiance_reference` and :func:`shadow_factor_reference`, are the tested
reference (equal to 1e-12 relative).  At order 3 a cap wholly above the horizon (the usual case:
a ball over a floor) is integrated in closed form instead of at its exact nodes, from the cap's
moments up to the third (``_cap_moments3`` in the kernels; the same value to round-off, tested
against the nodes), under half the work per receiver (measured).

**Several spheres** multiply their factors, ``prod_j (1 - B_j / E)``: exact when one sphere
dominates, too dark where two caps overlap (the overlap is blocked twice) and slightly too light
where they are disjoint (``+B_1 B_2 / E^2``); Ren et al.'s log-SH exponentiation is the exact
product of visibilities in SH, not done here.

**Range.**  Beyond :data:`NEAR_RADII` radii the cap is small (``alpha < 7.2`` degrees) and one node
at its axis does: ``B = Omega L(a) max(0, n . a)`` with ``Omega = 2 pi (1 - cos alpha)``, off by
``O(alpha^2)`` of B, itself below ``1/NEAR_RADII^2`` of E (so below 1e-4 of E; tested).  A sphere
farther than :data:`SKIP_RADII` radii blocks at most ``1 / SKIP_RADII^2`` (1e-4) of a receiver's
light and is skipped.  A receiver inside a sphere gets factor 0.
"""

from __future__ import annotations

import math

import numpy as np

from .. import sh
from . import object_shadow_kernels as _k
from ..errors import InputError

__all__ = ["CAP_NODES_T", "CAP_NODES_PHI", "NEAR_RADII", "SKIP_RADII", "exact_cap_nodes", "object_spheres",
           "cap_blocked_irradiance", "shadow_factor", "cap_blocked_irradiance_reference", "shadow_factor_reference"]

#: Gauss-Legendre nodes in cos(theta) over a cap across the horizon.
CAP_NODES_T = 4
#: Uniform azimuth nodes over a cap across the horizon.
CAP_NODES_PHI = 12
#: Receivers nearer than this many radii get the cap quadrature; farther ones one node (Range).
NEAR_RADII = 8.0
#: Spheres farther than this many radii from a receiver are skipped (they block < 1/SKIP_RADII^2).
SKIP_RADII = 100.0
#: Receivers per block of the cap quadrature (bounds the (block, nodes, m2) temporaries).
BLOCK = 1 << 13


def check_spheres(spheres) -> np.ndarray:
    """``(K, 4)`` float64 rows ``(x, y, z, radius)``, finite, radius > 0."""
    s = np.asarray(spheres, dtype=np.float64).reshape(-1, 4)
    if not np.all(np.isfinite(s)) or np.any(s[:, 3] <= 0):
        raise InputError("occluder spheres must be finite rows (x, y, z, radius) with radius > 0")
    return s


def object_spheres(positions, count: int = 1, iterations: int = 8) -> np.ndarray:
    """Occluder spheres standing in for a mesh: ``(count, 4)`` float64 ``(x, y, z, radius)``.

    The vertices ``positions (V, 3)`` are split into ``count`` groups by k-means (deterministic: the
    seeds are the quantiles of the projection on the principal axis, then ``iterations`` Lloyd
    steps).  Each sphere sits at its group's bounding-box centre with radius the mean distance of
    the group's vertices from it (a sphere mesh gives back its own sphere).  An approximation of
    the silhouette, not a bound: an elongated object needs more spheres.
    """
    p = np.asarray(positions, dtype=np.float64).reshape(-1, 3)
    count = int(count)
    if count < 1 or count > len(p):
        raise InputError(f"occluder sphere count must be in 1..{len(p)} (the vertices), got {count}")
    if count == 1:
        label = np.zeros(len(p), dtype=np.int64)
    else:
        x = p - p.mean(0)
        axis = np.linalg.svd(x, full_matrices=False)[2][0]
        proj = x @ axis
        centres = p[np.argsort(proj)[((np.arange(count) + 0.5) * len(p) / count).astype(np.int64)]]
        for _ in range(iterations):
            label = np.argmin(((p[:, None, :] - centres[None]) ** 2).sum(-1), axis=1)
            centres = np.stack([p[label == j].mean(0) if np.any(label == j) else centres[j] for j in range(count)])
        label = np.argmin(((p[:, None, :] - centres[None]) ** 2).sum(-1), axis=1)
    out = []
    for j in range(count):
        q = p[label == j]
        if len(q) == 0:
            continue
        c = 0.5 * (q.min(0) + q.max(0))
        out.append([*c, max(float(np.linalg.norm(q - c, axis=1).mean()), 1e-12)])
    return np.asarray(out, dtype=np.float64)


def exact_cap_nodes(order: int) -> tuple[int, int]:
    """The fewest ``(T, P)`` nodes exact for a cap above the horizon under lighting of ``order``
    m: the integrand has degree m in w, so P = m + 1 azimuths and T = ceil((m + 1) / 2)
    Gauss-Legendre nodes (exact to degree 2T - 1 >= m)."""
    return (order + 2) // 2, order + 1


def _cap_nodes(nt: int, nphi: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Unit-cap quadrature: ``x (T,)`` Gauss-Legendre nodes on [0, 1], their weights, ``phi (P,)``."""
    x, w = np.polynomial.legendre.leggauss(nt)
    phi = 2.0 * math.pi * (np.arange(nphi) + 0.5) / nphi
    return 0.5 * (x + 1.0), 0.5 * w, phi


def _frames(a: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Two unit vectors ``(N, 3)`` completing each unit axis ``a (N, 3)`` to an orthonormal frame."""
    helper = np.where(np.abs(a[:, 1:2]) < 0.9, np.array([[0.0, 1.0, 0.0]]), np.array([[1.0, 0.0, 0.0]]))
    u = np.cross(helper, a)
    u /= np.linalg.norm(u, axis=1, keepdims=True)
    return u, np.cross(a, u)


def _cap_integral(a, cos_alpha, n, coeffs, nodes) -> np.ndarray:
    """``integral_cap L(w) max(0, n . w) dw`` for caps of axis ``a (N, 3)`` and half-angle
    ``acos(cos_alpha) (N,)``: ``(N, 3)``; ``coeffs (N, m2, 3)`` the SH of L at each receiver;
    ``nodes = (T, P)``."""
    xt, wt, phi = _cap_nodes(*nodes)
    t = cos_alpha[:, None] + (1.0 - cos_alpha[:, None]) * xt[None]                  # (N, T)
    s = np.sqrt(np.maximum(1.0 - t * t, 0.0))
    u, v = _frames(a)
    ring = np.cos(phi)[None, :, None] * u[:, None] + np.sin(phi)[None, :, None] * v[:, None]   # (N, P, 3)
    w = t[:, :, None, None] * a[:, None, None] + s[:, :, None, None] * ring[:, None]          # (N, T, P, 3)
    w /= np.linalg.norm(w, axis=-1, keepdims=True)
    weight = ((1.0 - cos_alpha)[:, None] * wt[None])[:, :, None] * (2.0 * math.pi / nodes[1])   # (N, T, 1)
    cosine = np.maximum(np.einsum("ntpd,nd->ntp", w, n), 0.0) * weight                       # (N, T, P)
    N, Q = w.shape[0], w.shape[1] * w.shape[2]
    y = sh.basis(sh.order_of(coeffs.shape[1]), w.reshape(-1, 3)).reshape(N, Q, -1)
    # weighted basis per receiver first (N, m2), then its lighting: two small contractions
    return np.einsum("ni,nic->nc", np.einsum("nq,nqi->ni", cosine.reshape(N, Q), y), coeffs)


def cap_blocked_irradiance_reference(points, normals, coeffs, sphere) -> np.ndarray:
    """The irradiance one sphere takes from each receiver, ``(N, 3)`` float64 (module docstring):
    the numpy reference of :func:`cap_blocked_irradiance` (the same values to 1e-12, tested).

    Parameters
    ----------
    points, normals : (N, 3) float64
        Receiver positions (world units) and unit normals.
    coeffs : (N, m2, 3) float64
        Incident radiance SH at each receiver (prtkit convention), e.g. ``ProbeLighting.sample``.
    sphere : (4,) float64
        ``(x, y, z, radius)``.

    Returns
    -------
    (N, 3) float64
        ``B``, 0 where the sphere is beyond :data:`SKIP_RADII` radii or below the horizon; a
        receiver inside the sphere gets ``inf`` (fully blocked, factor 0).
    """
    p = np.asarray(points, dtype=np.float64)
    n = np.asarray(normals, dtype=np.float64)
    c = np.asarray(coeffs, dtype=np.float64)
    sphere = check_spheres(sphere)[0]
    d = sphere[:3] - p
    dist = np.linalg.norm(d, axis=1)
    r = sphere[3]
    out = np.zeros((len(p), 3))
    inside = dist <= r
    out[inside] = np.inf
    sin_a = np.where(inside, 1.0, r / np.maximum(dist, 1e-300))
    a = d / np.maximum(dist, 1e-300)[:, None]
    # some of the cap above the horizon: n . a > -sin(alpha)
    seen = ~inside & (np.einsum("nd,nd->n", n, a) > -sin_a)
    near = seen & (dist < NEAR_RADII * r)
    above = np.einsum("nd,nd->n", n, a) >= sin_a            # the whole cap above the horizon
    exact = exact_cap_nodes(sh.order_of(c.shape[1]))
    for todo, nodes in ((np.flatnonzero(near & above), exact),
                        (np.flatnonzero(near & ~above), (CAP_NODES_T, CAP_NODES_PHI))):
        for s in range(0, len(todo), BLOCK):
            k = todo[s:s + BLOCK]
            cos_a = np.sqrt(np.maximum(1.0 - sin_a[k] ** 2, 0.0))
            out[k] = _cap_integral(a[k], cos_a, n[k], c[k], nodes)
    far = np.flatnonzero(seen & (dist >= NEAR_RADII * r) & (dist < SKIP_RADII * r))
    if far.size:
        # one node at the axis; 1 - cos(alpha) = sin^2 / (1 + cos) keeps small caps accurate
        s2 = sin_a[far] ** 2
        omega = 2.0 * math.pi * s2 / (1.0 + np.sqrt(1.0 - s2))
        La = np.einsum("ni,nic->nc", sh.basis(sh.order_of(c.shape[1]), a[far]), c[far])
        out[far] = (omega * np.maximum(np.einsum("nd,nd->n", n[far], a[far]), 0.0))[:, None] * La
    return out


def shadow_factor_reference(points, normals, coeffs, spheres) -> np.ndarray:
    """The numpy reference of :func:`shadow_factor` (the same values to 1e-12, tested)."""
    c = np.asarray(coeffs, dtype=np.float64)
    n = np.asarray(normals, dtype=np.float64)
    if c.ndim != 3 or c.shape[2] != 3 or c.shape[0] != len(n):
        raise InputError(f"coeffs must be (N, m2, 3) for {len(n)} receivers, got shape {c.shape}")
    order = sh.order_of(c.shape[1])
    ec = sh.convolve(c, sh.clamped_cosine_zh(order), axis=1)
    E = np.einsum("ni,nic->nc", sh.basis(order, n), ec)
    f = np.ones((len(n), 3))
    lit = E > 0
    for sphere in check_spheres(spheres):
        B = cap_blocked_irradiance_reference(points, n, c, sphere)
        f *= np.where(lit, np.clip(1.0 - np.divide(B, E, out=np.zeros_like(B), where=lit), 0.0, 1.0), 1.0)
    return f


def _kernel_inputs(points, normals, coeffs):
    """Checked contiguous float64 ``points, normals (N, 3)``, ``coeffs (N, m2, 3)`` and the
    tables of the compiled kernels (:mod:`prtkit.relight.object_shadow_kernels`)."""
    c = np.ascontiguousarray(coeffs, dtype=np.float64)
    n = np.ascontiguousarray(normals, dtype=np.float64)
    p = np.ascontiguousarray(points, dtype=np.float64)
    if c.ndim != 3 or c.shape[2] != 3 or c.shape[0] != len(n) or n.shape != (len(n), 3) or p.shape != n.shape:
        raise InputError(f"coeffs must be (N, m2, 3) for N = {len(n)} receivers with (N, 3) points and normals, "
                         f"got shapes {c.shape}, {p.shape}, {n.shape}")
    order = sh.order_of(c.shape[1])
    nodes = []
    for nt, nphi in (exact_cap_nodes(order), (CAP_NODES_T, CAP_NODES_PHI)):
        xt, wt, phi = _cap_nodes(nt, nphi)
        nodes += [xt, wt, np.cos(phi), np.sin(phi)]
    return p, n, c, order, tuple(nodes), tuple(np.ascontiguousarray(a, np.float64) for a in sh.recurrence_tables(order))


def cap_blocked_irradiance(points, normals, coeffs, sphere) -> np.ndarray:
    """The irradiance one sphere takes from each receiver, ``(N, 3)`` float64 (module docstring),
    compiled: parallel over receivers, each computed alone (the same bytes on any thread count).

    Parameters
    ----------
    points, normals : (N, 3) float64
        Receiver positions (world units) and unit normals.
    coeffs : (N, m2, 3) float64
        Incident radiance SH at each receiver (prtkit convention), e.g. ``ProbeLighting.sample``.
    sphere : (4,) float64
        ``(x, y, z, radius)``.

    Returns
    -------
    (N, 3) float64
        ``B``, 0 where the sphere is beyond :data:`SKIP_RADII` radii or below the horizon; a
        receiver inside the sphere gets ``inf`` (fully blocked, factor 0).  Equal to
        :func:`cap_blocked_irradiance_reference` to 1e-12 (tested).
    """
    p, n, c, order, nodes, tables = _kernel_inputs(points, normals, coeffs)
    out = np.empty((len(p), 3))
    _k.blocked_kernel(p, n, c, check_spheres(sphere)[0], order, NEAR_RADII, SKIP_RADII, nodes, tables, out)
    return out


def shadow_factor(points, normals, coeffs, spheres) -> np.ndarray:
    """Fraction of its irradiance each receiver keeps under the spheres, ``(N, 3)`` float64 in
    [0, 1]: ``prod_j (1 - B_j / E)`` (module docstring), 1 where ``E <= 0``.

    ``points, normals (N, 3)``, ``coeffs (N, m2, 3)`` as in :func:`cap_blocked_irradiance`;
    ``spheres (K, 4)`` rows ``(x, y, z, radius)``.  One compiled pass, parallel over receivers,
    each computed alone; equal to :func:`shadow_factor_reference` to 1e-12 (tested).
    """
    p, n, c, order, nodes, tables = _kernel_inputs(points, normals, coeffs)
    spheres = check_spheres(spheres)
    factors = sh.convolve(np.ones(order * order), sh.clamped_cosine_zh(order), axis=0)
    out = np.empty((len(p), 3))
    _k.factor_kernel(p, n, c, spheres, factors, order, NEAR_RADII, SKIP_RADII, nodes, tables, out)
    return out
