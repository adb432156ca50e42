"""The row-order frame's pieces (prtkit.relight.row_order): the table written straight into its
records equals the record layout of the decoded, albedo-scaled cluster table bit for bit, and a
row's sums do not depend on whether the kernel takes it in a pair or alone (the same bytes
whatever the parity of a thread's first row).  Oracle for the values: float64 numpy on the
stored (decoded) weights, tolerance float64 summation order."""

from __future__ import annotations

import numpy as np
import pytest

from prtkit.relight.kernels import (StreamingWeights, _NO_FACTORS, cluster_table, diffuse_raw_cm_frame,
                                    table_rows)
from prtkit.relight.row_order import (CHANNEL, RECORD, aligned_table, diffuse_rows8, fill_row_table,
                                      row_table)


def planted(V, K, seed):
    rng = np.random.default_rng(seed)
    cluster = rng.integers(0, K, V).astype(np.int32)
    cluster[:K] = np.arange(K)
    weights = (rng.normal(size=(V, 8)) * rng.uniform(0.01, 3.0, 8)).astype(np.float32)
    A32 = rng.normal(size=(rng.choice([1, 3]), K, 9, 16)).astype(np.float32)
    l = rng.normal(size=(16, 3))
    return cluster, weights, A32, l


@pytest.mark.parametrize("weights", ["float32", "snorm8"])
@pytest.mark.parametrize("albedo_per_cluster", [False, True])
def test_table_written_into_the_records_is_the_row_table_of_the_scaled_cluster_table(weights, albedo_per_cluster):
    cluster, w, A32, l = planted(V=700, K=29, seed=1)
    st = StreamingWeights(cluster, w, weights, layout="rows")
    K, J = A32.shape[1], A32.shape[2]
    albk = np.random.default_rng(2).uniform(0.1, 1.0, (K, 3)) if albedo_per_cluster else None
    # the cluster-table route: Ec (K, 3, 9), decode factors and albedo multiplied in place
    Ec = cluster_table(A32, l, table_rows(A32))
    if st.decode is not None:
        Ec[:, :, 1:] *= st.decode[:, None, :]
    if albk is not None:
        Ec *= albk[:, :, None]
    want = row_table(Ec)
    E = np.empty((K * J, 3))
    diffuse_raw_cm_frame(table_rows(A32), l, out=E)
    got = aligned_table(K)
    got[:] = np.nan                                    # every value must be written
    fill_row_table(E, J, _NO_FACTORS if st.decode is None else st.decode, _NO_FACTORS if albk is None else albk, got)
    assert got.tobytes() == want.tobytes()
    assert got.ctypes.data % 64 == 0 and want.ctypes.data % 64 == 0
    rec = got.reshape(K, RECORD)
    for c in range(3):                                 # (E0, 0, E1..E8) per channel, zero padding
        assert np.array_equal(rec[:, CHANNEL * c], Ec[:, c, 0]) and not rec[:, CHANNEL * c + 1].any()
        assert np.array_equal(rec[:, CHANNEL * c + 2:CHANNEL * c + 10], Ec[:, c, 1:])
    assert not rec[:, 3 * CHANNEL:].any()


@pytest.mark.parametrize("weights", ["float32", "float16", "snorm16", "snorm8"])
@pytest.mark.parametrize("out_dtype", [np.float64, np.float32])
@pytest.mark.parametrize("use_albedo", [True, False])
def test_a_row_gives_the_same_bytes_in_a_pair_or_alone(weights, out_dtype, use_albedo):
    cluster, w, A32, l = planted(V=301, K=13, seed=3)
    st = StreamingWeights(cluster, w, weights, layout="rows")
    Ec = cluster_table(A32, l)
    if st.decode is not None:
        Ec[:, :, 1:] *= st.decode[:, None, :]
    tab = row_table(Ec)
    V = cluster.shape[0]
    alb = np.random.default_rng(4).uniform(0.1, 1.0, (V, 3)).astype(np.float32)
    full = np.full((V, 3), np.nan, out_dtype)
    diffuse_rows8(st.ids, st.weights, tab, alb, use_albedo, full, 0, V)
    assert not np.isnan(full).any()
    # float64 oracle on the stored (decoded) weights
    wd = st.as_float64()
    ref = Ec[cluster, :, 0] + np.einsum("vj,vcj->vc", wd, Ec[cluster, :, 1:] / (st.decode[cluster][:, None, :]
                                                                              if st.decode is not None else 1.0))
    if use_albedo:
        ref = ref * alb
    np.testing.assert_allclose(full, ref.astype(out_dtype), rtol=1e-12 if out_dtype == np.float64 else 1e-6,
                               atol=1e-12 * np.abs(ref).max())
    # every start parity and a lone last row: the same bytes for every row
    for start, stop in ((1, V), (2, V - 1), (V - 1, V), (5, 6), (7, 9)):
        part = np.full((V, 3), np.nan, out_dtype)
        diffuse_rows8(st.ids, st.weights, tab, alb, use_albedo, part, start, stop)
        assert part[start:stop].tobytes() == full[start:stop].tobytes()
        assert np.isnan(part[:start]).all() and np.isnan(part[stop:]).all()     # nothing outside written
