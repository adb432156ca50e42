"""All-frequency PRT on one matrix: SH 5 / 10, global PCA, CPCA, Haar wavelets and H-matrices.

Run:  .venv/bin/python benchmarks/bench_allfreq.py [--quick] [--scene both|sphere|bunny]
      .venv/bin/python benchmarks/bench_allfreq.py --tables      # markdown tables from the JSON

Issue 16, "One comparison, on one matrix": rate-distortion of every method on the same cube-map
transfer matrix, for two scenes.

**Sphere over a floor** (``cubemap:16``): an icosphere of radius 0.5 centred at height 1 over a
4 x 4 floor grid (50 x 50 = 2,500 vertices, normal +Y), albedo 0.5, no bounces, lit by a dim
uniform sky (radiance 0.1) plus a sun disk of 3 degrees angular diameter at 50 degrees elevation
whose radiance gives an irradiance of 5 on a surface facing it.  The lighting is an equirect image
synthesised here (the sun's pixels carry their exact covered fraction, found by 16 x 16 sub-pixel
sampling and normalised so the image holds the disk's exact solid angle), projected with
``prtkit.envmap.project_cubemap_basis`` for the cube-map bundles and with ``prtkit.envmap.project``
(exact pixel solid angles) for the SH bundles.  Matrices: one ``prtkit.bake(basis="cubemap:16",
samples=4096)`` (768 upper-hemisphere texels, 5 - 6 stratified rays each) and SH order 5 and 10
bakes with the same samples and seed.  Ground truth: the floor's exit radiance by raw embreex
occlusion rays, ``B = albedo / pi * (L_sun * sum_sun V cos Omega_sun / K + pi * 0.1 * mean_sky V)``
with a deterministic sunflower quadrature of the sun's cap (uniform in solid angle, 1,024 points)
and a cosine-weighted sunflower hemisphere (4,096 points, Malley); its own quadrature error is
estimated by repeating it with a quarter of the points.  "Shadow region": floor points within 1.0
of the shadow's centre.

**Stanford bunny** (``cubemap:32``, 34,900 vertices, one channel, albedo 0.5, shadowed, no
bounces; ``--quick``: ``cubemap:8``): one ``prtkit.bake(basis="cubemap:32", samples=4096)`` (about
3,100 texels reach above a vertex's horizon, so each gets floor(4096 / H) = 1 stratified ray or 2).
The texel noise is measured, not assumed: a second bake with another seed gives the relative
Frobenius norm of the difference of the two matrices over sqrt(2), and the same for the exit
radiance under each lighting.  Two lightings, both evaluated on every compressed matrix:
(a) the sphere scene's sky-plus-3-degree-sun image; (b) ``rooitou_park_1k.hdr`` (CC0, a clear
sky with a real sun at 10.5 degrees elevation: 66 % of the map's power in its 590 brightest pixels).
SH on the bunny is the **same matrix with band-limited lighting**: ``T_sh = T Y`` with ``Y (6 N^2,
n^2)`` the SH basis at the texel centres (so ``T_sh l_sh = T (Y l_sh)``, the raw matrix applied to
the lighting's SH projection); the sphere scene checks this route against real SH bakes.  Ground
truth on a random subset of vertices (5,000; ``--quick``: 300), by raw embreex occlusion rays from
the bake's own origin offset (``p + eps n + eps max(0, n.w) w``, eps = 1e-4 of the bounding-box
diagonal): 4,096 cosine-weighted sunflower directions about each vertex normal for the sky (the
same rays serve both lightings: (a) radiance 0.1, (b) the map with its sun pixels removed, looked
up at the nearest pixel), plus (a) 1,024 sunflower points on the sun's cap or (b) the map's sun
as discrete directions with their exact solid angles: 4 x 4 sub-pixel directions in each pixel
above 1e-3 of the map's maximum (the disk), one at the centre of each pixel above 1e-4 (halo).  "Sun-shadow" vertices: those of the subset facing the sun whose sun
is at least partly blocked (visible fraction of the cosine-weighted sun below 0.999).

For each method and lighting: bytes (the stored transfer arrays: ``meta["compressed_bytes"]``
where the compressor writes it, else the sum of its arrays), relative RMS error of the exit
radiance (all vertices, all colour channels) against the raw cube-map product ``albedo * T @ l``
and against the ground truth, and the per-frame time (median of stable repeats, with the load
average; the machine is shared; each route with BLAS on all threads and on one, the faster
counted) side by side with the named baseline, the dense float32 product
of the raw matrix through numpy/OpenBLAS in the same process.  Frames: ``Bundle.exit_radiance`` for
SH (sphere), wavelet (sphere) and H-matrix bundles; the bunny's wavelet frames are the real-time path,
``Relighter(bundle, light_terms=...).frame`` (checked against ``Bundle.exit_radiance`` to 1e-5 of
the frame's largest value; the one-shot ``exit_radiance`` is timed once beside it as
``exit_radiance_once_ms``); the per-cluster route on the stored ``cpca_*`` arrays for
PCA / CPCA (checked equal to ``Bundle.exit_radiance``); ``T_sh @ l_sh`` (float32 numpy) for the
bunny's SH.  JSON: benchmarks/out/bench_allfreq.json; plots (benchmarks/out/, listed in the
JSON's "plots"): allfreq_bytes.png, allfreq_ms.png (sphere), allfreq_bunny_bytes.png,
allfreq_bunny_ms.png (bunny).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import platform
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from benchlib import goal, load_avg, once, ratio, stable_time  # noqa: E402

import prtkit  # noqa: E402
from prtkit.envmap import equirect, project, project_cubemap_basis  # noqa: E402
from prtkit.fileio import atomic_write_bytes  # noqa: E402
from prtkit.relight import Relighter  # noqa: E402

OUT = HERE / "out"
DATA = HERE.parent.parent / "shared" / "data"

N_CUBE = 16
SAMPLES = 4096
SEED = 0
ALBEDO = 0.5
SKY = 0.1
SUN_ELEVATION = math.radians(50.0)
SUN_AZIMUTH = math.radians(30.0)
SUN_RADIUS = math.radians(1.5)          # 3-degree disk
SUN_IRRADIANCE = 5.0                    # on a surface facing the sun
SUN_OMEGA = 2.0 * math.pi * (1.0 - math.cos(SUN_RADIUS))
SUN_RADIANCE = SUN_IRRADIANCE / SUN_OMEGA   # exact for a uniform disk: E_normal = L * pi sin^2 r ~ L Omega
SUN_DIR = np.array([math.cos(SUN_ELEVATION) * math.cos(SUN_AZIMUTH), math.sin(SUN_ELEVATION),
                    math.cos(SUN_ELEVATION) * math.sin(SUN_AZIMUTH)])
SPHERE_CENTRE = np.array([0.0, 1.0, 0.0])
SHADOW_CENTRE = SPHERE_CENTRE - SPHERE_CENTRE[1] / SUN_DIR[1] * SUN_DIR
SHADOW_REGION = 1.0
ENV_H, ENV_W = 1024, 2048

#: Sphere-over-floor settings (full run; --quick keeps the first of each).
PCA_P = [4, 8, 16, 32, 64]
CPCA_KP = [(8, 4), (8, 16), (32, 4), (32, 8), (128, 4)]
WAVELET_KEEP = [0.005, 0.01, 0.02, 0.05, 0.1]
WAVELET_TERMS = [100, 200, None]
HMATRIX_TOL = [0.3, 0.1, 0.03, 0.01, 0.003]

#: Bunny settings: PCA / CPCA of the 34,900 x 6,144 matrix cost 30 - 60 s each on this machine.
BUNNY_MESH = DATA / "meshes" / "stanford-bunny.obj"
BUNNY_HDR = "rooitou_park_1k.hdr"
BUNNY = {"full": {"N": 32, "samples": 4096, "gt_vertices": 5000, "k_sun": 1024, "k_sky": 4096,
                  "pca": [8, 32], "cpca": [(16, 8), (64, 4)], "keep": [0.005, 0.02, 0.05],
                  "terms": [200, 1000, None], "tol": [0.3, 0.1, 0.03]},
         "quick": {"N": 8, "samples": 256, "gt_vertices": 300, "k_sun": 256, "k_sky": 1024,
                   "pca": [8], "cpca": [(16, 4)], "keep": [0.05], "terms": [200, None], "tol": [0.1]}}
HDR_SUN_FRACTION = 1e-3                 # map pixels above this fraction of its maximum: the sun's disk
HDR_HALO_FRACTION = 1e-4                # ... above this one: its halo (one direction per pixel)
HDR_SUN_SUB = 4                         # sub-pixel directions per axis in each disk pixel


def scene():
    """The sphere (icosphere, 642 vertices) and the 50 x 50 floor grid (normal +Y)."""
    import trimesh

    n = 50
    xs = np.linspace(-2.0, 2.0, n)
    X, Z = np.meshgrid(xs, xs)
    V = np.stack([X.ravel(), np.zeros(n * n), Z.ravel()], axis=1)
    idx = np.arange(n * n).reshape(n, n)
    a, b, c, d = idx[:-1, :-1].ravel(), idx[:-1, 1:].ravel(), idx[1:, :-1].ravel(), idx[1:, 1:].ravel()
    F = np.concatenate([np.stack([a, c, b], 1), np.stack([b, c, d], 1)])   # counter-clockwise seen from +Y
    floor = trimesh.Trimesh(V, F, process=False)
    sphere = trimesh.creation.icosphere(subdivisions=3, radius=0.5)
    sphere.apply_translation(SPHERE_CENTRE)
    return sphere, floor


def environment() -> np.ndarray:
    """(H, W, 3) float32 equirect: sky 0.1 plus the sun disk (exact covered fraction per pixel)."""
    img = np.full((ENV_H, ENV_W, 3), SKY, dtype=np.float64)
    e = equirect.row_elevations(ENV_H)
    rows = np.nonzero(np.abs(e - SUN_ELEVATION) < SUN_RADIUS + 2 * math.pi / ENV_H)[0]
    s = 16                                        # sub-pixel samples per axis
    sub = (np.arange(s) + 0.5) / s
    frac = np.zeros((len(rows), ENV_W))
    for i, r in enumerate(rows):
        t = (r + sub) / ENV_H                     # three.js equirectUv convention (docs/conventions.md)
        el = math.pi * (0.5 - t)
        u = (np.arange(ENV_W)[:, None] + sub[None, :]) / ENV_W
        ph = 2 * math.pi * (u - 0.5)
        # (W, s_u, s_t) sub-pixel directions; the solid-angle weight of each is ~ cos(el)
        d = np.stack([np.cos(el)[None, None, :] * np.cos(ph)[:, :, None],
                      np.broadcast_to(np.sin(el)[None, None, :], (ENV_W, s, s)),
                      np.cos(el)[None, None, :] * np.sin(ph)[:, :, None]], axis=-1)
        inside = (d @ SUN_DIR) >= math.cos(SUN_RADIUS)
        w = np.broadcast_to(np.cos(el)[None, None, :], inside.shape)
        frac[i] = (inside * w).sum((1, 2)) / w.sum((1, 2))
    omega = equirect.row_solid_angles(ENV_H, ENV_W)[rows]
    frac *= SUN_OMEGA / float((frac * omega[:, None]).sum())   # the image holds exactly the disk's solid angle
    img[rows] += SUN_RADIANCE * frac[..., None]
    return img.astype(np.float32)


def sunflower_disk(K: int) -> tuple[np.ndarray, np.ndarray]:
    """K deterministic points on the unit disk, equal area each (Vogel's sunflower)."""
    i = np.arange(K) + 0.5
    r = np.sqrt(i / K)
    phi = i * math.pi * (3.0 - math.sqrt(5.0))
    return r * np.cos(phi), r * np.sin(phi)


def frame(z: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Two unit vectors completing ``z`` to an orthonormal frame."""
    a = np.array([1.0, 0.0, 0.0]) if abs(z[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    x = np.cross(a, z)
    x /= np.linalg.norm(x)
    return x, np.cross(z, x)


def ground_truth(sphere, floor, points: np.ndarray, k_sun: int = 1024, k_sky: int = 4096) -> np.ndarray:
    """Floor exit radiance (P,) by raw embreex occlusion rays and deterministic quadrature."""
    from embreex import rtcore_scene as rtcs
    from embreex.mesh_construction import TriangleMesh

    es = rtcs.EmbreeScene()
    for m in (sphere, floor):
        TriangleMesh(es, np.ascontiguousarray(m.vertices, dtype=np.float32),
                     np.ascontiguousarray(m.faces, dtype=np.int32))
    # sun cap, uniform in solid angle: cos(theta) = 1 - a (1 - cos r), a = radius^2 of the disk point
    dx, dy = sunflower_disk(k_sun)
    a = dx * dx + dy * dy
    ct = 1.0 - a * (1.0 - math.cos(SUN_RADIUS))
    st = np.sqrt(np.maximum(0.0, 1.0 - ct * ct))
    scale = np.where(a > 0, st / np.sqrt(np.maximum(a, 1e-300)), 0.0)
    ex, ey = frame(SUN_DIR)
    w_sun = (ct[:, None] * SUN_DIR + (dx * scale)[:, None] * ex + (dy * scale)[:, None] * ey)
    # sky: cosine-weighted hemisphere about +Y (Malley: disk points lifted to the hemisphere)
    sx, sz = sunflower_disk(k_sky)
    w_sky = np.stack([sx, np.sqrt(np.maximum(0.0, 1.0 - sx * sx - sz * sz)), sz], axis=1)
    out = np.empty(len(points))
    o0 = points + np.array([0.0, 1e-4, 0.0])
    W = np.concatenate([w_sun, w_sky]).astype(np.float32)
    chunk = max(1, 2_000_000 // len(W))
    for s in range(0, len(points), chunk):
        e = min(len(points), s + chunk)
        o = np.repeat(o0[s:e], len(W), axis=0).astype(np.float32)
        d = np.tile(W, (e - s, 1))
        vis = (es.run(o, d, query="OCCLUDED") < 0).reshape(e - s, len(W))
        e_sun = SUN_RADIANCE * SUN_OMEGA / k_sun * (vis[:, :k_sun] * w_sun[:, 1]).sum(1)   # cos = w . (+Y)
        e_sky = math.pi * SKY * vis[:, k_sun:].mean(1)
        out[s:e] = ALBEDO / math.pi * (e_sun + e_sky)
    return out


def rel_rms(x: np.ndarray, ref: np.ndarray) -> float:
    return float(np.sqrt(np.mean((x - ref) ** 2) / np.mean(ref ** 2)))


def transfer_bytes(b) -> int:
    """Bytes of a bundle's stored transfer (compressed arrays, or the raw transfer)."""
    if b.meta.get("compressed_bytes") is not None:
        return int(b.meta["compressed_bytes"])
    keys = [k for k in b.arrays if k.startswith(("cpca_", "transfer"))]
    return int(sum(b.arrays[k].nbytes for k in keys))


def cluster_route(b):
    """Per-frame CPCA product of a one-channel cube-map bundle from its stored arrays: project the
    lighting on each cluster's mean and basis once (K (P + 1) dot products of length 6 N^2), then
    P multiply-adds per vertex and colour (Sloan et al. 2003)."""
    a = b.arrays
    K = a["cpca_mean"].shape[0]
    mean = np.ascontiguousarray(a["cpca_mean"].reshape(K, -1), dtype=np.float32)
    basis = np.ascontiguousarray(a["cpca_basis"].reshape(K, -1, mean.shape[1]), dtype=np.float32)
    P = basis.shape[1]
    w = np.ascontiguousarray(a["cpca_weights"].reshape(-1, P), dtype=np.float32)
    cl = a["cpca_cluster"].astype(np.intp)
    alb = b.albedo.astype(np.float32)

    def frame_fn(light):
        l = np.ascontiguousarray(light, dtype=np.float32)
        ml = mean @ l                                         # (K, 3)
        bl = (basis.reshape(K * P, -1) @ l).reshape(K, P, 3)  # (K, P, 3)
        return alb * (ml[cl] + np.einsum("vp,vpc->vc", w, bl[cl]))
    return frame_fn


def timed_row(method: str, params: dict, nbytes: int, build_s: float, B: np.ndarray, B_raw: np.ndarray,
              gt_sets: dict, frame_fn, timed: str) -> dict:
    """One rate-distortion row: bytes, errors vs raw and vs each ground-truth set, per-frame time.

    ``gt_sets`` maps a name to ``(index, reference)``: the row's error ``err_<name>`` is the
    relative RMS of ``B[index]`` against ``reference``.
    """
    row = {"method": method, **params, "bytes": int(nbytes), "build_s": round(build_s, 2),
           "err_raw": rel_rms(B, B_raw)}
    for name, (idx, ref) in gt_sets.items():
        row[f"err_{name}"] = rel_rms(B[idx], ref)
    row.update(frame_time(frame_fn), timed=timed)
    return row


def frame_time(frame_fn) -> dict:
    """Per-frame time of ``frame_fn()`` with BLAS on all threads and on one, the faster as ``ms``.

    On this shared 2-core machine a multi-threaded OpenBLAS call on a skinny product can be 20x
    slower than a single-threaded one when the cores are busy (measured: 7.8 against 0.34 ms for
    (34,900 x 25) @ (25 x 3) at load 6), so every route, the baseline included, gets its better
    setting; both timings are stored.  Numba kernels (wavelet, H-matrix) keep their own threads.
    """
    from threadpoolctl import threadpool_limits

    t_all = stable_time(lambda i: frame_fn(), min_total_s=0.25, max_batches=8)
    with threadpool_limits(limits=1, user_api="blas"):
        t_one = stable_time(lambda i: frame_fn(), min_total_s=0.25, max_batches=8)
    best, threads = (t_one, "1") if t_one["ms"] < t_all["ms"] else (t_all, "all")
    return {"ms": best["ms"], "blas_threads": threads, "timing": best,
            "timing_blas_all_threads": t_all, "timing_blas_one_thread": t_one}


def print_row(tag: str, row: dict) -> None:
    errs = "  ".join(f"{k[4:]} {v:.4f}" for k, v in row.items() if k.startswith("err_"))
    print(f"{tag:10s} {row['method']:8s} {label(row):24s} {row['bytes']:>12,d} B  {errs}  {row['ms']:.3f} ms "
          f"(load {row['timing']['load_avg']})", flush=True)


def sphere_part(quick: bool) -> dict:
    """The sphere-over-floor comparison at cubemap:16 (module docstring)."""
    pca_p, cpca_kp = (PCA_P[1:2], CPCA_KP[:1]) if quick else (PCA_P, CPCA_KP)
    keeps, terms, tols = (WAVELET_KEEP[2:3], [200, None], HMATRIX_TOL[1:2]) if quick else \
        (WAVELET_KEEP, WAVELET_TERMS, HMATRIX_TOL)
    la_start = load_avg()
    sphere, floor = scene()
    img = environment()
    l_cube = project_cubemap_basis(img, N_CUBE)
    l_sh = {o: project(img, o) for o in (5, 10)}

    bakes = {}
    t0 = time.perf_counter()
    cube = prtkit.bake([sphere, floor], basis=f"cubemap:{N_CUBE}", samples=SAMPLES, albedo=ALBEDO, seed=SEED)
    bakes["cubemap"] = time.perf_counter() - t0
    sh = {}
    for o in (5, 10):
        t0 = time.perf_counter()
        sh[o] = prtkit.bake([sphere, floor], basis="sh", order=o, samples=SAMPLES, albedo=ALBEDO, seed=SEED)
        bakes[f"sh{o}"] = time.perf_counter() - t0
    print(f"sphere: bakes (s): {bakes}", flush=True)

    pos = cube.sample_positions
    on_floor = (np.abs(pos[:, 1]) < 1e-6) & (cube.sample_normals[:, 1] > 0.999)
    fpts = pos[on_floor].astype(np.float64)
    near = np.linalg.norm(fpts - SHADOW_CENTRE, axis=1) <= SHADOW_REGION
    t0 = time.perf_counter()
    gt = ground_truth(sphere, floor, fpts)
    gt_quarter = ground_truth(sphere, floor, fpts, k_sun=256, k_sky=1024)
    t_gt = time.perf_counter() - t0
    gt_err = rel_rms(gt_quarter, gt)
    print(f"sphere: ground truth: {on_floor.sum()} floor vertices ({near.sum()} in the shadow region), "
          f"{t_gt:.1f} s; quarter-quadrature differs by {gt_err:.4f} rel RMS", flush=True)
    floor_idx = np.flatnonzero(on_floor)
    gt_sets = {"gt": (slice(None), gt), "gt_shadow": (near, gt[near])}

    def floor_B(b, light, **kw) -> np.ndarray:
        # the lighting is white, so one channel says it all; keep the RGB mean to be safe
        return b.exit_radiance(light, **kw)[floor_idx].mean(axis=1)

    B_raw = floor_B(cube, l_cube)
    rows = []

    def record(method: str, params: dict, b, light, build_s: float, frame_fn=None, **kw) -> None:
        B = floor_B(b, light, **kw)
        if frame_fn is None:
            row = timed_row(method, params, transfer_bytes(b), build_s, B, B_raw, gt_sets,
                            lambda: b.exit_radiance(light, **kw), "Bundle.exit_radiance")
        else:
            # PCA / CPCA: the per-cluster route on the stored arrays, checked equal to exit_radiance
            Bf = frame_fn(light)[floor_idx].mean(axis=1)
            row = timed_row(method, params, transfer_bytes(b), build_s, B, B_raw, gt_sets, lambda: frame_fn(light),
                            "per-cluster route on the stored cpca_* arrays (numpy)" if method != "raw_blas"
                            else "float32 T @ l, numpy/OpenBLAS")
            row["route_vs_exit_radiance"] = rel_rms(Bf, B)      # float32 route vs float64 exit_radiance
            assert row["route_vs_exit_radiance"] < 1e-3, (method, row["route_vs_exit_radiance"])
            if method != "raw_blas":
                row["exit_radiance_once_ms"] = once(lambda: b.exit_radiance(light))["s"] * 1e3
        rows.append(row)
        print_row("sphere", row)

    record("raw", {"basis": f"cubemap:{N_CUBE}"}, cube, l_cube, bakes["cubemap"])
    # the strong baseline: the same dense product as float32 BLAS (numpy -> OpenBLAS)
    T32 = np.ascontiguousarray(cube.transfer[:, 0, :], dtype=np.float32)
    l32 = np.ascontiguousarray(l_cube, dtype=np.float32)
    alb = cube.albedo.astype(np.float32)
    record("raw_blas", {"basis": f"cubemap:{N_CUBE}"}, cube, l_cube, 0.0, frame_fn=lambda l: alb * (T32 @ l32))
    for o in (5, 10):
        record(f"sh{o}", {"order": o}, sh[o], l_sh[o], bakes[f"sh{o}"])
    for P in pca_p:
        t0 = time.perf_counter()
        c = prtkit.compress(cube, method="pca", pca=P)
        record("pca", {"P": P}, c, l_cube, time.perf_counter() - t0, frame_fn=cluster_route(c))
    for K, P in cpca_kp:
        t0 = time.perf_counter()
        c = prtkit.compress(cube, method="cpca", clusters=K, pca=P, seed=SEED)
        record("cpca", {"K": K, "P": P}, c, l_cube, time.perf_counter() - t0, frame_fn=cluster_route(c))
    for keep in keeps:
        t0 = time.perf_counter()
        c = prtkit.compress(cube, method="wavelet", keep=keep)
        dt = time.perf_counter() - t0
        for lt in terms:
            record("wavelet", {"keep": keep, "light_terms": lt if lt is not None else "all"}, c, l_cube, dt,
                   light_terms=lt)
    for tol in tols:
        t0 = time.perf_counter()
        c = prtkit.compress(cube, method="hmatrix", tolerance=tol)
        record("hmatrix", {"tolerance": tol}, c, l_cube, time.perf_counter() - t0)

    # The bunny's SH rows are the cube-map matrix times the SH basis at the texel centres (T Y):
    # check that route against the real SH bakes here (they differ by the bakes' noise only).
    Y = {o: prtkit.sh.basis(o, texel_dirs(N_CUBE)) for o in (5, 10)}
    sh_check = {}
    for o in (5, 10):
        B_ty = ALBEDO * ((cube.transfer[:, 0, :].astype(np.float64) @ Y[o]) @ l_sh[o])[floor_idx].mean(axis=1)
        B_bake = floor_B(sh[o], l_sh[o])
        sh_check[f"order{o}"] = {"rel_rms_TY_vs_sh_bake": rel_rms(B_ty, B_bake), "err_gt_TY": rel_rms(B_ty, gt),
                                 "err_gt_shadow_TY": rel_rms(B_ty[near], gt[near])}
    print(f"sphere: SH from the cube-map matrix (T Y) vs SH bakes: {sh_check}", flush=True)

    raw_ms = rows[1]["ms"]
    ratios = [ratio(f"sphere {r['method']} {label(r)} per-frame ms", r["ms"], "sphere raw cube-map float32 dense "
                    "product ms (numpy/OpenBLAS sgemm, same process)", raw_ms, what="per-frame time")
              for r in rows[2:]]
    sh5 = next(r for r in rows if r["method"] == "sh5")
    ratios += [ratio(f"sphere {r['method']} {label(r)} shadow-region error vs ground truth", r["err_gt_shadow"],
                     "sphere SH order 5 shadow-region error vs ground truth", sh5["err_gt_shadow"], what="error")
               for r in rows if r["method"] in ("raw", "wavelet", "hmatrix")]
    return {
        "scene": {"floor_vertices": int(on_floor.sum()), "shadow_region_vertices": int(near.sum()),
                  "total_vertices": int(cube.n_vertices), "albedo": ALBEDO, "sky_radiance": SKY,
                  "sun_diameter_deg": 3.0, "sun_elevation_deg": 50.0, "sun_azimuth_deg": 30.0,
                  "sun_irradiance_normal": SUN_IRRADIANCE, "sun_radiance": SUN_RADIANCE,
                  "shadow_centre": SHADOW_CENTRE.tolist(), "shadow_region_radius": SHADOW_REGION,
                  "env": [ENV_H, ENV_W]},
        "bake": {"cubemap": N_CUBE, "samples": SAMPLES, "seed": SEED, "seconds": bakes,
                 "transfer_channels": int(cube.channels)},
        "ground_truth": {"method": "raw embreex occlusion, sunflower quadrature: 1024 sun-cap + 4096 cosine sky "
                                   "directions per floor vertex", "seconds": t_gt,
                         "quarter_quadrature_rel_rms": gt_err},
        "errors_over": "floor vertices (exit radiance, RGB mean; the lighting is white)",
        "sh_from_cube_matrix_check": sh_check,
        "rows": rows, "ratios": ratios,
        "load_avg": {"start": la_start, "end": load_avg()},
    }


def texel_dirs(N: int) -> np.ndarray:
    """(6 N^2, 3) float64 unit directions of the texel centres, in the bake's column order."""
    from prtkit.envmap.cubemap import texel_directions

    return texel_directions(N).reshape(-1, 3).astype(np.float64)


def hdr_sun_split(img: np.ndarray, sub: int = HDR_SUN_SUB):
    """Split an equirect map into its sun (discrete directions) and the rest (a residual image).

    The sun is every pixel whose RGB-mean radiance exceeds :data:`HDR_HALO_FRACTION` of the map's
    maximum: pixels above :data:`HDR_SUN_FRACTION` of it (the disk) become ``sub x sub``
    directions at sub-pixel centres, the others (its halo) one direction at the pixel centre; each
    direction carries the pixel's RGB radiance times its share of the pixel's exact solid angle
    (sub-pixel shares proportional to cos(elevation)).  What is left is smooth enough for the
    cosine-weighted sky directions (its brightest pixel is ~20x its mean).

    Returns ``dirs (K, 3)``, ``power (K, 3)`` (radiance x steradians), the residual image (sun
    pixels set to 0) and a summary dict.
    """
    H, W = img.shape[:2]
    Y = img.mean(axis=2)
    core = Y > HDR_SUN_FRACTION * Y.max()
    halo = (Y > HDR_HALO_FRACTION * Y.max()) & ~core
    dirs, powers = [], []
    for mask, k in ((core, sub), (halo, 1)):
        rr, cc = np.nonzero(mask)
        s = (np.arange(k) + 0.5) / k
        t = (rr[:, None, None] + s[None, :, None]) / H            # three.js equirectUv (docs/conventions.md)
        u = (cc[:, None, None] + s[None, None, :]) / W
        el = np.broadcast_to(math.pi * (0.5 - t), (len(rr), k, k))
        ph = np.broadcast_to(2 * math.pi * (u - 0.5), (len(rr), k, k))
        dirs.append(np.stack([np.cos(el) * np.cos(ph), np.sin(el), np.cos(el) * np.sin(ph)], axis=-1).reshape(-1, 3))
        share = np.cos(el) / np.cos(el).sum(axis=(1, 2), keepdims=True)
        omega = equirect.row_solid_angles(H, W)[rr]
        powers.append((img[rr, cc].astype(np.float64)[:, None, None, :]
                       * (omega[:, None, None] * share)[..., None]).reshape(-1, 3))
    d, power = np.concatenate(dirs), np.concatenate(powers)
    rest = img.astype(np.float64).copy()
    rest[core | halo] = 0.0
    total = float((Y * equirect.solid_angles(H, W)).sum())
    axis = (power.mean(axis=1)[:, None] * d).sum(0)
    info = {"disk_pixels": int(core.sum()), "halo_pixels": int(halo.sum()), "disk_fraction_of_max": HDR_SUN_FRACTION,
            "halo_fraction_of_max": HDR_HALO_FRACTION, "disk_sub_samples": sub * sub, "directions": int(len(d)),
            "sun_power_fraction": float(power.mean(axis=1).sum() / total),
            "rest_max_over_mean": float(rest.mean(axis=2).max() / (rest.mean(axis=2) * equirect.solid_angles(H, W)).sum()
                                        * (4 * math.pi - float(equirect.solid_angles(H, W)[core | halo].sum()))),
            "sun_axis": (axis / np.linalg.norm(axis)).tolist(),
            "sun_elevation_deg": float(np.degrees(np.arcsin(axis[1] / np.linalg.norm(axis))))}
    return d, power, rest, info


def nearest_pixel(img: np.ndarray, d: np.ndarray) -> np.ndarray:
    """Equirect lookup at the pixel containing each direction (``d (M, 3)`` unit -> ``(M, C)``),
    the inverse of the three.js equirectUv mapping written out here (not prtkit's)."""
    H, W = img.shape[:2]
    u = np.arctan2(d[:, 2], d[:, 0]) / (2 * math.pi) + 0.5
    t = 0.5 - np.arctan2(d[:, 1], np.hypot(d[:, 0], d[:, 2])) / math.pi
    col = np.clip((u * W).astype(np.int64), 0, W - 1)
    row = np.clip((t * H).astype(np.int64), 0, H - 1)
    return img[row, col]


def sun_cap(k: int) -> tuple[np.ndarray, np.ndarray]:
    """The synthetic 3-degree sun as ``k`` sunflower directions on its cap (uniform in solid angle)
    with their power ``L_sun Omega_sun / k`` (white, (k, 3))."""
    dx, dy = sunflower_disk(k)
    a = dx * dx + dy * dy
    ct = 1.0 - a * (1.0 - math.cos(SUN_RADIUS))
    st = np.sqrt(np.maximum(0.0, 1.0 - ct * ct))
    scale = np.where(a > 0, st / np.sqrt(np.maximum(a, 1e-300)), 0.0)
    ex, ey = frame(SUN_DIR)
    w = ct[:, None] * SUN_DIR + (dx * scale)[:, None] * ex + (dy * scale)[:, None] * ey
    return w, np.full((k, 3), SUN_RADIANCE * SUN_OMEGA / k)


def bunny_ground_truth(positions, normals, faces, points: np.ndarray, suns: dict, skies: dict, k_sky: int) -> dict:
    """Exit radiance ``(P, 3)`` of the bunny's vertices ``points`` by raw embreex occlusion rays.

    ``suns[name] = (dirs (K, 3), power (K, 3))``: discrete directions and their radiance x solid
    angle; ``skies[name]`` a function radiance(dirs (M, 3)) -> (M, 3) for the rest of lighting
    ``name``.  Per vertex ``B = albedo (1/pi sum_k V_k max(0, n.w_k) power_k + mean_j V_j L(w_j))``
    with ``k_sky`` cosine-weighted sunflower directions w_j about the vertex normal (Malley).  Rays
    start at ``p + eps n + eps max(0, n.w) w`` (eps = 1e-4 of the bounding-box diagonal, the bake's
    rule).  Returns ``{name: B}`` and ``{name + "_sun_visible": fraction of the cosine-weighted sun
    that is unblocked (nan where the vertex faces away from it)}``.
    """
    from embreex import rtcore_scene as rtcs
    from embreex.mesh_construction import TriangleMesh

    es = rtcs.EmbreeScene()
    TriangleMesh(es, np.ascontiguousarray(positions, dtype=np.float32), np.ascontiguousarray(faces, dtype=np.int32))
    eps = 1e-4 * float(np.linalg.norm(positions.max(0) - positions.min(0)))
    P = positions[points].astype(np.float64)
    Nn = normals[points].astype(np.float64)
    Nn /= np.linalg.norm(Nn, axis=1, keepdims=True)
    sx, sz = sunflower_disk(k_sky)
    sy = np.sqrt(np.maximum(0.0, 1.0 - sx * sx - sz * sz))      # = cos(theta) about the normal
    out = {name: np.zeros((len(points), 3)) for name in list(suns) + list(skies)}
    for name in suns:
        out[name + "_sun_visible"] = np.full(len(points), np.nan)
    chunk = 256
    for s in range(0, len(points), chunk):
        e = min(len(points), s + chunk)
        p, n = P[s:e], Nn[s:e]
        a = np.where(np.abs(n[:, :1]) < 0.9, np.array([[1.0, 0.0, 0.0]]), np.array([[0.0, 1.0, 0.0]]))
        tx = np.cross(a, n)
        tx /= np.linalg.norm(tx, axis=1, keepdims=True)
        ty = np.cross(n, tx)
        w = sx[None, :, None] * tx[:, None] + sy[None, :, None] * n[:, None] + sz[None, :, None] * ty[:, None]
        o = p[:, None] + eps * n[:, None] + (eps * sy)[None, :, None] * w
        vis = (es.run(o.reshape(-1, 3).astype(np.float32), w.reshape(-1, 3).astype(np.float32),
                      query="OCCLUDED") < 0).reshape(e - s, k_sky)
        wf = w.reshape(-1, 3)
        for name, radiance in skies.items():
            L = radiance(wf).reshape(e - s, k_sky, -1)
            out[name][s:e] += ALBEDO * (vis[..., None] * L).mean(axis=1)
        for name, (d, power) in suns.items():
            cos = n @ d.T                                           # (b, K)
            vi, ki = np.nonzero(cos > 0)
            v = np.zeros(cos.shape)
            if len(vi):
                c = cos[vi, ki]
                oo = p[vi] + eps * n[vi] + (eps * c)[:, None] * d[ki]
                v[vi, ki] = es.run(oo.astype(np.float32), d[ki].astype(np.float32), query="OCCLUDED") < 0
            cpos = np.maximum(cos, 0.0)
            out[name][s:e] += ALBEDO / math.pi * ((v * cpos) @ power)
            wsum = cpos @ power.mean(axis=1)
            with np.errstate(invalid="ignore", divide="ignore"):
                out[name + "_sun_visible"][s:e] = np.where(wsum > 0, ((v * cpos) @ power.mean(axis=1)) / wsum, np.nan)
    return out


def raw_product(T: np.ndarray, l: np.ndarray, albedo: np.ndarray) -> np.ndarray:
    """``albedo * T @ l`` in float64, ``T (R, n)`` float32 taken in row blocks (bounded memory)."""
    out = np.empty((T.shape[0], l.shape[1]))
    for s in range(0, T.shape[0], 4096):
        out[s:s + 4096] = T[s:s + 4096].astype(np.float64) @ l
    return albedo.astype(np.float64) * out


def cached_bunny_bake(N: int, samples: int, seed: int):
    """``(bundle, bake seconds)``: the bunny's cube-map bake, cached under benchmarks/out with the
    seconds its bake took (and the load then) beside it, so a re-run for the frame timings on a quiet
    machine does not pay two ~5 min bakes again.  The bake is deterministic (same inputs and seed,
    same bytes), so a cached bundle is the one a fresh bake would give; the mesh's bytes are part of
    the key."""
    import hashlib

    digest = hashlib.sha256(BUNNY_MESH.read_bytes()).hexdigest()[:12]
    stem = OUT / f"bench_allfreq_bunny-c{N}-s{samples}-seed{seed}-{digest}"
    path, side = stem.with_suffix(".prt"), stem.with_suffix(".json")
    if path.exists() and side.exists():
        info = json.loads(side.read_text())
        print(f"bunny: cached bake {path.name} (baked in {info['seconds']:.1f} s at load {info['load_avg']})", flush=True)
        return prtkit.load(path), float(info["seconds"])
    la = load_avg()
    t0 = time.perf_counter()
    b = prtkit.bake(str(BUNNY_MESH), basis=f"cubemap:{N}", samples=samples, albedo=ALBEDO, seed=seed)
    seconds = time.perf_counter() - t0
    OUT.mkdir(parents=True, exist_ok=True)
    b.save(path)
    atomic_write_bytes(side, json.dumps({"seconds": seconds, "load_avg": [la, load_avg()]}).encode())
    return b, seconds


def bunny_part(quick: bool) -> dict:
    """The bunny comparison at cubemap:32 (cubemap:8 with --quick) under two lightings."""
    from prtkit.envmap.io import read_image
    from prtkit.mesh.load import load_mesh

    cfg = BUNNY["quick" if quick else "full"]
    N, S = cfg["N"], cfg["samples"]
    la_start = load_avg()
    cube, t_bake = cached_bunny_bake(N, S, SEED)
    T = cube.transfer[:, 0, :]                                  # (V, 6 N^2) float32, a view
    V, n = T.shape
    mesh = load_mesh(str(BUNNY_MESH))
    assert np.allclose(mesh.positions, cube.sample_positions), "bake rows are not the mesh's vertices"
    print(f"bunny: cubemap:{N} bake of {V} vertices, {S} samples: {t_bake:.1f} s", flush=True)

    # ---- lightings: (a) the synthetic sky + 3-degree sun, (b) a real HDR map with a real sun
    sun_img = environment()
    hdr_img = read_image(DATA / "envmaps" / BUNNY_HDR)
    hdr_dirs, hdr_power, hdr_rest, hdr_info = hdr_sun_split(hdr_img)
    imgs = {"sun": sun_img, "hdr": hdr_img}
    l_cube = {k: project_cubemap_basis(v, N) for k, v in imgs.items()}
    l_sh = {k: {o: project(v, o) for o in (5, 10)} for k, v in imgs.items()}
    alb = cube.albedo.astype(np.float64)
    B_raw = {k: raw_product(T, l, alb) for k, l in l_cube.items()}

    # ---- texel noise: a second bake with another seed (the estimator is unbiased per texel)
    cube2, t_bake2 = cached_bunny_bake(N, S, SEED + 1)
    t0 = time.perf_counter() - t_bake2
    T2 = cube2.transfer[:, 0, :]
    num = den = 0.0
    for s in range(0, V, 4096):
        a, b = T[s:s + 4096].astype(np.float64), T2[s:s + 4096].astype(np.float64)
        num += float(((a - b) ** 2).sum())
        den += float((a ** 2).sum())
    noise = {"seeds": [SEED, SEED + 1], "seconds": time.perf_counter() - t0,
             "matrix_rel_frobenius": math.sqrt(num / den / 2.0),
             "exit_radiance_rel_rms": {k: rel_rms(raw_product(T2, l, alb), B_raw[k]) / math.sqrt(2.0)
                                       for k, l in l_cube.items()},
             "what": "one bake's noise: ||T_seed0 - T_seed1|| / (sqrt(2) ||T_seed0||), and the same for albedo T l"}
    del cube2, T2
    print(f"bunny: texel noise {noise['matrix_rel_frobenius']:.4f} (matrix), exit radiance "
          f"{noise['exit_radiance_rel_rms']} ({noise['seconds']:.1f} s)", flush=True)

    # ---- ground truth on a random subset of vertices
    rng = np.random.default_rng(SEED)
    sub = np.sort(rng.choice(V, size=min(cfg["gt_vertices"], V), replace=False))
    suns = {"sun": sun_cap(cfg["k_sun"]), "hdr": (hdr_dirs, hdr_power)}
    skies = {"sun": lambda d: np.full((d.shape[0], 3), SKY), "hdr": lambda d: nearest_pixel(hdr_rest, d)}
    t0 = time.perf_counter()
    gt = bunny_ground_truth(mesh.positions, mesh.normals, mesh.faces, sub, suns, skies, cfg["k_sky"])
    t_gt = time.perf_counter() - t0
    hdr_d4, hdr_p4, _, _ = hdr_sun_split(hdr_img, sub=HDR_SUN_SUB // 2)
    gt4 = bunny_ground_truth(mesh.positions, mesh.normals, mesh.faces, sub,
                             {"sun": sun_cap(cfg["k_sun"] // 4), "hdr": (hdr_d4, hdr_p4)}, skies, cfg["k_sky"] // 4)
    from prtkit.baking.cubemap import texel_geometry

    corners = texel_geometry(N)[1]                              # (6 N^2, 5, 3): corners and centre
    H_up = np.array([int(np.count_nonzero((corners @ nv > 0).any(axis=1))) for nv in mesh.normals[sub[:500]]])
    gt_info = {"vertices": int(len(sub)), "subset": "uniform random without replacement, numpy default_rng(0)",
               "seconds": t_gt, "k_sun_cap": cfg["k_sun"], "k_sky": cfg["k_sky"], "hdr_sun": hdr_info,
               "quarter_quadrature_rel_rms": {k: rel_rms(gt4[k], gt[k]) for k in imgs},
               "method": "raw embreex occlusion rays: cosine-weighted sunflower sky directions about each vertex "
                         "normal (shared by both lightings) + sun directions (cap sunflower / HDR sun sub-pixels)"}
    shadow = {}
    for k, d in (("sun", SUN_DIR), ("hdr", np.array(hdr_info["sun_axis"]))):
        facing = mesh.normals[sub] @ d > 0.05
        shadow[k] = np.flatnonzero(facing & (np.nan_to_num(gt[k + "_sun_visible"], nan=1.0) < 0.999))
    gt_info["sun_shadow_vertices"] = {k: int(len(v)) for k, v in shadow.items()}
    print(f"bunny: ground truth on {len(sub)} vertices in {t_gt:.1f} s; quarter quadrature "
          f"{gt_info['quarter_quadrature_rel_rms']}; sun-shadow vertices {gt_info['sun_shadow_vertices']}", flush=True)
    gt_sets = {k: {"gt": (sub, gt[k]), "gt_shadow": (sub[shadow[k]], gt[k][shadow[k]])} for k in imgs}

    rows = {k: [] for k in imgs}

    def record(method: str, params: dict, nbytes: int, build_s: float, eval_fn, frame_fn, timed: str) -> None:
        for k in imgs:
            B = eval_fn(k)
            row = timed_row(method, params, nbytes, build_s, B, B_raw[k], gt_sets[k], lambda: frame_fn(k), timed)
            rows[k].append(row)
            print_row(f"bunny {k}", row)

    # the named baseline: the dense product of the raw float32 matrix, numpy -> OpenBLAS sgemm
    T32 = np.ascontiguousarray(T, dtype=np.float32)
    alb32 = cube.albedo.astype(np.float32)
    l32 = {k: np.ascontiguousarray(v, dtype=np.float32) for k, v in l_cube.items()}
    record("raw_blas", {"basis": f"cubemap:{N}"}, int(T32.nbytes), t_bake, lambda k: B_raw[k],
           lambda k: alb32 * (T32 @ l32[k]), "float32 T @ l, numpy/OpenBLAS")
    # SH: the same matrix with the lighting band-limited, T_sh = T Y (module docstring)
    Dt = texel_dirs(N)
    for o in (5, 10):
        t0 = time.perf_counter()
        Y = prtkit.sh.basis(o, Dt)
        Tsh = np.concatenate([T[s:s + 4096].astype(np.float64) @ Y for s in range(0, V, 4096)]).astype(np.float32)
        dt = time.perf_counter() - t0
        lsh32 = {k: np.ascontiguousarray(l_sh[k][o], dtype=np.float32) for k in imgs}
        record(f"sh{o}", {"order": o}, int(Tsh.nbytes), dt,
               lambda k: alb * (Tsh.astype(np.float64) @ l_sh[k][o]),
               lambda k: alb32 * (Tsh @ lsh32[k]), "float32 T_sh @ l_sh, numpy/OpenBLAS")
    for P in cfg["pca"]:
        t0 = time.perf_counter()
        c = prtkit.compress(cube, method="pca", pca=P)
        compressed(record, "pca", {"P": P}, c, time.perf_counter() - t0, l_cube)
    for K, P in cfg["cpca"]:
        t0 = time.perf_counter()
        c = prtkit.compress(cube, method="cpca", clusters=K, pca=P, seed=SEED)
        compressed(record, "cpca", {"K": K, "P": P}, c, time.perf_counter() - t0, l_cube)
    for keep in cfg["keep"]:
        t0 = time.perf_counter()
        c = prtkit.compress(cube, method="wavelet", keep=keep)
        dt = time.perf_counter() - t0
        for lt in cfg["terms"]:
            # the real-time path is the Relighter (the lighting's sparse terms chosen per frame, then the
            # compiled sparse product); Bundle.exit_radiance, the one-shot reference, gives the errors and
            # is timed once beside it (it re-validates and re-orders the stored coefficients per call)
            rl = Relighter(c, light_terms=lt)
            for k in imgs:
                ref = c.exit_radiance(l_cube[k], light_terms=lt)
                dev = float(np.abs(rl.frame(l_cube[k]) - ref).max() / max(float(np.abs(ref).max()), 1e-30))
                assert dev < 1e-5, ("wavelet Relighter vs exit_radiance", keep, lt, k, dev)
            record("wavelet", {"keep": keep, "light_terms": lt if lt is not None else "all"}, transfer_bytes(c), dt,
                   lambda k: c.exit_radiance(l_cube[k], light_terms=lt),
                   lambda k: rl.frame(l_cube[k]), "Relighter.frame (checked against Bundle.exit_radiance to 1e-5)")
            for k in imgs:
                rows[k][-1]["exit_radiance_once_ms"] = once(lambda: c.exit_radiance(l_cube[k], light_terms=lt))["s"] * 1e3
        del c
    for tol in cfg["tol"]:
        t0 = time.perf_counter()
        c = prtkit.compress(cube, method="hmatrix", tolerance=tol)
        dt = time.perf_counter() - t0
        record("hmatrix", {"tolerance": tol}, transfer_bytes(c), dt, lambda k: c.exit_radiance(l_cube[k]),
               lambda k: c.exit_radiance(l_cube[k]), "Bundle.exit_radiance")
        del c

    ratios, goals = [], []
    for k in imgs:
        raw_ms = rows[k][0]["ms"]
        ratios += [ratio(f"bunny {k} {r['method']} {label(r)} per-frame ms", r["ms"], f"bunny {k} raw cube-map "
                         "float32 dense product ms (numpy/OpenBLAS sgemm, same process)", raw_ms,
                         what="per-frame time") for r in rows[k][1:]]
        sh5 = next(r for r in rows[k] if r["method"] == "sh5")
        ratios += [ratio(f"bunny {k} {r['method']} {label(r)} sun-shadow error vs ground truth", r["err_gt_shadow"],
                         f"bunny {k} SH order 5 sun-shadow error vs ground truth", sh5["err_gt_shadow"], what="error")
                   for r in rows[k] if r["method"] in ("raw_blas", "wavelet", "hmatrix")]
    w2 = [r for k in imgs for r in rows[k] if r["method"] == "wavelet" and r["keep"] == 0.02 and r["light_terms"] == 200]
    if w2:
        worst = max(w2, key=lambda r: r["ms"])
        goals.append(goal("bunny wavelet frame <= 15 ms (cubemap:32, keep 2 %, 200 lighting terms; the slower of "
                          "the two lightings)", worst["ms"], "<=", 15.0, figure="Relighter.frame ms per frame",
                          note="issue 16 states this goal for RGB transfer (3 channels); this bake's shadowed "
                               "transfer has 1 channel (RGB lighting), so it is the lighter case - the RGB goal is "
                               "measured in bench_wavelet.json"))
    return {
        "mesh": "stanford-bunny.obj", "vertices": int(V), "cubemap": N, "texels": int(n), "samples": S,
        "seed": SEED, "albedo": ALBEDO, "transfer_channels": int(cube.channels), "quick": quick,
        "raw_float32_bytes": int(T32.nbytes), "bake_s": t_bake,
        "upper_hemisphere_texels_H": {"median": int(np.median(H_up)), "min": int(H_up.min()), "max": int(H_up.max()),
                                      "over": f"{len(H_up)} of the ground-truth vertices"},
        "rays_per_texel": f"stratified: floor(S / H) = {S // int(np.median(H_up))} or one more per texel reaching "
                          "above the horizon (samples raised to H where S < H)",
        "lightings": {"sun": "synthetic sky 0.1 + 3-degree sun at 50 deg elevation, irradiance 5 (sphere scene's)",
                      "hdr": f"{BUNNY_HDR} (CC0), RGB"},
        "noise": noise, "ground_truth": gt_info,
        "errors_over": {"err_raw": "all vertices, RGB", "err_gt": "ground-truth subset, RGB",
                        "err_gt_shadow": "subset vertices facing the sun with its light partly or fully blocked"},
        "rows": rows, "ratios": ratios, "goals": goals,
        "load_avg": {"start": la_start, "end": load_avg()},
    }


def compressed(record, method: str, params: dict, c, build_s: float, l_cube: dict) -> None:
    """Record a PCA / CPCA bundle: errors from Bundle.exit_radiance, frames by the per-cluster route
    on its stored arrays (checked equal)."""
    route = cluster_route(c)
    for k, l in l_cube.items():
        d = rel_rms(route(l).astype(np.float64), c.exit_radiance(l))
        assert d < 1e-3, (method, params, d)
    record(method, params, transfer_bytes(c), build_s, lambda k: c.exit_radiance(l_cube[k]),
           lambda k: route(l_cube[k]), "per-cluster route on the stored cpca_* arrays (numpy)")


def label(r: dict) -> str:
    m = r["method"]
    if m in ("raw", "raw_blas"):
        return r["basis"]
    if m.startswith("sh"):
        return ""
    if m == "pca":
        return f"P={r['P']}"
    if m == "cpca":
        return f"K={r['K']} P={r['P']}"
    if m == "wavelet":
        return f"keep={r['keep']} terms={r['light_terms']}"
    return f"tol={r['tolerance']}"


GROUPS = [("raw_blas", "raw (BLAS)", "k", "*"), ("sh5", "SH order 5", "tab:red", "s"),
          ("sh10", "SH order 10", "tab:orange", "s"), ("pca", "global PCA", "tab:purple", "o"),
          ("cpca", "CPCA", "tab:brown", "^"), ("wavelet", "wavelet, all terms", "tab:blue", "o"),
          ("wavelet200", "wavelet, 200 terms", "tab:cyan", "x"), ("hmatrix", "H-matrix", "tab:green", "D")]


def _pick(rows: list[dict], g: str) -> list[dict]:
    if g == "wavelet":
        return [r for r in rows if r["method"] == "wavelet" and r["light_terms"] == "all"]
    if g == "wavelet200":
        return [r for r in rows if r["method"] == "wavelet" and r["light_terms"] == 200]
    return [r for r in rows if r["method"] == g]


def _panel(ax, rows: list[dict], xkey: str, ykey: str, xlabel: str, title: str) -> None:
    for g, lab, col, mk in GROUPS:
        rs = sorted(_pick(rows, g), key=lambda r: r[xkey])
        if rs:
            # a log axis cannot show 0: the raw matrix's own error vs raw is drawn at 1e-4
            ax.plot([r[xkey] for r in rs], [max(r[ykey], 1e-4) for r in rs], marker=mk, color=col, label=lab,
                    lw=1, ms=4)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel("relative RMS error")
    ax.set_title(title, fontsize=9)
    ax.grid(True, which="both", lw=0.3)


def _save(fig, name: str) -> str:
    tmp = OUT / (name + ".tmp.png")
    fig.savefig(tmp)
    os.replace(tmp, OUT / name)
    return name


def plots(res: dict) -> list[str]:
    """Rate-distortion plots (error vs bytes, error vs per-frame time) under benchmarks/out/."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    xs = (("bytes", "transfer bytes", "bytes"), ("ms", "ms per frame", "ms"))
    names = []
    if "sphere" in res:
        rows = res["sphere"]["rows"]
        for xkey, xlabel, tag in xs:
            fig, axes = plt.subplots(1, 2, figsize=(9.0, 3.6), dpi=80, sharex=True)
            _panel(axes[0], rows, xkey, "err_raw", xlabel, "sphere, cubemap:16: vs raw product (floor)")
            _panel(axes[1], rows, xkey, "err_gt_shadow", xlabel, "sphere: vs ground truth (shadow region)")
            axes[1].legend(fontsize=7, loc="best")
            fig.tight_layout()
            names.append(_save(fig, f"allfreq_{tag}.png"))
            plt.close(fig)
    if "bunny" in res:
        b = res["bunny"]
        for xkey, xlabel, tag in xs:
            fig, axes = plt.subplots(2, 2, figsize=(9.0, 6.8), dpi=80, sharex=True)
            for i, (k, what) in enumerate((("sun", "sky + 3-degree sun"), ("hdr", BUNNY_HDR.split("_1k")[0]))):
                rows = b["rows"][k]
                _panel(axes[i, 0], rows, xkey, "err_raw", xlabel, f"bunny cubemap:{b['cubemap']}, {what}: vs raw product")
                _panel(axes[i, 1], rows, xkey, "err_gt_shadow", xlabel, f"bunny, {what}: vs ground truth (sun-shadow)")
            axes[0, 1].legend(fontsize=7, loc="best")
            fig.tight_layout()
            names.append(_save(fig, f"allfreq_bunny_{tag}.png"))
            plt.close(fig)
    return names


def tables(res: dict) -> str:
    """Markdown tables of every row of the JSON (what docs/allfrequency.md quotes)."""
    def fmt_bytes(v):
        return f"{v:,d}"

    def table(rows, cols):
        head = "| method | params | bytes | " + " | ".join(c for c, _ in cols) + " | ms / frame |"
        out = [head, "|" + "---|" * 2 + "---:|" * (len(cols) + 2)]
        for r in rows:
            out.append(f"| {r['method']} | {label(r)} | {fmt_bytes(r['bytes'])} | "
                       + " | ".join(f"{r[k]:.4f}" for _, k in cols) + f" | {r['ms']:.3g} |")
        return "\n".join(out)

    parts = []
    cols = [("err vs raw", "err_raw"), ("err vs GT", "err_gt"), ("err GT shadow", "err_gt_shadow")]
    if "sphere" in res:
        s = res["sphere"]
        parts.append(f"### sphere (load {s['load_avg']['start']} -> {s['load_avg']['end']})\n" + table(s["rows"], cols))
    if "bunny" in res:
        b = res["bunny"]
        for k in b["rows"]:
            parts.append(f"### bunny, {k} (load {b['load_avg']['start']} -> {b['load_avg']['end']})\n"
                         + table(b["rows"][k], cols))
    return "\n\n".join(parts)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true", help="small settings (smoke run): bunny at cubemap:8")
    ap.add_argument("--scene", choices=("both", "sphere", "bunny"), default="both")
    ap.add_argument("--tables", action="store_true", help="print markdown tables of benchmarks/out/bench_allfreq.json")
    args = ap.parse_args(argv)
    if args.tables:
        print(tables(json.loads((OUT / "bench_allfreq.json").read_text())))
        return 0
    t_start = time.perf_counter()
    OUT.mkdir(exist_ok=True)
    la_start = load_avg()
    res: dict = {"benchmark": "bench_allfreq", "quick": args.quick, "scenes": args.scene,
                 "machine": {"platform": platform.platform(), "cpus": os.cpu_count(),
                             "python": sys.version.split()[0]}}
    if args.scene in ("both", "sphere"):
        res["sphere"] = sphere_part(args.quick)
    if args.scene in ("both", "bunny"):
        res["bunny"] = bunny_part(args.quick)
    res["goals"] = res.get("bunny", {}).pop("goals", [])
    res["goals_note"] = ("issue 16's numeric goal is the bunny wavelet frame (<= 15 ms at keep 2 %, 200 terms); "
                         "the rate-distortion figures have no target and are recorded")
    res["load_avg"] = {"start": la_start, "end": load_avg()}
    res["plots"] = plots(res)
    res["total_s"] = time.perf_counter() - t_start
    atomic_write_bytes(OUT / "bench_allfreq.json", json.dumps(res, indent=1).encode())
    print(f"total {res['total_s']:.0f} s, load average {la_start} -> {res['load_avg']['end']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
