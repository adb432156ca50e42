"""Denoising a texel bake: an edge-aware a-trous filter over the lightmap's coefficient maps.

A texel's transfer is a Monte Carlo estimate from ``samples`` directions, and neighbouring texels'
estimates have errors of their own (each row rotates the shared Sobol' set by its own azimuth), so
averaging nearby texels of the same surface trades noise for blur.  The filter runs on the
**transfer coefficients** (every channel and coefficient with the same weights): the filtered
transfer is a weighted combination of baked rows, and exit radiance is linear in the transfer, so
one pass denoises the radiance of every lighting.

The filter is the edge-avoiding a-trous wavelet transform (Dammertz et al., "Edge-Avoiding
A-Trous Wavelet Transform for fast Global Illumination Filtering", HPG 2010) applied over the
atlas instead of the screen: level ``k`` (k = 0 .. levels-1) combines the 5 x 5 texels at offsets
``{-2, -1, 0, 1, 2} x 2^k`` with the B3-spline weights ``h = (1, 4, 6, 4, 1) / 16`` per axis times
guides taken from the texels' surface points (never from the atlas distance alone):

* **chart**: a texel of another chart weighs 0 - charts are apart on the surface (or on the other
  side of a seam), whatever their distance in the atlas, so the filter never mixes charts;
* **plane**: ``exp(-(n_r . (p_q - p_r))^2 / (2 sigma_plane^2))``, ``sigma_plane`` = one texel's
  world size times the level's step: taps off the tangent plane (a fold, another layer of the
  same chart) fade out;
* **normal**: ``max(0, n_r . n_q) ^ NORMAL_POWER``: taps across a geometric edge (a crease inside a
  chart) fade out, back-facing ones are dropped;
* **visibility** (optional, :func:`visibility_guide`): ``exp(-(p_q - p_r)^2 / (2 k^2 (var_q +
  var_r)))`` with ``p`` a row's visible cosine fraction and ``var`` its binomial sampling variance:
  taps whose visibility differs by more than the noise explains (the far side of a shadow edge)
  fade out, so a shadow is blurred less where the bake has enough samples to show it.  As in SVGF
  (Schied et al. 2017) each level filters the guide too and carries its variance on
  (``sum w^2 var / (sum w)^2``), so the coarser levels, whose input is already smoother, stop at
  smaller differences.

Each level takes the taps' weighted mean **corrected along a local gradient** (the
gradient-corrected mean of :func:`_atrous_level`): the mean of the 5 x 5 taps sits at their weighted
mean offset ``m`` (3-D, in the centre's tangent frame), not at the centre - where the taps are
one-sided (a chart border, a guide cutting taps away) and on a curved chart, whose taps all lie
below its tangent plane (a sphere's transfer follows its normal, a linear function of position) -
so the level returns ``mean - g . m``, with ``g`` the weighted least-squares gradient of a wider
window (the 5 x 5 plus the even offsets out to 4 steps, :data:`GRADIENT_RADIUS`).  The result is
a weighted sum of the taps whose coefficients come from the geometry and the guide alone, worked
out once per texel and applied to every column.  Fitting the gradient over the 5 x 5
taps themselves (the local linear fit at the centre) is the same formula with a noisier ``g``: on
a curved chart the taps spread along the normal only as the square of their distance, and
extrapolating the fit to the centre along that thin spread amplified the noise (that fit kept 0.51
of a white noise's amplitude on the held scene's ball, the wider gradient 0.36, the plain 5 x 5
mean 0.31 - but the mean flattens the ball).  The gradient reaches ``GRADIENT_RADIUS`` steps, so
a level-``L`` result depends on texels up to ``4 (2^L - 1)`` away, through ``g . m`` only (``m``
is small away from borders).
A field linear in world position, on any chart, comes back unchanged (its gradient is exact on
any window that spans it), a constant too (tested).

**Prior** (diffuse SH bakes, :func:`unshadowed_transfer`): the filter runs on the transfer minus
the unshadowed transfer of each texel's normal, known in closed form, and adds it back: the part
of the transfer that curves with the surface is never blurred, and the filter sees only the
occlusion (and interreflection), smoother and zero where nothing is in sight.  It is SVGF's
demodulation of the albedo, with the known factor additive here.  The output is ``F(T - U) + U``:
the same weights for every coefficient, so still one pass for every lighting.

What it costs.  The spatial guides do not see the lighting, so whatever varies faster than the
footprint (``2 (2^levels - 1)`` texels each side) is blurred: a contact shadow's core is filled in
(measured in benchmarks/bench_lightmap_quality.py, docs/texels.md "Denoising").  The filter is off
by default for that reason: a bake is unbiased unless the user asks for the trade.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from ..errors import InputError

#: Largest number of a-trous levels (footprint 2 (2^5 - 1) = 62 texels each side).
MAX_LEVELS = 5
#: Levels of ``denoise=True`` / ``--denoise`` without a value (footprint 2 texels each side: the
#: level that lowered the error of a 256-sample bake most, benchmarks/bench_lightmap_quality.py).
DEFAULT_LEVELS = 1
#: Exponent of the normal guide (a tap whose normal is 20 degrees off weighs 0.61, 45 degrees off 0.06,
#: across a 60-degree crease 0.004).
NORMAL_POWER = 8.0
#: The B3-spline weights of the a-trous transform, offsets -2..2.
_H = np.array([1.0, 4.0, 6.0, 4.0, 1.0]) / 16.0
#: Smallest spread of the taps, relative to their spread in the tangent plane, that the linear fit
#: uses (numerical only: a flat chart's normal direction, ~1e-30, drops out; real curvature stays).
_SPAN = 1e-9
#: Half-width, in taps of the level's step, of the window each level's gradient is fit over: the
#: level's own 5 x 5 taps plus the even offsets out to +-4 (41 taps; each outer one stands for a
#: 2 x 2 block of the dense 9 x 9 and weighs :data:`OUTER_WEIGHT` x its tent weight).  Wide enough
#: that the normal direction of a curved chart spreads (it grows as the square of the distance),
#: so the gradient that moves the 5 x 5 mean back to the centre is not noisier than the mean
#: (benchmarks/bench_lightmap_quality.py); the dense 9 x 9 gave the same errors at ~3x the time.
GRADIENT_RADIUS = 4
#: Weight of an outer gradient tap relative to its tent weight (the 2 x 2 texels it stands for).
OUTER_WEIGHT = 4.0
#: Width of the range guide in standard deviations of the guide's noise.
RANGE_SIGMAS = 3.0


def check_denoise(denoise) -> int:
    """``denoise`` as a number of levels: None/False/0 -> 0 (off), True -> DEFAULT_LEVELS, 1..5."""
    if denoise is None or denoise is False:
        return 0
    if denoise is True:
        return DEFAULT_LEVELS
    if not isinstance(denoise, (int, np.integer)) or not 0 <= int(denoise) <= MAX_LEVELS:
        raise InputError(f"denoise must be an integer number of a-trous levels in [0, {MAX_LEVELS}] "
                         f"(0: off; True: {DEFAULT_LEVELS}), got {denoise!r}")
    return int(denoise)


@numba.njit(cache=True)
def _tangent_frame(n):
    """Two unit tangents orthogonal to the unit normal ``n`` (Duff et al. 2017, branchless ONB)."""
    sign = 1.0 if n[2] >= 0.0 else -1.0
    a = -1.0 / (sign + n[2])
    b = n[0] * n[1] * a
    return (1.0 + sign * n[0] * n[0] * a, sign * b, -sign * n[0]), (b, sign + n[1] * n[1] * a, -n[1])


@numba.njit(cache=True, inline="always")
def _tap_weight(r, q, n, pos, nrm, chart, guide, var, inv2s2, hw, normal_power, range_sigmas, guided):
    """Weight of tap ``q`` for centre ``r`` (the module docstring's guides) and its offset along
    ``n``: ``(w, dp)``, ``w`` = 0 for another chart or a back-facing tap.  ``hw`` is the spatial
    (B3-spline or tent) weight of the tap's atlas offset."""
    if chart[q] != chart[r]:
        return 0.0, 0.0
    cn = n[0] * nrm[q, 0] + n[1] * nrm[q, 1] + n[2] * nrm[q, 2]
    if cn <= 0.0:
        return 0.0, 0.0
    dp = n[0] * (pos[q, 0] - pos[r, 0]) + n[1] * (pos[q, 1] - pos[r, 1]) + n[2] * (pos[q, 2] - pos[r, 2])
    e = dp * dp * inv2s2
    if guided:
        dg = guide[q] - guide[r]
        e += dg * dg / (2.0 * range_sigmas * range_sigmas * (var[q] + var[r]))
    if normal_power == 8.0:
        c2 = cn * cn
        c4 = c2 * c2
        return hw * math.exp(-e) * (c4 * c4), dp
    return hw * math.exp(-e) * cn ** normal_power, dp


@numba.njit(cache=True, inline="always")
def _offset(r, q, t1, t2, dp, pos, texel_size, off):
    """Tap ``q``'s offset from ``r`` in ``r``'s tangent frame (t1, t2, n), texel units, into ``off``."""
    dx = pos[q, 0] - pos[r, 0]
    dy = pos[q, 1] - pos[r, 1]
    dz = pos[q, 2] - pos[r, 2]
    off[0] = (t1[0] * dx + t1[1] * dy + t1[2] * dz) / texel_size
    off[1] = (t2[0] * dx + t2[1] * dy + t2[2] * dz) / texel_size
    off[2] = dp / texel_size


@numba.njit(cache=True, inline="always")
def _gather_taps(r, imap, coords, pos, nrm, chart, guide, var, step, texel_size, h, radius, outer_weight,
                 normal_power, range_sigmas, guided, qs, wl, wg, offs, mom):
    """Row ``r``'s taps (:func:`_atrous_level`): their rows ``qs``, level weights ``wl``, gradient
    weights ``wg``, offsets ``offs``, and into ``mom`` the moments ``(sum wg, sum wl, sum wl guide,
    sum wl^2 var, sum wg d (3), sum wl d (3), sum wg d d^T (9))``; returns the number of taps."""
    H, W = imap.shape
    sigma = texel_size * step
    inv2s2 = 1.0 / (2.0 * sigma * sigma)
    i0, j0 = coords[r, 0], coords[r, 1]
    n = nrm[r]
    t1, t2 = _tangent_frame(n)
    off = np.empty(3)
    mom[:] = 0.0
    cnt = 0
    for a in range(-radius, radius + 1):
        ii = i0 + a * step
        if ii < 0 or ii >= H:
            continue
        for b in range(-radius, radius + 1):
            jj = j0 + b * step
            if jj < 0 or jj >= W:
                continue
            inner = abs(a) <= 2 and abs(b) <= 2
            if not inner and (a % 2 != 0 or b % 2 != 0):
                continue
            q = imap[ii, jj]
            if q < 0:
                continue
            f, dp = _tap_weight(r, q, n, pos, nrm, chart, guide, var, inv2s2, 1.0, normal_power, range_sigmas, guided)
            if f == 0.0:
                continue
            _offset(r, q, t1, t2, dp, pos, texel_size, off)
            tg = (radius + 1.0 - abs(a)) * (radius + 1.0 - abs(b)) * f * (1.0 if inner else outer_weight)
            tl = h[a + 2] * h[b + 2] * f if inner else 0.0
            qs[cnt] = q
            wl[cnt] = tl
            wg[cnt] = tg
            for k in range(3):
                offs[cnt, k] = off[k]
                mom[4 + k] += tg * off[k]
                mom[7 + k] += tl * off[k]
                for l in range(3):
                    mom[10 + 3 * k + l] += tg * off[k] * off[l]
            mom[0] += tg
            mom[1] += tl
            if guided:
                mom[2] += tl * guide[q]
                mom[3] += tl * tl * var[q]
            cnt += 1
    return cnt


@numba.njit(cache=True, inline="always")
def _tap_coefficients(cnt, wl, wg, offs, mom, span, coef):
    """The coefficients ``coef`` of row ``r``'s taps in its gradient-corrected mean (:func:`_atrous_level`)."""
    swg, swl = mom[0], mom[1]
    # the centre tap has weight > 0 (offset 0, its own normal, its own guide), so swl, swg > 0
    m0, m1, m2 = mom[7] / swl, mom[8] / swl, mom[9] / swl         # where the mean sits
    g0, g1, g2 = mom[4] / swg, mom[5] / swg, mom[6] / swg         # the gradient taps' mean offset
    a00 = mom[10] / swg - g0 * g0
    a01 = mom[11] / swg - g0 * g1
    a11 = mom[14] / swg - g1 * g1
    b0 = mom[12] / swg - g0 * g2
    b1 = mom[15] / swg - g1 * g2
    c = mom[18] / swg - g2 * g2
    tr = a00 + a11
    det = a00 * a11 - a01 * a01
    k0 = k1 = k2 = 0.0
    if tr > 0.0 and det > span * tr * tr:
        al0 = (a11 * m0 - a01 * m1) / det       # alpha = A^-1 m_t
        al1 = (a00 * m1 - a01 * m0) / det
        z0 = (a11 * b0 - a01 * b1) / det        # z = A^-1 b
        z1 = (a00 * b1 - a01 * b0) / det
        schur = c - (b0 * z0 + b1 * z1)
        beta = 0.0
        if schur > span * tr:
            beta = (m2 - (m0 * z0 + m1 * z1)) / schur
        # g . m = k . e with e = cov(v, d): k = (alpha - beta z, beta), from the block inverse of S
        k0, k1, k2 = al0 - beta * z0, al1 - beta * z1, beta
    for t in range(cnt):
        coef[t] = (wl[t] / swl - wg[t] * (k0 * (offs[t, 0] - g0) + k1 * (offs[t, 1] - g1)
                                            + k2 * (offs[t, 2] - g2)) / swg)


@numba.njit(cache=True)
def _atrous_level(src, out, coords, imap, pos, nrm, chart, guide, var, step, texel_size, h, radius, outer_weight,
                  normal_power, span, range_sigmas, gout, vout):
    """One a-trous level: each row's gradient-corrected weighted mean, and the guide's next level.

    For row ``r`` the taps are the texels at ``(a, b) x step``, ``|a|, |b| <= 2`` (the inner 5 x 5)
    or ``a, b`` even up to ``radius``; each has a guide factor (:func:`_tap_weight`) and an offset
    ``d_q`` (:func:`_offset`).  The level's mean weighs the inner 5 x 5 by the B3 spline, ``wl_q``,
    and sits at ``m = sum wl d / sum wl``; the gradient is the weighted least-squares fit over all
    the taps with tent weights ``wg_q = (radius + 1 - |a|) (radius + 1 - |b|)`` (x ``outer_weight``
    outside the inner 5 x 5) x the guide factor: with ``m_g`` their mean
    offset and ``S`` their offsets' covariance, ``g = S^-1 sum_q wg_q v_q (d_q - m_g) / sum wg``.
    ``S`` is solved by blocks, tangent plane first: the normal direction enters only when its
    spread left over from the plane (the Schur complement) exceeds ``span`` x the plane's - on a
    flat chart it has none and the gradient is planar; on a curved one it stays, so the gradient of
    a field linear in 3-D position is exact on a sphere too.  Taps that do not span the plane (a
    one-texel-wide chart, a lone tap): g = 0, the plain mean.

    The result ``mean - g . m`` is linear in the values with coefficients that depend on the
    geometry and the guide only, ``out[r] = sum_q c_q src[q]``, ``c_q = wl_q / sum wl - wg_q
    k . (d_q - m_g) / sum wg`` with ``k = S^-1 m`` (by the same blocks): the coefficients are worked
    out once per row and applied to every column in one pass over the taps.
    """
    R, D = src.shape
    guided = guide.shape[0] > 0
    ntap = (2 * radius + 1) * (2 * radius + 1)
    qs = np.empty(ntap, dtype=np.int64)
    wl = np.empty(ntap)
    wg = np.empty(ntap)
    offs = np.empty((ntap, 3))
    coef = np.empty(ntap)
    mom = np.empty(19)
    acc = np.empty(D)
    for r in range(R):
        cnt = _gather_taps(r, imap, coords, pos, nrm, chart, guide, var, step, texel_size, h, radius, outer_weight,
                           normal_power, range_sigmas, guided, qs, wl, wg, offs, mom)
        _tap_coefficients(cnt, wl, wg, offs, mom, span, coef)
        acc[:] = 0.0
        for t in range(cnt):
            q = qs[t]
            ct = coef[t]
            for d in range(D):
                acc[d] += ct * src[q, d]
        out[r, :] = acc
        if guided:
            # the next level's guide: this level's weighted mean of it, and that mean's variance
            # (independent errors: sum w^2 var / (sum w)^2), so later levels stop at smaller steps
            gout[r] = mom[2] / mom[1]
            vout[r] = mom[3] / (mom[1] * mom[1])


def denoise_atlas(values, texel_coords, positions, normals, chart, width: int, height: int, texel_size: float,
                  levels: int = DEFAULT_LEVELS, guide=None, guide_var=None, prior=None) -> np.ndarray:
    """Edge-aware a-trous filter of per-texel values (the module docstring's filter).

    Parameters
    ----------
    values : (R, ...) float
        Per-row values (transfer ``(R, C, n2)``, glossy ``(R, C, n2, n2)``, ...); every trailing
        component is filtered with the same weights.
    texel_coords : (R, 2) int
        (row, column) of each row's texel in the ``height x width`` atlas (one row per texel).
    positions, normals : (R, 3) float
        Each texel's surface point (world units) and unit normal.
    chart : (R,) int
        Chart of each row; rows of different charts never mix.
    texel_size : float > 0
        World size of a texel (``1 / atlas.texels_per_unit``): the plane guide's scale.
    levels : int, 0..MAX_LEVELS
        A-trous levels (0: the values unchanged, as float64).
    guide, guide_var : (R,) float, optional
        The range guide (a noisy scalar of each row, e.g. its visible cosine fraction) and the
        variance of its noise: a tap weighs ``exp(-(g_q - g_r)^2 / (2 k^2 (var_q + var_r)))``,
        k = :data:`RANGE_SIGMAS` (no range guide when None).
    prior : float array broadcasting to ``values``' shape, optional
        A known, noise-free part of the values (:func:`unshadowed_transfer`): the filter runs on
        ``values - prior`` and adds it back, so the prior itself is never blurred.

    Returns
    -------
    (R, ...) float64
    """
    levels = check_denoise(levels)
    x = np.asarray(values, dtype=np.float64)
    R = x.shape[0]
    src = np.array(x.reshape(R, -1), dtype=np.float64, order="C")      # a copy: the levels write in turn
    if levels == 0 or R == 0:
        return src.reshape(x.shape)
    if not (math.isfinite(texel_size) and texel_size > 0):
        raise InputError(f"texel_size must be a positive number of world units, got {texel_size!r}")
    known = None
    if prior is not None:
        known = np.broadcast_to(np.asarray(prior, dtype=np.float64), x.shape).reshape(R, -1)
        src -= known
    tc = np.ascontiguousarray(texel_coords, dtype=np.int64)
    imap = np.full((int(height), int(width)), -1, dtype=np.int64)
    imap[tc[:, 0], tc[:, 1]] = np.arange(R, dtype=np.int64)
    pos = np.ascontiguousarray(positions, dtype=np.float64)
    nrm = np.ascontiguousarray(normals, dtype=np.float64)
    ch = np.ascontiguousarray(chart, dtype=np.int64)
    # copies: the levels write the guide's next level in turn (the caller's arrays stay as given)
    g = np.zeros(0) if guide is None else np.array(guide, dtype=np.float64, order="C")
    gv = np.zeros(0) if guide is None else np.array(guide_var, dtype=np.float64, order="C")
    out = np.empty_like(src)
    g2, gv2 = np.empty_like(g), np.empty_like(gv)
    for k in range(levels):
        _atrous_level(src, out, tc, imap, pos, nrm, ch, g, gv, 1 << k, float(texel_size), _H, GRADIENT_RADIUS,
                      OUTER_WEIGHT, NORMAL_POWER, _SPAN, RANGE_SIGMAS, g2, gv2)
        src, out = out, src
        g, g2, gv, gv2 = g2, g, gv2, gv
    if known is not None:
        src += known
    return src.reshape(x.shape)


def unshadowed_transfer(normals, order: int) -> np.ndarray:
    """The prior of a diffuse SH bake: the transfer of an unoccluded receiver, ``(R, order^2)``.

    ``T_lm = (1/pi) int max(0, n . w) y_lm(w) dw`` = the clamped cosine about the row's normal
    ``n`` (:func:`prtkit.sh.zonal.clamped_cosine_zh`, turned by :func:`~prtkit.sh.zonal.rotate_zonal`)
    over pi - what a diffuse row estimates when nothing blocks its hemisphere, exactly, with no
    samples.  It varies with the normal (quadratically in band 2), so on a curved chart it is the
    part of the transfer a linear fit would flatten; subtracting it leaves the occlusion (and
    interreflection), which is smoother and zero where nothing is in sight.
    """
    from ..sh.zonal import clamped_cosine_zh, rotate_zonal

    return rotate_zonal(clamped_cosine_zh(int(order)), np.asarray(normals, dtype=np.float64)) / math.pi


def visibility_guide(direct, basis_is_sh: bool, samples: int) -> tuple[np.ndarray, np.ndarray]:
    """The range guide of a diffuse bake: ``(p (R,), var (R,))``.

    ``p`` is each row's shadowed transfer under constant unit radiance - the visible fraction of
    its cosine-weighted hemisphere, ``2 sqrt(pi) T_0`` in SH, the sum of the pixel coefficients in a
    cube-map basis - and ``var`` the variance of its estimate from ``samples`` cosine-distributed
    rays, the binomial ``p (1 - p) / N`` (an upper bound for the Sobol' set), floored at
    ``1 / N^2`` so that a fully visible texel still has a scale.

    ``direct`` : (R, 1, n2) float, the shadowed (direct) transfer.
    """
    d = np.asarray(direct, dtype=np.float64)
    p = d[:, 0, 0] * (2.0 * math.sqrt(math.pi)) if basis_is_sh else d[:, 0, :].sum(axis=1)
    q = np.clip(p, 0.0, 1.0)
    N = float(samples)
    return p, np.maximum(q * (1.0 - q), 1.0 / N) / N


def denoise_rows(values, rows, levels: int = DEFAULT_LEVELS, guide=None, guide_var=None,
                 prior=None) -> tuple[np.ndarray, dict]:
    """:func:`denoise_atlas` of a texel bake's rows (:class:`prtkit.baking.texels.TexelRows`).

    Returns ``(denoised (R, ...) float64, info)``, ``info`` the levels, footprint, guides and prior.
    """
    s, a = rows.samples, rows.atlas
    texel_size = 1.0 / float(a.texels_per_unit)
    out = denoise_atlas(values, s.texel_coords, s.positions, s.normals, np.asarray(a.chart)[s.face], a.width,
                        a.height, texel_size, levels, guide, guide_var, prior)
    info = {"method": "edge-avoiding a-trous, gradient-corrected mean", "gradient_radius": GRADIENT_RADIUS,
            "outer_weight": OUTER_WEIGHT,
            "prior": None if prior is None else "unshadowed transfer", "levels": int(levels),
            "footprint_texels": 2 * ((1 << int(levels)) - 1),
            "guides": "chart, tangent plane, normal" + (", visibility" if guide is not None else ""),
            "normal_power": NORMAL_POWER, "range_sigmas": RANGE_SIGMAS if guide is not None else None}
    return out, info
