"""``prtkit view``: serve a bundle to the WebGL2 viewer on a local port."""

from __future__ import annotations

import signal
import sys
import webbrowser

import click

from .server import is_loopback, serve


@click.command("view")
@click.argument("bundle", type=click.Path(dir_okay=False))
@click.option("--env", "envs", multiple=True, type=click.Path(dir_okay=False),
              help="Environment map offered in the viewer (.hdr, .exr, .png/.jpg lat-long, or 'default'); repeatable.")
@click.option("--port", default=0, show_default=True, type=click.IntRange(0, 65535),
              help="TCP port; 0 picks a free one.")
@click.option("--host", default="127.0.0.1", show_default=True,
              help="Interface to listen on. Anything but loopback exposes the bundle to the network.")
@click.option("--open", "open_browser", is_flag=True, help="Open the viewer in the default web browser.")
@click.option("--verbose", is_flag=True, help="Log every request to stderr.")
@click.option("--probes", "probes", default=None, type=click.Path(dir_okay=False),
              help="A probe grid bundle of the scene (docs/probes.md): relit with the scene, it lights dynamic "
                   "objects you drag around (a sphere and the spot cow, or --object).")
@click.option("--object", "objects", multiple=True, type=click.Path(dir_okay=False),
              help="With --probes: a mesh (.obj, .ply, .stl, .off, .glb) to drag around, lit by the probes; repeatable.")
@click.option("--mesh", "mesh", default=None, type=click.Path(dir_okay=False),
              help="A glossy texel bundle's normal-mapped scene, for the page's directional option (the normal map "
                   "per pixel, as prtkit render --directional); default: the bake's source scene when it is there.")
def view(bundle, envs, port, host, open_browser, verbose, probes, objects, mesh):
    """Relight BUNDLE in real time in a web browser (WebGL2).

    Prints the URL and serves until Ctrl-C.  Shift-drag rotates the lighting; drop any .hdr file
    on the page to light the scene with it.  Cube-map (cubemap:N) bundles are relit from the
    --env images (dropped files cannot light them): wavelet and CPCA ones in the page itself,
    raw and H-matrix ones by this server each frame (the printout says which).
    """
    server, url = serve(bundle, port, host=host, envs=envs, background=False, verbose=verbose, probes=probes,
                        objects=objects, mesh=mesh)

    def _terminate(signum, frame):
        raise KeyboardInterrupt

    previous = signal.signal(signal.SIGTERM, _terminate)
    try:
        if not is_loopback(host):
            click.echo(f"prtkit view: warning: listening on {host}, reachable from other machines", err=True)
        click.echo(url)
        click.echo(f"prtkit view: serving {bundle} at {url} (Ctrl-C to stop)", err=True)
        pixel = server.data.pixel
        if pixel is not None:                       # cube-map bundles: which frames run where
            click.echo(f"prtkit view: {pixel.engine_text()}", err=True)
        sys.stdout.flush()
        if open_browser:
            webbrowser.open(url)
        server.serve_forever(poll_interval=0.2)
    except KeyboardInterrupt:
        click.echo("prtkit view: stopped", err=True)
    finally:
        signal.signal(signal.SIGTERM, previous)
        server.server_close()
