"""What the viewer needs to shade a glossy SH texel bundle with the per-pixel normal map.

The directional option (:mod:`prtkit.render.directional`) reads, per lightmap texel, the incident
radiance ``c = M_p l`` and shades a pixel with its own normal-mapped normal ``n_s``:
``albedo(pixel) * sum_i A_l(i) c_i y_i(n_s)`` (``A_l`` the clamped cosine's zonal weights over pi).
A bundle stores no normal map, so the page gets it from the scene the bundle was baked from
(:func:`prtkit.render.directional.load_directional_mesh`: the bake's recorded source, or a mesh
given explicitly), prepared once here:

* ``corner_tangents`` ``(F, 3, 4)`` float32: the tangent ``(T, w)`` of every face corner, in the
  bundle's face and corner order (:mod:`prtkit.mesh.tangents`: the file's ``TANGENT`` or
  MikkTSpace); the page draws the faces unindexed so each corner keeps its own;
* ``normal_uvs`` ``(V, 2)`` float32: the normal map's texture coordinates per vertex (v up);
* ``normalmap_<t>`` ``(H, W, 3)`` uint8: normal texture t, linear codes ``(n + 1) / 2 x 255``,
  row 0 on top (sampled bilinearly at level 0, as :func:`prtkit.mesh.normal_maps.tangent_space_normals`);
* the description ``{"materials": [{"texture": name or None, "scale": s, "wrap": [s, t]}]}``, one
  entry per bundle material, for scene.json's ``directional``.
"""

from __future__ import annotations

import numpy as np

from ..errors import BundleKindError, PrtkitError


def directional_mesh(bundle, bundle_path, mesh_path=None):
    """The normal-mapped scene of a glossy SH texel ``bundle`` for the viewer, or None.

    ``mesh_path`` given: that scene, checked (a wrong one raises the one-line error of
    :func:`prtkit.render.directional.load_directional_mesh`).  Not given: the bake's recorded
    source when it is there and has a normal map; otherwise None (no directional option).
    """
    from ..render.directional import load_directional_mesh

    if bundle.kind != "glossy" or bundle.layout != "texel" or not bundle.lighting_basis.is_sh:
        if mesh_path is not None:
            raise BundleKindError(f"--mesh: the viewer's directional option needs a glossy SH texel bundle; this one "
                                  f"is {bundle.kind}, {bundle.basis}, {bundle.layout} rows: drop --mesh, or bake the "
                                  "scene with prtkit bake SCENE --texels N --glossy")
        return None
    if mesh_path is not None:
        return load_directional_mesh(bundle, mesh_path, bundle_path)
    try:
        return load_directional_mesh(bundle, None, bundle_path)
    except PrtkitError:
        return None


def directional_payload(bundle, mesh) -> tuple[dict, dict]:
    """``(description for scene.json's "directional", {array name: array})`` of ``mesh`` (module
    docstring); the mesh is the bundle's scene (same faces, same materials, in order)."""
    tex_names = {}
    materials = []
    for m in mesh.materials:
        t = m.normal_texture
        if t is not None and t not in tex_names:
            tex_names[t] = f"normalmap_{len(tex_names)}"
        materials.append({"texture": tex_names.get(t) if t is not None else None, "scale": float(m.normal_scale),
                          "wrap": [str(w) for w in m.normal_wrap]})
    arrays = {"corner_tangents": np.ascontiguousarray(mesh.corner_tangents, dtype=np.float32),
              "normal_uvs": np.ascontiguousarray(mesh.normal_uvs, dtype=np.float32)}
    for t, name in tex_names.items():
        arrays[name] = np.ascontiguousarray(mesh.textures.images[t], dtype=np.uint8)
    return {"materials": materials}, arrays
