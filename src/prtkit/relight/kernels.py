"""Per-frame relighting kernels: compiled (numba; one thread, or two on large meshes) and numpy references.

Each kernel has a numpy reference with the same inputs and outputs; the tests check the two
agree, and :class:`prtkit.relight.Relighter` picks the compiled one unless told otherwise.

Compressed (CPCA) transfer of vertex p in cluster k is ``T_p = mean_k + sum_j w_pj B_kj``.  The
per-frame *cluster table* applies the lighting to the K (P+1) cluster vectors once, so a vertex
costs only P multiply-adds per value:

* diffuse: ``E[k, j, c] = A_c,kj . l_c``  (A_k0 = mean_k, A_kj = B_k,j-1), ``(K, P+1, 3)``
  (the compiled pass keeps it as ``Ec (K, 3, P+1)``: one contiguous record per cluster);
  ``T_p,c . l_c = E[k,0,c] + sum_j w_pj E[k,j,c]``;
* glossy: ``U[k, j, c, :] = A_c,kj @ l_c`` (transferred radiance of the cluster vectors),
  ``(K, P+1, 3, n2)``; ``L_p,c = U[k,0,c] + sum_j w_pj U[k,j,c]``, then the response dots.

The diffuse frame visits the vertices cluster by cluster (:class:`StreamingWeights` sorts them
once): a cluster's table record (55 KB for all K = 256, P = 8) stays in registers while its
vertices' component-major float32 (or float16) weights stream through a vectorised loop, and a
second pass writes the channel-major sums back to vertex order.  Measured on the bunny (34,900
vertices, K = 256, P = 8, one thread, CPU time at load ~1): 0.05 ms for the sums (three channels
in one pass) + 0.07 ms for the write-back, against 0.30 ms for the earlier vertex-order loop
(scalar: a per-vertex table gather does not vectorise).  The glossy pass still walks vertices in storage order (its table, 1.4 MB at order
5, is too large for the register trick).  Large meshes split the work over two threads
(disjoint rows or clusters: bit-identical output).

Weights are held in one of :data:`WEIGHT_ENCODINGS` (float32, float16, snorm16, snorm8: the glTF
export's encodings); an snorm weight's per-(cluster, component) decode factor multiplies the
cluster table once per frame, so the per-vertex loop only converts an integer.  A vertex-order
pass vectorised *across* rows (a uint8 cluster id per row, its table record gathered) measured
2-3 x slower than this cluster-ordered pass at 1M rows; vectorised *within* each row instead
(:mod:`prtkit.relight.row_order`, P = 8) it is faster at every size measured (the bunny's 35K
rows to 1M, where the cluster order's scatter also leaves the cache): :class:`StreamingWeights`
``layout="rows"`` keeps the weights in row order for it, the Relighter's choice for P = 8 from
:data:`ROW_LAYOUT_MIN_VERTICES` rows (other P: cluster order).  Frames write into a caller's float32 or float64
``out`` when given (:func:`check_out`).  An albedo constant over each cluster multiplies the
table instead of being streamed per vertex (any encoding).

Raw transfer is relit from a component-major copy ``(C, n2, V)`` (:func:`diffuse_raw_cm_frame`:
vectorised across rows, blocks of :data:`RAW_BLOCK`); the cluster table is that same kernel run on
the K (P+1) cluster vectors (:func:`cluster_table`).  :func:`stream_bound` is the memory-traffic
floor of a frame: one pass reading the frame's own arrays and writing its output.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ..parallel import helper_pool as _thread_pool
from .kernel_rows import split_rows, store_glossy  # noqa: F401  (shared with exit_transfer, glossy_rgb)
from .row_order import (aligned_table, aligned_table32, diffuse_rows8, diffuse_rows8_f32, fill_row_table,
                        fill_row_table32)

# ---------------------------------------------------------------------------- cluster tables


def cluster_vectors(bundle, dtype=np.float64, prefix: str = "cpca_") -> np.ndarray:
    """Stacked CPCA mean and basis, channel-major float64 for per-channel BLAS products.

    Returns ``A (C, K, P+1, n2)`` for diffuse bundles, ``(C, K, P+1, n2, n2)`` for glossy ones, with
    ``A[c, k, 0]`` the mean and ``A[c, k, j]`` the j-th basis vector of cluster k, channel c.
    ``prefix`` ``"bounce_"`` stacks the bounce part of a sun-split compression instead.
    """
    a = bundle.arrays
    K, D = a[prefix + "mean"].shape
    P = a[prefix + "weights"].shape[1]
    A = np.empty((K, P + 1, D), dtype=dtype)
    A[:, 0] = a[prefix + "mean"]
    A[:, 1:] = a[prefix + "basis"]
    C, n2 = bundle.channels, bundle.n_coeffs
    tail = (n2,) if bundle.kind == "diffuse" else (n2, n2)
    A = A.reshape((K, P + 1, C) + tail)
    return np.ascontiguousarray(np.moveaxis(A, 2, 0))


def diffuse_table(A: np.ndarray, l: np.ndarray) -> np.ndarray:
    """``A (C, K, P+1, n2)``, ``l (n2, 3)`` -> ``E (K, P+1, 3)`` float64 (C = 1 shared by RGB)."""
    C, K, J, n2 = A.shape
    if C == 1:
        return (A.reshape(K * J, n2) @ l).reshape(K, J, 3)
    E = np.empty((K, J, 3))
    for c in range(3):
        E[:, :, c] = (A[c].reshape(K * J, n2) @ l[:, c]).reshape(K, J)
    return E


def glossy_table(A: np.ndarray, l: np.ndarray) -> np.ndarray:
    """``A (C, K, P+1, n2, n2)``, ``l (n2, 3)`` -> ``U (K, P+1, 3, n2)`` float64, C-contiguous."""
    C, K, J, n2, _ = A.shape
    U = np.empty((K, J, 3, n2))
    if C == 1:
        U[:] = (A.reshape(K * J * n2, n2) @ l).reshape(K, J, n2, 3).transpose(0, 1, 3, 2)
    else:
        for c in range(3):
            U[:, :, c, :] = (A[c].reshape(K * J * n2, n2) @ l[:, c]).reshape(K, J, n2)
    return U


@njit(cache=True, nogil=True, boundscheck=False, fastmath={"contract", "reassoc"})
def _glossy_table_kernel(A, lt, U):
    # U[k, j, c, i] = sum_q A[c or 0, k, j, i, q] lt[c, q]: float32 cluster matrices times float64
    # lighting, float64 sums (fixed compiled order: deterministic); no BLAS threads involved.
    C, K, J, n2, _ = A.shape
    for k in range(K):
        for j in range(J):
            for c in range(3):
                cc = c if C == 3 else 0
                for i in range(n2):
                    acc = 0.0
                    for q in range(n2):
                        acc += np.float64(A[cc, k, j, i, q]) * lt[c, q]
                    U[k, j, c, i] = acc


def glossy_table_numba(A32: np.ndarray, l: np.ndarray) -> np.ndarray:
    """Compiled :func:`glossy_table` on the float32 cluster matrices ``A32 (C, K, P+1, n2, n2)``."""
    C, K, J, n2, _ = A32.shape
    U = np.empty((K, J, 3, n2))
    _glossy_table_kernel(A32, np.ascontiguousarray(l.T), U)
    return U


# ---------------------------------------------------------------------------- diffuse CPCA
#: Glossy frames do ~30x more work per vertex (P multiply-adds of 3 n2-vectors, then the response
#: dots), so the second thread pays from far fewer vertices.
GLOSSY_PARALLEL_MIN_VERTICES = 16_384
#: Rows from which a P = 8 diffuse CPCA Relighter holds its weights in row order (the row-order
#: frame, :mod:`prtkit.relight.row_order`) instead of cluster order: every P = 8 bundle.  First
#: measured at 992,608 rows (K = 256, albedo per row, two threads, load 1.4-1.9), cluster order ->
#: row order: float32 weights 10.3 -> 8.7 ms (float64 out), float16 13.1 -> 8.9, snorm16 11.9 ->
#: 9.2, snorm8 10.5 -> 8.3 ms; the threshold was then 200,000 rows.  Since the row kernel takes
#: rows in pairs in 2-lane vectors and the table is written straight into its records, it is
#: faster at the bunny's 34,900 rows too (one thread, CPU time, interleaved best of 9, shared
#: machine at load 13-17), cluster order -> row order: grey float32 weights 0.45 -> 0.33 ms
#: (float64 out), 0.47 -> 0.35 ms (float32 out); RGB 0.48 -> 0.37 and 0.50 -> 0.38 ms; float16
#: weights (before the table change) grey 0.85 -> 0.39, RGB 0.77 -> 0.45 ms.
ROW_LAYOUT_MIN_VERTICES = 0
#: Vertex count from which a diffuse CPCA frame is split over two threads (each runs a nogil
#: compiled kernel on half of the vertices).  Below it the thread hand-off costs more than it
#: saves; measured on the 2-core benchmark machine (benchmarks/bench_relight.py, "threads").
PARALLEL_MIN_VERTICES = 200_000


def frame_threads(n_vertices: int, threads: int | None, kind: str = "diffuse") -> int:
    """Threads a frame over ``n_vertices`` uses: ``threads`` if given (1 or 2), else 2 from
    :data:`PARALLEL_MIN_VERTICES` (diffuse) or :data:`GLOSSY_PARALLEL_MIN_VERTICES` (glossy)
    vertices on a machine with at least two cores, else 1."""
    if threads is not None:
        return 2 if threads >= 2 else 1
    import os

    limit = GLOSSY_PARALLEL_MIN_VERTICES if kind == "glossy" else PARALLEL_MIN_VERTICES
    return 2 if n_vertices >= limit and (os.cpu_count() or 1) >= 2 else 1


# ---------------------------------------------------------------------------- diffuse CPCA frame
# Layout (StreamingWeights): vertices sorted by cluster, so each cluster's vertices are one
# contiguous range [starts[k], starts[k+1]) over which its table record is a set of constants,
# and weights stored component-major (P, V), so the loop over a cluster's vertices reads P
# contiguous float32 rows and vectorises (float64 lanes).  Every row is taken as a slice view
# ``W[j, s:e]`` indexed from 0: a loop over ``range(s, e)`` with s read from memory keeps numba's
# negative-index wrap-around in the loop and LLVM then does not vectorise it (why an earlier
# sorted layout measured slower than storage order).  Each cluster's three channels are summed
# into a small scratch block and written back to vertex order right away (scalar stores).

_FM = {"contract", "reassoc"}


@njit(cache=True, nogil=True, boundscheck=False, fastmath=_FM)
def _sums8(o, W, s, e, Ec, k, c):
    # o[i] = Ec[k, c, 0] + sum_{j < 8} W[j, s + i] Ec[k, c, j + 1]  (float64 sums of float32 weights)
    w0 = W[0, s:e]; w1 = W[1, s:e]; w2 = W[2, s:e]; w3 = W[3, s:e]
    w4 = W[4, s:e]; w5 = W[5, s:e]; w6 = W[6, s:e]; w7 = W[7, s:e]
    e0 = Ec[k, c, 0]; e1 = Ec[k, c, 1]; e2 = Ec[k, c, 2]; e3 = Ec[k, c, 3]; e4 = Ec[k, c, 4]
    e5 = Ec[k, c, 5]; e6 = Ec[k, c, 6]; e7 = Ec[k, c, 7]; e8 = Ec[k, c, 8]
    for i in range(e - s):
        o[i] = (e0 + np.float64(w0[i]) * e1 + np.float64(w1[i]) * e2 + np.float64(w2[i]) * e3
                + np.float64(w3[i]) * e4 + np.float64(w4[i]) * e5 + np.float64(w5[i]) * e6
                + np.float64(w6[i]) * e7 + np.float64(w7[i]) * e8)


@njit(cache=True, nogil=True, boundscheck=False, fastmath=_FM)
def _add4(o, W, j, s, e, Ec, k, c):
    # o[i] += components j..j+3
    w0 = W[j, s:e]; w1 = W[j + 1, s:e]; w2 = W[j + 2, s:e]; w3 = W[j + 3, s:e]
    e1 = Ec[k, c, j + 1]; e2 = Ec[k, c, j + 2]; e3 = Ec[k, c, j + 3]; e4 = Ec[k, c, j + 4]
    for i in range(e - s):
        o[i] += np.float64(w0[i]) * e1 + np.float64(w1[i]) * e2 + np.float64(w2[i]) * e3 + np.float64(w3[i]) * e4


@njit(cache=True, nogil=True, boundscheck=False, fastmath=_FM)
def _add1(o, W, j, s, e, Ec, k, c):
    # o[i] += component j
    w0 = W[j, s:e]
    e1 = Ec[k, c, j + 1]
    for i in range(e - s):
        o[i] += np.float64(w0[i]) * e1


@njit(cache=True, nogil=True, boundscheck=False, fastmath=_FM)
def _cluster_sums(o, W, s, e, Ec, k, c, P):
    # o[i] = Ec[k, c, 0] + sum_j W[j, s + i] Ec[k, c, j + 1] for the e - s vertices of cluster
    # k: one pass over o for P = 8, blocks of 4 and single components for other P.  Each
    # block is its own function with one loop (measured: the loops vectorise only that way).
    if P >= 8:
        _sums8(o, W, s, e, Ec, k, c)
        j = 8
    else:
        e0 = Ec[k, c, 0]
        for i in range(o.shape[0]):
            o[i] = e0
        j = 0
    _add_components(o, W, s, e, Ec, k, c, P, j)


@njit(cache=True, nogil=True, boundscheck=False, fastmath=_FM)
def _add_components(o, W, s, e, Ec, k, c, P, j):
    # o[i] += components j..P-1, in blocks of 4 then one at a time
    while j + 4 <= P:
        _add4(o, W, j, s, e, Ec, k, c)
        j += 4
    while j < P:
        _add1(o, W, j, s, e, Ec, k, c)
        j += 1


@njit(cache=True, nogil=True, boundscheck=False, fastmath=_FM)
def _sums8_rgb(sc, W, s, e, Ec, k):
    # The three channels of _sums8 in one pass: each vertex's first 8 weights are read once for
    # all three (a cluster's 27 table values stay in registers); 1.6 x faster than three passes.
    n = e - s
    w0 = W[0, s:e]; w1 = W[1, s:e]; w2 = W[2, s:e]; w3 = W[3, s:e]
    w4 = W[4, s:e]; w5 = W[5, s:e]; w6 = W[6, s:e]; w7 = W[7, s:e]
    o0 = sc[0, :n]; o1 = sc[1, :n]; o2 = sc[2, :n]
    a0 = Ec[k, 0, 0]; a1 = Ec[k, 0, 1]; a2 = Ec[k, 0, 2]; a3 = Ec[k, 0, 3]; a4 = Ec[k, 0, 4]
    a5 = Ec[k, 0, 5]; a6 = Ec[k, 0, 6]; a7 = Ec[k, 0, 7]; a8 = Ec[k, 0, 8]
    b0 = Ec[k, 1, 0]; b1 = Ec[k, 1, 1]; b2 = Ec[k, 1, 2]; b3 = Ec[k, 1, 3]; b4 = Ec[k, 1, 4]
    b5 = Ec[k, 1, 5]; b6 = Ec[k, 1, 6]; b7 = Ec[k, 1, 7]; b8 = Ec[k, 1, 8]
    c0 = Ec[k, 2, 0]; c1 = Ec[k, 2, 1]; c2 = Ec[k, 2, 2]; c3 = Ec[k, 2, 3]; c4 = Ec[k, 2, 4]
    c5 = Ec[k, 2, 5]; c6 = Ec[k, 2, 6]; c7 = Ec[k, 2, 7]; c8 = Ec[k, 2, 8]
    for i in range(n):
        x0 = np.float64(w0[i]); x1 = np.float64(w1[i]); x2 = np.float64(w2[i]); x3 = np.float64(w3[i])
        x4 = np.float64(w4[i]); x5 = np.float64(w5[i]); x6 = np.float64(w6[i]); x7 = np.float64(w7[i])
        o0[i] = a0 + x0 * a1 + x1 * a2 + x2 * a3 + x3 * a4 + x4 * a5 + x5 * a6 + x6 * a7 + x7 * a8
        o1[i] = b0 + x0 * b1 + x1 * b2 + x2 * b3 + x3 * b4 + x4 * b5 + x5 * b6 + x6 * b7 + x7 * b8
        o2[i] = c0 + x0 * c1 + x1 * c2 + x2 * c3 + x3 * c4 + x4 * c5 + x5 * c6 + x6 * c7 + x7 * c8


@njit(cache=True, nogil=True, boundscheck=False, fastmath=_FM)
def _cluster_channels(sc, W, s, e, Ec, k, P):
    # sc[c, :e-s] = cluster k's sums for the three channels (see _cluster_sums)
    n = e - s
    if P >= 8:
        _sums8_rgb(sc, W, s, e, Ec, k)
        if P > 8:
            for c in range(3):
                _add_components(sc[c, :n], W, s, e, Ec, k, c, P, 8)
    else:
        for c in range(3):
            _cluster_sums(sc[c, :n], W, s, e, Ec, k, c, P)


@njit(cache=True, nogil=True, boundscheck=False)
def _write_cluster(sc, n, order, s, albT, use_albedo, out):
    # out[order[s + i], c] = sc[c, i] (times the cluster-ordered albedo): back to vertex order.
    for i in range(n):
        v = order[s + i]
        if use_albedo:
            out[v, 0] = sc[0, i] * albT[0, s + i]
            out[v, 1] = sc[1, i] * albT[1, s + i]
            out[v, 2] = sc[2, i] * albT[2, s + i]
        else:
            out[v, 0] = sc[0, i]
            out[v, 1] = sc[1, i]
            out[v, 2] = sc[2, i]


@njit(cache=True, nogil=True, boundscheck=False)
def _widest(starts, k0, k1):
    w = 0
    for k in range(k0, k1):
        w = max(w, starts[k + 1] - starts[k])
    return w


@njit(cache=True, nogil=True, boundscheck=False, fastmath=_FM)
def _diffuse_clusters_f32(starts, W, order, Ec, albT, use_albedo, out, k0, k1):
    # Clusters k0..k1-1: the three channels' sums into an L1-sized scratch, then written back.
    P = W.shape[0]
    sc = np.empty((3, _widest(starts, k0, k1)))
    for k in range(k0, k1):
        s = starts[k]
        e = starts[k + 1]
        _cluster_channels(sc, W, s, e, Ec, k, P)
        _write_cluster(sc, e - s, order, s, albT, use_albedo, out)


@njit(cache=True, nogil=True, boundscheck=False, fastmath=_FM)
def _widen_half(bits, s, n, u, f, scale):
    # binary16 -> binary32 exactly: exponent and mantissa shifted into place (bits 14..0 ->
    # 27..13), sign to bit 31, then scaled by 2^112 (= 2^(127 - 15), the exponent-bias
    # difference); this maps float16 subnormals and zero exactly too.  No inf/nan occurs:
    # weights are checked finite and within range when stored.
    for j in range(bits.shape[0]):
        src = bits[j, s:s + n]
        dst = u[j, :n]
        for i in range(n):
            h = np.uint32(src[i])
            dst[i] = ((h & np.uint32(0x7FFF)) << np.uint32(13)) | ((h & np.uint32(0x8000)) << np.uint32(16))
        fd = f[j, :n]
        for i in range(n):
            fd[i] = fd[i] * scale


@njit(cache=True, nogil=True, boundscheck=False, fastmath=_FM)
def _diffuse_clusters_f16(starts, bits, order, Ec, albT, use_albedo, out, k0, k1):
    # As _diffuse_clusters_f32 with float16 weights (uint16 bit patterns), each cluster's
    # weights widened to float32 in a scratch block first (_widen_half).
    P = bits.shape[0]
    widest = _widest(starts, k0, k1)
    sc = np.empty((3, widest))
    u = np.empty((P, widest), np.uint32)
    f = u.view(np.float32)
    scale = np.float32(2.0 ** 112)
    for k in range(k0, k1):
        s = starts[k]
        n = starts[k + 1] - s
        _widen_half(bits, s, n, u, f, scale)
        _cluster_channels(sc, f, 0, n, Ec, k, P)
        _write_cluster(sc, n, order, s, albT, use_albedo, out)


@njit(cache=True, nogil=True, boundscheck=False)
def _half_to_float64(h, pow2):
    # IEEE 754 binary16 -> float64 without float16 support in numba: value = (-1)^s (m + 1024 [e > 0])
    # 2^(e - 25) for exponent field e in 1..30 (normal) and m 2^-24 for e = 0 (subnormal); pow2
    # holds those 32 powers.  e = 31 (inf/nan) never occurs: weights are checked finite and
    # within float16 range before conversion.  (The scalar reference of the widening above.)
    hi = np.int32(h)
    e = (hi >> 10) & 31
    m = hi & 1023
    if e > 0:
        m += 1024
    v = np.float64(m) * pow2[e]
    return -v if hi & 0x8000 else v


#: 2^(e - 25) for e = 1..30 and 2^-24 for e = 0: see :func:`_half_to_float64`.
HALF_POW2 = np.array([2.0 ** -24] + [2.0 ** (e - 25) for e in range(1, 32)])


@njit(cache=True, nogil=True, fastmath={"contract", "reassoc"})
def _diffuse_table_numba(A, lt, Ec):
    # Ec[k, c, j] = sum_i A[c or 0, k, j, i] lt[c, i] (lt = l^T, contiguous): float32 cluster
    # vectors times float64 lighting, accumulated in float64 (each product is exact in float64).
    # Reassociation lets LLVM vectorise the n2-long sums; the order is fixed at compile time,
    # so output is deterministic.
    C, K, J, n2 = A.shape
    for k in range(K):
        for c in range(3):
            cc = c if C == 3 else 0
            for j in range(J):
                acc = 0.0
                for i in range(n2):
                    acc += np.float64(A[cc, k, j, i]) * lt[c, i]
                Ec[k, c, j] = acc


def table_rows(A32: np.ndarray) -> np.ndarray:
    """The cluster vectors ``A32 (C, K, P+1, n2)`` as component-major raw rows ``(C, n2, K (P+1))``
    float32 (:func:`component_major`), for :func:`cluster_table`; built once per Relighter."""
    C, K, J, n2 = A32.shape
    return np.ascontiguousarray(A32.reshape(C, K * J, n2).transpose(0, 2, 1), dtype=np.float32)


def cluster_table(A32: np.ndarray, l: np.ndarray, rows: np.ndarray | None = None) -> np.ndarray:
    """Diffuse cluster table of the compiled frame: ``A32 (C, K, P+1, n2)`` float32, ``l (n2, 3)``
    -> ``Ec (K, 3, P+1)`` float64 (``Ec[k, c, j] = A[c or 0, k, j] . l[:, c]``, float64 sums).

    With ``rows`` (:func:`table_rows` of ``A32``) the K (P+1) cluster vectors are relit as a
    component-major raw frame (:func:`diffuse_raw_cm_frame`): 2 x faster than one dot product per
    (k, c, j) (measured 0.037 ms against 0.078 ms for K = 256, P = 8, order 5, grey, one thread,
    CPU time); the same values to float64 summation order.
    """
    C, K, J, n2 = A32.shape
    if rows is None:
        Ec = np.empty((K, 3, J))
        _diffuse_table_numba(A32, np.ascontiguousarray(l.T), Ec)
        return Ec
    E = np.empty((K * J, 3))
    diffuse_raw_cm_frame(rows, l, out=E)
    return np.ascontiguousarray(E.reshape(K, J, 3).transpose(0, 2, 1))


_ONE_ALBEDO = np.ones((1, 3), np.float32)
_ONE_ALBEDO_T = np.ones((3, 1), np.float32)


#: In-memory encodings of CPCA weights: name -> (bytes per weight, integer range Q or None for
#: floats); the same encodings as the glTF export (``prtkit export --weights``).
WEIGHT_ENCODINGS = {"float32": (4, None), "float16": (2, None), "snorm16": (2, 32767), "snorm8": (1, 127)}


class StreamingWeights:
    """CPCA per-vertex data laid out for a streaming frame: vertices sorted by cluster, weights
    component-major in one of :data:`WEIGHT_ENCODINGS`.

    Parameters
    ----------
    cluster : (V,) int array;  weights : (V, P) float array
    layout : {"clusters", "rows"}
        ``"clusters"``: weights component-major in cluster order (the cluster-ordered frame);
        ``"rows"`` (P = 8 only): weights ``(V, 8)`` in row order and a per-row cluster id, for the
        row-order frame (:mod:`prtkit.relight.row_order`).  One layout is kept, not both.
    dtype : {"float32", "float16", "snorm16", "snorm8"}
        float16 rounds each weight to 11 significant bits (relative error <= 2^-11); weights
        beyond float16's range (65504) raise InputError.  snormN stores ``q = rint(w / s_kj Q)``
        (Q = 32767 or 127) with ``s_kj = max |w_pj|`` over the vertices of cluster k (as the
        export does), so ``|w - q s_kj / Q| <= s_kj / 2Q``; the decode factor ``s_kj / Q`` is
        folded into the per-frame cluster table, so an integer weight costs one conversion.

    Attributes
    ----------
    cluster : (V,) int32
        Cluster of each vertex, in vertex order (as stored in the bundle).
    order : (V,) int32
        Vertices sorted by cluster (stable): cluster k owns ``order[starts[k]:starts[k+1]]``.
    starts : (K+1,) int64
        Cluster boundaries in ``order``; K = ``cluster.max() + 1``.
    weights : (P, V) float32, uint16 (float16 bits), int16 or int8
        ``weights[j, i]`` is stored component j of vertex ``order[i]`` (layout "clusters"); layout
        "rows": ``(V, 8)``, ``weights[p, j]`` component j of vertex p.
    ids : (V,) uint8 (K <= 256) or int32, or None
        Layout "rows": the cluster of each vertex as the row-order frame reads it.
    decode : (K, P) float64 or None
        snorm: the factor ``s_kj / Q`` turning a stored integer into the weight; None for floats.
    bound : (K, P) float64
        Largest absolute error of a stored weight (0 for float32).
    dtype : str
    nbytes : int
        Bytes a frame streams per call (order + weights + cluster boundaries; "rows": ids + weights).
    """

    def __init__(self, cluster, weights, dtype: str = "float32", layout: str = "clusters"):
        from ..errors import InputError

        if layout not in ("clusters", "rows"):
            raise InputError(f"weights layout must be 'clusters' or 'rows', got {layout!r}")
        if dtype not in WEIGHT_ENCODINGS:
            raise InputError(f"weights dtype must be one of {', '.join(WEIGHT_ENCODINGS)}, got {dtype!r}")
        self.dtype = dtype
        self.cluster = np.ascontiguousarray(cluster, dtype=np.int32)
        w = np.asarray(weights)
        if w.ndim != 2 or w.shape[0] != self.cluster.shape[0]:
            raise InputError(f"weights must have shape (V, P) with V = {self.cluster.shape[0]}, got {w.shape}")
        if dtype == "float16" and w.size and float(np.abs(w).max()) > float(np.finfo(np.float16).max):
            raise InputError("CPCA weights exceed the float16 range (65504); use weights='float32' or 'snorm16'")
        K = int(self.cluster.max()) + 1 if self.cluster.size else 0
        self.order = np.argsort(self.cluster, kind="stable").astype(np.int32)
        self.starts = np.zeros(K + 1, np.int64)
        np.cumsum(np.bincount(self.cluster, minlength=K), out=self.starts[1:])
        ws = np.ascontiguousarray(w[self.order].T)                     # (P, V), cluster order
        self.decode = None
        amax = np.zeros((K, w.shape[1]))
        if w.size:
            np.maximum.at(amax, self.cluster, np.abs(w.astype(np.float64)))
        self.bound = np.zeros_like(amax)
        Q = WEIGHT_ENCODINGS[dtype][1]
        if dtype == "float16":
            self.weights = ws.astype(np.float16).view(np.uint16)
            self.bound = amax * 2.0 ** -11
        elif Q is not None:
            # the export's scale: float32 s_kj = max |w|, 1 for an all-zero component
            s = np.where(amax > 0, amax, 1.0).astype(np.float32).astype(np.float64)
            srow = s[self.cluster[self.order]].T                       # (P, V), cluster order
            q = np.clip(np.rint(ws.astype(np.float64) / srow * Q), -Q, Q)
            self.weights = np.ascontiguousarray(q.astype(np.int16 if Q == 32767 else np.int8))
            self.decode = s / Q
            self.bound = s / (2 * Q)
        else:
            self.weights = ws.astype(np.float32)
        self.layout = layout
        self.ids = None
        if layout == "rows":
            if w.shape[1] != 8:
                raise InputError(f"the row-order weights layout needs P = 8 components, got {w.shape[1]}")
            rows = np.empty((w.shape[0], 8), self.weights.dtype)       # back to row order, (V, 8)
            rows[self.order] = self.weights.T
            self.weights = rows
            self.ids = self.cluster.astype(np.uint8 if K <= 256 else np.int32)
        self._albedo = None
        self.nbytes = int((self.ids.nbytes if layout == "rows" else self.order.nbytes + self.starts.nbytes)
                          + self.weights.nbytes)

    def as_float64(self) -> np.ndarray:
        """``(V, P)`` float64 values of the stored weights in vertex order (what the kernels multiply by)."""
        w = self.weights.view(np.float16) if self.dtype == "float16" else self.weights
        if self.layout == "rows":
            out = w.astype(np.float64)
        else:
            out = np.empty((w.shape[1], w.shape[0]))
            out[self.order] = w.T.astype(np.float64)
        if self.decode is not None:
            out *= self.decode[self.cluster]
        return out

    def sorted_albedo(self, albedo) -> np.ndarray:
        """``(3, V)`` albedo in cluster order, cached for the last array passed (the Relighter
        passes the same one every frame)."""
        if self._albedo is None or self._albedo[0] is not albedo:
            a = np.asarray(albedo)
            self._albedo = (albedo, np.ascontiguousarray(np.broadcast_to(a, (self.order.shape[0], 3))[self.order].T),
                            None)
        return self._albedo[1]

    def cluster_albedo(self, albedo) -> np.ndarray | None:
        """``(K, 3)`` float64 albedo of each cluster when every cluster's vertices share one albedo
        (one material, a uniform bake), else None; cached with :meth:`sorted_albedo`.  Then a
        frame can multiply the cluster table by it instead of reading a per-vertex albedo."""
        albT = self.sorted_albedo(albedo)
        if self._albedo[2] is None:
            s, e = self.starts[:-1], self.starts[1:]
            full = s < e
            ok = True
            first = np.zeros((s.shape[0], 3))
            if albT.shape[1]:
                first[full] = albT[:, s[full]].T
                per_vertex = np.repeat(first[full], (e - s)[full], axis=0)           # cluster order
                ok = bool(np.array_equal(per_vertex, albT.T.astype(np.float64)))
            self._albedo = (self._albedo[0], albT, first if ok else False)
        return self._albedo[2] if self._albedo[2] is not False else None


def _cluster_split(starts: np.ndarray) -> int:
    """The cluster index that splits the vertices closest to half (for the second thread)."""
    V = int(starts[-1])
    return int(np.clip(np.searchsorted(starts, V // 2), 1, max(1, starts.shape[0] - 2)))


def diffuse_frame(A32, l, stream: StreamingWeights, albedo=None, *, threads: int = 1, out=None,
                  rows=None, precision: str = "float64") -> np.ndarray:
    """One compiled diffuse CPCA frame: cluster table then per-vertex accumulation, ``(V, 3)``.

    Parameters
    ----------
    A32 : (C, K, P+1, n2) float32
        The bundle's own float32 mean and basis, channel-major (:func:`cluster_vectors`).
    l : (n2, 3) float64 lighting
    stream : StreamingWeights
        Cluster order and weights (any of :data:`WEIGHT_ENCODINGS`).  Layout "rows": one pass
        over the rows in their own order (:func:`prtkit.relight.row_order.diffuse_rows8`; the
        albedo read in row order, the two threads split the rows in halves).
    albedo : (V, 3) float32 or float64, optional
        Multiplied in when given (exit radiance); else the irradiance-like ``T_p . l``.  Pass
        the same array every frame: its cluster-order copy is cached on ``stream``; an albedo
        constant over each cluster multiplies the table instead (float64 rounding apart, the same).
    threads : 1 or 2
        Split the clusters into two halves of about V/2 vertices, one per thread (disjoint
        rows: same bits either way).
    out : (V, 3) float64 or float32, optional
        Written in place and returned (the float64 sums rounded once); else a new float64 array.
    rows : (C, n2, K (P+1)) float32, optional
        :func:`table_rows` of ``A32``, kept by the caller: the faster cluster table.
    precision : {"float64", "float32"}
        ``"float32"`` (opt-in; layout "rows" and a float32 ``out`` only): the row pass in single
        precision (:func:`prtkit.relight.row_order.diffuse_rows8_f32`: the same float64 table
        rounded once to float32, 4-lane float32 sums), within ``7 u |a| sum_j |w_j E_j|``
        (u = 2^-24; 8 u with a float64 albedo) of the float64 frame's float32 output.

    The table and the per-vertex sums are accumulated in float64, so the result equals
    :func:`diffuse_table` + :func:`diffuse_cpca` (numpy) on the same stored values up to
    summation order.  snorm weights: the decode factors multiply the table (``Ec[k, c, j+1] s_kj / Q``).
    """
    if precision != "float64":
        from ..errors import InputError

        if precision != "float32":
            raise InputError(f"precision must be 'float64' or 'float32', got {precision!r}")
        if stream.layout != "rows" or not (isinstance(out, np.ndarray) and out.dtype == np.float32
                                           and out.flags.c_contiguous):
            raise InputError("precision='float32' needs the row-order weights layout (P = 8) and a C-contiguous "
                             "float32 out")
    if stream.layout == "rows":
        return _row_order_frame(A32, l, stream, albedo, threads, out, rows, precision == "float32")
    Ec = cluster_table(A32, l, rows)
    if stream.decode is not None:
        Ec[:, :, 1:] *= stream.decode[:, None, :]
    V = stream.order.shape[0]
    if out is None:
        out = np.empty((V, 3))
    if albedo is not None:
        # an albedo constant over each cluster (one material, a uniform bake) multiplies the
        # table instead of being read per vertex (12 bytes fewer per row, and no multiply in the
        # write-back; rounding differs from the per-vertex multiply by float64 rounding only)
        alb_k = stream.cluster_albedo(albedo)
        if alb_k is not None:
            Ec *= alb_k[:, :, None]
            albedo = None
    albT = stream.sorted_albedo(albedo) if albedo is not None else _ONE_ALBEDO_T
    kern = _diffuse_clusters_f16 if stream.dtype == "float16" else _diffuse_clusters_f32
    Ks = stream.starts.shape[0] - 1
    args = (stream.starts, stream.weights, stream.order, Ec, albT, albedo is not None, out)
    if threads < 2 or Ks < 2:
        kern(*args, 0, Ks)
    else:
        h = _cluster_split(stream.starts)
        fut = _thread_pool().submit(kern, *args, h, Ks)
        kern(*args, 0, h)
        fut.result()
    return out


_NO_FACTORS = np.zeros((0, 0))


def _row_order_frame(A32, l, stream: StreamingWeights, albedo, threads: int, out, rows,
                     single: bool = False) -> np.ndarray:
    """:func:`diffuse_frame` for layout "rows": the table written straight into the row-order
    records (:func:`prtkit.relight.row_order.fill_row_table`: relit cluster vectors, times the
    snorm decode factors, times a per-cluster albedo), then one pass over the rows.  ``single``
    (float32 ``out``, checked by the caller): that table rounded to float32
    (:func:`~prtkit.relight.row_order.fill_row_table32`) and the single-precision row pass."""
    K, J = A32.shape[1], A32.shape[2]
    if rows is not None:
        E = np.empty((K * J, 3))
        diffuse_raw_cm_frame(rows, l, out=E)                  # E[k J + j, c], the cluster vectors relit
    else:
        E = np.ascontiguousarray(cluster_table(A32, l).transpose(0, 2, 1)).reshape(K * J, 3)
    V = stream.ids.shape[0]
    if out is None:
        out = np.empty((V, 3))
    # an albedo constant over each cluster multiplies the table (as in the cluster order)
    alb_k = stream.cluster_albedo(albedo) if albedo is not None else None
    if alb_k is not None:
        albedo = None
    tab = aligned_table(K)
    fill_row_table(E, J, _NO_FACTORS if stream.decode is None else stream.decode,
                   _NO_FACTORS if alb_k is None else alb_k, tab)
    # the row kernel addresses albedo and out as C-contiguous (V, 3) float32 / float64 rows
    alb = _ONE_ALBEDO if albedo is None else np.asarray(albedo)
    if albedo is not None and (alb.shape != (V, 3) or alb.dtype not in (np.float32, np.float64)):
        alb = np.broadcast_to(alb, (V, 3)).astype(np.float64)
    alb = np.ascontiguousarray(alb)
    dst = out if out.flags.c_contiguous and out.dtype in (np.float32, np.float64) else np.empty((V, 3))
    if single:
        tab32 = aligned_table32(K)
        fill_row_table32(tab, tab32)
        split_rows(diffuse_rows8_f32, V, threads, stream.ids, stream.weights, tab32, alb, albedo is not None, dst)
    else:
        split_rows(diffuse_rows8, V, threads, stream.ids, stream.weights, tab, alb, albedo is not None, dst)
    if dst is not out:
        out[...] = dst
    return out


def check_out(out, n_rows: int) -> np.ndarray:
    """Validate a caller-supplied frame buffer: ``(n_rows, 3)`` float32 or float64, C-contiguous,
    writeable (one-line :class:`~prtkit.errors.InputError` otherwise)."""
    from ..errors import InputError

    if not isinstance(out, np.ndarray):
        raise InputError(f"out must be a numpy array of shape ({n_rows}, 3), got {type(out).__name__}")
    if out.shape != (n_rows, 3) or out.dtype not in (np.float32, np.float64):
        raise InputError(f"out must have shape ({n_rows}, 3) and dtype float32 or float64, "
                         f"got shape {out.shape} dtype {out.dtype}")
    if not out.flags.c_contiguous or not out.flags.writeable:
        raise InputError(f"out must be a C-contiguous, writeable array, e.g. np.empty(({n_rows}, 3), np.float32)")
    return out


@njit(cache=True, nogil=True, boundscheck=False)
def _stream_sum(words, start, stop):
    s = np.uint64(0)
    for i in range(start, stop):
        s += words[i]
    return s


def stream_once(words: np.ndarray, *, threads: int = 1) -> int:
    """Read ``words`` (1-D uint64 view of the per-vertex data) once with a compiled integer sum.

    The memory-bound reference a CPCA frame is compared with (benchmarks/bench_relight.py): an
    integer sum vectorises freely, so its time is the time to stream the bytes.
    """
    n = words.shape[0]
    if threads < 2:
        return int(_stream_sum(words, 0, n))
    h = n // 2
    fut = _thread_pool().submit(_stream_sum, words, h, n)
    return int(_stream_sum(words, 0, h)) + int(fut.result())


def diffuse_cpca(cluster, weights, E, albedo=None, *, kernel: str = "numba") -> np.ndarray:
    """Per-vertex ``T_p . l`` (times ``albedo`` if given) from the cluster table: ``(V, 3)`` float64.

    Parameters
    ----------
    cluster : (V,) int
    weights : (V, P) float32
    E : (K, P+1, 3) float64
        Cluster table of :func:`diffuse_table`.
    albedo : (V, 3) float, optional
        Multiplied in (exit radiance) when given; otherwise the irradiance-like ``T_p . l``.
    kernel : {"numba", "numpy"}
        ``"numpy"`` is the reference (gather then einsum); ``"numba"`` the compiled pass.
    """
    V = cluster.shape[0]
    if kernel == "numpy":
        Ek = E[np.asarray(cluster, dtype=np.int64)]
        out = Ek[:, 0, :] + np.einsum("vp,vpc->vc", weights.astype(np.float64), Ek[:, 1:, :])
        return out if albedo is None else albedo * out
    E = np.asarray(E, dtype=np.float64)
    stream = StreamingWeights(cluster, weights, "float32")
    out = np.empty((V, 3))
    albT = stream.sorted_albedo(albedo) if albedo is not None else np.ones((3, 1), np.float32)
    _diffuse_clusters_f32(stream.starts, stream.weights, stream.order, np.ascontiguousarray(E.transpose(0, 2, 1)),
                          albT, albedo is not None, out, 0, stream.starts.shape[0] - 1)
    return out


# ---------------------------------------------------------------------------- glossy CPCA
@njit(cache=True, nogil=True)
def _glossy_cpca_numba(cluster, weights, U, dvec, has_diffuse, svec, mix, albedo, fused, out_a, out_b, start, stop):
    # U (K, P+1, 3*n2): the three channels' vectors of a cluster row are contiguous, so the
    # accumulation of L_p is one 3*n2-long multiply-add per component (vectorised by LLVM).
    # The response dots then run as 9 independent sums (3 channels x {diffuse, specular q=0,
    # specular q=1}) so that they are not bound by the latency of one long dependency chain.
    V, P = weights.shape
    T = U.shape[2]
    n2 = T // 3
    two = svec.shape[1] == 2
    buf = np.empty(T)
    for p in range(start, stop):
        k = cluster[p]
        for t in range(T):
            buf[t] = U[k, 0, t]
        for j in range(P):
            w = np.float64(weights[p, j])
            for t in range(T):
                buf[t] += w * U[k, j + 1, t]
        d0 = 0.0
        d1 = 0.0
        d2 = 0.0
        a0 = 0.0
        a1 = 0.0
        a2 = 0.0
        b0 = 0.0
        b1 = 0.0
        b2 = 0.0
        for i in range(n2):
            x0 = buf[i]
            x1 = buf[n2 + i]
            x2 = buf[2 * n2 + i]
            if has_diffuse:
                di = dvec[p, i]
                d0 += di * x0
                d1 += di * x1
                d2 += di * x2
            s = svec[p, 0, i]
            a0 += s * x0
            a1 += s * x1
            a2 += s * x2
            if two:
                s = svec[p, 1, i]
                b0 += s * x0
                b1 += s * x1
                b2 += s * x2
        sp0 = mix[0, 0] * a0
        sp1 = mix[0, 1] * a1
        sp2 = mix[0, 2] * a2
        if two:
            sp0 += mix[1, 0] * b0
            sp1 += mix[1, 1] * b1
            sp2 += mix[1, 2] * b2
        store_glossy(out_a, out_b, p, albedo, fused, d0, d1, d2, sp0, sp1, sp2)


def glossy_cpca(cluster, weights, U, response, albedo=None, *, kernel: str = "numba", threads: int = 1):
    """Glossy relighting from the cluster table.

    Parameters
    ----------
    cluster : (V,) int64;  weights : (V, P) float32
    U : (K, P+1, 3, n2) float64
        Cluster table of :func:`glossy_table`.
    response : prtkit.brdf.response.Response
        Response vectors for the current view.
    albedo : (V, 3) float64, optional
        When given, return the exit radiance ``albedo * irradiance + specular`` ``(V, 3)``;
        otherwise the pair ``(irradiance (V, 3), specular (V, 3))``.
    kernel : {"numba", "numpy"}
    threads : 1 or 2
        Compiled kernel: split the vertices over two threads (disjoint rows, same bits).
    """
    if kernel == "numba" and response.specular.shape[1] == 3:      # per-row coloured F0 (prtkit.relight.glossy_rgb)
        from .glossy_rgb import glossy_cpca_rgb

        return glossy_cpca_rgb(cluster, weights, U, response, albedo, threads=threads)
    if kernel == "numpy" or response.specular.shape[1] not in (1, 2):
        Uk = U[cluster]
        L = Uk[:, 0] + np.einsum("vp,vpcn->vcn", weights.astype(np.float64), Uk[:, 1:])
        irr, spec = response.apply(L)
        return (irr, spec) if albedo is None else albedo * irr + spec
    K, J, _, n2 = U.shape
    V = cluster.shape[0]
    has_d = response.diffuse is not None
    dvec = response.diffuse if has_d else np.zeros((1, n2))
    out_a = np.empty((V, 3))
    out_b = np.empty((V, 3)) if albedo is None else out_a
    split_rows(_glossy_cpca_numba, V, threads, cluster, weights, U.reshape(K, J, 3 * n2), dvec, has_d,
               response.specular, response.mix, albedo if albedo is not None else np.ones((1, 3)),
               albedo is not None, out_a, out_b)
    return (out_a, out_b) if albedo is None else out_a


# ---------------------------------------------------------------------------- raw transfer
@njit(cache=True, nogil=True, boundscheck=False, fastmath={"contract", "reassoc"})
def _diffuse_raw_rows(T, lt, albedo, use_albedo, out, start, stop):
    # out[p, c] = T[c, p, :] . lt[c, :] (RGB transfer): float32 transfer times float64 lighting,
    # summed in float64 (n2-long sums, vectorised by reassociation in a fixed order: deterministic).
    C, V, n2 = T.shape
    for p in range(start, stop):
        for c in range(3):
            a = 0.0
            for i in range(n2):
                a += np.float64(T[c, p, i]) * lt[c, i]
            if use_albedo:
                a *= albedo[p, c]
            out[p, c] = a


@njit(cache=True, nogil=True, boundscheck=False, fastmath={"contract", "reassoc"})
def _grey_raw_rows(T, lt, albedo, use_albedo, out, start, stop):
    # Grey transfer (C = 1) shared by the three channels: each row is read once for all three
    # dot products (the per-channel loop above read it three times and spent twice the time:
    # measured 41 ms against 20 ms at 1M rows, order 5, one thread).
    C, V, n2 = T.shape
    l0 = lt[0]
    l1 = lt[1]
    l2 = lt[2]
    for p in range(start, stop):
        row = T[0, p]
        a0 = 0.0
        a1 = 0.0
        a2 = 0.0
        for i in range(n2):
            x = np.float64(row[i])
            a0 += x * l0[i]
            a1 += x * l1[i]
            a2 += x * l2[i]
        if use_albedo:
            a0 *= albedo[p, 0]
            a1 *= albedo[p, 1]
            a2 *= albedo[p, 2]
        out[p, 0] = a0
        out[p, 1] = a1
        out[p, 2] = a2


def diffuse_raw_frame(T: np.ndarray, l: np.ndarray, albedo=None, *, threads: int = 1, out=None) -> np.ndarray:
    """Compiled raw relighting: ``T (C, V, n2)`` float32 channel-major -> ``(V, 3)`` float64.

    Products and sums in float64 (exact to float64 rounding for the stored float32 transfer);
    ``albedo (V, 3)`` multiplied in when given.  Streams the transfer once (grey transfer: each
    row read once for the three channels).  ``out (V, 3)`` float64 or float32: written in place
    and returned (the float64 sums rounded once).
    """
    V = T.shape[1]
    if out is None:
        out = np.empty((V, 3))
    alb = albedo if albedo is not None else np.ones((1, 3), np.float32)
    kern = _grey_raw_rows if T.shape[0] == 1 else _diffuse_raw_rows
    split_rows(kern, V, threads, T, np.ascontiguousarray(l.T), alb, albedo is not None, out)
    return out


# ---------------------------------------------------------------------------- raw transfer, component-major
# The Relighter's own copy of a raw diffuse transfer is held component-major, ``Tc (C, n2, V)``:
# coefficient i of every row is one contiguous float32 run, so a block of RAW_BLOCK rows is summed
# by vectorised loops across rows (float64 lanes), four coefficients per pass into a float64
# accumulator per channel that stays in L1/L2, instead of one n2-long horizontal sum per row and
# channel (the row-major kernels above).  Measured on the 2-core benchmark machine (one thread,
# CPU time): 34,900 x 25 grey rows 0.43 ms against 0.66 ms row-major and 0.50 ms for the
# single-precision BLAS product of the same matrix (benchmarks/bench_relight.py).  Passes of 8
# coefficients measured slower (register spills), blocks of 2048 rows fastest (256: 1.15 x).

#: Rows per block of the component-major raw frame; the two threads split the rows at a multiple
#: of it, so each row has the same place in its block (the same compiled summation) either way.
RAW_BLOCK = 2048


def component_major(T: np.ndarray) -> np.ndarray:
    """``T (V, C, n2)`` (the bundle's transfer) -> ``Tc (C, n2, V)`` float32, C-contiguous."""
    return np.ascontiguousarray(np.transpose(T, (1, 2, 0)), dtype=np.float32)


@njit(cache=True, nogil=True, boundscheck=False, fastmath=_FM)
def _cm_first3(a0, a1, a2, X, i, s, e, lt):
    # a_c[q] = X[i, s + q] lt[c, i] for the three channels (grey transfer: one read for three)
    x0 = X[i, s:e]
    l0 = lt[0, i]; l1 = lt[1, i]; l2 = lt[2, i]
    for q in range(e - s):
        x = np.float64(x0[q])
        a0[q] = x * l0
        a1[q] = x * l1
        a2[q] = x * l2


@njit(cache=True, nogil=True, boundscheck=False, fastmath=_FM)
def _cm_add4x3(a0, a1, a2, X, i, s, e, lt):
    # a_c[q] += sum_{m < 4} X[i + m, s + q] lt[c, i + m], three channels
    x0 = X[i, s:e]; x1 = X[i + 1, s:e]; x2 = X[i + 2, s:e]; x3 = X[i + 3, s:e]
    p0 = lt[0, i]; p1 = lt[0, i + 1]; p2 = lt[0, i + 2]; p3 = lt[0, i + 3]
    q0 = lt[1, i]; q1 = lt[1, i + 1]; q2 = lt[1, i + 2]; q3 = lt[1, i + 3]
    r0 = lt[2, i]; r1 = lt[2, i + 1]; r2 = lt[2, i + 2]; r3 = lt[2, i + 3]
    for q in range(e - s):
        y0 = np.float64(x0[q]); y1 = np.float64(x1[q]); y2 = np.float64(x2[q]); y3 = np.float64(x3[q])
        a0[q] += y0 * p0 + y1 * p1 + y2 * p2 + y3 * p3
        a1[q] += y0 * q0 + y1 * q1 + y2 * q2 + y3 * q3
        a2[q] += y0 * r0 + y1 * r1 + y2 * r2 + y3 * r3


@njit(cache=True, nogil=True, boundscheck=False, fastmath=_FM)
def _cm_add1x3(a0, a1, a2, X, i, s, e, lt):
    # a_c[q] += X[i, s + q] lt[c, i], three channels
    x0 = X[i, s:e]
    l0 = lt[0, i]; l1 = lt[1, i]; l2 = lt[2, i]
    for q in range(e - s):
        x = np.float64(x0[q])
        a0[q] += x * l0
        a1[q] += x * l1
        a2[q] += x * l2


@njit(cache=True, nogil=True, boundscheck=False, fastmath=_FM)
def _cm_first1(a, X, i, s, e, lc):
    # a[q] = X[i, s + q] lc[i]  (one channel of RGB transfer)
    x0 = X[i, s:e]
    l0 = lc[i]
    for q in range(e - s):
        a[q] = np.float64(x0[q]) * l0


@njit(cache=True, nogil=True, boundscheck=False, fastmath=_FM)
def _cm_add4x1(a, X, i, s, e, lc):
    # a[q] += sum_{m < 4} X[i + m, s + q] lc[i + m]
    x0 = X[i, s:e]; x1 = X[i + 1, s:e]; x2 = X[i + 2, s:e]; x3 = X[i + 3, s:e]
    p0 = lc[i]; p1 = lc[i + 1]; p2 = lc[i + 2]; p3 = lc[i + 3]
    for q in range(e - s):
        a[q] += (np.float64(x0[q]) * p0 + np.float64(x1[q]) * p1 + np.float64(x2[q]) * p2
                 + np.float64(x3[q]) * p3)


@njit(cache=True, nogil=True, boundscheck=False, fastmath=_FM)
def _cm_add1x1(a, X, i, s, e, lc):
    x0 = X[i, s:e]
    l0 = lc[i]
    for q in range(e - s):
        a[q] += np.float64(x0[q]) * l0


@njit(cache=True, nogil=True, boundscheck=False)
def _cm_store(a0, a1, a2, s, n, albedo, use_albedo, out):
    # out[s + q, c] = a_c[q] (times the albedo), rounded once to out's dtype
    if use_albedo:
        for q in range(n):
            p = s + q
            out[p, 0] = a0[q] * albedo[p, 0]
            out[p, 1] = a1[q] * albedo[p, 1]
            out[p, 2] = a2[q] * albedo[p, 2]
    else:
        for q in range(n):
            p = s + q
            out[p, 0] = a0[q]
            out[p, 1] = a1[q]
            out[p, 2] = a2[q]


@njit(cache=True, nogil=True, boundscheck=False, fastmath=_FM)
def _raw_cm_rows(Tc, lt, albedo, use_albedo, out, start, stop):
    # Rows [start, stop) (start a multiple of RAW_BLOCK), block by block: the n2 coefficients in
    # a fixed order (first, then fours, then ones), float64 sums of float32 x float64 products.
    C, n2, V = Tc.shape
    acc = np.empty((3, RAW_BLOCK))
    for s in range(start, stop, RAW_BLOCK):
        e = min(s + RAW_BLOCK, stop)
        n = e - s
        a0 = acc[0, :n]; a1 = acc[1, :n]; a2 = acc[2, :n]
        if C == 1:
            X = Tc[0]
            _cm_first3(a0, a1, a2, X, 0, s, e, lt)
            i = 1
            while i + 4 <= n2:
                _cm_add4x3(a0, a1, a2, X, i, s, e, lt)
                i += 4
            while i < n2:
                _cm_add1x3(a0, a1, a2, X, i, s, e, lt)
                i += 1
        else:
            for c in range(3):
                X = Tc[c]
                a = acc[c, :n]
                lc = lt[c]
                _cm_first1(a, X, 0, s, e, lc)
                i = 1
                while i + 4 <= n2:
                    _cm_add4x1(a, X, i, s, e, lc)
                    i += 4
                while i < n2:
                    _cm_add1x1(a, X, i, s, e, lc)
                    i += 1
        _cm_store(a0, a1, a2, s, n, albedo, use_albedo, out)


def diffuse_raw_cm_frame(Tc: np.ndarray, l: np.ndarray, albedo=None, *, threads: int = 1, out=None) -> np.ndarray:
    """Compiled raw relighting of component-major transfer: ``Tc (C, n2, V)`` float32 -> ``(V, 3)``.

    The same values as :func:`diffuse_raw_frame` on ``T (C, V, n2)`` up to float64 summation
    order: products and sums in float64; ``albedo (V, 3)`` (float32 or float64) multiplied in when
    given; ``out (V, 3)`` float64 or float32 written in place and returned (else a new float64
    array).  C = 1 (grey) reads each coefficient once for the three channels.  ``threads`` 2:
    the rows split at a multiple of :data:`RAW_BLOCK` (disjoint rows, the same bytes as one thread).
    """
    C, n2, V = Tc.shape
    if out is None:
        out = np.empty((V, 3))
    alb = albedo if albedo is not None else np.ones((1, 3), np.float32)
    args = (Tc, np.ascontiguousarray(l.T), alb, albedo is not None, out)
    h = (V // 2) // RAW_BLOCK * RAW_BLOCK
    if threads < 2 or h == 0:
        _raw_cm_rows(*args, 0, V)
    else:
        fut = _thread_pool().submit(_raw_cm_rows, *args, h, V)
        _raw_cm_rows(*args, 0, h)
        fut.result()
    return out


# ---------------------------------------------------------------------------- streaming bound
@njit(cache=True, nogil=True, boundscheck=False)
def _read_words(words, start, stop):
    # xor of the uint64 words[start:stop]: a reduction LLVM vectorises freely, so it runs
    # at the speed of the reads (measured 1.3 x numpy's sum of the same bytes; a uint32 sum
    # widened to uint64 per word ran 2 x slower).  A slice indexed from 0: see the diffuse frame.
    w = words[start:stop]
    s = np.uint64(0)
    for i in range(w.shape[0]):
        s ^= w[i]
    return s


@njit(cache=True, nogil=True, boundscheck=False)
def _write_words(words, start, stop, v):
    w = words[start:stop]
    for i in range(w.shape[0]):
        w[i] = v


def _words(a: np.ndarray) -> tuple:
    """A C-contiguous array's bytes as ``(uint64 words, uint8 tail of < 8 bytes)``, both views."""
    if not a.flags.c_contiguous:
        raise ValueError("stream_bound reads C-contiguous arrays")
    flat = a.reshape(-1).view(np.uint8)
    n8 = flat.nbytes // 8 * 8
    return flat[:n8].view(np.uint64), flat[n8:]


@njit(cache=True, nogil=True, boundscheck=False)
def _stream_words(ins, out, part, parts):
    # this thread's share of every array, words [n part / parts, n (part + 1) / parts): ins a
    # tuple of uint64 word arrays, read; out overwritten with (a byte of) their xor
    acc = np.uint64(0)
    for w in ins:
        n = w.shape[0]
        acc ^= _read_words(w, n * part // parts, n * (part + 1) // parts)
    n = out.shape[0]
    _write_words(out, n * part // parts, n * (part + 1) // parts, acc & np.uint64(0x7F))
    return acc


def _stream_part(ins, out, tails, part, parts):
    acc = int(_stream_words(ins, out[0], part, parts))
    if part == 0:                       # the < 8 trailing bytes of each array: part 0's
        for t in tails:
            acc ^= int(np.bitwise_xor.reduce(t))
        out[1][:] = acc & 0x7F
    return acc


def stream_bound(inputs, out: np.ndarray, *, threads: int = 1) -> int:
    """Read every array of ``inputs`` once and overwrite ``out``: the memory traffic of a frame
    that reads those bytes and writes that output, and nothing else (its streaming bound).

    Returns the xor of all input bytes taken as 64-bit words (and the < 8 trailing bytes of each
    array as bytes), so no read can be skipped; every byte of ``out`` is written.  The bound of
    a relighting frame (benchmarks/bench_relight.py) is the time of this call on the arrays the
    frame itself reads (:meth:`prtkit.relight.Relighter.streamed_arrays`) and a buffer of its
    output's shape and dtype, best of N in the same run with the same ``threads`` (1 or 2: each
    thread streams its half of every array).  Same cache state, same bytes, same stores
    (write-allocate included), so a frame cannot beat it except by timing noise.
    """
    split = [_words(np.asarray(a)) for a in inputs]
    ins = tuple(w for w, _ in split)
    for w in ins:                       # all read-only views: one tuple type for numba
        w.flags.writeable = False
    tails = [t for _, t in split if t.shape[0]]
    o = _words(out)
    if threads < 2:
        return _stream_part(ins, o, tails, 0, 1)
    fut = _thread_pool().submit(_stream_part, ins, o, tails, 1, 2)
    return _stream_part(ins, o, tails, 0, 2) ^ fut.result()


def diffuse_raw(T: np.ndarray, l: np.ndarray) -> np.ndarray:
    """Raw matrix-vector relighting by BLAS: ``T (C, V, n2)`` float32 (channel-major) -> ``(V, 3)`` float64.

    One single-precision BLAS product per channel (C = 1: one (V, n2) x (n2, 3) product); the
    ``kernel="numpy"`` route of :class:`prtkit.relight.Relighter` and the benchmark baseline.
    """
    l32 = l.astype(np.float32)
    if T.shape[0] == 1:
        return (T[0] @ l32).astype(np.float64)
    out = np.empty((T.shape[1], 3))
    for c in range(3):
        out[:, c] = T[c] @ l32[:, c]
    return out


def glossy_raw(M: np.ndarray, l: np.ndarray) -> np.ndarray:
    """Raw transferred radiance: ``M (C, V, n2, n2)`` float32 (channel-major) -> ``L (V, 3, n2)`` float64.

    ``L[p, c] = M[c or 0, p] @ l[:, c]``, as single-precision BLAS products.
    """
    C, V, n2, _ = M.shape
    l32 = l.astype(np.float32)
    if C == 1:
        return (M[0].reshape(V * n2, n2) @ l32).reshape(V, n2, 3).transpose(0, 2, 1).astype(np.float64)
    L = np.empty((V, 3, n2))
    for c in range(3):
        L[:, c, :] = (M[c].reshape(V * n2, n2) @ l32[:, c]).reshape(V, n2)
    return L
