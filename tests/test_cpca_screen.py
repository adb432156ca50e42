"""The float32 screen of the exact candidate decision, and the counting-sort cluster index.

Oracles: the float64 kernel :func:`_exact_among_kernel` run on every row (the screen must give its
labels and errors bit for bit, near-ties included), float64 distances measured from ``x - mu``
directly (the screen's error bound must hold), and ``np.argsort(kind="stable")``.
"""

from __future__ import annotations

import numpy as np
import pytest

from prtkit.compression.assign import (SCREEN_P, SubspaceDistances, _exact_among_kernel, _screen_among_kernel,
                                       screen_bound_coefficient)
from prtkit.compression.moments import cluster_order


def near_tie_problem(N, D, K, P, c, seed, dtype):
    """Rows, clusters and candidate lists with many near-ties: clusters come in pairs whose means
    differ by ~1e-7 relative (below float32 resolution of the distances), and rows sit near the
    subspaces so that ``||B r||^2`` cancels most of ``||r||^2``."""
    rng = np.random.default_rng(seed)
    half = K // 2
    means = rng.normal(size=(half, D))
    bases = np.stack([np.linalg.qr(rng.normal(size=(D, P)))[0].T for _ in range(half)])
    means = np.concatenate([means, means * (1 + 1e-7 * rng.normal(size=(half, D)))])
    bases = np.concatenate([bases, bases])
    home = rng.integers(0, K, N)
    X = means[home] + np.einsum("np,npd->nd", 3 * rng.normal(size=(N, P)), bases[home]) + 1e-2 * rng.normal(size=(N, D))
    cand = np.stack([rng.permutation(K)[:c] for _ in range(N)]).astype(np.int32)
    cand[:, 0] = home
    twin = rng.random(N) < 0.5                               # half the rows list their home's near-twin
    cand[twin, 1] = (home[twin] + half) % K
    cand[~twin, 1:] = np.where(cand[~twin, 1:] % half == home[~twin, None] % half, -1, cand[~twin, 1:])
    cur = np.where(twin | (rng.random(N) < 0.5), home, rng.integers(0, K, N)).astype(np.int64)
    return X.astype(dtype), means, bases, cand, cur


def exact_labels(X, dist, cand, cur):
    lab, err = np.empty(X.shape[0], dtype=np.int32), np.empty(X.shape[0])
    _exact_among_kernel(np.ascontiguousarray(X), dist.means, dist.bases_t, cand, cur, lab, err)
    return lab, err


@pytest.mark.parametrize("dtype", [np.float32, np.float64])
@pytest.mark.parametrize("P", [1, 3, 8, 9])             # 9 > SCREEN_P: decided in float64 directly
def test_screened_choice_is_the_exact_kernels_bit_for_bit(dtype, P):
    X, means, bases, cand, cur = near_tie_problem(3000, 25, 24, P, 6, seed=P, dtype=dtype)
    dist = SubspaceDistances(means, bases, np.float32)
    want_lab, want_err = exact_labels(X, dist, cand, cur)
    lab, err = dist.assign_among(X, cand, cur)
    np.testing.assert_array_equal(lab, want_lab)
    np.testing.assert_array_equal(err, want_err)              # the same bytes, not just close
    lab2, none = dist.assign_among(X, cand, cur, errors=False)
    assert none is None
    np.testing.assert_array_equal(lab2, want_lab)


def test_screen_defers_the_near_ties_and_decides_the_rest():
    X, means, bases, cand, cur = near_tie_problem(4000, 25, 24, 8, 6, seed=1, dtype=np.float32)
    dist = SubspaceDistances(means, bases, np.float32)
    m32, bt32, mn, gamma = dist._screen_arrays()
    lab, unsure = np.empty(X.shape[0], dtype=np.int32), np.empty(X.shape[0], dtype=np.bool_)
    _screen_among_kernel(X, m32, bt32, mn, cand, cur, gamma, lab, unsure)
    want, _ = exact_labels(X, dist, cand, cur)
    # every row the screen calls certain is the exact kernel's choice
    np.testing.assert_array_equal(lab[~unsure], want[~unsure])
    # rows whose two nearest candidates are twins (relative gap ~1e-7, below float32 resolution)
    # must be deferred; rows far from every twin are decided
    E = np.stack([((X - means[k]) ** 2).sum(1) - (((X - means[k]) @ bases[k].T) ** 2).sum(1)
                  for k in range(means.shape[0])], axis=1)
    gap = np.empty(X.shape[0])
    for i in range(X.shape[0]):                               # distinct listed clusters and the current one
        ks = np.unique(np.concatenate([cand[i][cand[i] >= 0], cur[i:i + 1]]))
        e = np.sort(E[i, ks])
        gap[i] = (e[1] - e[0]) / e[1]
    assert unsure[gap < 1e-6].all()
    assert not unsure[gap > 1e-2].any()
    assert 0.05 < unsure.mean() < 0.95                        # both branches are exercised


def test_screen_error_bound_holds():
    """|e32 - e64| <= delta for random rows, clusters far and near (the bound the screen uses)."""
    rng = np.random.default_rng(3)
    D, P, K = 25, SCREEN_P, 16
    X = (rng.normal(size=(2000, D)) * rng.uniform(0.01, 100, (2000, 1))).astype(np.float32)
    means = rng.normal(size=(K, D)) * rng.uniform(0.01, 100, (K, 1))
    bases = np.stack([np.linalg.qr(rng.normal(size=(D, P)))[0].T for _ in range(K)])
    dist = SubspaceDistances(means, bases, np.float32)
    m32, bt32, mn, gamma = dist._screen_arrays()
    u = 2.0 ** -24
    for k in range(K):
        r = X.astype(np.float64) - means[k]
        e64 = (r ** 2).sum(1) - ((r @ bases[k].T) ** 2).sum(1)
        r32 = X - m32[k]
        rr = (r32.astype(np.float64) ** 2).sum(1)
        e32 = (r32 ** 2).sum(1, dtype=np.float32).astype(np.float64) - ((r32 @ bt32[k]) ** 2).sum(1, dtype=np.float32)
        S = np.linalg.norm(X.astype(np.float64), axis=1) + mn[k] + np.sqrt(rr)
        delta = gamma * rr + 4 * u * S * np.sqrt(rr) + 4 * u * u * S * S
        assert np.all(np.abs(e32 - e64) <= delta)
        assert np.median(np.abs(e32 - e64) / delta) < 0.5       # and it is not vacuous
    assert screen_bound_coefficient(25) < 1e-4


@pytest.mark.parametrize("K,N", [(1, 7), (5, 1000), (256, 20000)])
def test_cluster_order_is_the_stable_argsort(K, N):
    labels = np.random.default_rng(K).integers(0, K, N).astype(np.int32)
    order, sizes, starts = cluster_order(labels, K)
    np.testing.assert_array_equal(order, np.argsort(labels, kind="stable"))
    np.testing.assert_array_equal(sizes, np.bincount(labels, minlength=K))
    np.testing.assert_array_equal(starts, np.concatenate([[0], np.cumsum(sizes)]))
