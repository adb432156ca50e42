"""Dynamic objects lit by relit transfer probes: a mesh that moves through a relit scene.

A **dynamic object** is a mesh that was not part of the scene's bake (a character, a prop) placed
at a position and rotation, ``x_world = R x_object + t``.  The static scene's relit probe grid
(:class:`prtkit.relight.probes.ProbeLighting`, docs/probes.md) gives the incident radiance
``L(p, w)`` as SH of order m at any point p, with the scene's occlusion and bounce light in it.
Three ways to turn that into the object's per-vertex value ``u_v``, with exit radiance
``B_v = albedo_v * u_v`` (the bundle convention, docs/conventions.md: ``u_v = T_v . l``; under
unoccluded constant radiance L a convex object gets ``u_v = L``):

``"vertex"``
    Every vertex samples the grid at its own world position and takes the irradiance for its
    world normal, ``u_v = E(p_v, n_v) / pi`` (the clamped cosine convolved with L(p_v),
    Funk-Hecke).  It follows the lighting's variation across the object (half in a shadow, half
    out) but knows nothing of the object's own occlusion: a concave object is lit inside as if it
    were convex.

``"centre"``
    Sloan, Kautz and Snyder 2002, section 7: the object is baked **alone** with prtkit's ordinary
    diffuse bake (``prtkit bake spot.obj -o spot.prt``), so its transfer ``T_v (C, n2)`` (object
    frame) keeps its self-shadowing (and self-interreflection if baked with bounces).  The grid is
    sampled once, at the object's centre c; the SH is rotated into the object's frame and goes
    through the transfer::

        L_obj = D(R^T) L(c)        u_v[ch] = T_v[ch, :k2] . L_obj[:k2, ch]

    with ``k = min(m, n)`` bands (``D`` is :func:`prtkit.sh.rotation`: a world direction ``R u``
    is the object-frame direction u, so ``L_obj(u) = L(c, R u)``; bands above k of the lighting
    are zero, so truncating T to k bands loses nothing of a band-limited L).  Right when the
    lighting varies little across the object (the object small against the probe spacing and the
    scene's shadow edges), and the only one of the three that darkens an object's own creases.

``"vertex_transfer"``
    Both: every vertex samples the grid at its own position and applies its own self-transfer,
    ``u_v = T_v . D(R^T) L(p_v)`` (one rotation for the whole object, folded into the transfer:
    ``(T_v D) . L(p_v)``).  It follows the scene's lighting gradient *and* keeps self-shadowing.
    The probes were baked without the object, so nothing is occluded twice; what it still
    misses is that a ray leaving p_v meets the scene's light somewhere along the ray, not at
    p_v itself (and, like the others, the object's own shadow on the scene it sees).

The lighting field is anything with ``order_out``, ``sample(points) -> (N, m2, 3)``,
``irradiance(points, normals) -> (N, 3)`` and ``sample_dot(points, vectors (N, C, k2)) -> (N, 3)``
(the per-vertex methods' one compiled pass, :func:`light_object`): a :class:`~prtkit.relight.probes.ProbeLighting`, or
:class:`DistantLighting` (no scene: the same SH everywhere).  docs/objects.md measures the three
against a bake of object and scene together.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

import numpy as np

from .. import sh
from ..errors import BundleKindError, InputError

__all__ = ["METHODS", "DynamicObject", "Placement", "DistantLighting", "load_object", "light_object",
           "light_object_reference", "yaw_rotation"]

#: Ways to light a dynamic object from the grid (module docstring).
METHODS = ("vertex", "centre", "vertex_transfer")

#: File suffixes read as a bundle of the object baked alone (its self-transfer); others are meshes.
BUNDLE_SUFFIXES = (".prt",)


def yaw_rotation(yaw_degrees: float) -> np.ndarray:
    """(3, 3) rotation about +Y by ``yaw_degrees`` (right-handed: +Z turns toward +X)."""
    a = math.radians(float(yaw_degrees))
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


@dataclass(frozen=True)
class Placement:
    """Where a dynamic object is: ``x_world = rotation @ x_object + position``.

    Attributes
    ----------
    position : (3,) float64, world units
    rotation : (3, 3) float64, a proper rotation (orthonormal, det +1)
    """

    position: np.ndarray = field(default_factory=lambda: np.zeros(3))
    rotation: np.ndarray = field(default_factory=lambda: np.eye(3))

    def __post_init__(self):
        t = np.asarray(self.position, dtype=np.float64).reshape(-1)
        if t.shape != (3,) or not np.all(np.isfinite(t)):
            raise InputError(f"placement position must be 3 finite numbers (x, y, z), got {self.position!r}")
        R = sh.check_rotation(self.rotation, "placement rotation")
        object.__setattr__(self, "position", t)
        object.__setattr__(self, "rotation", np.asarray(R, dtype=np.float64))

    @classmethod
    def at(cls, x: float, y: float, z: float, yaw: float = 0.0) -> "Placement":
        """Placement at ``(x, y, z)`` turned by ``yaw`` degrees about +Y."""
        return cls(np.array([x, y, z], dtype=np.float64), yaw_rotation(yaw))

    def points(self, p) -> np.ndarray:
        """World positions ``(N, 3)`` float64 of object-frame points ``p (N, 3)``."""
        return np.asarray(p, dtype=np.float64) @ self.rotation.T + self.position

    def directions(self, d) -> np.ndarray:
        """World directions ``(N, 3)`` float64 of object-frame directions ``d (N, 3)``."""
        return np.asarray(d, dtype=np.float64) @ self.rotation.T


@dataclass
class DynamicObject:
    """A mesh in its own frame, with its materials and (optionally) its self-transfer.

    Attributes
    ----------
    positions : (V, 3) float64, object frame
    normals : (V, 3) float64, unit, object frame
    faces : (F, 3) int64, counter-clockwise seen from the front
    table : prtkit.mesh.materials.MaterialTable, materials per face (albedo kernels)
    uvs : (V, 2) float64 or None; colors : (V, 3) float64 linear or None
    transfer : (V, C, n2) float64 or None
        Diffuse self-transfer in the object frame (``B_v = albedo_v * T_v . l_obj``), from a bake of
        the object alone; None for a plain mesh (method ``"vertex"`` only).
    name : str
    """

    positions: np.ndarray
    normals: np.ndarray
    faces: np.ndarray
    table: object
    uvs: np.ndarray | None = None
    colors: np.ndarray | None = None
    transfer: np.ndarray | None = None
    name: str = "<object>"
    #: derived values kept per object (truncated transfers by size, the centre)
    _truncated: dict = field(default_factory=dict, repr=False, compare=False)

    @classmethod
    def from_mesh(cls, mesh, name: str | None = None) -> "DynamicObject":
        """From a mesh file, a trimesh or a :class:`prtkit.mesh.load.Mesh` (no self-transfer)."""
        from ..mesh.load import load_mesh

        m = load_mesh(mesh, what="dynamic object")
        return cls(np.asarray(m.positions, np.float64), np.asarray(m.normals, np.float64),
                   np.asarray(m.faces, np.int64), m.material_table(), m.uvs, m.colors, None,
                   name or str(m.source))

    @classmethod
    def from_bundle(cls, bundle, name: str | None = None) -> "DynamicObject":
        """From a diffuse SH **vertex** bundle of the object baked alone: its transfer is the
        self-transfer (raw, or reconstructed from its compression)."""
        if bundle.kind != "diffuse" or not bundle.lighting_basis.is_sh or bundle.layout != "vertex":
            raise BundleKindError(f"dynamic object '{name or 'bundle'}': needs a diffuse SH per-vertex bake of the "
                                  f"object alone (prtkit bake OBJECT -o object.prt); this one is {bundle.kind} "
                                  f"{bundle.basis} {bundle.layout}")
        T = bundle.transfer if bundle.transfer is not None else bundle.reconstruct()
        table, colors = bundle.material_table()
        return cls(np.asarray(bundle.positions, np.float64), np.asarray(bundle.normals, np.float64),
                   np.asarray(bundle.faces, np.int64), table, None if bundle.uvs is None else
                   np.asarray(bundle.uvs, np.float64), colors, np.asarray(T, np.float64), name or "<bundle>")

    @property
    def n_vertices(self) -> int:
        return int(self.positions.shape[0])

    @property
    def order(self) -> int | None:
        """SH order of the self-transfer (None without one)."""
        return None if self.transfer is None else int(round(math.sqrt(self.transfer.shape[-1])))

    @property
    def centre(self) -> np.ndarray:
        """(3,) float64 object-frame centre: the middle of the bounding box (kept)."""
        if "centre" not in self._truncated:
            self._truncated["centre"] = 0.5 * (self.positions.min(0) + self.positions.max(0))
        return self._truncated["centre"]

    def truncated_transfer(self, k2: int) -> np.ndarray:
        """The self-transfer's first ``k2`` coefficients, ``(V, C, k2)`` float64 contiguous (kept)."""
        if k2 not in self._truncated:
            self._truncated[k2] = np.ascontiguousarray(self.transfer[:, :, :k2], dtype=np.float64)
        return self._truncated[k2]

    def albedo(self) -> np.ndarray:
        """(V, 3) float64 per-vertex albedo (the vertex's material at its UV, times its colour)."""
        from ..mesh.materials import albedo_at_vertices

        return albedo_at_vertices(self.table, self.faces, self.uvs, self.colors, self.n_vertices)


def load_object(path) -> DynamicObject:
    """Read a dynamic object: a ``.prt`` bundle of the object baked alone (self-transfer), or a
    mesh file (OBJ, glTF/GLB, PLY, STL, OFF).  Bad files raise a one-line InputError."""
    from ..fileio import check_input_file

    check_input_file(path, "dynamic object")
    p = Path(os.fspath(path))
    if p.suffix.lower() in BUNDLE_SUFFIXES:
        from ..bundle import load

        return DynamicObject.from_bundle(load(p), name=p.name)
    return DynamicObject.from_mesh(p, name=p.name)


class DistantLighting:
    """Distant lighting with no scene around: the same incident SH ``coeffs (m2, 3)`` at every
    point (the lighting field of an object in open sky; also the exact oracle of the tests)."""

    def __init__(self, coeffs):
        c = np.asarray(getattr(coeffs, "coeffs", coeffs), dtype=np.float64)
        if c.ndim != 2 or c.shape[1] != 3 or not np.all(np.isfinite(c)):
            raise InputError(f"lighting must be finite (n2, 3) SH coefficients, got shape {c.shape}")
        self.order_out = sh.order_of(c.shape[0])
        self.coeffs = c

    def sample(self, points) -> np.ndarray:
        """``(N, m2, 3)``: the same coefficients at every point ``(N, 3)``."""
        n = np.asarray(points).reshape(-1, 3).shape[0]
        return np.broadcast_to(self.coeffs, (n,) + self.coeffs.shape).copy()

    def irradiance(self, points, normals) -> np.ndarray:
        """``(N, 3)`` irradiance ``integral L(w) max(0, n . w) dw`` for unit ``normals (N, 3)``."""
        ec = sh.convolve(self.coeffs, sh.clamped_cosine_zh(self.order_out), axis=0)
        return sh.basis(self.order_out, np.asarray(normals, dtype=np.float64)) @ ec

    def sample_dot(self, points, vectors) -> np.ndarray:
        """``out[p, c] = sum_i vectors[p, c, i] L[i, c]``, ``(N, 3)``, for ``vectors (N, C, k2)``
        (C = 1 or 3, k2 <= m2), as :meth:`prtkit.relight.probes.ProbeLighting.sample_dot`."""
        v = np.asarray(vectors, dtype=np.float64)
        v = v[:, np.minimum(np.arange(3), v.shape[1] - 1)]
        return np.einsum("pci,ic->pc", v, self.coeffs[:v.shape[2]])


def _check_method(obj: DynamicObject, method: str) -> str:
    if method == "auto":
        return "vertex" if obj.transfer is None else "centre"
    if method not in METHODS:
        raise InputError(f"unknown object lighting method {method!r}; choose auto or one of {', '.join(METHODS)}")
    if method != "vertex" and obj.transfer is None:
        raise InputError(f"dynamic object '{obj.name}': method {method!r} needs the object's own transfer; bake it "
                         "alone (prtkit bake OBJECT -o object.prt) and place the .prt, or use method 'vertex'")
    return method


def _through_transfer(obj: DynamicObject, placement: Placement, L_world: np.ndarray) -> np.ndarray:
    """``T_v . D(R^T) L`` per vertex and channel: ``L_world (m2, 3)`` or ``(V, m2, 3)`` -> ``(V, 3)``."""
    k = min(sh.order_of(L_world.shape[-2]), obj.order)
    k2 = k * k
    D = sh.rotation(k, placement.rotation.T)                 # world -> object frame
    T = obj.truncated_transfer(k2)                           # (V, C, k2), C = 1 or 3
    if L_world.ndim == 2:
        L_obj = D @ L_world[:k2]                             # (k2, 3)
        if T.shape[1] == 1:
            return T[:, 0] @ L_obj                           # one (V, k2) x (k2, 3) product
        return np.einsum("vci,ic->vc", T, L_obj)
    # T_v . (D L_v) = (T_v D) . L_v: the rotation folds into the transfer (one (V, k2) x (k2, k2)
    # product), then one dot product per vertex and channel with its world-frame SH
    if T.shape[1] == 1:
        return np.einsum("vi,vic->vc", T[:, 0] @ D, L_world[:, :k2])
    return np.einsum("vcj,vjc->vc", T @ D, L_world[:, :k2])


def light_object(obj: DynamicObject, placement: Placement, lighting, method: str = "auto") -> np.ndarray:
    """Per-vertex transferred radiance of a placed object, ``(V, 3)`` float64, before albedo.

    Parameters
    ----------
    obj : DynamicObject
    placement : Placement
    lighting : ProbeLighting or DistantLighting
        The relit field (anything with ``order_out``, ``sample`` and ``sample_dot``, module docstring).
    method : {"auto", "vertex", "centre", "vertex_transfer"}
        ``"auto"``: ``"centre"`` when the object has a self-transfer, else ``"vertex"``.

    Returns
    -------
    (V, 3) float64
        ``u_v`` with exit radiance ``albedo_v * u_v`` (linear, the lighting's unit); unoccluded
        constant radiance L gives L on a convex object.
    """
    method = _check_method(obj, method)
    if method == "centre":
        L = lighting.sample(placement.points(obj.centre[None]))[0]
        return _through_transfer(obj, placement, L)
    # the per-vertex methods: one compiled pass over the vertices (``sample_dot``) samples the
    # grid's 8 corners and dots them with each vertex's own vector, never forming (V, m2, 3)
    return lighting.sample_dot(*vertex_inputs(obj, placement, lighting, method))


@lru_cache(maxsize=None)
def _cosine_factors(order: int) -> np.ndarray:
    """``(order**2,)`` float64, read-only: the clamped cosine's Funk-Hecke factor over pi for each
    coefficient (``y(n) . (factors * L) = E(n) / pi``)."""
    f = sh.convolve(np.ones(order * order), sh.clamped_cosine_zh(order), axis=0) / math.pi
    f.flags.writeable = False
    return f


def vertex_inputs(obj: DynamicObject, placement: Placement, lighting, method: str) -> tuple[np.ndarray, np.ndarray]:
    """What the per-vertex methods hand ``lighting.sample_dot``: the world positions ``(V, 3)``
    and each vertex's vector ``(V, C, k2)``, both float64 (:func:`vertex_inputs_reference` says
    what they are).  Compiled (:mod:`prtkit.relight.dynamic_object_kernels`: positions and, for
    ``"vertex"``, the basis at the world normals in one pass, each vertex alone); the same values
    as the numpy reference to round-off (tested).  ``"vertex_transfer"`` keeps its one BLAS
    product ``T D`` (already a single pass over the transfer)."""
    from . import dynamic_object_kernels as _k

    p = np.ascontiguousarray(obj.positions, dtype=np.float64)
    R, t = placement.rotation, placement.position
    points = np.empty((len(p), 3))
    if method != "vertex":
        _k.world_points(p, R, t, points)
        return points, _transfer_vectors(obj, placement, lighting.order_out)
    m = lighting.order_out
    vectors = np.empty((len(p), 1, m * m))
    tables = tuple(np.ascontiguousarray(a, np.float64) for a in sh.recurrence_tables(m))
    _k.vertex_inputs(p, np.ascontiguousarray(obj.normals, dtype=np.float64), R, t, m, _cosine_factors(m), tables,
                     points, vectors)
    return points, vectors


def vertex_inputs_reference(obj: DynamicObject, placement: Placement, lighting, method: str):
    """:func:`vertex_inputs` in numpy (the tested reference): ``placement.points(positions)``
    ``(V, 3)`` and what each vertex dots with its incident SH ``L(p_v)`` (world frame),
    ``(V, C, k2)`` float64.

    ``"vertex"``: ``y(n_v) * A / pi`` (C = 1), the basis at the world normal times the clamped
    cosine's Funk-Hecke factors per coefficient, so that ``vector . L = E(p_v, n_v) / pi``.
    ``"vertex_transfer"``: ``T_v D(R^T)`` (C as the transfer), the rotation folded into the
    self-transfer as in :func:`_through_transfer`."""
    points = placement.points(obj.positions)
    m = lighting.order_out
    if method == "vertex":
        y = sh.basis_unchecked(m, placement.directions(obj.normals))                         # (V, m2)
        return points, (y * _cosine_factors(m))[:, None, :]
    return points, _transfer_vectors(obj, placement, m)


def _transfer_vectors(obj: DynamicObject, placement: Placement, m: int) -> np.ndarray:
    """``T_v D(R^T)`` per vertex, ``(V, C, k2)`` float64, ``k = min(m, object order)``: the
    rotation folded into the self-transfer (one ``(V C, k2) x (k2, k2)`` product)."""
    k = min(m, obj.order)
    T = obj.truncated_transfer(k * k)                                                        # (V, C, k2)
    V, C, k2 = T.shape
    return (T.reshape(V * C, k2) @ sh.rotation(k, placement.rotation.T)).reshape(V, C, k2)


def light_object_reference(obj: DynamicObject, placement: Placement, lighting, method: str = "auto") -> np.ndarray:
    """:func:`light_object` by the sampled SH: ``lighting.irradiance`` per vertex for
    ``"vertex"``, ``lighting.sample`` per vertex (``(V, m2, 3)``) through the transfer for
    ``"vertex_transfer"`` (the tested reference of the compiled per-vertex pass)."""
    method = _check_method(obj, method)
    if method == "vertex":
        p = placement.points(obj.positions)
        return lighting.irradiance(p, placement.directions(obj.normals)) / math.pi
    if method == "centre":
        return light_object(obj, placement, lighting, method)
    return _through_transfer(obj, placement, lighting.sample(placement.points(obj.positions)))
