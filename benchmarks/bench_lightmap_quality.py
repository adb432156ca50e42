"""Lightmap quality (issue 23): seam stitching and denoising of texel bakes - what they buy, what they cost.

Run:  .venv/bin/python benchmarks/bench_lightmap_quality.py [--quick]

1. **Seams** - spot (``../shared/data/meshes/spot.obj``, 5,856 faces, charted by xatlas) baked per
   texel at 256^2 (128^2 with ``--quick``), order 3, 256 samples, 1 bounce.  Under a fixed light
   (a clamped-cosine sky around (0.3, 0.8, 0.5) plus a constant, SH order 3) the radiance
   ``albedo x T.l`` is looked up on both sides of every seam edge at 8 points per texel (not the
   stitch's own points), (a) with the CPU renderer's stencil (:func:`prtkit.atlas.texel_stencil`)
   and (b) as the viewer does it, hardware-style bilinear filtering of the dilated atlas image
   (:func:`prtkit.atlas.stencil.rows_to_image`); the largest and the 99th-percentile jump before
   and after ``stitch_seams``.  Goal: largest jump after <= 1/10 of before.
2. **Cost** - the bake's wall time (same process, xatlas included) against the time of the
   lightmap filters as the bake runs them (:func:`prtkit.baking.lightmap_filters.filter_texel_transfer`:
   seam finding, the stitch's sparse solve, the a-trous levels, on the transfer and
   ``transfer_direct``), default denoise level.  Goal: filters <= 10 % of the bake.
3. **Noise** - the held scene: a ball (radius 0.5, centre 1 above the floor) over a 3 x 3
   two-triangle floor, 96^2 atlas, order 3, shadowed (no bounce), baked with 256, 1024 and 16,384
   samples (the reference).  Relative RMS error of the transfer against the reference, raw and
   denoised as the bake denoises (levels 1 and 2: visibility guide, unshadowed prior), and level 1
   without the prior (what the prior buys).  Goal: 256 samples + denoising (default level) <= the error of 1024
   samples raw.  **Contact-shadow sharpness**: the floor's occlusion ``2 sqrt(pi) T_0`` against the
   analytic ``1 - r^2 h / d^3`` (d the distance to the ball's centre): the shadow's depth at its
   centre (analytic 0.25) and the radius where it is half as deep (analytic 0.766), raw and denoised.

JSON: benchmarks/out/bench_lightmap_quality.json with ``goals`` (figure, target, met).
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
from benchlib import goal, load_avg, ratio  # noqa: E402

OUT = HERE / "out"
SPOT = HERE.parent.parent / "shared" / "data" / "meshes" / "spot.obj"
R_BALL, H_BALL, FLOOR_HALF = 0.5, 1.0, 1.5
C0 = 2.0 * math.sqrt(math.pi)


def _rows(scene, texels: int):
    """(mesh, TexelRows) of a scene exactly as the bake lays them out."""
    from prtkit.baking.options import BakeOptions
    from prtkit.baking.texels import texel_rows
    from prtkit.mesh import load_mesh, resolve_albedo

    m = load_mesh(scene)
    return m, texel_rows(m, resolve_albedo(m, BakeOptions().albedo_spec), texels)


def _light(order: int) -> np.ndarray:
    """(order^2,) a fixed light: a clamped-cosine sky around (0.3, 0.8, 0.5) plus a constant 0.2."""
    from prtkit.sh.zonal import clamped_cosine_zh, rotate_zonal

    d = np.array([0.3, 0.8, 0.5]) / np.linalg.norm([0.3, 0.8, 0.5])
    l = rotate_zonal(clamped_cosine_zh(order), d) / math.pi * 4.0
    l[0] += 0.2 * C0
    return l


def _viewer_lookup(radiance, rows, face, bary) -> np.ndarray:
    """Hardware-style bilinear filtering of the dilated atlas image (what the viewer's sampler does,
    clamp to edge, no renormalisation) at surface points ``face (P,)``, ``bary (P, 3)``."""
    from prtkit.atlas.stencil import rows_to_image

    a = rows.atlas
    img, _ = rows_to_image(radiance, rows.samples.texel_coords, a.width, a.height)
    uv = np.einsum("pk,pkd->pd", bary, rows.corner_uv[face])
    fx = np.clip(uv[:, 0] * a.width - 0.5, 0, a.width - 1)
    fy = np.clip((1 - uv[:, 1]) * a.height - 0.5, 0, a.height - 1)
    x0, y0 = np.floor(fx).astype(int), np.floor(fy).astype(int)
    x1, y1 = np.minimum(x0 + 1, a.width - 1), np.minimum(y0 + 1, a.height - 1)
    ax, ay = fx - x0, fy - y0
    return ((1 - ax) * (1 - ay) * img[y0, x0] + ax * (1 - ay) * img[y0, x1] + (1 - ax) * ay * img[y1, x0]
            + ax * ay * img[y1, x1])


def _jumps(radiance, rows, seams) -> dict:
    """Largest and 99th-percentile |side 0 - side 1| across seams, renderer and viewer lookups."""
    from prtkit.baking.stitch import seam_jumps, seam_points

    r = seam_jumps(radiance, rows, seams, per_texel=8.0, shift=0.25)
    edge, t, _ = seam_points(seams, 8.0, 0.25)
    v = [_viewer_lookup(radiance, rows, seams.face[edge, s], seams.barycentrics(edge, t, s)) for s in (0, 1)]
    vj = np.abs(v[0] - v[1])
    return {"renderer_max": float(r.max()), "renderer_p99": float(np.percentile(r, 99)),
            "viewer_max": float(vj.max()), "viewer_p99": float(np.percentile(vj, 99)),
            "mean_radiance": float(np.mean(radiance))}


def seams_and_cost(texels: int) -> dict:
    """Part 1 and 2: spot's seam jumps before/after stitching, and the filters' time against the bake's."""
    import prtkit
    from prtkit.atlas.seams import seam_edges
    from prtkit.baking.lightmap_filters import filter_texel_transfer
    from prtkit.baking.options import BakeOptions

    kw = dict(order=3, samples=256, texels=texels, bounces=1, workers=2)
    la0 = load_avg()
    t0 = time.perf_counter()
    b = prtkit.bake(str(SPOT), **kw)
    bake_s = time.perf_counter() - t0
    m, rows = _rows(str(SPOT), texels)
    assert np.array_equal(rows.samples.texel_coords, b.texel_coords)
    opts = BakeOptions(stitch_seams=True, denoise=True, **kw)
    times = []
    for _ in range(3):
        t0 = time.perf_counter()
        T, D, info = filter_texel_transfer(rows, m, opts, b.transfer, b.arrays["transfer_direct"])
        times.append(time.perf_counter() - t0)
    st_only = BakeOptions(stitch_seams=True, **kw)
    t0 = time.perf_counter()
    Ts, _, _ = filter_texel_transfer(rows, m, st_only, b.transfer, b.arrays["transfer_direct"])
    stitch_s = time.perf_counter() - t0
    seams = seam_edges(rows.atlas, m.positions, m.normals)
    l = _light(3)
    alb = b.albedo.astype(np.float64)

    def radiance(tr):
        return np.einsum("rcq,q->rc", tr.astype(np.float64), l).mean(axis=1) * alb.mean(axis=1)

    before, after = _jumps(radiance(b.transfer), rows, seams), _jumps(radiance(Ts), rows, seams)
    both = _jumps(radiance(T), rows, seams)
    return {"mesh": "spot.obj", "faces": int(m.faces.shape[0]), "texels": texels, "rows": int(b.n_rows),
            "charts": int(rows.atlas.n_charts), "seam_edges": seams.n_edges, "bake": kw, "bake_s": bake_s,
            "filters_s_best": min(times), "filters_s": times, "stitch_only_s": stitch_s, "filter_info": info,
            "jumps_before": before, "jumps_after_stitch": after, "jumps_after_denoise_and_stitch": both,
            "load_avg": [la0, load_avg()]}


def _ball_scene():
    import trimesh

    h = FLOOR_HALF
    floor = trimesh.Trimesh([[-h, 0, h], [h, 0, h], [h, 0, -h], [-h, 0, -h]], [[0, 1, 2], [0, 2, 3]], process=False)
    ball = trimesh.creation.icosphere(subdivisions=4, radius=R_BALL)
    ball.apply_translation([0.0, H_BALL, 0.0])
    return [floor, ball]


def _shadow(occlusion, r) -> dict:
    """Depth at the centre (mean of r < 0.1) and the radius where the shadow is half that deep."""
    depth = 1.0 - float(np.mean(occlusion[r < 0.1]))
    edges = np.arange(0.0, 1.6, 0.05)
    mids, prof = [], []
    for lo, hi in zip(edges[:-1], edges[1:]):
        k = (r >= lo) & (r < hi)
        if k.any():
            mids.append(0.5 * (lo + hi))
            prof.append(1.0 - float(np.mean(occlusion[k])))
    prof, mids = np.array(prof), np.array(mids)
    below = np.flatnonzero(prof < 0.5 * depth)
    half = float("nan")
    if below.size and below[0] > 0:
        i = below[0]
        half = float(np.interp(0.5 * depth, [prof[i], prof[i - 1]], [mids[i], mids[i - 1]]))
    return {"depth": depth, "half_depth_radius": half}


def noise(texels: int, ref_samples: int) -> dict:
    """Part 3: 256 + denoising against 1024 samples, errors against a ``ref_samples`` bake."""
    import prtkit
    from prtkit.baking.denoise import denoise_rows, unshadowed_transfer, visibility_guide

    scene = _ball_scene()
    out: dict = {"scene": f"ball r={R_BALL} at h={H_BALL} over a {2 * FLOOR_HALF:g} x {2 * FLOOR_HALF:g} floor",
                 "texels": texels, "order": 3, "reference_samples": ref_samples}
    T, secs = {}, {}
    for S in (256, 1024, ref_samples):
        t0 = time.perf_counter()
        T[S] = prtkit.bake(scene, order=3, samples=S, texels=texels, workers=2).transfer.astype(np.float64)
        secs[S] = time.perf_counter() - t0
    m, rows = _rows(scene, texels)
    ref = T[ref_samples]
    p = rows.samples.positions
    floor = np.abs(p[:, 1]) < 1e-9
    r = np.linalg.norm(p[floor][:, [0, 2]], axis=1)
    d = np.sqrt(r ** 2 + H_BALL ** 2)
    analytic = 1.0 - R_BALL ** 2 * H_BALL / d ** 3

    def err(x):
        return float(np.sqrt(np.mean((x - ref) ** 2) / np.mean(ref ** 2)))

    def shadow(x):
        occ = C0 * x[floor, 0, 0]
        s = _shadow(occ, r)
        near = r < 1.0
        s["rms_vs_analytic_r_lt_1"] = float(np.sqrt(np.mean((occ[near] - analytic[near]) ** 2)))
        return s

    prior = unshadowed_transfer(rows.samples.normals, 3)[:, None, :]
    variants = {"analytic": {"shadow": _shadow(analytic, r)}}
    for S in (256, 1024, ref_samples):
        variants[f"{S}"] = {"error": err(T[S]), "shadow": shadow(T[S]), "bake_s": secs[S]}
        if S == ref_samples:
            variants[f"{S}"]["error"] = 0.0
        g, v = visibility_guide(T[S], True, S)
        for L in (1, 2):
            # as the bake runs it (lightmap_filters): visibility guide and the unshadowed prior
            t0 = time.perf_counter()
            x, _ = denoise_rows(T[S], rows, L, g, v, prior)
            variants[f"{S}+denoise{L}"] = {"error": err(x), "shadow": shadow(x), "denoise_s": time.perf_counter() - t0}
        # what each part buys: the same filter without the prior
        x, _ = denoise_rows(T[S], rows, 1, g, v)
        variants[f"{S}+denoise1 no prior"] = {"error": err(x), "shadow": shadow(x)}
    out["variants"] = variants
    out["rows"] = int(ref.shape[0])
    return out


def main(argv=None) -> dict:
    from prtkit.baking.denoise import DEFAULT_LEVELS

    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args(argv)
    res: dict = {"machine": {"python": platform.python_version(), "platform": platform.platform(),
                             "cpus": os.cpu_count(), "load_avg_start": load_avg(),
                             "note": "shared machine: other jobs run at the same time; see load_avg per timing"},
                 "quick": bool(args.quick)}
    sc = res["seams"] = seams_and_cost(128 if args.quick else 256)
    nz = res["noise"] = noise(96, 2048 if args.quick else 16384)
    res["machine"]["load_avg_end"] = load_avg()
    jb, ja = sc["jumps_before"], sc["jumps_after_stitch"]
    v = nz["variants"]
    res["ratios"] = [ratio("stitch + denoise (s)", sc["filters_s_best"], "bake (s)", sc["bake_s"],
                           what="lightmap filters / the bake they follow"),
                     ratio("largest seam jump after stitching", ja["renderer_max"], "before", jb["renderer_max"],
                           what="renderer stencil"),
                     ratio("largest seam jump after stitching", ja["viewer_max"], "before", jb["viewer_max"],
                           what="viewer bilinear"),
                     ratio(f"error of 256 + denoise{DEFAULT_LEVELS}", v[f"256+denoise{DEFAULT_LEVELS}"]["error"],
                           "error of 1024 raw", v["1024"]["error"], what="relative RMS vs the reference bake")]
    res["goals"] = [
        goal("stitching + denoising <= 10 % of the bake's time", res["ratios"][0]["value"], "<=", 0.10,
             figure="ratios[0].value"),
        goal("largest seam radiance jump after stitching <= 1/10 of before (renderer)", res["ratios"][1]["value"],
             "<=", 0.10, figure="ratios[1].value"),
        goal("largest seam radiance jump after stitching <= 1/10 of before (viewer)", res["ratios"][2]["value"],
             "<=", 0.10, figure="ratios[2].value"),
        goal("256 samples + denoising reach the error of 1024 samples", res["ratios"][3]["value"], "<=", 1.0,
             figure="ratios[3].value", note="quick: reference 2048 samples" if args.quick else ""),
    ]
    OUT.mkdir(parents=True, exist_ok=True)
    (OUT / "bench_lightmap_quality.json").write_text(json.dumps(res, indent=2, default=float) + "\n")
    print(f"seams: spot {sc['texels']}^2, {sc['rows']:,} texels, {sc['charts']} charts, {sc['seam_edges']} seam edges; "
          f"largest jump renderer {jb['renderer_max']:.4f} -> {ja['renderer_max']:.4f}, viewer {jb['viewer_max']:.4f} -> "
          f"{ja['viewer_max']:.4f} (mean radiance {jb['mean_radiance']:.3f})")
    print(f"cost: bake {sc['bake_s']:.1f} s, stitch + denoise {sc['filters_s_best']:.2f} s "
          f"({100 * res['ratios'][0]['value']:.1f} %)")
    for k, x in v.items():
        e = f"error {x['error']:.5f} " if "error" in x else ""
        print(f"noise {k:>25}: {e}shadow depth {x['shadow']['depth']:.3f}, half-depth radius "
              f"{x['shadow']['half_depth_radius']:.3f}")
    for g in res["goals"]:
        print(f"goal {g['goal']}: {g['value']:.3f} {g['op']} {g['target']} -> {'met' if g['met'] else 'MISSED'}")
    return res


if __name__ == "__main__":
    main()
