"""Relighting transfer probes: incident radiance at probes, interpolated in space, as irradiance.

A probe bundle (:func:`prtkit.baking.probes.bake_probes`, docs/probes.md) holds per probe p a
transfer ``M_p (C, m2, n2)`` from the lighting ``l (n2, 3)`` (order n, the bundle's basis) to the
SH of the incident radiance at p (order m = ``meta["probes"]["order_out"]``), prtkit convention::

    L_p[:, c] = M_p[c] @ l[:, c]        (M_p[0] for every channel when C = 1)

The bundle's rows may be raw or clustered (``prtkit.compress``: CPCA, PCA or VQ, a row being the
probe's whole matrix); :func:`incident_radiance` is the float64 reference of both, and
:class:`prtkit.relight.probe_relighter.ProbeRelighter` (``Relighter(bundle)``) the per-frame engine.

:class:`ProbeLighting` interpolates these on the bundle's grid for any point (a dynamic object's
centre, a particle) and turns them into irradiance with the clamped cosine (Funk-Hecke), so a
diffuse receiver of albedo a at that point has exit radiance ``a E / pi``.

**Interpolation.**  A point's grid coordinates ``g = (x - lo) / spacing`` are clamped to the
lattice (points outside take the border's values); the cell's 8 corners get the trilinear
weights, invalid corners (``probe_valid = 0``) get 0 and the rest are renormalised to sum 1.  This
is exact at valid probes (weight 1 on the probe) and continuous across cell faces (both cells give
a face point the weights of the face's own 4 corners).  Where all corners with a non-zero weight
are invalid (for instance exactly at an invalid probe), the point takes the nearest valid probe's
value (Euclidean distance on the lattice, lowest row on a tie).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

from ..bundle.layouts import ProbeGrid
from ..errors import BundleKindError, InputError
from ..sh import basis, clamped_cosine_zh, convolve

__all__ = ["incident_radiance", "ProbeLighting"]

#: Probes per float64 block when applying the transfer (bounds the temporary).
BLOCK_ROWS = 1 << 14


def _check_probe_bundle(bundle):
    if getattr(bundle, "kind", None) != "probe":
        raise BundleKindError(f"incident radiance needs a probe bundle (prtkit.baking.probes.bake_probes); this one is "
                              f"{getattr(bundle, 'kind', type(bundle).__name__)}")
    return bundle


def incident_radiance(bundle, light, *, use_compressed: bool | None = None) -> np.ndarray:
    """SH of the incident radiance at every probe, ``(P, m2, 3)`` float64.

    Parameters
    ----------
    bundle : Bundle
        A probe bundle (kind ``"probe"``), raw or clustered (:func:`prtkit.compress`).
    light : (n2, 3) array or a lighting object with ``.coeffs``
        Distant lighting in the bundle's basis (SH order n, prtkit convention, linear radiance),
        validated by :meth:`prtkit.Bundle.lighting`.
    use_compressed : bool, optional
        Default: the clustered rows when the bundle is compressed, else the raw ones.

    Returns
    -------
    (P, m2, 3) float64
        ``L_p[:, c] = M_p[c] @ l[:, c]``: radiance coefficients (same unit as ``light``); constant
        radiance L under open sky gives ``L sqrt(4 pi)`` in coefficient 0.  Clustered rows give
        ``mean_k M + sum_j w_pj basis_kj M`` applied to l, in float64 (the reference of
        :class:`prtkit.relight.probe_relighter.ProbeRelighter`'s compiled frame).
    """
    _check_probe_bundle(bundle)
    l = bundle.lighting(light)
    st = bundle.route(use_compressed)
    P, C, m2 = bundle.n_rows, bundle.channels, int(bundle.meta["probes"]["order_out"]) ** 2
    ch = np.minimum(np.arange(3), C - 1)
    if st.clustered:
        a = bundle.arrays
        K, J = a["cpca_mean"].shape[0], a["cpca_weights"].shape[1]
        D = a["cpca_mean"].shape[1]
        G = np.concatenate([a["cpca_mean"][:, None], a["cpca_basis"].reshape(K, J, D)], axis=1)
        G = G.reshape(K, J + 1, C, m2, -1)[:, :, ch].astype(np.float64)
        table = np.einsum("kjcin,nc->kjic", G, l)                                     # (K, J+1, m2, 3)
        k = a["cpca_cluster"].astype(np.int64)
        w = np.concatenate([np.ones((P, 1)), a["cpca_weights"].astype(np.float64)], axis=1)
        out = np.empty((P, m2, 3))
        for s in range(0, P, BLOCK_ROWS):
            out[s:s + BLOCK_ROWS] = np.einsum("pj,pjic->pic", w[s:s + BLOCK_ROWS], table[k[s:s + BLOCK_ROWS]])
        return out
    T = bundle.transfer
    out = np.empty((P, m2, 3))
    for s in range(0, P, BLOCK_ROWS):
        out[s:s + BLOCK_ROWS] = np.einsum("pcij,jc->pic", T[s:s + BLOCK_ROWS][:, ch].astype(np.float64), l)
    return out


#: Chebyshev visibility (docs/probes.md "Visibility"): the variance floor, relative to the squared
#: mean depth, and the smallest weight an occluded probe keeps (so a point whose corners are all
#: occluded still takes their renormalised mean instead of none).
VARIANCE_FLOOR = 1e-4
VISIBILITY_FLOOR = 1e-6


@njit(cache=True, nogil=True, boundscheck=False)
def _visibility(px, py, pz, depth, r, res):
    """Chebyshev weight of probe r for a point at offset (px, py, pz) from it (DDGI-style)."""
    d = math.sqrt(px * px + py * py + pz * pz)
    if d <= 0.0:
        return 1.0
    l1 = abs(px) + abs(py) + abs(pz)
    nx, ny, nz = px / l1, py / l1, pz / l1
    if ny >= 0.0:
        u, v = nx, nz
    else:
        u = (1.0 - abs(nz)) * (1.0 if nx >= 0.0 else -1.0)
        v = (1.0 - abs(nx)) * (1.0 if nz >= 0.0 else -1.0)
    iu = min(max(int(math.floor((u + 1.0) * 0.5 * res)), 0), res - 1)
    iv = min(max(int(math.floor((v + 1.0) * 0.5 * res)), 0), res - 1)
    mu, mu2 = depth[r, iu * res + iv, 0], depth[r, iu * res + iv, 1]
    if d <= mu:
        return 1.0
    var = max(mu2 - mu * mu, VARIANCE_FLOOR * mu * mu)
    cheb = var / (var + (d - mu) * (d - mu))
    return max(cheb * cheb * cheb, VISIBILITY_FLOOR)


#: Points per block of the compiled sampler: each block is one task of the parallel loop and owns
#: its scratch arrays (every point is computed alone, so the result does not depend on threads).
SAMPLE_BLOCK = 2048


@njit(cache=True, nogil=True, boundscheck=False, fastmath={"contract"}, parallel=True)
def _trilinear(x, lo, sp, n, valid, coeffs, pos, depth, res, start, cand, cpts, out):
    """Trilinear sampling over valid probes (the module docstring's rule), compiled.

    x (N, 3) float64 points; lo (3,), sp (3,) float64 the lattice's first point and spacing (0 on
    an axis of one probe); n (3,) int64 its shape; valid (P,) uint8; coeffs (P, E) float64 the
    probes' values; pos (P, 3) float64 where the probes are and depth (P, res^2, 2) float64 their
    depth moments, used when res > 0 (each corner's weight times its Chebyshev visibility of the
    point); start, cand, cpts the cells' nearest-probe candidates (:func:`_lost_candidates`).  Writes
    out (N, E) float64 = sum_k (w_k / sum_k w_k) coeffs[r_k] over the valid corners, or where every
    corner with a weight is invalid the nearest valid probe's row (:func:`_nearest_valid_row`'s,
    found by :func:`_nearest_candidate`).  Blocks of :data:`SAMPLE_BLOCK` points run in parallel; each
    point's arithmetic is the same on any thread.
    """
    N = x.shape[0]
    for b in prange((N + SAMPLE_BLOCK - 1) // SAMPLE_BLOCK):
        _trilinear_block(x, lo, sp, n, valid, coeffs, pos, depth, res, start, cand, cpts, out,
                         b * SAMPLE_BLOCK, min(N, (b + 1) * SAMPLE_BLOCK))


@njit(cache=True, nogil=True, boundscheck=False, fastmath={"contract"}, inline="always")
def _cell(x, p, lo, sp, n, i0, t):
    """Point p's lattice cell ``i0 (3,)`` int64 (its lowest corner, clamped to the grid) and its
    fractional position ``t (3,)`` in it (0 on an axis of one probe)."""
    for a in range(3):
        g = (x[p, a] - lo[a]) / sp[a] if sp[a] > 0 else 0.0
        g = min(max(g, 0.0), n[a] - 1.0)
        i = min(np.int64(np.floor(g)), max(n[a] - 2, 0))
        i0[a] = i
        t[a] = g - i


@njit(cache=True, nogil=True, boundscheck=False, fastmath={"contract"}, inline="always")
def _corner_weights(x, p, lo, sp, n, valid, pos, depth, res, i0, t, rows, w):
    """The 8 corner probes of point p: fills ``rows (8,)`` int64 and ``w (8,)`` float64 (0 for an
    invalid probe; times the Chebyshev visibility when res > 0), ``i0 (3,)``, ``t (3,)`` scratch.
    Returns the sum of the weights (<= 0: every corner with a weight is invalid)."""
    _cell(x, p, lo, sp, n, i0, t)
    W = 0.0
    for k in range(8):
        c0, c1, c2 = (k >> 2) & 1, (k >> 1) & 1, k & 1
        r = ((min(i0[0] + c0, n[0] - 1) * n[1] + min(i0[1] + c1, n[1] - 1)) * n[2]
             + min(i0[2] + c2, n[2] - 1))
        wk = (t[0] if c0 else 1.0 - t[0]) * (t[1] if c1 else 1.0 - t[1]) * (t[2] if c2 else 1.0 - t[2])
        if res > 0 and wk != 0.0 and valid[r]:
            wk *= _visibility(x[p, 0] - pos[r, 0], x[p, 1] - pos[r, 1], x[p, 2] - pos[r, 2], depth, r, res)
        rows[k] = r
        w[k] = wk if valid[r] else 0.0
        W += w[k]
    return W


@njit(cache=True, nogil=True, boundscheck=False, fastmath={"contract"}, inline="always")
def _plain_corner_weights(x, p, lo, sp, n, valid, i0, t, rows, w):
    """:func:`_corner_weights` without visibility (res = 0), in fewer operations and the same
    bytes: the corners' rows are the cell's base row plus fixed strides (0 on an axis of one
    probe, where ``min(i + 1, n - 1) = i``), each weight the same product ``(w_x w_y) w_z`` of
    the per-axis factors, and no visibility branch in the corner loop."""
    _cell(x, p, lo, sp, n, i0, t)
    s0 = n[1] * n[2] if n[0] > 1 else 0
    s1 = n[2] if n[1] > 1 else 0
    s2 = 1 if n[2] > 1 else 0
    base = (i0[0] * n[1] + i0[1]) * n[2] + i0[2]
    W = 0.0
    for k in range(8):
        c0, c1, c2 = (k >> 2) & 1, (k >> 1) & 1, k & 1
        r = base + c0 * s0 + c1 * s1 + c2 * s2
        wk = (t[0] if c0 else 1.0 - t[0]) * (t[1] if c1 else 1.0 - t[1]) * (t[2] if c2 else 1.0 - t[2])
        rows[k] = r
        w[k] = wk if valid[r] else 0.0
        W += w[k]
    return W


@njit(cache=True, nogil=True, boundscheck=False, fastmath=False)
def _nearest_valid_row(g, lo, sp, n, valid):
    """Row of the valid lattice probe nearest the grid coordinates ``g (3,)`` (clamped to the
    lattice), by Euclidean distance in world units, lowest row on a tie: the module docstring's
    fallback, compiled (:meth:`ProbeLighting._nearest_valid` is its reference).

    The search visits growing shells of lattice cubes around g's cell and stops once the nearest
    valid probe found is closer than any lattice point outside the cube can be (the gap to the
    cube's faces, in world units), so it reads only the probes near the point.  No fastmath, set
    explicitly (a numba callee without its own setting inherits its caller's, here the sampler's
    fused multiply-adds, which would round the distances otherwise, depending on which caller
    compiled it first): the world positions ``lo + g * spacing`` and ``lo + i * spacing`` and the
    squared distances are rounded as numpy and the k-d tree round them, so both pick the same probe.
    """
    q = np.empty(3)
    c = np.empty(3, np.int64)
    for a in range(3):
        q[a] = lo[a] + g[a] * sp[a]
        c[a] = min(np.int64(math.floor(g[a])), n[a] - 1)
    best, best_row = np.inf, np.int64(-1)
    blo = np.empty(3, np.int64)
    bhi = np.empty(3, np.int64)
    plo = np.empty(3, np.int64)
    phi = np.empty(3, np.int64)
    r = 0
    while True:
        for a in range(3):                 # the cube of radius r around the cell, and the previous one
            blo[a], bhi[a] = max(c[a] - r, 0), min(c[a] + 1 + r, n[a] - 1)
            plo[a], phi[a] = max(c[a] - r + 1, 0), min(c[a] + r, n[a] - 1)
        for i in range(blo[0], bhi[0] + 1):
            for j in range(blo[1], bhi[1] + 1):
                inner = r > 0 and plo[0] <= i <= phi[0] and plo[1] <= j <= phi[1]
                k = blo[2]
                while k <= bhi[2]:
                    if inner and k == plo[2]:
                        k = phi[2] + 1     # that segment was visited with the previous cube
                        continue
                    row = (i * n[1] + j) * n[2] + k
                    if valid[row]:
                        d0 = q[0] - (lo[0] + i * sp[0])
                        d1 = q[1] - (lo[1] + j * sp[1])
                        d2 = q[2] - (lo[2] + k * sp[2])
                        d = d0 * d0 + d1 * d1 + d2 * d2
                        if d < best or (d == best and row < best_row):
                            best, best_row = d, row
                    k += 1
        # any lattice point outside the cube is at least this far (world units)
        gap = np.inf
        for a in range(3):
            if blo[a] > 0:
                gap = min(gap, (g[a] - (blo[a] - 1)) * sp[a])
            if bhi[a] < n[a] - 1:
                gap = min(gap, ((bhi[a] + 1) - g[a]) * sp[a])
        if gap == np.inf or (best_row >= 0 and best < gap * gap * (1.0 - 1e-9)):
            return best_row
        r += 1


#: Relative slack of the candidate bound of :func:`_lost_candidates` (and, times 1e-6 and the
#: lattice's squared extent, its absolute slack): far above the rounding of the squared distances (~1e-16 relative),
#: so rounding can never leave the nearest probe (or a tied one) out of a cell's list.
CANDIDATE_SLACK = 1e-6


@njit(cache=True, nogil=True, boundscheck=False, fastmath=False, parallel=True)
def _lost_candidates(lo, sp, n, valid):
    """For every lattice cell where a point can be lost (a corner is invalid), the valid probes
    that can be nearest to some point of the cell: ``(start (C+1,) int64, rows (M,) int64,
    pts (M, 3) float64)``, cell c's probes (ascending rows, and their lattice positions
    ``lo + i * spacing``) being ``start[c]:start[c+1]``, C the number of cells (an axis of one probe
    counts one cell).

    For the cell's box B (world units) let ``U = min_v max_{q in B} |q - v|^2`` over the valid
    probes v.  The nearest valid probe v* of any q in B has ``|q - v*|^2 <= U``, so its distance to
    the box is within U: the list holds every valid v whose squared box distance is <= U (plus
    :data:`CANDIDATE_SLACK`), ties included.  Scanning it with the search's own rounding
    (:func:`_nearest_candidate`) gives exactly :func:`_nearest_valid_row`'s row while reading a few
    dozen probes instead of growing shells through an invalid region.  The bound U starts from the
    valid probe nearest the cell's centre (:func:`_nearest_valid_row`), and only the lattice cube
    it allows is scanned.  No fastmath: the positions ``pts`` must be rounded as the search rounds
    them.  Built once per probe validity, in parallel over the cells (each cell alone: the same
    lists on any thread count).
    """
    m0, m1, m2 = max(n[0] - 1, 1), max(n[1] - 1, 1), max(n[2] - 1, 1)
    C = m0 * m1 * m2
    ext = 0.0
    for a in range(3):
        ext += (abs(lo[a]) + abs(lo[a] + (n[a] - 1) * sp[a])) ** 2
    count = np.zeros(C + 1, np.int64)
    bound = np.full(C, -1.0)
    cube = np.zeros((C, 6), np.int64)
    for c in prange(C):                    # pass 1: each lost-capable cell's bound and list length
        ci = np.empty(3, np.int64)
        ci[0], ci[1], ci[2] = c // (m1 * m2), (c // m2) % m1, c % m2
        lost = False
        for k in range(8):
            r = ((min(ci[0] + ((k >> 2) & 1), n[0] - 1) * n[1] + min(ci[1] + ((k >> 1) & 1), n[1] - 1)) * n[2]
                 + min(ci[2] + (k & 1), n[2] - 1))
            lost = lost or valid[r] == 0
        if not lost:
            continue
        b0, b1, g = np.empty(3), np.empty(3), np.empty(3)
        for a in range(3):
            b0[a], b1[a] = lo[a] + ci[a] * sp[a], lo[a] + min(ci[a] + 1, n[a] - 1) * sp[a]
            g[a] = ci[a] + (0.5 if n[a] > 1 else 0.0)
        # a first bound from the valid probe nearest the cell's centre, then only the lattice
        # cube that bound allows (the minimiser of U and every candidate lie in it)
        r0 = _nearest_valid_row(g, lo, sp, n, valid)
        U = 0.0
        ci[0], ci[1], ci[2] = r0 // (n[1] * n[2]), (r0 // n[2]) % n[1], r0 % n[2]     # now r0's indices
        for a in range(3):
            e = max(abs(lo[a] + ci[a] * sp[a] - b0[a]), abs(lo[a] + ci[a] * sp[a] - b1[a]))
            U += e * e
        R = math.sqrt(U * (1.0 + CANDIDATE_SLACK) + CANDIDATE_SLACK * 1e-6 * ext)
        for a in range(3):
            if sp[a] > 0:
                cube[c, 2 * a] = max(np.int64(math.floor((b0[a] - R - lo[a]) / sp[a])) - 1, 0)
                cube[c, 2 * a + 1] = min(np.int64(math.ceil((b1[a] + R - lo[a]) / sp[a])) + 1, n[a] - 1)
        for i in range(cube[c, 0], cube[c, 1] + 1):
            for j in range(cube[c, 2], cube[c, 3] + 1):
                for k in range(cube[c, 4], cube[c, 5] + 1):
                    if valid[(i * n[1] + j) * n[2] + k]:
                        ex = max(abs(lo[0] + i * sp[0] - b0[0]), abs(lo[0] + i * sp[0] - b1[0]))
                        ey = max(abs(lo[1] + j * sp[1] - b0[1]), abs(lo[1] + j * sp[1] - b1[1]))
                        ez = max(abs(lo[2] + k * sp[2] - b0[2]), abs(lo[2] + k * sp[2] - b1[2]))
                        U = min(U, ex * ex + ey * ey + ez * ez)
        B = U * (1.0 + CANDIDATE_SLACK) + CANDIDATE_SLACK * 1e-6 * ext
        bound[c] = B
        cnt = 0
        for i in range(cube[c, 0], cube[c, 1] + 1):
            for j in range(cube[c, 2], cube[c, 3] + 1):
                for k in range(cube[c, 4], cube[c, 5] + 1):
                    if valid[(i * n[1] + j) * n[2] + k]:
                        ex = max(b0[0] - (lo[0] + i * sp[0]), (lo[0] + i * sp[0]) - b1[0], 0.0)
                        ey = max(b0[1] - (lo[1] + j * sp[1]), (lo[1] + j * sp[1]) - b1[1], 0.0)
                        ez = max(b0[2] - (lo[2] + k * sp[2]), (lo[2] + k * sp[2]) - b1[2], 0.0)
                        cnt += ex * ex + ey * ey + ez * ez <= B
        count[c + 1] = cnt
    for c in range(C):
        count[c + 1] += count[c]
    rows = np.empty(count[C], np.int64)
    pts = np.empty((count[C], 3))
    for c in prange(C):                    # pass 2: the lists, in ascending rows
        if bound[c] < 0.0:
            continue
        ci = np.empty(3, np.int64)
        ci[0], ci[1], ci[2] = c // (m1 * m2), (c // m2) % m1, c % m2
        b0, b1 = np.empty(3), np.empty(3)
        for a in range(3):
            b0[a], b1[a] = lo[a] + ci[a] * sp[a], lo[a] + min(ci[a] + 1, n[a] - 1) * sp[a]
        o = count[c]
        for i in range(cube[c, 0], cube[c, 1] + 1):
            for j in range(cube[c, 2], cube[c, 3] + 1):
                for k in range(cube[c, 4], cube[c, 5] + 1):
                    if valid[(i * n[1] + j) * n[2] + k]:
                        px, py, pz = lo[0] + i * sp[0], lo[1] + j * sp[1], lo[2] + k * sp[2]
                        ex = max(b0[0] - px, px - b1[0], 0.0)
                        ey = max(b0[1] - py, py - b1[1], 0.0)
                        ez = max(b0[2] - pz, pz - b1[2], 0.0)
                        if ex * ex + ey * ey + ez * ez <= bound[c]:
                            rows[o] = (i * n[1] + j) * n[2] + k
                            pts[o, 0], pts[o, 1], pts[o, 2] = px, py, pz
                            o += 1
    return count, rows, pts


@njit(cache=True, nogil=True, boundscheck=False, fastmath=False)
def _nearest_candidate(lo, sp, n, valid, i0, t, start, cand, cpts):
    """The row :func:`_nearest_valid_row` gives a lost point of cell ``i0`` at clamped grid
    coordinates ``i0 + t``, from the cell's candidates (:func:`_lost_candidates`: rows ``cand``,
    lattice positions ``cpts``).  No fastmath (set explicitly, see :func:`_nearest_valid_row`): the
    world position, the differences and the squared distances are rounded as there (the positions
    ``lo + i * spacing`` are the same products), and the candidates come in ascending rows, so a
    strict ``<`` keeps the lowest row on a tie."""
    c = (i0[0] * max(n[1] - 1, 1) + i0[1]) * max(n[2] - 1, 1) + i0[2]
    q0 = lo[0] + (i0[0] + t[0]) * sp[0]
    q1 = lo[1] + (i0[1] + t[1]) * sp[1]
    q2 = lo[2] + (i0[2] + t[2]) * sp[2]
    best, best_row = np.inf, np.int64(-1)
    for s in range(start[c], start[c + 1]):
        d0 = q0 - cpts[s, 0]
        d1 = q1 - cpts[s, 1]
        d2 = q2 - cpts[s, 2]
        d = d0 * d0 + d1 * d1 + d2 * d2
        if d < best:
            best, best_row = d, cand[s]
    if best_row < 0:                       # not a lost-capable cell (cannot happen: a lost point's
        g = np.empty(3)                    # heaviest corner is invalid); the search, to be safe
        for a in range(3):
            g[a] = i0[a] + t[a]
        best_row = _nearest_valid_row(g, lo, sp, n, valid)
    return best_row


@njit(cache=True, nogil=True, boundscheck=False, fastmath={"contract"})
def _trilinear_block(x, lo, sp, n, valid, coeffs, pos, depth, res, start, cand, cpts, out, p0, p1):
    """:func:`_trilinear` for the points ``p0:p1``."""
    E = coeffs.shape[1]
    i0 = np.empty(3, np.int64)
    t = np.empty(3)
    rows = np.empty(8, np.int64)
    w = np.empty(8)
    for p in range(p0, p1):
        if res > 0:
            W = _corner_weights(x, p, lo, sp, n, valid, pos, depth, res, i0, t, rows, w)
        else:
            W = _plain_corner_weights(x, p, lo, sp, n, valid, i0, t, rows, w)
        if W <= 0.0:                       # every corner with a weight is invalid: the nearest valid probe
            r = _nearest_candidate(lo, sp, n, valid, i0, t, start, cand, cpts)
            for e in range(E):
                out[p, e] = coeffs[r, e]
            continue
        # The 8 normalised weights (normalised first: one valid corner gives exactly its value) in
        # registers, then each value's chain 0 + c_0 v_0 + ... + c_7 v_7 (fused), one pass over the
        # row with the 8 corner rows read side by side (vectorises over the values).  A corner of
        # weight 0 reads a weighted corner's row instead (finite values): c v = +-0 then, and adding
        # it leaves the sum's bytes unchanged (the sum starts at +0 and never becomes -0), so this is
        # the same bytes as skipping it, without a branch per corner.
        rz = rows[0]
        for k in range(8):
            if w[k] != 0.0:
                rz = rows[k]
        c0, c1, c2, c3 = w[0] / W, w[1] / W, w[2] / W, w[3] / W
        c4, c5, c6, c7 = w[4] / W, w[5] / W, w[6] / W, w[7] / W
        r0 = rows[0] if w[0] != 0.0 else rz
        r1 = rows[1] if w[1] != 0.0 else rz
        r2 = rows[2] if w[2] != 0.0 else rz
        r3 = rows[3] if w[3] != 0.0 else rz
        r4 = rows[4] if w[4] != 0.0 else rz
        r5 = rows[5] if w[5] != 0.0 else rz
        r6 = rows[6] if w[6] != 0.0 else rz
        r7 = rows[7] if w[7] != 0.0 else rz
        for e in range(E):
            s = 0.0
            s += c0 * coeffs[r0, e]
            s += c1 * coeffs[r1, e]
            s += c2 * coeffs[r2, e]
            s += c3 * coeffs[r3, e]
            s += c4 * coeffs[r4, e]
            s += c5 * coeffs[r5, e]
            s += c6 * coeffs[r6, e]
            s += c7 * coeffs[r7, e]
            out[p, e] = s


@njit(cache=True, nogil=True, boundscheck=False, fastmath={"contract"}, parallel=True)
def _trilinear_dot(x, lo, sp, n, valid, coeffs, pos, depth, res, start, cand, cpts, vec, out):
    """``out[p, c] = sum_i vec[p, min(c, C-1), i] * L(x_p)[i, c]`` without forming L(x_p), compiled.

    The weights of :func:`_trilinear` (same arguments), ``coeffs (P, m2, 3)`` float64 the probes'
    SH, ``vec (N, C, k2)`` float64 with C = 1 or 3 and k2 <= m2 (a cosine-convolved basis at a
    normal, a vertex's transfer row); writes ``out (N, 3)`` float64 (the nearest valid probe's
    product where every corner with a weight is invalid, as :func:`_trilinear`).  Blocks of
    :data:`SAMPLE_BLOCK` points in parallel, each point alone.
    """
    N = x.shape[0]
    for b in prange((N + SAMPLE_BLOCK - 1) // SAMPLE_BLOCK):
        i0 = np.empty(3, np.int64)
        t = np.empty(3)
        rows = np.empty(8, np.int64)
        w = np.empty(8)
        C1 = vec.shape[1] - 1
        for p in range(b * SAMPLE_BLOCK, min(N, (b + 1) * SAMPLE_BLOCK)):
            if res > 0:
                W = _corner_weights(x, p, lo, sp, n, valid, pos, depth, res, i0, t, rows, w)
            else:
                W = _plain_corner_weights(x, p, lo, sp, n, valid, i0, t, rows, w)
            if W <= 0.0:                   # the nearest valid probe alone
                r = _nearest_candidate(lo, sp, n, valid, i0, t, start, cand, cpts)
                s0 = s1 = s2 = 0.0
                for i in range(vec.shape[2]):
                    s0 += vec[p, 0, i] * coeffs[r, i, 0]
                    s1 += vec[p, min(1, C1), i] * coeffs[r, i, 1]
                    s2 += vec[p, C1, i] * coeffs[r, i, 2]
                out[p, 0] = s0
                out[p, 1] = s1
                out[p, 2] = s2
                continue
            o0 = o1 = o2 = 0.0
            for k in range(8):
                if w[k] != 0.0:
                    r = rows[k]
                    s0 = s1 = s2 = 0.0
                    for i in range(vec.shape[2]):
                        s0 += vec[p, 0, i] * coeffs[r, i, 0]
                        s1 += vec[p, min(1, C1), i] * coeffs[r, i, 1]
                        s2 += vec[p, C1, i] * coeffs[r, i, 2]
                    c = w[k] / W
                    o0 += c * s0
                    o1 += c * s1
                    o2 += c * s2
            out[p, 0] = o0
            out[p, 1] = o1
            out[p, 2] = o2


def _check_points(points, name: str = "points") -> np.ndarray:
    try:
        x = np.asarray(points, dtype=np.float64)
    except (TypeError, ValueError):
        raise InputError(f"{name} must be an (N, 3) array of world positions, got {type(points).__name__}") from None
    if x.ndim != 2 or x.shape[1] != 3 or not np.all(np.isfinite(x)):
        raise InputError(f"{name} must be a finite (N, 3) array of world positions, got shape {x.shape}")
    return x


class ProbeLighting:
    """One lighting's incident radiance on a probe grid, interpolated anywhere (module docstring).

    Parameters
    ----------
    bundle : Bundle
        A probe bundle baked on a grid (``meta["probes"]["grid"]``) with at least one valid probe,
        raw or clustered (compressed rows are relit through their cluster table).
    light : (n2, 3) array or a lighting object with ``.coeffs``
        The distant lighting (see :func:`incident_radiance`); :meth:`set_light` changes it.
    visibility : bool
        Weight each corner probe by its Chebyshev visibility of the point (its depth moments,
        ``probe_depth``, DDGI-style; docs/probes.md "Visibility"), when the bundle has them.
        Default False: the plain trilinear weights over valid probes, which the exported grid and
        the viewer reproduce; :meth:`weights` always gives those.
    per_frame : bool
        Relight through the compiled per-frame engine (float32 products, raw or CPCA; for a new
        lighting every frame) instead of the float64 reference.

    Attributes
    ----------
    grid : ProbeGrid
    valid : (P,) bool
    coeffs : (P, m2, 3) float64
        The probes' incident radiance under the current lighting.
    """

    def __init__(self, bundle, light, *, per_frame: bool = False, visibility: bool = False):
        _check_probe_bundle(bundle)
        g = bundle.meta["probes"].get("grid")
        if g is None:
            raise BundleKindError("ProbeLighting needs probes baked on a grid (bake_probes(scene, probe_grid(...)))")
        self.bundle = bundle
        self.grid = ProbeGrid.from_meta(g)
        self.valid = bundle.arrays["probe_valid"] != 0
        self._valid_u8 = self.valid.astype(np.uint8)
        depth = bundle.arrays.get("probe_depth") if visibility else None
        self._pos = np.ascontiguousarray(bundle.positions, dtype=np.float64)
        self._depth = np.zeros((1, 1, 2)) if depth is None else np.ascontiguousarray(depth, dtype=np.float64)
        self._depth_res = 0 if depth is None else int(round(depth.shape[1] ** 0.5))
        if not self.valid.any():
            raise BundleKindError("every probe of this bundle is invalid (inside geometry); nothing to interpolate")
        self.order_out = int(bundle.meta["probes"]["order_out"])
        self._tree = None
        self._candidates = None
        self._relighter = None
        if per_frame:
            from .probe_relighter import ProbeRelighter

            self._relighter = ProbeRelighter(bundle)
        self.set_light(light)

    def set_light(self, light) -> None:
        """Relight: recompute :attr:`coeffs` for ``light`` (one pass over the probes' transfer:
        the float64 reference, or with ``per_frame`` the compiled frame of
        :class:`~prtkit.relight.probe_relighter.ProbeRelighter`)."""
        if self._relighter is not None:
            self.coeffs = self._relighter.frame(light)
        else:
            self.coeffs = incident_radiance(self.bundle, light)
        self._convolved = None

    def weights(self, points) -> tuple[np.ndarray, np.ndarray]:
        """Which probes a point reads and how much: ``(idx (N, 8) int64, w (N, 8) float64)``, the
        weights of valid probes summing to 1 (module docstring)."""
        x = _check_points(points)
        n = np.asarray(self.grid.shape)
        sp = self.grid.spacing
        g = np.where(sp > 0, (x - np.asarray(self.grid.lo)) / np.where(sp > 0, sp, 1.0), 0.0)
        g = np.clip(g, 0.0, n - 1)
        i0 = np.minimum(np.floor(g), np.maximum(n - 2, 0)).astype(np.int64)
        t = g - i0
        corners = np.array([[(k >> 2) & 1, (k >> 1) & 1, k & 1] for k in range(8)])        # (8, 3)
        ic = np.minimum(i0[:, None, :] + corners[None], n - 1)                              # (N, 8, 3)
        idx = (ic[..., 0] * n[1] + ic[..., 1]) * n[2] + ic[..., 2]
        w = np.prod(np.where(corners[None] == 1, t[:, None, :], 1.0 - t[:, None, :]), axis=2)
        w = w * self.valid[idx]
        W = w.sum(axis=1)
        lost = W <= 0
        if lost.any():
            idx[lost] = self._nearest_valid(self._lattice(g[lost]))       # all 8 taps on that probe
            w[lost] = 0.0
            w[lost, 0] = 1.0
            W[lost] = 1.0
        return idx, w / W[:, None]

    def _lattice(self, g: np.ndarray) -> np.ndarray:
        """World positions of grid coordinates ``g (N, 3)``."""
        return np.asarray(self.grid.lo) + g * self.grid.spacing

    def _nearest_valid(self, x: np.ndarray) -> np.ndarray:
        """(N, 1) int64 row of the valid lattice probe nearest each ``x (N, 3)`` (world units),
        the lowest row on a tie: the numpy reference of :func:`_nearest_valid_row`.

        A k-d tree gives the 8 nearest; their squared distances, recomputed here in the kernel's
        order, decide the tie.  Where all 8 tie (the tie may go on beyond them) every valid probe
        is compared."""
        from scipy.spatial import cKDTree

        if self._tree is None:
            rows = np.flatnonzero(self.valid)
            self._tree = (cKDTree(self.grid.points[rows]), rows)
        tree, rows = self._tree
        pts = self.grid.points[rows]
        k = min(8, rows.size)
        cand = tree.query(x, k=k)[1].reshape(len(x), k)                       # (N, k) into rows
        d = x[:, None, :] - pts[cand]
        d2 = (d[..., 0] * d[..., 0] + d[..., 1] * d[..., 1]) + d[..., 2] * d[..., 2]
        best = d2.min(axis=1, keepdims=True)
        out = np.where(d2 == best, rows[cand], np.iinfo(np.int64).max).min(axis=1)
        for i in np.flatnonzero(d2.max(axis=1) == best[:, 0]) if k < rows.size else ():
            d = x[i] - pts
            d2i = (d[:, 0] * d[:, 0] + d[:, 1] * d[:, 1]) + d[:, 2] * d[:, 2]
            out[i] = rows[d2i == d2i.min()].min()
        return out[:, None].astype(np.int64)

    def sample(self, points) -> np.ndarray:
        """Incident radiance SH at ``points (N, 3)`` (world units): ``(N, m2, 3)`` float64.

        The weights of :meth:`weights`, applied in one compiled pass over the points
        (:func:`_trilinear`; the same values up to rounding order)."""
        return self._interpolate(self.coeffs, _check_points(points))

    def _lost_candidates(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The cells' nearest-valid candidates (:func:`_lost_candidates`), built on first use (the
        validity never changes); empty lists when every probe is valid (no point is ever lost)."""
        if self._candidates is None:
            n = np.asarray(self.grid.shape, np.int64)
            if self.valid.all():
                C = int(np.prod(np.maximum(n - 1, 1)))
                self._candidates = (np.zeros(C + 1, np.int64), np.zeros(0, np.int64), np.zeros((0, 3)))
            else:
                self._candidates = _lost_candidates(np.asarray(self.grid.lo, np.float64), self.grid.spacing, n,
                                                    self._valid_u8)
        return self._candidates

    def _interpolate(self, values: np.ndarray, x: np.ndarray) -> np.ndarray:
        """``values (P, m2, 3)`` per probe at the checked points ``x (N, 3)``: ``(N, m2, 3)`` float64."""
        P, m2 = values.shape[:2]
        flat = values.reshape(P, m2 * 3)
        if not flat.flags.c_contiguous:
            flat = np.ascontiguousarray(flat)
        sp = self.grid.spacing
        out = np.empty((x.shape[0], m2 * 3))
        _trilinear(np.ascontiguousarray(x), np.asarray(self.grid.lo, np.float64), sp,
                   np.asarray(self.grid.shape, np.int64), self._valid_u8, flat, self._pos, self._depth,
                   self._depth_res, *self._lost_candidates(), out)
        return out.reshape(-1, m2, 3)

    def sample_dot(self, points, vectors) -> np.ndarray:
        """``out[p, c] = sum_i vectors[p, c, i] L(x_p)[i, c]``: each point's incident SH dotted with
        its own vector, ``(N, 3)`` float64, in one compiled pass (:func:`_trilinear_dot`) that never
        forms the ``(N, m2, 3)`` samples (equal to ``einsum("pci,pic->pc", vectors, sample(x)[:, :k2])``
        up to rounding).

        ``points (N, 3)`` world units; ``vectors (N, C, k2)`` float64, C = 1 (the same vector for
        the three channels) or 3, k2 <= m2 (the first k2 coefficients: fewer bands).
        """
        x = _check_points(points)
        v = np.ascontiguousarray(vectors, dtype=np.float64)
        m2 = self.coeffs.shape[1]
        if v.ndim != 3 or v.shape[0] != x.shape[0] or v.shape[1] not in (1, 3) or not 1 <= v.shape[2] <= m2:
            raise InputError(f"vectors must be ({x.shape[0]}, 1 or 3, <= {m2}) for {x.shape[0]} points, got {v.shape}")
        coeffs = np.ascontiguousarray(self.coeffs, dtype=np.float64)
        out = np.empty((x.shape[0], 3))
        _trilinear_dot(np.ascontiguousarray(x), np.asarray(self.grid.lo, np.float64), self.grid.spacing,
                       np.asarray(self.grid.shape, np.int64), self._valid_u8, coeffs, self._pos, self._depth,
                       self._depth_res, *self._lost_candidates(), v, out)
        return out

    def irradiance(self, points, normals) -> np.ndarray:
        """Irradiance ``E = integral L(w) max(0, n . w) dw`` at ``points (N, 3)`` for unit
        ``normals (N, 3)``: ``(N, 3)`` float64 (constant radiance L, unoccluded: ``pi L``).

        The interpolated SH (order m) convolved with the clamped cosine
        (:func:`prtkit.sh.clamped_cosine_zh`, factors pi, 2 pi/3, pi/4 for bands 0..2).
        """
        x = _check_points(points)
        y = basis(self.order_out, normals)
        if y.shape != (x.shape[0], self.coeffs.shape[1]):
            raise InputError(f"normals must be ({x.shape[0]}, 3) like points, got {np.shape(normals)}")
        if self._convolved is None:        # the convolution is linear: convolve the probes once per lighting
            self._convolved = convolve(self.coeffs, clamped_cosine_zh(self.order_out), axis=1)
        return np.einsum("ni,nic->nc", y, self._interpolate(self._convolved, x))
