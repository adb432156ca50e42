"""The per-frame relighting engine: everything that does not change with the lighting, done once.

    r = Relighter(bundle)                       # raw or CPCA, diffuse or glossy
    for light in turn(sky, 60):                 # lighting that changes every frame
        radiance = r.frame(light)               # (V, 3) float64, linear, albedo included

Per frame, a diffuse bundle costs one lighting rotation (if any), the cluster table (K (P+1) dot
products per channel) and P multiply-adds per vertex and channel (compiled kernel; two threads on
large meshes), or with raw transfer one n2-long dot product per vertex and channel.  A glossy bundle also needs the view: the
response vectors (see :mod:`.response`) are rebuilt only when the view directions or the camera
position change, so a fixed camera pays only the transferred radiance and n2-long dot products.
A compressed glossy bundle carrying the exit-radiance form for its BRDF (:mod:`.exit_transfer`,
Sloan et al. 2003) has no response vectors at all: a moving camera costs the same as a fixed one.
"""

from __future__ import annotations

import numpy as np

from ..errors import BundleKindError
from .terms import FrameTerms, emission_exit_radiance

__all__ = ["Relighter", "FrameTerms", "FRAME_ENGINES"]

#: The registry: basis family (``bundle.lighting_basis.family``) or row layout (``"probe"``,
#: looked up first) -> the Relighter subclass that relights it.  Filled by the engine modules
#: (:mod:`.sh_relighter`, :mod:`.pixel_basis`, :mod:`.probe_relighter`), which ``prtkit.relight``
#: imports.
FRAME_ENGINES: dict[str, type] = {}


class Relighter:
    """Fast repeated relighting of one bundle.

    Parameters
    ----------
    bundle : prtkit.Bundle
        Diffuse or glossy, SH basis, raw and/or CPCA-compressed; or diffuse ``cubemap:N`` (pixel
        basis: raw, CPCA/PCA, wavelet or H-matrix, :mod:`prtkit.relight.pixel_basis`), whose
        ``frame(light, rotation)`` takes the ``(6 N^2, 3)`` texel means, an environment image or
        SHLight (projected per frame), or a :class:`prtkit.relight.PixelBasisLight`.
    use_compressed : bool, optional
        Default: the compressed route when the bundle is compressed, else the raw transfer.
    view_dirs : (V, 3) float array, optional
        Glossy only: fixed unit directions from each vertex toward the viewer.
    camera_position : (3,) float array, optional
        Glossy only: a fixed camera; view directions are ``normalize(camera - position)``.
    brdf, exponent, roughness, specular, diffuse : optional
        Glossy reflectance (see :func:`prtkit.relight.glossy_exit_radiance`); defaults from
        ``bundle.meta['brdf']`` then :data:`prtkit.brdf.model.DEFAULTS`.
    kernel : {"numba", "numpy"}
        CPCA per-vertex accumulation: compiled kernel (default) or numpy reference.
    weights : {"float32", "float16", "snorm16", "snorm8"}
        Diffuse CPCA, compiled kernel: encoding in which the per-vertex weights are held in memory
        and streamed each frame (:data:`prtkit.relight.kernels.WEIGHT_ENCODINGS`, the glTF
        export's encodings).  float16 halves their bytes and rounds each weight to 11 significant
        bits (relative error <= 2^-11); snorm16 / snorm8 store ``rint(w / s_kj * Q)`` with the
        per-cluster bound ``s_kj`` (error <= s_kj / 2Q, Q = 32767 / 127); docs/relight.md.
    threads : {None, 1, 2}
        Compiled frames (diffuse raw and CPCA, glossy CPCA): threads of the per-vertex pass.  None:
        two from :data:`prtkit.relight.kernels.PARALLEL_MIN_VERTICES` vertices (diffuse) or
        :data:`~prtkit.relight.kernels.GLOSSY_PARALLEL_MIN_VERTICES` (glossy) on a multi-core machine.
    precision : {"float64", "float32"}
        ``"float32"`` (opt-in; compiled diffuse CPCA with P = 8): frames written into a float32
        ``out=`` use the single-precision row pass (:mod:`prtkit.relight.row_order`), within
        ``7 * 2**-24 * |albedo| * sum |terms|`` of the default; every other frame is the float64 one.
    light_terms : int >= 1, optional
        Wavelet cube-map bundles: lighting terms kept per frame (default: every term).
    fixed_view : bool
        Glossy only: on each view change collapse the transfer toward that view
        (:mod:`.view_collapse`), so that frames cost what a raw diffuse frame costs.  Best when the
        camera stays while the lighting changes (turntables); a view change becomes expensive.
    glossy_form : {None, "exit", "incident"}
        Glossy only.  "exit": the exit-radiance transfer of Sloan et al. 2003 for the fixed BRDF
        (:mod:`.exit_transfer`; compressed route: the bundle's ``exit_*`` arrays, raw route: built
        from the raw transfer); a moving camera costs no response rebuild.  "incident": the
        incident-radiance form (any BRDF).  None: "exit" when the bundle carries a compressed exit
        form for the resolved BRDF and the CPCA route is used without ``fixed_view``, else
        "incident".

    Attributes
    ----------
    albedo : (V, 3) float64
    brdf : BRDF or None
        Resolved glossy parameters (None for diffuse bundles).
    lobes : prtkit.brdf.per_row.RowLobes or None
        Glossy bundles with per-row materials (``roughness`` / ``metallic``) relit without BRDF
        parameters: each row's own GGX lobe, F0 and diffuse weight (``brdf`` is then unused).
    """

    def __new__(cls, bundle, *args, **kwargs):
        # ``Relighter(bundle, ...)`` builds the engine of the bundle's basis family; a subclass
        # named directly is built as itself.
        if cls is Relighter:
            family = bundle.lighting_basis.family
            # a row layout with its own engine (probe rows: incident radiance), else the basis family's
            cls = FRAME_ENGINES.get(bundle.layout) or FRAME_ENGINES.get(family)
            if cls is None:
                raise BundleKindError(f"no relighter is registered for basis {bundle.basis}")
        return super().__new__(cls)

    def lighting(self, light, rotation=None):
        """Validated ``(n2, 3)`` float64 lighting vector of ``light`` in the bundle's basis, rotated
        by ``rotation`` if given."""
        raise NotImplementedError

    def _run(self, light, rotation, view_dirs, camera_position, fused: bool):
        raise NotImplementedError

    def frame_terms(self, light, rotation=None, view_dirs=None, camera_position=None) -> FrameTerms:
        """One frame, split into irradiance (before albedo) and specular: see :class:`FrameTerms`.

        Parameters
        ----------
        light : (n2, 3) array or lighting object with ``.coeffs`` (e.g. SHLight); cube-map
            bundles: texel means, an environment or a PixelBasisLight
        rotation : (3, 3) rotation matrix, optional
            Rotates the lighting (``D(R) @ l``, a feature at d moves to R d) before shading.
        view_dirs, camera_position : optional
            Glossy: a new view for this and the following frames (see ``set_view``).
        """
        irr, spec = self._run(light, rotation, view_dirs, camera_position, fused=False)
        return FrameTerms(irr, spec)

    #: Whether :meth:`_run` takes ``out=`` and writes the frame into it (the compiled diffuse SH
    #: kernels); other engines compute the frame and :meth:`frame` copies it into ``out``.
    _writes_into = False

    def frame(self, light, rotation=None, view_dirs=None, camera_position=None, *, sun=None, out=None):
        """Exit radiance of one frame, ``(V, 3)`` float64, linear, albedo included.

        See :meth:`frame_terms` for the parameters; equals ``albedo * irradiance + specular``
        (computed in one pass: the albedo multiply is fused into the kernels).  ``sun``
        (:class:`prtkit.envmap.Sun`) adds the sun's **bounce** light through the bounce part of the
        transfer (glossy: toward this frame's view, :meth:`sun_glossy_bounce`); its direct light,
        with its sharp shadow, is the renderer's (per pixel) or
        :meth:`prtkit.Bundle.exit_radiance`'s (per row) - :mod:`prtkit.relight.sun`.
        ``rotation`` turns the lighting, not the sun (a sun-split CPCA bundle relights the sky and
        the sun's bounce in one compiled pass, :meth:`_fused_sun_route`; equal to the two passes to
        float64 summation order).  Bundles of scenes with emissive surfaces add
        their constant light, ``albedo * emission + emitted`` (docs/format.md).

        ``out`` : ``(V, 3)`` float32 or float64 C-contiguous array, optional - the frame is
        written into it and it is returned (e.g. the buffer an engine uploads; float32 halves the
        bytes written).  The values are the float64 frame rounded once to ``out.dtype``.
        """
        if out is not None:
            from .kernels import check_out

            check_out(out, self.n_vertices)
        em = emission_exit_radiance(self.bundle)         # emitters' constant light (prtkit.baking.emission)
        if sun is not None and em is None and view_dirs is None and camera_position is None:
            fused = self._fused_sun_frame(light, rotation, sun, out)
            if fused is not None:
                return fused
        into = out is not None and sun is None and em is None and self._writes_into
        res = self._run(light, rotation, view_dirs, camera_position, fused=True, **({"out": out} if into else {}))
        if sun is not None:
            if self.bundle.kind == "glossy":
                res = res + self.sun_glossy_bounce(sun)
            else:
                res = self._add_sun_bounce(res, sun)
        if em is not None:
            res = res + em
        if out is not None and res is not out:
            out[...] = res
            res = out
        return res

    def sun_glossy_bounce(self, sun):
        """Glossy: the sun's bounce exit radiance toward the current view, albedo and BRDF included,
        ``(V, 3)`` float64 (:func:`prtkit.relight.sun.glossy_bounce_radiance`; zero at night)."""
        from .sun import check_sun, glossy_bounce_radiance

        check_sun(sun)
        if sun.is_night:
            return np.zeros((self.n_vertices, 3))
        if getattr(self, "lobes", None) is not None:      # per-row materials: each row's own lobe
            return glossy_bounce_radiance(self.bundle, sun, self.view_directions())
        m = self.brdf.as_meta()
        return glossy_bounce_radiance(self.bundle, sun, self.view_directions(), brdf=m["model"],
                                      exponent=m["exponent"], roughness=m["roughness"], specular=m["specular"],
                                      diffuse=m["diffuse"])

    def _sun_light(self, sun):
        """The sun's lighting vector in the bundle's basis: SH bundles by
        :func:`prtkit.relight.sun.sun_sh_coefficients` (the same bits as ``sun.sh(order)``, no
        SHLight per frame), other bases through :meth:`lighting` of the sun's SH."""
        b = self.bundle
        if b.lighting_basis.is_sh:
            from .sun import sun_sh_coefficients

            return self.lighting(sun_sh_coefficients(sun, b.order))
        return self.lighting(sun.sh(b.order or 8))

    def _bounce_route(self):
        """``(cluster vectors, StreamingWeights)`` of a sun-split compression's bounce rows for the
        compiled CPCA frame (kept), or None where the bounce comes from the raw split or numpy."""
        b = self.bundle
        raw_split = "transfer" in b.arrays and "transfer_direct" in b.arrays
        if raw_split or b.bounce_storage is None or getattr(self, "kernel", "numba") != "numba":
            return None
        frames = self.__dict__.get("_bounce_frames")
        if frames is None:
            from .kernels import StreamingWeights, cluster_vectors

            frames = self._bounce_frames = (
                cluster_vectors(b, np.float32, prefix="bounce_"),
                StreamingWeights(b.arrays["cpca_cluster"], b.arrays["bounce_weights"], "float32"))
        return frames

    def _fused_sun_route(self):
        """``(A, stream)`` of one compiled CPCA pass that relights the sky through the transfer and
        the sun through the bounce rows at once (a sun-split compression, float32 weights), kept;
        None otherwise.  The two share their clusters, so they stack: weights ``[w (P), w_b (Pb)]``
        per vertex, and cluster vectors over a stacked lighting ``[l_sky; l_sun]`` (2 n2 long) -
        the mean row ``[mean, mean_b]``, the transfer's basis rows ``[u_j, 0]``, the bounce's
        ``[0, u_bj]`` - so the cluster table holds ``mean . l_sky + mean_b . l_sun``, ``u_j . l_sky``
        and ``u_bj . l_sun``."""
        kept = self.__dict__.get("_fused_sun")
        if kept is not None:
            return kept or None
        ok = (self.bundle.kind == "diffuse" and self._writes_into and getattr(self, "use_compressed", False)
              and getattr(self, "kernel", None) == "numba" and getattr(getattr(self, "_stream", None), "dtype", None)
              == "float32")
        frames = self._bounce_route() if ok else None
        if frames is None or frames[0].shape[1] != self._A.shape[1]:
            self._fused_sun = False
            return None
        from .kernels import StreamingWeights

        A, Ab = self._A, frames[0]
        C, K, n2 = max(A.shape[0], Ab.shape[0]), A.shape[1], A.shape[3]
        P = A.shape[2] - 1
        Z = np.zeros((C, K, P + Ab.shape[2], 2 * n2), np.float32)
        Z[:, :, :P + 1, :n2] = A
        Z[:, :, 0, n2:] = Ab[:, :, 0]
        Z[:, :, P + 1:, n2:] = Ab[:, :, 1:]
        a = self.bundle.arrays
        W = np.concatenate([a["cpca_weights"], a["bounce_weights"]], axis=1)
        self._fused_sun = (Z, StreamingWeights(a["cpca_cluster"], W, "float32"))
        return self._fused_sun

    def _fused_sun_frame(self, light, rotation, sun, out):
        """``albedo (T . l + T_b . l_sun)`` in one compiled pass (:meth:`_fused_sun_route`), the
        float64 sums written into ``out`` if given; None where that route does not apply.  Equal to
        the two-pass ``frame(l) + albedo * sun_bounce(sun)`` to float64 summation order."""
        from .kernels import diffuse_frame
        from .sun import check_sun

        check_sun(sun)
        route = None if sun.is_night else self._fused_sun_route()
        if route is None:
            return None
        l = np.concatenate([self.lighting(light, rotation), self._sun_light(sun)], axis=0)
        return diffuse_frame(route[0], l, route[1], self._albedo32, threads=self.threads, out=out)

    def _add_sun_bounce(self, res, sun):
        """``res + albedo * sun_bounce(sun)`` (diffuse).  With the compiled bounce frame of a
        sun-split compression the bounce is written into a buffer kept for the next frame,
        multiplied by the albedo there and added in place to ``res`` (the fresh array of this
        frame's ``_run``): the same float64 operations, so the same bits, without three (V, 3)
        temporaries.  (The kernel is not handed the albedo: it would fold an albedo constant per
        cluster into its table, which rounds differently from the per-row product.)"""
        from .kernels import diffuse_frame
        from .sun import check_sun

        check_sun(sun)
        frames = self._bounce_route() if self._writes_into and not sun.is_night else None
        if frames is None or res.dtype != np.float64:
            return res + self.albedo * self.sun_bounce(sun)
        buf = self.__dict__.get("_sun_bounce_buf")
        if buf is None:
            buf = self._sun_bounce_buf = np.empty((self.n_vertices, 3))
        diffuse_frame(frames[0], self._sun_light(sun), frames[1], threads=self.threads, out=buf)
        np.multiply(buf, self.albedo, out=buf)
        res += buf
        return res

    def sun_bounce(self, sun):
        """The sun's bounce irradiance per row, before albedo, ``(R, 3)`` float64 (zero at night)."""
        from .sun import bounce_irradiance, check_sun

        check_sun(sun)
        if sun.is_night:
            return np.zeros((self.n_vertices, 3))
        l = self._sun_light(sun)
        frames = self._bounce_route()
        if frames is None:
            return bounce_irradiance(self.bundle, l)
        # the bounce rows of a sun-split compression, through the compiled CPCA frame
        from .kernels import diffuse_frame

        return diffuse_frame(frames[0], l, frames[1], None, threads=self.threads)
