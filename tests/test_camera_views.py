"""The compiled camera views of the glossy incident form are numpy's ``d / |d|``, bit for bit."""

import numpy as np
import pytest

from prtkit.relight.glossy_kernels import camera_views


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_camera_views_are_numpys_normalised_differences_bit_for_bit(seed):
    rng = np.random.default_rng(seed)
    P = rng.normal(size=(5000, 3)) * 10.0 ** rng.uniform(-3, 3, size=(5000, 1))
    c = rng.normal(size=3) * 4.0
    d = c[None, :] - P
    ln = np.linalg.norm(d, axis=1, keepdims=True)
    v, least = camera_views(c, np.ascontiguousarray(P))
    assert np.array_equal(v, d / ln)
    assert least == ln.min()


def test_a_camera_on_a_vertex_gives_a_zero_distance():
    P = np.array([[0.0, 0.0, 0.0], [1.0, 2.0, 3.0]])
    _, least = camera_views(np.array([1.0, 2.0, 3.0]), P)
    assert least == 0.0
