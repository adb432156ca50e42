"""Occlusion rays that skip alpha holes inside Embree's traversal: an Embree 4 occlusion filter.

Embree's own answer to cut-out geometry is a **filter function**: a C callback the traversal calls
for every candidate hit on a geometry, which may reject the hit (``valid[i] = 0``) so that the
traversal goes on as if the triangle were not there (Embree 4 API, ``rtcSetGeometryOccludedFilterFunction``
and ``RTCFilterFunctionNArguments``).  embreex, the binding the rest of the bake uses, does not expose
it, but it ships the real Embree 4 shared library (``embreex.libs/libembree4-*.so.4``); this module
binds the dozen C functions it needs with :mod:`ctypes` and writes the callback as a numba
``@cfunc``, so one occlusion query per ray answers "is anything solid in the way":

* the scene holds two triangle geometries, the **solid** faces (no filter: their first hit ends
  the query) and the **cut-out** faces (MASK / BLEND materials, :func:`prtkit.mesh.alpha.cutout_faces`)
  carrying the filter;
* the filter interpolates the hit's base-colour UV from Embree's barycentrics ``(1-u-v, u, v)``,
  reads the coverage ``alpha`` exactly as :func:`prtkit.mesh.alpha.holes_at_faces` does (same
  bilinear lookup, same float64 arithmetic) and rejects the hit where the ray passes: MASK where
  ``alpha < cutoff``, BLEND where ``xi >= alpha``;
* the loop over rays is compiled (numba, ``nogil``) and calls ``rtcOccluded1`` through its address,
  so threads can share a batch (:meth:`FilteredScene.occluded` ``threads``).

The filter reads its data through the geometry's user pointer: one int64 array of addresses and
sizes (:data:`_CTX_FIELDS`), kept alive with the arrays it points to by :class:`FilteredScene`.

Same answers as the re-trace route (:func:`prtkit.baking.alpha.occluded_retrace`).  A MASK decision
depends only on the hit point, so both routes block the same rays (the rays are those of embreex's
``run``: tnear 0, tfar :data:`T_FAR`, in a robust scene); the re-trace route takes a ray as blocked
after :data:`MAX_LAYERS` holes, and the filter counts the holes it rejects per ray and keeps the hit
that exceeds the count, so even that guard agrees.  One difference, where the filter is right: the
re-trace route restarts a ray a small distance past each hole and so misses a solid cut-out hit
closer than that behind it (two crossing cards); the filter sees every hit.  A BLEND decision needs a random
number per (ray, surface crossed); Embree calls filters in no defined order along the ray, so the
number is hashed from ``(seed, ray id, face id)`` (:func:`blend_uniform`) - not from the crossing's
rank along the ray - and both routes use that hash for occlusion rays.

Struct layouts (Embree 4 headers, ``rtcore_ray.h`` / ``rtcore_geometry.h``; 64-bit):

* ``RTCRay`` (16-byte aligned, 48 bytes): org_x, org_y, org_z, tnear, dir_x, dir_y, dir_z, time,
  tfar (float32), mask, id, flags (uint32).  After ``rtcOccluded1``, ``tfar = -inf`` when occluded.
* ``RTCFilterFunctionNArguments``: ``int* valid`` @0, ``void* geometryUserPtr`` @8,
  ``RTCRayQueryContext* context`` @16, ``RTCRayN* ray`` @24, ``RTCHitN* hit`` @32, ``unsigned N`` @40.
* ``RTCRayN`` / ``RTCHitN`` are structure-of-arrays of N lanes: field k of lane i at 4-byte word
  ``k * N + i``; the ray's ``id`` is word 10, the hit's ``u``, ``v``, ``primID`` words 3, 4, 5.

If the library cannot be loaded or a call fails, :func:`filtered_scene` returns None and says why
once (:func:`unavailable_reason`); the bake then re-traces.
"""

from __future__ import annotations

import ctypes
import glob
import logging
import os
import threading

import numba
import numpy as np
from llvmlite import ir
from numba import types
from numba.extending import intrinsic

from ..mesh.alpha import _plane_sample

log = logging.getLogger(__name__)

#: Holes one ray may pass before the next cut-out hit is taken as blocking (the re-trace route's
#: guard, :data:`prtkit.baking.alpha.MAX_LAYERS`, which imports it from here).
MAX_LAYERS = 64

# Embree 4 enums (rtcore_common.h, rtcore_buffer.h, rtcore_geometry.h).
_GEOMETRY_TYPE_TRIANGLE = 0
_BUFFER_TYPE_INDEX = 0
_BUFFER_TYPE_VERTEX = 1
_FORMAT_UINT3 = 0x5003
_FORMAT_FLOAT3 = 0x9003
#: RTC_SCENE_FLAG_ROBUST (rtcore_scene.h): no traversal shortcuts that can miss a hit at the ray's
#: origin or on an edge - the flag embreex's ``EmbreeScene`` sets, so both see the same hits.
_SCENE_FLAG_ROBUST = 1 << 2
#: The ray's far end, as embreex's ``run`` sets it.
T_FAR = 1e37

#: Slots of the filter's context array (int64): addresses of arrays and scalars.
_CTX_FIELDS = ("faces", "uvs", "n_uvs", "face_material", "cut_ids", "mode", "cutoff", "factor", "plane", "wrap",
               "texels", "offsets", "shapes", "n_faces", "n_materials", "n_planes", "n_texels",
               "ids", "counts", "n_rays", "seed", "n_cut")
_C = {k: i for i, k in enumerate(_CTX_FIELDS)}
# the same slots as module constants (numba reads global ints as compile-time constants)
(_K_FACES, _K_UVS, _K_N_UVS, _K_FACE_MATERIAL, _K_CUT_IDS, _K_MODE, _K_CUTOFF, _K_FACTOR, _K_PLANE, _K_WRAP,
 _K_TEXELS, _K_OFFSETS, _K_SHAPES, _K_N_FACES, _K_N_MATERIALS, _K_N_PLANES, _K_N_TEXELS, _K_IDS, _K_COUNTS,
 _K_N_RAYS, _K_SEED, _K_N_CUT) = range(len(_CTX_FIELDS))

_LIB = None
_LIB_PID = None            # the process that created _LIB's device (a forked worker makes its own)
_LIB_ERROR: str | None = None
_LIB_LOCK = threading.Lock()
#: Override for tests: a path to load instead of embreex's bundled library.
LIBRARY_PATH: str | None = None


# ----------------------------------------------------------------------------------------------
# numba glue: integer addresses to pointers, and a call through a C function pointer

@intrinsic
def _voidptr(typingctx, addr):
    """An integer address as a ``void*`` (for :func:`numba.carray`)."""
    def codegen(context, builder, signature, args):
        return builder.inttoptr(args[0], ir.IntType(8).as_pointer())
    return types.voidptr(addr), codegen


@intrinsic
def _call3(typingctx, fn, a, b):
    """Call ``void fn(void* a, void* b, void* NULL)`` at address ``fn`` (``rtcOccluded1(scene, ray, NULL)``)."""
    def codegen(context, builder, signature, args):
        p8 = ir.IntType(8).as_pointer()
        fnty = ir.FunctionType(ir.VoidType(), [p8, p8, p8])
        f = builder.inttoptr(args[0], fnty.as_pointer())
        builder.call(f, [builder.inttoptr(args[1], p8), builder.inttoptr(args[2], p8), ir.Constant(p8, None)])
        return context.get_dummy_value()
    return types.void(fn, a, b), codegen


# ----------------------------------------------------------------------------------------------
# the random number of a BLEND crossing

@numba.njit(cache=True, inline="always")
def _splitmix(z):
    """splitmix64 finaliser of a uint64 (Steele, Lea & Flood 2014)."""
    z = z + np.uint64(0x9E3779B97F4A7C15)
    z = (z ^ (z >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
    z = (z ^ (z >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
    return z ^ (z >> np.uint64(31))


@numba.njit(cache=True, inline="always")
def _blend_xi(seed, ray_id, face):
    """Uniform [0, 1) of one ray crossing one face: ``splitmix(splitmix(seed, id) + face)``."""
    z = _splitmix(np.uint64(ray_id) + np.uint64(seed & 0xFFFFFFFF) * np.uint64(0x9E3779B97F4A7C15))
    z = _splitmix(z + np.uint64(face))
    return np.float64(z >> np.uint64(11)) * (1.0 / 9007199254740992.0)


@numba.njit(cache=True)
def _blend_uniform_kernel(seed, ids, faces, out):
    for i in range(ids.shape[0]):
        out[i] = _blend_xi(seed, ids[i], faces[i])


def blend_uniform(seed: int, ids: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """(N,) float64 uniform in [0, 1): the random number of ray ``ids[i]`` (uint64) crossing face
    ``faces[i]`` (scene face index), independent of the order of the crossings along the ray."""
    ids = np.ascontiguousarray(ids, dtype=np.uint64)
    out = np.empty(ids.shape[0], dtype=np.float64)
    _blend_uniform_kernel(np.int64(seed), ids, np.ascontiguousarray(faces, dtype=np.int64), out)
    return out


# ----------------------------------------------------------------------------------------------
# the filter callback (C ABI: void (const RTCFilterFunctionNArguments*))

@numba.njit(cache=True, inline="always")
def _arr(ctx, k, n, dtype):
    return numba.carray(_voidptr(ctx[k]), n, dtype)


def _occlusion_filter(args_ptr):
    """The ``RTCFilterFunctionN`` of the cut-out geometry (compiled by :func:`_filter_address`):
    rejects each hit that lands on a hole (``valid[i] = 0``), counting the holes of each ray."""
    args = numba.carray(args_ptr, 6, np.int64)
    N = args[5] & 0xFFFFFFFF
    valid = numba.carray(_voidptr(args[0]), N, np.int32)
    ctx = numba.carray(_voidptr(args[1]), len(_CTX_FIELDS), np.int64)
    ray_w = numba.carray(_voidptr(args[3]), 12 * N, np.uint32)
    hit_f = numba.carray(_voidptr(args[4]), 6 * N, np.float32)
    hit_w = numba.carray(_voidptr(args[4]), 6 * N, np.uint32)
    nF = ctx[_K_N_FACES]
    nM = ctx[_K_N_MATERIALS]
    nP = ctx[_K_N_PLANES]
    n_uv = ctx[_K_N_UVS]
    n_rays = ctx[_K_N_RAYS]
    faces = _arr(ctx, _K_FACES, (nF, 3), np.int64)
    uvs = _arr(ctx, _K_UVS, (n_uv, 2), np.float64)
    face_material = _arr(ctx, _K_FACE_MATERIAL, nF, np.int64)
    cut_ids = _arr(ctx, _K_CUT_IDS, ctx[_K_N_CUT], np.int64)
    mode = _arr(ctx, _K_MODE, nM, np.int64)
    cutoff = _arr(ctx, _K_CUTOFF, nM, np.float64)
    factor = _arr(ctx, _K_FACTOR, nM, np.float64)
    plane = _arr(ctx, _K_PLANE, nM, np.int64)
    wrap = _arr(ctx, _K_WRAP, (nM, 2), np.int64)
    texels = _arr(ctx, _K_TEXELS, ctx[_K_N_TEXELS], np.uint8)
    offsets = _arr(ctx, _K_OFFSETS, nP, np.int64)
    shapes = _arr(ctx, _K_SHAPES, (nP, 2), np.int64)
    ids = _arr(ctx, _K_IDS, n_rays, np.uint64)
    counts = _arr(ctx, _K_COUNTS, n_rays, np.int32)
    seed = ctx[_K_SEED]
    for i in range(N):
        if valid[i] == 0:
            continue
        r = np.int64(ray_w[10 * N + i])              # the ray's index in the batch (RTCRay.id)
        f = cut_ids[np.int64(hit_w[5 * N + i])]      # primID of the cut-out geometry -> scene face
        m = face_material[f]
        md = mode[m]
        if md == 0:
            continue
        bu = np.float64(hit_f[3 * N + i])
        bv = np.float64(hit_f[4 * N + i])
        a = factor[m]
        t = plane[m]
        if t >= 0 and n_uv > 0:                      # the same arithmetic as mesh.alpha._face_holes_kernel
            w0 = 1.0 - bu - bv
            i0, i1, i2 = faces[f, 0], faces[f, 1], faces[f, 2]
            u = w0 * uvs[i0, 0] + bu * uvs[i1, 0] + bv * uvs[i2, 0]
            v = w0 * uvs[i0, 1] + bu * uvs[i1, 1] + bv * uvs[i2, 1]
            a *= _plane_sample(t, m, u, v, wrap, texels, offsets, shapes)
        elif t >= 0:
            a *= _plane_sample(t, m, 0.0, 0.0, wrap, texels, offsets, shapes)
        if md == 1:
            hole = a < cutoff[m]
        else:
            hole = _blend_xi(seed, ids[r], f) >= a
        if hole:
            counts[r] += 1
            if counts[r] <= MAX_LAYERS:              # past the guard the hole blocks (as re-tracing)
                valid[i] = 0


_FILTER_CFUNC = None


def _filter_address() -> int:
    """The C address of :func:`_occlusion_filter`, compiled on first use (numba's on-disk cache
    makes that a load after the first run; not at import, so ``import prtkit`` stays cheap)."""
    global _FILTER_CFUNC
    if _FILTER_CFUNC is None:
        _FILTER_CFUNC = numba.cfunc(types.void(types.voidptr), cache=True, nopython=True)(_occlusion_filter)
    return _FILTER_CFUNC.address


# ----------------------------------------------------------------------------------------------
# the ray loop

@numba.njit(cache=True, nogil=True)
def _occlude_range(fn, scene, o, w, lo, hi, out):
    """``out[i] = -1`` if ray i (lo <= i < hi) reaches infinity unblocked, else 0; one
    ``rtcOccluded1`` per ray (tnear 0, tfar :data:`T_FAR`, mask all, id = i), as embreex traces."""
    buf = np.empty(16, dtype=np.uint32)               # an RTCRay, 16-byte aligned inside buf
    shift = ((16 - (buf.ctypes.data & 15)) & 15) // 4
    ray = buf[shift:shift + 12]
    rf = ray.view(np.float32)
    addr = ray.ctypes.data
    for i in range(lo, hi):
        rf[0] = o[i, 0]
        rf[1] = o[i, 1]
        rf[2] = o[i, 2]
        rf[3] = 0.0
        rf[4] = w[i, 0]
        rf[5] = w[i, 1]
        rf[6] = w[i, 2]
        rf[7] = 0.0
        rf[8] = T_FAR
        ray[9] = np.uint32(0xFFFFFFFF)
        ray[10] = np.uint32(i)
        ray[11] = np.uint32(0)
        _call3(fn, scene, addr)
        out[i] = 0 if rf[8] < 0 else -1


# ----------------------------------------------------------------------------------------------
# the library

def _bind(lib):
    vp, u32, sz = ctypes.c_void_p, ctypes.c_uint, ctypes.c_size_t
    sig = {
        "rtcNewDevice": (vp, [ctypes.c_char_p]),
        "rtcReleaseDevice": (None, [vp]),
        "rtcGetDeviceError": (ctypes.c_int, [vp]),
        "rtcNewScene": (vp, [vp]),
        "rtcCommitScene": (None, [vp]),
        "rtcSetSceneFlags": (None, [vp, ctypes.c_int]),
        "rtcReleaseScene": (None, [vp]),
        "rtcNewGeometry": (vp, [vp, ctypes.c_int]),
        "rtcSetNewGeometryBuffer": (vp, [vp, ctypes.c_int, u32, ctypes.c_int, sz, sz]),
        "rtcSetGeometryOccludedFilterFunction": (None, [vp, vp]),
        "rtcSetGeometryUserData": (None, [vp, vp]),
        "rtcCommitGeometry": (None, [vp]),
        "rtcAttachGeometry": (u32, [vp, vp]),
        "rtcReleaseGeometry": (None, [vp]),
        "rtcOccluded1": (None, [vp, vp, vp]),
    }
    for name, (res, argt) in sig.items():
        f = getattr(lib, name)
        f.restype, f.argtypes = res, argt
    return lib


def library_path() -> str | None:
    """The Embree 4 shared library shipped with embreex (or :data:`LIBRARY_PATH`), None if absent."""
    if LIBRARY_PATH is not None:
        return LIBRARY_PATH
    try:
        import embreex
    except ImportError:
        return None
    base = os.path.dirname(os.path.dirname(os.path.abspath(embreex.__file__)))
    hits = sorted(glob.glob(os.path.join(base, "embreex.libs", "libembree4*.so*")) +
                  glob.glob(os.path.join(os.path.dirname(embreex.__file__), "libembree4*.so*")))
    return hits[0] if hits else None


def _library():
    """``(ctypes library, device)`` loaded once per process, or None (reason in :func:`unavailable_reason`)."""
    global _LIB, _LIB_ERROR, _LIB_PID
    with _LIB_LOCK:
        if _LIB is not None and _LIB_PID != os.getpid():
            # a forked worker (the bake's pool): the parent's device and its builder threads did
            # not come along; the library did, so only the device is made again
            lib = _LIB[0]
            dev = lib.rtcNewDevice(None)
            _LIB, _LIB_PID = ((lib, dev), os.getpid()) if dev else (None, os.getpid())
            if not dev:
                _LIB_ERROR = "rtcNewDevice failed in a worker process"
                log.warning("alpha: Embree occlusion filter unavailable (%s); re-tracing through holes instead",
                            _LIB_ERROR)
        if _LIB is not None or _LIB_ERROR is not None:
            return _LIB
        path = library_path()
        try:
            if path is None:
                raise OSError("no libembree4 shared library next to embreex")
            lib = _bind(ctypes.CDLL(path))
            dev = lib.rtcNewDevice(None)
            if not dev:
                raise OSError("rtcNewDevice failed")
            _LIB, _LIB_PID = (lib, dev), os.getpid()
        except (OSError, AttributeError) as exc:
            _LIB_ERROR = f"{path}: {exc}"
            log.warning("alpha: Embree occlusion filter unavailable (%s); re-tracing through holes instead",
                        _LIB_ERROR)
        return _LIB


def unavailable_reason() -> str | None:
    """Why the filter route cannot be used in this process (None if it can, or was not tried)."""
    return _LIB_ERROR


def _reset_for_tests():
    """Forget the loaded library (tests of the fallback)."""
    global _LIB, _LIB_ERROR
    with _LIB_LOCK:
        _LIB, _LIB_ERROR = None, None


class FilteredScene:
    """An Embree 4 scene of a bake's faces whose cut-out faces reject the holes in the traversal.

    positions (V, 3) float64; faces (F, 3) int64; cut (F,) bool: the cut-out faces (they get the
    filter; the others form a plain solid geometry).  The geometry is all the scene keeps: the
    coverage (materials, UVs) is bound per :meth:`occluded` call, so one scene serves any material
    table over the same faces.  Not re-entrant: one :meth:`occluded` call at a time (its threads
    share the call's context).
    """

    def __init__(self, lib, device, positions, faces, cut):
        self._lib = lib
        self._lock = threading.Lock()
        self.scene = None
        self.ctx = np.zeros(len(_CTX_FIELDS), dtype=np.int64)     # the filter's user data
        self.faces = np.ascontiguousarray(faces, dtype=np.int64)
        self.cut_ids = np.flatnonzero(cut).astype(np.int64)
        self.scene = lib.rtcNewScene(device)
        if not self.scene:
            raise OSError("rtcNewScene failed")
        lib.rtcSetSceneFlags(self.scene, _SCENE_FLAG_ROBUST)
        pos = np.ascontiguousarray(positions, dtype=np.float32)
        for ids, filtered in ((np.flatnonzero(~np.asarray(cut, bool)), False), (self.cut_ids, True)):
            if ids.size:
                self._add(device, pos, self.faces[ids], filtered)
        lib.rtcCommitScene(self.scene)
        err = lib.rtcGetDeviceError(device)
        if err:
            raise OSError(f"Embree error {err} building the filtered scene")
        self._fn = ctypes.cast(lib.rtcOccluded1, ctypes.c_void_p).value

    def _add(self, device, pos, tri, filtered):
        lib = self._lib
        g = lib.rtcNewGeometry(device, _GEOMETRY_TYPE_TRIANGLE)
        if not g:
            raise OSError("rtcNewGeometry failed")
        # Embree-owned buffers (padded as Embree's 16-byte vertex loads need)
        vb = lib.rtcSetNewGeometryBuffer(g, _BUFFER_TYPE_VERTEX, 0, _FORMAT_FLOAT3, 12, pos.shape[0])
        ib = lib.rtcSetNewGeometryBuffer(g, _BUFFER_TYPE_INDEX, 0, _FORMAT_UINT3, 12, tri.shape[0])
        if not vb or not ib:
            raise OSError("rtcSetNewGeometryBuffer failed")
        ctypes.memmove(vb, pos.ctypes.data, pos.nbytes)
        t32 = np.ascontiguousarray(tri, dtype=np.uint32)
        ctypes.memmove(ib, t32.ctypes.data, t32.nbytes)
        if filtered:
            lib.rtcSetGeometryOccludedFilterFunction(g, _filter_address())
            lib.rtcSetGeometryUserData(g, self.ctx.ctypes.data)
        lib.rtcCommitGeometry(g)
        lib.rtcAttachGeometry(self.scene, g)
        lib.rtcReleaseGeometry(g)

    def _bind(self, materials, uvs, ids, counts, seed) -> dict:
        """Point the filter's context at this call's coverage and rays; returns the arrays it points to
        (the caller keeps them alive until the traversal is done)."""
        from ..mesh.alpha import alpha_table

        at = alpha_table(materials)
        uv = np.zeros((0, 2)) if uvs is None else np.ascontiguousarray(uvs, dtype=np.float64)
        keep = dict(faces=self.faces, uvs=uv, cut_ids=self.cut_ids, ids=ids, counts=counts,
                    face_material=np.ascontiguousarray(materials.face_material, dtype=np.int64),
                    mode=np.ascontiguousarray(at.mode, dtype=np.int64),
                    cutoff=np.ascontiguousarray(at.cutoff, dtype=np.float64),
                    factor=np.ascontiguousarray(at.factor, dtype=np.float64),
                    plane=np.ascontiguousarray(at.plane, dtype=np.int64),
                    wrap=np.ascontiguousarray(at.wrap, dtype=np.int64),
                    texels=np.ascontiguousarray(at.texels, dtype=np.uint8),
                    offsets=np.ascontiguousarray(at.offsets, dtype=np.int64),
                    shapes=np.ascontiguousarray(at.shapes, dtype=np.int64).reshape(-1, 2))
        c = self.ctx
        for k, v in keep.items():
            c[_C[k]] = v.ctypes.data if v.size else 0
        c[_C["n_uvs"]] = uv.shape[0]
        c[_C["n_faces"]] = self.faces.shape[0]
        c[_C["n_materials"]] = keep["mode"].shape[0]
        c[_C["n_planes"]] = keep["shapes"].shape[0]
        c[_C["n_texels"]] = keep["texels"].shape[0]
        c[_C["n_cut"]] = self.cut_ids.shape[0]
        c[_C["n_rays"]] = ids.shape[0]
        c[_C["seed"]] = int(seed) & 0xFFFFFFFF
        return keep

    def occluded(self, o: np.ndarray, w: np.ndarray, ids: np.ndarray, seed: int, materials, uvs,
                 threads: int = 1) -> np.ndarray:
        """(N,) int64: -1 where nothing solid is in the way, else 0 (embreex's ``OCCLUDED`` convention).

        o, w : (N, 3) float32 origins and unit directions; ids : (N,) uint64 global ray ids (BLEND's
        random numbers); materials : the :class:`~prtkit.mesh.materials.MaterialTable` of the faces;
        uvs : (V, 2) float64 base-colour UVs or None; threads : how many threads share the batch
        (contiguous blocks: the answer of each ray does not depend on it).
        """
        o = np.ascontiguousarray(o, dtype=np.float32)
        w = np.ascontiguousarray(w, dtype=np.float32)
        n = o.shape[0]
        if n >= 2 ** 32:
            raise ValueError("at most 2**32 - 1 rays per call (RTCRay.id is 32-bit)")
        ids = np.ascontiguousarray(ids, dtype=np.uint64)
        out = np.empty(n, dtype=np.int64)
        counts = np.zeros(n, dtype=np.int32)          # holes passed per ray (the MAX_LAYERS guard)
        with self._lock:
            keep = self._bind(materials, uvs, ids, counts, seed)
            threads = max(1, min(int(threads), n // 1024 + 1))
            if threads == 1:
                _occlude_range(self._fn, self.scene, o, w, 0, n, out)
            else:
                cuts = np.linspace(0, n, threads + 1).astype(np.int64)
                th = [threading.Thread(target=_occlude_range,
                                       args=(self._fn, self.scene, o, w, int(cuts[k]), int(cuts[k + 1]), out))
                      for k in range(threads)]
                for t in th:
                    t.start()
                for t in th:
                    t.join()
            self.ctx[:] = 0
            del keep
        return out

    def __del__(self):
        try:
            if self.scene:
                self._lib.rtcReleaseScene(self.scene)
        except Exception:      # interpreter shutdown: the library may be gone already
            pass


def filtered_scene(positions, faces, cut) -> FilteredScene | None:
    """A :class:`FilteredScene`, or None when Embree 4 cannot be loaded or built (logged once)."""
    global _LIB_ERROR
    got = _library()
    if got is None:
        return None
    lib, dev = got
    try:
        return FilteredScene(lib, dev, positions, faces, cut)
    except OSError as exc:
        with _LIB_LOCK:
            if _LIB_ERROR is None:
                _LIB_ERROR = str(exc)
                log.warning("alpha: Embree occlusion filter unavailable (%s); re-tracing through holes instead", exc)
        return None


__all__ = ["MAX_LAYERS", "FilteredScene", "blend_uniform", "filtered_scene", "library_path", "unavailable_reason"]
