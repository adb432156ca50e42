"""Per-cluster first and second moments, updated by the rows that change cluster.

A CPCA refit needs, for every changed cluster, its mean and centred scatter matrix.  Recomputing
them reads every member row (on 1M rows of D = 25: ~0.5 s per iteration, more than the
assignment pass it follows), while late iterations move a few thousand rows.  This keeps, per
cluster k, in float64,

    n_k,   s_k = sum (x - r_k),   M_k = sum (x - r_k)(x - r_k)^T

about a fixed reference point r_k (the cluster's mean when the moments were last computed from
scratch), so that a move of row x from cluster a to b costs two rank-one updates, and

    mean_k = r_k + s_k / n_k,   S_k = M_k - s_k s_k^T / n_k

with little cancellation while the mean stays near r_k (the drift of a mean is a fraction of the
cluster's spread).  Updates are applied row by row in index order, so the bytes depend only on the
sequence of moves, never on threads.
"""

from __future__ import annotations

import numba
import numpy as np

from .subspace import cluster_scatters


@numba.njit(cache=True, nogil=True)
def _move_kernel(Z, rows, old, new, ref, n, s, M):
    """Move ``Z[rows[t]]`` from cluster ``old[t]`` to ``new[t]`` (in order of t)."""
    D = Z.shape[1]
    y = np.empty(D)
    for t in range(rows.size):
        i = rows[t]
        for j in range(2):
            sign = -1.0 if j == 0 else 1.0
            k = old[t] if j == 0 else new[t]
            for d in range(D):
                y[d] = np.float64(Z[i, d]) - ref[k, d]
            n[k] += sign
            for d in range(D):
                s[k, d] += sign * y[d]
            for p in range(D):
                yp = sign * y[p]
                for q in range(D):
                    M[k, p, q] += yp * y[q]


class ClusterMoments:
    """Counts, sums and second moments of K clusters of the rows of ``Z`` (see module docstring).

    Parameters
    ----------
    Z : (N, D) float32 or float64
    labels : (N,) int
    order, starts : the stable argsort of ``labels`` and the cluster offsets into it
    K : int
    """

    def __init__(self, Z: np.ndarray, labels: np.ndarray, order: np.ndarray, starts: np.ndarray, K: int):
        self.Z = Z
        D = Z.shape[1]
        sizes = np.diff(starts)
        self.n = sizes.astype(np.float64)
        self.ref = np.zeros((K, D))
        self.s = np.zeros((K, D))
        self.M = np.zeros((K, D, D))
        full = np.flatnonzero(sizes > 0)
        mu, S = cluster_scatters(Z, order, starts, full)
        self.ref[full], self.M[full] = mu, S

    def move(self, rows: np.ndarray, old: np.ndarray, new: np.ndarray) -> None:
        """Rows ``rows`` (ascending) leave clusters ``old`` for clusters ``new``."""
        _move_kernel(self.Z, np.ascontiguousarray(rows, dtype=np.int64), np.ascontiguousarray(old, dtype=np.int64),
                     np.ascontiguousarray(new, dtype=np.int64), self.ref, self.n, self.s, self.M)

    def mean_and_scatter(self, clusters: np.ndarray):
        """``means (m, D)``, centred ``scatters (m, D, D)`` of the listed non-empty clusters."""
        k = np.asarray(clusters, dtype=np.int64)
        n = np.round(self.n[k])[:, None]
        s = self.s[k]
        S = self.M[k] - s[:, :, None] * s[:, None, :] / n[:, :, None]
        S = 0.5 * (S + np.swapaxes(S, 1, 2))
        return self.ref[k] + s / n, S

    def snapshot(self):
        return (self.n.copy(), self.ref.copy(), self.s.copy(), self.M.copy())

    def restore(self, snap) -> None:
        self.n, self.ref, self.s, self.M = (a.copy() for a in snap)


@numba.njit(cache=True, nogil=True)
def _counting_order_kernel(labels, K, order, sizes):
    """Stable counting sort of ``labels`` into ``order``; ``sizes[k]`` = members of cluster k."""
    for i in range(labels.size):
        sizes[labels[i]] += 1
    nxt = np.empty(K, np.int64)
    acc = 0
    for k in range(K):
        nxt[k] = acc
        acc += sizes[k]
    for i in range(labels.size):
        k = labels[i]
        order[nxt[k]] = i
        nxt[k] += 1


def cluster_order(labels: np.ndarray, K: int):
    """Rows grouped by cluster: ``(order (N,) int64, sizes (K,) int64, starts (K + 1,) int64)``.

    ``order`` equals ``np.argsort(labels, kind="stable")`` (members of each cluster in ascending
    row order), computed by one counting pass (O(N), against the sort's O(N log N)); cluster k's
    members are ``order[starts[k]:starts[k + 1]]``.  ``labels`` must lie in ``[0, K)``.
    """
    labels = np.ascontiguousarray(labels)
    order = np.empty(labels.size, dtype=np.int64)
    sizes = np.zeros(K, dtype=np.int64)
    _counting_order_kernel(labels, int(K), order, sizes)
    return order, sizes, np.concatenate([[0], np.cumsum(sizes)])
