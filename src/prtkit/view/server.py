"""The local HTTP server behind ``prtkit view``.

It serves exactly two things: the built viewer (the files of ``static/``, read into memory at
start-up) and one bundle's arrays, plus the environment maps it was given.  Routes::

    GET /                     the viewer page (static/index.html)
    GET /static/<file>        a viewer asset (exact file name, no sub-paths)
    GET /api/scene.json       bundle meta, array table {name: {dtype, shape, nbytes, url}}, envs
    GET /api/array/<name>     one array, raw little-endian bytes (float32 / uint32 / uint8)
    GET /api/env/<i>          environment i: a Radiance .hdr (passed through) or a PFM float image
    GET /api/relight?...      cube-map bundles only: one frame's per-row irradiance (pixel.py),
                              float32; bad query values get 400 with a fixed reason

Everything else is 404; methods other than GET/HEAD get 405; a request line over
:data:`MAX_URL_LENGTH` characters gets 414, a malformed request 400 (from
:class:`http.server.BaseHTTPRequestHandler`).  Routing is a dictionary lookup on the undecoded
path, so ``..``, percent-encoded traversal, absolute paths and directory listings cannot reach the
file system at all; static files whose real path leaves ``static/`` (symlinks) are never loaded.
Requests whose ``Host`` header names another host are refused (403), which defeats DNS-rebinding
pages reading the bundle through the user's browser.
"""

from __future__ import annotations

import gzip
import ipaddress
import json
import mimetypes
import socket
import sys
import threading
from http import HTTPStatus
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path

import numpy as np

from ..errors import FileFormatError, InputError, MissingFileError
from ..fileio import check_input_file
from .pixel import RELIGHT_ROUTE, BadQuery, PixelBasisFrames, is_transfer_array

STATIC_DIR = Path(__file__).resolve().parent / "static"

#: Longest request target accepted (characters); longer ones get 414 URI Too Long.
MAX_URL_LENGTH = 2048
#: Seconds a connection may stay idle before the server drops it (slow clients cannot pin threads).
SOCKET_TIMEOUT_S = 30.0
#: Version of the JSON/binary protocol between this server and the viewer.
PROTOCOL_VERSION = 1

_CONTENT_TYPES = {".js": "text/javascript; charset=utf-8", ".css": "text/css; charset=utf-8",
                  ".html": "text/html; charset=utf-8", ".json": "application/json",
                  ".map": "application/json", ".txt": "text/plain; charset=utf-8"}
_CSP = ("default-src 'none'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self'; img-src 'self' data: blob:; "
        "connect-src 'self'; base-uri 'none'; form-action 'none'; frame-ancestors 'none'")


# ---------------------------------------------------------------------------- payload preparation
def _wire_array(name: str, arr: np.ndarray) -> tuple[str, bytes]:
    """Convert a bundle array to the viewer's wire dtype: (dtype name, raw little-endian bytes).

    Floats go as float32 (vertex ``colors`` included), integer indices as uint32 (cluster ids,
    faces and ``face_material`` are validated non-negative by the bundle), the sRGB textures
    (``texture`` of a v1 bundle, ``texture_<i>`` of a v2 scene) and the linear normal maps of the
    directional option (``normalmap_<i>``, :mod:`prtkit.view.directional`) as uint8.
    """
    if name == "texture" or any(name.startswith(k) and name[len(k):].isdigit() for k in ("texture_", "normalmap_")):
        return "uint8", np.ascontiguousarray(arr, dtype=np.uint8).tobytes()
    kind = arr.dtype.kind
    if kind == "f":
        return "float32", np.ascontiguousarray(arr, dtype="<f4").tobytes()
    if kind in "iu":
        if arr.size and int(arr.min()) < 0:
            raise FileFormatError(f"bundle array '{name}' has negative entries")
        if arr.size and int(arr.max()) > 0xFFFFFFFF:
            raise FileFormatError(f"bundle array '{name}' has entries beyond uint32")
        return "uint32", np.ascontiguousarray(arr, dtype="<u4").tobytes()
    raise FileFormatError(f"bundle array '{name}' has dtype {arr.dtype}, which the viewer cannot use")


def _pfm_bytes(img: np.ndarray) -> bytes:
    """(H, W, 3) float image (row 0 = top) as a little-endian colour PFM (rows stored bottom-up)."""
    img = np.ascontiguousarray(np.asarray(img, dtype="<f4")[::-1])
    H, W = img.shape[:2]
    return f"PF\n{W} {H}\n-1.0\n".encode("ascii") + img.tobytes()


def _load_environment(path, *, cube_basis: str | None = None) -> tuple[str, bytes, np.ndarray | None]:
    """Read an environment map for the viewer: (display name, .hdr or .pfm bytes, image or None).

    ``.hdr`` files are validated with prtkit's reader and passed through unchanged (the viewer
    decodes RGBE itself, exactly as :func:`prtkit.envmap.read_hdr` does); any other image
    :func:`prtkit.envmap.read_image` reads (OpenEXR, sRGB PNG/JPEG decoded to linear) is sent as a
    float PFM.  ``"default"`` names the embedded default environment.  Only equirect images can be
    shown (the viewer's background and projection are lat-long).

    ``cube_basis`` (a ``"cubemap:N"`` bundle's basis): the decoded image is returned too, as
    :func:`prtkit.envmap.read_image` gives it (the server projects it onto the cube texels every
    frame); an SH lighting ``.json`` is refused, it has no image to project.
    """
    from ..envmap import default_environment_path, detect_layout, read_hdr, read_image
    from ..envmap.io import file_kind

    if str(path) == "default":
        path = default_environment_path()
    p = check_input_file(path, "environment map")
    if cube_basis is not None and file_kind(p) == "json":
        raise InputError(f"environment map '{p}' is SH lighting (.json); a {cube_basis} bundle needs an environment "
                         "image (.hdr, .exr, .png/.jpg lat-long) to project onto its cube texels")
    if p.suffix.lower() in (".hdr", ".pic", ".rgbe"):
        read_hdr(p)  # raises FileFormatError with a one-line reason for a bad file
        image = None
        if cube_basis is not None:
            image = read_image(p)
            if image.ndim != 3 or image.shape[1] != 2 * image.shape[0]:
                raise InputError(f"environment map '{p}': the viewer needs an equirectangular (2:1 lat-long) RGB image, "
                                 f"got shape {image.shape}")
        return p.name, p.read_bytes(), image
    img = np.asarray(read_image(p), dtype=np.float32)
    try:
        layout = detect_layout(img.shape)
    except InputError:
        layout = None
    if img.ndim != 3 or img.shape[2] < 3 or layout != "equirect":
        raise InputError(f"environment map '{p}': the viewer needs an equirectangular (2:1 lat-long) RGB image, "
                         f"got shape {img.shape}")
    img = img[..., :3]
    return p.name, _pfm_bytes(img), (img if cube_basis is not None else None)


def default_environment():
    """Path of prtkit's embedded default environment, or None if this install has none."""
    from ..envmap import default_environment_path

    p = Path(default_environment_path())
    return p if p.is_file() else None


def glossy_brdf(bundle) -> dict:
    """The Phong parameters the viewer shades a glossy bundle with (prtkit.relight's resolution).

    ``phong_zh`` are the zonal coefficients z_l of the normalised Phong lobe
    (:func:`prtkit.sh.phong_zh`), so the viewer's lobe is the CPU relighter's exactly.
    """
    from ..relight import resolve_brdf
    from ..sh import phong_zh

    b = resolve_brdf(bundle.meta)
    out = b.as_meta()
    out["phong_zh"] = [float(z) for z in phong_zh(bundle.order, b.exponent)]
    return out


def _glossy_scene(bundle, arrays: dict, table: dict) -> dict:
    """scene.json's ``brdf`` of a glossy bundle; GGX lobes (one BRDF, or per-row glTF materials)
    add ``brdf["ggx"]`` and the arrays ``ggx_table`` / ``ggx_rows`` of :mod:`prtkit.view.glossy`."""
    from .glossy import ggx_payload

    out = glossy_brdf(bundle)
    ggx = ggx_payload(bundle) if bundle.lighting_basis.is_sh else None
    if ggx is not None:
        out["ggx"] = ggx[0]
        for name, arr in ggx[1].items():
            dtype, raw = _wire_array(name, arr)
            arrays[name] = raw
            table[name] = {"dtype": dtype, "shape": [int(s) for s in arr.shape], "nbytes": len(raw),
                           "url": f"/api/array/{name}"}
    return out


class ViewData:
    """Everything the server sends, prepared (and validated) once at start-up.

    Parameters
    ----------
    bundle_path : path
        A prtkit bundle; a missing, truncated or corrupt file raises a :class:`PrtkitError`.
    envs : list of paths
        Environment maps offered in the viewer's picker, after the embedded default.
    mesh : path, optional
        Glossy SH texel bundles: the normal-mapped scene they were baked from, for the page's
        directional option (:mod:`prtkit.view.directional`); default: the bake's recorded source
        when it is there and has a normal map.
    """

    def __init__(self, bundle_path, envs=(), *, include_default_env: bool = True, probes=None, objects=(),
                 mesh=None):
        from ..bundle import load

        p = check_input_file(bundle_path, "bundle")
        bundle = load(p)  # verifies the container checksums and the bundle schema
        pixel_basis = not bundle.lighting_basis.is_sh
        if pixel_basis and bundle.kind == "glossy":
            raise InputError(f"bundle '{p}': glossy {bundle.basis} bundles are not supported by the viewer (diffuse "
                             "ones are); render them with prtkit render")
        self.bundle_name = p.name
        self.arrays: dict[str, bytes] = {}
        table = {}
        for name, arr in bundle.arrays.items():
            if pixel_basis and is_transfer_array(name):
                continue  # the server forms each frame (pixel.py); the page gets geometry and materials
            dtype, raw = _wire_array(name, np.asarray(arr))
            self.arrays[name] = raw
            table[name] = {"dtype": dtype, "shape": [int(s) for s in arr.shape], "nbytes": len(raw),
                           "url": f"/api/array/{name}"}
        self.env_payloads: list[bytes] = []
        env_list = []
        paths = list(envs)
        default = default_environment() if include_default_env else None
        if default is not None:
            paths = [default if str(e) == "default" else e for e in paths]
            if all(Path(e).resolve() != default.resolve() for e in paths):
                paths.insert(0, default)
        images = []
        for i, e in enumerate(paths):
            name, payload, image = _load_environment(e, cube_basis=bundle.basis if pixel_basis else None)
            if default is not None and Path(e) == default:
                name = f"{name} (default)"
            self.env_payloads.append(payload)
            images.append(image)
            env_list.append({"name": name, "url": f"/api/env/{i}", "nbytes": len(payload)})
        #: Cube-map bundles: the per-frame product (GET /api/relight), else None.
        self.pixel: PixelBasisFrames | None = None
        if pixel_basis:
            if not images:
                raise InputError(f"bundle '{p}' has basis {bundle.basis}: the viewer lights it with an environment "
                                 "image projected onto its cube texels; pass one with --env FILE.hdr")
            self.pixel = PixelBasisFrames(bundle, images)
            self.arrays.update(self.pixel.page_arrays())   # wavelet / CPCA: the page forms the frames itself
        meta = json.loads(json.dumps(bundle.meta, allow_nan=False, default=str))
        scene = {"protocol": PROTOCOL_VERSION, "name": p.name, "meta": meta, "arrays": table, "envs": env_list}
        if bundle.kind == "glossy":
            scene["brdf"] = _glossy_scene(bundle, self.arrays, table)
        # glossy SH texel bundles of a normal-mapped scene: the per-pixel normal map (directional.py)
        from .directional import directional_mesh, directional_payload

        dmesh = directional_mesh(bundle, p, mesh)
        if dmesh is not None:
            scene["directional"], extra = directional_payload(bundle, dmesh)
            for name, arr in extra.items():
                dtype, raw = _wire_array(name, arr)
                self.arrays[name] = raw
                table[name] = {"dtype": dtype, "shape": [int(s) for s in arr.shape], "nbytes": len(raw),
                               "url": f"/api/array/{name}"}
        if self.pixel is not None:
            scene["pixel_basis"] = self.pixel.describe()
        #: ``--probes`` (probes.py): the probe grid and dynamic objects, {url path: bytes}.
        self.probe_routes: dict[str, bytes] = {}
        if probes is not None:
            from .probes import ProbePayload

            payload = ProbePayload(probes, bundle, objects)
            scene["probes"], self.probe_routes = payload.describe, payload.routes
        elif objects:
            raise InputError("--object places dynamic objects lit by probes; give the probe bundle with --probes")
        self.scene_json = json.dumps(scene, sort_keys=True).encode("utf-8")
        self.static = _load_static(STATIC_DIR)
        self.static_gz = {name: _gzip(body) for name, (body, _) in self.static.items()}
        if "index.html" not in self.static or "viewer.js" not in self.static:
            raise MissingFileError(f"the built viewer is missing from {STATIC_DIR}; rebuild it with "
                                   "'cd viewer && npm ci && npm run build'")


def _load_static(root: Path) -> dict[str, tuple[bytes, str]]:
    """Read the viewer assets: {file name: (bytes, content type)}.

    Only regular files directly in ``root`` whose real path stays inside ``root`` are taken, so a
    symlink pointing out of the folder is never served.
    """
    out = {}
    if not root.is_dir():
        return out
    real_root = root.resolve()
    for entry in sorted(root.iterdir()):
        try:
            real = entry.resolve(strict=True)
        except (OSError, RuntimeError):
            continue
        if real.parent != real_root or not real.is_file() or entry.name.startswith("."):
            continue
        ctype = _CONTENT_TYPES.get(entry.suffix.lower()) or mimetypes.guess_type(entry.name)[0] or "application/octet-stream"
        out[entry.name] = (real.read_bytes(), ctype)
    return out


def _gzip(body: bytes) -> bytes:
    """Deterministic gzip (mtime 0) of a static asset, sent to clients that accept it."""
    return gzip.compress(body, compresslevel=9, mtime=0)


# ---------------------------------------------------------------------------- HTTP
class _Handler(BaseHTTPRequestHandler):
    server_version = "prtkit-view"
    sys_version = ""
    protocol_version = "HTTP/1.1"
    timeout = SOCKET_TIMEOUT_S

    # BaseHTTPRequestHandler reads the request line with a 65537-byte limit and answers 414 past
    # it; we apply our own, much lower limit in parse_request.
    def parse_request(self) -> bool:
        if len(self.raw_requestline) > MAX_URL_LENGTH + 32:
            self.requestline, self.request_version, self.command = "", "HTTP/0.9", None
            self.close_connection = True
            self.send_error(HTTPStatus.REQUEST_URI_TOO_LONG)
            return False
        return super().parse_request()

    def log_message(self, fmt, *args):  # quiet by default; --verbose turns on access logs
        if self.server.verbose:
            sys.stderr.write("prtkit view: %s - %s\n" % (self.address_string(), fmt % args))

    def _host_ok(self) -> bool:
        host = self.headers.get("Host")
        if host is None:
            return True  # HTTP/1.0 clients
        return host.lower() in self.server.allowed_hosts

    def _route(self):
        """(status, body or None, content type, static asset name or None) for the target."""
        target = self.path
        if len(target) > MAX_URL_LENGTH:
            return HTTPStatus.REQUEST_URI_TOO_LONG, None, None, None
        path = target.split("?", 1)[0].split("#", 1)[0]
        d: ViewData = self.server.data
        if path in ("/", "/index.html"):
            body, ctype = d.static["index.html"]
            return HTTPStatus.OK, body, ctype, "index.html"
        if path == "/api/scene.json":
            return HTTPStatus.OK, d.scene_json, "application/json", None
        if path.startswith("/static/"):
            name = path[len("/static/"):]
            hit = d.static.get(name)
            if hit is not None:
                return HTTPStatus.OK, hit[0], hit[1], name
        elif path.startswith("/api/array/"):
            raw = d.arrays.get(path[len("/api/array/"):])
            if raw is not None:
                return HTTPStatus.OK, raw, "application/octet-stream", None
        elif path.startswith("/api/env/"):
            key = path[len("/api/env/"):]
            if key.isdigit() and key.isascii() and int(key) < len(d.env_payloads) and str(int(key)) == key:
                return HTTPStatus.OK, d.env_payloads[int(key)], "application/octet-stream", None
        elif path in d.probe_routes:
            return HTTPStatus.OK, d.probe_routes[path], "application/octet-stream", None
        elif path == RELIGHT_ROUTE and d.pixel is not None:
            return self._relight(d.pixel, target.split("?", 1)[1].split("#", 1)[0] if "?" in target else "")
        return HTTPStatus.NOT_FOUND, None, None, None

    def _relight(self, frames: PixelBasisFrames, query: str):
        """GET /api/relight (cube-map bundles, pixel.py): one frame's per-row irradiance, float32."""
        try:
            env, R, route, terms, draft = frames.parse(query)
        except BadQuery as exc:
            self._reason = str(exc)  # a fixed sentence of pixel.py, never the request's own text
            return HTTPStatus.BAD_REQUEST, None, None, None
        try:
            body, ms = frames.frame(env, R, route, terms, draft)
        except Exception as exc:  # a kernel failure must not kill the connection thread silently
            self.log_error("relight failed: %s", exc)
            self._reason = "the frame could not be computed (see the server's log with --verbose)"
            return HTTPStatus.INTERNAL_SERVER_ERROR, None, None, None
        self._extra_headers = {"X-Prtkit-Compute-Ms": f"{ms:.3f}"}
        return HTTPStatus.OK, body, "application/octet-stream", None

    def _respond(self, head_only: bool):
        self._reason, self._extra_headers = None, {}
        if not self._host_ok():
            self.send_error(HTTPStatus.FORBIDDEN, "unexpected Host header")
            return
        status, body, ctype, static_name = self._route()
        if body is None:
            self.send_error(status)
            return
        gz = static_name is not None and "gzip" in self.headers.get("Accept-Encoding", "").lower()
        if gz:
            body = self.server.data.static_gz[static_name]
        self.send_response(status)
        self.send_header("Content-Type", ctype)
        if static_name is not None:
            self.send_header("Vary", "Accept-Encoding")
        if gz:
            self.send_header("Content-Encoding", "gzip")
        self.send_header("Content-Length", str(len(body)))
        self.send_header("Cache-Control", "no-store")
        self.send_header("X-Content-Type-Options", "nosniff")
        self.send_header("Referrer-Policy", "no-referrer")
        self.send_header("Cross-Origin-Resource-Policy", "same-origin")
        for k, v in self._extra_headers.items():
            self.send_header(k, v)
        if ctype.startswith("text/html"):
            self.send_header("Content-Security-Policy", _CSP)
            self.send_header("X-Frame-Options", "DENY")
        self.end_headers()
        if not head_only:
            try:
                self.wfile.write(body)
            except (BrokenPipeError, ConnectionResetError):
                self.close_connection = True

    def do_GET(self):
        self._respond(head_only=False)

    def do_HEAD(self):
        self._respond(head_only=True)

    def _not_allowed(self):
        self.send_response(HTTPStatus.METHOD_NOT_ALLOWED)
        self.send_header("Allow", "GET, HEAD")
        self.send_header("Content-Length", "0")
        self.send_header("Connection", "close")
        self.end_headers()
        self.close_connection = True

    do_POST = do_PUT = do_DELETE = do_PATCH = do_OPTIONS = do_TRACE = do_CONNECT = _not_allowed

    def send_error(self, code, message=None, explain=None):
        # Plain-text errors without echoing the request back (no reflected content).
        try:
            short = HTTPStatus(code).phrase
        except ValueError:
            short = "Error"
        body = f"{int(code)} {short}\n".encode("ascii")
        reason = getattr(self, "_reason", None)
        if reason:  # fixed text of the relight route's checks (pixel.py), never request content
            body += f"{reason}\n".encode("ascii")
        if self.request_version == "HTTP/0.9":
            # Failures before the version is known: answer with a real status line anyway.
            self.request_version = "HTTP/1.0"
        self.log_error("code %d, message %s", int(code), message or short)
        self.send_response(code, short)
        self.send_header("Content-Type", "text/plain; charset=utf-8")
        self.send_header("Content-Length", str(len(body)))
        self.send_header("X-Content-Type-Options", "nosniff")
        if int(code) >= 400 and int(code) != 404:
            self.send_header("Connection", "close")
            self.close_connection = True
        self.end_headers()
        if self.command != "HEAD":
            try:
                self.wfile.write(body)
            except (BrokenPipeError, ConnectionResetError):
                self.close_connection = True

    def log_error(self, fmt, *args):
        if self.server.verbose:
            super().log_error(fmt, *args)


class ViewServer(ThreadingHTTPServer):
    """A :class:`ThreadingHTTPServer` bound to ``host:port`` serving one :class:`ViewData`.

    Use :func:`serve` to build one; ``url`` is where the viewer is, ``close()`` stops it.
    """

    daemon_threads = True
    allow_reuse_address = True
    request_queue_size = 64

    def __init__(self, data: ViewData, host: str = "127.0.0.1", port: int = 0, *, verbose: bool = False):
        self.data = data
        self.verbose = verbose
        family = socket.AF_INET6 if ":" in host else socket.AF_INET
        self.address_family = family
        try:
            super().__init__((host, port), _Handler)
        except OSError as exc:
            raise InputError(f"cannot listen on {host}:{port} ({exc.strerror or exc}); choose another --port or --host") from None
        bound_port = self.server_address[1]
        self.host, self.port = host, bound_port
        shown = f"[{host}]" if family == socket.AF_INET6 else host
        if host in ("0.0.0.0", "::"):
            shown = "127.0.0.1" if family == socket.AF_INET else "[::1]"
        self.url = f"http://{shown}:{bound_port}/"
        names = {"localhost", "127.0.0.1", "[::1]", shown}
        if host not in ("0.0.0.0", "::"):
            names.add(f"[{host}]" if family == socket.AF_INET6 else host)
        else:
            names.add(socket.gethostname().lower())
        self.allowed_hosts = {f"{n}:{bound_port}".lower() for n in names} | {n.lower() for n in names if bound_port == 80}
        self._thread: threading.Thread | None = None

    def start_background(self) -> "ViewServer":
        """Serve in a daemon thread (tests, notebooks); returns ``self``."""
        self._thread = threading.Thread(target=self.serve_forever, name="prtkit-view", daemon=True)
        self._thread.start()
        return self

    def close(self) -> None:
        """Stop serving and release the socket (idempotent)."""
        if self._thread is not None:
            self.shutdown()
            self._thread.join(timeout=5)
            self._thread = None
        self.server_close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def is_loopback(host: str) -> bool:
    """Whether ``host`` (an address or 'localhost') is a loopback interface."""
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


def check_port(port) -> int:
    if isinstance(port, bool) or not isinstance(port, (int, np.integer)) or not (0 <= int(port) <= 65535):
        raise InputError(f"port must be an integer in 0..65535 (0 picks a free one), got {port!r}")
    return int(port)


def serve(bundle_path, port: int = 0, *, host: str = "127.0.0.1", envs=(), background: bool = True,
          verbose: bool = False, include_default_env: bool = True, probes=None,
          objects=(), mesh=None) -> tuple[ViewServer, str]:
    """Start the viewer server for ``bundle_path``: returns ``(server, url)``.

    Parameters
    ----------
    bundle_path : path
        The bundle to show; validated (checksums, schema) before the socket opens.
    port : int
        TCP port, 0 for a free one (the bound port is in ``server.port`` and the URL).
    host : str
        Interface to bind; loopback (127.0.0.1) unless told otherwise.
    envs : sequence of paths
        Extra environment maps for the viewer's picker (.hdr, .exr).
    background : bool
        True: serve from a daemon thread and return at once (call ``server.close()``).  False:
        return the unstarted server; the caller runs ``server.serve_forever()``.
    probes : path, optional
        A probe grid bundle of the scene (docs/probes.md): the page relights it with the scene and
        lights dynamic objects from it (:mod:`prtkit.view.probes`).
    objects : sequence of paths
        Dynamic object meshes for the probes (default: a sphere and the spot cow).
    mesh : path, optional
        A glossy SH texel bundle's normal-mapped scene, for the page's directional option
        (default: the bake's recorded source when it has a normal map).
    """
    port = check_port(port)
    data = ViewData(bundle_path, envs, include_default_env=include_default_env, probes=probes, objects=objects,
                    mesh=mesh)
    server = ViewServer(data, host, port, verbose=verbose)
    if background:
        server.start_background()
    return server, server.url
