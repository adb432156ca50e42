"""Directional texel transfer: the normal map applied per pixel at render time.

A scalar texel bake (the default) folds each texel's shading normal into its transfer row: one
normal per texel.  When the normal map is finer than the lightmap, engines bake instead the
**incident radiance** per texel and apply the normal per pixel.  In prtkit that transfer is the
glossy texel bake (``bake(..., texels=N, glossy=True)``): per texel the matrix ``M_p`` maps the
lighting to the SH coefficients of the radiance arriving there (self-shadowed, interreflected), over
the hemisphere of the *surface* normal (light from below the surface is blocked by it; the normal
map does not move that horizon).  A pixel with shading normal ``n`` then has

    E(n) = sum_i  A_l(i) c_i y_i(n),       c = M_p @ l, bilinearly filtered over the texels (stencil)

with ``A_l`` the clamped cosine's zonal coefficients divided by pi (Ramamoorthi and Hanrahan 2001):
``A_0 = 1``, ``A_1 = 2/3``, ``A_2 = 1/4``, ``A_3 = 0``, ``A_4 = -1/24``, 0 for odd l > 1
(:func:`cosine_zonal`), and the pixel's radiance is ``albedo(pixel) * E(n)`` as for scalar rows.  ``n`` comes from the
normal map at the pixel (:func:`prtkit.mesh.normal_maps.shading_normals` on the scene's mesh).

Cost against the scalar transfer (order n, C channels, float32): ``4 n^2 C`` bytes a texel scalar,
``4 n^4 C`` directional (n^2 times more: 25 x at order 5); truncating the stored rows to band 1
("SH-L1 directional", 4 rows) costs 4 x but misses the cosine's band-2 term (9 % low on a plane
tilted 30 degrees under a light from the side; band 2, 9 rows: 0.8 %).  The scalar transfer stays
the default: exact for the texel's own normal, n^2 times smaller, and the form every stage
(compression, viewer, export) reads.  The directional form is opt-in: ``prtkit render|turntable
--directional`` (:class:`DirectionalRenderer`, :func:`load_directional_mesh`) and, for engines,
``prtkit export --directional`` (:mod:`prtkit.export.directional`).
"""

from __future__ import annotations

import numpy as np

from ..errors import BundleKindError, InputError


def cosine_zonal(order: int) -> np.ndarray:
    """``(order,)`` float64: ``A_l / pi`` of the clamped cosine ``max(0, cos theta)``, l = 0..order-1
    (1, 2/3, 1/4, 0, -1/24, ...): the Funk-Hecke factors of :func:`prtkit.sh.clamped_cosine_zh`."""
    from ..sh import clamped_cosine_zh, funk_hecke_factors

    return funk_hecke_factors(clamped_cosine_zh(order)) / np.pi


class DirectionalView:
    """What the directional shading of one view needs, computed once (a turntable of the lighting
    re-uses it): the texel stencil, the pixel normals' weighted SH ``A_l y_i(n)`` and the albedo.

    Parameters
    ----------
    bundle : prtkit.Bundle, kind "glossy", layout "texel", SH basis
    mesh : prtkit.mesh.Mesh the bundle was baked from (its normal maps, tangents and normal-map UVs;
        the bundle's faces are the mesh's, in order and corner order)
    raster : prtkit.render.Raster of ``bundle.positions`` / ``bundle.faces``
    clip : (V, 4) clip-space vertices of the raster, or None: the albedo is then not mipmapped
    """

    def __init__(self, bundle, mesh, raster, clip=None):
        from ..atlas.stencil import GUTTER_DILATION, index_map_from_coords, texel_stencil
        from ..sh import basis as sh_basis
        from .texture import pixel_albedo

        if bundle.kind != "glossy" or bundle.layout != "texel" or not bundle.lighting_basis.is_sh:
            raise BundleKindError("directional shading needs a glossy SH texel bundle "
                                  "(bake with texels=N, glossy=True)")
        if len(mesh.faces) != len(bundle.faces):
            raise InputError(f"mesh: {len(mesh.faces)} faces, but the bundle has {len(bundle.faces)}; give the "
                             "scene the bundle was baked from")
        self.bundle, self.raster, self.mask = bundle, raster, raster.mask
        fid = raster.face_id[self.mask].astype(np.int64)
        b = raster.bary[self.mask].astype(np.float64)
        aw, ah = bundle.atlas_size
        imap = index_map_from_coords(bundle.texel_coords, aw, ah, dilation=GUTTER_DILATION)
        corner_uv = bundle.lightmap_uvs.astype(np.float64)[bundle.faces.astype(np.int64)]
        self.sidx, self.swt = texel_stencil(fid, b[:, 1], b[:, 2], corner_uv, imap)
        self.normals = pixel_normals(bundle, mesh, fid, b)                          # (P, 3)
        order = bundle.order
        A = cosine_zonal(order)[np.repeat(np.arange(order), 2 * np.arange(order) + 1)]
        self.weighted_basis = sh_basis(order, self.normals) * A                     # (P, n2)
        table, colors = bundle.material_table()
        self.albedo = pixel_albedo(raster, table, bundle.uvs, colors, clip=clip)
        # emitters: the light they send (the per-row ``emission``, filtered like the transfer) and,
        # on their own pixels, their emitted radiance - constant terms, as in the scalar renderer
        self.emission = None
        if "emission" in bundle.arrays:
            e = np.zeros(self.mask.shape + (3,), dtype=np.float32)
            e[self.mask] = np.einsum("pk,pkc->pc", self.swt,
                                     bundle.arrays["emission"].astype(np.float64)[self.sidx])
            self.emission = e
        from .emission import pixel_emission
        self.emitted = pixel_emission(raster, table, bundle.uvs)

    def irradiance(self, light, use_compressed: bool | None = None) -> np.ndarray:
        """``(H, W, 3)`` float32 transferred irradiance ``E(n_pixel)`` under SH ``light (n2, 3)``.

        ``use_compressed``: the bundle's CPCA route (default when it is compressed: each cluster's
        matrices applied to the lighting once) or its raw matrices (:meth:`prtkit.Bundle.transferred_radiance`)."""
        c_rows = self.bundle.transferred_radiance(np.asarray(light, dtype=np.float64),
                                                  use_compressed=use_compressed)            # (R, 3, n2)
        c = np.einsum("pk,pkcj->pcj", self.swt, c_rows[self.sidx])                       # (P, 3, n2)
        out = np.zeros(self.mask.shape + (3,), dtype=np.float32)
        out[self.mask] = np.einsum("pcj,pj->pc", c, self.weighted_basis)
        return out

    def render(self, light, use_compressed: bool | None = None) -> np.ndarray:
        """``(H, W, 3)`` float32 linear radiance: ``albedo(pixel) * (E(n_pixel) + emission) + L_e``
        (the emitters' terms only in a scene with emitters, :mod:`prtkit.render.emission`)."""
        E = self.irradiance(light, use_compressed)
        if self.emission is not None:
            E += self.emission
        img = self.albedo * E
        if self.emitted is not None:
            img += self.emitted
        return img


#: Render modes the directional option draws: the default route, the raw matrices, the CPCA route.
DIRECTIONAL_MODES = {"full": None, "raw": False, "compressed": True}


def check_directional(bundle, mesh=None) -> None:
    """Raise (one line, what to do) unless ``bundle`` is a glossy SH texel bundle and ``mesh`` (when
    given) is its scene with a normal map: :class:`BundleKindError` / :class:`InputError`."""
    if bundle.kind != "glossy" or bundle.layout != "texel" or not bundle.lighting_basis.is_sh:
        raise BundleKindError(f"--directional needs a glossy SH texel bundle (incident transfer per texel); this one "
                              f"is {bundle.kind}, {bundle.basis}, {bundle.layout} rows: bake it with "
                              "prtkit bake SCENE --texels N --glossy")
    if mesh is None:
        return
    if mesh.corner_tangents is None or not any(m.normal_texture is not None for m in mesh.materials):
        raise InputError("--directional: the scene has no normal map, so the per-pixel normal is the vertex "
                         "normal; drop --directional (the scalar texel bake is exact then), or give the "
                         "normal-mapped scene with --mesh")
    if len(mesh.faces) != len(bundle.faces):
        raise InputError(f"--mesh: {len(mesh.faces)} faces, but the bundle has {len(bundle.faces)}; give the "
                         "scene the bundle was baked from")
    want = bundle.meta.get("mesh_sha256")
    if want:
        from ..bundle import mesh_hash

        if mesh_hash(mesh.positions.astype(np.float32), mesh.faces.astype(np.uint32)) != want:
            raise InputError("--mesh is not the scene the bundle was baked from (its mesh hash differs); give "
                             "that scene (and the bake's --crease-angle)")


def load_directional_mesh(bundle, mesh_path=None, bundle_path=None):
    """The normal-mapped scene of a directional render or export, checked against ``bundle``
    (:func:`check_directional`): ``mesh_path``, or the bake's recorded source file (as recorded,
    else beside ``bundle_path``).  Raises one-line :class:`InputError` / :class:`BundleKindError`."""
    from pathlib import Path

    from ..fileio import check_input_file
    from ..mesh import load_mesh

    check_directional(bundle)
    if mesh_path is None:
        src = bundle.meta.get("source")
        near = Path(bundle_path).parent / Path(str(src)).name if src and bundle_path is not None else None
        if src and not Path(str(src)).is_file() and near is not None and near.is_file():
            src = str(near)
        if not src or not Path(str(src)).is_file():
            raise InputError("--directional needs the normal-mapped scene the bundle was baked from; give it with "
                             "--mesh SCENE" + (f" (the bake's source '{src}' is not there)" if src else ""))
        mesh_path = str(src)
    check_input_file(mesh_path, "mesh")
    m = load_mesh(mesh_path, crease_angle=bundle.meta.get("crease_angle", 30.0))
    check_directional(bundle, m)
    return m


class DirectionalRenderer:
    """A view of a glossy texel bundle shaded with the per-pixel normal (``prtkit render --directional``).

    The drop-in counterpart of :class:`prtkit.render.Renderer` for the CLI's render and turntable:
    :meth:`render` takes the lighting, a mode of :data:`DIRECTIONAL_MODES` and the same background
    arguments; supersampling renders ``ssaa`` x ``ssaa`` subpixels and averages them.  Emitters add
    their light as in :class:`prtkit.render.Renderer` (:meth:`DirectionalView.render`).
    """

    def __init__(self, bundle, mesh, camera, width: int, height: int, *, ssaa: int = 1):
        from .raster import project_vertices, rasterize_mesh

        check_directional(bundle, mesh)
        self.bundle, self.camera, self.width, self.height, self.ssaa = bundle, camera, int(width), int(height), int(ssaa)
        W, H = self.width * self.ssaa, self.height * self.ssaa
        raster = rasterize_mesh(bundle.positions, bundle.faces, camera, W, H)
        clip = project_vertices(bundle.positions, camera.view_projection(W, H))
        self.view = DirectionalView(bundle, mesh, raster, clip)
        self.mask = raster.mask
        self._rays = None

    def render(self, light, *, mode: str = "full", background=None, background_rotation=None, sun=None,
               sun_samples: int = 16, **brdf) -> np.ndarray:
        """``(height, width, 3)`` float32 linear radiance; ``background`` as :meth:`Renderer.render`'s
        (no runtime ``sun``, no glossy ``brdf`` parameters: the cosine lobe is the shading)."""
        import math

        from .. import sh
        from .background import equirect_background
        from .lighting import light_coeffs

        if mode not in DIRECTIONAL_MODES:
            raise InputError(f"--directional renders modes {', '.join(DIRECTIONAL_MODES)}, not {mode!r}")
        if sun is not None:
            raise InputError("the directional option does not draw a runtime sun; drop --sun / --time")
        if brdf:
            raise InputError(f"--brdf-param {', '.join(brdf)}: the directional option shades the diffuse (cosine) "
                             "lobe only; drop it")
        img = self.view.render(light, DIRECTIONAL_MODES[mode])
        if background is not None:
            empty = ~self.mask
            if isinstance(background, str):
                l = light_coeffs(light)
                if self._rays is None:
                    self._rays = self.camera.pixel_rays(self.width * self.ssaa, self.height * self.ssaa)
                img[empty] = (sh.basis(int(round(math.sqrt(l.shape[0]))), self._rays[empty]) @ l).astype(np.float32)
            elif np.asarray(background).ndim == 1:
                img[empty] = np.asarray(background, np.float32)
            else:
                equirect_background(np.asarray(background, np.float32), self.camera, self.mask, background_rotation,
                                    out=img)
        if self.ssaa > 1:
            s = self.ssaa
            img = img.reshape(self.height, s, self.width, s, 3).mean(axis=(1, 3), dtype=np.float64).astype(np.float32)
        return np.ascontiguousarray(img, dtype=np.float32)

    def coverage(self) -> np.ndarray:
        """(height, width) float32 fraction of each pixel's samples covered by the mesh."""
        m = self.mask.astype(np.float32)
        s = self.ssaa
        return m.reshape(self.height, s, self.width, s).mean(axis=(1, 3)) if s > 1 else m


def pixel_normals(bundle, mesh, fid: np.ndarray, bary: np.ndarray) -> np.ndarray:
    """Shading normals ``(P, 3)`` of pixels on faces ``fid`` at barycentrics ``bary``: the vertex
    normals interpolated and normalised, then the normal map (:mod:`prtkit.mesh.normal_maps`)."""
    from ..mesh.normal_maps import shading_normals

    N = np.einsum("pk,pkj->pj", bary, bundle.normals.astype(np.float64)[bundle.faces.astype(np.int64)[fid]])
    N /= np.maximum(np.linalg.norm(N, axis=1, keepdims=True), 1e-30)
    return shading_normals(mesh, fid, bary, N) if mesh.corner_tangents is not None else N


def directional_irradiance(bundle, mesh, raster, light) -> np.ndarray:
    """Per-pixel transferred irradiance ``E(n_pixel)`` ``(H, W, 3)`` float32 of a glossy texel bundle
    (:class:`DirectionalView` for one lighting)."""
    return DirectionalView(bundle, mesh, raster).irradiance(light)


def render_directional(bundle, mesh, camera, width: int, height: int, light) -> np.ndarray:
    """Linear radiance ``(height, width, 3)`` float32 of a glossy texel bundle shaded as directional
    diffuse transfer: ``albedo(pixel) * E(n_pixel)`` (module docstring), textures mipmapped."""
    from .raster import project_vertices, rasterize_mesh

    raster = rasterize_mesh(bundle.positions, bundle.faces, camera, width, height)
    clip = project_vertices(bundle.positions, camera.view_projection(width, height))
    return DirectionalView(bundle, mesh, raster, clip).render(light)
