"""Compiled kernels of :mod:`prtkit.relight.object_shadows`: the sphere cap integral per receiver.

The same arithmetic as the numpy reference (``cap_blocked_irradiance_reference``): for each
receiver, the cap of a sphere seen from it, the Gauss-Legendre x azimuth nodes in the cap's
frame, the SH basis at each node (:func:`_basis`) weighted by the clamped
cosine and the node weight, summed into one ``(m2,)`` vector, then dotted with the receiver's
incident SH.  At order 3 a cap wholly above the receiver's horizon takes the closed form of
:func:`_cap_moments3` instead (its moments; the nodes' value to round-off, some 120 operations
where the nodes take eight basis evaluations).  Nothing of shape ``(N, nodes, m2)`` is formed.
The receivers run in parallel in blocks of :data:`BLOCK` (one task each, with its own scratch);
every receiver is computed alone, so the bytes do not depend on the thread count.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

from ..sh.basis import Y00, Y1, Y2_X2Y2, Y2_XY, Y2_Z
from ..sh.basis_numba import basis_at

#: Receivers per parallel task (each task owns its scratch vectors).
BLOCK = 1024


@njit(cache=True, nogil=True, inline="always")
def _basis(order, x, y, z, tables, out):  # pragma: no cover - compiled
    """The SH basis at the unit direction (x, y, z) into ``out[:order**2]``: the closed-form
    polynomials at order 3 (the probes' usual order; :func:`prtkit.sh.basis` ``"closed_form"``),
    else the compiled recurrence :func:`prtkit.sh.basis_numba.basis_at`."""
    if order == 3:
        out[0] = Y00
        out[1] = Y1 * y
        out[2] = Y1 * z
        out[3] = Y1 * x
        out[4] = Y2_XY * x * y
        out[5] = Y2_XY * y * z
        out[6] = Y2_Z * (3.0 * z * z - 1.0)
        out[7] = Y2_XY * x * z
        out[8] = Y2_X2Y2 * (x * x - y * y)
    else:
        basis_at(order, x, y, z, tables[0], tables[1], tables[2], tables[3], out)


@njit(cache=True, nogil=True, boundscheck=False, inline="always")
def _cap_moments3(c, r, nx, ny, nz, ax, ay, az, na, sin_a, cos_a):  # pragma: no cover - compiled
    """``B (b0, b1, b2)`` of a cap of axis a and half-angle alpha lying wholly above the horizon
    of the normal n, order 3, in closed form (the exact nodes' value to round-off, tested).

    Above the horizon ``max(0, n . w) = n . w`` on the cap, and the order-3 basis is a polynomial
    of degree <= 2 in w, so ``acc_i = integral_cap (n . w) y_i(w) dw`` needs the cap's moments
    up to the third.  With ``w = t a + rho e(phi)`` (``rho = sqrt(1 - t^2)``, e a unit vector
    perpendicular to a), the odd powers of e vanish over phi and ``integral e e^T dphi = pi P``
    (``P = I - a a^T``), so over ``t in [c, 1]``, ``c = cos(alpha)``, ``k = 1 - c``::

        integral (n.w)         = pi sin^2(alpha) (n.a)                          = S0
        integral (n.w) w       = A2 (n.a) a + B2 P n
        integral (n.w) w w^T   = A3 (n.a) a a^T + B3 ((n.a) P + a (P n)^T + (P n) a^T)
        A2 = 2 pi (1 - c^3) / 3 = 2 pi k (1 + c + c^2) / 3     B2 = pi k^2 (2 + c) / 3
        A3 = pi (1 - c^4) / 2   = pi sin^2 (1 + c^2) / 2       B3 = pi sin^4 / 4

    (the coefficients factored so that none is a difference of nearly equal numbers for a small
    cap; ``k = sin^2 / (1 + c)``).
    The trace of the last is S0, as ``|w| = 1`` demands.  Nine basis sums from these, then one
    dot product per channel with the receiver's SH ``c[r] (9, 3)``: some 120 operations where
    the nodes take eight basis evaluations."""
    s2 = sin_a * sin_a
    k = s2 / (1.0 + cos_a)
    s0 = math.pi * s2 * na
    a2 = 2.0 * math.pi * k * (1.0 + cos_a + cos_a * cos_a) / 3.0 * na
    b2 = math.pi * k * k * (2.0 + cos_a) / 3.0
    a3 = 0.5 * math.pi * s2 * (1.0 + cos_a * cos_a) * na
    b3 = 0.25 * math.pi * s2 * s2
    px, py, pz = nx - na * ax, ny - na * ay, nz - na * az          # P n
    # integral (n.w) w, then the entries of integral (n.w) w w^T that the basis uses
    m1x, m1y, m1z = a2 * ax + b2 * px, a2 * ay + b2 * py, a2 * az + b2 * pz
    b3n = b3 * na
    mxy = a3 * ax * ay + b3n * (-ax * ay) + b3 * (ax * py + ay * px)
    myz = a3 * ay * az + b3n * (-ay * az) + b3 * (ay * pz + az * py)
    mxz = a3 * ax * az + b3n * (-ax * az) + b3 * (ax * pz + az * px)
    mzz = a3 * az * az + b3n * (1.0 - az * az) + b3 * (2.0 * az * pz)
    # xx - yy: P_xx - P_yy = ay^2 - ax^2
    mdd = a3 * (ax * ax - ay * ay) + b3n * (ay * ay - ax * ax) + b3 * 2.0 * (ax * px - ay * py)
    g0 = Y00 * s0
    g1, g2, g3 = Y1 * m1y, Y1 * m1z, Y1 * m1x
    g4, g5, g7 = Y2_XY * mxy, Y2_XY * myz, Y2_XY * mxz
    g6 = Y2_Z * (3.0 * mzz - s0)
    g8 = Y2_X2Y2 * mdd
    return (_dot9(c, r, 0, g0, g1, g2, g3, g4, g5, g6, g7, g8), _dot9(c, r, 1, g0, g1, g2, g3, g4, g5, g6, g7, g8),
            _dot9(c, r, 2, g0, g1, g2, g3, g4, g5, g6, g7, g8))


@njit(cache=True, nogil=True, boundscheck=False, inline="always")
def _dot9(c, r, ch, g0, g1, g2, g3, g4, g5, g6, g7, g8):  # pragma: no cover - compiled
    """``sum_i g_i c[r, i, ch]`` over the nine order-3 coefficients, in index order."""
    return (g0 * c[r, 0, ch] + g1 * c[r, 1, ch] + g2 * c[r, 2, ch] + g3 * c[r, 3, ch] + g4 * c[r, 4, ch]
            + g5 * c[r, 5, ch] + g6 * c[r, 6, ch] + g7 * c[r, 7, ch] + g8 * c[r, 8, ch])


@njit(cache=True, nogil=True, boundscheck=False, inline="always")
def _blocked(p, n, c, r, sphere, order, near, skip, nodes, tables, y, acc, closed):  # pragma: no cover - compiled
    """``B (b0, b1, b2)`` of receiver r under one ``sphere (4,)``: the module docstring of
    :mod:`prtkit.relight.object_shadows`; ``nodes`` = (xt, wt, cos phi, sin phi) of the exact caps
    then of the caps across the horizon, ``tables`` :func:`prtkit.sh.recurrence_tables`, ``y``
    and ``acc`` (m2,) scratch; ``closed``: an order-3 cap above the horizon takes
    :func:`_cap_moments3` (else the exact nodes, the same value to round-off)."""
    nx, ny, nz = n[r, 0], n[r, 1], n[r, 2]
    dx, dy, dz = sphere[0] - p[r, 0], sphere[1] - p[r, 1], sphere[2] - p[r, 2]
    dist = math.sqrt(dx * dx + dy * dy + dz * dz)
    rad = sphere[3]
    if dist <= rad:
        return np.inf, np.inf, np.inf                      # inside the sphere: fully blocked
    dd = max(dist, 1e-300)
    sin_a = rad / dd
    ax, ay, az = dx / dd, dy / dd, dz / dd
    na = nx * ax + ny * ay + nz * az
    m2 = order * order
    if not na > -sin_a or dist >= skip * rad:
        return 0.0, 0.0, 0.0                               # below the horizon, or too far to matter
    if dist >= near * rad:
        # small cap: one node at its axis; 1 - cos(alpha) = sin^2 / (1 + cos) keeps it accurate
        s2 = sin_a * sin_a
        g = 2.0 * math.pi * s2 / (1.0 + math.sqrt(1.0 - s2)) * max(na, 0.0)
        _basis(order, ax, ay, az, tables, y)
        l0 = l1 = l2 = 0.0
        for i in range(m2):
            l0 += y[i] * c[r, i, 0]
            l1 += y[i] * c[r, i, 1]
            l2 += y[i] * c[r, i, 2]
        return g * l0, g * l1, g * l2
    cos_a = math.sqrt(max(1.0 - sin_a * sin_a, 0.0))
    if na >= sin_a and order == 3 and closed:             # above the horizon, order 3: the moments
        return _cap_moments3(c, r, nx, ny, nz, ax, ay, az, na, sin_a, cos_a)
    if na >= sin_a:                                        # the whole cap above the horizon: exact nodes
        xt, wt, cp, sp = nodes[0], nodes[1], nodes[2], nodes[3]
    else:
        xt, wt, cp, sp = nodes[4], nodes[5], nodes[6], nodes[7]
    # the cap's frame (a, u, v), the same helper axis as the reference
    hx, hy = (0.0, 1.0) if abs(ay) < 0.9 else (1.0, 0.0)
    ux, uy, uz = hy * az, -hx * az, hx * ay - hy * ax
    un = math.sqrt(ux * ux + uy * uy + uz * uz)
    ux, uy, uz = ux / un, uy / un, uz / un
    vx, vy, vz = ay * uz - az * uy, az * ux - ax * uz, ax * uy - ay * ux
    for i in range(m2):
        acc[i] = 0.0
    dphi = 2.0 * math.pi / cp.shape[0]
    for j in range(xt.shape[0]):
        t = cos_a + (1.0 - cos_a) * xt[j]
        s = math.sqrt(max(1.0 - t * t, 0.0))
        weight = (1.0 - cos_a) * wt[j] * dphi
        for q in range(cp.shape[0]):
            wx = t * ax + s * (cp[q] * ux + sp[q] * vx)
            wy = t * ay + s * (cp[q] * uy + sp[q] * vy)
            wz = t * az + s * (cp[q] * uz + sp[q] * vz)
            # (t, s) and (a, u, v) are orthonormal: w is a unit vector to round-off (the reference
            # renormalises it; the difference is below 1e-15)
            cosine = wx * nx + wy * ny + wz * nz
            if cosine <= 0.0:
                continue                                   # below the receiver's horizon
            cw = cosine * weight
            _basis(order, wx, wy, wz, tables, y)
            for i in range(m2):
                acc[i] += cw * y[i]
    b0 = b1 = b2 = 0.0
    for i in range(m2):
        b0 += acc[i] * c[r, i, 0]
        b1 += acc[i] * c[r, i, 1]
        b2 += acc[i] * c[r, i, 2]
    return b0, b1, b2


@njit(cache=True, nogil=True, boundscheck=False, parallel=True)
def blocked_kernel(p, n, c, sphere, order, near, skip, nodes, tables, out, closed=True):  # pragma: no cover - compiled
    """``out (N, 3)`` float64: B of one ``sphere (4,)`` at receivers ``p, n (N, 3)`` with incident
    SH ``c (N, m2, 3)`` (:func:`_blocked`; ``closed=False`` keeps the node quadrature everywhere)."""
    N = p.shape[0]
    for b in prange((N + BLOCK - 1) // BLOCK):
        y = np.empty(order * order)
        acc = np.empty(order * order)
        for r in range(b * BLOCK, min(N, (b + 1) * BLOCK)):
            b0, b1, b2 = _blocked(p, n, c, r, sphere, order, near, skip, nodes, tables, y, acc, closed)
            out[r, 0] = b0
            out[r, 1] = b1
            out[r, 2] = b2


@njit(cache=True, nogil=True, inline="always")
def _kept(B, E):  # pragma: no cover - compiled
    """The fraction ``clip(1 - B / E, 0, 1)`` a receiver of irradiance E keeps (1 where E <= 0)."""
    if not E > 0.0:
        return 1.0
    return min(max(1.0 - B / E, 0.0), 1.0)


@njit(cache=True, nogil=True, boundscheck=False, parallel=True)
def factor_kernel(p, n, c, spheres, factors, order, near, skip, nodes, tables, out, closed=True):  # pragma: no cover - compiled
    """``out (N, 3)`` float64: ``prod_j clip(1 - B_j / E, 0, 1)`` over ``spheres (K, 4)``, with
    ``E = y(n) . (factors * c)`` the irradiance (``factors (m2,)`` the clamped cosine's Funk-Hecke
    factors per coefficient; ``closed`` as in :func:`blocked_kernel`)."""
    N = p.shape[0]
    m2 = order * order
    for b in prange((N + BLOCK - 1) // BLOCK):
        y = np.empty(m2)
        acc = np.empty(m2)
        for r in range(b * BLOCK, min(N, (b + 1) * BLOCK)):
            _basis(order, n[r, 0], n[r, 1], n[r, 2], tables, y)
            e0 = e1 = e2 = 0.0
            for i in range(m2):
                e0 += y[i] * (factors[i] * c[r, i, 0])
                e1 += y[i] * (factors[i] * c[r, i, 1])
                e2 += y[i] * (factors[i] * c[r, i, 2])
            f0 = f1 = f2 = 1.0
            for k in range(spheres.shape[0]):
                b0, b1, b2 = _blocked(p, n, c, r, spheres[k], order, near, skip, nodes, tables, y, acc, closed)
                f0 *= _kept(b0, e0)
                f1 *= _kept(b1, e1)
                f2 *= _kept(b2, e2)
            out[r, 0] = f0
            out[r, 1] = f1
            out[r, 2] = f2
