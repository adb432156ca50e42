"""The compiled fast paths of dynamic objects against their references and analytic oracles.

* Per-vertex inputs (prtkit.relight.dynamic_object_kernels): the world positions and the
  vectors each vertex hands ``sample_dot`` equal the numpy reference (``vertex_inputs_reference``:
  BLAS products, the SH basis of prtkit.sh) to float64 round-off, at order 3 (closed form) and
  order 5 (the compiled recurrence), and give the same bytes on 1 and 2 threads.
* Closed-form caps (prtkit.relight.object_shadow_kernels._cap_moments3): a cap above the horizon
  under order-3 lighting from the cap's moments equals the exact Gauss-Legendre x azimuth nodes
  (the quadrature the adaptive-oracle test of test_dynamic_objects.py pins) to round-off; for
  linear lighting ``L(w) = b . w`` it is the second moment in closed form,
  ``B = A2 (n.a)(b.a) + B2 (n.b - (n.a)(b.a))``; caps across the horizon, far caps and skipped
  spheres keep their bytes; the factor has the same bytes on 1 and 2 threads.
"""

from __future__ import annotations

import math

import numba
import numpy as np
import pytest

from prtkit import sh
from prtkit.relight import object_shadow_kernels as K
from prtkit.relight import object_shadows as S
from prtkit.relight.dynamic_objects import (DistantLighting, DynamicObject, Placement, light_object,
                                            light_object_reference, vertex_inputs, vertex_inputs_reference)

from test_dynamic_objects import random_rotation


def _on_threads(f):
    """``f()`` on 1 thread and on 2 threads (as many as numba has, up to 2)."""
    threads = numba.get_num_threads()
    try:
        numba.set_num_threads(1)
        one = f()
        numba.set_num_threads(min(2, numba.config.NUMBA_NUM_THREADS))
        return one, f()
    finally:
        numba.set_num_threads(threads)


def _object(rng, V=5000, order=5, channels=1):
    """A point cloud with unit normals and a random self-transfer (no bake: the kernels only
    read positions, normals and transfer); V spans several parallel blocks."""
    n = rng.normal(size=(V, 3))
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    T = rng.normal(size=(V, channels, order * order))
    return DynamicObject(rng.uniform(-0.5, 0.5, (V, 3)), n, np.zeros((0, 3), np.int64), None, transfer=T, name="cloud")


@pytest.mark.parametrize("order", [3, 5])
@pytest.mark.parametrize("method", ["vertex", "vertex_transfer"])
def test_vertex_inputs_match_the_numpy_reference(order, method):
    rng = np.random.default_rng(order)
    obj = _object(rng, channels=3 if method == "vertex_transfer" else 1)
    l = rng.normal(size=(order * order, 3))
    l[0] += 4.0
    lighting = DistantLighting(l)
    place = Placement(rng.uniform(-2, 2, 3), random_rotation(rng))
    p, v = vertex_inputs(obj, place, lighting, method)
    p_ref, v_ref = vertex_inputs_reference(obj, place, lighting, method)
    assert p.shape == p_ref.shape and v.shape == v_ref.shape and v.dtype == np.float64
    assert np.abs(p - p_ref).max() <= 4e-16 * np.abs(p_ref).max()
    # the world normal from a loop or from BLAS differs in its last bit; the basis follows
    assert np.abs(v - v_ref).max() <= 1e-14 * np.abs(v_ref).max()
    if method == "vertex":
        # E(n)/pi of the distant lighting through the vector: the irradiance oracle
        u = light_object(obj, place, lighting, method)
        ref = light_object_reference(obj, place, lighting, method)
        assert np.allclose(u, ref, rtol=1e-12, atol=1e-12 * np.abs(ref).max())
    one, two = _on_threads(lambda: vertex_inputs(obj, place, lighting, method))
    assert one[0].tobytes() == two[0].tobytes() and one[1].tobytes() == two[1].tobytes()


def _receivers(rng, N, sphere):
    """Receivers around a sphere: on a floor below it (caps above the horizon), tilted ones
    (caps across the horizon), far ones (one node) and beyond SKIP_RADII (skipped)."""
    r = sphere[3]
    p = np.c_[rng.uniform(-6, 6, N), np.full(N, sphere[1] - rng.uniform(1.05, 3.0, N) * r), rng.uniform(-6, 6, N)]
    p[: N // 8] *= [40.0, 1.0, 40.0]                              # far and skipped
    n = np.tile([0.0, 1.0, 0.0], (N, 1)) + rng.normal(scale=0.6, size=(N, 3)) * (rng.uniform(size=(N, 1)) < 0.3)
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    return p * [r, 1.0, r] + [sphere[0], 0.0, sphere[2]], n


def _blocked(p, n, c, sphere, closed):
    pp, nn, cc, order, nodes, tables = S._kernel_inputs(p, n, c)
    out = np.empty((len(p), 3))
    K.blocked_kernel(pp, nn, cc, np.asarray(sphere, np.float64), order, S.NEAR_RADII, S.SKIP_RADII, nodes, tables,
                     out, closed)
    return out


def _kinds(p, n, sphere):
    """Which branch of the kernel each receiver takes: above (closed form), other (unchanged)."""
    d = sphere[:3] - p
    dist = np.linalg.norm(d, axis=1)
    sin_a = sphere[3] / dist
    na = np.einsum("nd,nd->n", n, d) / dist
    near = (dist > sphere[3]) & (dist < S.NEAR_RADII * sphere[3])
    return near & (na >= sin_a)


def test_closed_form_caps_equal_the_exact_nodes():
    rng = np.random.default_rng(5)
    N = 6000
    for sphere in (np.array([0.2, 0.4, -0.1, 0.25]), np.array([-1.0, 2.0, 0.5, 0.9]), np.array([0.0, 0.0, 0.0, 0.01])):
        p, n = _receivers(rng, N, sphere)
        c = rng.normal(size=(N, 9, 3))
        c[:, 0] += 6.0
        above = _kinds(p, n, sphere)
        assert 1000 < above.sum() < N - 1000                       # both kinds, many of each
        closed, nodes = _blocked(p, n, c, sphere, True), _blocked(p, n, c, sphere, False)
        # the other branches are untouched: the same bytes
        assert closed[~above].tobytes() == nodes[~above].tobytes()
        assert (nodes[~above] != 0).any() and (nodes[~above] == 0).any()
        # round-off of B = sum_i acc_i c_i is relative to sum_i |acc_i| |c_i|, and on a cap above
        # the horizon |acc_i| <= max|y_i| integral (n.w) = max|y_i| pi sin^2(alpha) (n.a), with
        # max|y_i| = 2 Y2_Z = 0.63 at order 3: a B that cancels is only that exact
        d = sphere[:3] - p[above]
        dist = np.linalg.norm(d, axis=1)
        s0 = math.pi * (sphere[3] / dist) ** 2 * np.einsum("nd,nd->n", n[above], d) / dist
        scale = 0.64 * s0[:, None] * np.abs(c[above]).sum(1)                       # (A, 3)
        err = np.abs(closed[above] - nodes[above])
        assert np.all(err <= 1e-14 * scale), (err / scale).max()
        big = np.abs(nodes[above]) > 1e-2 * scale                                  # no cancellation
        assert big.mean() > 0.9 and np.all(err[big] <= 1e-12 * np.abs(nodes[above][big]))


def test_closed_form_cap_of_linear_light_is_the_second_moment():
    """L(w) = b . w (band 1 only): ``B = n^T M2 b`` with the cap's second moment
    ``M2 = A2 a a^T + B2 (I - a a^T)``, A2 = 2 pi (1 - c^3)/3, B2 = pi (1 - c)^2 (2 + c)/3."""
    rng = np.random.default_rng(9)
    sphere = np.array([0.3, 0.5, -0.2, 0.3])
    p, n = _receivers(rng, 3000, sphere)
    above = _kinds(p, n, sphere)
    p, n = p[above], n[above]
    b = rng.normal(size=(3, 3))                                    # b per channel (columns)
    c = np.zeros((len(p), 9, 3))
    c[:, [3, 1, 2]] = b / sh.basis(3, np.eye(3))[[0, 1, 2], [3, 1, 2]][:, None]   # y_3 ~ x, y_1 ~ y, y_2 ~ z
    B = _blocked(p, n, c, sphere, True)
    d = sphere[:3] - p
    dist = np.linalg.norm(d, axis=1)
    a = d / dist[:, None]
    cos_a = np.sqrt(1.0 - (sphere[3] / dist) ** 2)
    A2 = 2.0 * math.pi * (1.0 - cos_a ** 3) / 3.0
    B2 = math.pi * (1.0 - cos_a) ** 2 * (2.0 + cos_a) / 3.0
    na, ab = np.einsum("nd,nd->n", n, a), a @ b
    exact = (A2 * na)[:, None] * ab + B2[:, None] * (n @ b - na[:, None] * ab)
    assert np.allclose(B, exact, rtol=1e-12, atol=1e-14 * np.abs(exact).max())


def test_shadow_factor_on_a_floor_same_bytes_on_1_and_2_threads():
    """The benchmark's setting (a ball above a floor of receivers, most caps above the horizon):
    the closed-form factor equals the numpy reference to 1e-12 and is thread-count blind."""
    rng = np.random.default_rng(3)
    sphere = np.array([[0.0, 0.3, 0.0, 0.25]])
    p, n = _receivers(rng, 9000, sphere[0])
    c = rng.normal(size=(len(p), 9, 3))
    c[:, 0] += 6.0
    f = S.shadow_factor(p, n, c, sphere)
    ref = S.shadow_factor_reference(p, n, c, sphere)
    assert np.allclose(f, ref, rtol=1e-12, atol=1e-14) and (f < 0.999).mean() > 0.3
    one, two = _on_threads(lambda: S.shadow_factor(p, n, c, sphere))
    assert one.tobytes() == two.tobytes()
