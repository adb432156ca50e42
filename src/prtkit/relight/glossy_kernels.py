"""Faster compiled glossy CPCA frames: exit form and incident form, moving camera.

Both forms of a CPCA glossy frame (Sloan et al. 2003) spend their time in the same per-row work:
the row's vector ``e_p = U[k, 0] + sum_j w_p,j U[k, j+1]`` (3 channels x R floats, k the row's
cluster, U the frame's cluster table) followed by a few dot products with view-dependent SH
vectors:

* exit form (:mod:`.exit_transfer`, :func:`exit_shade_fast`): R = 1 + Q n2v exit rows,
  ``irradiance_c = e_c[0]``, ``specular_c = sum_q mix[q, c] y(v_local) . e_c[block q]``, the
  view's SH in the vertex's local frame (zero when the view is below the surface);
* incident form, Phong (:func:`glossy_cpca_camera`): R = n2, ``e`` is the transferred incident
  radiance L_p, ``irradiance_c = d_p . L_c`` (d_p the SH of max(0, n.w)/pi, view-independent,
  given once) and ``specular_c = k_s,c s_p . L_c`` with the response ``s_p = f * y(r_p)``: the
  normalised Phong lobe's zonal harmonics turned to the world mirror direction
  ``r_p = 2 (n.v) n - v`` (``f_lm = sqrt(4 pi/(2l+1)) z_l``, zero when ``n.v <= 0``) - the
  response of :func:`prtkit.brdf.response.build_response`, formed in the frame's row loop instead
  of by numpy per camera;

What makes them faster than the first kernels (:func:`prtkit.relight.exit_transfer.exit_shade`,
:func:`prtkit.relight.kernels.glossy_cpca`; figures in :mod:`.exit_transfer`):

* several weights per pass over ``e``: the first pass writes ``e = U[k, 0] + w0 r0 + ... + w7 r7``,
  later ones add four (``e += w0 r0 + w1 r1 + w2 r2 + w3 r3``), then one at a time.  One weight
  per pass (the first kernels) is bound by the loads and stores of ``e``, not by the multiplies.
  The table is padded to a multiple of 8 numbers per record (:func:`padded_table`, whole AVX2
  registers);
* the incident form's response formed in the row loop (the view, the mirror direction, its SH by
  :func:`prtkit.sh.basis_numba.basis_at`): no (V, n2) response arrays rebuilt by numpy per camera;
* ``precision="float32"`` (opt-in): the table, ``e`` and the dots in single precision, 8 lanes
  per AVX2 operation instead of 4, on the float32 weights and table the bundle stores.  Each
  output then carries an error of a few float32 ulps of its largest term (measured <= 2.5e-7 of
  max |output| on the bunny; the tests allow 1e-5) against the CPCA's own ~1e-2 relative RMS
  error.  The float64 default gives the numpy references' numbers to ~1e-15.

Rows are independent and the two threads split rows (:func:`prtkit.relight.kernel_rows.split_rows`),
so 1 and 2 threads give the same bits.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ..sh import recurrence_tables
from ..sh.basis_numba import basis_at
from .kernel_rows import split_rows, store_glossy

__all__ = ["PRECISIONS", "padded_table", "exit_shade_fast", "glossy_cpca_camera", "phong_factors"]


#: Precisions of the fast kernels: float64 (the default; the numpy references' numbers to ~1e-15)
#: or float32 (the table and the row sums in single precision: 8 AVX2 lanes instead of 4).
PRECISIONS = {"float64": np.float64, "float32": np.float32}


def padded_table(U: np.ndarray, precision: str = "float64") -> np.ndarray:
    """Cluster table ``U (K, J, 3, R)`` float64 -> ``(K, J, T)`` in ``precision``, ``T = 3R``
    padded with zeros to a multiple of 8 (whole AVX2 registers per record in either precision)."""
    K, J, _, R = U.shape
    T = -(-3 * R // 8) * 8
    out = np.zeros((K, J, T), PRECISIONS[precision])
    out[:, :, :3 * R] = U.reshape(K, J, 3 * R)
    return out


@njit(cache=True, nogil=True, boundscheck=False, fastmath={"contract"}, inline="always")
def _accumulate(U, k, weights, p, e, zero):  # pragma: no cover - compiled
    # e = U[k, 0] + sum_j w_j U[k, j+1] in the table's precision.  The pass over e is bound by its
    # loads and stores, so the first pass takes the mean and up to eight weights at once (e is
    # written, never read), the following ones four, then one.
    P = weights.shape[1]
    T = e.shape[0]
    Uk = U[k]
    u0 = Uk[0]
    if P >= 8:
        w0 = zero + weights[p, 0]
        w1 = zero + weights[p, 1]
        w2 = zero + weights[p, 2]
        w3 = zero + weights[p, 3]
        w4 = zero + weights[p, 4]
        w5 = zero + weights[p, 5]
        w6 = zero + weights[p, 6]
        w7 = zero + weights[p, 7]
        r0 = Uk[1]
        r1 = Uk[2]
        r2 = Uk[3]
        r3 = Uk[4]
        r4 = Uk[5]
        r5 = Uk[6]
        r6 = Uk[7]
        r7 = Uk[8]
        for t in range(T):
            e[t] = (u0[t] + w0 * r0[t] + w1 * r1[t] + w2 * r2[t] + w3 * r3[t]
                    + w4 * r4[t] + w5 * r5[t] + w6 * r6[t] + w7 * r7[t])
        j = 8
    else:
        for t in range(T):
            e[t] = u0[t]
        j = 0
    while j + 4 <= P:
        w0 = zero + weights[p, j]
        w1 = zero + weights[p, j + 1]
        w2 = zero + weights[p, j + 2]
        w3 = zero + weights[p, j + 3]
        r0 = Uk[j + 1]
        r1 = Uk[j + 2]
        r2 = Uk[j + 3]
        r3 = Uk[j + 4]
        for t in range(T):
            e[t] += w0 * r0[t] + w1 * r1[t] + w2 * r2[t] + w3 * r3[t]
        j += 4
    while j < P:
        w0 = zero + weights[p, j]
        r0 = Uk[j + 1]
        for t in range(T):
            e[t] += w0 * r0[t]
        j += 1


@njit(cache=True, nogil=True, boundscheck=False, inline="always")
def _view(p, points, camera, use_camera):  # pragma: no cover - compiled
    # Unit view direction of row p (toward the camera, or the given direction); ok False when the
    # camera sits on the vertex (no view: flagged NaN for the caller).
    if use_camera:
        vx = camera[0] - points[p, 0]
        vy = camera[1] - points[p, 1]
        vz = camera[2] - points[p, 2]
        d2 = vx * vx + vy * vy + vz * vz
        if d2 < 1e-24:
            return 0.0, 0.0, 0.0, False
        inv = 1.0 / np.sqrt(d2)
        return vx * inv, vy * inv, vz * inv, True
    return points[p, 0], points[p, 1], points[p, 2], True


@njit(cache=True, nogil=True, boundscheck=False, fastmath={"contract", "reassoc"})
def _exit_rows_fast(cluster, weights, U, R, frames, points, camera, use_camera, mix, has_diffuse, vorder,
                    a_tab, b_tab, pmm, qtab, albedo, fused, zero, out_a, out_b, start, stop):  # pragma: no cover
    # Exit form: U (K, P+1, T) float32 or float64 (``zero`` of its type), channel c's R exit rows
    # at [c R, (c+1) R).
    Q = mix.shape[0]
    n2v = vorder * vorder
    q0 = 1 if has_diffuse else 0
    e = np.empty(U.shape[2], U.dtype)
    y = np.empty(n2v)
    yc = np.empty(n2v, U.dtype)
    for p in range(start, stop):
        vx, vy, vz, ok = _view(p, points, camera, use_camera)
        if not ok:
            out_a[p, 0] = np.nan
            out_a[p, 1] = np.nan
            out_a[p, 2] = np.nan
            continue
        _accumulate(U, cluster[p], weights, p, e, zero)
        # local view: components along the frame columns t, b, n
        x = frames[p, 0, 0] * vx + frames[p, 1, 0] * vy + frames[p, 2, 0] * vz
        yy = frames[p, 0, 1] * vx + frames[p, 1, 1] * vy + frames[p, 2, 1] * vz
        z = frames[p, 0, 2] * vx + frames[p, 1, 2] * vy + frames[p, 2, 2] * vz
        s0 = 0.0
        s1 = 0.0
        s2 = 0.0
        if z > 0.0:                      # exit radiance only above the surface
            basis_at(vorder, x, yy, z, a_tab, b_tab, pmm, qtab, y)
            for i in range(n2v):
                yc[i] = y[i]
            for q in range(Q):
                base = q0 + q * n2v
                # each channel's block as its own slice, indexed by the loop counter alone: whole-
                # vector loads, no negative-index fix-up per element (the same sums; bunny frames
                # bit-identical to the indexed form, ~4 % faster per frame)
                e0 = e[base:base + n2v]
                e1 = e[R + base:R + base + n2v]
                e2 = e[2 * R + base:2 * R + base + n2v]
                a0 = zero
                a1 = zero
                a2 = zero
                for i in range(n2v):
                    yi = yc[i]
                    a0 += yi * e0[i]
                    a1 += yi * e1[i]
                    a2 += yi * e2[i]
                s0 += mix[q, 0] * a0
                s1 += mix[q, 1] * a1
                s2 += mix[q, 2] * a2
        d0 = np.float64(e[0]) if has_diffuse else 0.0
        d1 = np.float64(e[R]) if has_diffuse else 0.0
        d2 = np.float64(e[2 * R]) if has_diffuse else 0.0
        store_glossy(out_a, out_b, p, albedo, fused, d0, d1, d2, s0, s1, s2)


@njit(cache=True, nogil=True, boundscheck=False, fastmath={"contract", "reassoc"})
def _phong_rows_fast(cluster, weights, U, n2, normals, dvec, has_diffuse, points, camera, use_camera, fz, ks, order,
                  a_tab, b_tab, pmm, qtab, albedo, fused, zero, out_a, out_b, start, stop):  # pragma: no cover
    # Incident form, Phong: U (K, P+1, T) float32 or float64 with channel c's L at [c n2, (c+1) n2);
    # normals (V, 3) float64 unit, dvec (V, n2) float32 cosine lobes, fz (n2,) lobe factors.
    e = np.empty(U.shape[2], U.dtype)
    y = np.empty(n2)
    yc = np.empty(n2, U.dtype)
    for p in range(start, stop):
        vx, vy, vz, ok = _view(p, points, camera, use_camera)
        if not ok:
            out_a[p, 0] = np.nan
            out_a[p, 1] = np.nan
            out_a[p, 2] = np.nan
            continue
        _accumulate(U, cluster[p], weights, p, e, zero)
        d0 = zero
        d1 = zero
        d2 = zero
        if has_diffuse:
            for i in range(n2):
                di = dvec[p, i]
                d0 += di * e[i]
                d1 += di * e[n2 + i]
                d2 += di * e[2 * n2 + i]
        nx = normals[p, 0]
        ny = normals[p, 1]
        nz = normals[p, 2]
        cv = nx * vx + ny * vy + nz * vz
        s0 = 0.0
        s1 = 0.0
        s2 = 0.0
        if cv > 0.0:                     # no specular term facing away from the viewer
            mx = 2.0 * cv * nx - vx      # mirror direction r = 2 (n.v) n - v, renormalised
            my = 2.0 * cv * ny - vy
            mz = 2.0 * cv * nz - vz
            inv = 1.0 / np.sqrt(mx * mx + my * my + mz * mz)
            basis_at(order, mx * inv, my * inv, mz * inv, a_tab, b_tab, pmm, qtab, y)
            for i in range(n2):
                yc[i] = fz[i] * y[i]
            a0 = zero
            a1 = zero
            a2 = zero
            for i in range(n2):
                yi = yc[i]
                a0 += yi * e[i]
                a1 += yi * e[n2 + i]
                a2 += yi * e[2 * n2 + i]
            s0 = ks[0] * a0
            s1 = ks[1] * a1
            s2 = ks[2] * a2
        store_glossy(out_a, out_b, p, albedo, fused, np.float64(d0), np.float64(d1), np.float64(d2), s0, s1, s2)


# ------------------------------------------------------------------------------ python entry points
def _outputs(V: int, albedo):
    out_a = np.empty((V, 3))
    out_b = np.empty((V, 3)) if albedo is None else out_a
    alb = np.ascontiguousarray(albedo, dtype=np.float64) if albedo is not None else np.ones((1, 3))
    return out_a, out_b, alb


def exit_shade_fast(cluster, weights, U, frames, bm, *, positions=None, camera=None, view_dirs=None, albedo=None,
                    threads: int = 1, precision: str = "float64"):
    """Faster :func:`prtkit.relight.exit_transfer.exit_shade` (same arguments and result, to the
    rounding of ``precision``): ``U (K, P+1, 3, R)`` float64 exit table -> exit radiance ``(V, 3)``
    float64 with ``albedo``, else ``(irradiance, specular)``; a camera on a vertex gives NaN rows
    (the caller refuses them)."""
    K, J, _, R = U.shape
    V = cluster.shape[0]
    a_tab, b_tab, pmm, qtab = recurrence_tables(bm.view_order)
    use_cam = camera is not None
    pts = positions if use_cam else view_dirs
    cam = np.asarray(camera, np.float64) if use_cam else np.zeros(3)
    out_a, out_b, alb = _outputs(V, albedo)
    split_rows(_exit_rows_fast, V, threads, cluster, np.ascontiguousarray(weights, dtype=np.float32), padded_table(U, precision),
               R, frames, pts, cam, use_cam, bm.mix, bm.has_diffuse, bm.view_order, a_tab, b_tab, pmm, qtab,
               alb, albedo is not None, PRECISIONS[precision](0.0), out_a, out_b)
    return (out_a, out_b) if albedo is None else out_a


def phong_factors(order: int, exponent: float) -> np.ndarray:
    """``(n2,)`` float64 Funk-Hecke factors ``sqrt(4 pi/(2l+1)) z_l`` of the normalised Phong lobe
    per coefficient: the lobe turned to r is ``phong_factors * y(r)`` (:func:`prtkit.sh.rotate_zonal`)."""
    from ..sh.zonal import expand_bands, funk_hecke_factors, phong_zh

    return np.ascontiguousarray(expand_bands(funk_hecke_factors(phong_zh(order, exponent))), np.float64).reshape(-1)


def glossy_cpca_camera(cluster, weights, U, normals, diffuse, brdf, *, positions=None, camera=None,
                       view_dirs=None, albedo=None, threads: int = 1, precision: str = "float64"):
    """Incident-form Phong frame with the response formed per row (no per-camera rebuild).

    Parameters
    ----------
    cluster : (V,) int;  weights : (V, P) float32
    U : (K, P+1, 3, n2) float64
        :func:`prtkit.relight.kernels.glossy_table` of the lighting.
    normals : (V, 3) float64
        Unit normals (:func:`prtkit.brdf.response.normalised_normals`).
    diffuse : (V, n2) float64 or None
        ``cosine_lobe(normals, order)`` (made once per Relighter, cast to ``precision``), None for
        a BRDF without a diffuse term.
    brdf : prtkit.brdf.model.BRDF
        Phong (``exponent``, ``specular`` k_s per channel).
    positions, camera : (V, 3), (3,) float64 -- or view_dirs : (V, 3) float64 unit, world frame.
    albedo : (V, 3), optional
        Given: ``albedo * irradiance + specular (V, 3)``, else the pair.  A camera on a vertex
        gives NaN rows (the caller refuses them).
    threads : 1 or 2
    precision : "float64" or "float32"
    """
    if brdf.model != "phong":
        raise ValueError("glossy_cpca_camera forms Phong responses only")
    K, J, _, n2 = U.shape
    order = int(round(math.sqrt(n2)))
    V = cluster.shape[0]
    a_tab, b_tab, pmm, qtab = recurrence_tables(order)
    use_cam = camera is not None
    pts = positions if use_cam else view_dirs
    cam = np.asarray(camera, np.float64) if use_cam else np.zeros(3)
    has_d = diffuse is not None
    out_a, out_b, alb = _outputs(V, albedo)
    split_rows(_phong_rows_fast, V, threads, cluster, np.ascontiguousarray(weights, dtype=np.float32), padded_table(U, precision),
               n2, normals, np.ascontiguousarray(diffuse, PRECISIONS[precision]) if has_d else np.zeros((1, n2), PRECISIONS[precision]),
               has_d, pts, cam, use_cam,
               phong_factors(order, brdf.exponent), np.asarray(brdf.specular, np.float64), order,
               a_tab, b_tab, pmm, qtab, alb, albedo is not None, PRECISIONS[precision](0.0), out_a, out_b)
    return (out_a, out_b) if albedo is None else out_a


@njit(cache=True, nogil=True, boundscheck=False, error_model="numpy")     # 0/0: NaN, as numpy
def camera_views(camera, positions):  # pragma: no cover - compiled
    """Unit view directions toward ``camera (3,)`` from ``positions (V, 3)`` float64, ``(V, 3)``
    float64, and the smallest camera distance (``< 1e-12``: the camera sits on a vertex).

    The same operations in the same order as numpy's ``d / np.linalg.norm(d, axis=1,
    keepdims=True)`` with ``d = camera - positions`` (no fused multiply-adds), so the same bits
    as that expression: a camera position and the view directions made from it give one frame.
    One pass instead of numpy's five temporaries (a moving camera pays this every frame)."""
    V = positions.shape[0]
    out = np.empty((V, 3))
    least = np.inf
    for p in range(V):
        d0 = camera[0] - positions[p, 0]
        d1 = camera[1] - positions[p, 1]
        d2 = camera[2] - positions[p, 2]
        ln = np.sqrt(d0 * d0 + d1 * d1 + d2 * d2)
        least = min(least, ln)
        out[p, 0] = d0 / ln
        out[p, 1] = d1 / ln
        out[p, 2] = d2 / ln
    return out, least
