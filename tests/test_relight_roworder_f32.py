"""Single-precision row-order diffuse CPCA frame (``precision="float32"``,
prtkit.relight.row_order.diffuse_rows8_f32).  Oracles: the exact (float64 numpy) sum of the
stored values, within the stated rounding bound ``6 u |a| sum_j |w_j E_j|`` (u = 2^-24; 7 u
with a float64 albedo), and the float64 frame's float32 output within ``7 u`` (8 u) of the same
sum; the same bytes on one and two threads and wherever a row range is split; the default
precision's bytes unchanged."""

from __future__ import annotations

import numpy as np
import pytest

from prtkit.errors import InputError
from prtkit.relight import Relighter
from prtkit.relight.kernels import StreamingWeights, cluster_vectors, diffuse_frame, table_rows
from prtkit.relight.row_order import (RECORD32, aligned_table32, diffuse_rows8, diffuse_rows8_f32, fill_row_table32,
                                      row_table)

from test_relight_bound import uniform_albedo_bundle
from test_relight_roworder import planted
from test_relight_support import compressed_bundle, random_light

U = 2.0 ** -24
#: slack on the bounds for their second-order terms (O(u^2)) and the float64 reference's own
#: rounding (~1e-16 relative): far below one float32 ulp.
SLACK = 1.0 + 1e-6


def exact_and_abs(A64, l, st, alb_k=None):
    """The frame's exact sums ``T (V, 3)`` on the stored (decoded) weights and ``S (V, 3)`` =
    sum over the row's table terms of |term| (the mean term included), per-cluster albedo
    ``alb_k (K, 3)`` folded into the table as the kernel does; float64 numpy."""
    C, K = A64.shape[0], A64.shape[1]
    E = np.stack([A64[c if C == 3 else 0] @ l[:, c] for c in range(3)], axis=-1)     # (K, J, 3)
    if alb_k is not None:
        E = E * alb_k[:, None, :]
    k = st.cluster.astype(np.int64)
    w = st.as_float64()                                                            # (V, 8)
    terms = w[:, :, None] * E[k, 1:]                                               # (V, 8, 3)
    return E[k, 0] + terms.sum(1), np.abs(E[k, 0]) + np.abs(terms).sum(1)


@pytest.mark.parametrize("weights", ["float32", "float16", "snorm16", "snorm8"])
@pytest.mark.parametrize("channels", [1, 3])
@pytest.mark.parametrize("albedo", ["none", "rows32", "rows64", "clusters"])
def test_float32_precision_frame_is_within_its_rounding_bound(weights, channels, albedo):
    b = uniform_albedo_bundle(channels, seed=21, per_cluster=albedo == "clusters")
    a = b.arrays
    l = random_light(seed=22)
    A32 = cluster_vectors(b, np.float32)
    rows = table_rows(A32)
    st = StreamingWeights(a["cpca_cluster"], a["cpca_weights"], weights, layout="rows")
    V = b.n_vertices
    alb = {"none": None, "rows32": np.ascontiguousarray(a["albedo"]), "clusters": np.ascontiguousarray(a["albedo"]),
           "rows64": a["albedo"].astype(np.float64)}[albedo]
    alb_k = st.cluster_albedo(alb) if albedo == "clusters" else None
    assert (alb_k is not None) == (albedo == "clusters")
    T, S = exact_and_abs(A32.astype(np.float64), l, st, alb_k)
    if albedo in ("rows32", "rows64"):
        T, S = T * alb, S * np.abs(alb)
    o1 = np.empty((V, 3), np.float32)
    got = diffuse_frame(A32, l, st, alb, rows=rows, out=o1, precision="float32")
    assert got is o1
    o2 = np.empty((V, 3), np.float32)
    diffuse_frame(A32, l, st, alb, rows=rows, out=o2, threads=2, precision="float32")
    assert o1.tobytes() == o2.tobytes()
    extra = 1 if albedo == "rows64" else 0              # a float64 albedo is rounded to float32 first
    err = np.abs(o1.astype(np.float64) - T)
    assert np.all(err <= (6 + extra) * U * S * SLACK)
    ref32 = np.empty((V, 3), np.float32)                # the float64 frame, rounded once to float32
    diffuse_frame(A32, l, st, alb, rows=rows, out=ref32)
    assert np.all(np.abs(o1.astype(np.float64) - ref32) <= (7 + extra) * U * S * SLACK)
    assert not np.array_equal(o1, ref32)                # a different computation: some ulps differ


@pytest.mark.parametrize("weights", ["float32", "float16", "snorm8"])
@pytest.mark.parametrize("K", [37, 300])
def test_float32_rows_do_not_depend_on_where_the_range_is_split(weights, K):
    # each row has one fixed sequence of operations whether it is taken in a group of four or
    # alone after them: any split of the rows gives the same bytes (K = 300: int32 ids)
    V = 4099
    cluster, w = planted(V=V, K=K, seed=23)
    st = StreamingWeights(cluster, w, weights, layout="rows")
    assert st.ids.dtype == (np.uint8 if K <= 256 else np.int32)
    rng = np.random.default_rng(24)
    Ec = rng.normal(size=(K, 3, 9))
    tab32 = aligned_table32(K)
    fill_row_table32(row_table(Ec), tab32)
    assert tab32.shape == (K * RECORD32,) and tab32.ctypes.data % 64 == 0
    alb = rng.uniform(0.1, 1.0, (V, 3)).astype(np.float32)
    whole = np.empty((V, 3), np.float32)
    diffuse_rows8_f32(st.ids, st.weights, tab32, alb, True, whole, 0, V)
    for cuts in ([1], [2, 3], [5, 2050], [4096, 4097, 4098]):
        parts = np.full((V, 3), np.nan, np.float32)
        edges = [0] + cuts + [V]
        for s, e in zip(edges[:-1], edges[1:]):
            diffuse_rows8_f32(st.ids, st.weights, tab32, alb, True, parts, s, e)
        assert parts.tobytes() == whole.tobytes()
    # against the float64 row kernel on the same table (rounded once to float32 out): within the
    # bound, the terms being the stored values (float16 bits, snorm integers) times the table
    q = (st.weights.view(np.float16) if weights == "float16" else st.weights).astype(np.float64)
    S = np.abs(Ec[st.cluster, :, 0]) + np.abs(q[:, None, :] * Ec[st.cluster, :, 1:]).sum(-1)
    ref = np.empty((V, 3), np.float32)
    diffuse_rows8(st.ids, st.weights, row_table(Ec), alb, True, ref, 0, V)
    assert np.all(np.abs(whole.astype(np.float64) - ref) <= 7 * U * S * alb * SLACK)


def test_relighter_precision_float32_is_opt_in_and_only_for_float32_out():
    b = uniform_albedo_bundle(3, seed=25, per_cluster=False)
    l = random_light(seed=26)
    V = b.n_vertices
    default = Relighter(b, use_compressed=True, weights="snorm8", threads=1)
    single = Relighter(b, use_compressed=True, weights="snorm8", threads=2, precision="float32")
    assert default.precision == "float64" and single.precision == "float32"
    # float32 out: the single-precision frame (as diffuse_frame gives it)
    o = np.empty((V, 3), np.float32)
    assert single.frame(l, out=o) is o
    want = np.empty((V, 3), np.float32)
    diffuse_frame(single._A, l, single._stream, single._albedo32, rows=single._rows, out=want, precision="float32")
    assert o.tobytes() == want.tobytes()
    d32 = default.frame(l, out=np.empty((V, 3), np.float32))
    assert not np.array_equal(o, d32)
    # every other frame: the float64 kernel's bytes
    assert single.frame(l).tobytes() == default.frame(l).tobytes()
    assert single.frame(l, out=np.empty((V, 3))).tobytes() == default.frame(l).tobytes()
    ti, ts = single.frame_terms(l)
    di, ds = default.frame_terms(l)
    assert ti.tobytes() == di.tobytes() and ts.tobytes() == ds.tobytes()


def test_float32_precision_refuses_what_it_does_not_cover():
    b = uniform_albedo_bundle(1, seed=27, per_cluster=False)
    with pytest.raises(InputError, match="precision"):
        Relighter(b, use_compressed=True, precision="float16")
    with pytest.raises(InputError, match="precision='float32'"):
        Relighter(b, use_compressed=False, precision="float32")
    with pytest.raises(InputError, match="precision='float32'"):
        Relighter(b, use_compressed=True, kernel="numpy", precision="float32")
    with pytest.raises(InputError, match="precision='float32'"):
        Relighter(compressed_bundle("diffuse", channels=1, K=7, P=5, seed=5), use_compressed=True,
                  precision="float32")
    a = b.arrays
    A32 = cluster_vectors(b, np.float32)
    l = random_light(seed=28)
    st = StreamingWeights(a["cpca_cluster"], a["cpca_weights"], "float32", layout="rows")
    with pytest.raises(InputError, match="float32 out"):
        diffuse_frame(A32, l, st, out=np.empty((b.n_vertices, 3)), precision="float32")
    with pytest.raises(InputError, match="float32 out"):
        diffuse_frame(A32, l, st, precision="float32")
    sc = StreamingWeights(a["cpca_cluster"], a["cpca_weights"], "float32")
    with pytest.raises(InputError, match="row-order"):
        diffuse_frame(A32, l, sc, out=np.empty((b.n_vertices, 3), np.float32), precision="float32")
    with pytest.raises(InputError, match="precision must be"):
        diffuse_frame(A32, l, st, out=np.empty((b.n_vertices, 3), np.float32), precision="half")
