"""The numpy reference decoder of glossy glTF exports (extras version 3, :mod:`prtkit.export.glossy`).

From the file alone, :func:`glossy_frame_from_export` gives each row's (texel's) exit radiance
toward given views: the CPCA rows rebuilt from the cluster layout, the per-frame glossy table, the
BRDF block (Phong band weights, or the GGX tables with their per-row lobes) applied in each row's
local frame.  It equals :func:`prtkit.relight.glossy_exit_radiance` of the compressed bundle
(incident form) to float32 rounding (tests/test_export_glossy.py); engines port it.
:func:`directional_irradiance_from_export` is the directional option's per-pixel irradiance
(:mod:`prtkit.export.directional`), equal to :class:`prtkit.render.directional.DirectionalView`'s
given the pixels' lightmap UVs and normal-mapped normals (tests/test_export_directional.py).
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import FileFormatError, InputError
from .glossy import ALBEDO_ATTRIBUTE, F0_ATTRIBUTE, GLOSSY_EXPORT_VERSION, LOBE_ATTRIBUTE, _unit

def read_glossy_gltf(path) -> dict:
    """Load a glossy export: :func:`prtkit.export.gltf.read_prt_gltf`'s entries plus, per entry
    (vertex, or atlas texel row-major), ``albedo (N, 3)``, ``points (N, 3)``, ``entry_normals (N, 3)``,
    ``lobe (N, 4)`` / ``f0 (N, 4)`` (GGX), ``emission (N, 3)`` when present, and ``table`` (GGX,
    ``(nodes, views, 2, n2)`` float64)."""
    from .gltf import read_prt_gltf

    r = read_prt_gltf(path)
    info = r["info"]
    if info.get("kind") != "glossy" or info.get("version") != GLOSSY_EXPORT_VERSION:
        raise FileFormatError(f"glTF file '{path}': not a glossy prtkit export (extras version {GLOSSY_EXPORT_VERSION})")
    acc = _accessor_reader(path, r["gltf"])
    texel = info.get("sample_layout") == "texel"
    at = r["gltf"].meshes[0].primitives[0].attributes
    if texel:
        a = info["atlas"]
        get = {k: acc(a[m]) for k, m in (("albedo", "albedo_map"), ("points", "position_map"),
                                          ("entry_normals", "normal_map"), ("lobe", "lobe_map"),
                                          ("f0", "f0_map"), ("emission", "emission_map")) if m in a}
    else:
        names = {"albedo": ALBEDO_ATTRIBUTE, "lobe": LOBE_ATTRIBUTE, "f0": F0_ATTRIBUTE, "emission": "_PRT_EMISSION"}
        get = {k: acc(getattr(at, n)) for k, n in names.items() if getattr(at, n, None) is not None}
        get["points"], get["entry_normals"] = r["positions"], r["normals"]
    r.update({k: np.asarray(v, np.float64) for k, v in get.items()})
    brdf = info["brdf"]
    if brdf["model"] == "ggx":
        r["table"] = acc(brdf["table"]).astype(np.float64).reshape(len(brdf["nodes"]), brdf["views"], 2, info["n_coeffs"])
    return r


def _accessor_reader(path, gltf):
    """``acc(i) -> ndarray`` decoding accessor i of a loaded export (.glb or .gltf + .bin)."""
    from pathlib import Path

    from ..mesh.gltf import decode_accessor

    blob = (Path(path).parent / gltf.buffers[0].uri).read_bytes() if gltf.buffers[0].uri else gltf.binary_blob()

    def acc(i):
        a = gltf.accessors[i]
        v = gltf.bufferViews[a.bufferView]
        out = decode_accessor(blob, a.componentType, a.type, a.count, offset=v.byteOffset + (a.byteOffset or 0),
                              stride=v.byteStride, normalized=bool(a.normalized))
        return out if out.shape[1] > 1 else out[:, 0]

    return acc


def transferred_from_export(r: dict, light) -> np.ndarray:
    """``L (N, 3, n2)`` float64 per entry from the file's cluster tables (0 on empty texels).

    The per-frame recipe: ``t_kj,c = B_kj,c l_c`` (mean j = 0, basis j >= 1; a C = 1 transfer serves
    the three channels), then ``L = t_k0 + sum_j w_j t_kj`` with the entry's own cluster k.
    """
    info = r["info"]
    n2, C, K, P = info["n_coeffs"], info["channels"], info["clusters"], info["components"]
    l = np.asarray(light, np.float64)
    if l.shape != (n2, 3):
        raise InputError(f"light must have shape ({n2}, 3), got {l.shape}")
    vecs = np.concatenate([r["mean"][:, None], r["basis"]], axis=1).reshape(K, P + 1, C, n2, n2)
    if C == 1:
        table = np.einsum("kpij,jc->kpci", vecs[:, :, 0], l)
    else:
        table = np.einsum("kpcij,jc->kpci", vecs, l)                        # (K, P+1, 3, n2)
    k = r["cluster"]
    ok = k >= 0
    L = np.zeros((k.shape[0], 3, n2))
    kk = k[ok]
    L[ok] = table[kk, 0] + np.einsum("ep,epcn->ecn", r["weights"][ok], table[kk, 1:])
    return L


def _sh(order: int, dirs: np.ndarray) -> np.ndarray:
    from ..sh.basis import basis_unchecked

    return basis_unchecked(order, dirs)


def _banded(weights, order: int) -> np.ndarray:
    """Per-coefficient ``(n2,)`` of per-band weights."""
    return np.concatenate([np.full(2 * l + 1, float(weights[l])) for l in range(order)])


def exit_from_export(r: dict, L: np.ndarray, normals: np.ndarray, view_dirs: np.ndarray,
                     entries: np.ndarray | None = None) -> np.ndarray:
    """Exit radiance ``(M, 3)`` float64 of entries ``entries (M,)`` (default: all) with transferred
    radiance ``L (M, 3, n2)``, unit ``normals`` and ``view_dirs`` (toward the viewer) ``(M, 3)``:
    the BRDF block's recipe, each entry with its own albedo and lobe (the per-pixel recipe passes
    the pixel's normal and view with a stencil texel's entry)."""
    info = r["info"]
    order, brdf = info["order"], info["brdf"]
    e = np.arange(L.shape[0]) if entries is None else np.asarray(entries)
    n, v = np.asarray(normals, np.float64), np.asarray(view_dirs, np.float64)
    cv = np.einsum("ij,ij->i", n, v)
    front = (cv > 0)[:, None]
    yn = _sh(order, n)
    irr = np.einsum("en,ecn->ec", yn * _banded(brdf["cosine_band_weights"], order), L)
    albedo = r["albedo"][e]
    if brdf["model"] == "phong":
        rd = 2.0 * cv[:, None] * n - v
        rd /= np.maximum(np.linalg.norm(rd, axis=1, keepdims=True), 1e-300)
        s = _sh(order, rd) * _banded(brdf["lobe_band_weights"], order)
        spec = np.asarray(brdf["specular"])[None] * np.einsum("en,ecn->ec", s, L)
        return (albedo * irr if brdf["diffuse"] else 0.0) + np.where(front, spec, 0.0)
    c = _ggx_world(r, e, n, v, cv)                                           # (M, 2, n2)
    sF0, s1 = np.einsum("en,ecn->ec", c[:, 0], L), np.einsum("en,ecn->ec", c[:, 1], L)
    spec = r["f0"][e, :3] * sF0 + s1
    return albedo * r["lobe"][e, 2:3] * irr + np.where(front, spec, 0.0)


def _ggx_world(r: dict, e, n, v, cv) -> np.ndarray:
    """World-frame ``[c_F0, c_1]`` ``(M, 2, n2)`` of entries ``e`` (the GGX block's recipe)."""
    info = r["info"]
    order, table = info["order"], r["table"]
    N = table.shape[1]
    t = np.clip(np.arccos(np.clip(cv, 0.0, 1.0)) / (0.5 * math.pi / N) - 0.5, 0.0, N - 1.0)
    jv = np.minimum(t.astype(np.int64), max(N - 2, 0))
    jv1, fv = np.minimum(jv + 1, N - 1), (t - jv)[:, None, None]
    k0 = np.rint(r["lobe"][e, 0]).astype(np.int64)
    f = r["lobe"][e, 1][:, None, None]
    k1 = np.where(f[:, 0, 0] > 0, np.minimum(k0 + 1, table.shape[0] - 1), k0)

    def at(k):
        return table[k, jv] * (1.0 - fv) + table[k, jv1] * fv

    c = at(k0) * (1.0 - f) + at(k1) * f
    tg = v - cv[:, None] * n
    ln = np.linalg.norm(tg, axis=1, keepdims=True)
    helper = np.where(np.abs(n[:, :1]) < 0.9, [[1.0, 0.0, 0.0]], [[0.0, 1.0, 0.0]])
    tg = np.where(ln > 1e-7, tg / np.maximum(ln, 1e-300), _unit(np.cross(n, helper)))
    be = np.arccos(np.clip(n[:, 2], -1.0, 1.0))
    al = np.where(np.hypot(n[:, 0], n[:, 1]) < 1e-7, 0.0, np.arctan2(n[:, 1], n[:, 0]))
    ca, sa, cb, sb = np.cos(al), np.sin(al), np.cos(be), np.sin(be)
    x1, y1 = ca * tg[:, 0] + sa * tg[:, 1], -sa * tg[:, 0] + ca * tg[:, 1]
    ga = np.arctan2(y1, cb * x1 - sb * tg[:, 2])
    q = np.asarray(info["brdf"]["quarter_turn"], np.float64)
    c = _z_rotate(c, ga, order)
    c = _quarter(c, q, order, transpose=True)
    c = _z_rotate(c, be, order)
    c = _quarter(c, q, order, transpose=False)
    return _z_rotate(c, al, order)


def _z_rotate(c: np.ndarray, angle: np.ndarray, order: int) -> np.ndarray:
    """``D(Rz(angle)) c`` per entry: the (m, -m) pair of every band turned by m angle."""
    c = c.copy()
    for m in range(1, order):
        cm, sm = np.cos(m * angle)[:, None], np.sin(m * angle)[:, None]
        for l in range(m, order):
            ip, im = l * (l + 1) + m, l * (l + 1) - m
            x, y = c[..., ip].copy(), c[..., im].copy()
            c[..., ip], c[..., im] = x * cm - y * sm, x * sm + y * cm
    return c


def _quarter(c: np.ndarray, q: np.ndarray, order: int, *, transpose: bool) -> np.ndarray:
    """``D(A) c`` (or ``D(A)^T c``) band by band from the file's flattened blocks."""
    out = np.empty_like(c)
    off = 0
    for l in range(order):
        s, d = l * l, 2 * l + 1
        blk = q[off:off + d * d].reshape(d, d)
        out[..., s:s + d] = c[..., s:s + d] @ (blk if transpose else blk.T)
        off += d * d
    return out


def glossy_frame_from_export(path, light, *, camera_position=None, view_dirs=None) -> np.ndarray:
    """Exit radiance of every entry of a glossy export from the file alone (numpy reference).

    Parameters
    ----------
    path : str or PathLike
        A ``.glb`` / ``.gltf`` written by :func:`prtkit.export.export_gltf` from a glossy bundle.
    light : (n2, 3) float array
        SH lighting (prtkit convention), already rotated.
    camera_position : (3,) float, optional
        The eye: each entry's view is ``normalize(eye - point)`` from its own point (texels: their
        sample point, prtkit render's per-texel recipe; vertices: POSITION).
    view_dirs : (N, 3) float, optional
        Explicit unit views per entry instead.

    Returns
    -------
    (N, 3) float64
        Vertex rows: per vertex.  Texel rows: per atlas texel, row-major (row 0 on top, N = W H,
        dilated texels carry their source row, 0 on empty texels).  Albedo inside, plus
        ``albedo * emission`` of a scene with emitters (the material's own emission is the glTF's).
    """
    r = read_glossy_gltf(path)
    L = transferred_from_export(r, light)
    pts, nrm = r["points"], _unit(r["entry_normals"])
    if view_dirs is None:
        if camera_position is None:
            raise InputError("glossy_frame_from_export needs camera_position or view_dirs")
        view_dirs = _unit(np.asarray(camera_position, np.float64)[None] - pts)
    out = exit_from_export(r, L, nrm, np.asarray(view_dirs, np.float64))
    if "emission" in r:
        out = out + r["albedo"] * r["emission"]
    return np.where((r["cluster"] >= 0)[:, None], out, 0.0)


def directional_irradiance_from_export(r, light, lightmap_uvs, normals) -> np.ndarray:
    """Directional option (``extras.prtkit.directional``, :mod:`prtkit.export.directional`): the
    transferred irradiance ``E (M, 3)`` float64 of surface points from the file alone.

    Parameters
    ----------
    r : dict from :func:`read_glossy_gltf` (a texel export), or a path to one
    light : (n2, 3) SH lighting (prtkit convention), already rotated
    lightmap_uvs : (M, 2) the points' lightmap UVs as the file stores them (TEXCOORD_1, glTF's
        top-left origin), interpolated over their triangles
    normals : (M, 3) unit shading normals (the recipe's normal-mapped ``n``)

    Each point reads the bilinear stencil of the 4 atlas texels around ``uv * (W, H) - 0.5``
    (clamped to the atlas; empty texels dropped and the weights renormalised, as the page's
    shader), mixes their ``L`` and returns ``E_c = sum_i cosine_band_weights[l(i)] y_i(n) L_c,i``
    (0 where no tap is covered); the pixel's radiance is its base colour times ``E``.
    """
    if not isinstance(r, dict):
        r = read_glossy_gltf(r)
    info = r["info"]
    if info.get("sample_layout") != "texel":
        raise InputError("the directional option reads glossy texel exports (lightmap rows)")
    d = info.get("directional")
    order = info["order"]
    weights = d["cosine_band_weights"] if d else info["brdf"]["cosine_band_weights"]
    W, H = info["atlas"]["width"], info["atlas"]["height"]
    uv = np.asarray(lightmap_uvs, np.float64).reshape(-1, 2)
    n = np.asarray(normals, np.float64).reshape(-1, 3)
    L = transferred_from_export(r, light)                                    # (W H, 3, n2)
    fx = np.clip(uv[:, 0] * W - 0.5, 0.0, W - 1.0)
    fy = np.clip(uv[:, 1] * H - 0.5, 0.0, H - 1.0)
    x0, y0 = np.floor(fx), np.floor(fy)
    ax, ay = fx - x0, fy - y0
    j0, i0 = x0.astype(np.int64), y0.astype(np.int64)
    j1, i1 = np.minimum(j0 + 1, W - 1), np.minimum(i0 + 1, H - 1)
    taps = np.stack([i0 * W + j0, i0 * W + j1, i1 * W + j0, i1 * W + j1], axis=1)           # (M, 4)
    w = np.stack([(1 - ax) * (1 - ay), ax * (1 - ay), (1 - ax) * ay, ax * ay], axis=1)
    w = np.where((r["cluster"][taps] >= 0) & (w > 0), w, 0.0)
    ws = w.sum(axis=1, keepdims=True)
    w = np.where(ws > 0, w / np.where(ws > 0, ws, 1.0), 0.0)
    c = np.einsum("mk,mkcn->mcn", w, L[taps])                                # the stencil's L
    return np.einsum("mn,mcn->mc", _sh(order, n) * _banded(weights, order), c)
