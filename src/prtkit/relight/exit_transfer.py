"""Exit-radiance transfer of glossy bundles for a fixed BRDF (Sloan, Hall, Hart and Snyder 2003).

The incident form (:mod:`.response`, :mod:`.kernels`) maps the lighting ``l`` to the SH of the
transferred *incident* radiance ``L_p = T_p l`` (world frame) and applies the BRDF toward the view
afterwards, through per-vertex response vectors that must be rebuilt whenever the camera moves.
For a fixed BRDF, Sloan et al. 2003 fold the BRDF and the vertex's local frame into the transfer
before compression:

    M_p = B R_p T_p,        e_p = M_p l,        L_o,p(v) = y(v_local) . e_p,

* ``T_p`` (n2 x n2): the stored glossy transfer (incident radiance, world frame);
* ``R_p = D(F_p)^T`` (n2 x n2): SH rotation from the world frame into the vertex's local frame
  ``F_p = [t_p, b_p, n_p]`` (columns; local +Z = normal), :func:`exit_frames`;
* ``B`` (n2' x n2): the BRDF matrix.  Row j holds the coefficients, in the local view direction's
  SH ``y_j(v)`` of order n', of the reflected radiance a unit local incident-radiance basis
  function produces: ``L_o(v) = sum_i L_local,i c_i(v)``, ``c_i(v) = integral of f(w, v) cos y_i(w)
  dw`` (GGX; Phong with prtkit's cosine-free lobe, :mod:`.brdf`), fitted as ``c_i(v) ~ sum_j B_ji
  y_j(v)``.  Exit radiance only exists for views above the surface, so the fit is the
  least-squares one over the upper hemisphere of views (Sloan et al.'s hemispherical projection):
  ``B = A^-1 integral_H y(v) c(v)^T dv`` with the hemisphere Gram matrix
  ``A = integral_H y(v) y(v)^T dv``.

The diffuse term is view-independent and keeps its own row, ``d_local^T R_p T_p`` with
``d_local`` the SH of max(0, cos)/pi about +Z, so that the albedo (a texture, per pixel) is still
applied at shading time: ``L_o = albedo * e_p[0] + sum_q mix[q] (y(v_local) . e_p[block q])``.
The rows of one vertex and channel are therefore ``R = 1 + Q n2'`` (no diffuse row when the
BRDF has none), Q = 1 except for GGX with a coloured F0 over grey (C = 1) transfer (Q = 2:
``[c_F0, c_1]``, the Schlick split of :mod:`.brdf_table`).

**What is exact and what is truncated.**  With n' = n and no compression the exit form gives the
same exit radiance as the incident form up to the fit of ``c(v)`` over the view hemisphere:

* Phong: the lobe about the mirror direction ``r = (-v_x, -v_y, v_z)`` (local frame) gives
  ``c_i(v) = sqrt(4 pi/(2l+1)) g_l y_i(Rz(pi) v)``, a polynomial of degree < n in v, i.e. inside
  the span of the order-n view SH: the fit is exact and so is the exit form (tested to 1e-10);
* GGX: ``c(v)`` is not band-limited in v (Fresnel and masking at grazing views), so the view order
  truncates it.  Under a constant environment L on an unoccluded surface only ``c_0`` matters and
  ``L_o(v) = L a(cos theta_v)`` with a the directional albedo; the exit form gives
  ``L p_n'(cos theta_v)``, ``p_n'`` the least-squares polynomial of degree n'-1 to a on [0, 1]
  (the hemisphere measure is d(cos theta) d phi).  The truncation error is ``L |a - p_n'|``;
  docs/relight.md gives its size, tests/test_relight_exit_transfer.py checks it.

Per frame the work is the cluster table ``U[k, j] = A_kj l`` (CPCA: K (P+1) products of (3R x n2)
matrices with the lighting) and, per vertex, P multiply-adds of 3R-long exit vectors, one SH
evaluation of the local view direction and 3 dot products: no per-vertex response rebuild when
the camera moves (:func:`exit_frame_cpca`).

**Speed** (issue 24; glossy CPCA(256, 8) bunny, V = 34,900, order 5, grey transfer, Phong, R = 26,
a new camera position every frame; 2-core AMD EPYC benchmark machine, 2 threads, interleaved side
by side in one process, median of 9 rounds of >= 0.15 s, load average 4.7 from other jobs).  The
compressed route runs :func:`prtkit.relight.glossy_kernels.exit_shade_fast` (up to eight weights
per pass over the 3R-long exit vector, on a table padded to whole AVX2 registers):

* previous kernel 27.1 ms, float64 default 19.0 ms (1.43x), ``precision="float32"`` 15.1 ms (1.79x);
* 1 thread, CPU time (load 13, less load-sensitive): 13.9 ms -> 10.0 ms (float64) -> 7.6 ms (float32).

The same kernels give the incident form's moving-camera frame with the Phong response formed in
the row loop (:func:`prtkit.relight.glossy_kernels.glossy_cpca_camera`): 56.5 ms -> 20.3 ms
(float64, 2.8x) -> 17.1 ms (float32).  Scaled to the quiet run of benchmarks/bench_relight.py
(load 1.5: exit 14.87 ms, incident 26.63 ms) these ratios put the float64 exit form near 10.4 ms,
float32 near 8.3 ms, and the incident form near 9.5 ms (projections, not measurements).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from ..errors import InputError
from ..sh.basis import basis_unchecked, check_order
from ..sh import recurrence_tables
from ..sh.basis_numba import basis_at
from ..brdf.model import BRDF
from .kernel_rows import split_rows, store_glossy
from .glossy_kernels import exit_shade_fast
from ..brdf.response import build_response, normalised_normals
from ..brdf.lobes import cosine_lobe
from ..brdf.vertex_rotation import rotate_per_vertex

from ..brdf.exit_matrix import (EXIT_DEFAULT_MAX_FIT_RESIDUAL, FIT_NODES_MU, FRAME_CONVENTION, TANGENT_AXIS,
                                TANGENT_FALLBACK, BRDFMatrix, brdf_matrix, exit_frames, exit_transfer,
                                hemisphere_gram, hemisphere_nodes)


# ------------------------------------------------------------------------------ per frame
def exit_table(A: np.ndarray, l: np.ndarray) -> np.ndarray:
    """Cluster table ``U[k, j, c, r] = A[c or 0, k, j, r] . l[:, c]`` (numpy reference).

    ``A (C, K, P+1, R, n2)`` -> ``(K, P+1, 3, R)`` float64 (also the raw route with K = V, P = 0).
    """
    C, K, J, R, n2 = A.shape
    U = np.empty((K, J, 3, R))
    for c in range(3):
        U[:, :, c] = A[c if C == 3 else 0].astype(np.float64) @ l[:, c]
    return U


@njit(cache=True, nogil=True, boundscheck=False, fastmath={"contract", "reassoc"})
def _exit_table_rows(A, lt, U, start, stop):  # pragma: no cover - compiled
    # U[k, j, c, r] = sum_q A[c or 0, k, j, r, q] lt[c, q]: float32 matrices, float64 sums.  Grey
    # transfer (C = 1) reads each matrix row once for the three colour channels (the table is
    # bound by reading A: 6 MB at K = 256, P = 8, order 5).
    C, K, J, R, n2 = A.shape
    for k in range(start, stop):
        for j in range(J):
            for r in range(R):
                if C == 1:
                    a0 = 0.0
                    a1 = 0.0
                    a2 = 0.0
                    for q in range(n2):
                        x = np.float64(A[0, k, j, r, q])
                        a0 += x * lt[0, q]
                        a1 += x * lt[1, q]
                        a2 += x * lt[2, q]
                    U[k, j, 0, r] = a0
                    U[k, j, 1, r] = a1
                    U[k, j, 2, r] = a2
                else:
                    for c in range(3):
                        acc = 0.0
                        for q in range(n2):
                            acc += np.float64(A[c, k, j, r, q]) * lt[c, q]
                        U[k, j, c, r] = acc


def exit_table_numba(A32: np.ndarray, l: np.ndarray, *, threads: int = 1) -> np.ndarray:
    """Compiled :func:`exit_table` on float32 ``A32 (C, K, P+1, R, n2)`` (clusters split over
    ``threads``; disjoint rows, the same bits)."""
    C, K, J, R, n2 = A32.shape
    U = np.empty((K, J, 3, R))
    split_rows(_exit_table_rows, K, threads, A32, np.ascontiguousarray(l.T), U)
    return U


def local_views(frames: np.ndarray, positions: np.ndarray, camera=None, view_dirs=None) -> np.ndarray:
    """Unit view directions in each vertex's local frame, ``(V, 3)`` float64 (numpy reference)."""
    if camera is not None:
        v = np.asarray(camera, np.float64)[None, :] - positions
        v /= np.linalg.norm(v, axis=1, keepdims=True)
    else:
        v = view_dirs
    return np.einsum("vij,vi->vj", frames, v)          # F^T v


def shade_reference(E: np.ndarray, v_local: np.ndarray, bm: BRDFMatrix):
    """Exit vectors ``E (V, 3, R)`` toward local views -> ``(irradiance (V, 3), specular (V, 3))``.

    Numpy reference of the shading step: ``irradiance = E[:, :, 0]`` (diffuse row),
    ``specular_c = sum_q mix[q, c] y(v_local) . E[:, c, block q]``, zero where ``v_local.z <= 0``.
    """
    V = E.shape[0]
    n2v = bm.view_order ** 2
    q0 = 1 if bm.has_diffuse else 0
    irr = E[:, :, 0].copy() if bm.has_diffuse else np.zeros((V, 3))
    Y = basis_unchecked(bm.view_order, v_local / np.linalg.norm(v_local, axis=1, keepdims=True))
    blocks = E[:, :, q0:].reshape(V, 3, bm.n_blocks, n2v)
    spec = np.einsum("vcqj,vj,qc->vc", blocks, Y, bm.mix)
    spec[v_local[:, 2] <= 0] = 0.0
    return irr, spec


@njit(cache=True, nogil=True, boundscheck=False, fastmath={"contract", "reassoc"})
def _exit_rows(cluster, weights, U, frames, points, camera, use_camera, mix, has_diffuse, vorder,
               a_tab, b_tab, pmm, qtab, albedo, fused, out_a, out_b, start, stop):  # pragma: no cover
    # Per vertex: e = U[k, 0] + sum_j w_j U[k, j+1] (3R floats, one contiguous multiply-add per
    # component), the view in the local frame (v = F^T (camera - x) / |.|), its SH (prtkit.sh.basis_numba.basis_at,
    # no Condon-Shortley phase), and 3 dot products.
    V, P = weights.shape
    T = U.shape[2]
    R = T // 3
    Q = mix.shape[0]
    n2v = vorder * vorder
    q0 = 1 if has_diffuse else 0
    e = np.empty(T)
    y = np.empty(n2v)
    for p in range(start, stop):
        k = cluster[p]
        for t in range(T):
            e[t] = U[k, 0, t]
        for j in range(P):
            w = np.float64(weights[p, j])
            for t in range(T):
                e[t] += w * U[k, j + 1, t]
        if use_camera:
            vx = camera[0] - points[p, 0]
            vy = camera[1] - points[p, 1]
            vz = camera[2] - points[p, 2]
            d2 = vx * vx + vy * vy + vz * vz
            if d2 < 1e-24:                 # camera on the vertex: no view; flagged by the caller
                out_a[p, 0] = np.nan
                out_a[p, 1] = np.nan
                out_a[p, 2] = np.nan
                continue
            inv = 1.0 / np.sqrt(d2)
            vx *= inv
            vy *= inv
            vz *= inv
        else:
            vx = points[p, 0]
            vy = points[p, 1]
            vz = points[p, 2]
        # local view: components along the frame columns t, b, n
        x = frames[p, 0, 0] * vx + frames[p, 1, 0] * vy + frames[p, 2, 0] * vz
        yy = frames[p, 0, 1] * vx + frames[p, 1, 1] * vy + frames[p, 2, 1] * vz
        z = frames[p, 0, 2] * vx + frames[p, 1, 2] * vy + frames[p, 2, 2] * vz
        s0 = 0.0
        s1 = 0.0
        s2 = 0.0
        if z > 0.0:
            basis_at(vorder, x, yy, z, a_tab, b_tab, pmm, qtab, y)
            for q in range(Q):
                base = q0 + q * n2v
                a0 = 0.0
                a1 = 0.0
                a2 = 0.0
                for i in range(n2v):
                    yi = y[i]
                    a0 += yi * e[base + i]
                    a1 += yi * e[R + base + i]
                    a2 += yi * e[2 * R + base + i]
                s0 += mix[q, 0] * a0
                s1 += mix[q, 1] * a1
                s2 += mix[q, 2] * a2
        d0 = e[0] if has_diffuse else 0.0
        d1 = e[R] if has_diffuse else 0.0
        d2 = e[2 * R] if has_diffuse else 0.0
        store_glossy(out_a, out_b, p, albedo, fused, d0, d1, d2, s0, s1, s2)


def exit_shade(cluster, weights, U, frames, bm: BRDFMatrix, *, positions=None, camera=None, view_dirs=None,
               albedo=None, threads: int = 1):
    """Compiled frame from a cluster table: ``U (K, P+1, 3, R)`` float64 -> exit radiance.

    Parameters
    ----------
    cluster : (V,) int32;  weights : (V, P) float32 (P = 0 and ``cluster = arange(V)`` for raw)
    U : (K, P+1, 3, R) float64
        :func:`exit_table` / :func:`exit_table_numba` (raw route: the exit vectors, K = V).
    frames : (V, 3, 3) float64
        :func:`exit_frames`.
    positions, camera : (V, 3), (3,) float64
        A camera position (views ``normalize(camera - x_p)``) ...
    view_dirs : (V, 3) float64
        ... or unit view directions per vertex (world frame).
    albedo : (V, 3), optional
        When given return ``albedo * irradiance + specular (V, 3)``, else the pair.
    threads : 1 or 2
        Split the vertices over two threads (disjoint rows: the same bits).
    """
    K, J, _, R = U.shape
    V = cluster.shape[0]
    a_tab, b_tab, pmm, qtab = recurrence_tables(bm.view_order)
    use_cam = camera is not None
    pts = positions if use_cam else view_dirs
    cam = np.asarray(camera, np.float64) if use_cam else np.zeros(3)
    out_a = np.empty((V, 3))
    out_b = np.empty((V, 3)) if albedo is None else out_a
    split_rows(_exit_rows, V, threads, cluster, weights, U.reshape(K, J, 3 * R), frames, pts, cam, use_cam,
               bm.mix, bm.has_diffuse, bm.view_order, a_tab, b_tab, pmm, qtab,
               albedo if albedo is not None else np.ones((1, 3)), albedo is not None, out_a, out_b)
    return (out_a, out_b) if albedo is None else out_a


# ------------------------------------------------------------------------------ bundles
#: Arrays of the compressed exit form (alongside the incident form's ``cpca_*``).
EXIT_ARRAYS = ("exit_cluster", "exit_weights", "exit_mean", "exit_basis")


def stored_exit(bundle) -> dict | None:
    """``meta['compression']['exit']`` of a bundle that carries the compressed exit form, else None."""
    comp = bundle.meta.get("compression")
    info = comp.get("exit") if isinstance(comp, dict) else None
    if not info or not all(k in bundle.arrays for k in EXIT_ARRAYS):
        return None
    vo = info.get("view_order") if isinstance(info, dict) else None
    if not isinstance(info, dict) or not isinstance(info.get("brdf"), dict) or isinstance(vo, bool) \
            or not isinstance(vo, int) or not 1 <= vo <= 32:
        from ..errors import FileFormatError

        raise FileFormatError("bundle meta 'compression.exit' must give the folded 'brdf' (a dict) and an integer "
                              "'view_order' in 1..32; re-compress the bundle with glossy_form='exit'")
    return info


def same_brdf(a: BRDF, b: BRDF) -> bool:
    """Whether two resolved BRDFs give the same exit transfer (all parameters that enter it)."""
    if a.model != b.model or a.diffuse != b.diffuse or not np.allclose(a.specular, b.specular, rtol=0, atol=1e-12):
        return False
    return (a.exponent == b.exponent) if a.model == "phong" else (a.roughness == b.roughness)


class ExitRelighter:
    """Per-frame engine of the exit form, raw or CPCA (what :class:`prtkit.relight.Relighter` runs).

    Parameters
    ----------
    bundle : prtkit.Bundle
        Glossy SH bundle.  Compressed route: the ``exit_*`` arrays written by
        ``prtkit.compress(bundle, glossy_form="exit")``; raw route: ``M_p = B R_p T_p`` is built
        here from the raw transfer (one pass over it).
    brdf : BRDF
        Must equal the BRDF folded into a compressed exit form (else InputError).
    use_compressed : bool
    kernel : {"numba", "numpy"}
        Compiled table and per-vertex pass, or the numpy reference (same numbers to ~1e-12).
    threads : 1 or 2
    precision : {"float64", "float32"}
        Arithmetic of the compiled per-vertex pass of the compressed route
        (:mod:`.glossy_kernels`): float64 (default, the numpy reference's numbers to ~1e-15) or
        float32 (about 1.25x faster again per frame, within ~2e-7 of the largest output).
    """

    def __init__(self, bundle, brdf: BRDF, use_compressed: bool, kernel: str = "numba", threads: int = 1,
                 precision: str = "float64"):
        from ..brdf.model import resolve_brdf
        from .glossy_kernels import PRECISIONS

        if precision not in PRECISIONS:
            raise InputError(f"precision must be 'float64' or 'float32', got {precision!r}")
        self.kernel, self.threads, self.precision = kernel, threads, precision
        order, C = int(bundle.order), bundle.channels
        n2 = order * order
        self.frames = exit_frames(bundle.sample_normals)
        self.positions = np.ascontiguousarray(bundle.sample_positions, dtype=np.float64)
        if use_compressed:
            info = stored_exit(bundle)
            if info is None:
                raise InputError("this bundle has no compressed exit form; compress it with glossy_form='exit' "
                                 "or use glossy_form='incident'")
            stored = resolve_brdf({"brdf": info["brdf"]})
            if not same_brdf(stored, brdf):
                raise InputError(f"the exit form of this bundle was compressed for BRDF {info['brdf']}; for another "
                                 "BRDF use glossy_form='incident' (or re-compress)")
            self.bm = brdf_matrix(stored, order, C, int(info["view_order"]))
            a = bundle.arrays
            K, D = a["exit_mean"].shape
            P = a["exit_weights"].shape[1]
            R = self.bm.n_rows
            if D != C * R * n2:
                raise InputError(f"exit_mean has {D} columns, expected {C * R * n2} for the stored BRDF and view order")
            A = np.empty((K, P + 1, D), np.float32)
            A[:, 0] = a["exit_mean"]
            A[:, 1:] = a["exit_basis"]
            self.A = np.ascontiguousarray(np.moveaxis(A.reshape(K, P + 1, C, R, n2), 2, 0))   # (C, K, P+1, R, n2)
            self.cluster = np.ascontiguousarray(a["exit_cluster"], dtype=np.int32)
            self.weights = np.ascontiguousarray(a["exit_weights"], dtype=np.float32)
        else:
            if bundle.transfer is None:
                raise InputError("bundle has no raw transfer (dropped after compression); use_compressed=True")
            self.bm = brdf_matrix(brdf, order, C)
            M = exit_transfer(bundle.transfer, bundle.sample_normals, self.bm)               # (V, C, R, n2)
            self.M = np.ascontiguousarray(np.moveaxis(M, 1, 0))                             # (C, V, R, n2)
            V = M.shape[0]
            self.cluster = np.arange(V, dtype=np.int32)
            self.weights = np.zeros((V, 0), np.float32)
        self.use_compressed = bool(use_compressed)

    def table(self, l: np.ndarray) -> np.ndarray:
        """``(K, P+1, 3, R)`` cluster table (compressed) or ``(V, 1, 3, R)`` exit vectors (raw)."""
        if self.use_compressed:
            return exit_table_numba(self.A, l, threads=self.threads) if self.kernel == "numba" else exit_table(self.A, l)
        C, V, R, n2 = self.M.shape
        l32 = l.astype(np.float32)
        E = np.empty((V, 1, 3, R))
        for c in range(3):               # single-precision BLAS, (V R, n2) x (n2,)
            E[:, 0, c] = (self.M[c if C == 3 else 0].reshape(V * R, n2) @ l32[:, c]).reshape(V, R)
        return E

    def frame(self, l: np.ndarray, *, camera=None, view_dirs=None, albedo=None):
        """One frame: ``(V, 3)`` exit radiance with ``albedo``, else ``(irradiance, specular)``."""
        U = self.table(l)
        if self.kernel == "numba":
            kw = dict(positions=self.positions, camera=camera, view_dirs=view_dirs, albedo=albedo, threads=self.threads)
            if self.use_compressed:      # .glossy_kernels: up to eight weights per pass, float64 or float32
                out = exit_shade_fast(self.cluster, self.weights, U, self.frames, self.bm, precision=self.precision, **kw)
            else:
                out = exit_shade(self.cluster, self.weights, U, self.frames, self.bm, **kw)
            first = out if albedo is not None else out[0]
            if camera is not None and np.isnan(first[:, 0]).any():
                raise InputError("camera_position coincides with a vertex; move the camera off the surface")
            return out
        if camera is not None and np.any(np.einsum("vi,vi->v", camera - self.positions, camera - self.positions) < 1e-24):
            raise InputError("camera_position coincides with a vertex; move the camera off the surface")
        Uk = U[self.cluster]
        E = Uk[:, 0] + np.einsum("vp,vpcr->vcr", self.weights.astype(np.float64), Uk[:, 1:])
        irr, spec = shade_reference(E, local_views(self.frames, self.positions, camera, view_dirs), self.bm)
        return (irr, spec) if albedo is None else albedo * irr + spec


def choose_exit(bundle, brdf: BRDF, glossy_form, use_compressed: bool, fixed_view: bool, kernel: str,
                threads: int, *, lobes=None, precision: str = "float64") -> ExitRelighter | None:
    """The exit-form engine a :class:`prtkit.relight.Relighter` should run, or None (incident form).

    ``glossy_form=None`` picks the exit form when the bundle carries a compressed exit form for
    ``brdf`` and the compressed route is used without ``fixed_view``; ``"exit"`` insists (raw
    route: built from the raw transfer); ``"incident"`` declines.  Rows with their own lobes
    (``lobes``, :class:`prtkit.brdf.per_row.RowLobes`) relight in the incident form: the exit form
    folds one BRDF into every row (None declines, ``"exit"`` is refused).  ``precision`` is
    :class:`ExitRelighter`'s (``"float64"`` or ``"float32"``).
    """
    if glossy_form not in (None, "exit", "incident"):
        raise InputError(f"glossy_form must be None, 'exit' or 'incident', got {glossy_form!r}")
    if glossy_form == "incident":
        return None
    if lobes is not None:
        if glossy_form == "exit":
            raise InputError("this bundle's rows have their own glossy materials (roughness / metallic arrays); the "
                             "exit form folds one BRDF: use glossy_form='incident', or give a BRDF (e.g. brdf='ggx', "
                             "roughness=0.5) to relight every row with it")
        return None
    if glossy_form is None:
        info = stored_exit(bundle) if use_compressed else None
        if fixed_view or info is None:
            return None
        from ..brdf.model import resolve_brdf

        if not same_brdf(resolve_brdf({"brdf": info["brdf"]}), brdf):
            return None
    elif fixed_view:
        raise InputError("fixed_view collapses the incident form; use glossy_form='incident' (or None) with it")
    return ExitRelighter(bundle, brdf, bool(use_compressed), kernel, threads, precision)
