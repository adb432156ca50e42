"""``prtkit export``: a compressed diffuse PRT bundle to glTF 2.0 (.glb, or .gltf + .bin), or SH
lighting JSON to the conventions engines use."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import click

from ..envmap.timeofday import sky_options, sun_options
from ..errors import BundleKindError, InputError, PrtkitError
from ..fileio import check_input_file, check_output_path

#: Options of the time of day, by parameter name: what each goes with (for the one-line errors).
_SUN_PARAMS = {"sun_text": "--sun", "when": "--time", "lat": "--lat", "lon": "--lon",
               "sun_irradiance": "--sun-irradiance", "sun_diameter": "--sun-diameter"}
_LIGHTMAP_ONLY = {"date_text": "--date", "tz_text": "--tz", "sun_samples": "--sun-samples",
                  "turbidity": "--turbidity", "ground_albedo": "--ground-albedo"}


@click.command("export")
@click.argument("input", metavar="INPUT", type=click.Path(dir_okay=False))
@click.option("-o", "--output", required=True, type=click.Path(),
              help="NAME.glb (one binary file) or NAME.gltf (JSON + NAME.bin) for a bundle; "
                   "NAME.json for lighting; with --lightmaps a directory or a file prefix.")
@click.option("--weights", type=click.Choice(["float", "snorm16", "snorm8"]), default="float", show_default=True,
              help="Encoding of the _PRT_WEIGHTS attributes: float32, or normalised 16/8-bit integers "
                   "with per-cluster scales (1/2 or 1/4 the size; exact for a bundle compressed with "
                   "--quantize of the same bits).")
@click.option("--raw", is_flag=True,
              help="Allow an uncompressed bundle: an SH transfer is exported exactly as one cluster with an "
                   "identity basis (P = order^2 x channels weights per vertex); a cube-map transfer as its dense "
                   "matrix (at most 256 MiB; compress bigger ones with --method wavelet or cpca).")
@click.option("--to", "light_target", type=click.Choice(["prtkit", "condon-shortley", "threejs-lightprobe"]),
              default=None, help="Lighting INPUT (.json): write it in prtkit's convention, the "
                                 "Condon-Shortley convention (DirectXMath), or as a three.js LightProbe.")
@click.option("--force", is_flag=True, help="Overwrite existing output files.")
@click.option("--lightmaps", "lightmap_times", default=None, metavar="TIMES",
              help="Texel bundle: write lightmaps of the scene at these times instead of glTF, comma-separated "
                   "HH:MM (with --date, --tz) or ISO times with a zone; needs --lat, --lon (docs/engine.md).")
@click.option("--date", "date_text", default=None, help="With --lightmaps HH:MM times: the day, YYYY-MM-DD (local).")
@click.option("--tz", "tz_text", default=None, help="With --lightmaps HH:MM times: the UTC offset, e.g. +02:00.")
@click.option("--sun-samples", type=int, default=None,
              help="With --lightmaps: shadow rays per texel over the sun's disk (default 4).")
@click.option("--probes", "probes_path", default=None, type=click.Path(dir_okay=False),
              help="A probe grid bundle of the scene (docs/probes.md): written into the glTF as a relightable "
                   "3D-texture grid (extras.prtkit.probes; runtime recipe in docs/engine.md).")
@click.option("--directional", is_flag=True, default=False,
              help="Glossy SH texel bundle: add the normal-mapped scene's normal maps (normalTexture, TEXCOORD_2, "
                   "TANGENT) and extras.prtkit.directional, so an engine shades each pixel with its normal-mapped "
                   "normal and the cosine lobe (docs/engine.md).")
@click.option("--mesh", "directional_mesh", default=None, type=click.Path(dir_okay=False),
              help="--directional: the scene the bundle was baked from (default: the bake's source file).")
@sun_options
@sky_options
def export(input, output, weights, raw, light_target, force, lightmap_times, date_text, tz_text, sun_samples,
           probes_path, directional, directional_mesh, sun_text, when, lat, lon, sun_irradiance, sun_diameter,
           turbidity, ground_albedo):
    """Export INPUT for engines.

    A bundle (.prt; compressed; diffuse, or glossy SH) becomes glTF 2.0: the mesh (positions, normals,
    UVs with glTF's v flip, COLOR_0 vertex colours) with the scene's materials written back, one
    primitive per material (base colour factor, base-colour texture as PNG with its wrap modes,
    metallic/roughness, doubleSided, names), plus the PRT data as the
    _PRT_CLUSTER and _PRT_WEIGHTS0.. vertex attributes and per-cluster means and bases described by
    the primitive's extras.prtkit block. A texel bundle (bake --texels) carries its lightmap UVs as
    TEXCOORD_1 and its cluster ids and weights as atlas-sized maps instead of vertex attributes.
    A cube-map bundle (bake --basis cubemap:N) carries its transfer in its storage (raw, CPCA,
    wavelet rows or H-matrix blocks) with the cube-map and lighting conventions (extras version 2).
    The runtime recipe is in docs/engine.md; examples/threejs renders SH files with three.js.
    --probes PROBES adds the scene's probe grid (3D-texture layout) for lighting moving objects.
    A glossy SH bundle (bake --glossy, then compress) carries its transfer matrices in the same
    cluster layout plus the per-row albedo and the BRDF (Phong, or GGX tables and per-row lobes):
    extras version 3; a raw glossy bundle is refused (compress first).

    Time of day: --sun AZIMUTH,ELEVATION or --time ISO --lat --lon adds the sun as a
    KHR_lights_punctual directional light and the bundle's bounce part (compress --sun-split);
    --lightmaps TIMES writes lightmap keyframes of a texel bundle (EXR + RGBM PNG + JSON manifest).

    SH lighting JSON (from `prtkit light`, or a three.js LightProbe JSON) is converted with --to.
    """
    out = Path(output)
    src = Path(input)
    if directional_mesh is not None and not directional:
        raise InputError("--mesh goes with --directional; add --directional or drop --mesh")
    given = _given(_SUN_PARAMS, _LIGHTMAP_ONLY, {"lightmap_times": "--lightmaps", "probes_path": "--probes"})
    if directional:
        bad = [g for g in given] + (["--raw"] if raw else []) + (["--to"] if light_target is not None else [])
        if bad:
            raise InputError(f"--directional writes the glossy texel glTF alone; drop {bad[0]}")
        if src.suffix.lower() == ".json":
            raise InputError(f"--directional goes with a bundle; '{src}' is lighting JSON")
        return _export_directional(src, out, weights=weights, force=force, mesh_path=directional_mesh)
    if src.suffix.lower() == ".json":
        if given:
            raise InputError(f"{given[0]} goes with a bundle; '{src}' is lighting JSON")
        return _export_light(src, out, light_target or "prtkit", force)
    if light_target is not None:
        raise InputError(f"--to converts lighting JSON; '{src}' is not a .json file")
    if lightmap_times is not None:
        if probes_path is not None:
            raise InputError("--probes goes with a glTF output, not --lightmaps")
        return _export_lightmaps(src, out, lightmap_times, date_text, tz_text, lat, lon, force=force,
                                 sun_samples=sun_samples, sun_irradiance=sun_irradiance, sun_diameter=sun_diameter,
                                 turbidity=turbidity, ground_albedo=ground_albedo, weights=weights, raw=raw,
                                 sun_given=_given({"sun_text": "--sun", "when": "--time"}))
    extra = _given(_LIGHTMAP_ONLY)
    if extra:
        raise InputError(f"{extra[0]} goes with --lightmaps (a glTF's sky is relit by the engine)")
    from ..envmap.timeofday import resolve_sun

    sun = resolve_sun(sun_text, when, lat, lon, sun_irradiance, sun_diameter)
    source = _sun_source(sun_text, when, lat, lon) if sun is not None else None
    _export_bundle(src, out, weights=weights, raw=raw, force=force, sun=sun, sun_source=source, probes_path=probes_path)


def _given(*groups: dict) -> list[str]:
    """The option flags of ``groups`` ({parameter name: flag}) given on the command line."""
    from click.core import ParameterSource

    ctx = click.get_current_context()
    return [flag for g in groups for name, flag in g.items()
            if ctx.get_parameter_source(name) not in (None, ParameterSource.DEFAULT)]


def _sun_source(sun_text, when, lat, lon) -> dict:
    """Where the glTF's sun came from, for its extras."""
    if sun_text is not None:
        return {"sun": str(sun_text)}
    return {"time": str(when), "latitude": float(lat), "longitude": float(lon)}


def _check_gltf_paths(src: Path, out: Path, force: bool) -> None:
    """What a glTF export checks before it writes: pygltflib is installed (the base install does not
    bring it), ``out`` is a .glb / .gltf it may write (and its .bin), ``src`` a readable file."""
    if importlib.util.find_spec("pygltflib") is None:
        raise PrtkitError(f"glTF output '{out}': writing glTF needs pygltflib, which this install lacks: "
                          "pip install pygltflib")
    if out.suffix.lower() not in (".glb", ".gltf"):
        raise InputError(f"output '{out}': unknown glTF container '{out.suffix or '(none)'}'; use .glb or .gltf")
    check_output_path(out, "glTF output", force=force)
    if out.suffix.lower() == ".gltf":
        check_output_path(out.with_suffix(".bin"), "glTF buffer", force=force)
    check_input_file(src, "bundle")


def _export_bundle(src: Path, out: Path, *, weights: str, raw: bool, force: bool, sun, sun_source,
                   probes_path=None) -> None:
    """A bundle to glTF (``prtkit export BUNDLE -o NAME.glb``), with its sun when given."""
    from ..bundle import load
    from .gltf import WEBGL_MAX_ATTRIBUTES, _check_sun, check_exportable, export_gltf

    # Every check that can fail runs before anything is written.
    _check_gltf_paths(src, out, force)
    b = load(src)
    try:
        check_exportable(b, raw=raw, weights=weights)
        if sun is not None:
            _check_sun(b, sun, raw)
    except BundleKindError as exc:
        raise BundleKindError(f"bundle '{src}': {exc}") from None
    probes = _load_probes(probes_path, b) if probes_path is not None else None
    info = export_gltf(b, out, weights=weights, raw=raw, force=force, sun=sun, sun_source=sun_source, probes=probes)
    n_attr = info["n_vertex_attributes"]
    n_mat = len(b.meta.get("materials") or [None])
    texel = info.get("sample_layout") == "texel"
    rows = (f"{b.n_rows} texels in a {info['atlas']['width']}x{info['atlas']['height']} atlas (TEXCOORD_1), "
            if texel else "")
    if info.get("basis") == "cubemap" and info["storage"] != "cpca":
        prt = f"{b.basis} transfer as {info['storage']}"
    else:
        prt = (f"{b.basis + ' ' if info.get('basis') == 'cubemap' else ''}K={info['clusters']} clusters, "
               f"P={info['components']} weights/{'texel' if texel else 'vertex'} ({weights})")
    if info.get("kind") == "glossy":
        prt = f"glossy ({info['brdf']['model']}{' per-row lobes' if info['brdf'].get('per_row') else ''}), {prt}"
    size = sum(Path(f).stat().st_size for f in info["files"])
    click.echo(f"exported {rows}{b.n_vertices} vertices, {b.faces.shape[0]} faces, {n_mat} material{'s' if n_mat > 1 else ''}, "
               f"{prt}{_sun_note(info)}{_probe_note(info)} -> {', '.join(info['files'])} ({size:,} bytes)", err=True)
    if n_attr > WEBGL_MAX_ATTRIBUTES:
        click.echo(f"prtkit: warning: {n_attr} vertex attributes exceed the {WEBGL_MAX_ATTRIBUTES} WebGL 2 "
                   "guarantees; compress with fewer components for web engines", err=True)


def _export_directional(src: Path, out: Path, *, weights: str, force: bool, mesh_path) -> None:
    """``prtkit export BUNDLE --directional [--mesh SCENE] -o NAME.glb`` (prtkit.export.directional)."""
    from ..bundle import load
    from ..render.directional import load_directional_mesh
    from .directional import check_directional_exportable, export_directional_gltf
    from .gltf import check_exportable

    _check_gltf_paths(src, out, force)
    b = load(src)
    try:
        mesh = load_directional_mesh(b, mesh_path, src)
        check_directional_exportable(b, mesh)
        check_exportable(b, weights=weights)
    except BundleKindError as exc:
        raise BundleKindError(f"bundle '{src}': {exc}") from None
    info = export_directional_gltf(b, mesh, out, weights=weights, force=force)
    size = sum(Path(f).stat().st_size for f in info["files"])
    d = info["directional"]
    click.echo(f"exported {b.n_rows} texels in a {info['atlas']['width']}x{info['atlas']['height']} atlas, glossy "
               f"K={info['clusters']} P={info['components']} ({weights}), directional: {len(d['materials'])} "
               f"normal-mapped material(s), TEXCOORD_{d['texcoord']} + TANGENT -> {', '.join(info['files'])} "
               f"({size:,} bytes)", err=True)
    if d["corner_tangent_spread_deg"] > 1.0:
        click.echo(f"prtkit: warning: the scene's tangent frames differ by up to {d['corner_tangent_spread_deg']:.1f} "
                   "degrees between the corners of a vertex; TANGENT holds their mean (split those vertices in "
                   "the scene for exact frames)", err=True)


def _load_probes(path, scene):
    """The ``--probes`` bundle, checked against the scene (one-line errors naming the file)."""
    from ..bundle import load
    from .probes import check_probes_exportable

    p = check_input_file(path, "probe bundle")
    probes = load(p)
    try:
        check_probes_exportable(scene, probes)
    except PrtkitError as exc:
        raise type(exc)(str(exc).replace("--probes:", f"--probes '{p}':", 1)) from None
    return probes


def _probe_note(info: dict) -> str:
    """``", probes 10x4x10 (...)"`` for the export line when the file carries a probe grid."""
    pr = info.get("probes")
    if not pr:
        return ""
    return (f", probes {'x'.join(str(n) for n in pr['grid']['shape'])} ({pr['valid']} valid, order "
            f"{pr['order']} -> {pr['order_out']}) as a 3D-texture grid")


def _export_light(src: Path, out: Path, to: str, force: bool) -> None:
    from .lighting_json import convert_light_json

    if out.suffix.lower() != ".json":
        raise InputError(f"output '{out}': lighting is written as .json, got '{out.suffix or '(none)'}'")
    convert_light_json(src, out, to, force=force)
    click.echo(f"wrote {to} lighting -> {out}", err=True)


def _sun_note(info: dict) -> str:
    """``", sun (...)"`` for the export line when the file carries a sun, else ``""``."""
    tod = info.get("time_of_day")
    if not tod:
        return ""
    sun = tod["sun"]
    bounce = f"bounce P={tod['bounce']['components']}" if "bounce" in tod else "no bounce part"
    return (f", sun at azimuth {sun['azimuth_deg']:.1f}, elevation {sun['elevation_deg']:.1f} deg as KHR_lights_punctual"
            f"{' (night: intensity 0)' if sun['night'] else ''} + {bounce}")


def _export_lightmaps(src: Path, out: Path, times_text: str, date_text, tz_text, lat, lon, *, force: bool,
                      sun_samples, sun_irradiance, sun_diameter, turbidity, ground_albedo, weights, raw,
                      sun_given) -> None:
    """``prtkit export BUNDLE --lightmaps TIMES``: lightmap keyframes (:mod:`prtkit.export.lightmaps`)."""
    import time

    from ..bundle import load
    from ..envmap.solar import check_coordinate
    from ..envmap.timeofday import parse_irradiance
    from .lightmaps import (LIGHTMAP_SUN_SAMPLES, check_lightmap_bundle, check_sun_samples, lightmap_paths,
                            parse_lightmap_times, write_lightmaps)

    if sun_given:
        raise InputError(f"{sun_given[0]} places a glTF's sun; --lightmaps takes its own times")
    if weights != "float" or raw:
        raise InputError(f"{'--raw' if raw else '--weights'} goes with a glTF output, not --lightmaps")
    if lat is None or lon is None:
        raise InputError("--lightmaps needs --lat and --lon (degrees north and east)")
    check_coordinate(lat, "--lat", 90.0)
    check_coordinate(lon, "--lon", 180.0)
    samples = check_sun_samples(LIGHTMAP_SUN_SAMPLES if sun_samples is None else sun_samples)
    times = parse_lightmap_times(times_text, date_text, tz_text)
    lightmap_paths(out, times)                    # -o's form, before the bundle is read
    check_input_file(src, "bundle")
    b = load(src)
    check_lightmap_bundle(b, f"bundle '{src}'")
    t0 = time.perf_counter()
    m = write_lightmaps(b, times, lat, lon, out, turbidity=turbidity, ground_albedo=ground_albedo, sun_samples=samples,
                        sun_diameter=sun_diameter, sun_irradiance=parse_irradiance(sun_irradiance), force=force)
    dt = time.perf_counter() - t0
    click.echo(f"wrote {len(times)} lightmap{'s' if len(times) > 1 else ''} ({m['atlas']['width']}x{m['atlas']['height']}, "
               f"EXR + RGBM PNG range {m['encoding']['rgbm_range']:g}) in {dt:.1f} s ({dt / len(times):.2f} s per time) "
               f"-> {m['files'][-1]}", err=True)
