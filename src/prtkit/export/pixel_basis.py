"""The PRT payload of a cube-map (pixel-basis) bundle in glTF: extras schema version 2.

A ``cubemap:N`` bundle's transfer has one coefficient per cube-map texel (``n = 6 N^2``): row
``p`` gives ``E_p,c = sum_k T_p,c,k l_k,c`` with ``l`` the **mean linear radiance over each
texel** (:func:`prtkit.envmap.project_cubemap_basis`) and ``B_p = albedo_p * E_p``.  The export
writes the mesh and the scene's materials exactly as for SH bundles (:mod:`prtkit.export.gltf`)
and the transfer in the storage of the bundle, described by ``extras.prtkit`` (docs/engine.md,
section "Cube-map bundles")::

    {"version": 2, "kind": "diffuse", "basis": "cubemap", "face_size": N, "n_coeffs": 6 N^2,
     "storage": "raw" | "cpca" | "wavelet" | "hmatrix", "sample_layout": "vertex" | "texel",
     "rows": R, "channels": C, "frame": ..., "radiometry": ...,
     "cubemap": {"faces": [...], "face_axes": [...], "texel_index": ..., "solid_angle": ...},
     "lighting": {"vector": ..., "rotation": ..., "accessors": {"texel_solid_angle": i}},
     <storage block>, "atlas": {...} (texel rows), "emission": {...} (scenes with emitters)}

Scenes with emissive materials add, exactly as SH exports do (:mod:`prtkit.export.emission`), the
bake's constant light of the emitters per row (before albedo): the ``_PRT_EMISSION`` vertex
attribute or the atlas ``emission_map`` (dilated like ``row_map``), named by the ``emission``
entry, and exit radiance becomes ``B_p = albedo_p * (E_p + emission_p) + L_e`` with ``L_e`` the
glTF material's own emission.  Nothing of this is written for a scene without emitters.

Storage blocks (each accessor a plain, non-vertex accessor, little-endian, tightly packed):

* ``"raw"`` - ``raw.accessors.transfer``: ``R x C x n`` float32, row-major (only while it is at
  most :data:`RAW_LIMIT_BYTES`; bigger bundles are refused with a pointer to ``prtkit compress``).
* ``"cpca"`` - the cluster layout of the SH export, unchanged (top-level ``clusters``,
  ``components``, ``signal_dim``, ``layout``, ``weights_encoding``, ``attributes``,
  ``accessors.mean`` K x C x n, ``accessors.basis`` K x P x C x n, ``weight_scales``; vertex rows
  in ``_PRT_CLUSTER`` / ``_PRT_WEIGHTS*``, texel rows in the atlas maps), so an engine's SH CPCA
  code runs unchanged with the texel-mean lighting vector in place of SH coefficients.
* ``"wavelet"`` - CSR rows of orthonormal non-standard 2-D Haar coefficients of each face
  (Ng, Ramamoorthi and Hanrahan 2003; :mod:`prtkit.wavelet`): ``indptr`` (R C + 1) uint32,
  ``indices`` (nnz) uint16 / uint32, ``values`` (nnz) int16 (or float32), ``scales`` (R C)
  float32, row ``r = p C + c``; ``area`` (``"split"``: the transfer was divided and the lighting
  is multiplied by ``sqrt(Omega_k)``, accessor ``sqrt_solid_angle``; ``"transfer"``: weight 1),
  the Haar convention in words, and ``support_solid_angle`` (n float32) for the area-weighted
  choice of the ``light_terms`` lighting terms.
* ``"hmatrix"`` - per transfer channel, the block tree flattened: ``row_perm`` (R) and
  ``col_perm`` (n) uint32 (original index of each tree-ordered row / column), ``blocks`` (B x 8
  uint32: ``r0, r1, c0, c1, dense, rank, left, right`` in tree coordinates), ``left`` and
  ``right`` float32 factor buffers (low-rank: ``U^T`` (k x m) at ``left``, ``V^T`` (k x w) at
  ``right``, block ``= U V^T``; dense: ``D`` (m x w) at ``left``), all row-major.

Texel rows (``bundle.layout == "texel"``) add to the SH export's ``atlas`` block
``row_texels`` (R uint32: the flat atlas texel ``i W + j`` of each row, in row order) and, for
the storages that produce one value per row (raw, wavelet, hmatrix), ``row_map`` (W H uint32:
row + 1, 0 for an empty texel, dilated 2 texels into the gutters like the SH export's
``cluster_map``): the engine scatters the per-frame ``E`` (R x 3) into a lightmap with it and
does the manual bilinear of docs/engine.md section 3b.  The numpy reference decoder is
:mod:`prtkit.export.pixel_runtime`.
"""

from __future__ import annotations

import numpy as np

from ..errors import BundleKindError, InputError

#: Version of the ``extras.prtkit`` block of a cube-map export (SH exports stay version 1).
PIXEL_BASIS_VERSION = 2

#: Largest raw cube-map transfer (R x C x 6 N^2 float32 bytes) a glTF export carries.
RAW_LIMIT_BYTES = 256 * 2 ** 20

#: Storages of a cube-map export, by the bundle's compression.
STORAGES = ("raw", "cpca", "wavelet", "hmatrix")

#: Columns of the flattened H-matrix block table.
HMATRIX_BLOCK_COLUMNS = ("r0", "r1", "c0", "c1", "dense", "rank", "left", "right")

RADIOMETRY = ("diffuse, pixel basis: exit radiance B = albedo * E, E_c = sum_k T[c, k] * l[k, c]; T includes "
              "the texel's solid angle, the cosine and 1/pi; l[k] = mean linear radiance over cube texel k")

HAAR = ("orthonormal 2-D Haar, non-standard decomposition, each of the 6 faces (N x N, row-major) on its own: "
        "for s = N, N/2, ..., 2 (h = s/2), every 2x2 quad [[a, b], [c, d]] at rows 2i, 2i+1 and columns 2j, 2j+1 "
        "of the s x s block of averages becomes (a+b+c+d)/2 at (i, j), (a-b+c-d)/2 at (i, h+j), "
        "(a+b-c-d)/2 at (h+i, j), (a-b-c+d)/2 at (h+i, h+j); coefficient index = face*N*N + r*N + c "
        "(Mallat layout, (0, 0) = N x the face mean)")

LIGHTING_VECTOR = ("l: (6 N^2) x 3 linear RGB, l[k] = (1 / Omega_k) * integral over texel k of L(w) dw "
                   "(prtkit.envmap.project_cubemap_basis)")

LIGHTING_ROTATION = ("environment rotated by R (a feature at d moves to R d): l'[k] = mean over texel k of "
                     "L(R^T w), i.e. resample the source image at R^T w over each texel (no closed form in the "
                     "pixel basis); to turn the object instead use R^T")


def storage_of(bundle) -> str:
    """Which storage a cube-map bundle is exported in: one of :data:`STORAGES`."""
    storage = bundle.storage
    return "cpca" if storage.clustered else storage.name


def face_size(bundle) -> int:
    """N of the bundle's ``cubemap:N`` basis."""
    return bundle.lighting_basis.N


def raw_transfer_bytes(bundle) -> int:
    """Bytes of the raw transfer as exported: ``R x C x 6 N^2`` float32."""
    return int(bundle.n_rows) * int(bundle.channels) * int(bundle.n_coeffs) * 4


def check_pixel_basis_exportable(bundle, *, raw: bool, weights: str) -> None:
    """Raise a :class:`~prtkit.errors.PrtkitError` if a diffuse cube-map bundle cannot be exported."""
    storage = storage_of(bundle)
    if storage == "raw":
        if not raw:
            raise BundleKindError("cube-map bundle is not compressed; run `prtkit compress --method wavelet` "
                                  "(or hmatrix, cpca) first, or export the raw transfer with --raw")
        if bundle.transfer is None:
            raise BundleKindError("bundle has neither a compressed nor a raw transfer")
        nbytes = raw_transfer_bytes(bundle)
        if nbytes > RAW_LIMIT_BYTES:
            raise BundleKindError(
                f"raw {bundle.basis} transfer is {_size(nbytes)}, over the {_size(RAW_LIMIT_BYTES)} a glTF "
                "export carries raw; compress it first: `prtkit compress --method wavelet` (or --method cpca)")
    if storage != "cpca" and weights != "float":
        raise InputError(f"--weights {weights} encodes CPCA weights; this cube-map bundle is stored as {storage} "
                         "(leave --weights at float)")


def _size(nbytes: int) -> str:
    """Bytes as MiB (or bytes below one MiB) for messages."""
    return f"{nbytes / 2 ** 20:,.0f} MiB" if nbytes >= 2 ** 20 else f"{nbytes:,} bytes"


def _acc(b, arr, ctype: int) -> int | None:
    """A plain SCALAR accessor, or None for an empty array (glTF accessors need count >= 1)."""
    a = np.ascontiguousarray(arr).reshape(-1)
    return b.accessor(a, ctype, "SCALAR") if a.size else None


def _omit_none(d: dict) -> dict:
    """``d`` without None values (keys are omitted, never null, like the SH block)."""
    return {k: v for k, v in d.items() if v is not None}


def cubemap_block(N: int) -> dict:
    """The ``cubemap`` entry: face order, per-face axes and the texel index, exactly as
    :mod:`prtkit.envmap.cubemap` defines them (the axes are read off its own face table)."""
    from ..envmap.cubemap import FACES, face_coords_to_directions

    axes = []
    for f, name in enumerate(FACES):
        z, o = np.zeros(1), np.ones(1)
        base = face_coords_to_directions(f, z, z)[0]
        s_axis = face_coords_to_directions(f, o, z)[0] - base
        t_axis = face_coords_to_directions(f, z, o)[0] - base
        axes.append({"face": name, "major": [int(v) for v in base], "s": [int(v) for v in s_axis],
                     "t": [int(v) for v in t_axis]})
    return {
        "faces": list(FACES),
        "face_axes": axes,
        "orientation": ("OpenGL / three.js cube-map face selection: the direction through face-plane point "
                        "(sc, tc) in [-1, 1]^2 of a face is major + sc * s + tc * t (unnormalised); a texel "
                        "(row, col) covers sc in [2 col / N - 1, 2 (col + 1) / N - 1], tc likewise with row"),
        "texel_index": "k = face * N * N + row * N + col (faces in the order above)",
        "solid_angle": ("exact: F(a1, b1) - F(a0, b1) - F(a1, b0) + F(a0, b0) over the texel's face-plane "
                        "square, F(a, b) = atan2(a b, sqrt(1 + a^2 + b^2)); accessor "
                        "lighting.accessors.texel_solid_angle"),
    }


def lighting_block(b, N: int, float_enum: int) -> dict:
    """The ``lighting`` entry: the per-frame lighting vector, its rotation rule, texel solid angles."""
    from ..envmap.cubemap import texel_solid_angles

    om = texel_solid_angles(N).reshape(-1).astype("<f4")
    return {"vector": LIGHTING_VECTOR, "rotation": LIGHTING_ROTATION,
            "accessors": {"texel_solid_angle": b.accessor(om, float_enum, "SCALAR")}}


def raw_block(bundle, b, enums) -> dict:
    """``raw``: the dense transfer, R x C x n float32 row-major."""
    T = np.ascontiguousarray(bundle.transfer, dtype="<f4")
    return {"layout": "transfer: R x C x n float32 row-major; E[p, c] = T[p, c] . l[:, c] (C = 1: the one "
                      "channel against all three lighting columns)",
            "accessors": {"transfer": b.accessor(T.reshape(-1), enums["float"], "SCALAR")}}


def wavelet_block(bundle, b, enums) -> dict:
    """``wavelet``: the CSR rows, the Haar convention, the solid-angle split and term selection."""
    from ..wavelet import coefficient_support_solid_angles, sqrt_solid_angles

    rows = bundle.storage.rows()
    N = rows.N
    if int(rows.indptr[-1]) >= 2 ** 32:
        raise BundleKindError("wavelet bundle has 2^32 or more stored coefficients; too large for a glTF buffer")
    idx_enum = enums["ushort"] if rows.indices.dtype == np.uint16 else enums["uint"]
    val_enum = enums["short"] if rows.values.dtype == np.int16 else enums["float"]
    acc = {
        "indptr": _acc(b, rows.indptr.astype("<u4"), enums["uint"]),
        "indices": _acc(b, rows.indices.astype(rows.indices.dtype.newbyteorder("<")), idx_enum),
        "values": _acc(b, rows.values.astype(rows.values.dtype.newbyteorder("<")), val_enum),
        "scales": _acc(b, rows.scales.astype("<f4"), enums["float"]),
        "support_solid_angle": _acc(b, coefficient_support_solid_angles(N).astype("<f4"), enums["float"]),
    }
    if rows.area == "split":
        acc["sqrt_solid_angle"] = _acc(b, sqrt_solid_angles(N).astype("<f4"), enums["float"])
    return {
        "haar": HAAR,
        "area": rows.area,
        "area_rule": ("split: transfer rows hold W(T / sqrt(Omega)), the lighting is transformed as "
                      "u = W(l * sqrt(Omega)) (accessor sqrt_solid_angle); transfer: rows hold W(T), u = W(l)"),
        "quantize": rows.quantize,
        "keep": float(rows.keep),
        "rows": int(rows.n_rows),
        "row_order": "row r = p * C + c (sample-major, channel-minor)",
        "value_rule": ("coefficient = values[i] * scales[r] for i in indptr[r] .. indptr[r+1] - 1 at index "
                       "indices[i] (ascending); int16 values are plain integers (not normalised)"),
        "product": ("E[p, c] = sum over row r = p C + c (C = 3) or r = p (C = 1) of coefficient * u[index, c]; "
                    "exact (= T . l) with every lighting term kept, by orthonormality"),
        "light_terms": ("optional per-frame non-linear approximation (Ng et al. 2003): keep the light_terms "
                        "coefficients j of largest |u_j|_2 (RGB norm) * support_solid_angle[j], ties to the "
                        "lower j, zero the rest; one index set for the three channels"),
        "light_terms_suggested": 200,
        "nnz": int(rows.indptr[-1]),
        "accessors": _omit_none(acc),
    }


def hmatrix_block(bundle, b, enums) -> dict:
    """``hmatrix``: each channel's block tree flattened into uint32 tables and float32 factors."""
    from ..hmatrix.matvec import C0, C1, LEFT, R0, R1, RANK, RIGHT

    mats = []
    for hm in bundle.storage.matrices():
        bl = hm.blocks
        if hm.left.shape[0] >= 2 ** 32 or hm.right.shape[0] >= 2 ** 32:
            raise BundleKindError("H-matrix factors have 2^32 or more entries; too large for a glTF buffer")
        dense = bl[:, RANK] < 0
        table = np.stack([bl[:, R0], bl[:, R1], bl[:, C0], bl[:, C1], dense.astype(np.int64),
                          np.where(dense, 0, bl[:, RANK]), bl[:, LEFT], np.where(dense, 0, bl[:, RIGHT])],
                         axis=1).astype("<u4")
        mats.append(_omit_none({
            "blocks": int(bl.shape[0]),
            "lowrank_blocks": int((~dense).sum()),
            "row_perm": _acc(b, hm.row_perm.astype("<u4"), enums["uint"]),
            "col_perm": _acc(b, hm.col_perm.astype("<u4"), enums["uint"]),
            "block_table": _acc(b, table, enums["uint"]),
            "left": _acc(b, hm.left.astype("<f4"), enums["float"]),
            "right": _acc(b, hm.right.astype("<f4"), enums["float"]),
        }))
    return {
        "block_columns": list(HMATRIX_BLOCK_COLUMNS),
        "layout": ("block_table: B x 8 uint32 row-major, r0 r1 c0 c1 in tree order (rows [r0, r1), columns "
                   "[c0, c1)); dense = 1: D (m x w, m = r1 - r0, w = c1 - c0) row-major at left[left]; dense = 0: "
                   "U^T (rank x m) at left[left] and V^T (rank x w) at right[right], block = U V^T"),
        "product": ("x[i] = l[col_perm[i], c]; y = 0; per block y[r0:r1] += D x[c0:c1] or U (V^T x[c0:c1]); "
                    "E[row_perm[i], c] = y[i]; one matrix per transfer channel (C = 1: the one matrix for all "
                    "three lighting channels)"),
        "channels": mats,
    }


def texel_rows(bundle, b, enums, *, row_map: bool, dilation: int) -> dict:
    """Entries added to a texel export's ``atlas`` block: ``row_texels`` and optionally ``row_map``."""
    aw, ah = bundle.atlas_size
    tc = bundle.texel_coords.astype(np.int64)
    out = {"row_texels": _acc(b, (tc[:, 0] * aw + tc[:, 1]).astype("<u4"), enums["uint"]),
           "row_texels_rule": "row_texels[p] = i * width + j, the atlas texel (row i, column j) of row p"}
    if row_map:
        from ..atlas.stencil import index_map_from_coords

        imap = index_map_from_coords(bundle.texel_coords, aw, ah, dilation=dilation).reshape(-1)
        out["row_map"] = _acc(b, (imap.astype(np.int64) + 1).astype("<u4"), enums["uint"])
        out["row_map_encoding"] = (f"row + 1 per atlas texel (row-major, row 0 = top), 0 = empty; dilated "
                                   f"{dilation} texels into the gutters")
    return _omit_none(out)


def info_block(bundle, *, storage: str, frame: str, source: dict | None, cpca_keys: dict | None) -> dict:
    """The top-level keys of a cube-map export's ``extras.prtkit`` (the storage block is added
    by the caller)."""
    N = face_size(bundle)
    info = {
        "version": PIXEL_BASIS_VERSION,
        "kind": "diffuse",
        "basis": "cubemap",
        "face_size": N,
        "n_coeffs": 6 * N * N,
        "storage": storage,
        "sample_layout": bundle.layout,
        "rows": int(bundle.n_rows),
        "channels": int(bundle.channels),
        "frame": frame,
        "radiometry": RADIOMETRY,
        "cubemap": cubemap_block(N),
        "raw_transfer": storage == "raw",
    }
    if cpca_keys:
        info.update(cpca_keys)
    if source:
        info["source"] = source
    return info
