"""The one-shot ``Bundle.exit_radiance`` (prtkit.relight.bundle_frames): the cached Relighter's frame.

Oracle: ``Relighter.frame`` on the same bundle (the one-shot call runs that frame, so the same
bits), for diffuse CPCA and raw routes and a glossy exit-form bundle; the cache keeps one
Relighter for ``use_compressed=None`` and the route it resolves to, and is rebuilt when an array
or the compression record is replaced.
"""

from __future__ import annotations

import numpy as np
import pytest

import prtkit
from prtkit.bundle import Bundle
from prtkit.errors import BundleKindError, InputError
from prtkit.relight import Relighter


def sphere(V, seed):
    rng = np.random.default_rng(seed)
    n = rng.normal(size=(V, 3))
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    return rng, n


def glossy_bundle(V=240, order=4, seed=30):
    rng, n = sphere(V, seed)
    n2 = order * order
    T = (np.eye(n2)[None, None] * 0.6 + rng.normal(size=(V, 1, n2, n2)) * 0.1).astype(np.float32)
    b = Bundle({"kind": "glossy", "basis": "sh", "order": order, "channels": 1},
               {"positions": n.astype(np.float32), "normals": n.astype(np.float32),
                "faces": np.zeros((0, 3), np.uint32), "albedo": rng.uniform(0.2, 0.8, (V, 3)).astype(np.float32),
                "transfer": T})
    return prtkit.compress(b, clusters=5, pca=6, seed=0, glossy_form="exit", keep_raw=True), rng


def diffuse_bundle(V=400, order=3, seed=5):
    rng, n = sphere(V, seed)
    n2 = order * order
    b = Bundle({"kind": "diffuse", "basis": "sh", "order": order, "channels": 3},
               {"positions": n.astype(np.float32), "normals": n.astype(np.float32),
                "faces": np.zeros((0, 3), np.uint32), "albedo": rng.uniform(0.2, 0.8, (V, 3)).astype(np.float32),
                "transfer": rng.normal(size=(V, 3, n2)).astype(np.float32)})
    return prtkit.compress(b, clusters=6, pca=4, seed=0, keep_raw=True), rng


def test_one_shot_exit_radiance_is_the_relighter_frame_and_caches_one_relighter():
    c, rng = diffuse_bundle()
    l = rng.normal(size=(9, 3))
    got = c.exit_radiance(l)
    assert np.array_equal(got, Relighter(c).frame(l))
    assert np.array_equal(c.exit_radiance(l, use_compressed=False), Relighter(c, use_compressed=False).frame(l))
    # None (the bundle's own route: compressed) and True share one Relighter
    c.exit_radiance(l, use_compressed=True)
    r = c.__dict__["_relighter_cache"]
    c.exit_radiance(l)
    c.exit_radiance(l, use_compressed=True)
    assert c.__dict__["_relighter_cache"] is r and len({id(v) for v in r.values()}) == 1
    first = next(iter(r.values()))
    # a replaced array or compression record builds a new one (and the values follow the arrays)
    c.arrays["albedo"] = (c.arrays["albedo"] * 0.5).astype(np.float32)
    half = c.exit_radiance(l)
    assert next(iter(c.__dict__["_relighter_cache"].values())) is not first
    assert np.array_equal(half, Relighter(c).frame(l))
    second = next(iter(c.__dict__["_relighter_cache"].values()))
    c.meta["compression"] = dict(c.meta["compression"])
    c.exit_radiance(l)
    assert next(iter(c.__dict__["_relighter_cache"].values())) is not second
    # diffuse rows ignore view directions (as before); the lighting is validated once, by the frame
    assert np.array_equal(c.exit_radiance(l, view_dirs=np.ones((c.n_rows, 3))), half)
    assert np.array_equal(c.exit_radiance(l[:, 0]), Relighter(c).frame(np.repeat(l[:, :1], 3, 1)))
    with pytest.raises(InputError, match=r"\(9, 3\)"):
        c.exit_radiance(np.ones((4, 3)))


def test_one_shot_glossy_exit_radiance_is_the_relighter_frame():
    c, rng = glossy_bundle(V=120)
    l = rng.normal(size=(16, 3))
    vd = rng.normal(size=(c.n_rows, 3))
    vd /= np.linalg.norm(vd, axis=1, keepdims=True)
    assert np.array_equal(c.exit_radiance(l, vd), Relighter(c, view_dirs=vd).frame(l))
    assert np.array_equal(c.exit_radiance(l, vd, brdf="phong", exponent=8.0),
                          Relighter(c, view_dirs=vd, brdf="phong", exponent=8.0).frame(l))
    with pytest.raises(BundleKindError, match="view_dirs"):
        c.exit_radiance(l)
