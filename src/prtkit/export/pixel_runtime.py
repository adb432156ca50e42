"""Reference decoder of cube-map (pixel-basis) glTF exports, in numpy, from the file alone.

It reads a ``.glb`` (or ``.gltf`` + ``.bin``) written by :func:`prtkit.export.export_gltf` for a
``cubemap:N`` bundle with its own GLB parser (accessors through the glTF reader's decoder,
:func:`prtkit.mesh.gltf.decode_accessor`), and evaluates the per-frame recipe of
docs/engine.md ("Cube-map bundles") for every storage of extras version 2
(:mod:`prtkit.export.pixel_basis`):

* ``raw``: ``E[p, c] = T[p, c] . l[:, c]``;
* ``cpca``: the SH export's cluster table with the texel-mean lighting (``cluster_table``);
* ``wavelet``: the lighting's orthonormal non-standard Haar transform per face (written out here
  again, not imported from :mod:`prtkit.wavelet`), its optional ``light_terms`` truncation by
  area-weighted importance, and the sparse row products;
* ``hmatrix``: the flattened block tree, block by block.

Nothing of the bundle or of prtkit's compressors is used: only the numbers and the rules the file
carries, so this module is what an engine port can be checked against, and the tests check it
against :meth:`prtkit.Bundle.pixel_basis_irradiance`.  Arithmetic is float64 throughout.

Scenes with emitters (the block's ``emission`` entry, :mod:`prtkit.export.emission`): every row
adds the bake's constant light of the emissive surfaces, ``emission`` (before albedo, in the
transfer's units: vertex rows the ``_PRT_EMISSION`` attribute, texel rows the atlas
``emission_map`` at each row's own texel), so that as for SH exports

    B = albedo * (T . l + emission) + L_e,

``L_e`` the glTF material's own emission (``emissiveFactor`` x ``KHR_materials_emissive_strength``
x ``emissiveTexture``) at the point.  :meth:`PixelBasisGltf.irradiance` includes the term by
default (``emission=False``: the transfer product alone); :meth:`PixelBasisGltf.exit_radiance`
forms ``B`` from a per-row albedo and ``L_e``, the tests check it against
:meth:`prtkit.Bundle.exit_radiance`.

Example::

    scene = read_pixel_basis_gltf("scene.glb")
    l = prtkit.envmap.project_cubemap_basis(env, scene.face_size)      # (6 N^2, 3) texel means
    E = scene.irradiance(l, light_terms=200)                            # (R, 3), B = albedo * E + L_e
    lightmap, covered = scene.lightmap(E)                               # texel rows: (H, W, 3)
"""

from __future__ import annotations

import json
import os
import struct
from pathlib import Path

import numpy as np

from ..errors import FileFormatError, InputError

_GLB_MAGIC, _JSON_CHUNK, _BIN_CHUNK = 0x46546C67, 0x4E4F534A, 0x004E4942


def read_gltf_document(path: str | os.PathLike) -> tuple[dict, bytes]:
    """The JSON document and binary buffer 0 of a ``.glb`` or ``.gltf`` (+ its ``.bin``).

    GLB: a 12-byte header (magic ``glTF``, version 2, length), then chunks of (length, type,
    data): the first is JSON, the second (optional) the binary buffer (glTF 2.0 section 4.4).
    """
    from ..fileio import check_input_file

    p = Path(check_input_file(path, "glTF file"))
    data = p.read_bytes()
    if data[:4] == b"glTF":
        magic, version, length = struct.unpack_from("<III", data, 0)
        if magic != _GLB_MAGIC or version != 2 or length > len(data):
            raise FileFormatError(f"glTF file '{p}': bad GLB header")
        off, doc, blob = 12, None, b""
        while off + 8 <= length:
            clen, ctype = struct.unpack_from("<II", data, off)
            chunk = data[off + 8:off + 8 + clen]
            if ctype == _JSON_CHUNK and doc is None:
                doc = json.loads(chunk.decode("utf-8"))
            elif ctype == _BIN_CHUNK:
                blob = bytes(chunk)
            off += 8 + clen
        if doc is None:
            raise FileFormatError(f"glTF file '{p}': GLB without a JSON chunk")
        return doc, blob
    try:
        doc = json.loads(data.decode("utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError):
        raise FileFormatError(f"glTF file '{p}': neither GLB nor glTF JSON") from None
    uri = doc.get("buffers", [{}])[0].get("uri")
    blob = (p.parent / uri).read_bytes() if uri else b""
    return doc, blob


def accessor_array(doc: dict, blob: bytes, index: int) -> np.ndarray:
    """Accessor ``index`` as a numpy array: ``(count,)`` for SCALAR, else ``(count, ncomp)``.

    Decoded by :func:`prtkit.mesh.gltf.decode_accessor` (``byteOffset``, ``byteStride``;
    normalised integers as ``max(q / Q, -1)`` float64, as WebGL does; other types keep their
    component dtype).
    """
    from ..mesh.gltf import decode_accessor

    a = doc["accessors"][index]
    v = doc["bufferViews"][a["bufferView"]]
    out = decode_accessor(blob, a["componentType"], a["type"], a["count"],
                          offset=v.get("byteOffset", 0) + a.get("byteOffset", 0), stride=v.get("byteStride"),
                          normalized=bool(a.get("normalized")))
    return out[:, 0] if out.shape[1] == 1 else out


def haar_faces(x: np.ndarray, N: int) -> np.ndarray:
    """Orthonormal non-standard 2-D Haar transform of each face, as the file's ``wavelet.haar``
    says: ``x (6 N^2, C)`` pixel values (texel ``face*N*N + row*N + col``) -> coefficients in the
    same flat layout (Mallat layout per face), float64."""
    F = np.asarray(x, np.float64).reshape(6, N, N, -1).copy()
    s = N
    while s > 1:
        h = s // 2
        q = F[:, :s, :s]
        a, b, c, d = q[:, 0::2, 0::2], q[:, 0::2, 1::2], q[:, 1::2, 0::2], q[:, 1::2, 1::2]
        out = np.empty_like(q)
        out[:, :h, :h] = 0.5 * (a + b + c + d)
        out[:, :h, h:] = 0.5 * (a - b + c - d)
        out[:, h:, :h] = 0.5 * (a + b - c - d)
        out[:, h:, h:] = 0.5 * (a - b - c + d)
        F[:, :s, :s] = out
        s = h
    return F.reshape(6 * N * N, -1)


class PixelBasisGltf:
    """A cube-map PRT export read back: its extras block, its arrays, and the per-frame product.

    Attributes
    ----------
    info : dict
        The ``extras.prtkit`` block (version 2).
    storage : str
        ``"raw"``, ``"cpca"``, ``"wavelet"`` or ``"hmatrix"``.
    layout : str
        ``"vertex"`` or ``"texel"``.
    face_size, n_coeffs, channels, n_rows : int
        N, 6 N^2, C and R.
    texel_solid_angle : (6 N^2,) float64
        Omega_k from the file.
    has_emission : bool
        Whether the file carries the emitters' constant light (its ``emission`` entry).
    """

    def __init__(self, doc: dict, blob: bytes, source: str = "glTF file"):
        self.doc, self.blob = doc, blob
        try:
            prim = doc["meshes"][0]["primitives"][0]
            info = prim["extras"]["prtkit"]
        except (KeyError, IndexError, TypeError):
            raise FileFormatError(f"{source}: no extras.prtkit block; not a prtkit export") from None
        if info.get("version") != 2 or info.get("basis") != "cubemap":
            raise FileFormatError(f"{source}: not a cube-map export (extras.prtkit version "
                                  f"{info.get('version')!r}, basis {info.get('basis')!r}); this decoder reads version 2")
        self.info, self.source = info, source
        self.attributes = prim["attributes"]
        self.storage = info["storage"]
        self.layout = info["sample_layout"]
        self.face_size = int(info["face_size"])
        self.n_coeffs = int(info["n_coeffs"])
        self.channels = int(info["channels"])
        self.n_rows = int(info["rows"])
        self.texel_solid_angle = self.array(info["lighting"]["accessors"]["texel_solid_angle"]).astype(np.float64)
        self.has_emission = "emission" in info

    def array(self, index: int | None) -> np.ndarray:
        """Accessor ``index`` of the file (an empty float array for None: an omitted, empty buffer)."""
        if index is None:
            return np.zeros(0)
        return accessor_array(self.doc, self.blob, index)

    # ------------------------------------------------------------------ per frame
    def irradiance(self, light, *, light_terms: int | None = None, emission: bool = True) -> np.ndarray:
        """``E (R, 3)`` float64 per row (bundle row order): ``T . l`` plus, where the file carries
        it, the emitters' constant light; ``B = albedo * E + L_e`` (module docstring).

        Parameters
        ----------
        light : (6 N^2, 3) array
            Mean linear radiance per cube texel (docs/engine.md, "Cube-map bundles").
        light_terms : int >= 1, optional
            Wavelet storage: keep that many lighting terms (area-weighted choice); None: all.
        emission : bool
            Add the rows' ``emission`` (:meth:`emission_rows`) when the file has it (default);
            False gives the transfer product alone (:meth:`prtkit.Bundle.pixel_basis_irradiance`).
        """
        l = np.asarray(light, np.float64)
        if l.shape != (self.n_coeffs, 3) or not np.all(np.isfinite(l)):
            raise InputError(f"light must be a finite ({self.n_coeffs}, 3) texel-mean radiance array, got {l.shape}")
        if light_terms is not None and self.storage != "wavelet":
            raise InputError("light_terms applies to wavelet storage only")
        E = getattr(self, f"_{self.storage}")(l, light_terms)
        if emission and self.has_emission:
            E = E + self.emission_rows()          # constant: the emitters do not follow the environment
        return E

    def emission_rows(self) -> np.ndarray:
        """The emitters' constant light per row, before albedo, ``(R, 3)`` float64 (bundle row
        order): the ``_PRT_EMISSION`` vertex attribute, or for texel rows the atlas
        ``emission_map`` at each row's own texel (``row_texels``).  Zeros without emitters."""
        if not self.has_emission:
            return np.zeros((self.n_rows, 3))
        where = self.info["emission"]
        if self.layout == "texel":
            at = self.info["atlas"]
            if where.get("map") != "atlas.emission_map" or "emission_map" not in at:
                raise FileFormatError(f"{self.source}: its emission entry names no atlas emission_map; "
                                      "re-export it with prtkit export")
            em = self.array(at["emission_map"]).reshape(-1, 3)
            return em[self.array(at["row_texels"]).astype(np.int64)].astype(np.float64)
        name = where.get("attribute")
        if name not in self.attributes:
            raise FileFormatError(f"{self.source}: the emission attribute {name!r} is not on the primitive; "
                                  "re-export it with prtkit export")
        return self.array(self.attributes[name]).reshape(-1, 3).astype(np.float64)

    def exit_radiance(self, light, albedo, emitted=None, *, light_terms: int | None = None) -> np.ndarray:
        """Exit radiance per row, ``B = albedo * (T . l + emission) + L_e``, ``(R, 3)`` float64.

        ``albedo`` (R, 3) or (3,) is the rows' linear diffuse reflectance and ``emitted`` (R, 3),
        optional, the rows' own emitted radiance ``L_e`` - both what an engine reads off the
        glTF material at the point (base colour x texture x COLOR_0; emissiveFactor x strength x
        emissiveTexture); the file's data give the rest (:meth:`irradiance`).
        """
        B = np.asarray(albedo, np.float64) * self.irradiance(light, light_terms=light_terms)
        return B if emitted is None else B + np.asarray(emitted, np.float64)

    def _raw(self, l, _):
        T = self.array(self.info["raw"]["accessors"]["transfer"]).astype(np.float64)
        T = T.reshape(self.n_rows, self.channels, self.n_coeffs)
        return self._per_channel(T, l)

    def _per_channel(self, T, l):
        # T (..., C, n) . l (n, 3): channel c against lighting column c; C = 1 against all three.
        if T.shape[-2] == 1:
            return T[..., 0, :] @ l
        return np.einsum("...cn,nc->...c", T, l)

    def _cpca(self, l, _):
        info = self.info
        K, P, C, n = info["clusters"], info["components"], self.channels, self.n_coeffs
        acc = info["accessors"]
        mean = self.array(acc["mean"]).astype(np.float64).reshape(K, C, n)
        basis = (self.array(acc["basis"]).astype(np.float64).reshape(K, P, C, n) if P else np.zeros((K, 0, C, n)))
        table = np.concatenate([self._per_channel(mean, l)[:, None, :], self._per_channel(basis, l)], axis=1)
        if "weight_scales" in acc:
            table[:, 1:, :] *= self.array(acc["weight_scales"]).astype(np.float64).reshape(K, P)[:, :, None]
        if self.layout == "texel":
            at = info["atlas"]
            texels = self.array(at["row_texels"]).astype(np.int64)
            cluster = self.array(at["cluster_map"]).astype(np.int64)[texels] - 1
            w = (np.concatenate([self.array(i).reshape(-1, 4) for i in at["weight_maps"]], axis=1)[texels, :P]
                 if P else np.zeros((len(texels), 0)))
        else:
            cluster = self.array(self.attributes[info["attributes"]["cluster"]]).astype(np.int64)
            names = info["attributes"].get("weights", [])
            w = (np.concatenate([self.array(self.attributes[a]).reshape(-1, 4) for a in names], axis=1)[:, :P]
                 if P else np.zeros((len(cluster), 0)))
        t = table[cluster]
        return t[:, 0, :] + np.einsum("rp,rpc->rc", w.astype(np.float64), t[:, 1:, :])

    def wavelet_lighting(self, light, light_terms: int | None = None) -> np.ndarray:
        """The frame's lighting in the Haar basis, ``(6 N^2, 3)`` float64, truncated to the
        ``light_terms`` terms of largest ``|u_j|_2 * support_solid_angle[j]`` (ties: lower j)."""
        wv = self.info["wavelet"]
        l = np.asarray(light, np.float64)
        if wv["area"] == "split":
            l = l * self.array(wv["accessors"]["sqrt_solid_angle"]).astype(np.float64)[:, None]
        u = haar_faces(l, self.face_size)
        n = u.shape[0]
        if light_terms is not None:
            if isinstance(light_terms, bool) or int(light_terms) != light_terms or light_terms < 1:
                raise InputError(f"light_terms must be an integer >= 1, got {light_terms!r}")
            if light_terms < n:
                imp = np.sqrt(np.einsum("jc,jc->j", u, u)) * \
                    self.array(wv["accessors"]["support_solid_angle"]).astype(np.float64)
                kept = np.argsort(-imp, kind="stable")[:int(light_terms)]
                mask = np.zeros(n, bool)
                mask[kept] = True
                u = np.where(mask[:, None], u, 0.0)
        return u

    def wavelet_rows(self) -> dict:
        """The CSR arrays: ``indptr (R C + 1,) int64``, ``indices (nnz,) int64``, ``values (nnz,)
        float64`` (stored integers, not yet scaled), ``scales (R C,) float64``, ``row (nnz,) int64``."""
        acc = self.info["wavelet"]["accessors"]
        indptr = self.array(acc["indptr"]).astype(np.int64)
        return {"indptr": indptr, "indices": self.array(acc.get("indices")).astype(np.int64),
                "values": self.array(acc.get("values")).astype(np.float64),
                "scales": self.array(acc["scales"]).astype(np.float64),
                "row": np.repeat(np.arange(len(indptr) - 1), np.diff(indptr))}

    def _wavelet(self, l, light_terms):
        u = self.wavelet_lighting(l, light_terms)
        w = self.wavelet_rows()
        C, R = self.channels, self.n_rows
        coef = w["values"] * w["scales"][w["row"]]
        out = np.empty((R, 3))
        for c in range(3):
            dots = np.bincount(w["row"], weights=coef * u[w["indices"], c], minlength=R * C)
            out[:, c] = dots if C == 1 else dots.reshape(R, 3)[:, c]
        return out

    def hmatrix_channels(self) -> list[dict]:
        """Per transfer channel: ``row_perm``, ``col_perm`` (int64), ``blocks (B, 8) int64`` and the
        ``left`` / ``right`` float64 factor buffers."""
        out = []
        for ch in self.info["hmatrix"]["channels"]:
            out.append({"row_perm": self.array(ch["row_perm"]).astype(np.int64),
                        "col_perm": self.array(ch["col_perm"]).astype(np.int64),
                        "blocks": self.array(ch["block_table"]).astype(np.int64).reshape(-1, 8),
                        "left": self.array(ch.get("left")).astype(np.float64),
                        "right": self.array(ch.get("right")).astype(np.float64)})
        return out

    def _hmatrix(self, l, _):
        mats = self.hmatrix_channels()
        out = np.empty((self.n_rows, 3))
        for c in range(3):
            h = mats[0] if len(mats) == 1 else mats[c]
            out[:, c] = hmatrix_product(h, l[:, c])
        return out

    # ------------------------------------------------------------------ texel rows
    def lightmap(self, E) -> tuple[np.ndarray, np.ndarray]:
        """Texel rows: ``E (R, 3)`` scattered into the atlas, ``(H, W, 3)`` float64, and the
        coverage ``(H, W)`` bool, through the file's dilated ``row_map`` (or, for CPCA storage,
        ``cluster_map`` coverage and ``row_texels`` for the covered texels themselves).  The
        ``emission_map`` is dilated like the row map, so scattering ``T . l + emission`` per row
        equals adding the map per texel."""
        if self.layout != "texel":
            raise InputError("lightmap needs a texel export (sample_layout 'texel')")
        at = self.info["atlas"]
        W, H = at["width"], at["height"]
        E = np.asarray(E, np.float64)
        img = np.zeros((W * H, 3))
        if "row_map" in at:
            rm = self.array(at["row_map"]).astype(np.int64)
            cov = rm > 0
            img[cov] = E[rm[cov] - 1]
        else:
            cov = np.zeros(W * H, bool)
            texels = self.array(at["row_texels"]).astype(np.int64)
            img[texels] = E
            cov[texels] = True
        return img.reshape(H, W, 3), cov.reshape(H, W)


def hmatrix_product(h: dict, x: np.ndarray) -> np.ndarray:
    """``y = H x`` of one flattened H-matrix (:meth:`PixelBasisGltf.hmatrix_channels` entry),
    ``x (n,)`` in the original column order, ``y (R,)`` float64 in the original row order."""
    xt = np.asarray(x, np.float64)[h["col_perm"]]
    yt = np.zeros(len(h["row_perm"]))
    left, right = h["left"], h["right"]
    for r0, r1, c0, c1, dense, k, lo, ro in h["blocks"]:
        m, w = r1 - r0, c1 - c0
        if dense:
            yt[r0:r1] += left[lo:lo + m * w].reshape(m, w) @ xt[c0:c1]
        elif k:
            t = right[ro:ro + k * w].reshape(k, w) @ xt[c0:c1]
            yt[r0:r1] += left[lo:lo + k * m].reshape(k, m).T @ t
    y = np.empty_like(yt)
    y[h["row_perm"]] = yt
    return y


def read_pixel_basis_gltf(path: str | os.PathLike) -> PixelBasisGltf:
    """Read a cube-map export (extras version 2) written by :func:`prtkit.export.export_gltf`."""
    doc, blob = read_gltf_document(path)
    return PixelBasisGltf(doc, blob, f"glTF file '{path}'")
