"""The compiled probe kernels (prtkit.relight.probes, prtkit.relight.probe_relighter) against their
references, byte for byte where the arithmetic is the same.

* The nearest-valid fallback (a point whose weighted corners are all invalid) is compiled
  (``_nearest_valid_row``, a search over growing lattice shells) and must pick the row the numpy
  reference (``ProbeLighting._nearest_valid``: a k-d tree, ties decided by the lowest row) picks,
  and that row must be the brute-force nearest valid probe with the lowest row on a tie; exact
  ties are planted (points at invalid lattice sites and at cell centres of an invalid block).
* ``sample`` / ``sample_dot`` at such points give exactly that probe's values (no weights are
  involved, so the bytes are the probe's), on one and two threads alike.
* The plain corner weights (no visibility) equal the general ones bit for bit, on grids with axes
  of one and two probes (where the corner strides collapse).
* The sampler's lost points find their probe in per-cell candidate lists (``_lost_candidates``):
  the brute-force nearest valid probe (lowest row on a tie) on sparse grids and grids with axes of
  one probe, on one and two threads.
* The sampler's accumulation (the 8 corners read side by side, a zero-weight corner reading a
  weighted corner's row with weight 0) equals the running sum that skips zero weights bit for bit,
  with and without the Chebyshev visibility weights.
* The CPCA combine (eight, then four terms per pass) equals one term per pass bit for bit (the same
  chain of fused multiply-adds), for J = 1..13 (every path and remainder), and a plain float64
  numpy evaluation to rounding.
"""

from __future__ import annotations

import numba
import numpy as np
import pytest
from numba import njit

from prtkit.bundle.layouts import ProbeGrid
from prtkit.relight.probe_relighter import _combine
from prtkit.relight.probes import ProbeLighting, _corner_weights, _nearest_valid_row, _plain_corner_weights

from test_probes import synthetic_probes

GRID = ProbeGrid((-1.0, 0.0, 2.0), (2.0, 1.5, 3.5), (7, 4, 6))


def _block_invalid_lighting(seed=0):
    """A grid whose lower-left block (4 x 3 x 4 probes) is invalid, plus a few scattered invalid
    probes: lost points there need shells of radius > 1."""
    rng = np.random.default_rng(seed)
    P = GRID.n_probes
    valid = np.ones(GRID.shape, bool)
    valid[:4, :3, :4] = False
    valid = valid.ravel()
    valid[rng.choice(np.flatnonzero(valid), 6, replace=False)] = False
    vals = rng.uniform(-1.0, 1.0, size=(P, 9, 3))
    return ProbeLighting(synthetic_probes(GRID, vals, valid), np.ones((1, 3))), valid


def _grid_coords(pl, x):
    n = np.asarray(pl.grid.shape)
    sp = pl.grid.spacing
    g = np.where(sp > 0, (x - np.asarray(pl.grid.lo)) / np.where(sp > 0, sp, 1.0), 0.0)
    return np.clip(g, 0.0, n - 1)


def _brute_nearest(pl, valid, q):
    """Lowest row among the valid lattice probes at the least squared distance from q (3,)."""
    d = q - pl.grid.points
    d2 = (d[:, 0] * d[:, 0] + d[:, 1] * d[:, 1]) + d[:, 2] * d[:, 2]
    d2[~valid] = np.inf
    return int(np.flatnonzero(d2 == d2.min()).min())


def _lost_points(pl, rng):
    """Points inside the invalid block: random ones, its lattice sites and its cell centres (ties)."""
    lo, sp = np.asarray(pl.grid.lo), pl.grid.spacing
    ijk = np.stack(np.meshgrid(np.arange(4), np.arange(3), np.arange(4), indexing="ij"), -1).reshape(-1, 3)
    sites = lo + ijk * sp
    centres = lo + (ijk[(ijk < [3, 2, 3]).all(1)] + 0.5) * sp
    rand = lo + rng.uniform(0.0, [3.0, 2.0, 3.0], size=(300, 3)) * sp
    return np.concatenate([sites, centres, rand])


def test_compiled_nearest_valid_picks_the_reference_row_and_the_lowest_row_on_a_tie():
    pl, valid = _block_invalid_lighting()
    x = _lost_points(pl, np.random.default_rng(1))
    g = _grid_coords(pl, x)
    ref = pl._nearest_valid(pl._lattice(g))[:, 0]
    lo, n = np.asarray(pl.grid.lo, np.float64), np.asarray(pl.grid.shape, np.int64)
    got = np.array([_nearest_valid_row(g[i], lo, pl.grid.spacing, n, valid.astype(np.uint8)) for i in range(len(x))])
    brute = np.array([_brute_nearest(pl, valid, q) for q in pl._lattice(g)])
    np.testing.assert_array_equal(ref, brute)
    np.testing.assert_array_equal(got, brute)
    # the planted ties are real: some lattice sites have several nearest valid probes
    d = pl._lattice(g)[:, None, :] - pl.grid.points[valid][None]
    d2 = (d[..., 0] ** 2 + d[..., 1] ** 2) + d[..., 2] ** 2
    assert ((d2 == d2.min(axis=1, keepdims=True)).sum(axis=1) > 1).sum() >= 10


@pytest.mark.parametrize("shape", [(5, 1, 4), (1, 1, 6), (3, 4, 2), (9, 2, 9)])
def test_compiled_nearest_valid_is_the_brute_force_one_on_sparse_grids(shape):
    """Few valid probes (15%), so the search goes out several shells; axes of one probe too."""
    hi = tuple(lo + (1.3 * (a + 1) if m > 1 else 0.0) for a, (lo, m) in enumerate(zip((-1.0, 0.0, 2.0), shape)))
    grid = ProbeGrid((-1.0, 0.0, 2.0), hi, shape)
    rng = np.random.default_rng(sum(shape))
    valid = rng.uniform(size=grid.n_probes) < 0.15
    valid[rng.integers(grid.n_probes)] = True
    pl = ProbeLighting(synthetic_probes(grid, np.ones((grid.n_probes, 1, 3)), valid), np.ones((1, 3)))
    x = np.concatenate([rng.uniform(np.asarray(grid.lo) - 1, np.asarray(grid.hi) + 1, size=(400, 3)),
                        grid.points])
    g = _grid_coords(pl, x)
    lo, n = np.asarray(grid.lo, np.float64), np.asarray(grid.shape, np.int64)
    got = [_nearest_valid_row(g[i], lo, grid.spacing, n, valid.astype(np.uint8)) for i in range(len(x))]
    brute = [_brute_nearest(pl, valid, q) for q in pl._lattice(g)]
    assert got == brute
    np.testing.assert_array_equal(pl._nearest_valid(pl._lattice(g))[:, 0], brute)


def test_sampling_at_lost_points_gives_that_probes_bytes_on_one_and_two_threads():
    pl, valid = _block_invalid_lighting(3)
    rng = np.random.default_rng(4)
    x = np.concatenate([_lost_points(pl, rng), rng.uniform(GRID.lo, GRID.hi, size=(5000, 3))])
    before = numba.get_num_threads()
    try:
        numba.set_num_threads(1)
        one = pl.sample(x)
        numba.set_num_threads(min(2, numba.config.NUMBA_NUM_THREADS))
        two = pl.sample(x)
    finally:
        numba.set_num_threads(before)
    assert one.tobytes() == two.tobytes()
    idx, w = pl.weights(x)
    L = 48 + 18 + 300                                            # _lost_points: all inside the block
    assert (w[:L, 0] == 1.0).all() and (idx[:L] == idx[:L, :1]).all()
    assert valid[idx[:L, 0]].all()
    np.testing.assert_array_equal(one[:L], pl.coeffs[idx[:L, 0]])
    np.testing.assert_allclose(one, np.einsum("nk,nkec->nec", w, pl.coeffs[idx]), rtol=1e-12, atol=1e-12)
    v = rng.normal(size=(len(x), 3, 4))
    ref = np.einsum("pci,pic->pc", v, one[:, :4])
    np.testing.assert_allclose(pl.sample_dot(x, v), ref, rtol=0, atol=1e-12 * np.abs(ref).max())


@njit(cache=False)
def _weights_both(x, lo, sp, n, valid, pos, depth):
    N = x.shape[0]
    i0, t = np.empty(3, np.int64), np.empty(3)
    ra, wa = np.empty((N, 8), np.int64), np.empty((N, 8))
    rb, wb = np.empty((N, 8), np.int64), np.empty((N, 8))
    Wa, Wb = np.empty(N), np.empty(N)
    for p in range(N):
        Wa[p] = _corner_weights(x, p, lo, sp, n, valid, pos, depth, 0, i0, t, ra[p], wa[p])
        Wb[p] = _plain_corner_weights(x, p, lo, sp, n, valid, i0, t, rb[p], wb[p])
    return ra, wa, Wa, rb, wb, Wb


@pytest.mark.parametrize("shape", [(7, 4, 6), (1, 3, 2), (2, 1, 1), (1, 1, 1)])
def test_plain_corner_weights_equal_the_general_ones_bit_for_bit(shape):
    hi = (2.0 if shape[0] > 1 else -1.0, 1.5 if shape[1] > 1 else 0.0, 3.5 if shape[2] > 1 else 2.0)
    grid = ProbeGrid((-1.0, 0.0, 2.0), hi, shape)
    rng = np.random.default_rng(5)
    valid = (rng.uniform(size=grid.n_probes) > 0.3).astype(np.uint8)
    x = rng.uniform(np.asarray(grid.lo) - 0.5, np.asarray(grid.hi) + 0.5, size=(3000, 3))
    x[:200] = grid.points[rng.integers(0, grid.n_probes, 200)]          # exactly at probes
    ra, wa, Wa, rb, wb, Wb = _weights_both(x, np.asarray(grid.lo, np.float64), grid.spacing,
                                           np.asarray(grid.shape, np.int64), valid, np.zeros((1, 3)),
                                           np.zeros((1, 1, 2)))
    np.testing.assert_array_equal(ra, rb)
    assert wa.tobytes() == wb.tobytes() and Wa.tobytes() == Wb.tobytes()


@njit(cache=False, fastmath={"contract"})
def _combine_one_term_per_pass(cluster, weights, table, out):
    """The combine as it was written first: one weight per pass over the probe's row."""
    P, J = weights.shape
    E = table.shape[2]
    for p in range(P):
        k = cluster[p]
        for e in range(E):
            out[p, e] = table[k, 0, e]
        for j in range(J):
            w = np.float64(weights[p, j])
            for e in range(E):
                out[p, e] += w * table[k, j + 1, e]


@pytest.mark.parametrize("J", range(1, 14))
def test_cpca_combine_equals_one_term_per_pass_bit_for_bit_and_numpy_to_rounding(J):
    rng = np.random.default_rng(J)
    P, K, E = 3000, 7, 27
    cluster = rng.integers(0, K, P).astype(np.int32)
    weights = rng.normal(size=(P, J)).astype(np.float32)
    table = rng.normal(size=(K, J + 1, E))
    got, ref = np.empty((P, E)), np.empty((P, E))
    _combine(cluster, weights, table, got)
    _combine_one_term_per_pass(cluster, weights, table, ref)
    assert got.tobytes() == ref.tobytes()
    plain = table[cluster, 0] + np.einsum("pj,pje->pe", weights.astype(np.float64), table[cluster, 1:])
    np.testing.assert_allclose(got, plain, rtol=0, atol=1e-13 * np.abs(plain).max() * J)


@njit(cache=False, fastmath={"contract"})
def _sample_skipping_zero_weights(x, lo, sp, n, valid, coeffs, pos, depth, res, out):
    """The sampler's accumulation as first written, for the points with a weighted valid corner:
    a running sum per value that skips the corners of weight 0 (``out`` rows of lost points are
    left as they are)."""
    E = coeffs.shape[1]
    i0, t = np.empty(3, np.int64), np.empty(3)
    rows, w = np.empty(8, np.int64), np.empty(8)
    acc = np.empty(E)
    for p in range(x.shape[0]):
        if res > 0:
            W = _corner_weights(x, p, lo, sp, n, valid, pos, depth, res, i0, t, rows, w)
        else:
            W = _plain_corner_weights(x, p, lo, sp, n, valid, i0, t, rows, w)
        if W <= 0.0:
            continue
        acc[:] = 0.0
        for k in range(8):
            if w[k] != 0.0:
                c = w[k] / W
                for e in range(E):
                    acc[e] += c * coeffs[rows[k], e]
        out[p] = acc


def _visibility_lighting(valid, vals, res=4, seed=0):
    """ProbeLighting on GRID with random depth moments (so the Chebyshev weights vary)."""
    rng = np.random.default_rng(seed)
    b = synthetic_probes(GRID, vals, valid)
    mu = rng.uniform(0.05, 1.5, size=(GRID.n_probes, res * res))
    b.arrays["probe_depth"] = np.stack([mu, mu * mu + rng.uniform(0.0, 0.05, size=mu.shape)], -1).astype(np.float32)
    return ProbeLighting(b, np.ones((1, 3)), visibility=True)


@pytest.mark.parametrize("visibility", [False, True])
def test_sample_equals_the_running_sum_that_skips_zero_weights_bit_for_bit(visibility):
    """The sampler reads the 8 corners side by side, a corner of weight 0 (invalid, or t = 0 on a
    face) reading a weighted corner's row with weight 0: the same bytes as skipping it, here with
    the invalid probes' values 1e6 (they would show), points on faces, edges and at probes."""
    rng = np.random.default_rng(11)
    valid = rng.uniform(size=GRID.n_probes) > 0.25
    vals = rng.uniform(-1.0, 1.0, size=(GRID.n_probes, 9, 3))
    vals[~valid] = 1e6
    pl = (_visibility_lighting(valid, vals) if visibility
          else ProbeLighting(synthetic_probes(GRID, vals, valid), np.ones((1, 3))))
    pl.coeffs = rng.uniform(-1.0, 1.0, size=pl.coeffs.shape)           # full float64 values
    pl.coeffs[~valid] = 1e6
    x = rng.uniform(np.asarray(GRID.lo) - 0.3, np.asarray(GRID.hi) + 0.3, size=(6000, 3))
    x[:500] = GRID.points[rng.integers(0, GRID.n_probes, 500)]          # at probes
    x[500:1500, 0] = GRID.points[rng.integers(0, GRID.n_probes, 1000), 0]   # on faces
    x[1500:2000, 1:] = GRID.points[rng.integers(0, GRID.n_probes, 500), 1:]  # on edges
    got = pl.sample(x).reshape(len(x), -1)
    ref = np.full_like(got, np.nan)
    _sample_skipping_zero_weights(x, np.asarray(GRID.lo, np.float64), GRID.spacing, np.asarray(GRID.shape, np.int64),
                                  pl._valid_u8, np.ascontiguousarray(pl.coeffs.reshape(GRID.n_probes, -1)), pl._pos,
                                  pl._depth, pl._depth_res, ref)
    kept = ~np.isnan(ref[:, 0])
    assert kept.sum() > 5000 and (~kept).sum() > 0
    assert got[kept].tobytes() == ref[kept].tobytes()
    assert np.abs(got).max() < 1e6                                     # no invalid probe leaks in


@pytest.mark.parametrize("shape", [(7, 4, 6), (5, 1, 4), (1, 1, 6), (9, 2, 9), (1, 9, 1)])
def test_lost_points_take_the_brute_force_nearest_probe_from_the_cell_candidates(shape):
    """The sampler finds a lost point's probe in its cell's candidate list (_lost_candidates); on
    sparse grids (15% valid, so lists reach far) and grids with axes of one probe, at random
    points, lattice sites and cell centres (planted ties), every lost point gets the brute-force
    nearest valid probe (lowest row on a tie), exactly _nearest_valid_row's, on 1 and 2 threads."""
    hi = tuple(lo + (1.1 * (a + 1) if m > 1 else 0.0) for a, (lo, m) in enumerate(zip((-1.0, 0.0, 2.0), shape)))
    grid = ProbeGrid((-1.0, 0.0, 2.0), hi, shape)
    rng = np.random.default_rng(sum(shape) + 3)
    valid = rng.uniform(size=grid.n_probes) < 0.15
    valid[rng.integers(grid.n_probes)] = True
    vals = rng.uniform(-1.0, 1.0, size=(grid.n_probes, 4, 3))
    pl = ProbeLighting(synthetic_probes(grid, vals, valid), np.ones((1, 3)))
    pl.coeffs = rng.uniform(-1.0, 1.0, size=pl.coeffs.shape)
    lo, sp = np.asarray(grid.lo), grid.spacing
    cells = rng.integers(0, np.maximum(np.asarray(shape) - 1, 1), size=(300, 3))
    x = np.concatenate([rng.uniform(lo - 0.5, np.asarray(grid.hi) + 0.5, size=(2000, 3)), grid.points,
                        lo + (cells + 0.5 * (np.asarray(shape) > 1)) * sp])
    before = numba.get_num_threads()
    try:
        numba.set_num_threads(1)
        one = pl.sample(x)
        numba.set_num_threads(min(2, numba.config.NUMBA_NUM_THREADS))
        two = pl.sample(x)
    finally:
        numba.set_num_threads(before)
    assert one.tobytes() == two.tobytes()
    g = _grid_coords(pl, x)
    n = np.asarray(shape, np.int64)
    W = np.zeros(len(x))
    i0 = np.minimum(np.floor(g), np.maximum(n - 2, 0)).astype(np.int64)
    t = g - i0
    for k in range(8):
        c = np.array([(k >> 2) & 1, (k >> 1) & 1, k & 1])
        ic = np.minimum(i0 + c, n - 1)
        W += np.prod(np.where(c == 1, t, 1.0 - t), axis=1) * valid[(ic[:, 0] * n[1] + ic[:, 1]) * n[2] + ic[:, 2]]
    lost = W <= 0
    assert lost.sum() >= 20
    brute = np.array([_brute_nearest(pl, valid, q) for q in pl._lattice(g[lost])])
    search = [_nearest_valid_row(gi, np.asarray(grid.lo, np.float64), sp, n, valid.astype(np.uint8)) for gi in g[lost]]
    np.testing.assert_array_equal(search, brute)
    assert one[lost].tobytes() == pl.coeffs[brute].tobytes()
