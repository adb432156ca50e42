"""The per-frame engine of probe bundles: the incident radiance at every probe, raw or CPCA.

    r = Relighter(probe_bundle)                  # kind "probe", raw or clustered (prtkit.compress)
    L = r.frame(light)                           # (P, m2, 3) float64 SH of the incident radiance

A probe row is the matrix ``M_p (C, m2, n2)`` from the lighting ``l (n2, 3)`` to the SH of the
incident radiance at the probe (docs/probes.md), ``L_p[:, c] = M_p[c] @ l[:, c]``.

* **Raw**: the rows are held per channel as one ``(P m2, n2)`` float32 matrix, so a frame is three
  matrix-vector products (BLAS), 3 P m2 n2 multiply-adds.
* **CPCA** (:func:`prtkit.compress`, a row being the probe's whole ``(C, m2, n2)`` matrix):
  row p is ``mean_k + sum_j w_pj basis_kj`` with k its cluster, and the product is linear, so each
  cluster's mean and P directions meet the lighting once per frame (the **cluster table**,
  ``K (P + 1)`` small matrix-vector products of m2 x n2 per channel, one BLAS call per channel),
  then each probe combines P + 1 of those ``(m2, 3)`` vectors with its weights: 3 m2 (P + 1)
  multiply-adds per probe (a compiled loop), never decompressing.  At 10k probes, n = 5, m = 3,
  K = 64, P = 8 that is 0.4 M + 2.4 M multiply-adds against 6.75 M for the raw rows, reading 0.4 MB
  of weights instead of 27 MB of rows (benchmarks/bench_probes.py).

Registered in :data:`prtkit.relight.relighter.FRAME_ENGINES` under the row layout ``"probe"``.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ..errors import BundleKindError, InputError
from .relighter import FRAME_ENGINES, Relighter

__all__ = ["ProbeRelighter", "probe_incident_radiance"]


@njit(cache=True, nogil=True, boundscheck=False, fastmath={"contract"})
def _combine(cluster, weights, table, out):
    """``out[p] = table[k, 0] + sum_j weights[p, j] table[k, j + 1]``, ``k = cluster[p]``.

    cluster (P,) int32; weights (P, J) float32; table (K, J + 1, E) float64; out (P, E) float64,
    E = m2 * 3 (the probe's incident SH, coefficient-major, channel fastest).

    The sum over j runs in order, one fused multiply-add per term, into the output row: the first
    eight terms (J >= 8; the default eight PCA weights) in one pass from ``table[k, 0]``, then
    four terms per pass over the row, then one (fewer loads and stores of the row, and the same
    chain of roundings as one term per pass, hence the same bytes).  One thread: at 10k probes
    the loop takes under a millisecond, and a parallel version (blocks of probes, same bytes)
    measured slower in the median on the shared two-core benchmark machine, where the second
    thread often waits to be scheduled.
    """
    P, J = weights.shape
    E = table.shape[2]
    for p in range(P):
        t = table[cluster[p]]
        o = out[p]
        j = 0
        if J >= 8:
            w0, w1 = np.float64(weights[p, 0]), np.float64(weights[p, 1])
            w2, w3 = np.float64(weights[p, 2]), np.float64(weights[p, 3])
            w4, w5 = np.float64(weights[p, 4]), np.float64(weights[p, 5])
            w6, w7 = np.float64(weights[p, 6]), np.float64(weights[p, 7])
            for e in range(E):
                a = t[0, e] + w0 * t[1, e]
                a = a + w1 * t[2, e]
                a = a + w2 * t[3, e]
                a = a + w3 * t[4, e]
                a = a + w4 * t[5, e]
                a = a + w5 * t[6, e]
                a = a + w6 * t[7, e]
                o[e] = a + w7 * t[8, e]
            j = 8
        else:
            for e in range(E):
                o[e] = t[0, e]
        while j + 4 <= J:
            w0, w1 = np.float64(weights[p, j]), np.float64(weights[p, j + 1])
            w2, w3 = np.float64(weights[p, j + 2]), np.float64(weights[p, j + 3])
            for e in range(E):
                a = o[e] + w0 * t[j + 1, e]
                a = a + w1 * t[j + 2, e]
                a = a + w2 * t[j + 3, e]
                o[e] = a + w3 * t[j + 4, e]
            j += 4
        while j < J:
            w = np.float64(weights[p, j])
            for e in range(E):
                o[e] += w * t[j + 1, e]
            j += 1


def _per_channel(A: np.ndarray, C: int) -> list[np.ndarray]:
    """Rows ``(N, C, m2, n2)`` as C contiguous float32 ``(N m2, n2)`` matrices, one per channel."""
    return [np.ascontiguousarray(A[:, c].reshape(-1, A.shape[-1]), dtype=np.float32) for c in range(C)]


def _apply(mats: list[np.ndarray], l: np.ndarray, m2: int) -> np.ndarray:
    """``(N, m2, 3)`` float64: channel c of every row is ``mats[min(c, C-1)] @ l[:, c]``."""
    l32 = np.ascontiguousarray(l, dtype=np.float32)
    out = np.empty((3, mats[0].shape[0]), np.float32)
    for c in range(3):
        np.dot(mats[min(c, len(mats) - 1)], l32[:, c], out=out[c])
    res = np.empty((mats[0].shape[0], 3))
    res[...] = out.T                                     # channel last, widened to float64 in one pass
    return res.reshape(-1, m2, 3)


class ProbeRelighter(Relighter):
    """Per-frame incident radiance of a probe bundle (module docstring).

    Parameters
    ----------
    bundle : Bundle
        Kind ``"probe"``, raw or clustered (CPCA, PCA or VQ).
    use_compressed : bool, optional
        Default: the clustered route when the bundle is compressed, else the raw rows.

    Attributes
    ----------
    n_probes : int
    order_out : int
        m, the SH order of the incident radiance (m2 = m * m coefficients).
    route : str
        ``"raw"`` or the clustered method's name.
    """

    def __init__(self, bundle, use_compressed: bool | None = None, **unused):
        if bundle.kind != "probe":
            raise BundleKindError(f"ProbeRelighter needs a probe bundle; this one is {bundle.kind}")
        if unused:
            raise InputError(f"probe bundles take no {', '.join(sorted(unused))} (they hold incident radiance, "
                             "no view or BRDF)")
        self.bundle = bundle
        self.n_probes = self.n_vertices = bundle.n_rows
        self.order_out = int(bundle.meta["probes"]["order_out"])
        self.m2 = self.order_out ** 2
        st = bundle.route(use_compressed)
        self.route = st.name
        C, m2, n2 = bundle.channels, self.m2, bundle.n_coeffs
        if st.clustered:
            a = bundle.arrays
            K, J = a["cpca_mean"].shape[0], a["cpca_weights"].shape[1]
            D = a["cpca_mean"].shape[1]
            G = np.concatenate([a["cpca_mean"][:, None], a["cpca_basis"].reshape(K, J, D)], axis=1)
            self._table_mats = _per_channel(G.reshape(K * (J + 1), C, m2, n2), C)
            self._K, self._J = K, J
            self._cluster = np.ascontiguousarray(a["cpca_cluster"], dtype=np.int32)
            self._weights = np.ascontiguousarray(a["cpca_weights"], dtype=np.float32)   # dequantised in memory
        else:
            self._rows = _per_channel(bundle.transfer.reshape(bundle.n_rows, C, m2, n2), C)

    def lighting(self, light, rotation=None):
        return self.bundle.lighting(light, rotation)

    def frame(self, light, rotation=None, view_dirs=None, camera_position=None, *, sun=None):
        """SH of the incident radiance at every probe, ``(P, m2, 3)`` float64 (prtkit convention,
        the lighting's unit): ``M_p[c] @ l[:, c]``, ``l`` rotated by ``rotation`` if given."""
        if view_dirs is not None or camera_position is not None or sun is not None:
            raise InputError("probe frames take the lighting (and a rotation) only")
        l = self.lighting(light, rotation)
        if self.route == "raw":
            return _apply(self._rows, l, self.m2)
        table = _apply(self._table_mats, l, self.m2).reshape(self._K, self._J + 1, self.m2 * 3)
        out = np.empty((self.n_probes, self.m2 * 3))
        _combine(self._cluster, self._weights, table, out)
        return out.reshape(self.n_probes, self.m2, 3)

    def frame_terms(self, *args, **kwargs):
        raise BundleKindError("a probe bundle holds incident radiance, not exit radiance: use frame(light)")

    def sun_bounce(self, sun):
        raise BundleKindError("probe bundles take a sun through its SH (sun.sh(order)) in frame(light)")


def probe_incident_radiance(bundle, light, use_compressed: bool | None = None) -> np.ndarray:
    """``(P, m2, 3)`` float64 incident radiance SH of every probe through this engine (raw or clustered)."""
    return ProbeRelighter(bundle, use_compressed).frame(light)


FRAME_ENGINES["probe"] = ProbeRelighter
