"""The issue-24 frame paths measured against the best raw product and the streaming bound: the
component-major raw kernel, the cluster table run as a raw frame, the per-cluster albedo folded
into the table for every weight encoding, and the streaming-bound pass itself.

Oracles: numpy float64 products of the very float32 values the kernels read.  The compiled
kernels multiply float32 inputs by float64 lighting exactly and sum in float64, so they agree
with the reference to float64 summation order: relative 1e-12 of the frame's largest value
(n2 <= 36 terms, each rounding <= 2^-53).  A float32 ``out`` holds the float64 frame rounded
once, so it equals ``astype(np.float32)`` of the float64 frame bit for bit.  Thread splits write
disjoint rows in the same compiled order: the same bytes.
"""

from __future__ import annotations

import numpy as np
import pytest

from prtkit.bundle import Bundle
from prtkit.relight import Relighter
from prtkit.relight.kernels import (RAW_BLOCK, StreamingWeights, cluster_table, cluster_vectors, component_major,
                                    diffuse_cpca, diffuse_frame, diffuse_raw_cm_frame, diffuse_table, stream_bound,
                                    table_rows)
from test_relight_support import compressed_bundle, random_light

RTOL = 1e-12


def raw_reference(T, l, albedo=None) -> np.ndarray:
    """``T (V, C, n2)`` float32, ``l (n2, 3)`` -> ``(V, 3)`` float64 numpy (C = 1 shared by RGB)."""
    V, C, n2 = T.shape
    out = np.einsum("vcn,nc->vc", np.broadcast_to(T.astype(np.float64), (V, 3, n2)) if C == 1
                    else T.astype(np.float64), l)
    return out if albedo is None else out * albedo.astype(np.float64)


def close(got, ref):
    np.testing.assert_allclose(got, ref, rtol=0, atol=RTOL * max(np.abs(ref).max(), 1e-300))


@pytest.mark.parametrize("order", [1, 2, 3, 4, 5, 6])          # n2 = 1 ... 36: every block path
@pytest.mark.parametrize("channels", [1, 3])
@pytest.mark.parametrize("V", [1, 7, RAW_BLOCK, 2 * RAW_BLOCK + 37])
def test_component_major_raw_frame_matches_the_float64_reference(order, channels, V):
    rng = np.random.default_rng(order * 10 + channels)
    n2 = order * order
    T = rng.normal(size=(V, channels, n2)).astype(np.float32)
    l = rng.normal(size=(n2, 3))
    alb = rng.uniform(0.1, 0.9, (V, 3)).astype(np.float32)
    Tc = component_major(T)
    assert Tc.shape == (channels, n2, V) and Tc.dtype == np.float32
    close(diffuse_raw_cm_frame(Tc, l), raw_reference(T, l))
    f64 = diffuse_raw_cm_frame(Tc, l, alb)
    close(f64, raw_reference(T, l, alb))
    o32 = np.empty((V, 3), np.float32)
    assert diffuse_raw_cm_frame(Tc, l, alb, out=o32) is o32
    assert np.array_equal(o32, f64.astype(np.float32))


@pytest.mark.parametrize("channels", [1, 3])
@pytest.mark.parametrize("V", [RAW_BLOCK - 1, 2 * RAW_BLOCK + 1, 5 * RAW_BLOCK + 999])
def test_component_major_raw_frame_gives_the_same_bytes_on_one_and_two_threads(channels, V):
    rng = np.random.default_rng(V)
    T = rng.normal(size=(V, channels, 25)).astype(np.float32)
    Tc, l = component_major(T), rng.normal(size=(25, 3))
    alb = rng.uniform(0.1, 0.9, (V, 3)).astype(np.float32)
    one = diffuse_raw_cm_frame(Tc, l, alb, threads=1)
    two = diffuse_raw_cm_frame(Tc, l, alb, threads=2)
    assert one.tobytes() == two.tobytes()


@pytest.mark.parametrize("channels", [1, 3])
def test_relighter_raw_frame_is_the_component_major_kernel_against_numpy(channels):
    b = compressed_bundle("diffuse", channels=channels, K=5, P=3, seed=2)
    l = random_light(seed=4)
    r = Relighter(b, use_compressed=False)
    assert r._Tc.shape == (channels, b.n_coeffs, b.n_vertices)
    close(r.frame(l), raw_reference(b.transfer, l, b.albedo))
    irr, spec = r.frame_terms(l)
    close(irr, raw_reference(b.transfer, l))
    assert not spec.any()
    # the numpy route (single-precision BLAS) agrees to float32 rounding of 25-term sums
    ref = Relighter(b, use_compressed=False, kernel="numpy").frame(l)
    np.testing.assert_allclose(r.frame(l), ref, rtol=0, atol=1e-5 * np.abs(ref).max())
    # the frame's streamed arrays are the transfer and the albedo it reads
    assert [a.nbytes for a in r.streamed_arrays()] == [4 * b.n_vertices * channels * b.n_coeffs, 12 * b.n_vertices]


@pytest.mark.parametrize("channels", [1, 3])
def test_cluster_table_as_a_raw_frame_matches_the_numpy_table(channels):
    b = compressed_bundle("diffuse", channels=channels, K=11, P=6, seed=3)
    l = random_light(seed=5)
    A32 = cluster_vectors(b, np.float32)
    ref = diffuse_table(A32.astype(np.float64), l).transpose(0, 2, 1)             # (K, 3, P+1)
    close(cluster_table(A32, l, table_rows(A32)), ref)
    close(cluster_table(A32, l), ref)


def uniform_albedo_bundle(channels, seed, per_cluster: bool):
    """A planted CPCA bundle whose albedo is constant over each cluster (one material per patch)
    or, with ``per_cluster`` False, differs in one vertex of one cluster."""
    b = compressed_bundle("diffuse", channels=channels, K=7, P=8, seed=seed)
    a = dict(b.arrays)
    k = a["cpca_cluster"].astype(np.int64)
    rng = np.random.default_rng(seed)
    alb = rng.uniform(0.2, 0.9, (int(k.max()) + 1, 3)).astype(np.float32)[k]
    if not per_cluster:
        alb[np.flatnonzero(k == k[0])[-1]] *= 0.5
    a["albedo"] = alb
    return Bundle(b.meta, a)


@pytest.mark.parametrize("weights", ["float32", "float16", "snorm16", "snorm8"])
@pytest.mark.parametrize("per_cluster", [True, False])
@pytest.mark.parametrize("channels", [1, 3])
@pytest.mark.parametrize("layout", ["rows", "clusters"])
def test_cpca_frame_with_the_albedo_in_the_table_matches_the_per_vertex_reference(weights, per_cluster, channels,
                                                                                 layout, monkeypatch):
    import prtkit.relight.sh_relighter as shr

    if layout == "clusters":                      # P = 8 bundles are held in row order by default
        monkeypatch.setattr(shr, "ROW_LAYOUT_MIN_VERTICES", 1 << 62)
    b = uniform_albedo_bundle(channels, seed=6, per_cluster=per_cluster)
    l = random_light(seed=7)
    r = Relighter(b, use_compressed=True, weights=weights)
    st = r._stream
    assert st.layout == layout
    assert (st.cluster_albedo(r._albedo32) is not None) == per_cluster
    # the reference multiplies each vertex by its own albedo, from the stored (decoded) weights
    E = diffuse_table(cluster_vectors(b), l)
    ref = diffuse_cpca(b.arrays["cpca_cluster"], st.as_float64(), E, b.albedo.astype(np.float64), kernel="numpy")
    got = r.frame(l)
    close(got, ref)
    # no albedo array is streamed when the table carries it
    arrays = r.streamed_arrays()
    assert len(arrays) == (2 if per_cluster else 3)
    index = st.ids if layout == "rows" else st.order          # uint8 cluster ids / int32 cluster order
    assert sum(a.nbytes for a in arrays) == index.nbytes + st.weights.nbytes + (0 if per_cluster else 12 * b.n_vertices)
    # one and two threads, float32 out: the same bytes / the float64 frame rounded once
    two = Relighter(b, use_compressed=True, weights=weights, threads=2).frame(l)
    assert got.tobytes() == two.tobytes()
    o32 = np.empty_like(got, dtype=np.float32)
    r.frame(l, out=o32)
    assert np.array_equal(o32, got.astype(np.float32))


def test_diffuse_frame_with_and_without_table_rows_agree():
    b = compressed_bundle("diffuse", channels=3, K=9, P=8, seed=8)
    l = random_light(seed=9)
    A32 = cluster_vectors(b, np.float32)
    st = StreamingWeights(b.arrays["cpca_cluster"], b.arrays["cpca_weights"], "float32")
    alb = np.ascontiguousarray(b.albedo)
    close(diffuse_frame(A32, l, st, alb, rows=table_rows(A32)), diffuse_frame(A32, l, st, alb))


@pytest.mark.parametrize("threads", [1, 2])
def test_stream_bound_reads_every_byte_and_overwrites_the_output(threads):
    rng = np.random.default_rng(11)
    ins = [rng.integers(0, 2**31, 1001, dtype=np.int32), rng.integers(-128, 127, (8, 333), dtype=np.int8),
           rng.integers(0, 2**16, (3, 77), dtype=np.uint16), rng.normal(size=(5, 3)).astype(np.float32)]
    want = 0
    for a in ins:                                       # xor of 64-bit words, then of the tail bytes
        flat = a.reshape(-1).view(np.uint8)
        n8 = flat.nbytes // 8 * 8
        want ^= int(np.bitwise_xor.reduce(flat[:n8].view(np.uint64))) ^ int(np.bitwise_xor.reduce(flat[n8:], initial=0))
    out = np.full((1001, 3), np.nan, np.float32)                     # 12012 bytes: a 4-byte tail
    assert stream_bound(ins, out, threads=threads) == want
    assert not np.isnan(out).any()                                  # every output byte was written
    ro = [a.copy() for a in ins]                                    # read-only arrays (a loaded bundle's) too
    ro[0].flags.writeable = False
    assert stream_bound(ro, out, threads=threads) == want
    flipped = [a.copy() for a in ins]
    flipped[1][7, 332] ^= 1                                         # the last byte of an array counts
    assert stream_bound(flipped, out, threads=threads) != want
