"""Row-order diffuse CPCA frame (prtkit.relight.row_order): each row's weights read in storage
order, vectorised within the row.  Oracle: the numpy gather + einsum reference on the same stored
(decoded) weights; tolerance float64 summation order (1e-12 relative), and the same bytes on one
and two threads and for the cluster-ordered layout's float32 output rounding."""

from __future__ import annotations

import numpy as np
import pytest

from prtkit.errors import InputError
from prtkit.relight.kernels import (StreamingWeights, cluster_vectors, diffuse_cpca, diffuse_frame, diffuse_table,
                                    table_rows)

from test_relight_bound import uniform_albedo_bundle
from test_relight_support import random_light


def planted(V=5003, K=37, P=8, seed=0):
    rng = np.random.default_rng(seed)
    cluster = rng.integers(0, K, V).astype(np.int32)
    cluster[:K] = np.arange(K)
    weights = (rng.normal(size=(V, P)) * rng.uniform(0.01, 3.0, P)).astype(np.float32)
    return cluster, weights


@pytest.mark.parametrize("weights", ["float32", "float16", "snorm16", "snorm8"])
@pytest.mark.parametrize("channels", [1, 3])
@pytest.mark.parametrize("per_cluster", [True, False])
def test_row_order_frame_matches_the_numpy_reference_and_the_cluster_order(weights, channels, per_cluster):
    b = uniform_albedo_bundle(channels, seed=11, per_cluster=per_cluster)
    a = b.arrays
    l = random_light(seed=12)
    A32 = cluster_vectors(b, np.float32)
    rows = table_rows(A32)
    st = StreamingWeights(a["cpca_cluster"], a["cpca_weights"], weights, layout="rows")
    sc = StreamingWeights(a["cpca_cluster"], a["cpca_weights"], weights)
    assert st.weights.shape == (b.n_vertices, 8) and st.ids.dtype == np.uint8
    assert np.array_equal(st.as_float64(), sc.as_float64())         # one set of stored values
    alb = np.ascontiguousarray(a["albedo"])
    E = diffuse_table(cluster_vectors(b), l)
    for albedo in (None, alb):
        ref = diffuse_cpca(a["cpca_cluster"], st.as_float64(), E, None if albedo is None else alb.astype(np.float64),
                           kernel="numpy")
        got = diffuse_frame(A32, l, st, albedo, rows=rows)
        np.testing.assert_allclose(got, ref, rtol=1e-12, atol=1e-12 * np.abs(ref).max())
        two = diffuse_frame(A32, l, st, albedo, rows=rows, threads=2)
        assert got.tobytes() == two.tobytes()
        o32 = np.empty(got.shape, np.float32)
        diffuse_frame(A32, l, st, albedo, rows=rows, threads=2, out=o32)
        assert np.array_equal(o32, got.astype(np.float32))
        clu = diffuse_frame(A32, l, sc, albedo, rows=rows)
        np.testing.assert_allclose(got, clu, rtol=1e-12, atol=1e-12 * np.abs(ref).max())


@pytest.mark.parametrize("weights", ["float32", "float16", "snorm16", "snorm8"])
def test_row_order_kernel_on_many_clusters_and_uneven_rows(weights):
    # K > 256 (int32 ids), an odd row count, weights of mixed scales
    cluster, w = planted(V=4099, K=300, seed=3)
    rng = np.random.default_rng(4)
    K, n2 = 300, 9
    A32 = rng.normal(size=(1, K, 9, n2)).astype(np.float32)
    l = rng.normal(size=(n2, 3))
    st = StreamingWeights(cluster, w, weights, layout="rows")
    assert st.ids.dtype == np.int32
    Ak = A32[0].astype(np.float64)[cluster]                                # (V, 9, n2)
    T = Ak[:, 0] + np.einsum("vp,vpn->vn", st.as_float64(), Ak[:, 1:])
    ref = T @ l
    alb = rng.uniform(0.1, 1.0, (cluster.shape[0], 3))
    for t in (1, 2):
        got = diffuse_frame(A32, l, st, alb, threads=t)
        np.testing.assert_allclose(got, alb * ref, rtol=1e-10, atol=1e-12 * np.abs(ref).max())


def test_row_order_layout_needs_eight_components():
    cluster, w = planted(V=50, P=5)
    with pytest.raises(InputError, match="P = 8"):
        StreamingWeights(cluster, w, "float32", layout="rows")
    with pytest.raises(InputError, match="layout"):
        StreamingWeights(cluster, w, "float32", layout="diagonal")


def test_relighter_holds_p8_bundles_in_row_order(monkeypatch):
    # every P = 8 bundle from ROW_LAYOUT_MIN_VERTICES rows (0: all); below it, and for other P,
    # cluster order; both layouts give the same frame
    import prtkit.relight.sh_relighter as shr
    from prtkit.relight import Relighter

    from test_relight_support import compressed_bundle

    b = uniform_albedo_bundle(1, seed=5, per_cluster=False)
    l = random_light(seed=6)
    rows = Relighter(b, use_compressed=True, weights="float16")
    assert rows._stream.layout == "rows"
    q8 = Relighter(b, use_compressed=True, weights="snorm8")
    assert q8._stream.layout == "rows" and q8._stream.ids.dtype == np.uint8
    assert sum(x.nbytes for x in q8.streamed_arrays()) == b.n_vertices * (1 + 8 + 12)
    arrays = rows.streamed_arrays()
    assert sum(x.nbytes for x in arrays) == b.n_vertices * (1 + 16 + 12)
    assert Relighter(compressed_bundle("diffuse", channels=1, K=7, P=5, seed=5),
                     use_compressed=True)._stream.layout == "clusters"
    monkeypatch.setattr(shr, "ROW_LAYOUT_MIN_VERTICES", b.n_vertices + 1)
    clusters = Relighter(b, use_compressed=True, weights="float16")
    assert clusters._stream.layout == "clusters"
    np.testing.assert_allclose(rows.frame(l), clusters.frame(l), rtol=1e-12, atol=1e-14)


def test_row_order_frame_takes_strided_albedo_and_output():
    # a transposed albedo view and a strided output buffer give the same values as contiguous ones
    cluster, w = planted(V=1201, K=20, seed=8)
    rng = np.random.default_rng(9)
    A32 = rng.normal(size=(3, 20, 9, 9)).astype(np.float32)
    l = rng.normal(size=(9, 3))
    st = StreamingWeights(cluster, w, "float16", layout="rows")
    alb = rng.uniform(0.1, 1.0, (1201, 3)).astype(np.float32)
    ref = diffuse_frame(A32, l, st, alb)
    albT = np.ascontiguousarray(alb.T).T                                  # (V, 3), Fortran order
    big = np.zeros((1201, 6))
    got = diffuse_frame(A32, l, st, albT, out=big[:, ::2])
    assert got.tobytes() == np.ascontiguousarray(ref).tobytes() and np.array_equal(big[:, ::2], ref)
