"""Shading a bundle into an image: the PRT pixel equation on top of the visibility buffer.

Diffuse bundles (docs/conventions.md, "interpolate transferred radiance, multiply by texture")::

    L(pixel) = interp_i(T_i @ l) * albedo(pixel)

where ``T_i @ l`` is vertex i's transferred irradiance (:class:`prtkit.relight.Relighter`'s irradiance,
per colour channel, before albedo), ``interp`` is the perspective-correct interpolation over the
visible triangle, and ``albedo(pixel)`` is the albedo of the pixel's own material
(:func:`prtkit.render.texture.pixel_albedo`): base colour factor x the material's texture sampled
bilinearly at the interpolated UV (sRGB-decoded to linear first, with the material's wrap modes;
trilinearly from its mipmaps where a pixel minifies it, :mod:`prtkit.render.texture`) x
the interpolated vertex colour.  Version-1 bundles without materials use their texture, else the
interpolated per-vertex albedo, as before.

Texel bundles (``layout == "texel"``): the rows are lightmap texels; ``interp`` becomes the bilinear
lookup of the per-texel values at the pixel's lightmap UV (:mod:`prtkit.atlas.stencil`, covered
texels only).  A CPCA bundle's rows are reconstructed to exit radiance *before* filtering, so texels
of different clusters blend correctly (cluster ids are never filtered).

Glossy bundles: ``L(pixel) = interp_i(B_i(v_i))``, the per-vertex glossy exit radiance toward the
camera (``v_i`` = unit vector from vertex i to the eye) from
:func:`prtkit.relight.glossy_exit_radiance`, interpolated (albedo is inside the BRDF there).

Transfer modes (which transfer is applied to the lighting):

==============  =============================================================================
``full``        the bundle's transfer by its default route (CPCA when compressed, else raw)
``raw``         the raw (uncompressed) ``transfer``
``compressed``  the CPCA route (the bundle must be compressed)
``direct``      shadowed-only transfer: ``transfer_direct`` if stored, else ``transfer`` of a
                bake with 0 bounces
``unshadowed``  analytic unshadowed transfer of the vertex normals (diffuse only)
==============  =============================================================================

Pixels no triangle covers show the background: nothing (0), a constant colour, the equirect
environment rotated with the lighting, or the SH lighting itself evaluated along the camera ray.
Supersampling renders ``ssaa**2`` samples per pixel on a regular grid and box-filters them in
linear space.
"""

from __future__ import annotations

import math

import numpy as np

from .. import sh
from ..storage import dot_channels
from ..errors import BundleKindError, InputError
from .camera import Camera, default_camera
from .background import equirect_background
from .lighting import light_coeffs, unshadowed_transfer
from .raster import Raster, _check_size, project_vertices, rasterize_mesh
from .cutout import discard_masked
from .emission import pixel_emission
from .texture import pixel_albedo
from .tonemap import apply_exposure, check_exposure, check_tonemap, tonemap as _tonemap

MODES = ("full", "direct", "unshadowed", "raw", "compressed")
MAX_SSAA = 8


def check_mode(bundle, mode: str) -> str:
    """Raise :class:`BundleKindError` / :class:`InputError` unless ``bundle`` can render ``mode``."""
    if mode not in MODES:
        raise InputError(f"unknown render mode {mode!r}; choose one of {', '.join(MODES)}")
    a = bundle.arrays
    if not bundle.lighting_basis.is_sh:
        # the cube-map pixel basis: raw transfer, or its wavelet compression ("compressed")
        if bundle.kind != "diffuse" or mode == "unshadowed":
            raise BundleKindError(f"a {bundle.basis} bundle renders diffuse transfer in modes full, raw, compressed "
                                  "and direct")
        if mode == "compressed" and not bundle.is_compressed:
            raise BundleKindError("mode 'compressed' of a cube-map bundle needs a compressed bundle "
                                  "(prtkit compress --method wavelet | hmatrix | cpca)")
    if mode == "raw" and bundle.transfer is None:
        raise BundleKindError("mode 'raw' needs the raw transfer, which this bundle dropped after compression; use --mode compressed")
    packed = bundle.is_compressed
    if mode == "compressed" and not packed:
        raise BundleKindError("mode 'compressed' needs a compressed bundle; run prtkit compress first")
    if mode == "full" and bundle.transfer is None and not packed:
        raise BundleKindError("bundle has no transfer to render")
    if mode == "direct" and "transfer_direct" not in a:
        if bundle.transfer is None or int(bundle.meta.get("bounces", 0) or 0) != 0:
            raise BundleKindError("mode 'direct' needs 'transfer_direct' (bake with bounces > 0 stores it) "
                                  "or a raw transfer baked with 0 bounces")
    if mode == "unshadowed" and bundle.kind != "diffuse":
        raise BundleKindError("mode 'unshadowed' is defined for diffuse bundles only")
    return mode


def _direct_transfer(bundle) -> np.ndarray:
    return bundle.arrays["transfer_direct"] if "transfer_direct" in bundle.arrays else bundle.transfer


def _dot_channels(T: np.ndarray, l: np.ndarray) -> np.ndarray:
    """``T (V, C, n2)`` . ``l (n2, 3)`` per colour channel -> ``(V, 3)`` float64 (C = 1 shared)."""
    return dot_channels(np.asarray(T, dtype=np.float64), l)


def _irradiance(bundle, l, use_compressed: bool, cache: dict | None) -> np.ndarray:
    """``T_p @ l`` per vertex and colour channel, before albedo, through the relighting kernels
    (:class:`prtkit.relight.Relighter`, kept in ``cache`` per route so frames reuse it)."""
    from ..relight import Relighter

    if use_compressed and not bundle.is_compressed:
        raise BundleKindError("bundle is not compressed; run prtkit compress first")
    key = ("relighter", bool(use_compressed))
    r = None if cache is None else cache.get(key)
    if r is None:
        r = Relighter(bundle, use_compressed=bool(use_compressed))
        if cache is not None:
            cache[key] = r
    return np.asarray(r.frame_terms(l).irradiance, dtype=np.float64)


def _pixel_basis_irradiance(bundle, light, mode: str, light_terms=None, cache: dict | None = None) -> np.ndarray:
    """Cube-map bundles: ``T_p @ l`` per row and channel, before albedo, ``l (6 N^2, 3)`` the mean
    radiance of each cube texel (:func:`prtkit.envmap.project_cubemap_basis`); the wavelet route
    approximates the lighting by its ``light_terms`` largest terms.  With a ``cache`` the frames
    run through a kept :class:`prtkit.relight.Relighter` (:mod:`prtkit.relight.pixel_basis`)."""
    if cache is not None and mode != "direct":
        from ..relight import Relighter

        use_c = False if mode == "raw" else (None if mode == "full" else True)
        key = ("pixel", use_c, light_terms if bundle.is_wavelet and use_c is not False else None)
        r = cache.get(key)
        if r is None:
            r = cache[key] = Relighter(bundle, use_compressed=use_c, light_terms=key[2])
        return np.asarray(r.frame_terms(light).irradiance, dtype=np.float64)
    l = bundle.lighting(light)
    if mode == "direct":
        return _dot_channels(_direct_transfer(bundle), l)
    return bundle.pixel_basis_irradiance(l, use_compressed=False if mode == "raw" else None, light_terms=light_terms)


def vertex_radiance(bundle, light, mode: str = "full", view_dirs=None, *, cache: dict | None = None,
                    **brdf) -> np.ndarray:
    """Per-vertex value the renderer interpolates: ``(V, 3)`` float64, linear.

    Diffuse: transferred irradiance ``T_p @ l`` per channel (before albedo).  Glossy: exit radiance
    toward ``view_dirs (V, 3)`` (albedo/BRDF included).  See the module docstring for ``mode``.
    """
    check_mode(bundle, mode)
    return _VERTEX_RADIANCE[bundle.lighting_basis.family](bundle, light, mode, view_dirs, cache, brdf)


def _pixel_basis_vertex_radiance(bundle, light, mode: str, view_dirs, cache, brdf: dict) -> np.ndarray:
    """Cube-map bundles (diffuse): the transferred irradiance of :func:`_pixel_basis_irradiance`."""
    return _pixel_basis_irradiance(bundle, light, mode, brdf.pop("light_terms", None), cache)


def _sh_vertex_radiance(bundle, light, mode: str, view_dirs, cache, brdf: dict) -> np.ndarray:
    """SH bundles: diffuse irradiance through the relighting kernels, or glossy exit radiance."""
    l = light_coeffs(light)
    if l.shape[0] != bundle.n_coeffs:
        raise InputError(f"lighting has {l.shape[0]} SH coefficients but the bundle has order {bundle.order} "
                         f"({bundle.n_coeffs}); load the lighting at order {bundle.order}")
    if bundle.kind == "diffuse":
        if mode == "unshadowed":
            return _dot_channels(unshadowed_transfer(bundle.sample_normals, bundle.order), l)
        if mode == "direct":
            return _dot_channels(_direct_transfer(bundle), l)
        use_c = {"full": bundle.is_compressed, "raw": False, "compressed": True}[mode]
        return _irradiance(bundle, l, use_c, cache)
    if view_dirs is None:
        raise BundleKindError("a glossy bundle needs view directions")
    if mode == "direct":
        from ..bundle import Bundle

        arrays = {k: v for k, v in bundle.arrays.items() if not k.startswith("cpca_")}
        arrays["transfer"] = _direct_transfer(bundle)
        meta = {k: v for k, v in bundle.meta.items() if k != "compression"}
        meta["channels"] = int(arrays["transfer"].shape[1])
        return np.asarray(Bundle(meta, arrays).exit_radiance(l, view_dirs, use_compressed=False, **brdf), dtype=np.float64)
    use_c = {"full": None, "raw": False, "compressed": True}[mode]
    return np.asarray(bundle.exit_radiance(l, view_dirs, use_compressed=use_c, **brdf), dtype=np.float64)


#: What the renderer interpolates, by basis family (``bundle.lighting_basis.family``).
_VERTEX_RADIANCE = {"sh": _sh_vertex_radiance, "cubemap": _pixel_basis_vertex_radiance}


def _check_background(background):
    if background is None or (isinstance(background, str) and background == "sh"):
        return background
    if isinstance(background, str):
        raise InputError(f"background must be None, 'sh', an RGB colour or an equirect image, got {background!r}")
    b = np.asarray(background, dtype=np.float32)
    if b.shape == (3,) or (b.ndim == 3 and b.shape[2] == 3 and b.shape[0] >= 1 and b.shape[1] >= 1):
        if not np.all(np.isfinite(b)):
            raise InputError("background contains NaN or Inf")
        return b
    raise InputError(f"background must be an RGB colour (3,) or an equirect image (H, W, 3), got shape {b.shape}")


def _brdf_params(brdf: dict) -> dict:
    """The BRDF keywords of a render call (``brdf, exponent, roughness, specular, diffuse``)."""
    return {k: brdf[k] for k in ("brdf", "exponent", "roughness", "specular", "diffuse") if k in brdf}


class Renderer:
    """Renders one bundle from one camera under any number of lightings.

    The mesh is rasterised once (the object and camera stay put); each :meth:`render` call only
    relights the vertices, interpolates and shades.  This is what makes a turntable cheap.

    Parameters
    ----------
    bundle : prtkit.Bundle
        A diffuse or glossy SH bundle.
    camera : Camera, optional
        Default: :func:`default_camera` framing the bundle for the image's aspect ratio.
    width, height : int
        Output size in pixels.
    ssaa : int
        Supersampling factor per axis (1..8): ``ssaa**2`` samples per pixel, box-filtered.
    cull : {"none", "back", "front"}
        Face culling; the depth buffer alone resolves visibility on closed meshes.
    """

    def __init__(self, bundle, camera: Camera | None = None, width: int = 800, height: int = 600, *,
                 ssaa: int = 1, cull: str = "none"):
        width, height = _check_size(width, height)
        if not isinstance(ssaa, (int, np.integer)) or not (1 <= int(ssaa) <= MAX_SSAA):
            raise InputError(f"ssaa must be an integer in 1..{MAX_SSAA}, got {ssaa!r}")
        if camera is None:
            camera = default_camera(bundle.positions, width / height)
        if not isinstance(camera, Camera):
            raise InputError(f"camera must be a prtkit.render.Camera, got {type(camera).__name__}")
        if not bundle.lighting_basis.is_sh:
            check_mode(bundle, "full" if bundle.transfer is not None or bundle.is_compressed else "raw")
        self.bundle, self.camera = bundle, camera
        self.width, self.height, self.ssaa = width, height, int(ssaa)
        W, H = width * self.ssaa, height * self.ssaa
        _check_size(W, H)
        self.raster: Raster = rasterize_mesh(bundle.positions, bundle.faces, camera, W, H, cull=cull)
        table, colors = bundle.material_table()
        # glTF MASK: holes show the solid surface behind them (prtkit.render.cutout)
        self.raster = discard_masked(self.raster, table, bundle.uvs, bundle.positions, bundle.faces, camera, W, H, cull)
        self.mask = self.raster.mask
        self.emitted = pixel_emission(self.raster, table, bundle.uvs)     # emitters' own radiance, or None
        # Albedo per pixel: the pixel's own material (base colour x texture by UV x vertex colour).
        if bundle.kind == "diffuse":
            # textures are mipmapped from the exact UV footprint of each (sub)pixel (render.texture)
            clip = project_vertices(bundle.positions, camera.view_projection(W, H))
            self.albedo = pixel_albedo(self.raster, table, bundle.uvs, colors, clip=clip)
            self.view_dirs = None
        else:
            self.albedo = None
            v = np.asarray(camera.position) - bundle.sample_positions.astype(np.float64)
            self.view_dirs = v / np.maximum(np.linalg.norm(v, axis=1, keepdims=True), 1e-30)
        self._rays = None
        self._cache: dict = {}
        # Texel bundles: each covered pixel reads the per-texel values at its lightmap UV, a
        # bilinear stencil over the covered texels (prtkit.atlas.stencil), built once per view.
        self._texel_stencil = None
        if bundle.layout == "texel":
            from ..atlas.stencil import GUTTER_DILATION, index_map_from_coords, texel_stencil

            aw, ah = bundle.atlas_size
            imap = index_map_from_coords(bundle.texel_coords, aw, ah, dilation=GUTTER_DILATION)
            corner_uv = bundle.lightmap_uvs.astype(np.float64)[bundle.faces.astype(np.int64)]
            b = self.raster.bary[self.mask].astype(np.float64)
            self._texel_stencil = texel_stencil(self.raster.face_id[self.mask], b[:, 1], b[:, 2], corner_uv, imap)

    def rays(self) -> np.ndarray:
        """(H*ssaa, W*ssaa, 3) world-space camera ray directions (cached)."""
        if self._rays is None:
            self._rays = self.camera.pixel_rays(self.width * self.ssaa, self.height * self.ssaa)
        return self._rays

    def render(self, light, *, mode: str = "full", exposure: float = 0.0, tonemap: str | None = None,
               background=None, background_rotation=None, sun=None, sun_samples: int = 16,
               sun_shadows: str = "adaptive", **brdf) -> np.ndarray:
        """Shade the view under ``light``: ``(height, width, 3)`` float32.

        Parameters
        ----------
        light : (n2, 3) array or object with ``.coeffs``
            SH lighting (already rotated), order matching the bundle.
        mode : str
            Transfer mode (module docstring).
        exposure : float
            EV stops; the linear result is multiplied by ``2**exposure``.
        tonemap : {None, "aces", "reinhard", "linear"}
            None (default) returns linear radiance; a name returns display-linear values in
            [0, 1] after that tone map (apply :func:`prtkit.render.encode_srgb` for sRGB).
        background : None, "sh", (3,) colour or (He, We, 3) equirect image
            What empty pixels show (linear radiance).  ``"sh"`` evaluates ``light`` along the ray.
        background_rotation : (3, 3), optional
            Rotation of the lighting, applied to an equirect background (sampled at R^T d).
        sun : prtkit.envmap.Sun, optional
            A sharp sun over ``light`` (the sky), diffuse or glossy bundles.  Its bounce light comes
            from the bounce part of the transfer, per row (glossy: toward each row's view, through
            the BRDF, :func:`prtkit.relight.sun.glossy_bounce_radiance`); its direct light is
            computed **per pixel**, with ``sun_samples`` shadow rays over its disk from each pixel's
            surface point (glossy: through the BRDF toward the pixel's own view direction,
            :func:`prtkit.relight.sun.glossy_direct_at`).  Below the horizon it adds nothing (night).
        sun_shadows : {"adaptive", "full"}
            Diffuse bundles: the disk rays only in the penumbra band bounded by one ray per pixel
            toward the disk's centre (default, :mod:`prtkit.render.sun_shadows`), or at every pixel.

            The sun follows ``mode``: ``"unshadowed"`` adds its direct light without shadow rays
            and no bounce light, ``"direct"`` its shadowed direct light and no bounce light,
            ``"raw"`` and ``"full"`` that plus its bounce from the raw split, ``"compressed"`` plus
            its bounce from the sun-split compression's ``bounce_*`` rows where the bundle has them
            (:func:`sun_bounce_rows`).
        **brdf
            Glossy BRDF parameters for :func:`prtkit.relight.glossy_exit_radiance`.
        """
        check_mode(self.bundle, mode)
        ev = check_exposure(exposure)
        if tonemap is not None:
            check_tonemap(tonemap)
        bg = _check_background(background)
        vals = vertex_radiance(self.bundle, light, mode, self.view_dirs, cache=self._cache, **brdf)
        if sun is not None and mode not in ("unshadowed", "direct"):
            vals = vals + self._sun_bounce(sun, brdf, mode)
        if "emission" in self.bundle.arrays:
            if self.albedo is not None:       # diffuse rows: the emitters' light, before the albedo
                vals = vals + self.bundle.arrays["emission"].astype(np.float64)
            else:                             # glossy rows are exit radiance with the emitters' terms in
                # them; the emitter's own L_e is drawn sharp per pixel below (self.emitted), not
                # interpolated from its rows
                vals = vals - self.bundle.arrays["emitted"].astype(np.float64)
        img = self._rows_to_pixels(vals)
        if sun is not None and not sun.is_night:
            if self.albedo is not None:       # diffuse: irradiance / pi, the albedo multiplies below
                shadows = "none" if mode == "unshadowed" else sun_shadows
                img[self.mask] += (self.sun_direct(sun, sun_samples, shadows).astype(np.float32)
                                   / np.float32(np.pi))
            else:                             # glossy: exit radiance, albedo and BRDF included
                img[self.mask] += self.sun_glossy_direct(sun, sun_samples, **brdf).astype(np.float32)
        if self.albedo is not None:
            img *= self.albedo
        if self.emitted is not None:
            img += self.emitted
        if bg is not None:
            empty = ~self.mask
            if isinstance(bg, str):
                l = light_coeffs(light)
                order = int(round(math.sqrt(l.shape[0])))
                d = self.rays()[empty]
                img[empty] = (sh.basis(order, d) @ l).astype(np.float32)
            elif bg.ndim == 1:
                img[empty] = bg
            else:
                equirect_background(bg, self.camera, self.mask, background_rotation, out=img)
        if self.ssaa > 1:
            s = self.ssaa
            img = img.reshape(self.height, s, self.width, s, 3).mean(axis=(1, 3), dtype=np.float64).astype(np.float32)
        if ev != 0.0:
            img = apply_exposure(img, ev)
        if tonemap is not None:
            img = _tonemap(img, tonemap)
        return np.ascontiguousarray(img, dtype=np.float32)

    def _rows_to_pixels(self, vals: np.ndarray) -> np.ndarray:
        """Per-row values ``(R, 3)`` at every (sub)pixel, ``(H*ssaa, W*ssaa, 3)`` float32: the
        raster's interpolation (vertex rows) or the lightmap stencil (texel rows); 0 off the mesh."""
        if self._texel_stencil is None:
            return self.raster.interpolate(vals)
        sidx, swt = self._texel_stencil
        img = np.zeros(self.mask.shape + (3,), dtype=np.float32)
        img[self.mask] = np.einsum("nk,nkc->nc", swt, vals[sidx])
        return img

    def _sun_bounce(self, sun, brdf: dict, mode: str = "raw") -> np.ndarray:
        """The sun's bounce light per row as ``mode`` sees it (:func:`sun_bounce_rows`), the raw
        split of a diffuse SH bundle through the compiled kernel of :meth:`_raw_bounce`."""
        from ..relight.sun import check_sun, sun_sh_coefficients

        check_sun(sun)
        b = self.bundle
        raw_split = mode not in ("unshadowed", "direct") and not (mode == "compressed" and b.bounce_storage is not None)
        if raw_split and not sun.is_night and b.kind == "diffuse" and b.lighting_basis.is_sh:
            fast = self._raw_bounce(b.lighting(sun_sh_coefficients(sun, b.order)))   # the bits of sun.sh(order)
            if fast is not None:
                return fast
        return sun_bounce_rows(b, sun, mode, self.view_dirs, brdf)

    def _raw_bounce(self, l) -> np.ndarray | None:
        """``T . l - T_d . l`` per row through the compiled raw kernel (float64 sums of the stored
        float32 transfer, as :func:`prtkit.relight.sun.bounce_irradiance` up to summation order), the
        channel-major copies kept for the view; None unless the bundle has both raw arrays and bounces."""
        b = self.bundle
        a = b.arrays
        if "transfer" not in a or "transfer_direct" not in a:
            return None
        if int(b.meta.get("bounces_run", b.meta.get("bounces", 0)) or 0) == 0:
            return None
        from ..relight.kernels import diffuse_raw_frame

        kept = self._cache.get("sun_bounce_transfer")
        if kept is None:
            kept = self._cache["sun_bounce_transfer"] = tuple(
                np.ascontiguousarray(np.moveaxis(a[k], 1, 0), dtype=np.float32) for k in ("transfer", "transfer_direct"))
        total = diffuse_raw_frame(kept[0], l)
        total -= diffuse_raw_frame(kept[1], l)
        return total

    def sun_glossy_direct(self, sun, samples: int = 16, **brdf) -> np.ndarray:
        """Glossy bundles: the sun's shadowed direct exit radiance at the covered pixels, ``(M, 3)``
        float64, albedo and BRDF included - :func:`prtkit.relight.sun.glossy_direct_at` each
        pixel's surface point and normal, toward the camera from that point, with the albedo
        interpolated as the rows' values are."""
        from ..brdf.model import resolve_brdf
        from ..relight.sun import glossy_direct_at

        b = self.bundle
        params = resolve_brdf(b.meta, **_brdf_params(brdf))
        p, n = self.surface_points()
        if getattr(self, "_pixel_views", None) is None:
            v = np.asarray(self.camera.position, dtype=np.float64)[None, :] - p
            self._pixel_views = v / np.maximum(np.linalg.norm(v, axis=1, keepdims=True), 1e-30)
            self._pixel_albedo = self._rows_to_pixels(b.albedo.astype(np.float64))[self.mask].astype(np.float64)
        from ..relight.sun_lobes import pixel_lobes_direct      # per-row glTF materials (roughness / metallic)

        lit = pixel_lobes_direct(b, p, n, self._pixel_views, self._pixel_albedo,
                                 lambda rows: self._rows_to_pixels(rows)[self.mask], sun, _brdf_params(brdf), samples)
        if lit is not None:
            return lit
        return glossy_direct_at(b, p, n, self._pixel_views, self._pixel_albedo, sun, params, samples=samples)

    def surface_points(self) -> tuple[np.ndarray, np.ndarray]:
        """World points and unit shading normals of the covered pixels, ``(M, 3)`` float64 each
        (interpolated from the mesh's vertices; cached for the view)."""
        if getattr(self, "_surface", None) is None:
            b = self.bundle
            f = self.raster.faces[self.raster.face_id[self.mask]]                 # (M, 3) vertex ids
            w = self.raster.bary[self.mask].astype(np.float64)                      # (M, 3) barycentrics
            p = np.einsum("mk,mkd->md", w, b.positions.astype(np.float64)[f])
            n = np.einsum("mk,mkd->md", w, b.normals.astype(np.float64)[f])
            n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-30)
            self._surface = (p, n)
        return self._surface

    def sun_direct(self, sun, samples: int = 16, shadows: str = "adaptive") -> np.ndarray:
        """The sun's shadowed direct irradiance at the covered pixels, ``(M, 3)`` float64 W m^-2:
        ``E_sun x`` the K-ray disk visibility of each pixel's surface point.

        ``shadows="adaptive"`` (default, from :data:`~prtkit.render.sun_shadows.ADAPTIVE_MIN_SAMPLES`
        samples; fewer are all traced): one ray per pixel toward the disk's centre and all
        ``samples`` disk rays only in the penumbra band it bounds
        (:func:`prtkit.render.sun_shadows.adaptive_visibility`, equal to the full estimator bit
        for bit wherever the disk rays agree with the centre ray; its counts in
        ``self.sun_shadow_stats``); ``"full"``: all disk rays at every pixel
        (:func:`prtkit.relight.sun.visibility_at`); ``"none"``: no rays, the disk's mean clamped
        cosine (the unshadowed mode)."""
        from ..relight.sun import visibility_at
        from .sun_shadows import ADAPTIVE_MIN_SAMPLES, adaptive_visibility, shadow_view

        if shadows not in ("adaptive", "full", "none"):
            raise InputError(f"sun shadows must be 'adaptive' or 'full', got {shadows!r}")
        p, n = self.surface_points()
        if shadows == "none":                   # the unshadowed mode: the disk's cosines alone
            from ..relight.sun import disk_cosines

            cos = disk_cosines(n, np.asarray(sun.disk_samples(int(samples)), dtype=np.float64))
            vis = np.where(cos > 0, cos, 0.0).mean(axis=1)
        elif shadows == "full" or (isinstance(samples, (int, np.integer)) and samples < ADAPTIVE_MIN_SAMPLES):
            vis = visibility_at(self.bundle, p, n, sun, samples=samples)
        else:
            if getattr(self, "_shadow_view", None) is None:           # the view's facets and creases, once
                self._shadow_view = shadow_view(self.bundle, self.raster, self.mask, p, n, self.camera)
            vis, self.sun_shadow_stats = adaptive_visibility(self.bundle, self._shadow_view, sun, samples=samples)
        return vis[:, None] * np.asarray(sun.irradiance, dtype=np.float64).reshape(1, 3)

    def coverage(self) -> np.ndarray:
        """(height, width) float32 fraction of each pixel's samples covered by the mesh."""
        m = self.mask.astype(np.float32)
        s = self.ssaa
        return m.reshape(self.height, s, self.width, s).mean(axis=(1, 3)) if s > 1 else m


def render(bundle, light, camera: Camera | None = None, width: int = 800, height: int = 600, *,
           mode: str = "full", exposure: float = 0.0, tonemap: str | None = None, background=None,
           background_rotation=None, ssaa: int = 1, cull: str = "none", sun=None, sun_samples: int = 16,
           **brdf) -> np.ndarray:
    """Render ``bundle`` under SH ``light``: ``(height, width, 3)`` float32, linear by default.

    One-shot form of :class:`Renderer` (see there and the module docstring for every parameter).
    ``tonemap=None`` returns linear radiance times ``2**exposure``; save it with
    :func:`prtkit.render.save_image` (which applies the tone map for PNG).
    """
    check_mode(bundle, mode)
    check_exposure(exposure)
    if tonemap is not None:
        check_tonemap(tonemap)
    _check_background(background)
    r = Renderer(bundle, camera, width, height, ssaa=ssaa, cull=cull)
    return r.render(light, mode=mode, exposure=exposure, tonemap=tonemap, background=background,
                    background_rotation=background_rotation, sun=sun, sun_samples=sun_samples, **brdf)


def sun_bounce_rows(bundle, sun, mode: str, view_dirs=None, brdf: dict | None = None) -> np.ndarray:
    """The sun's bounce light per row as transfer ``mode`` sees it, ``(R, 3)`` float64: zero for
    ``"unshadowed"`` and ``"direct"`` (no interreflection) and at night; ``"compressed"`` reads the
    sun-split compression's stored ``bounce_*`` rows of a diffuse bundle where it has them (else the
    raw split, as ``"raw"`` and ``"full"`` do).  Diffuse: irradiance before albedo; glossy: exit
    radiance toward ``view_dirs (R, 3)`` (:func:`prtkit.relight.sun.glossy_bounce_radiance`)."""
    from ..relight.sun import bounce_irradiance, check_sun, glossy_bounce_radiance, sun_sh_coefficients

    check_sun(sun)
    if mode in ("unshadowed", "direct") or sun.is_night:
        return np.zeros((bundle.n_rows, 3))
    if bundle.kind == "glossy":
        return glossy_bounce_radiance(bundle, sun, view_dirs, **_brdf_params(brdf or {}))
    if bundle.kind != "diffuse":
        raise BundleKindError(f"a runtime sun is drawn over diffuse and glossy bundles; this one is {bundle.kind}")
    coeffs = sun_sh_coefficients(sun, bundle.order) if bundle.lighting_basis.is_sh else sun.sh(bundle.order or 8)
    l = bundle.lighting(coeffs)
    if mode == "compressed" and bundle.bounce_storage is not None:
        return bundle.bounce_storage.irradiance(l)
    return bounce_irradiance(bundle, l)
