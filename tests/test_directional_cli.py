"""``prtkit render --directional`` / ``turntable --directional``: the per-pixel normal map through the CLI.

Scene: tests/test_normal_maps.py's unit floor whose normal map tilts every shading normal 30
degrees toward +X (surface normal +Y), baked per texel as **glossy** transfer (the incident radiance
per texel over the surface hemisphere), order 3, no bounce, under L(w) = 1 + a . w, a = +X, given to
the CLI as an SH lighting .json.  Oracle (as test_normal_maps.test_directional_option_applies_the_normal_per_pixel):
every covered pixel of the .exr is the albedo 0.8 times ``sum_i A_l(i) c_i y_i(n_s)``, c the exact
SH projection of the hemisphere's radiance, within 5 sigma / sqrt(S) (sigma: the estimator's
per-sample standard deviation, seeded Monte Carlo) and the .exr's float rounding.  The same pixels
average far from the flat normal's value (> 3 x the tolerance of their mean, 4 sigma / sqrt(S R / 4)
over R texels): a render that ignored the normal map fails.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import prtkit
from prtkit.cli import main
from prtkit.export.lighting_json import write_light_json
from prtkit.render import read_image

from test_normal_maps import SAMPLES, TEXELS, TILT_30_RGB, _hemisphere_projection, decoded_normal, floor_glb, linear_light

ORDER = 3
A_DIR = (1.0, 0.0, 0.0)
CAM = ["--camera-position", "0,1.6,0.001", "--target", "0,0,0", "--up", "0,0,-1", "--fov", "30"]


def _run(argv, capsys):
    capsys.readouterr()
    with pytest.raises(SystemExit) as exc:
        main([str(a) for a in argv])
    return exc.value.code, capsys.readouterr().err


@pytest.fixture(scope="module")
def scene(tmp_path_factory):
    d = tmp_path_factory.mktemp("directional")
    glb = floor_glb(d / "floor.glb")
    b = prtkit.bake(glb, order=ORDER, samples=SAMPLES, texels=TEXELS, bounces=0, workers=1, glossy=True, shadows=False)
    b.save(d / "floor.prt")
    prtkit.compress(b, clusters=4, pca=2).save(d / "floor.cpca.prt")
    prtkit.bake(glb, order=ORDER, samples=32, texels=TEXELS, bounces=0, workers=1).save(d / "scalar.prt")
    flat = floor_glb(d / "flat.glb")
    _strip_normal_map(flat)                   # the same floor without its normal map
    prtkit.bake(flat, order=ORDER, samples=32, texels=TEXELS, bounces=0, workers=1, glossy=True,
                shadows=False).save(d / "flat.prt")
    light = np.zeros((ORDER * ORDER, 3))
    light[:4] = linear_light(A_DIR)[:, None]
    write_light_json(d / "light.json", light)
    return d


def _strip_normal_map(path):
    """Rewrite a GLB without its materials' normalTexture (the JSON chunk only)."""
    import json
    import struct

    data = path.read_bytes()
    n = struct.unpack_from("<I", data, 12)[0]
    doc = json.loads(data[20:20 + n])
    for m in doc.get("materials", []):
        m.pop("normalTexture", None)
    js = json.dumps(doc).encode()
    js += b" " * (-len(js) % 4)
    rest = data[20 + n:]
    out = struct.pack("<III", 0x46546C67, 2, 12 + 8 + len(js) + len(rest)) + struct.pack("<II", len(js), 0x4E4F534A) + js + rest
    path.write_bytes(out)


def _oracle(ns):
    from prtkit.render.directional import cosine_zonal
    from prtkit.sh import basis

    A = cosine_zonal(ORDER)[np.repeat(np.arange(ORDER), 2 * np.arange(ORDER) + 1)]
    return float(np.sum(A * _hemisphere_projection(ORDER, A_DIR) * basis(ORDER, np.asarray(ns)[None])[0]))


def _sigma(ns):
    """Per-sample standard deviation of the glossy bake's estimator of the oracle (seeded)."""
    from prtkit.render.directional import cosine_zonal
    from prtkit.sh import basis

    A = cosine_zonal(ORDER)[np.repeat(np.arange(ORDER), 2 * np.arange(ORDER) + 1)]
    rng = np.random.default_rng(5)
    w = rng.normal(size=(200_000, 3))
    w /= np.linalg.norm(w, axis=1, keepdims=True)
    f = 4 * np.pi * (w[:, 1] > 0) * (1.0 + w @ np.asarray(A_DIR)) * (basis(ORDER, w) @ (A * basis(ORDER, np.asarray(ns)[None])[0]))
    return float(f.std())


def _render(scene, capsys, bundle="floor.prt", extra=(), name="d.exr"):
    out = scene / name
    code, err = _run(["render", scene / bundle, "--directional", "--env", scene / "light.json", "--width", 40,
                      "--height", 40, "--no-background", "-o", out, *CAM, *extra], capsys)
    assert code == 0, err
    return read_image(out).astype(np.float64)


def test_render_directional_equals_the_tilted_plane_oracle(scene, capsys):
    img = _render(scene, capsys)
    mask = img.sum(axis=-1) > 0
    assert mask.sum() > 500
    ns = decoded_normal(TILT_30_RGB)
    expect, tol = 0.8 * _oracle(ns), 0.8 * 5 * _sigma(ns) / math.sqrt(SAMPLES)
    got = img[mask][:, 0]
    assert np.max(np.abs(got - expect)) < tol + 1e-3 * expect, (got.min(), got.max(), expect, tol)
    # the mean over the floor: 4 sigma / sqrt(S R / 4), R the covered texels (a pixel mixes <= 4 of
    # them: at least R / 4 independent estimates); the flat normal's value lies far outside it, so a
    # route that ignored the normal map fails here
    R = prtkit.load(scene / "floor.prt").n_rows
    tol_mean = 0.8 * 4 * _sigma(ns) / math.sqrt(SAMPLES * R / 4)
    flat = 0.8 * _oracle((0.0, 1.0, 0.0))
    print(f"directional CLI: mean {got.mean():.4f}, oracle {expect:.4f} (+- {tol_mean:.4f}), flat normal {flat:.4f}")
    assert abs(got.mean() - expect) < tol_mean
    assert abs(flat - expect) > 3 * tol_mean


def test_render_directional_mesh_default_and_cpca_route(scene, capsys):
    """``--mesh`` given or defaulted (the bake's source, found beside the bundle) draws the same
    bytes; the CPCA-compressed bundle renders through its per-cluster route, and its ``--mode raw``
    is refused (the raw matrices were dropped) in one line."""
    img = _render(scene, capsys, extra=["--mesh", scene / "floor.glb"], name="m.exr")
    np.testing.assert_array_equal(img, _render(scene, capsys))
    c = _render(scene, capsys, bundle="floor.cpca.prt", name="c.exr")
    mask = img.sum(axis=-1) > 0
    np.testing.assert_array_equal(mask, c.sum(axis=-1) > 0)
    # a constant-colour floor: CPCA with 4 clusters keeps the per-texel matrices to a small error
    assert np.max(np.abs(c[mask] - img[mask])) < 0.02 * img[mask].max()
    code, err = _run(["render", scene / "floor.cpca.prt", "--directional", "--mode", "raw", "--env",
                      scene / "light.json", "-o", scene / "raw.exr", "--width", 8], capsys)
    assert code == 2 and len(err.strip().splitlines()) == 1 and "Traceback" not in err, err
    assert not (scene / "raw.exr").exists()


def test_turntable_directional_frames(scene, capsys):
    """``turntable --directional`` writes the turning frames of the directional view (the first
    frame, unturned, is the render's picture at the same exposure)."""
    from PIL import Image

    from prtkit.render import to_display

    out = scene / "t.gif"
    code, err = _run(["turntable", scene / "floor.prt", "--directional", "--env", scene / "light.json", "--frames", 4,
                      "--width", 40, "--height", 40, "--no-background", "--exposure", 0, "--tonemap", "linear",
                      "-o", out, *CAM], capsys)
    assert code == 0, err
    frames = Image.open(out)
    first = np.asarray(frames.convert("RGB"), np.float64)
    want = to_display(_render(scene, capsys, name="t0.exr").astype(np.float32), 0.0, "linear").astype(np.float64)
    mask = want.sum(axis=-1) > 0
    assert np.percentile(np.abs(first - want)[mask], 99) <= 3.0           # GIF palette quantisation
    frames.seek(2)                                                        # the light turned 180 degrees: darker
    half = np.asarray(frames.convert("RGB"), np.float64)
    assert half[mask].mean() < first[mask].mean() - 10


@pytest.mark.parametrize("case", ["diffuse", "no-normal-map", "mesh-without-flag", "mode-direct", "other-mesh",
                                  "brdf-param"])
def test_bad_input_one_line(scene, capsys, case):
    args = {
        "diffuse": ["render", scene / "scalar.prt", "--directional", "--mesh", scene / "floor.glb"],
        "no-normal-map": ["render", scene / "flat.prt", "--directional"],
        "mesh-without-flag": ["render", scene / "floor.prt", "--mesh", scene / "floor.glb"],
        "mode-direct": ["render", scene / "floor.prt", "--directional", "--mode", "direct"],
        "other-mesh": ["render", scene / "floor.prt", "--directional", "--mesh", _other_mesh(scene)],
        "brdf-param": ["render", scene / "floor.prt", "--directional", "--brdf-param", "exponent=10"],
    }[case]
    out = scene / f"bad-{case}.png"
    code, err = _run([*args, "--env", scene / "light.json", "--width", 16, "-o", out], capsys)
    lines = [x for x in err.strip().splitlines() if x.strip()]
    assert code == 2 and len(lines) == 1 and "Traceback" not in err, err
    want = {"diffuse": "glossy SH texel", "no-normal-map": "no normal map", "mesh-without-flag": "--directional",
            "mode-direct": "--mode", "other-mesh": "mesh", "brdf-param": "--brdf-param"}[case]
    assert want in lines[0], lines[0]
    assert not out.exists()


def _other_mesh(scene):
    import trimesh

    p = scene / "other.glb"
    if not p.exists():
        trimesh.creation.box().export(p)
    return p
