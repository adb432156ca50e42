"""Per-frame relighting: CPCA against a BLAS raw baseline and against its own memory bound.

Run:  .venv/bin/python benchmarks/bench_relight.py [--quick]

Side by side in one process (the machine is shared: every timing carries os.getloadavg()):

* **diffuse, real data**: the Stanford bunny baked RGB order 5 (512 samples, 2 bounces; cached by
  bench_compress) and baked monochrome (shadowed, no bounces: one channel), each compressed with
  prtkit CPCA (256 clusters, 8 components); and (full run) the issue-24 case, 1M rows (the ogre
  subdivided twice) of grey transfer with a planted CPCA(256, 8).  Per frame (a different rotated
  light each frame), interleaved rounds with the same BLAS threads as the frame (1 and 2), the
  figure being the fastest round (the machine is shared): the **best plain numpy product** of
  the raw float32 matrix (grey: ``T[:, 0, :] @ L``; RGB: the faster of one GEMM against the
  block-diagonal lighting and three strided GEMVs; float32 out, no albedo), the same product
  times the albedo into a float64 / float32 buffer (**the same output** as ``Relighter.frame``);
  ``Relighter`` raw; ``Relighter`` CPCA with each in-memory weight encoding (float32, float16,
  snorm16, snorm8), float64 or ``out=`` float32 output, one and two threads (1M rows also the
  opt-in float32-precision route, ``Relighter(precision="float32")`` writing float32 ``out=``:
  ``cpca_{w}_f32p_t{t}``, against the same arrays' float32-output bound, its own goal); and the
  **streaming bound** of each route (CPCA and raw), measured in the same rounds with the same
  threads: a compiled pass (``prtkit.relight.kernels.stream_bound``) that reads once the very
  arrays the frame reads (``Relighter.streamed_arrays()``: P = 8, every bundle here, row order:
  uint8 cluster ids + the weights + the albedo unless it is constant per cluster; other P,
  cluster order: int32 order + the weights + the cluster-order albedo; raw: the transfer + the albedo)
  and overwrites a buffer of the frame's output shape and dtype - the same bytes, the same cache
  residency (the bunny's arrays sit in L2/L3, the 1M rows' do not) and the same write-allocate
  stores, so a frame cannot beat it except by timing noise.  (A large-array copy's GB/s is still
  reported, for information only: it was the earlier bound, and it ignores caches and counts a
  copy's write-allocate traffic as one pass, so a frame could "beat" it.)  Every ratio names its
  baseline.
* **glossy**: the real glossy bake of the bunny (order 5, grey transfer) compressed by prtkit CPCA
  (256, 8) in both forms - incident radiance (any BRDF) and exit radiance (Sloan et al. 2003, for
  the fixed BRDF) - per frame with a moving camera (a new position every frame) and a fixed one:
  raw glossy (BLAS transferred radiance + response), raw exit form, CPCA exit, CPCA incident; and
  the relative error of each against the raw exit radiance over 8 views x 6 lightings (Phong, and
  GGX roughness 0.3).
* **growth**: diffuse CPCA and raw per-frame cost against vertex count on five real vertex sets
  (spot, bunny, ogre, ogre subdivided once and twice ~1M), planted CPCA; fitted exponent and RMS
  residual.

JSON: benchmarks/out/bench_relight.json with ``ratios`` (named numerator and denominator) and
``goals`` (figure, target, met).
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
from threadpoolctl import threadpool_limits

sys.path.insert(0, str(Path(__file__).resolve().parent))
from benchlib import fit_exponent, goal, load_avg, ratio, stable_time  # noqa: E402

from prtkit import sh  # noqa: E402
from prtkit.bundle import Bundle, load  # noqa: E402
from prtkit.relight import Relighter, rotation_about_axis  # noqa: E402
from prtkit.relight.kernels import frame_threads, stream_bound  # noqa: E402

OUT = Path(__file__).resolve().parent / "out" / "bench_relight.json"


DATA = Path(__file__).resolve().parents[1].parent / "shared" / "data" / "meshes"


def mesh_points(name: str, subdivide: int = 0, fallback_V: int = 35947, seed: int = 0):
    """Positions and unit normals (float64) of a real mesh in its own vertex order (bunny, ogre,
    optionally subdivided), or random points on a sphere when ../shared/data is absent."""
    path = DATA / name
    if path.is_file():
        import trimesh

        m = trimesh.load(path, force="mesh", process=False, maintain_order=True, skip_materials=True)
        v, f = np.asarray(m.vertices), np.asarray(m.faces)
        for _ in range(subdivide):
            v, f = trimesh.remesh.subdivide(v, f)
        m = trimesh.Trimesh(v, f, process=False)
        n = np.array(m.vertex_normals, dtype=np.float64)
        bad = ~np.isfinite(n).all(1) | (np.linalg.norm(n, axis=1) < 0.5)
        n[bad] = [0.0, 1.0, 0.0]
        return np.asarray(m.vertices, dtype=np.float64), n / np.linalg.norm(n, axis=1, keepdims=True), path.name
    rng = np.random.default_rng(seed)
    n = rng.normal(size=(fallback_V * 4 ** subdivide, 3))
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    return n, n, "random sphere points"


def synthetic_bundle(points, kind: str, order: int = 5, channels: int = 3, K: int = 256, P: int = 8,
                     raw: bool = True, seed: int = 0) -> Bundle:
    """Mesh vertices, clusters = spatial patches (nearest of K centres, as k-means would give),
    planted CPCA with random values (+ the raw transfer it reconstructs)."""
    rng = np.random.default_rng(seed)
    pos, n, _ = points
    V = pos.shape[0]
    centres = pos[rng.choice(V, K, replace=False)]
    cluster = np.empty(V, np.int32)
    for s in range(0, V, 16384):
        d = ((pos[s:s + 16384, None, :] - centres[None]) ** 2).sum(-1)
        cluster[s:s + 16384] = np.argmin(d, axis=1)
    n2 = order * order
    D = channels * (n2 if kind == "diffuse" else n2 * n2)
    mean = (rng.normal(size=(K, D)) * 0.05).astype(np.float32)
    basis = np.empty((K, P, D), np.float32)
    for k in range(K):
        q, _ = np.linalg.qr(rng.normal(size=(D, P)))
        basis[k] = q.T
    weights = (rng.normal(size=(V, P)) * 0.01).astype(np.float32)
    a = {"positions": pos.astype(np.float32), "normals": n.astype(np.float32),
         "faces": np.zeros((0, 3), np.uint32), "albedo": rng.uniform(0.2, 0.8, (V, 3)).astype(np.float32),
         "cpca_cluster": cluster, "cpca_weights": weights, "cpca_mean": mean, "cpca_basis": basis}
    meta = {"kind": kind, "basis": "sh", "order": order, "channels": channels,
            "compression": {"method": "cpca", "clusters": K, "pca": P}}
    if raw:
        # the raw transfer is the CPCA reconstruction (float32), built in chunks to bound memory
        T = np.empty((V, D), np.float32)
        for s in range(0, V, 4096):
            k = cluster[s:s + 4096]
            T[s:s + 4096] = mean[k] + np.einsum("vp,vpd->vd", weights[s:s + 4096], basis[k])
        a["transfer"] = T.reshape((V, channels, n2) if kind == "diffuse" else (V, channels, n2, n2))
    return Bundle(meta, a)


def lights(order: int, count: int):
    rng = np.random.default_rng(1)
    l = rng.normal(size=(order * order, 3))
    l[0] += 3.0
    return [sh.rotation(order, rotation_about_axis([0, 1, 0], 2 * math.pi * i / count)) @ l for i in range(count)]


def baked_compressed(mesh: str, *, samples: int, bounces: int, tag: str) -> Bundle:
    """A real bake of ``mesh`` compressed by prtkit CPCA (256, 8), cached under benchmarks/out."""
    import prtkit

    out = OUT.parent
    raw_path = out / f"bench_relight_{tag}.prt"
    cpca_path = out / f"bench_relight_{tag}.cpca.prt"
    if cpca_path.exists():
        return load(cpca_path)
    shared = out / f"bench_compress_{Path(mesh).stem}-o5-s{samples}-b{bounces}-diffuse.prt"
    if shared.exists():
        raw = load(shared)
    elif raw_path.exists():
        raw = load(raw_path)
    else:
        print(f"baking {tag} ...", flush=True)
        raw = prtkit.bake(str(DATA / mesh), order=5, samples=samples, bounces=bounces, albedo=(0.8, 0.6, 0.4), seed=0)
        out.mkdir(parents=True, exist_ok=True)
        raw.save(raw_path)
    c = prtkit.compress(raw, clusters=min(256, raw.n_vertices), pca=8, seed=0, keep_raw=True)
    c.save(cpca_path)
    return c


def raw_blas_frame(b: Bundle):
    """Raw baseline kept for the growth figure: single-precision BLAS per channel, then albedo."""
    T = np.ascontiguousarray(np.moveaxis(b.transfer, 1, 0), dtype=np.float32)      # (C, V, n2)
    alb = b.albedo.astype(np.float64)

    def frame(l):
        l32 = l.astype(np.float32)
        if T.shape[0] == 1:
            out = (T[0] @ l32).astype(np.float64)
        else:
            out = np.empty((T.shape[1], 3))
            for c in range(3):
                out[:, c] = T[c] @ l32[:, c]
        out *= alb
        return out
    return frame


def raw_products(b: Bundle) -> dict:
    """The plain numpy products of the raw float32 matrix a user could write in three lines.

    ``plain_*``: the product alone, float32 ``(V, 3)`` out (grey: one GEMM ``T[:, 0, :] @ L``;
    RGB: one GEMM of the ``(V, 3 n2)`` rows against the block-diagonal lighting, or three
    strided GEMVs ``T[:, c, :] @ L[:, c]``).  ``same_f64`` / ``same_f32``: the best plain product
    times the albedo into a float64 / float32 ``(V, 3)`` buffer: the output ``Relighter.frame``
    (``out=`` float32) returns.  Each is timed; the benchmark takes the fastest plain one.
    """
    V, C, n2 = b.transfer.shape
    T = np.ascontiguousarray(b.transfer, dtype=np.float32)                # the bundle's own layout
    alb32 = np.ascontiguousarray(b.albedo, dtype=np.float32)
    o32, o64 = np.empty((V, 3), np.float32), np.empty((V, 3))
    fns = {}
    if C == 1:
        T0 = T[:, 0, :]
        fns["plain_gemm"] = lambda l: T0 @ l.astype(np.float32)
    else:
        Tf = T.reshape(V, C * n2)

        def gemm_blockdiag(l):
            L = np.zeros((3 * n2, 3), np.float32)
            for c in range(3):
                L[c * n2:(c + 1) * n2, c] = l[:, c]
            return Tf @ L

        def gemv3(l):
            l32 = l.astype(np.float32)
            for c in range(3):
                o32[:, c] = T[:, c, :] @ l32[:, c]
            return o32
        fns["plain_gemm_blockdiag"] = gemm_blockdiag
        fns["plain_gemv3"] = gemv3
    return {"fns": fns, "alb32": alb32, "o32": o32, "o64": o64}


def streaming_probe(nbytes: int = 256 << 20):
    """Bandwidth of this machine now, for information: a compiled copy of a large float32 array
    (read + write, one or two threads on disjoint halves), bytes moved / time.  Not the bound of a
    frame (that is ``stream_bound`` on the frame's own arrays): this copy's arrays miss every
    cache and its write-allocate reads are not counted."""
    from numba import njit
    from prtkit.relight.kernels import split_rows

    @njit(nogil=True, boundscheck=False)
    def _copy(src, dst, s, e):
        for i in range(s, e):
            dst[i] = src[i]

    src = np.ones(nbytes // 4, np.float32)
    dst = np.empty_like(src)
    _copy(src, dst, 0, 16)

    def run(threads):
        split_rows(_copy, src.shape[0], threads, src, dst)
    return run, 2 * src.nbytes


def diffuse_case(b: Bundle, ls, res_ratios: list, res_goals: list, label: str, *, rounds: int = 5,
                 bunny_goal: bool = True, million_goals: bool = False) -> dict:
    """Raw and CPCA diffuse frames of ``b`` against the best raw numpy product and against the
    streaming bound, timed interleaved (best of ``rounds`` rounds: the machine is shared)."""
    V = b.n_vertices
    P = int(b.arrays["cpca_weights"].shape[1])
    d = {"V": V, "channels": b.channels, "clusters": int(b.arrays["cpca_mean"].shape[0]), "pca": P,
         "auto_threads": frame_threads(V, None), "load_avg_start": load_avg(),
         "timing": "interleaved rounds, figure = fastest round (shared machine)"}
    n = len(ls)
    prod = raw_products(b)
    probe, probe_bytes = streaming_probe()
    bound_out = {"f64": np.empty((V, 3)), "f32": np.empty((V, 3), np.float32)}
    nbytes = {}
    encodings = ("float32", "float16", "snorm16", "snorm8")
    tm = {}
    for t in (1, 2):
        fns = {}
        for k, f in prod["fns"].items():
            fns[f"raw_{k}_t{t}"] = lambda i, f=f: f(ls[i % n])
            # the same output as Relighter.frame: the product times the albedo into a float64 / float32 buffer
            fns[f"raw_{k}_same_f64_t{t}"] = lambda i, f=f: np.multiply(f(ls[i % n]), prod["alb32"], out=prod["o64"])
            fns[f"raw_{k}_same_f32_t{t}"] = lambda i, f=f: np.multiply(f(ls[i % n]), prod["alb32"], out=prod["o32"])
        fns[f"bandwidth_copy_t{t}"] = lambda i, t=t: probe(t)
        raw = Relighter(b, use_compressed=False, threads=t)
        fns[f"relighter_raw_f64_t{t}"] = lambda i, r=raw: r.frame(ls[i % n])
        fns[f"relighter_raw_f32_t{t}"] = lambda i, r=raw: r.frame(ls[i % n], out=prod["o32"])
        for o, ob in bound_out.items():
            arrays = raw.streamed_arrays()
            nbytes[f"raw_{o}"] = sum(a.nbytes for a in arrays) + ob.nbytes
            fns[f"bound_raw_{o}_t{t}"] = lambda i, a=arrays, ob=ob, t=t: stream_bound(a, ob, threads=t)
        for w in encodings:
            r = Relighter(b, use_compressed=True, weights=w, threads=t)
            fns[f"cpca_{w}_f64_t{t}"] = lambda i, r=r: r.frame(ls[i % n])
            fns[f"cpca_{w}_f32_t{t}"] = lambda i, r=r: r.frame(ls[i % n], out=prod["o32"])
            if million_goals:
                # the float32-precision route (opt-in): the same arrays and float32 output, the row
                # pass in single precision; its bound is bound_{w}_f32 (the same bytes streamed)
                rp = Relighter(b, use_compressed=True, weights=w, threads=t, precision="float32")
                fns[f"cpca_{w}_f32p_t{t}"] = lambda i, r=rp: r.frame(ls[i % n], out=prod["o32"])
            for o, ob in bound_out.items():
                # the frame's own arrays, read once, and its output buffer written once
                arrays = r.streamed_arrays()
                nbytes[f"{w}_{o}"] = sum(a.nbytes for a in arrays) + ob.nbytes
                fns[f"bound_{w}_{o}_t{t}"] = lambda i, a=arrays, ob=ob, t=t: stream_bound(a, ob, threads=t)
        with threadpool_limits(limits=t, user_api="blas"):          # BLAS gets the frame's threads
            got = interleaved_times(fns, rounds=rounds, min_round_s=0.1)
        kbest = min(prod["fns"], key=lambda k: got[f"raw_{k}_t{t}"]["min_ms"])
        for o in ("f64", "f32"):
            got[f"raw_same_{o}_t{t}"] = min((got[f"raw_{k}_same_{o}_t{t}"] for k in prod["fns"]),
                                            key=lambda v: v["min_ms"])
        d[f"best_plain_product_t{t}"] = kbest
        tm.update(got)
    d["times"] = tm
    ms = {k: v["min_ms"] for k, v in tm.items()}
    tb = min((1, 2), key=lambda t: ms[f"raw_{d[f'best_plain_product_t{t}']}_t{t}"])
    plain = ms[f"raw_{d[f'best_plain_product_t{tb}']}_t{tb}"]
    # bytes each frame reads + writes (its streaming bound's traffic, measured above as bound_*)
    R = {}
    d["frame_bytes"] = nbytes
    for t in (1, 2):
        bw = probe_bytes / (ms[f"bandwidth_copy_t{t}"] * 1e-3)
        d[f"bandwidth_GBps_t{t}"] = bw / 1e9                         # information only (see the docstring)
        for k, nb in nbytes.items():
            d.setdefault(f"bound_GBps_t{t}", {})[k] = nb / (ms[f"bound_{k}_t{t}"] * 1e-3) / 1e9
    # the best CPCA route per output type (encodings and threads), and its own bound
    best = {o: min(((w, t) for w in encodings for t in (1, 2)), key=lambda wt: ms[f"cpca_{wt[0]}_{o}_t{wt[1]}"])
            for o in ("f64", "f32")}
    d["best_cpca"] = {o: f"{w} t{t}" for o, (w, t) in best.items()}
    tr = min((1, 2), key=lambda t: ms[f"relighter_raw_f64_t{t}"])
    R["relighter_raw_vs_best_plain_product"] = ratio(
        f"Relighter raw frame (float64 out, albedo, t{tr})", ms[f"relighter_raw_f64_t{tr}"],
        f"best plain numpy product {d[f'best_plain_product_t{tb}']} (float32 out, t{tb})", plain,
        what="time / time: <= 1 is at BLAS speed")
    R["relighter_raw_vs_raw_same_output"] = ratio(
        f"Relighter raw frame (float64 out, albedo, t{tr})", ms[f"relighter_raw_f64_t{tr}"],
        "best numpy raw product x albedo into a float64 buffer", min(ms["raw_same_f64_t1"], ms["raw_same_f64_t2"]),
        what="time / time, the same output")
    R["relighter_raw_f32_vs_best_plain_product"] = ratio(
        "Relighter raw frame (out= float32, albedo)", min(ms["relighter_raw_f32_t1"], ms["relighter_raw_f32_t2"]),
        "best plain numpy product (float32 out)", plain, what="time / time")
    for o in ("f64", "f32"):
        w, t = best[o]
        same = min(ms[f"raw_same_{o}_t1"], ms[f"raw_same_{o}_t2"])
        R[f"cpca_{o}_vs_raw_same_output"] = ratio(
            f"best numpy raw product x albedo into a {o} buffer", same,
            f"Relighter CPCA {w} t{t} ({o} out)", ms[f"cpca_{w}_{o}_t{t}"], what="speed-up (ms / ms)")
        R[f"cpca_{o}_vs_best_plain_product"] = ratio(
            "best plain numpy product (float32 out, no albedo)", plain,
            f"Relighter CPCA {w} t{t} ({o} out)", ms[f"cpca_{w}_{o}_t{t}"], what="speed-up (ms / ms)")
        R[f"cpca_{o}_vs_its_streaming_bound"] = ratio(
            f"Relighter CPCA {w} t{t} ({o} out)", ms[f"cpca_{w}_{o}_t{t}"],
            f"its streaming bound: one compiled pass reading its arrays ({nbytes[f'{w}_{o}']} B with the output) and "
            f"writing its output (t{t}, same rounds)", ms[f"bound_{w}_{o}_t{t}"],
            what="frame time over streaming bound (>= 1 but for noise)")
    if million_goals:
        w, t = min(((w, t) for w in encodings for t in (1, 2)), key=lambda wt: ms[f"cpca_{wt[0]}_f32p_t{wt[1]}"])
        d["best_cpca"]["f32p"] = f"{w} t{t}"
        R["cpca_f32p_vs_its_streaming_bound"] = ratio(
            f"Relighter CPCA {w} t{t}, float32-precision route (precision='float32', f32 out)",
            ms[f"cpca_{w}_f32p_t{t}"],
            f"its streaming bound: one compiled pass reading its arrays ({nbytes[f'{w}_f32']} B with the output) and "
            f"writing its float32 output (t{t}, same rounds)", ms[f"bound_{w}_f32_t{t}"],
            what="frame time over streaming bound (>= 1 but for noise)")
    for o in ("f64", "f32"):
        t = min((1, 2), key=lambda t: ms[f"relighter_raw_{o}_t{t}"])
        R[f"relighter_raw_{o}_vs_its_streaming_bound"] = ratio(
            f"Relighter raw frame t{t} ({o} out)", ms[f"relighter_raw_{o}_t{t}"],
            f"its streaming bound (transfer + albedo read, output written, t{t}, same rounds)",
            ms[f"bound_raw_{o}_t{t}"], what="frame time over streaming bound")
    R["cpca_float32_default_vs_raw_same_output"] = ratio(
        "best numpy raw product x albedo into a float64 buffer", min(ms["raw_same_f64_t1"], ms["raw_same_f64_t2"]),
        "Relighter CPCA default (float32 weights, float64 out, auto threads)",
        ms[f"cpca_float32_f64_t{d['auto_threads']}"], what="speed-up (ms / ms)")
    # the one-shot reference against the engine it caches, in the same interleaved rounds (both
    # figures the fastest round: a median over a fastest round would charge the load to one side)
    r_def = Relighter(b, use_compressed=True)
    got = interleaved_times({"exit_radiance": lambda i: b.exit_radiance(ls[i % n]),
                             "frame": lambda i: r_def.frame(ls[i % n])}, rounds=rounds, min_round_s=0.1)
    tm["bundle_exit_radiance_cpca"] = got["exit_radiance"]
    tm["relighter_frame_cpca_default"] = got["frame"]
    R["exit_radiance_vs_frame"] = ratio("Bundle.exit_radiance (CPCA)", got["exit_radiance"]["min_ms"],
                                        "Relighter.frame (CPCA, default), same rounds", got["frame"]["min_ms"])
    d["ratios"] = R
    for k, v in R.items():
        res_ratios.append({"name": f"{label}.{k}", **v})
    res_goals.append(goal(f"{label}: Relighter raw frame not slower than the best numpy product writing the same output",
                          R["relighter_raw_vs_raw_same_output"]["value"], "<=", 1.0,
                          figure=f"{label}.relighter_raw_vs_raw_same_output"))
    res_goals.append(goal(f"{label}: Relighter raw frame not slower than the best plain numpy product (same threads)",
                          R["relighter_raw_vs_best_plain_product"]["value"], "<=", 1.0,
                          figure=f"{label}.relighter_raw_vs_best_plain_product"))
    if bunny_goal:
        res_goals.append(goal(f"{label}: CPCA >= 2x the best raw product writing the same (float64) output",
                              R["cpca_f64_vs_raw_same_output"]["value"], ">=", 2.0,
                              figure=f"{label}.cpca_f64_vs_raw_same_output"))
    if million_goals:
        res_goals.append(goal(f"{label}: CPCA frame <= 1.5x its own streaming bound",
                              R["cpca_f32_vs_its_streaming_bound"]["value"], "<=", 1.5,
                              figure=f"{label}.cpca_f32_vs_its_streaming_bound"))
        res_goals.append(goal(f"{label}: CPCA frame, float32-precision route (Relighter(precision='float32'), "
                              f"float32 out; opt-in, within 7 x 2^-24 of the sum of |terms|) <= 1.5x its own "
                              f"streaming bound", R["cpca_f32p_vs_its_streaming_bound"]["value"], "<=", 1.5,
                              figure=f"{label}.cpca_f32p_vs_its_streaming_bound"))
        res_goals.append(goal(f"{label}: CPCA >= 2.5x the best raw product writing the same (float64) output",
                              R["cpca_f64_vs_raw_same_output"]["value"], ">=", 2.5,
                              figure=f"{label}.cpca_f64_vs_raw_same_output"))
        res_goals.append(goal(f"{label}: CPCA >= 3x the best raw product writing the same float32 output",
                              R["cpca_f32_vs_raw_same_output"]["value"], ">=", 3.0,
                              figure=f"{label}.cpca_f32_vs_raw_same_output"))
    res_goals.append(goal(f"{label}: Bundle.exit_radiance within 1.5x of Relighter.frame",
                          R["exit_radiance_vs_frame"]["value"], "<=", 1.5, figure=f"{label}.exit_radiance_vs_frame"))
    # error of each in-memory encoding against the float64 reconstruction (the tests bound it)
    ref = b.albedo * np.einsum("vcn,nc->vc", np.broadcast_to(b.reconstruct().reshape(V, b.channels, -1),
                                                              (V, 3, b.n_coeffs)) if b.channels == 1 else
                               b.reconstruct().reshape(V, 3, -1), ls[0])
    d["max_rel_error_vs_float64_reference"] = {
        w: float(np.abs(Relighter(b, use_compressed=True, weights=w).frame(ls[0]) - ref).max() / np.abs(ref).max())
        for w in encodings}
    d["load_avg_end"] = load_avg()
    print(f"{label}: V={V} C={b.channels}: best plain raw product {plain:.3f} ms, Relighter raw "
          f"{ms[f'relighter_raw_f64_t{tr}']:.3f} ms (x{R['relighter_raw_vs_best_plain_product']['value']:.2f}); "
          f"CPCA f64 {d['best_cpca']['f64']} x{R['cpca_f64_vs_raw_same_output']['value']:.2f} the same-output raw, "
          f"{R['cpca_f64_vs_its_streaming_bound']['value']:.2f}x its bound; CPCA f32 {d['best_cpca']['f32']} "
          f"x{R['cpca_f32_vs_raw_same_output']['value']:.2f}, {R['cpca_f32_vs_its_streaming_bound']['value']:.2f}x "
          f"its bound; raw {R['relighter_raw_f64_vs_its_streaming_bound']['value']:.2f}x its bound; copy bandwidth "
          f"{d['bandwidth_GBps_t1']:.1f}/{d['bandwidth_GBps_t2']:.1f} GB/s (information); load {load_avg()}", flush=True)
    return d


def glossy_bundles(quick: bool):
    """The real glossy bake (order 5, shadowed, grey transfer: C = 1) of the bunny (spot with
    --quick), its CPCA (256, 8) with both forms (incident + exit for the default Phong BRDF), and
    the exit form for GGX roughness 0.3 next to the same incident form; cached under benchmarks/out."""
    import prtkit
    from prtkit.compression.glossy_exit import compress_exit
    from prtkit.relight import resolve_brdf

    mesh = "spot.obj" if quick else "stanford-bunny.obj"
    stem = Path(mesh).stem
    out = OUT.parent
    out.mkdir(parents=True, exist_ok=True)
    raw_path, cpca_path = out / f"bench_relight_{stem}-glossy.prt", out / f"bench_relight_{stem}-glossy.cpca.prt"
    ggx_path = out / f"bench_relight_{stem}-glossy-ggx03.cpca.prt"
    info = {"mesh": mesh, "bake": "order 5, 512 samples, shadowed, no bounces (grey transfer), albedo (0.8, 0.6, 0.4)"}
    if raw_path.exists():
        raw = load(raw_path)
    else:
        t0 = time.perf_counter()
        raw = prtkit.bake(str(DATA / mesh), order=5, samples=512, bounces=0, glossy=True, albedo=(0.8, 0.6, 0.4),
                          seed=0, workers=2)
        info["bake_s"] = time.perf_counter() - t0
        raw.save(raw_path)
    K = min(256, raw.n_vertices)
    if cpca_path.exists():
        cp = load(cpca_path)
    else:
        t0 = time.perf_counter()
        cp = prtkit.compress(raw, clusters=K, pca=8, seed=0, glossy_form="exit")      # Phong (library default)
        info["compress_both_forms_s"] = time.perf_counter() - t0
        cp.save(cpca_path)
    if ggx_path.exists():
        gg = load(ggx_path)
    else:
        brdf = resolve_brdf(None, brdf="ggx", roughness=0.3)
        arrays, ex = compress_exit(raw, brdf, "cpca", K, 8, seed=0)
        meta = dict(cp.meta)
        meta["compression"] = {**cp.meta["compression"], "exit": ex}
        meta["brdf"] = brdf.as_meta()
        gg = Bundle(meta, {**{k: v for k, v in cp.arrays.items() if not k.startswith("exit_")}, **arrays})
        gg.save(ggx_path)
    info["incident_relative_squared_error"] = cp.meta["compression"]["relative_squared_error"]
    info["exit_phong_relative_squared_error_of_exit_signal"] = cp.meta["compression"]["exit"]["relative_squared_error"]
    info["exit_ggx03_relative_squared_error_of_exit_signal"] = gg.meta["compression"]["exit"]["relative_squared_error"]
    return raw, cp, gg, info


def orbit_cameras(pos: np.ndarray, count: int, degrees: float = 360.0) -> list:
    """Camera positions on a circle around the mesh (2.5 bounding diagonals away, 12 deg up)."""
    lo, hi = pos.min(0), pos.max(0)
    c, r = (lo + hi) / 2, 2.5 * np.linalg.norm(hi - lo)
    e = math.radians(12.0)
    return [c + r * np.array([math.cos(a) * math.cos(e), math.sin(e), math.sin(a) * math.cos(e)])
            for a in np.radians(np.linspace(0.0, degrees, count, endpoint=False))]


def glossy_errors(raw: Bundle, cp: Bundle, brdf: dict, ls, cams) -> dict:
    """Relative RMS error against the raw exit radiance (raw transfer, incident form) over views x
    lightings: total exit radiance and its specular part, CPCA exit / CPCA incident / raw exit.
    ``brdf`` (Relighter keywords) is the BRDF of every route and of the reference."""
    ref_r = Relighter(raw, use_compressed=False, glossy_form="incident", **brdf)
    routes = {"cpca_exit": Relighter(cp, glossy_form="exit", **brdf),
              "cpca_incident": Relighter(cp, glossy_form="incident", **brdf),
              "raw_exit": Relighter(raw, use_compressed=False, glossy_form="exit", **brdf)}
    acc = {k: np.zeros(4) for k in routes}
    alb = raw.albedo.astype(np.float64)
    for cam in cams:
        for l in ls:
            ri, rs = ref_r.frame_terms(l, camera_position=cam)
            ref = alb * ri + rs
            for k, r in routes.items():
                i, s = r.frame_terms(l, camera_position=cam)
                acc[k] += [((alb * i + s - ref) ** 2).sum(), (ref ** 2).sum(), ((s - rs) ** 2).sum(), (rs ** 2).sum()]
    return {k: {"relative_rms_total": float(math.sqrt(a[0] / a[1])), "relative_rms_specular": float(math.sqrt(a[2] / a[3]))}
            for k, a in acc.items()} | {"views": len(cams), "lightings": len(ls),
                                       "reference": "Relighter raw transfer, incident form (float32 BLAS)"}


def interleaved_times(fns: dict, rounds: int = 9, min_round_s: float = 0.15) -> dict:
    """Per-call ms of each ``fn(i)``, measured round-robin so that every route sees the same load.

    Each round runs every function once untimed (so a fixed-camera route has its view set), then
    for at least ``min_round_s`` (and at least 2 calls); the figure is the median over rounds of the round's mean per
    call (``ms``), with the fastest round (``min_ms``), the rounds and the load average around.
    """
    per = {k: [] for k in fns}
    calls = {k: 0 for k in fns}
    la0 = load_avg()
    for k, f in fns.items():
        f(0)
    for _ in range(rounds):
        for k, f in fns.items():
            f(calls[k])                    # untimed: a fixed camera's view is set before its round
            calls[k] += 1
            t0, c = time.perf_counter(), 0
            while c < 2 or time.perf_counter() - t0 < min_round_s:
                f(calls[k] + c)
                c += 1
            per[k].append((time.perf_counter() - t0) / c * 1e3)
            calls[k] += c
    return {k: {"ms": float(np.median(v)), "min_ms": float(min(v)), "rounds": len(v), "calls": calls[k],
                "spread": float((max(v) - min(v)) / np.median(v)), "load_avg": [la0, load_avg()]} for k, v in per.items()}


def glossy_case(points, ls, res_ratios, res_goals, quick: bool) -> dict:
    raw, cp, gg, info = glossy_bundles(quick)
    V = raw.n_vertices
    g = {"V": V, "clusters": int(cp.arrays["cpca_mean"].shape[0]), "pca": int(cp.arrays["cpca_weights"].shape[1]),
         "channels": raw.channels, "order": raw.order, "data": "real glossy bake, prtkit CPCA", **info,
         "load_avg_start": load_avg()}
    # --- error of each form against the raw exit radiance: 8 views x 6 lightings
    cams_err = orbit_cameras(raw.positions.astype(np.float64), 8)
    ls_err = ls[::8]
    g["errors_phong"] = glossy_errors(raw, cp, {"brdf": "phong"}, ls_err, cams_err)
    g["errors_ggx_roughness_0.3"] = glossy_errors(raw, gg, {"brdf": "ggx", "roughness": 0.3}, ls_err, cams_err)
    g["brdf_phong"] = cp.meta["brdf"]
    g["brdf_ggx"] = gg.meta["brdf"]
    # --- per-frame time (Phong), side by side: each moving-camera frame has a new camera position
    cams = orbit_cameras(raw.positions.astype(np.float64), 720, degrees=360.0)
    rx = Relighter(cp, glossy_form="exit", camera_position=cams[0])
    ri = Relighter(cp, glossy_form="incident", camera_position=cams[0])
    rr = Relighter(raw, use_compressed=False, glossy_form="incident", camera_position=cams[0])
    rre = Relighter(raw, use_compressed=False, glossy_form="exit", camera_position=cams[0])
    g["threads"] = rx.threads
    g["default_form"] = "exit" if Relighter(cp, camera_position=cams[0])._exit is not None else "incident"
    n, nc = len(ls), len(cams)
    routes = {"cpca_exit": rx, "cpca_incident": ri, "raw_incident": rr, "raw_exit": rre}
    fns = {}
    for name, r in routes.items():
        fns[f"{name}_moving_camera"] = lambda i, r=r: r.frame(ls[i % n], camera_position=cams[(i * 7) % nc])
        fns[f"{name}_fixed_camera"] = lambda i, r=r: r.frame(ls[i % n], camera_position=cams[0])
    with threadpool_limits(limits=rx.threads, user_api="blas"):          # raw BLAS gets the CPCA kernel's threads
        tm = interleaved_times(fns, rounds=3 if quick else 9)
    g["times"] = tm
    ms = {k: v["ms"] for k, v in tm.items()}
    R = {"cpca_exit_vs_raw_moving_camera": ratio("raw glossy frame (incident form), moving camera", ms["raw_incident_moving_camera"],
                                                 "CPCA exit-form frame, moving camera", ms["cpca_exit_moving_camera"],
                                                 what="speed-up of CPCA exit form over raw"),
         "cpca_exit_vs_cpca_incident_moving_camera": ratio("CPCA incident-form frame, moving camera", ms["cpca_incident_moving_camera"],
                                                           "CPCA exit-form frame, moving camera", ms["cpca_exit_moving_camera"],
                                                           what="speed-up of the exit form over the incident form"),
         "cpca_incident_vs_raw_moving_camera": ratio("raw glossy frame (incident form), moving camera", ms["raw_incident_moving_camera"],
                                                     "CPCA incident-form frame, moving camera", ms["cpca_incident_moving_camera"]),
         "cpca_exit_vs_raw_exit_moving_camera": ratio("raw exit-form frame (BLAS exit vectors), moving camera", ms["raw_exit_moving_camera"],
                                                      "CPCA exit-form frame, moving camera", ms["cpca_exit_moving_camera"]),
         "cpca_exit_vs_best_raw_moving_camera": ratio(
             "best raw glossy frame (the faster of the BLAS incident and BLAS exit forms), moving camera",
             min(ms["raw_incident_moving_camera"], ms["raw_exit_moving_camera"]),
             "CPCA exit-form frame, moving camera", ms["cpca_exit_moving_camera"], what="speed-up (ms / ms)"),
         "cpca_exit_vs_raw_fixed_camera": ratio("raw glossy frame (incident form), fixed camera", ms["raw_incident_fixed_camera"],
                                                "CPCA exit-form frame, fixed camera", ms["cpca_exit_fixed_camera"]),
         "cpca_exit_vs_cpca_incident_fixed_camera": ratio("CPCA incident-form frame, fixed camera", ms["cpca_incident_fixed_camera"],
                                                          "CPCA exit-form frame, fixed camera", ms["cpca_exit_fixed_camera"]),
         "error_exit_over_incident_phong": ratio("CPCA exit form relative RMS error (total)", g["errors_phong"]["cpca_exit"]["relative_rms_total"],
                                                 "CPCA incident form relative RMS error (total)", g["errors_phong"]["cpca_incident"]["relative_rms_total"],
                                                 what="error ratio, Phong, same (K, P)"),
         "error_exit_over_incident_ggx03": ratio("CPCA exit form relative RMS error (total)", g["errors_ggx_roughness_0.3"]["cpca_exit"]["relative_rms_total"],
                                                 "CPCA incident form relative RMS error (total)", g["errors_ggx_roughness_0.3"]["cpca_incident"]["relative_rms_total"],
                                                 what="error ratio, GGX roughness 0.3, same (K, P)")}
    g["ratios"] = R
    for k, v in R.items():
        res_ratios.append({"name": f"glossy_bunny.{k}", **v})
    label = "glossy CPCA(256,8) bunny" if not quick else "glossy CPCA(256,8) spot (quick)"
    res_goals.append(goal(f"{label}, moving camera: <= 10 ms per frame (exit form)", ms["cpca_exit_moving_camera"],
                          "<=", 10.0, figure="glossy_bunny.times.cpca_exit_moving_camera.ms"))
    res_goals.append(goal(f"{label}, moving camera: >= 3x faster than raw glossy (exit form)",
                          R["cpca_exit_vs_raw_moving_camera"]["value"], ">=", 3.0, figure="glossy_bunny.cpca_exit_vs_raw_moving_camera"))
    res_goals.append(goal(f"{label}, moving camera: CPCA exit form >= 3x the best raw glossy frame",
                          R["cpca_exit_vs_best_raw_moving_camera"]["value"], ">=", 3.0,
                          figure="glossy_bunny.cpca_exit_vs_best_raw_moving_camera"))
    res_goals.append(goal(f"{label}, moving camera: <= 10 ms per frame (incident form)", ms["cpca_incident_moving_camera"],
                          "<=", 10.0, figure="glossy_bunny.times.cpca_incident_moving_camera.ms"))
    g["load_avg_end"] = load_avg()
    e_p, e_g = g["errors_phong"], g["errors_ggx_roughness_0.3"]
    print(f"glossy: V={V}: moving camera CPCA exit {ms['cpca_exit_moving_camera']:.2f} ms, CPCA incident "
          f"{ms['cpca_incident_moving_camera']:.2f} ms, raw {ms['raw_incident_moving_camera']:.2f} ms, raw exit "
          f"{ms['raw_exit_moving_camera']:.2f} ms; fixed: {ms['cpca_exit_fixed_camera']:.2f} / {ms['cpca_incident_fixed_camera']:.2f} / "
          f"{ms['raw_incident_fixed_camera']:.2f} ms; error (total, specular) Phong exit {e_p['cpca_exit']['relative_rms_total']:.4f}, "
          f"{e_p['cpca_exit']['relative_rms_specular']:.4f} incident {e_p['cpca_incident']['relative_rms_total']:.4f}, "
          f"{e_p['cpca_incident']['relative_rms_specular']:.4f}; GGX 0.3 exit {e_g['cpca_exit']['relative_rms_total']:.4f} "
          f"incident {e_g['cpca_incident']['relative_rms_total']:.4f} raw exit {e_g['raw_exit']['relative_rms_total']:.4f}; "
          f"load {load_avg()}", flush=True)
    return g


def growth_case(ls, res_goals, quick: bool) -> dict:
    sets = [("spot", mesh_points("spot.obj", fallback_V=2930)), ("bunny", mesh_points("stanford-bunny.obj")),
            ("ogre", mesh_points("ogre.obj", fallback_V=62194))]
    if not quick:
        sets += [("ogre subdivided once", mesh_points("ogre.obj", subdivide=1, fallback_V=62194)),
                 ("ogre subdivided twice", mesh_points("ogre.obj", subdivide=2, fallback_V=62194))]
    grow = {"mesh": [], "V": [], "cpca_ms": [], "raw_blas_ms": [], "threads": [], "timing": []}
    n = len(ls)
    for name, pts in sets:
        bs = synthetic_bundle(pts, "diffuse", seed=2)
        r = Relighter(bs, use_compressed=True)
        base = raw_blas_frame(bs)
        tc = stable_time(lambda i: r.frame(ls[i % n]), max_batches=8)
        with threadpool_limits(limits=r.threads, user_api="blas"):     # same threads as the CPCA frame
            tr = stable_time(lambda i: base(ls[i % n]), max_batches=8)
        grow["mesh"].append(name)
        grow["V"].append(bs.n_vertices)
        grow["cpca_ms"].append(tc["ms"])
        grow["raw_blas_ms"].append(tr["ms"])
        grow["threads"].append(r.threads)
        grow["timing"].append({"cpca": tc, "raw": tr})
        print(f"  growth {name}: V={bs.n_vertices} CPCA {tc['ms']:.3f} ms ({r.threads} thr), raw BLAS {tr['ms']:.3f} ms, load {load_avg()}", flush=True)
        del bs, r, base
    grow["cpca_fit"] = fit_exponent(grow["V"], grow["cpca_ms"])
    grow["raw_blas_fit"] = fit_exponent(grow["V"], grow["raw_blas_ms"])
    return grow


def plot_growth(grow: dict, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(4.6, 3.4))
    x = np.asarray(grow["V"], float)
    for key, lab in (("cpca_ms", "CPCA (256, 8)"), ("raw_blas_ms", "raw, BLAS sgemv")):
        fit = grow["cpca_fit" if key == "cpca_ms" else "raw_blas_fit"]
        ax.loglog(x, grow[key], "o-", label=f"{lab}: V^{fit['exponent']:.2f} (rms {fit['rms_residual_log']:.2f})")
    ax.set_xlabel("vertices")
    ax.set_ylabel("ms per frame")
    ax.set_title("diffuse RGB order 5, one frame", fontsize=9)
    ax.legend(fontsize=7)
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=80)
    plt.close(fig)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="spot instead of the bunny; three growth sizes")
    args = ap.parse_args(argv)
    order = 5
    res: dict = {"machine": {"python": sys.version.split()[0], "platform": platform.platform(),
                             "cpus": os.cpu_count(), "load_avg_start": load_avg(),
                             "note": "shared machine: other jobs run at the same time; see load_avg per timing"},
                 "quick": args.quick, "order": order}
    ratios: list = []
    goals: list = []
    ls = lights(order, 48)
    mesh = "spot.obj" if args.quick else "stanford-bunny.obj"
    stem = Path(mesh).stem
    rgb = baked_compressed(mesh, samples=256 if args.quick else 512, bounces=2, tag=f"{stem}-rgb")
    mono = baked_compressed(mesh, samples=256, bounces=0, tag=f"{stem}-mono")
    label = "spot" if args.quick else "bunny"
    res["diffuse_rgb"] = diffuse_case(rgb, ls, ratios, goals, f"diffuse_{label}_rgb")
    res["diffuse_mono"] = diffuse_case(mono, ls, ratios, goals, f"diffuse_{label}_mono")
    del rgb, mono
    if not args.quick:
        # the 1M-row case: grey transfer (C = 1, RGB lighting), planted CPCA(256, 8)
        big = synthetic_bundle(mesh_points("ogre.obj", subdivide=2, fallback_V=62194), "diffuse", channels=1, seed=2)
        res["diffuse_million"] = diffuse_case(big, ls, ratios, goals, "diffuse_million_grey", bunny_goal=False,
                                              million_goals=True)
        del big
    res["glossy_bunny"] = glossy_case(mesh_points("stanford-bunny.obj"), ls, ratios, goals, args.quick)
    grow = growth_case(ls, goals, args.quick)
    res["growth"] = grow
    ratios.append({"name": "growth.raw_vs_cpca_at_largest_V",
                   **ratio("raw BLAS frame at the largest V", grow["raw_blas_ms"][-1], "CPCA frame at the largest V",
                           grow["cpca_ms"][-1])})
    plot_growth(grow, OUT.parent / "relight_growth.png")
    res["plots"] = ["relight_growth.png"]
    res["ratios"] = ratios
    res["goals"] = goals
    res["machine"]["load_avg_end"] = load_avg()
    OUT.parent.mkdir(parents=True, exist_ok=True)
    OUT.write_text(json.dumps(res, indent=1))
    print(f"wrote {OUT}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
