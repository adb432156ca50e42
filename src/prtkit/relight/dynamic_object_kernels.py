"""Compiled kernels of :mod:`prtkit.relight.dynamic_objects`: the per-vertex inputs of a placed object.

The per-vertex methods hand :meth:`prtkit.relight.probes.ProbeLighting.sample_dot` each vertex's
world position and the vector it dots with its incident SH.  In numpy those are a BLAS product
for the positions (``p @ R^T + t``), one for the normals, the SH basis at the world normals as an
``(V, m2)`` temporary and its product with the clamped cosine's factors: four passes over the
vertices and three temporaries for some 40 operations per vertex.  Here one pass does both, a
vertex at a time (blocks of :data:`BLOCK` vertices in parallel, every vertex computed alone, so
the bytes do not depend on the thread count); the same values as the numpy path to round-off
(tested, :func:`prtkit.relight.dynamic_objects.vertex_inputs_reference`).
"""

from __future__ import annotations

from numba import njit, prange

from ..sh.basis import Y00, Y1, Y2_X2Y2, Y2_XY, Y2_Z
from ..sh.basis_numba import basis_at

#: Vertices per parallel task.
BLOCK = 2048


@njit(cache=True, nogil=True, boundscheck=False)
def world_points(p, R, t, out):  # pragma: no cover - compiled
    """``out (V, 3)`` float64 = ``R @ p_v + t`` for object-frame ``p (V, 3)``, ``R (3, 3)``, ``t (3,)``.

    One thread: a dozen operations per vertex (0.1 ms for 36k vertices) is less than what waking
    a second thread costs on a busy machine."""
    for v in range(p.shape[0]):
        x, y, z = p[v, 0], p[v, 1], p[v, 2]
        for k in range(3):
            out[v, k] = R[k, 0] * x + R[k, 1] * y + R[k, 2] * z + t[k]


@njit(cache=True, nogil=True, boundscheck=False, parallel=True)
def vertex_inputs(p, nrm, R, t, order, factors, tables, points, vectors):  # pragma: no cover - compiled
    """The ``"vertex"`` method's inputs in one pass.

    ``p, nrm (V, 3)`` float64 object-frame positions and unit normals, ``R (3, 3)``, ``t (3,)``
    the placement; ``factors (m2,)`` the clamped cosine's Funk-Hecke factors over pi per
    coefficient; ``tables`` :func:`prtkit.sh.recurrence_tables` (order != 3).  Writes
    ``points (V, 3)`` = ``R p_v + t`` and ``vectors (V, 1, m2)`` = ``y(R n_v) * factors``, so that
    ``vectors[v, 0] . L(p_v) = E(p_v, R n_v) / pi`` per channel.  The world normal is not
    renormalised (R is orthonormal: unit to round-off, as in the numpy path).
    """
    V = p.shape[0]
    m2 = order * order
    for b in prange((V + BLOCK - 1) // BLOCK):
        for v in range(b * BLOCK, min(V, (b + 1) * BLOCK)):
            x, y, z = p[v, 0], p[v, 1], p[v, 2]
            for k in range(3):
                points[v, k] = R[k, 0] * x + R[k, 1] * y + R[k, 2] * z + t[k]
            a, c, d = nrm[v, 0], nrm[v, 1], nrm[v, 2]
            wx = R[0, 0] * a + R[0, 1] * c + R[0, 2] * d
            wy = R[1, 0] * a + R[1, 1] * c + R[1, 2] * d
            wz = R[2, 0] * a + R[2, 1] * c + R[2, 2] * d
            out = vectors[v, 0]
            if order == 3:
                # the closed-form order-3 basis (prtkit.sh.basis "closed_form", docs/conventions.md)
                out[0] = Y00 * factors[0]
                out[1] = Y1 * wy * factors[1]
                out[2] = Y1 * wz * factors[2]
                out[3] = Y1 * wx * factors[3]
                out[4] = Y2_XY * wx * wy * factors[4]
                out[5] = Y2_XY * wy * wz * factors[5]
                out[6] = Y2_Z * (3.0 * wz * wz - 1.0) * factors[6]
                out[7] = Y2_XY * wx * wz * factors[7]
                out[8] = Y2_X2Y2 * (wx * wx - wy * wy) * factors[8]
            else:
                basis_at(order, wx, wy, wz, tables[0], tables[1], tables[2], tables[3], out)
                for i in range(m2):
                    out[i] *= factors[i]
