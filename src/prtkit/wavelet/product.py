"""The per-frame sparse product: wavelet transfer rows times the approximated wavelet lighting.

For transfer rows ``t_r`` (:class:`~prtkit.wavelet.rows.WaveletRows`, CSR, ``t_rj = q_rj s_r``)
and the lighting's kept coefficients ``u`` (:class:`~prtkit.wavelet.lighting.WaveletLight`, a
dense ``(6 N^2, 3)`` table with zeros off the kept terms), the exit radiance before albedo is

    channels = 1:  E[s, c] = s_s * sum_{j in row s} q_sj u[j, c]          (one row lit in RGB)
    channels = 3:  E[s, c] = s_r * sum_{j in row r} q_rj u[j, c],   r = 3 s + c

which equals ``T @ l`` of the pixel basis exactly when nothing is dropped (orthonormality, see
:mod:`prtkit.wavelet.weights`; rows and lighting must share ``area``).  The caller multiplies by the albedo.

Kernel.  Rows are visited in storage order; each stored coefficient costs one gather from the
lighting table and one multiply-add per channel: for RGB rows the table is kept channel-major
(one channel of ``6 N^2`` float32 is 24 KB at N = 32: it stays in the first-level cache); a grey
row lit in three colours is walked once, its entries gathering 16-byte (r, g, b, 0) records, accumulated in float32 in four
partial sums of fixed assignment (entry i of a row to sum i mod 4); the per-row scale is applied
once at the end.  This row-major order streams the transfer once and writes each output once;
the paper's alternative, walking the lighting's non-zero terms down the columns of a CSC matrix,
skips the transfer coefficients that meet a zero lighting term but scatters its writes, and needs
the column layout.  Large products split the rows over numba's threads (``prange``); a row is
summed by one thread in that fixed order, so the output is bit-identical for any thread count.
:func:`exit_radiance_reference` is the scipy.sparse reference with the same inputs and outputs.
"""

from __future__ import annotations

import numba
import numpy as np

from ..errors import InputError
from .lighting import WaveletLight
from .rows import WaveletRows

#: Rows at which the product switches from one thread to all of numba's threads (below this, the
#: thread start costs more than it saves: ~20 us against ~1 ns per stored coefficient).
PARALLEL_ROWS = 16384


def _check(rows: WaveletRows, light: WaveletLight) -> None:
    if not isinstance(rows, WaveletRows):
        raise InputError(f"rows must be WaveletRows (prtkit.wavelet.compress_rows), got {type(rows).__name__}")
    if not isinstance(light, WaveletLight):
        raise InputError(f"light must be a WaveletLight (prtkit.wavelet.transform_lighting), got {type(light).__name__}")
    if rows.N != light.N:
        raise InputError(f"light is for cubemap:{light.N} but the transfer rows are cubemap:{rows.N}; "
                         f"project the lighting with N = {rows.N}")
    if rows.area != light.area:
        raise InputError(f"light was transformed with area={light.area!r} but the transfer rows with "
                         f"area={rows.area!r}; pass area={rows.area!r} to transform_lighting")


def exit_radiance(rows: WaveletRows, light: WaveletLight, *, threads: int | None = None,
                  out: np.ndarray | None = None) -> np.ndarray:
    """Exit radiance before albedo of every sample under a wavelet lighting.

    Parameters
    ----------
    rows : WaveletRows
        Compressed transfer, ``S * C`` rows (sample-major, channel-minor).
    light : WaveletLight
        The frame's lighting, same ``N``.
    threads : int, optional
        1: one thread; >= 2: numba's threads (``prange``).  Default: all threads when the rows
        number at least :data:`PARALLEL_ROWS`, else one.
    out : (S, 3) float32 C-contiguous array, optional
        Written in place and returned (saves an allocation per frame).

    Returns
    -------
    (S, 3) float32
        ``E`` with ``B = albedo * E`` (linear radiance).
    """
    _check(rows, light)
    S = rows.n_samples
    if out is None:
        out = np.empty((S, 3), dtype=np.float32)
    elif (not isinstance(out, np.ndarray) or out.shape != (S, 3) or out.dtype != np.float32
          or not out.flags.c_contiguous or not out.flags.writeable):
        raise InputError(f"out must be a writeable C-contiguous ({S}, 3) float32 array")
    if threads is not None and (isinstance(threads, bool) or not isinstance(threads, (int, np.integer)) or threads < 1):
        raise InputError(f"threads must be a positive integer, got {threads!r}")
    parallel = rows.n_rows >= PARALLEL_ROWS if threads is None else threads >= 2
    if rows.channels == 1:
        # (n, 4) float32 records, the fourth lane padding: one row's three colours in one walk
        L4 = np.zeros((light.coeffs.shape[0], 4), np.float32)
        L4[:, :3] = light.coeffs
        k = _rows_mono_par if parallel else _rows_mono
        k(rows.indptr, rows.indices, rows.values, rows.scales, L4, out)
    else:
        Lt = np.ascontiguousarray(light.coeffs.T)       # (3, n) float32: one channel is 24 KB at N = 32
        k = _rows_rgb_par if parallel else _rows_rgb
        k(rows.indptr, rows.indices, rows.values, rows.scales, Lt, out)
    return out


def exit_radiance_reference(rows: WaveletRows, light: WaveletLight) -> np.ndarray:
    """scipy.sparse reference of :func:`exit_radiance` (float64 arithmetic), ``(S, 3)`` float64."""
    import scipy.sparse as sp

    _check(rows, light)
    n = rows.n_coeffs
    vals = rows.values.astype(np.float64) * np.repeat(rows.scales.astype(np.float64), np.diff(rows.indptr))
    M = sp.csr_matrix((vals, rows.indices.astype(np.int64), rows.indptr), shape=(rows.n_rows, n))
    P = M @ light.coeffs.astype(np.float64)                               # (R, 3)
    if rows.channels == 1:
        return P
    return P.reshape(rows.n_samples, 3, 3)[:, np.arange(3), np.arange(3)].copy()


# ----------------------------------------------------------------------------- compiled kernels


@numba.njit(cache=True, nogil=True, inline="always")
def _dot4(indptr, indices, values, Lc, r):
    # sum_i q_i Lc[j_i] over row r with four partial sums (entry i goes to sum i mod 4, combined
    # as (s0 + s1) + (s2 + s3)): a fixed order, so the result does not depend on the thread that
    # runs it, and four independent add chains instead of one (an add's latency, not the loads,
    # bounds a single chain).
    s0 = np.float32(0.0)
    s1 = np.float32(0.0)
    s2 = np.float32(0.0)
    s3 = np.float32(0.0)
    a, b = indptr[r], indptr[r + 1]
    i = a
    while i + 4 <= b:
        s0 += np.float32(values[i]) * Lc[indices[i]]
        s1 += np.float32(values[i + 1]) * Lc[indices[i + 1]]
        s2 += np.float32(values[i + 2]) * Lc[indices[i + 2]]
        s3 += np.float32(values[i + 3]) * Lc[indices[i + 3]]
        i += 4
    if i < b:
        s0 += np.float32(values[i]) * Lc[indices[i]]
    if i + 1 < b:
        s1 += np.float32(values[i + 1]) * Lc[indices[i + 1]]
    if i + 2 < b:
        s2 += np.float32(values[i + 2]) * Lc[indices[i + 2]]
    return (s0 + s1) + (s2 + s3)


@numba.njit(cache=True, nogil=True, inline="always")
def _mono_row(indptr, indices, values, scales, L4, out, s):
    # One row lit in three colours, in one walk over its entries: each entry's index and value
    # are read once and its three lighting values come from one 16-byte record of L4 (n, 4)
    # (channel-major tables would gather from three 24 KB arrays, more than the first-level
    # cache holds together, in three walks).  Per channel the sums are exactly _dot4's: entry i
    # into partial sum i mod 4, combined as (s0 + s1) + (s2 + s3), so the same bits.
    r0 = g0 = b0 = np.float32(0.0)
    r1 = g1 = b1 = np.float32(0.0)
    r2 = g2 = b2 = np.float32(0.0)
    r3 = g3 = b3 = np.float32(0.0)
    a, e = indptr[s], indptr[s + 1]
    i = a
    while i + 4 <= e:
        q, j = np.float32(values[i]), indices[i]
        r0 += q * L4[j, 0]
        g0 += q * L4[j, 1]
        b0 += q * L4[j, 2]
        q, j = np.float32(values[i + 1]), indices[i + 1]
        r1 += q * L4[j, 0]
        g1 += q * L4[j, 1]
        b1 += q * L4[j, 2]
        q, j = np.float32(values[i + 2]), indices[i + 2]
        r2 += q * L4[j, 0]
        g2 += q * L4[j, 1]
        b2 += q * L4[j, 2]
        q, j = np.float32(values[i + 3]), indices[i + 3]
        r3 += q * L4[j, 0]
        g3 += q * L4[j, 1]
        b3 += q * L4[j, 2]
        i += 4
    if i < e:
        q, j = np.float32(values[i]), indices[i]
        r0 += q * L4[j, 0]
        g0 += q * L4[j, 1]
        b0 += q * L4[j, 2]
    if i + 1 < e:
        q, j = np.float32(values[i + 1]), indices[i + 1]
        r1 += q * L4[j, 0]
        g1 += q * L4[j, 1]
        b1 += q * L4[j, 2]
    if i + 2 < e:
        q, j = np.float32(values[i + 2]), indices[i + 2]
        r2 += q * L4[j, 0]
        g2 += q * L4[j, 1]
        b2 += q * L4[j, 2]
    sc = scales[s]
    out[s, 0] = ((r0 + r1) + (r2 + r3)) * sc
    out[s, 1] = ((g0 + g1) + (g2 + g3)) * sc
    out[s, 2] = ((b0 + b1) + (b2 + b3)) * sc


@numba.njit(cache=True, nogil=True, inline="always")
def _rgb_sample(indptr, indices, values, scales, Lt, out, s):
    for c in range(3):
        r = 3 * s + c
        out[s, c] = _dot4(indptr, indices, values, Lt[c], r) * scales[r]


@numba.njit(cache=True, nogil=True, boundscheck=False)
def _rows_mono(indptr, indices, values, scales, L, out):
    for s in range(out.shape[0]):
        _mono_row(indptr, indices, values, scales, L, out, s)


@numba.njit(cache=True, nogil=True, boundscheck=False, parallel=True)
def _rows_mono_par(indptr, indices, values, scales, L, out):
    for s in numba.prange(out.shape[0]):
        _mono_row(indptr, indices, values, scales, L, out, s)


@numba.njit(cache=True, nogil=True, boundscheck=False)
def _rows_rgb(indptr, indices, values, scales, L, out):
    for s in range(out.shape[0]):
        _rgb_sample(indptr, indices, values, scales, L, out, s)


@numba.njit(cache=True, nogil=True, boundscheck=False, parallel=True)
def _rows_rgb_par(indptr, indices, values, scales, L, out):
    for s in numba.prange(out.shape[0]):
        _rgb_sample(indptr, indices, values, scales, L, out, s)
