"""Emissive surfaces in a glTF export: the constant light of the emitters, for engines.

A bundle of a scene with emitters (:mod:`prtkit.baking.emission`) carries, per row, the light the
emitters send to it (``emission`` (R, 3) float32, before the row's albedo) and its own emitted
radiance.  Exit radiance is then (docs/format.md)

    B = albedo * (T . l + emission) + L_e

with ``L_e`` the glTF material's own ``emissiveFactor`` x ``KHR_materials_emissive_strength`` x
``emissiveTexture`` at the point (written by :func:`prtkit.export.gltf._scene_materials`, so any
glTF viewer draws the emitters lit), and ``emission`` carried as data:

* vertex rows: the VEC3 float vertex attribute ``_PRT_EMISSION`` (interpolated like T . l);
* texel rows: an atlas-sized VEC3 float plain accessor ``atlas["emission_map"]``, row-major with
  row 0 at the top of the atlas, each texel holding the ``emission`` of its row after the same
  gutter dilation as the cluster map (0 on empty texels).  A runtime adds it to each texel's T . l
  inside the manual bilinear (empty texels dropped, weights renormalised), exactly as the CPU
  renderer filters the row values.

The ``extras.prtkit`` block names where the term is: ``"emission": {"attribute": "_PRT_EMISSION"}``
or ``{"map": "atlas.emission_map"}``, with the recipe as text.  A scene without emitters writes
none of this.  :func:`irradiance_from_export` is the numpy reference that reloads an SH export
and forms its rows' ``T . l + emission``, for tests and engine ports.  Cube-map exports (extras
version 2) carry the same entry, attribute and map; their reference decoder,
:meth:`prtkit.export.pixel_runtime.PixelBasisGltf.irradiance`, adds the term the same way.
"""

from __future__ import annotations

import numpy as np

#: glTF componentType of 32-bit floats.
_FLOAT = 5126
#: The vertex attribute of vertex rows' constant emitter light.
ATTRIBUTE = "_PRT_EMISSION"
#: How a runtime uses the term (the ``recipe`` of the extras entry).
RECIPE = ("exit radiance = albedo * (T . l + emission) + material emission "
          "(emissiveFactor x emissiveStrength x emissiveTexture)")


def has_emission(bundle) -> bool:
    """True when the bundle stores the emitters' constant light (a scene with emissive materials)."""
    return "emission" in bundle.arrays


def texel_emission_map(bundle, b, dilation: int) -> dict:
    """Texel bundles with emitters: append the atlas-sized emission map to blob ``b`` (a
    :class:`prtkit.export.gltf._Blob`); return ``{"emission_map": accessor index}`` for the
    ``atlas`` block, or {} (vertex rows, or no emitters)."""
    if bundle.layout != "texel" or not has_emission(bundle):
        return {}
    from ..atlas.stencil import index_map_from_coords

    aw, ah = bundle.atlas_size
    imap = index_map_from_coords(bundle.texel_coords, aw, ah, dilation=dilation).reshape(-1)
    out = np.zeros((aw * ah, 3), "<f4")
    out[imap >= 0] = bundle.arrays["emission"][imap[imap >= 0]]
    return {"emission_map": b.accessor(out, _FLOAT, "VEC3")}


def extras_entry(bundle) -> dict:
    """``{"emission": {...}}`` for the ``extras.prtkit`` block (module docstring), or {}."""
    if not has_emission(bundle):
        return {}
    where = {"map": "atlas.emission_map"} if bundle.layout == "texel" else {"attribute": ATTRIBUTE}
    return {"emission": {**where, "units": "irradiance / pi, before albedo (the transfer's)", "recipe": RECIPE}}


def irradiance_from_export(path, light: np.ndarray) -> np.ndarray:
    """Reload an SH export (.glb) and form each row's ``T . l + emission`` from the file alone.

    The numpy reference of the runtime recipe (:mod:`prtkit.export.runtime`) with the emitters'
    term: vertex rows give ``(V, 3)`` float64 per vertex; texel rows give ``(W * H, 3)`` per atlas
    texel (row-major, row 0 on top; 0 on empty texels), each texel from its own cluster.  Exit
    radiance is then the material's albedo times this plus the material's own emission.
    ``light`` (n2, 3) is the SH lighting, already rotated.
    """
    from .runtime import cluster_table, shade_vertices

    doc, data = _gltf_arrays(path)
    prim = doc["meshes"][0]["primitives"][0]
    info = prim["extras"]["prtkit"]
    acc = lambda i: _accessor(doc, data, i)           # noqa: E731 - a local reader
    K, P, D = info["clusters"], info["components"], info["signal_dim"]
    mean = acc(info["accessors"]["mean"]).reshape(K, D)
    basis = acc(info["accessors"]["basis"]).reshape(K, P, D) if P else np.zeros((K, 0, D))
    scales = info["accessors"].get("weight_scales")
    table = cluster_table(mean, basis, light, channels=info["channels"],
                          weight_scales=None if scales is None else acc(scales).reshape(K, P))
    if info.get("sample_layout") == "texel":
        atlas = info["atlas"]
        ids = acc(atlas["cluster_map"]).reshape(-1).astype(np.int64) - 1
        maps = [acc(m) for m in atlas.get("weight_maps", [])]
        extra = acc(atlas["emission_map"]) if "emission" in info else 0.0
    else:
        attrs = prim["attributes"]
        ids = acc(attrs[info["attributes"]["cluster"]]).reshape(-1).astype(np.int64)
        maps = [acc(attrs[n]) for n in info["attributes"].get("weights", [])]
        extra = acc(attrs[info["emission"]["attribute"]]) if "emission" in info else 0.0
    covered = ids >= 0
    w = np.concatenate(maps, axis=1)[:, :P] if P else np.zeros((len(ids), 0))
    E = np.zeros((len(ids), 3))
    E[covered] = shade_vertices(table, ids[covered], w[covered])
    return np.where(covered[:, None], E + extra, 0.0)


def _gltf_arrays(path):
    """(JSON document, binary chunk bytes) of a .glb file."""
    import json
    import struct

    raw = open(path, "rb").read()
    n = struct.unpack_from("<I", raw, 12)[0]
    doc = json.loads(raw[20:20 + n])
    return doc, raw[20 + n + 8:]


_COMPONENTS = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4}
_DTYPES = {5120: "<i1", 5121: "<u1", 5122: "<i2", 5123: "<u2", 5125: "<u4", 5126: "<f4"}
_NORM = {5120: 127.0, 5121: 255.0, 5122: 32767.0, 5123: 65535.0}


def _accessor(doc, data: bytes, i: int) -> np.ndarray:
    """Accessor ``i`` as a float64 (count, n) array (normalised integers decoded as glTF says)."""
    a = doc["accessors"][i]
    v = doc["bufferViews"][a["bufferView"]]
    n, dt = _COMPONENTS[a["type"]], np.dtype(_DTYPES[a["componentType"]])
    stride = v.get("byteStride") or n * dt.itemsize
    start = v.get("byteOffset", 0) + a.get("byteOffset", 0)
    rows = np.ndarray((a["count"], n), dt, buffer=data, offset=start, strides=(stride, dt.itemsize))
    out = rows.astype(np.float64)
    if a.get("normalized"):
        out = np.maximum(out / _NORM[a["componentType"]], -1.0)
    return out
