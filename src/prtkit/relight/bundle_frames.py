"""``Bundle.exit_radiance``: one frame of a bundle's relighting, whatever its basis and storage.

:class:`prtkit.Bundle` is data; its ``exit_radiance`` method is this function (registered from
``prtkit/__init__`` through :mod:`prtkit.bundle.services`).  SH bundles run the compiled kernels
of a cached :class:`~prtkit.relight.Relighter`; glossy cube-map bundles
:func:`~prtkit.relight.glossy_exit_radiance`; diffuse cube-map bundles the storage's own product
(:meth:`prtkit.storage.Storage.irradiance`) times the albedo.
"""

from __future__ import annotations

import numpy as np

from ..errors import BundleKindError
from .terms import emission_exit_radiance

__all__ = ["exit_radiance", "emission_exit_radiance", "cached_relighter"]


def exit_radiance(bundle, light, view_dirs=None, *, use_compressed: bool | None = None,
                  light_terms: int | None = None, sun=None, sun_samples: int = 16, **brdf) -> np.ndarray:
    """Outgoing radiance per row, albedo included, ``(R, 3)`` float64 (see :meth:`prtkit.Bundle.exit_radiance`).

    Bundles of scenes with emitters add their constant light (:func:`emission_exit_radiance`; the
    SH routes get it from :meth:`prtkit.relight.Relighter.frame`).

    The common call - an SH bundle, no sun - goes straight to the cached Relighter's ``frame``:
    it validates ``light`` with the same validator (:func:`prtkit.basis.sh.light_coeffs`) as
    :meth:`prtkit.Bundle.lighting`, so the lighting is checked once, not twice, and the values
    are the frame's own bytes."""
    kind = bundle.kind
    if sun is None and bundle.lighting_basis.is_sh and (kind == "diffuse"
                                                        or (kind == "glossy" and view_dirs is not None)):
        r = cached_relighter(bundle, use_compressed, brdf)
        # a diffuse bundle ignores view_dirs (as the general route below does)
        return r.frame(light, view_dirs=view_dirs) if kind == "glossy" else r.frame(light)
    out = _lit_exit_radiance(bundle, light, view_dirs, use_compressed=use_compressed, light_terms=light_terms,
                             sun=sun, sun_samples=sun_samples, **brdf)
    em = None if bundle.lighting_basis.is_sh else emission_exit_radiance(bundle)
    return out if em is None else out + em


def _lit_exit_radiance(bundle, light, view_dirs=None, *, use_compressed: bool | None = None,
                       light_terms: int | None = None, sun=None, sun_samples: int = 16, **brdf) -> np.ndarray:
    """The environment's (and sun's) part of :func:`exit_radiance`."""
    if bundle.kind == "probe":
        raise BundleKindError("a probe bundle holds incident radiance, not exit radiance: use "
                              "prtkit.relight.probes.incident_radiance(bundle, light) or ProbeLighting")
    if sun is not None:
        if bundle.kind == "glossy":
            return _glossy_with_sun(bundle, light, view_dirs, sun, sun_samples, use_compressed, brdf)
        return _with_sun(bundle, light, sun, sun_samples, use_compressed, light_terms)
    l = bundle.lighting(light)
    if bundle.kind == "glossy" and view_dirs is None:
        raise BundleKindError("a glossy bundle needs view_dirs (V, 3) for exit_radiance")
    if bundle.lighting_basis.is_sh:
        r = cached_relighter(bundle, use_compressed, brdf)
        if bundle.kind == "glossy":
            return r.frame(l, view_dirs=view_dirs)
        return r.frame(l)
    if bundle.kind == "glossy":
        from .glossy import glossy_exit_radiance

        return glossy_exit_radiance(bundle, l, view_dirs, use_compressed=use_compressed, **brdf)
    return bundle.albedo.astype(np.float64) * bundle.pixel_basis_irradiance(l, use_compressed=use_compressed,
                                                                            light_terms=light_terms)


def cached_relighter(bundle, use_compressed, brdf: dict):
    """The :class:`~prtkit.relight.Relighter` kept on ``bundle`` for this route and BRDF.

    One route at a time (a Relighter holds a copy of the rows); rebuilt when an array of the
    bundle is replaced, the route or the BRDF changes, or ``meta`` / ``meta['compression']`` is
    replaced.

    A hit costs a tuple of ids and one dict look-up: the key holds ``use_compressed`` as passed
    (None: the bundle's own route), so the storage - whose key :meth:`prtkit.Bundle.is_compressed`
    would rebuild from every array and the compression record - is only consulted on a miss.
    What decides that route (the arrays, the ``meta['compression']`` record) is in the key.
    """
    from .relighter import Relighter

    arrays, meta = bundle.arrays, bundle.meta
    key = (use_compressed if use_compressed is None else bool(use_compressed),
           tuple(sorted((k, repr(v)) for k, v in brdf.items())) if brdf else (),
           tuple(map(id, map(arrays.get, _RELIGHTER_ARRAYS))), id(arrays), id(meta),
           id(meta.get("compression")), repr(meta.get("brdf")))
    cache = bundle.__dict__.setdefault("_relighter_cache", {})
    r = cache.get(key)
    if r is None:
        # the same Relighter serves ``None`` and the route it resolves to (both keys kept)
        route = bundle.is_compressed if use_compressed is None else bool(use_compressed)
        canon = (route,) + key[1:]
        r = cache.get(canon)
        if r is None:
            cache.clear()
            r = cache[canon] = Relighter(bundle, use_compressed=route, **brdf)
        cache[key] = r
    return r


#: The arrays a :class:`~prtkit.relight.Relighter` reads; replacing one rebuilds the cached one.
_RELIGHTER_ARRAYS = ("transfer", "albedo", "normals", "positions", "sample_normals", "sample_positions",
                     "cpca_cluster", "cpca_weights", "cpca_mean", "cpca_basis",
                     "exit_cluster", "exit_weights", "exit_mean", "exit_basis", "roughness", "metallic")


def _with_sun(bundle, light, sun, samples: int, use_compressed, light_terms) -> np.ndarray:
    """Environment through the full transfer + the sun's bounce + its shadowed direct light
    (:mod:`prtkit.relight.sun`)."""
    from .sun import bounce_irradiance, check_sun, sun_direct_irradiance

    check_sun(sun)
    env = _lit_exit_radiance(bundle, light, use_compressed=use_compressed, light_terms=light_terms)
    if sun.is_night:                   # below the horizon: no sunlight, direct or bounced
        return env
    albedo = bundle.albedo.astype(np.float64)
    l_sun = bundle.lighting(sun.sh(bundle.order or SUN_PROJECTION_ORDER))
    return env + albedo * (bounce_irradiance(bundle, l_sun)
                           + sun_direct_irradiance(bundle, sun, samples=samples) / np.pi)


#: SH order at which the sun is projected before its texel means are taken for cube-map bundles
#: (its bounce light is smooth in the sun's direction).
SUN_PROJECTION_ORDER = 8


def _glossy_with_sun(bundle, light, view_dirs, sun, samples: int, use_compressed, brdf: dict) -> np.ndarray:
    """Glossy rows: the environment through the full transfer, the sun's bounce through the raw
    ``M - M_direct`` (:func:`prtkit.relight.sun.glossy_bounce_radiance`; a glossy compression keeps
    no split: compress with keep_raw), and its direct light through the BRDF with disk-sampled
    shadow rays (:func:`prtkit.relight.sun.sun_glossy_direct`)."""
    from ..brdf.model import resolve_brdf
    from .sun import check_sun, glossy_bounce_radiance, sun_glossy_direct

    check_sun(sun)
    if view_dirs is None:
        raise BundleKindError("a glossy bundle needs view_dirs (V, 3) for exit_radiance")
    env = _lit_exit_radiance(bundle, light, view_dirs, use_compressed=use_compressed, **brdf)
    if sun.is_night:
        return env
    b = resolve_brdf(bundle.meta, brdf=brdf.get("brdf"), exponent=brdf.get("exponent"),
                     roughness=brdf.get("roughness"), specular=brdf.get("specular"), diffuse=brdf.get("diffuse"))
    from .glossy import material_lobes
    from .sun_lobes import sun_glossy_direct_lobes

    lobes = material_lobes(bundle, brdf.get("brdf"), brdf.get("exponent"), brdf.get("roughness"),
                           brdf.get("specular"), brdf.get("diffuse"))      # per-row glTF materials, or None
    if lobes is not None:
        return env + sun_glossy_direct_lobes(bundle, sun, view_dirs, lobes, samples=samples) \
            + glossy_bounce_radiance(bundle, sun, view_dirs, **brdf)
    out = env + sun_glossy_direct(bundle, sun, view_dirs, b, samples=samples)
    return out + glossy_bounce_radiance(bundle, sun, view_dirs, **brdf)
