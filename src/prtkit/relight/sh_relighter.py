"""The relighter of SH bundles: diffuse and glossy, raw and CPCA (see :mod:`prtkit.relight.relighter`).

Per frame, a diffuse bundle costs one lighting rotation (if any), the cluster table (K (P+1) dot
products per channel) and P multiply-adds per vertex and channel (compiled kernel; two threads on
large meshes), or with raw transfer one n2-long dot product per vertex and channel.  A glossy
bundle also needs the view: the response vectors (:mod:`prtkit.brdf.response`) are rebuilt only
when the view directions or the camera position change; a compressed glossy bundle carrying the
exit-radiance form for its BRDF (:mod:`.exit_transfer`) has none at all.
"""


from __future__ import annotations

import numpy as np

from ..errors import BundleKindError, InputError
from ..brdf.model import resolve_brdf
from .glossy import check_view_dirs, material_lobes
from .kernels import (ROW_LAYOUT_MIN_VERTICES, WEIGHT_ENCODINGS, StreamingWeights, cluster_vectors,
                      component_major, diffuse_cpca, diffuse_frame, diffuse_raw, diffuse_raw_cm_frame, diffuse_table,
                      frame_threads, glossy_cpca, glossy_raw, glossy_table, glossy_table_numba, table_rows)
from .lighting import light_coeffs, rotate_light
from ..brdf.response import build_response, normalised_normals
from ..brdf.lobes import cosine_lobe
from .exit_transfer import exit_table_numba
from .glossy_kernels import camera_views, glossy_cpca_camera
from .view_collapse import collapse_cpca, collapse_raw
from .relighter import FRAME_ENGINES, Relighter

__all__ = ["SHRelighter"]


class SHRelighter(Relighter):
    """:class:`~prtkit.relight.Relighter` of an SH bundle (its parameters and attributes).

    ``precision`` : {"float64", "float32"}
        ``"float32"`` (opt-in; compiled diffuse CPCA bundles with P = 8 components): a frame
        written into a float32 ``out=`` takes the single-precision row pass
        (:func:`prtkit.relight.row_order.diffuse_rows8_f32`: 4-lane float32 sums of the float64
        table rounded once to float32), within ``7 u |albedo| sum_j |w_j E_j|`` (u = 2^-24, the
        sum over the row's table terms; 8 u with a float64 albedo) of the default frame's float32
        output, the same bytes on 1 and 2 threads.  Every other frame (no ``out``, a float64
        ``out``, :meth:`frame_terms`, a sun) is the float64 one.  The default ``"float64"``: the
        float64 sums, rounded once to ``out``'s dtype.
    """

    def __init__(self, bundle, use_compressed: bool | None = None, *, view_dirs=None, camera_position=None,
                 brdf=None, exponent=None, roughness=None, specular=None, diffuse=None, kernel: str = "numba",
                 fixed_view: bool = False, weights: str = "float32", threads: int | None = None,
                 light_terms: int | None = None, glossy_form: str | None = None, precision: str = "float64"):
        if light_terms is not None:
            raise InputError("light_terms applies to wavelet (cube-map) bundles; this is an SH bundle")
        if kernel not in ("numba", "numpy"):
            raise InputError(f"kernel must be 'numba' or 'numpy', got {kernel!r}")
        if use_compressed is None:
            use_compressed = bundle.is_compressed
        if use_compressed and not bundle.is_compressed:
            raise BundleKindError("bundle is not compressed; run prtkit compress first or use_compressed=False")
        if not use_compressed and bundle.transfer is None:
            raise BundleKindError("bundle has no raw transfer (dropped after compression); use_compressed=True")
        self.bundle = bundle
        self.kind = bundle.kind
        self.order = int(bundle.order)
        self.n_coeffs = bundle.n_coeffs
        self.n_vertices = bundle.n_rows
        self.use_compressed = bool(use_compressed)
        self.kernel = kernel
        self.fixed_view = bool(fixed_view)
        if self.fixed_view and bundle.kind != "glossy":
            raise InputError("fixed_view applies to glossy bundles only; this bundle is diffuse")
        self.albedo = bundle.albedo.astype(np.float64)
        # The compiled kernels read the bundle's own (float32) albedo: fewer bytes, same values.
        self._albedo32 = (np.ascontiguousarray(bundle.albedo) if bundle.albedo.dtype == np.float32 else self.albedo)
        if weights not in WEIGHT_ENCODINGS:
            raise InputError(f"weights must be one of {', '.join(repr(e) for e in WEIGHT_ENCODINGS)}, got {weights!r}")
        if threads not in (None, 1, 2):
            raise InputError(f"threads must be None, 1 or 2, got {threads!r}")
        self.threads = frame_threads(bundle.n_rows, threads, bundle.kind)
        self.weights_dtype = weights
        # precision="float32" (opt-in): frames written into a float32 out= take the single-precision
        # row pass (prtkit.relight.row_order.diffuse_rows8_f32); every other frame is the float64 one
        if precision not in ("float64", "float32"):
            raise InputError(f"precision must be 'float64' or 'float32', got {precision!r}")
        if precision == "float32" and not (bundle.kind == "diffuse" and self.use_compressed and kernel == "numba"
                                           and bundle.is_compressed and bundle.arrays["cpca_weights"].shape[1] == 8):
            raise InputError("precision='float32' applies to compiled diffuse CPCA frames with 8 components "
                             "(the row-order frame); use the default precision='float64'")
        self.precision = precision
        self.brdf = None
        self.lobes = None         # per-row glTF lobes (prtkit.relight.glossy.material_lobes), else None
        if self.kind == "glossy":
            self.brdf = resolve_brdf(bundle.meta, brdf=brdf, exponent=exponent, roughness=roughness,
                                     specular=specular, diffuse=diffuse)
            self.lobes = material_lobes(bundle, brdf, exponent, roughness, specular, diffuse)
            self._normals = normalised_normals(bundle.sample_normals)
            self._positions = bundle.sample_positions.astype(np.float64)
            from .exit_transfer import choose_exit

            self._exit = choose_exit(bundle, self.brdf, glossy_form, use_compressed, fixed_view, kernel,
                                     frame_threads(bundle.n_rows, threads, "glossy"), lobes=self.lobes)
        elif view_dirs is not None or camera_position is not None:
            raise InputError("view_dirs / camera_position apply to glossy bundles only; this bundle is diffuse")
        if self.use_compressed:
            a = bundle.arrays
            self._cluster = np.ascontiguousarray(a["cpca_cluster"], dtype=np.int64)
            self._weights = np.ascontiguousarray(a["cpca_weights"], dtype=np.float32)
            if kernel == "numba":
                self._A = cluster_vectors(bundle, np.float32)     # compiled table, float64 sums
                if self.kind == "diffuse":
                    rows = a["cpca_weights"].shape[1] == 8 and bundle.n_rows >= ROW_LAYOUT_MIN_VERTICES
                    self._stream = StreamingWeights(a["cpca_cluster"], a["cpca_weights"], weights,
                                                    layout="rows" if rows else "clusters")
                    self._rows = table_rows(self._A)              # the table as a raw frame
            else:
                self._A = cluster_vectors(bundle)                 # float64 for BLAS
        else:
            T = bundle.transfer
            if self.kind == "diffuse" and kernel == "numba":
                # Component-major float32 copy (C, n2, V): the compiled frame's vectorised layout
                self._Tc = component_major(T)
            else:
                # Channel-major float32 copy: each channel's matrix is contiguous for BLAS.
                self._T = np.ascontiguousarray(np.moveaxis(T, 1, 0), dtype=np.float32)
        self._response = None
        self._diffuse_vectors = None
        self._view_key = None
        # Phong CPCA, compiled: the frame kernel forms the response per row (glossy_kernels.glossy_cpca_camera)
        self._phong_rows = (self.kind == "glossy" and self.use_compressed and kernel == "numba" and self._exit is None
                            and not self.fixed_view and self.lobes is None and self.brdf.model == "phong")
        self._row_view = None
        if view_dirs is not None or camera_position is not None:
            self.set_view(view_dirs=view_dirs, camera_position=camera_position)

    # ------------------------------------------------------------------ view (glossy)
    def set_view(self, view_dirs=None, camera_position=None) -> None:
        """Fix the view for the following frames (glossy): rebuilds the response vectors.

        Exactly one of ``view_dirs (V, 3)`` (unit, vertex toward viewer) or ``camera_position (3,)``.
        """
        if self.kind != "glossy":
            raise InputError("view_dirs / camera_position apply to glossy bundles only; this bundle is diffuse")
        if (view_dirs is None) == (camera_position is None):
            raise InputError("give exactly one of view_dirs or camera_position")
        if camera_position is not None:
            c = np.asarray(camera_position, dtype=np.float64)
            if c.shape != (3,) or not np.all(np.isfinite(c)):
                raise InputError(f"camera_position must be a finite 3-vector, got shape {c.shape}")
            key = ("camera", c.tobytes())
            if key == self._view_key:
                return
            if self._exit is not None:         # exit form: the kernel forms the views (and refuses a
                self._exit_view = {"camera": c}    # camera on a vertex), nothing to rebuild here
                self._view_key = key
                return
            v, least = camera_views(c, self._positions)     # numpy's d / |d|, bit for bit, one pass
            if least < 1e-12:
                raise InputError("camera_position coincides with a vertex; move the camera off the surface")
        else:
            v = check_view_dirs(view_dirs, self.n_vertices)
            key = ("dirs", v.tobytes())
            if key == self._view_key:
                return
        if self._phong_rows:                   # the frame kernel forms the Phong response per row
            if self._diffuse_vectors is None and self.brdf.diffuse:
                self._diffuse_vectors = cosine_lobe(self._normals, self.order)
            self._row_view = {"view_dirs": v}
            self._view_key = key
            return
        if self._exit is not None:             # exit form: the view enters per vertex, in the kernel
            self._exit_view = {"camera": c} if camera_position is not None else {"view_dirs": v}
            self._view_key = key
            return
        if self._diffuse_vectors is None and self.brdf.diffuse:
            self._diffuse_vectors = cosine_lobe(self._normals, self.order)     # view-independent: once
        self._response = build_response(self._normals, v, self.order, self.brdf, self._diffuse_vectors,
                                        lobes=self.lobes)
        if self.fixed_view:
            self._collapse()
        self._view_key = key

    def view_directions(self) -> np.ndarray:
        """The view of the following frames (glossy), ``(V, 3)`` float64 unit vectors from each
        vertex toward the viewer; InputError before a view is set."""
        if self._view_key is None:
            raise InputError("no view is set: pass view_dirs or camera_position to the Relighter or the frame")
        kind, raw = self._view_key
        if kind == "dirs":
            return np.frombuffer(raw, dtype=np.float64).reshape(self.n_vertices, 3).copy()
        d = np.frombuffer(raw, dtype=np.float64)[None, :] - self._positions
        return d / np.linalg.norm(d, axis=1, keepdims=True)

    def _collapse(self) -> None:
        """Per-view vectors g = M_p^T h_p (see :mod:`.view_collapse`), channel-major for BLAS."""
        resp = self._response
        parts = ([resp.diffuse[:, None, :]] if resp.diffuse is not None else []) + [resp.specular]
        vecs = np.ascontiguousarray(np.concatenate(parts, axis=1))
        if self.use_compressed:
            g = collapse_cpca(self._A, self._cluster, self._weights, vecs)     # (V, C, Q', n2)
        else:
            g = collapse_raw(self._T, vecs)
        C = g.shape[1]
        q0 = 1 if resp.diffuse is not None else 0
        ch = [c if C == 3 else 0 for c in range(3)]
        if resp.diffuse is not None:
            self._G_irr = np.ascontiguousarray(np.moveaxis(g[:, :, 0], 1, 0))                # (C, V, n2)
        else:
            self._G_irr = None
        spec = np.stack([np.einsum("vqn,q->vn", g[:, ch[c], q0:], resp.mix[:, c]) for c in range(3)])
        self._G_spec = spec                                                             # (3, V, n2)
        if self._G_irr is not None:
            self._G_fused = spec + self.albedo.T[:, :, None] * self._G_irr[ch]
        else:
            self._G_fused = spec

    # ------------------------------------------------------------------ frames
    def lighting(self, light, rotation=None) -> np.ndarray:
        """Validated ``(n2, 3)`` float64 coefficients of ``light``, rotated by ``rotation`` if given."""
        l = light_coeffs(light, self.n_coeffs)
        return l if rotation is None else rotate_light(l, rotation)

    #: ``frame(..., out=)`` is written in place by the compiled diffuse kernels (see :meth:`_run`).
    _writes_into = True

    def _run(self, light, rotation, view_dirs, camera_position, fused: bool, out=None):
        l = self.lighting(light, rotation)
        if self.kind == "diffuse":
            if view_dirs is not None or camera_position is not None:
                raise InputError("view_dirs / camera_position apply to glossy bundles only; this bundle is diffuse")
            alb = self._albedo32 if fused else None
            if self.use_compressed and self.kernel == "numba":
                single = (self.precision == "float32" and out is not None and out.dtype == np.float32
                          and self._stream.layout == "rows")
                res = diffuse_frame(self._A, l, self._stream, alb, threads=self.threads, out=out, rows=self._rows,
                                    precision="float32" if single else "float64")
            elif self.use_compressed:
                E = diffuse_table(self._A, l)
                res = diffuse_cpca(self._cluster, self._weights, E, self.albedo if fused else None,
                                   kernel="numpy")
            elif self.kernel == "numba":
                res = diffuse_raw_cm_frame(self._Tc, l, alb, threads=self.threads, out=out)
            else:
                res = diffuse_raw(self._T, l)
                if fused:
                    res *= self.albedo
            if out is not None and res is not out:
                out[...] = res
                res = out
            return res if fused else (res, np.zeros_like(res))
        if view_dirs is not None or camera_position is not None:
            self.set_view(view_dirs=view_dirs, camera_position=camera_position)
        if self._exit is not None and self._view_key is not None:
            out = self._exit.frame(l, albedo=self.albedo if fused else None, **self._exit_view)
            return out if fused else tuple(out)
        if self._phong_rows and self._view_key is not None:
            U = exit_table_numba(self._A, l, threads=self.threads)
            res = glossy_cpca_camera(self._cluster, self._weights, U, self._normals,
                                     self._diffuse_vectors if self.brdf.diffuse else None, self.brdf,
                                     albedo=self.albedo if fused else None, threads=self.threads, **self._row_view)
            return res if fused else tuple(res)
        if self._response is None:
            raise InputError("a glossy bundle needs a view: pass view_dirs or camera_position "
                             "(to frame(), set_view() or the Relighter)")
        if self.fixed_view:
            if fused:
                return _per_channel(self._G_fused, l)
            irr = _per_channel(self._G_irr, l) if self._G_irr is not None else np.zeros((self.n_vertices, 3))
            return irr, _per_channel(self._G_spec, l)
        if self.use_compressed:
            U = glossy_table_numba(self._A, l) if self.kernel == "numba" else glossy_table(self._A, l)
            return glossy_cpca(self._cluster, self._weights, U, self._response,
                               self.albedo if fused else None, kernel=self.kernel, threads=self.threads)
        irr, spec = self._response.apply(glossy_raw(self._T, l))
        return self.albedo * irr + spec if fused else (irr, spec)

    def streamed_arrays(self) -> list:
        """The per-row arrays a compiled diffuse frame (``frame``, albedo included) reads, as held
        in memory: raw ``[transfer (C, n2, V) float32, albedo (V, 3)]``; CPCA ``[order (V,)
        int32, weights (P, V), cluster-order albedo (3, V)]`` (no albedo when it is constant over
        each cluster: it then multiplies the table); the row-order layout (P = 8, from
        :data:`~prtkit.relight.kernels.ROW_LAYOUT_MIN_VERTICES` rows) ``[ids (V,) uint8,
        weights (V, 8), albedo (V, 3)]``.  Their bytes, and the output's, are the
        frame's streaming traffic (:func:`prtkit.relight.kernels.stream_bound`,
        benchmarks/bench_relight.py); the per-cluster table (``K (P+1)`` values) is left out."""
        if self.kind != "diffuse" or self.kernel != "numba":
            raise InputError("streamed_arrays describes the compiled diffuse frames (kernel='numba')")
        if not self.use_compressed:
            return [self._Tc, self._albedo32]
        st = self._stream
        per_vertex_albedo = st.cluster_albedo(self._albedo32) is None
        if st.layout == "rows":                 # row-order frame: ids, weights, the albedo as stored
            return [st.ids, st.weights] + ([self._albedo32] if per_vertex_albedo else [])
        return [st.order, st.weights] + ([st.sorted_albedo(self._albedo32)] if per_vertex_albedo else [])

    def __repr__(self) -> str:
        return (f"<prtkit.relight.Relighter {self.kind} order={self.order} V={self.n_vertices} "
                f"{'cpca' if self.use_compressed else 'raw'} kernel={self.kernel} threads={self.threads}>")



def _per_channel(G: np.ndarray, l: np.ndarray) -> np.ndarray:
    """``G (C, V, n2)`` . ``l (n2, 3)`` per colour channel (C = 1 shared) -> ``(V, 3)`` float64."""
    if G.shape[0] == 1:
        return G[0] @ l
    out = np.empty((G.shape[1], 3))
    for c in range(3):
        out[:, c] = G[c] @ l[:, c]
    return out


FRAME_ENGINES["sh"] = SHRelighter
