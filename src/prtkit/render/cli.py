"""``prtkit render``, ``prtkit turntable`` and ``prtkit compare``.

Every argument is validated (output path and extension, camera, lighting rotation, the bundle and
what the mode needs, the environment) before anything is rendered, so bad input costs one line on
stderr, exit status 2, and leaves no file behind.
"""

from __future__ import annotations

import math
import sys
import time

import click
import numpy as np

from ..errors import BundleKindError, InputError
from ..fileio import check_input_file
from .object_options import object_options, wants_objects
from .timeofday import time_of_day_options
from .tonemap import TONEMAPS, check_exposure, metered_exposure

MODE_CHOICES = ("full", "direct", "unshadowed", "raw", "compressed")


# ---------------------------------------------------------------------- parsing helpers
def _floats(text, n: int, name: str):
    if text is None:
        return None
    parts = [p for p in str(text).replace(" ", "").split(",")]
    try:
        vals = [float(p) for p in parts]
    except ValueError:
        raise InputError(f"{name} must be {n} comma-separated numbers, got {text!r}") from None
    if len(vals) != n or not all(math.isfinite(v) for v in vals):
        raise InputError(f"{name} must be {n} comma-separated finite numbers, got {text!r}")
    return vals


def _brdf_params(items) -> dict:
    out = {}
    for it in items or ():
        if "=" not in it:
            raise InputError(f"--brdf-param must be KEY=VALUE, got {it!r}")
        k, v = it.split("=", 1)
        k = k.strip().replace("-", "_")
        if not k.isidentifier():
            raise InputError(f"--brdf-param key {k!r} is not a valid parameter name")
        try:
            out[k] = float(v)
        except ValueError:
            out[k] = v.strip()
    return out


def _light_rotation(rotate_x, rotate_y, rotate_z, light_rotation):
    from .lighting import rotation_xyz, rotation_yaw_pitch_roll

    if light_rotation is not None:
        if any(a for a in (rotate_x, rotate_y, rotate_z)):
            raise InputError("give either --light-rotation or --rotate-x/--rotate-y/--rotate-z, not both")
        yaw, pitch, roll = _floats(light_rotation, 3, "--light-rotation (yaw,pitch,roll in degrees)")
        return rotation_yaw_pitch_roll(yaw, pitch, roll)
    return rotation_xyz(rotate_x, rotate_y, rotate_z)


def _load_bundle(path):
    from ..bundle import load

    check_input_file(path, "bundle")
    return load(path)


def _check_env(spec):
    if spec != "default":
        check_input_file(spec, "environment map")
    return spec


def _size(width, height, ssaa=1, default_aspect=4.0 / 3.0):
    from .raster import MAX_SAMPLES, MAX_SIZE

    if width is None or width < 1 or width > MAX_SIZE:
        raise InputError(f"--width must be in 1..{MAX_SIZE}, got {width}")
    if height is None:
        height = max(1, int(round(width / default_aspect)))
    if height < 1 or height > MAX_SIZE:
        raise InputError(f"--height must be in 1..{MAX_SIZE}, got {height}")
    if not 1 <= ssaa <= 8:
        raise InputError(f"--ssaa must be in 1..8, got {ssaa}")
    if max(width, height) * ssaa > MAX_SIZE or width * height * ssaa * ssaa > MAX_SAMPLES:
        raise InputError(f"--width {width} x --height {height} with --ssaa {ssaa} needs {width * ssaa} x {height * ssaa} "
                         f"samples; the limit is {MAX_SIZE} per side and {MAX_SAMPLES} samples in all")
    return int(width), int(height)


def _camera(bundle, width, height, position, target, up, fov, azimuth, elevation):
    from .camera import DEFAULT_FOV_DEG, Camera, bounding_sphere, default_camera

    for name, v in (("--azimuth", azimuth), ("--elevation", elevation)):
        if not math.isfinite(v):
            raise InputError(f"{name} must be a finite angle in degrees, got {v}")
    if not -90.0 < elevation < 90.0:
        raise InputError(f"--elevation must be in (-90, 90) degrees (the camera's up is +Y), got {elevation}")
    pos = _floats(position, 3, "--camera-position")
    tgt = _floats(target, 3, "--target")
    upv = _floats(up, 3, "--up")
    if fov is not None and not (math.isfinite(fov) and 0 < fov < 180):
        raise InputError(f"--fov must be in (0, 180) degrees, got {fov}")
    cam = default_camera(bundle.positions, width / height, fov=fov if fov is not None else DEFAULT_FOV_DEG,
                         azimuth=azimuth, elevation=elevation)
    if pos is None and tgt is None and upv is None:
        return cam
    c, r = bounding_sphere(bundle.positions)
    pos = pos if pos is not None else list(np.asarray(cam.position) - np.asarray(cam.target) + np.asarray(tgt if tgt is not None else cam.target))
    tgt = tgt if tgt is not None else list(cam.target)
    upv = upv if upv is not None else [0.0, 1.0, 0.0]
    dist = float(np.linalg.norm(np.asarray(pos) - c))
    near = max((dist - r) * 0.5, r * 1e-3)
    far = max(dist + 2.0 * r, near * 10.0)
    return Camera(position=pos, target=tgt, up=upv, fov=cam.fov, near=near, far=far)


def _check_brdf(bundle, brdf):
    if brdf and bundle.kind != "glossy":
        raise BundleKindError(f"--brdf-param {', '.join(brdf)} applies to glossy bundles; this bundle is diffuse")


def _background(enabled, env, R):
    """(background, rotation) for the renderer: the env image if one is available, else its SH."""
    from .lighting import environment_image

    if not enabled:
        return None, None
    img = environment_image(env)
    return ("sh", None) if img is None else (img, R)


def _say(msg):
    click.echo(msg, err=True)


def camera_options(f):
    f = click.option("--elevation", type=float, default=20.0, show_default=True,
                     help="Default framing: camera elevation above the horizon (degrees).")(f)
    f = click.option("--azimuth", type=float, default=35.0, show_default=True,
                     help="Default framing: camera azimuth from +Z toward +X (degrees).")(f)
    f = click.option("--fov", type=float, default=None, help="Vertical field of view in degrees (default 40).")(f)
    f = click.option("--up", default=None, metavar="X,Y,Z", help="Camera up vector (default 0,1,0).")(f)
    f = click.option("--target", default=None, metavar="X,Y,Z", help="Point looked at (default: bounding-sphere centre).")(f)
    f = click.option("--camera-position", default=None, metavar="X,Y,Z",
                     help="Eye position (default: three-quarter view framing the bundle).")(f)
    return f


def light_options(f):
    f = click.option("--light-rotation", default=None, metavar="YAW,PITCH,ROLL",
                     help="Lighting rotation Ry(yaw) Rx(pitch) Rz(roll), degrees (three.js Euler 'YXZ').")(f)
    f = click.option("--rotate-z", type=float, default=0.0, help="Rotate the lighting about +Z (degrees).")(f)
    f = click.option("--rotate-x", type=float, default=0.0, help="Rotate the lighting about +X (degrees).")(f)
    f = click.option("--rotate-y", type=float, default=0.0, help="Rotate the lighting about +Y (degrees).")(f)
    f = click.option("--env", default="default", show_default=True,
                     help="Environment image (.hdr/.exr linear, .png/.jpg sRGB), SH lighting .json (prtkit light), "
                          "or 'default' for the embedded one.  Cube-map bundles need an image.")(f)
    # kept in the click context (read by _prepare) so the commands' signatures stay as they are
    f = click.option("--light-terms", type=int, default=None, expose_value=False,
                     callback=lambda ctx, _p, v: ctx.meta.__setitem__("prtkit_light_terms", v),
                     help="Wavelet cube-map bundles: lighting terms kept per frame (>= 1; default 200).")(f)
    return f


def display_options(f):
    f = click.option("--brdf-param", multiple=True, metavar="KEY=VALUE",
                     help="Glossy BRDF parameter passed to prtkit.relight (repeatable).")(f)
    f = click.option("--ssaa", type=int, default=1, show_default=True, help="Supersampling per axis (1..8).")(f)
    f = click.option("--tonemap", type=click.Choice(TONEMAPS), default="aces", show_default=True,
                     help="Tone map for 8-bit output (docs/render.md).")(f)
    f = click.option("--exposure", type=float, default=None,
                     help="Exposure in EV stops (x 2**EV).  Default: automatic for 8-bit output, metering the "
                          "object (its median luminance to mid-grey 0.18), printed so it can be repeated; "
                          "0 for linear .exr/.hdr.")(f)
    return f


def _prepare(bundle_path, env, rotate_x, rotate_y, rotate_z, light_rotation, width, height, ssaa, exposure,
             brdf_param, camera_position, target, up, fov, azimuth, elevation, check_bundle):
    """Validate everything the three commands share, in one order, before any rendering.

    Returns ``(bundle, camera, light (n2, 3) unrotated, R, brdf, width, height, env)``; the caller
    has already checked its output path.  ``check_bundle(bundle)`` raises if the command cannot
    use the bundle (mode, comparability).
    """
    from .lighting import light_coeffs, load_light

    ctx = click.get_current_context(silent=True)
    light_terms = None if ctx is None else ctx.meta.get("prtkit_light_terms")
    if exposure is not None:
        check_exposure(exposure)
    width, height = _size(width, height, ssaa)
    R = _light_rotation(rotate_x, rotate_y, rotate_z, light_rotation)
    brdf = _brdf_params(brdf_param)
    env = _check_env(env)
    b = _load_bundle(bundle_path)
    check_bundle(b)
    _check_brdf(b, brdf)
    cam = _camera(b, width, height, camera_position, target, up, fov, azimuth, elevation)
    if not b.lighting_basis.is_sh:
        # pixel basis: the image itself, resampled per frame (prtkit.render.allfreq)
        from .allfreq import check_light_terms, environment_light

        if light_terms is not None and not b.is_wavelet and (ctx is None or ctx.info_name != "compare"):
            raise InputError(f"--light-terms applies to wavelet cube-map bundles; this {b.basis} bundle is not "
                             "wavelet-compressed")
        brdf["light_terms"] = check_light_terms(light_terms)
        light = environment_light(env, b)[0]
        return b, cam, light, R, brdf, width, height, env
    if light_terms is not None:
        raise InputError("--light-terms applies to wavelet cube-map bundles; this is an SH bundle")
    light = light_coeffs(load_light(env, b.order))
    return b, cam, light, R, brdf, width, height, env


def _render_lighting(b, light, R, env, background, sun, turbidity, ground_albedo):
    """``(lighting, background, background rotation)`` of one frame: the environment rotated by R,
    or with a sun the daylight sky (or ``--env``) in the world frame."""
    from .lighting import rotated_lighting

    if sun is not None:
        from .timeofday import day_lighting

        l, sky = day_lighting(b, sun, env, turbidity, ground_albedo)
        return l, (sky if background else None), None
    l = rotated_lighting(light, R)
    bg, bg_rot = _background(background, env, R)
    if not b.lighting_basis.is_sh and isinstance(bg, str):
        # a cube-map or probe environment: its resampled image behind the object (no SH to show)
        from .allfreq import background_image

        bg = background_image(light)
        bg_rot = R if bg is not None else None
    return l, bg, bg_rot


def _say_exposure(command: str, ev: float | None) -> None:
    """Report an automatic exposure (after the output is written: a failure stays one line)."""
    if ev is not None:
        _say(f"{command}: automatic exposure {ev:+.2f} EV (object's median luminance to mid-grey); "
             f"repeat it with --exposure {ev:.2f}")


def _resolve_world_sun(sun_text, when, lat, lon, sun_irradiance, sun_diameter, rotate_x, rotate_y, rotate_z,
                       light_rotation):
    """The options' :class:`prtkit.envmap.Sun` (None without --sun / --time); the sun is placed in
    the world, so a lighting rotation beside it is refused."""
    from .timeofday import resolve_sun

    sun = resolve_sun(sun_text, when, lat, lon, sun_irradiance, sun_diameter)
    if sun is not None and (light_rotation is not None or any((rotate_x, rotate_y, rotate_z))):
        raise InputError("--sun / --time place the sun in the world; drop --rotate-x/-y/-z and --light-rotation")
    return sun


def _check_sun_bundle(b, bundle_path) -> None:
    if b.kind not in ("diffuse", "glossy"):
        raise InputError(f"bundle '{bundle_path}': --sun / --time draw a runtime sun over diffuse and glossy bundles; "
                         f"this one is {b.kind}")


def _sun_turntable(b, cam, width, height, ssaa, sun, env, turbidity, ground_albedo, frames, fps, mode, exposure,
                   tonemap, background, sun_samples, brdf, out):
    """``turntable --sun``: the runtime sun circling about +Y (:func:`prtkit.render.turntable.sun_turntable_frames`)."""
    from ..envmap.daylight import check_turbidity
    from .renderer import Renderer
    from .turntable import save_animation, sun_turntable_frames

    check_turbidity(turbidity)
    t0 = time.perf_counter()
    r = Renderer(b, cam, width, height, ssaa=ssaa)
    kw = dict(env=env, turbidity=turbidity, ground_albedo=ground_albedo, mode=mode, background=background,
              sun_samples=sun_samples, **brdf)
    auto = None
    if exposure is None:
        # one exposure for the whole turn (no flicker), metered on the first frame's object
        first = next(sun_turntable_frames(r, sun, frames, linear=True, **kw))
        exposure = auto = metered_exposure(first, r.coverage())

    def progress(k, n):
        if sys.stderr.isatty() or k == n:
            _say(f"turntable: frame {k}/{n}")

    save_animation(out, sun_turntable_frames(r, sun, frames, exposure=exposure, tonemap=tonemap, progress=progress,
                                             **kw), fps)
    _say_exposure("turntable", auto)
    _say(f"turntable: {frames} frames {width}x{height}, the sun circling at {sun.elevation():.1f} degrees, in "
         f"{time.perf_counter() - t0:.1f} s -> {out}")


def directional_options(f):
    f = click.option("--mesh", "directional_mesh", default=None, type=click.Path(dir_okay=False),
                     help="--directional: the normal-mapped scene the bundle was baked from (default: the bake's "
                          "source file, when it is still there).")(f)
    f = click.option("--directional", is_flag=True, default=False,
                     help="Glossy SH texel bundles: shade each pixel with its normal-mapped normal from the "
                          "texel's incident radiance and the cosine lobe (docs/render.md, 'Directional texel "
                          "transfer').")(f)
    return f


def _check_directional_args(directional, mesh_path, mode, sun, brdf_param):
    """The option combinations --directional refuses, before anything is loaded."""
    from .directional import DIRECTIONAL_MODES

    if not directional:
        if mesh_path is not None:
            raise InputError("--mesh applies with --directional; add --directional or drop --mesh")
        return
    if mode not in DIRECTIONAL_MODES:
        raise InputError(f"--directional renders --mode {', '.join(DIRECTIONAL_MODES)}, not {mode}")
    if sun is not None:
        raise InputError("--directional does not draw a runtime sun (--sun / --time); drop one of them")
    if brdf_param:
        raise InputError("--directional shades the diffuse (cosine) lobe only; drop --brdf-param")


def _directional_mesh(b, mesh_path, bundle_path):
    from .directional import load_directional_mesh

    return load_directional_mesh(b, mesh_path, bundle_path)


# ---------------------------------------------------------------------- render
@click.command("render")
@click.argument("bundle_path", metavar="BUNDLE", type=click.Path(dir_okay=False))
@light_options
@click.option("--width", type=int, default=800, show_default=True, help="Image width in pixels.")
@click.option("--height", type=int, default=None, help="Image height in pixels (default width * 3/4).")
@camera_options
@display_options
@click.option("--background/--no-background", default=True, show_default=True,
              help="Show the environment (rotated with the lighting) behind the object.")
@click.option("--mode", type=click.Choice(MODE_CHOICES), default="full", show_default=True,
              help="Transfer to render: full (default route), direct, unshadowed, raw, compressed.")
@click.option("-o", "--output", required=True, type=click.Path(dir_okay=False),
              help="Output image: .png (sRGB, tone-mapped), .exr or .hdr (linear).")
@time_of_day_options
@directional_options
@object_options
def render(bundle_path, env, rotate_y, rotate_x, rotate_z, light_rotation, width, height, camera_position,
           target, up, fov, azimuth, elevation, exposure, tonemap, ssaa, brdf_param, background, mode, output,
           sun_text, when, lat, lon, sun_irradiance, sun_diameter, turbidity, ground_albedo, sun_samples,
           directional, directional_mesh, **object_args):
    """Render BUNDLE under an environment to an image (the lighting rotates, the object stays).

    With --sun or --time, a sharp sun (shadow rays per pixel) over the daylight sky (or --env as
    the sky), the sun's bounce light from the transfer (prtkit.relight.sun).

    With --probes and --object, dynamic objects lit by the relit probes, casting their shadows on
    the scene; with --frames, a .gif / .mp4 of them moving along their paths (docs/objects.md).

    With --directional (glossy SH texel bundles), each pixel's normal-mapped normal and the cosine
    lobe applied to the texel's incident radiance (docs/render.md, "Directional texel transfer").
    """
    if wants_objects(object_args):
        if directional or directional_mesh is not None:
            raise InputError("--directional / --mesh do not draw dynamic objects (--probes / --object); drop one of them")
        from .object_options import render_with_objects

        return render_with_objects({**locals(), **object_args}, sys.modules[__name__])
    from .output import check_image_path, save_image
    from .renderer import Renderer, check_mode

    out = check_image_path(output)
    t0 = time.perf_counter()
    sun = _resolve_world_sun(sun_text, when, lat, lon, sun_irradiance, sun_diameter, rotate_x, rotate_y, rotate_z,
                             light_rotation)
    _check_directional_args(directional, directional_mesh, mode, sun, brdf_param)
    b, cam, light, R, brdf, width, height, env = _prepare(
        bundle_path, env, rotate_x, rotate_y, rotate_z, light_rotation, width, height, ssaa, exposure, brdf_param,
        camera_position, target, up, fov, azimuth, elevation, lambda b: check_mode(b, mode))
    if sun is not None:
        _check_sun_bundle(b, bundle_path)
    dmesh = _directional_mesh(b, directional_mesh, bundle_path) if directional else None
    l, bg, bg_rot = _render_lighting(b, light, R, env, background, sun, turbidity, ground_albedo)
    t1 = time.perf_counter()
    if dmesh is not None:
        from .directional import DirectionalRenderer

        r = DirectionalRenderer(b, dmesh, cam, width, height, ssaa=ssaa)
    else:
        r = Renderer(b, cam, width, height, ssaa=ssaa)
    img = r.render(l, mode=mode, background=bg, background_rotation=bg_rot, sun=sun, sun_samples=sun_samples,
                   **brdf)
    t2 = time.perf_counter()
    auto = None
    if exposure is None:
        # automatic for 8-bit output: meter the object (prtkit.render.tonemap.metered_exposure)
        auto = None if out.suffix.lower() in (".exr", ".hdr") else metered_exposure(img, r.coverage())
        exposure = 0.0 if auto is None else auto
    save_image(out, img, exposure, tonemap)
    _say_exposure("render", auto)
    _say(f"render: {width}x{height} {b.kind}{' directional' if directional else ''} mode={mode} in {1000 * (t2 - t1):.0f} ms "
         f"(set-up {1000 * (t1 - t0):.0f} ms) -> {out}")


# ---------------------------------------------------------------------- turntable
@click.command("turntable")
@click.argument("bundle_path", metavar="BUNDLE", type=click.Path(dir_okay=False))
@light_options
@click.option("--frames", type=int, default=60, show_default=True, help="Frames per full turn of the lighting.")
@click.option("--fps", type=float, default=30.0, show_default=True, help="Frames per second.")
@click.option("--width", type=int, default=480, show_default=True, help="Frame width in pixels.")
@click.option("--height", type=int, default=None, help="Frame height (default width * 3/4).")
@camera_options
@display_options
@click.option("--background/--no-background", default=True, show_default=True,
              help="Show the environment turning with the lighting.")
@click.option("--mode", type=click.Choice(MODE_CHOICES), default="full", show_default=True)
@click.option("-o", "--output", required=True, type=click.Path(dir_okay=False), help="Output .gif or .mp4.")
@time_of_day_options
@directional_options
def turntable(bundle_path, env, rotate_y, rotate_x, rotate_z, light_rotation, frames, fps, width, height,
              camera_position, target, up, fov, azimuth, elevation, exposure, tonemap, ssaa, brdf_param, background, mode,
              output, sun_text, when, lat, lon, sun_irradiance, sun_diameter, turbidity, ground_albedo, sun_samples,
              directional, directional_mesh):
    """Animate BUNDLE with the lighting turning about +Y (the object and camera stay put).

    With --sun or --time the runtime sun circles about +Y at its elevation, with its sharp shadow,
    over the daylight sky (or --env as the sky, turning with it) and its bounce light."""
    from .renderer import Renderer, check_mode
    from .turntable import check_frames, check_video_path, save_animation, turntable_frames

    out = check_video_path(output)
    frames, fps = check_frames(frames, fps)
    sun = _resolve_world_sun(sun_text, when, lat, lon, sun_irradiance, sun_diameter, rotate_x, rotate_y, rotate_z,
                             light_rotation)
    _check_directional_args(directional, directional_mesh, mode, sun, brdf_param)
    b, cam, light, R0, brdf, width, height, env = _prepare(
        bundle_path, env, rotate_x, rotate_y, rotate_z, light_rotation, width, height, ssaa, exposure, brdf_param,
        camera_position, target, up, fov, azimuth, elevation, lambda b: check_mode(b, mode))
    dmesh = _directional_mesh(b, directional_mesh, bundle_path) if directional else None
    if sun is not None:
        _check_sun_bundle(b, bundle_path)
        return _sun_turntable(b, cam, width, height, ssaa, sun, env, turbidity, ground_albedo, frames, fps, mode,
                              exposure, tonemap, background, sun_samples, brdf, out)
    bg, _ = _background(background, env, R0)
    if not b.lighting_basis.is_sh and isinstance(bg, str):
        from .allfreq import background_image

        bg = background_image(light)
    t0 = time.perf_counter()
    if dmesh is not None:
        from .directional import DirectionalRenderer

        r = DirectionalRenderer(b, dmesh, cam, width, height, ssaa=ssaa)
    else:
        r = Renderer(b, cam, width, height, ssaa=ssaa)

    def progress(k, n):
        if sys.stderr.isatty() or k == n:
            _say(f"turntable: frame {k}/{n}")

    if exposure is None:
        # one exposure for the whole turn (no flicker), metered on the first frame's object
        from .lighting import rotated_lighting

        first = r.render(rotated_lighting(light, R0, exact_unrotated=False), mode=mode, **brdf)
        exposure = auto = metered_exposure(first, r.coverage())
    else:
        auto = None
    gen = turntable_frames(r, light, frames, base_rotation=R0, mode=mode, exposure=exposure, tonemap=tonemap,
                           background=bg, progress=progress, **brdf)
    save_animation(out, gen, fps)
    _say_exposure("turntable", auto)
    _say(f"turntable: {frames} frames {width}x{height} in {time.perf_counter() - t0:.1f} s -> {out}")


# ---------------------------------------------------------------------- compare
@click.command("compare")
@click.argument("bundle_path", metavar="BUNDLE", type=click.Path(dir_okay=False))
@light_options
@click.option("--width", type=int, default=320, show_default=True, help="Width of one panel in pixels.")
@click.option("--height", type=int, default=None, help="Height of one panel (default width * 3/4).")
@camera_options
@display_options
@click.option("--keep", type=float, default=None,
              help="Cube-map bundles without wavelet storage: fraction of wavelet coefficients kept when the "
                   "wavelet panel compresses the raw transfer on the fly (0, 1]; default 0.02.")
@click.option("-o", "--output", required=True, type=click.Path(dir_okay=False), help="Output sheet (.png).")
@time_of_day_options
def compare(bundle_path, env, rotate_y, rotate_x, rotate_z, light_rotation, width, height, camera_position,
            target, up, fov, azimuth, elevation, exposure, tonemap, ssaa, brdf_param, keep, output,
            sun_text, when, lat, lon, sun_irradiance, sun_diameter, turbidity, ground_albedo, sun_samples):
    """One labelled sheet: unshadowed, shadowed, interreflected, CPCA and the CPCA error map.

    With --sun or --time every panel adds the runtime sun (sharp shadow per pixel) as its transfer
    sees it, over the daylight sky (or --env as the sky); the CPCA panel's sun bounce comes from
    the sun-split compression.  Cube-map bundles: SH order 5 | Haar wavelets | raw, and the two
    difference panels."""
    from pathlib import Path

    from .lighting import rotate_light
    from .output import check_image_path, encode_png
    from .allfreq import check_pixel_comparable, pixel_basis_sheet
    from .sheet import check_comparable, compare_sheet
    from ..fileio import atomic_write_bytes

    out = check_image_path(output, "comparison sheet", extensions=(".png",))
    sun = _resolve_world_sun(sun_text, when, lat, lon, sun_irradiance, sun_diameter, rotate_x, rotate_y, rotate_z,
                             light_rotation)
    b, cam, light, R, brdf, width, height, env = _prepare(
        bundle_path, env, rotate_x, rotate_y, rotate_z, light_rotation, width, height, ssaa, exposure, brdf_param,
        camera_position, target, up, fov, azimuth, elevation,
        lambda b: check_comparable(b) if b.lighting_basis.is_sh else check_pixel_comparable(b))
    if sun is not None:
        _check_sun_bundle(b, bundle_path)
        if not b.lighting_basis.is_sh:
            raise InputError(f"bundle '{bundle_path}': compare --sun / --time draws SH bundles; for this {b.basis} "
                             "bundle render each route with prtkit render --sun")
    if not b.lighting_basis.is_sh:
        from .allfreq import check_keep

        if keep is not None:
            check_keep(keep)
        rows = f"{b.n_rows} {'texels' if b.layout == 'texel' else 'vertices'}"
        title = f"{Path(bundle_path).name}  ({b.basis}, {rows})  env: {Path(env).name}"
        sheet, stats = pixel_basis_sheet(b, light, R, cam, width, height, exposure=exposure, tonemap=tonemap,
                                         ssaa=ssaa, keep=keep, light_terms=brdf.pop("light_terms"), title=title)
        atomic_write_bytes(out, encode_png(sheet))
        _say_exposure("compare", stats["exposure"] if stats["exposure_auto"] else None)
        _say(f"compare: rel. RMS error vs raw {b.basis}: SH order 5 {100 * stats['sh5_vertex_rel_rms']:.2f} % "
             f"(image {100 * stats['sh5_image_rel_rms']:.2f} %), wavelet keep {stats['keep']:g} / "
             f"{stats['light_terms']} terms {100 * stats['wavelet_vertex_rel_rms']:.2f} % "
             f"(image {100 * stats['wavelet_image_rel_rms']:.2f} %, {stats['wavelet_source']}) -> {out}")
        return
    if keep is not None:
        raise InputError("--keep applies to cube-map bundles (the on-the-fly wavelet panel); this is an SH bundle")
    l = rotate_light(light, R)
    title = f"{Path(bundle_path).name}  ({b.kind}, order {b.order}, {b.n_vertices} vertices)  env: {Path(env).name}"
    if sun is not None:
        from .timeofday import day_lighting

        l, _ = day_lighting(b, sun, env, turbidity, ground_albedo)
        sky = "daylight sky" if str(env) == "default" else f"sky {Path(env).name}"
        title = (f"{Path(bundle_path).name}  ({b.kind}, order {b.order}, {b.n_vertices} vertices)  {sky}, sun at "
                 f"{sun.elevation():.1f} degrees")
    sheet, stats = compare_sheet(b, l, cam, width, height, exposure=exposure, tonemap=tonemap, ssaa=ssaa,
                                 title=title, sun=sun, sun_samples=sun_samples, **brdf)
    atomic_write_bytes(out, encode_png(sheet))
    _say_exposure("compare", stats["exposure"] if stats["exposure_auto"] else None)
    _say(f"compare: vertex rel. RMS error {100 * stats['vertex_rel_rms']:.3f} %, image {100 * stats['image_rel_rms']:.3f} %, "
         f"K={stats['K']} P={stats['P']}, {stats['raw_bytes']} -> {stats['compressed_bytes']} bytes -> {out}")
