"""Directional texel transfer against scalar texel transfer (issue 23): memory, bake and frame cost.

    .venv/bin/python benchmarks/bench_directional.py            # 128-texel atlas, 256 samples
    .venv/bin/python benchmarks/bench_directional.py --quick    # 48-texel atlas, 64 samples

Scene: a 4 x 4 floor (a 32 x 32 grid) with a bumpy tangent-space normal map (256 x 256, random
bumps) and an icosphere resting on it, baked per texel at order 3, shadowed, no bounce, twice:

* **scalar** (the default): ``bake(texels=N)``, one n^2 row per texel, the normal map folded in
  at the texel's sample point; drawn by :class:`prtkit.render.Renderer`;
* **directional**: ``bake(texels=N, glossy=True)``, an n^2 x n^2 incident-radiance matrix per
  texel; drawn by :class:`prtkit.render.directional.DirectionalView` with the per-pixel normal.

Figures: transfer bytes (directional / scalar: n^2 by construction, measured on the bundles), bake
seconds (median of 3 interleaved runs), per-frame milliseconds of a 320 x 240 frame under a new
lighting, each view set up once (:func:`benchlib.stable_time`), and the glTF files an engine loads:
both bundles CPCA-compressed alike (64 clusters, 4 components, float weights), the scalar texel
export (``prtkit export``) against the directional one (``prtkit export --directional``: the
glossy matrices, per-texel maps, the normal map PNG, TEXCOORD_2 and TANGENT), bytes on disk.  The issue sets no target: the
figures are reported (``goals`` is empty).  Writes ``benchmarks/out/bench_directional.json``.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "benchmarks" / "out" / "bench_directional.json"
sys.path.insert(0, str(ROOT / "src"))
sys.path.insert(0, str(ROOT / "benchmarks"))
sys.path.insert(0, str(ROOT / "tests"))

from benchlib import load_avg, ratio, stable_time  # noqa: E402

ORDER = 3
W, H = 320, 240


def bumpy_normal_map(n: int = 256, seed: int = 0) -> np.ndarray:
    """(n, n, 3) uint8 tangent-space normal map of a random height field (Gaussian bumps)."""
    rng = np.random.default_rng(seed)
    y, x = np.mgrid[0:n, 0:n] / n
    h = np.zeros((n, n))
    for cx, cy, r in rng.uniform([0, 0, 0.02], [1, 1, 0.08], size=(60, 3)):
        h += np.exp(-((x - cx) ** 2 + (y - cy) ** 2) / (2 * r * r)) * r
    gy, gx = np.gradient(h, 1.0 / n)
    nrm = np.stack([-gx, gy, np.ones_like(h)], axis=-1)          # +Y up in the image (v up)
    nrm /= np.linalg.norm(nrm, axis=-1, keepdims=True)
    return np.round((nrm + 1.0) * 0.5 * 255.0).astype(np.uint8)


def build(path: Path) -> None:
    import trimesh
    from gltf_scenes import GltfBuilder, grid

    g = GltfBuilder()
    pos, faces, uv = grid(32, 32, size=(4.0, 4.0))
    tex = g.texture(g.image(bumpy_normal_map()))
    m = g.material("stone", (0.7, 0.7, 0.7, 1.0))
    g.doc["materials"][m]["normalTexture"] = {"index": tex}
    g.node(g.mesh([dict(positions=pos, faces=faces, normals=np.tile([0, 1, 0], (len(pos), 1)),
                        uv0=np.column_stack([uv[:, 0], 1 - uv[:, 1]]) * 4.0, material=m)], name="floor"))
    ball = trimesh.creation.icosphere(subdivisions=3, radius=0.6)
    g.node(g.mesh([dict(positions=ball.vertices, faces=ball.faces, normals=ball.vertex_normals,
                        material=g.material("ball", (0.8, 0.8, 0.8, 1.0)))], name="ball"),
           translation=(0.0, 0.6, 0.0))
    g.save(path)


def main(argv=None) -> int:
    import prtkit
    from prtkit.mesh import load_mesh
    from prtkit.render import Camera, Renderer
    from prtkit.render.directional import DirectionalView
    from prtkit.render.raster import project_vertices, rasterize_mesh
    from prtkit.export import export_gltf
    from prtkit.export.directional import export_directional_gltf

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="48-texel atlas, 64 samples")
    q = ap.parse_args(argv).quick
    texels, samples = (48, 64) if q else (128, 256)
    res: dict = {"machine": {"python": sys.version.split()[0], "platform": platform.platform(),
                             "cpus": os.cpu_count(), "load_avg_start": load_avg(),
                             "note": "shared machine: other jobs run at the same time; see load_avg per timing"},
                 "quick": q, "order": ORDER, "texels": texels, "samples": samples, "frame": [W, H]}
    with tempfile.TemporaryDirectory() as d:
        glb = Path(d) / "bumpy.glb"
        build(glb)
        common = dict(order=ORDER, samples=samples, texels=texels, bounces=0, workers=1)
        prtkit.bake(glb, **dict(common, samples=16))                     # warm-up: imports, kernels
        prtkit.bake(glb, glossy=True, **dict(common, samples=16))
        ts, td = [], []
        for _ in range(3):                                                 # interleaved
            t0 = time.perf_counter()
            scalar = prtkit.bake(glb, **common)
            ts.append(time.perf_counter() - t0)
            t0 = time.perf_counter()
            directional = prtkit.bake(glb, glossy=True, **common)
            td.append(time.perf_counter() - t0)
        mesh = load_mesh(glb)
        cpca = dict(clusters=64, pca=4)
        sc, dc = prtkit.compress(scalar, **cpca), prtkit.compress(directional, **cpca)
        export_gltf(sc, Path(d) / "scalar.glb")
        export_directional_gltf(dc, mesh, Path(d) / "directional.glb")
        res["export_bytes"] = {"scalar": (Path(d) / "scalar.glb").stat().st_size,
                               "directional": (Path(d) / "directional.glb").stat().st_size,
                               "cpca": cpca, "weights": "float"}
    cam = Camera(position=(3.0, 2.5, 3.0), target=(0.0, 0.3, 0.0), up=(0.0, 1.0, 0.0), fov=45.0)
    light = np.zeros((ORDER * ORDER, 3))
    light[0], light[3] = 2 * np.sqrt(np.pi), 2 * np.sqrt(np.pi / 3)
    rs = Renderer(scalar, cam, W, H)
    raster = rasterize_mesh(directional.positions, directional.faces, cam, W, H)
    view = DirectionalView(directional, mesh, raster, project_vertices(directional.positions, cam.view_projection(W, H)))
    fs = stable_time(lambda i: rs.render(light * (1 + 1e-3 * i), mode="raw"))
    fd = stable_time(lambda i: view.render(light * (1 + 1e-3 * i)))
    res["rows"] = int(scalar.n_rows)
    res["bytes"] = {"scalar": int(scalar.transfer.nbytes), "directional": int(directional.transfer.nbytes)}
    res["bake_s"] = {"scalar": statistics.median(ts), "directional": statistics.median(td), "runs_scalar": ts,
                     "runs_directional": td}
    res["frame_ms"] = {"scalar": fs, "directional": fd}
    res["ratios"] = [
        ratio("directional transfer bytes", res["bytes"]["directional"], "scalar transfer bytes",
              res["bytes"]["scalar"], what="bytes"),
        ratio("directional bake", res["bake_s"]["directional"], "scalar bake", res["bake_s"]["scalar"],
              what="seconds"),
        ratio("directional frame", fd["ms"], "scalar frame", fs["ms"], what="milliseconds per frame"),
        ratio("directional glTF export", res["export_bytes"]["directional"], "scalar glTF export",
              res["export_bytes"]["scalar"], what="bytes on disk, CPCA 64 x 4"),
    ]
    res["goals"] = []
    res["machine"]["load_avg_end"] = load_avg()
    OUT.parent.mkdir(parents=True, exist_ok=True)
    OUT.write_text(json.dumps(res, indent=1))
    for r in res["ratios"]:
        print(f"  {r['numerator']} / {r['denominator']}: {r['num']:.4g} / {r['den']:.4g} = {r['value']:.3g}")
    print(f"wrote {OUT}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
