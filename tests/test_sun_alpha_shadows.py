"""The CPU sun's shadow rays pass the holes of alpha-masked surfaces, as the bake's rays do.

Oracle: the checkerboard-masked card of ``tests/test_alpha_masks.py`` (4 x 4 checks, alpha 0 / 1,
cutoff 0.5) at height 0.1 over a floor, under a sun at the zenith (0.53 degree disk: its penumbra
under the card is 0.1 x tan(0.265 deg) = 4.6e-4 wide, far inside a check's 0.25).  A floor point
well inside a check's shadow sees the whole disk through a hole (visibility = cos 0 = 1) and none
of it under a solid check (0): the sun casts the checkerboard, not the card's square.
"""

from __future__ import annotations

import numpy as np
import pytest

import prtkit
from prtkit.envmap import Sun
from prtkit.relight.sun import rays_toward, visibility_at

from test_alpha_masks import CHECKS, solid_checks, write_scene


def _floor_points():
    """Floor points at the centres of the card's 16 checks, and whether each is under a solid one."""
    c = (np.arange(CHECKS) + 0.5) / CHECKS - 0.5
    x, z = np.meshgrid(c, c, indexing="ij")
    p = np.column_stack([x.ravel(), np.zeros(x.size), z.ravel()])
    solid = np.array([any(x0 < px < x1 and z0 < pz < z1 for x0, x1, z0, z1 in solid_checks())
                      for px, _, pz in p])
    return p, solid


@pytest.fixture(scope="module")
def bundle(tmp_path_factory):
    return prtkit.bake(write_scene(tmp_path_factory.mktemp("sunalpha") / "mask.glb"), order=2, samples=16,
                       workers=1)


def test_the_sun_casts_the_checkerboard_through_the_holes(bundle):
    p, solid = _floor_points()
    assert solid.sum() == 8
    n = np.tile([0.0, 1.0, 0.0], (len(p), 1))
    sun = Sun((0.0, 1.0, 0.0), 3.0, angular_diameter=0.53)
    vis = visibility_at(bundle, p, n, sun, samples=16)
    assert np.allclose(vis[~solid], 1.0, atol=1e-6), vis
    assert np.all(vis[solid] == 0.0), vis
    # the centre ray (the adaptive estimator's bound) passes the same holes, with its hit distance
    blocked = rays_toward(bundle, p, n, np.array([0.0, 1.0, 0.0]), np.ones(len(p)))
    assert np.array_equal(blocked, solid)
    dist = rays_toward(bundle, p, n, np.array([0.0, 1.0, 0.0]), np.ones(len(p)), distance=True)
    assert np.all(np.isinf(dist[~solid])) and np.allclose(dist[solid], 0.1, atol=1e-3)


def test_the_rendered_floor_under_the_card_is_half_lit(bundle):
    """Renderer pixels of the floor in the card's shadow footprint: lit where a hole is above them
    (the share of holes, 1/2, within the pixels straddling check borders)."""
    from prtkit.render.camera import Camera
    from prtkit.render.renderer import Renderer

    cam = Camera(position=(0.0, 0.05, 1.0), target=(0.0, 0.0, 0.0), fov=60.0)   # under the card
    r = Renderer(bundle, width=96, height=96, camera=cam)
    sun = Sun((0.0, 1.0, 0.0), 3.0, angular_diameter=0.53)
    dark = np.zeros((4, 3))
    img = r.render(dark, sun=sun, mode="direct")
    floor_faces = np.flatnonzero(bundle.face_material == 0)
    on_floor = np.isin(r.raster.face_id, floor_faces) & r.mask
    pts = r.raster.interpolate(bundle.positions.astype(np.float64))
    under = on_floor & (np.abs(pts[..., 0]) < 0.45) & (np.abs(pts[..., 2]) < 0.45)
    assert under.sum() > 200, under.sum()
    lit = img[under][:, 0] > 0.5 * img[on_floor].max()
    assert 0.4 < lit.mean() < 0.6, lit.mean()
