"""The faster glossy CPCA frame kernels (prtkit.relight.glossy_kernels) against the numpy references.

Oracles: ``shade_reference`` (numpy exit form) for :func:`exit_shade_fast`; ``Response.apply`` on
the numpy-reconstructed transferred radiance, with the response vectors of ``build_response``
(independent numpy code: ``rotate_zonal`` of the Phong lobe, ``cosine_lobe``) for
:func:`glossy_cpca_camera`.  Tolerances: float64 paths to 1e-12 of
the largest output (sums of ~250 float64 products); float32 paths to 1e-5 (a few float32 ulps,
2^-24 ~ 6e-8, of each of ~250 terms of size up to the largest output).  Weight counts P that are
and are not multiples of 4 cover both passes of the accumulation.
"""

from __future__ import annotations


import numpy as np
import pytest

from prtkit.brdf.exit_matrix import brdf_matrix, exit_frames
from prtkit.brdf.lobes import cosine_lobe
from prtkit.brdf.model import resolve_brdf
from prtkit.brdf.response import build_response, normalised_normals
from prtkit.relight.exit_transfer import local_views, shade_reference
from prtkit.relight.glossy_kernels import exit_shade_fast, glossy_cpca_camera, padded_table

TOL = {"float64": 1e-12, "float32": 1e-5}


def scene(V=300, K=7, P=8, seed=0):
    """Rows on a unit sphere (normal = position, some views below the surface), CPCA labels and
    weights; a camera outside the sphere."""
    rng = np.random.default_rng(seed)
    n = rng.normal(size=(V, 3))
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    cluster = rng.integers(0, K, V).astype(np.int32)
    weights = rng.normal(size=(V, P)).astype(np.float32)
    return n, n.copy(), cluster, weights, np.array([0.7, 1.9, 2.3])


def reconstruct(U, cluster, weights):
    """``U[k, 0] + sum_j w_j U[k, j+1]`` per row, float64 numpy: ``(V, 3, R)``."""
    Uk = U[cluster]
    return Uk[:, 0] + np.einsum("vp,vpcr->vcr", weights.astype(np.float64), Uk[:, 1:])


def close(a, b, tol):
    np.testing.assert_allclose(a, b, rtol=0, atol=tol * np.abs(b).max())


BRDFS = [dict(brdf="phong", exponent=24.0, specular=0.3),
         dict(brdf="ggx", roughness=0.4, specular=[0.9, 0.5, 0.2])]     # grey transfer: Q = 2


@pytest.mark.parametrize("P", [8, 5, 3, 0])
@pytest.mark.parametrize("kw", BRDFS)
@pytest.mark.parametrize("precision", ["float64", "float32"])
def test_exit_fast_matches_numpy_reference(P, kw, precision):
    pos, nrm, cluster, weights, cam = scene(P=P, seed=P)
    bm = brdf_matrix(resolve_brdf(None, **kw), 4, 1)
    frames = exit_frames(nrm.astype(np.float32))
    K = int(cluster.max()) + 1
    U = np.random.default_rng(1).normal(size=(K, P + 1, 3, bm.n_rows))
    E = reconstruct(U, cluster, weights)
    alb = np.random.default_rng(2).uniform(0.2, 0.8, (len(pos), 3))
    views = {"camera": dict(positions=pos, camera=cam), "view_dirs": dict(view_dirs=nrm[::-1].copy())}
    for name, v in views.items():
        vl = local_views(frames, pos, camera=cam) if name == "camera" else local_views(frames, None, view_dirs=v["view_dirs"])
        assert (vl[:, 2] <= 0).any() and (vl[:, 2] > 0).any()         # both sides of the surface
        irr, spec = shade_reference(E, vl, bm)
        i2, s2 = exit_shade_fast(cluster, weights, U, frames, bm, precision=precision, **v)
        close(i2, irr, TOL[precision])
        close(s2, spec, TOL[precision])
        fused = exit_shade_fast(cluster, weights, U, frames, bm, albedo=alb, precision=precision, **v)
        close(fused, alb * irr + spec, TOL[precision])
        assert np.all(s2[vl[:, 2] <= 0] == 0.0)                        # no exit radiance below


@pytest.mark.parametrize("precision", ["float64", "float32"])
def test_threads_give_the_same_bytes(precision):
    pos, nrm, cluster, weights, cam = scene(V=513, P=8)
    bm = brdf_matrix(resolve_brdf(None, brdf="phong"), 4, 1)
    frames = exit_frames(nrm.astype(np.float32))
    rng = np.random.default_rng(3)
    U = rng.normal(size=(7, 9, 3, bm.n_rows))
    a = [exit_shade_fast(cluster, weights, U, frames, bm, positions=pos, camera=cam, threads=t, precision=precision)
         for t in (1, 2)]
    for x, y in zip(*a):
        assert x.tobytes() == y.tobytes()
    Ui = rng.normal(size=(7, 9, 3, 16))
    brdf = resolve_brdf(None, brdf="phong")
    b = [glossy_cpca_camera(cluster, weights, Ui, nrm, cosine_lobe(nrm, 4), brdf, positions=pos, camera=cam,
                            albedo=np.ones((len(pos), 3)), threads=t, precision=precision) for t in (1, 2)]
    assert b[0].tobytes() == b[1].tobytes()


def incident_reference(U, cluster, weights, nrm, v, brdf, order):
    resp = build_response(nrm, v, order, brdf)
    return resp, resp.apply(reconstruct(U, cluster, weights))


@pytest.mark.parametrize("P", [8, 6, 1])
@pytest.mark.parametrize("precision", ["float64", "float32"])
def test_phong_camera_kernel_is_the_incident_form(P, precision):
    # The response formed in the row loop == build_response's Phong lobe rotated to the mirror
    # direction (numpy rotate_zonal) and cosine lobe, applied to the reconstructed radiance.
    order = 5
    pos, nrm, cluster, weights, cam = scene(P=P, seed=10 + P)
    nrm = normalised_normals(nrm.astype(np.float32))
    K = int(cluster.max()) + 1
    U = np.random.default_rng(4).normal(size=(K, P + 1, 3, order * order))
    brdf = resolve_brdf(None, brdf="phong", exponent=16.0, specular=[0.3, 0.2, 0.1])
    d = cosine_lobe(nrm, order)
    v = cam[None] - pos
    v /= np.linalg.norm(v, axis=1, keepdims=True)
    assert (np.einsum("vi,vi->v", nrm, v) <= 0).any()                     # some rows face away
    for kw, vd in ((dict(positions=pos, camera=cam), v), (dict(view_dirs=nrm[::-1].copy()), nrm[::-1].copy())):
        _, (irr, spec) = incident_reference(U, cluster, weights, nrm, vd, brdf, order)
        i2, s2 = glossy_cpca_camera(cluster, weights, U, nrm, d, brdf, precision=precision, **kw)
        close(i2, irr, TOL[precision])
        close(s2, spec, TOL[precision])
    alb = np.random.default_rng(5).uniform(0.2, 0.8, (len(pos), 3))
    _, (irr, spec) = incident_reference(U, cluster, weights, nrm, v, brdf, order)
    close(glossy_cpca_camera(cluster, weights, U, nrm, d, brdf, positions=pos, camera=cam, albedo=alb,
                             precision=precision), alb * irr + spec, TOL[precision])
    nod = resolve_brdf(None, brdf="phong", exponent=16.0, diffuse=False)     # no diffuse term
    i3, s3 = glossy_cpca_camera(cluster, weights, U, nrm, None, nod, positions=pos, camera=cam, precision=precision)
    _, (_, spec3) = incident_reference(U, cluster, weights, nrm, v, nod, order)
    assert np.all(i3 == 0.0)
    close(s3, spec3, TOL[precision])


def test_camera_on_a_vertex_gives_nan_rows():
    pos, nrm, cluster, weights, _ = scene(P=4)
    bm = brdf_matrix(resolve_brdf(None, brdf="phong"), 4, 1)
    U = np.random.default_rng(8).normal(size=(7, 5, 3, bm.n_rows))
    out = exit_shade_fast(cluster, weights, U, exit_frames(nrm.astype(np.float32)), bm, positions=pos,
                          camera=pos[9].copy(), albedo=np.ones((len(pos), 3)))
    assert np.isnan(out[9]).all() and np.isfinite(np.delete(out, 9, axis=0)).all()
    Ui = np.random.default_rng(9).normal(size=(7, 5, 3, 16))
    out = glossy_cpca_camera(cluster, weights, Ui, nrm, cosine_lobe(nrm, 4), resolve_brdf(None, brdf="phong"),
                             positions=pos, camera=pos[9].copy(), albedo=np.ones((len(pos), 3)))
    assert np.isnan(out[9]).all() and np.isfinite(np.delete(out, 9, axis=0)).all()


def test_padded_table_layout():
    U = np.arange(2 * 3 * 3 * 5, dtype=np.float64).reshape(2, 3, 3, 5)
    t = padded_table(U, "float32")
    assert t.shape == (2, 3, 16) and t.dtype == np.float32
    np.testing.assert_array_equal(t[:, :, :15], U.reshape(2, 3, 15))
    assert np.all(t[:, :, 15:] == 0)


def test_exit_relighter_precision_on_a_compressed_bundle():
    # The engine the Relighter runs: float64 (default) and float32 passes against its numpy route.
    import prtkit
    from prtkit.bundle import Bundle
    from prtkit.errors import InputError
    from prtkit.relight.exit_transfer import ExitRelighter

    V, order = 200, 4
    pos, nrm, *_ = scene(V=V, seed=30)
    rng = np.random.default_rng(31)
    n2 = order * order
    T = (np.eye(n2)[None, None] * 0.6 + rng.normal(size=(V, 1, n2, n2)) * 0.1).astype(np.float32)
    b = Bundle({"kind": "glossy", "basis": "sh", "order": order, "channels": 1},
               {"positions": pos.astype(np.float32), "normals": nrm.astype(np.float32),
                "faces": np.zeros((0, 3), np.uint32), "albedo": rng.uniform(0.2, 0.8, (V, 3)).astype(np.float32),
                "transfer": T})
    c = prtkit.compress(b, clusters=5, pca=6, seed=0, glossy_form="exit")
    brdf = resolve_brdf(None)
    l = rng.normal(size=(n2, 3))
    cam = np.array([0.4, 2.2, 1.7])
    ref = ExitRelighter(c, brdf, True, kernel="numpy").frame(l, camera=cam, albedo=c.albedo.astype(np.float64))
    for prec in ("float64", "float32"):
        got = ExitRelighter(c, brdf, True, precision=prec).frame(l, camera=cam, albedo=c.albedo.astype(np.float64))
        close(got, ref, TOL[prec])
    with pytest.raises(InputError, match="precision"):
        ExitRelighter(c, brdf, True, precision="float16")
