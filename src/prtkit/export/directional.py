"""The directional option in the glossy glTF export: the normal map applied per pixel by the engine.

A glossy SH **texel** export (extras version 3, :mod:`prtkit.export.glossy`) holds per lightmap
texel the matrix that maps the lighting to the SH of the radiance arriving there (``L = M l``).
The directional option of ``prtkit render`` (:mod:`prtkit.render.directional`) shades a pixel with
its own normal-mapped normal ``n``:

    E_c(n) = sum_i  A_l(i) y_i(n) L_c,i,      L = the lightmap stencil's mix of its texels' L
    L_o,c  = base colour_c(pixel) * E_c(n)

(``A_l`` the clamped cosine's band weights over pi, the ``brdf.cosine_band_weights`` of the file).
For it the engine needs the normal map and the tangent frame.  :func:`export_directional_gltf`
writes the glossy export of the bundle plus, from the normal-mapped scene it was baked from,
standard glTF data and one extras entry:

* each normal-mapped material's ``normalTexture`` (the map as PNG, its ``scale``, a sampler with
  its wrap modes, ``texCoord`` 2), the vertex attribute ``TEXCOORD_2`` (the map's UVs, glTF's
  top-left origin) and ``TANGENT`` (VEC4 float, on the primitives of normal-mapped materials: xyz the tangent along increasing u, w = +-1 the
  handedness: ``B = w N x T``, glTF 2.0 3.7.2.1).  prtkit keeps tangents per face corner
  (:mod:`prtkit.mesh.tangents`); a vertex gets its corners' mean (normalised), equal to them when
  the scene's vertices are split where its tangent frames differ, as glTF requires;
* ``extras.prtkit.directional``: ``texcoord`` (2), ``cosine_band_weights`` (``A_l / pi``, l = 0..n-1),
  ``filter`` and the per-pixel ``recipe`` (below), ``materials`` (the normal-mapped material indices),
  ``corner_tangent_spread_deg`` (the largest angle between a corner's tangent and its vertex's
  ``TANGENT``: 0 when the per-vertex frames are exact).

Per pixel (glTF conventions, :func:`prtkit.mesh.normal_maps.shading_normals`): ``N = normalize(NORMAL)``
interpolated, ``T = normalize(T~ - (N . T~) N)`` with ``T~`` the interpolated ``TANGENT.xyz``,
``B = sign(TANGENT.w) N x T``, ``c`` the map's bilinear sample (no mipmaps, linear RGB),
``n_t = normalize((2 c - 1) (scale, scale, 1))``, ``n = normalize(n_t.x T + n_t.y B + n_t.z N)``.
A material without a normal map keeps ``N``.  The glossy block (BRDF, per-texel maps) is unchanged:
an engine that ignores ``directional`` draws the glossy export as before.  The numpy reference is
:func:`prtkit.export.glossy_runtime.directional_irradiance_from_export`.

Cost (order n, C channels): the matrices are the glossy export's, ``n^2`` times the scalar
transfer's per texel before CPCA; the normal map and the two attributes add ``24 V`` bytes plus the
PNGs (``benchmarks/bench_directional.py`` measures both files).
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import numpy as np

from ..errors import BundleKindError, InputError, OutputError
from ..fileio import atomic_open, atomic_write_bytes, check_output_path

#: The TEXCOORD set of the normal-map UVs in a directional export (0: base colour, 1: lightmap).
NORMAL_TEXCOORD = 2

RECIPE = ("n = normalize(n_t.x T + n_t.y B + n_t.z N): N = normalize(NORMAL), T = normalize(T~ - (N.T~) N) "
          "with T~ = TANGENT.xyz, B = sign(TANGENT.w) N x T, n_t = normalize((2 c - 1) * (scale, scale, 1)), c the "
          "material's normalTexture at TEXCOORD_2 (bilinear, no mipmaps; N where the material has none); "
          "L = the lightmap stencil's mix of its texels' L (cluster tables, as the glossy recipe); "
          "E_c = sum_i cosine_band_weights[l(i)] y_i(n) L_c,i; L_o,c = base colour_c (baseColorFactor x "
          "baseColorTexture x COLOR_0) * E_c")

_FLOAT, _ARRAY_BUFFER = 5126, 34962


def check_directional_exportable(bundle, mesh) -> None:
    """Raise (one line, what to do) unless ``bundle`` is a CPCA glossy SH texel bundle and ``mesh``
    its normal-mapped scene."""
    from ..render.directional import check_directional
    from .glossy import check_glossy_exportable

    if bundle.kind != "glossy":
        raise BundleKindError("--directional exports a glossy SH texel bundle (its incident transfer per texel); "
                              f"this one is {bundle.kind}: bake with --texels N --glossy, then compress")
    check_glossy_exportable(bundle)
    check_directional(bundle, mesh)
    if len(mesh.materials) != len(bundle.materials):
        raise InputError(f"--mesh: {len(mesh.materials)} materials, but the bundle has {len(bundle.materials)}; "
                         "give the scene the bundle was baked from")


def vertex_tangents(bundle, mesh) -> np.ndarray:
    """``(V, 4)`` float32 glTF ``TANGENT`` of the bundle's vertices: the mean of each vertex's corner
    tangents (xyz normalised; w = +1 or -1 by the sign of the corners' summed handedness; (1, 0, 0, 1)
    on a vertex no normal-mapped corner reaches).  A texel bundle's vertices are the mesh's split
    along its lightmap charts; face f corner k is the same corner in both."""
    V = len(bundle.positions)
    ct = np.asarray(mesh.corner_tangents, np.float64).reshape(-1, 4)
    idx = np.asarray(bundle.faces, np.int64).reshape(-1)
    acc = np.zeros((V, 4))
    np.add.at(acc, idx, ct)
    ln = np.linalg.norm(acc[:, :3], axis=1)
    out = np.tile([1.0, 0.0, 0.0, 1.0], (V, 1))
    ok = ln > 1e-12
    out[ok, :3] = acc[ok, :3] / ln[ok, None]
    out[ok, 3] = np.where(acc[ok, 3] < 0, -1.0, 1.0)
    return out.astype("<f4")


def corner_spread_deg(bundle, mesh, tangents: np.ndarray) -> float:
    """Largest angle (degrees) between a normal-mapped face corner's tangent and its vertex's
    ``TANGENT`` (0 when the scene's vertices are split where the frames differ; a handedness
    mismatch counts 180)."""
    mapped = np.array([m.normal_texture is not None for m in mesh.materials], bool)[mesh.face_material]
    if not mapped.any():
        return 0.0
    ct = np.asarray(mesh.corner_tangents, np.float64)[mapped]                   # (F', 3, 4)
    vt = tangents.astype(np.float64)[np.asarray(bundle.faces, np.int64)[mapped]]
    cl = np.linalg.norm(ct[..., :3], axis=-1)
    cos = np.einsum("fkj,fkj->fk", ct[..., :3], vt[..., :3]) / np.maximum(cl, 1e-30)
    ang = np.degrees(np.arccos(np.clip(cos, -1.0, 1.0)))
    ang = np.where(np.sign(ct[..., 3]) * vt[..., 3] < 0, 180.0, ang)
    return float(np.max(np.where(cl > 0, ang, 0.0)))


def vertex_normal_uvs(bundle, mesh) -> np.ndarray:
    """``(V, 2)`` float32 ``TEXCOORD_2`` of the bundle's vertices: the mesh's normal-map UVs at the
    same face corners, with glTF's flip (origin top-left: ``(u, 1 - v)``)."""
    uv = np.zeros((len(bundle.positions), 2))
    uv[np.asarray(bundle.faces, np.int64).reshape(-1)] = np.asarray(mesh.normal_uvs, np.float64)[
        np.asarray(mesh.faces, np.int64).reshape(-1)]
    return np.column_stack([uv[:, 0], 1.0 - uv[:, 1]]).astype("<f4")


def directional_entries(bundle, mesh) -> dict:
    """The JSON of ``extras.prtkit.directional`` (the indices of the materials filled in by the writer)."""
    from ..render.directional import cosine_zonal

    return {"texcoord": NORMAL_TEXCOORD, "tangent": "TANGENT",
            "cosine_band_weights": [float(x) for x in cosine_zonal(bundle.order)],
            "materials": [i for i, m in enumerate(mesh.materials) if m.normal_texture is not None],
            "filter": "bilinear, no mipmaps (prtkit's sampling of normal maps)", "recipe": RECIPE}


def add_directional(doc: dict, blob: bytes, bundle, mesh) -> tuple[dict, bytes]:
    """Add the directional data to a built glossy texel export: ``(doc, blob)`` -> new ``(doc, blob)``.

    ``doc`` is the glTF JSON (a dict, changed in place), ``blob`` its buffer; the added buffer
    views follow the existing ones (4-byte aligned), so the glossy part keeps its bytes.
    """
    from .gltf import GLTF_WRAP_ENUMS, _Blob, _png

    b = _Blob()
    b.chunks, b.size = [blob], len(blob)
    b.views, b.accessors = doc["bufferViews"], doc["accessors"]
    a_uv = b.accessor(vertex_normal_uvs(bundle, mesh), _FLOAT, "VEC2", target=_ARRAY_BUFFER)
    tangents = vertex_tangents(bundle, mesh)
    a_t = b.accessor(tangents, _FLOAT, "VEC4", target=_ARRAY_BUFFER)
    images, textures, samplers = doc.setdefault("images", []), doc.setdefault("textures", []), doc.setdefault("samplers", [])
    image_of, texture_of = {}, {}
    for mi, m in enumerate(mesh.materials):
        if m.normal_texture is None:
            continue
        if m.normal_texture not in image_of:
            img = np.asarray(mesh.textures.images[m.normal_texture], np.uint8)
            image_of[m.normal_texture] = len(images)
            images.append({"bufferView": b.view(_png(img)), "mimeType": "image/png",
                           "name": f"normal_{m.normal_texture}"})
        key = (image_of[m.normal_texture], tuple(m.normal_wrap))
        if key not in texture_of:
            samplers.append({"magFilter": 9729, "minFilter": 9729, "wrapS": GLTF_WRAP_ENUMS[key[1][0]],
                             "wrapT": GLTF_WRAP_ENUMS[key[1][1]]})
            texture_of[key] = len(textures)
            textures.append({"sampler": len(samplers) - 1, "source": key[0]})
        nt = {"index": texture_of[key], "texCoord": NORMAL_TEXCOORD}
        if float(m.normal_scale) != 1.0:
            nt["scale"] = float(m.normal_scale)
        doc["materials"][mi]["normalTexture"] = nt
    entry = directional_entries(bundle, mesh)
    entry["corner_tangent_spread_deg"] = round(corner_spread_deg(bundle, mesh, tangents), 4)
    for prim in doc["meshes"][0]["primitives"]:
        if "normalTexture" in doc["materials"][prim["material"]]:     # only where a normal map reads them
            prim["attributes"][f"TEXCOORD_{NORMAL_TEXCOORD}"] = a_uv
            prim["attributes"]["TANGENT"] = a_t
        prim["extras"]["prtkit"]["directional"] = entry
    new = b.bytes()
    doc["buffers"][0]["byteLength"] = len(new)
    return doc, new


def export_directional_gltf(bundle, mesh, path: str | os.PathLike, *, weights: str = "float",
                            force: bool = True) -> dict:
    """Write the glossy export of ``bundle`` with the directional data of its scene ``mesh``.

    Parameters
    ----------
    bundle : prtkit.Bundle, CPCA-compressed glossy SH texel bundle
    mesh : prtkit.mesh.Mesh, the normal-mapped scene it was baked from (:func:`prtkit.mesh.load_mesh`)
    path : ``.glb``, or ``.gltf`` plus ``<stem>.bin``
    weights : the CPCA weights' encoding (:func:`prtkit.export.export_gltf`)

    Returns the ``extras.prtkit`` block with ``"files"``.  Everything is checked before anything
    is written; each file is written atomically.
    """
    import pygltflib

    from .gltf import _glb_parts, _json_bytes, _quiet_pygltflib, build_gltf, check_exportable

    p = Path(path)
    ext = p.suffix.lower()
    if ext not in (".glb", ".gltf"):
        raise InputError(f"output '{p}': unknown glTF container '{p.suffix or '(none)'}'; use .glb or .gltf")
    check_output_path(p, "glTF output", force=force)
    check_directional_exportable(bundle, mesh)
    check_exportable(bundle, weights=weights)
    bin_path = p.with_suffix(".bin")
    if ext == ".gltf":
        check_output_path(bin_path, "glTF buffer", force=force)
        if bin_path.resolve() == p.resolve():
            raise OutputError(f"glTF output '{p}': buffer file would overwrite it")
    gltf, blob, info = build_gltf(bundle, weights=weights, bin_uri=bin_path.name if ext == ".gltf" else None)
    doc, blob = add_directional(json.loads(_json_bytes(gltf)), blob, bundle, mesh)
    with _quiet_pygltflib():
        out = pygltflib.GLTF2.from_dict(doc)
    info = doc["meshes"][0]["primitives"][0]["extras"]["prtkit"]
    if ext == ".glb":
        with atomic_open(p) as fh:
            for part in _glb_parts(out, blob):
                fh.write(part)
        return dict(info, files=[str(p)])
    atomic_write_bytes(bin_path, blob)
    atomic_write_bytes(p, _json_bytes(out))
    return dict(info, files=[str(p), str(bin_path)])
