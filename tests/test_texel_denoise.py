"""Denoising of texel bakes (issue 23, "Lightmap quality": noise).

* Two charts side by side in the world (two coplanar quads 0.05 apart) holding different
  constants come back exactly: the filter never mixes charts - and the same filter with the chart
  guide switched off (one chart id for all) does mix them, so the test can fail.
* A field linear in world position comes back unchanged on a planar chart and on a curved one (a
  sphere: the gradient is fit in 3-D offsets), a constant too.
* On a convex sphere (exact transfer: the unshadowed one) a 64-sample bake's error against the
  exact transfer falls by more than the half the 5 x 5 kernel guarantees at least (<= 0.6 x), and
  the denoised bake is the same bytes for any chunking.
* On a curved chart the filter keeps less of a white noise than the local linear fit at the centre
  did (0.49 of its amplitude on the test sphere, 0.36 with the gradient-corrected mean; an ideal
  5 x 5 B3 mean keeps 0.27): the gradient comes from a wider window.
* With the prior (the unshadowed transfer, quadratic in the normal in band 2) that transfer comes
  back exactly on a sphere, which the filter without the prior blurs; on a convex sphere, whose
  exact transfer is the prior, a bake's denoised error is then at most 0.45 of its raw error.
* The caller's guide arrays are left as given (the levels write the guide's next level in turn).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import trimesh

import prtkit


def _layout(mesh, texels):
    from prtkit.baking.options import BakeOptions
    from prtkit.baking.texels import texel_rows
    from prtkit.mesh import load_mesh, resolve_albedo

    m = load_mesh(mesh)
    return texel_rows(m, resolve_albedo(m, BakeOptions().albedo_spec), texels)


@pytest.fixture(scope="module")
def two_quads():
    """Two unit quads at x in [0, 1] and [1.05, 2.05] (y = 0, facing +Y): two charts."""
    v = np.array([[0, 0, 0], [0, 0, 1], [1, 0, 1], [1, 0, 0]], float)
    f = np.array([[0, 1, 2], [0, 2, 3]])
    q = trimesh.Trimesh(np.vstack([v, v + [1.05, 0, 0]]), np.vstack([f, f + 4]), process=False)
    rows = _layout(q, 48)
    assert rows.atlas.n_charts == 2
    return rows


@pytest.fixture(scope="module")
def sphere():
    return trimesh.creation.uv_sphere(radius=1.0, count=[12, 12])


def _denoise(rows, values, levels, chart=None):
    from prtkit.baking.denoise import denoise_atlas

    s, a = rows.samples, rows.atlas
    ch = a.chart[s.face] if chart is None else chart
    return denoise_atlas(values, s.texel_coords, s.positions, s.normals, ch, a.width, a.height,
                         1.0 / a.texels_per_unit, levels)


def test_the_denoiser_never_mixes_charts(two_quads):
    rows = two_quads
    chart = rows.atlas.chart[rows.samples.face]
    values = np.where(chart == 0, 1.0, 5.0)[:, None, None] * np.array([1.0, -2.0, 0.5])     # (R, 1, 3)
    out = _denoise(rows, values, 3)
    np.testing.assert_allclose(out, values, rtol=1e-12, atol=1e-12)
    # without the chart guide the same filter mixes the two constants across the gutter
    mixed = _denoise(rows, values, 3, chart=np.zeros_like(chart))
    assert np.max(np.abs(mixed - values)) > 0.1


@pytest.mark.parametrize("shape", ["plane", "sphere"])
def test_a_linear_field_comes_back_unchanged(two_quads, sphere, shape):
    rows = two_quads if shape == "plane" else _layout(sphere, 64)
    p = rows.samples.positions
    field = np.stack([p @ [0.7, -0.3, 0.2] + 2.0, np.full(len(p), 3.0)], axis=1)     # linear, constant
    out = _denoise(rows, field, 3)
    np.testing.assert_allclose(out, field, rtol=0, atol=1e-9)


def test_denoising_a_sphere_bake_lowers_its_error_and_is_deterministic(sphere):
    from prtkit.sh.zonal import clamped_cosine_zh, rotate_zonal

    kw = dict(order=2, samples=64, texels=64, workers=1)
    raw = prtkit.bake(sphere, **kw)
    dn = prtkit.bake(sphere, denoise=1, **kw)
    rows = _layout(sphere, 64)
    assert np.array_equal(rows.samples.texel_coords, dn.texel_coords)
    exact = rotate_zonal(clamped_cosine_zh(2), rows.samples.normals) / math.pi
    e_raw = np.sqrt(np.mean((raw.transfer[:, 0].astype(np.float64) - exact) ** 2))
    e_dn = np.sqrt(np.mean((dn.transfer[:, 0].astype(np.float64) - exact) ** 2))
    assert e_dn <= 0.6 * e_raw, (e_dn, e_raw)
    assert dn.meta["lightmap_filters"]["denoise"]["levels"] == 1
    again = prtkit.bake(sphere, denoise=1, chunk_size=211, **kw)
    assert again.transfer.tobytes() == dn.transfer.tobytes()


def _white_noise_gain(rows, levels):
    rng = np.random.default_rng(0)
    noise = rng.standard_normal((rows.samples.positions.shape[0], 8))
    return float(np.sqrt(np.mean(_denoise(rows, noise, levels) ** 2)))


def test_the_filter_keeps_less_noise_on_a_curved_chart(sphere):
    rows = _layout(sphere, 64)
    # unit white noise over ~1800 texels x 8 columns: its RMS is known to ~1 %; the local linear
    # fit at the centre kept 0.49 of it, the gradient-corrected mean 0.36 (the 5 x 5 mean: 0.27)
    assert _white_noise_gain(rows, 1) <= 0.42
    assert _white_noise_gain(rows, 2) <= 0.27


def test_the_prior_is_never_blurred(sphere):
    from prtkit.baking.denoise import denoise_atlas, unshadowed_transfer

    rows = _layout(sphere, 64)
    s, a = rows.samples, rows.atlas
    args = (s.texel_coords, s.positions, s.normals, a.chart[s.face], a.width, a.height, 1.0 / a.texels_per_unit)
    u = unshadowed_transfer(s.normals, 3)                  # band 2: quadratic in the normal
    np.testing.assert_allclose(denoise_atlas(u, *args, 2, prior=u), u, rtol=0, atol=1e-12)
    # without the prior the linear fits flatten band 2's curvature
    assert np.max(np.abs(denoise_atlas(u, *args, 2) - u)) > 1e-3
    # a linear field plus the prior: both come back
    lin = (s.positions @ [0.7, -0.3, 0.2] + 2.0)[:, None] + u
    np.testing.assert_allclose(denoise_atlas(lin, *args, 2, prior=u), lin, rtol=0, atol=1e-9)


def test_denoising_a_convex_sphere_leaves_less_than_half_its_error(sphere):
    # the exact transfer of a convex sphere is the prior, so the filter sees pure noise: a 5 x 5
    # mean keeps ~0.3 of a white noise's amplitude (0.36 on this sphere's charts), bound 0.45
    from prtkit.sh.zonal import clamped_cosine_zh, rotate_zonal

    kw = dict(order=2, samples=64, texels=64, workers=1)
    raw = prtkit.bake(sphere, **kw)
    dn = prtkit.bake(sphere, denoise=1, **kw)
    rows = _layout(sphere, 64)
    exact = rotate_zonal(clamped_cosine_zh(2), rows.samples.normals) / math.pi
    e_raw = np.sqrt(np.mean((raw.transfer[:, 0].astype(np.float64) - exact) ** 2))
    e_dn = np.sqrt(np.mean((dn.transfer[:, 0].astype(np.float64) - exact) ** 2))
    assert e_dn <= 0.45 * e_raw, (e_dn, e_raw)
    assert dn.meta["lightmap_filters"]["denoise"]["prior"] == "unshadowed transfer"


def test_the_callers_guide_is_left_as_given(two_quads):
    from prtkit.baking.denoise import denoise_atlas

    rows = two_quads
    s, a = rows.samples, rows.atlas
    R = s.positions.shape[0]
    guide = np.linspace(0.2, 0.9, R)
    var = np.full(R, 1e-3)
    g0, v0 = guide.copy(), var.copy()
    denoise_atlas(np.ones((R, 2)), s.texel_coords, s.positions, s.normals, a.chart[s.face], a.width, a.height,
                  1.0 / a.texels_per_unit, 3, guide, var)
    assert np.array_equal(guide, g0) and np.array_equal(var, v0)
