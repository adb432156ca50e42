"""The assignment kernels' reductions of one GEMM block, against numpy evaluated in the same order.

:func:`prtkit.compression.assign._topc_kernel` and :func:`~prtkit.compression.assign._argmin2_kernel`
turn one GEMM block ``G = X A`` into subspace distances
``e_k = (||x||^2 - 2 G[:, k]) + const_k - sum_p G[:, K + p K + k]^2`` (p ascending) and select
the nearest ones.  Elementwise numpy arithmetic in that same order rounds identically (IEEE,
no fused multiply-add), so the oracle is exact: the same distances bit for bit, the same
candidate lists as a stable argsort (ties keep the lower cluster index), the same two nearest.
"""

from __future__ import annotations

import numpy as np
import pytest

from prtkit.compression import assign
from prtkit.compression.assign import SubspaceDistances


def _model(K, P, D, seed):
    rng = np.random.default_rng(seed)
    means = rng.normal(size=(K, D))
    bases = np.stack([np.linalg.qr(rng.normal(size=(D, P)))[0].T for _ in range(K)]) if P else np.zeros((K, 0, D))
    X = means[rng.integers(0, K, 700)] + 0.7 * rng.normal(size=(700, D))
    return means, bases, X


def _numpy_distances(G, xx, const, K, P):
    """The kernels' distances, elementwise in their order of operations."""
    e = (xx[:, None] - (G[:, :K] + G[:, :K])) + const[None, :]
    for p in range(P):
        g = G[:, K + p * K:K + (p + 1) * K]
        e = e - g * g
    return e


@pytest.mark.parametrize("dtype", [np.float32, np.float64])
@pytest.mark.parametrize("K,P,c", [(40, 3, 5), (256, 8, 8), (9, 0, 9)])
def test_topc_kernel_is_the_stable_argsort_of_the_distances(dtype, K, P, c):
    means, bases, X = _model(K, P, 12, seed=K + P)
    d = SubspaceDistances(means, bases, dtype)
    Xd = X.astype(dtype)
    xx = np.einsum("ij,ij->i", X, X).astype(dtype)
    G = Xd @ d.A
    # quantise some distances so that exact ties occur (a tie keeps the lower cluster index)
    if dtype == np.float32:
        G[::7, :K] = G[::7, :1]
    cand = np.empty((X.shape[0], c), np.int32)
    ends = np.empty((X.shape[0], 2))
    assign._topc_kernel(G, xx, d.const, K, P, cand, ends)
    e = _numpy_distances(G, xx, d.const, K, P)
    assert e.dtype == dtype
    order = np.argsort(e, axis=1, kind="stable")[:, :c]
    np.testing.assert_array_equal(cand, order)
    rows = np.arange(X.shape[0])
    np.testing.assert_array_equal(ends[:, 0], e[rows, order[:, 0]].astype(np.float64))
    np.testing.assert_array_equal(ends[:, 1], e[rows, order[:, -1]].astype(np.float64))


@pytest.mark.parametrize("dtype", [np.float32, np.float64])
def test_argmin2_kernel_is_the_two_nearest_of_the_distances(dtype):
    K, P = 64, 4
    means, bases, X = _model(K, P, 10, seed=3)
    d = SubspaceDistances(means, bases, dtype)
    xx = np.einsum("ij,ij->i", X, X).astype(dtype)
    G = X.astype(dtype) @ d.A
    n = X.shape[0]
    exclude = np.where(np.arange(n) % 3 == 0, np.arange(n) % K, -1).astype(np.int64)
    l1, l2 = np.empty(n, np.int32), np.empty(n, np.int32)
    e1, e2 = np.empty(n), np.empty(n)
    assign._argmin2_kernel(G, xx, d.const, K, P, exclude, l1, e1, l2, e2)
    e = _numpy_distances(G, xx, d.const, K, P)
    e[exclude >= 0, exclude[exclude >= 0]] = np.inf
    order = np.argsort(e, axis=1, kind="stable")
    rows = np.arange(n)
    np.testing.assert_array_equal(l1, order[:, 0])
    np.testing.assert_array_equal(l2, order[:, 1])
    np.testing.assert_array_equal(e1, e[rows, order[:, 0]].astype(np.float64))
    np.testing.assert_array_equal(e2, e[rows, order[:, 1]].astype(np.float64))

