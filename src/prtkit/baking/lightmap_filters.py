"""The lightmap filters of a texel bake: denoising, then seam stitching, on the finished transfer.

Both run once the ray passes are done, on the total transfer and on ``transfer_direct`` alike
(each is a map applied to every coefficient of every row, so the radiance of every lighting is
filtered), in float64, and the result is stored as float32 like any transfer:

1. :func:`prtkit.baking.denoise.denoise_rows` (``denoise`` levels > 0): noise within each chart;
   its visibility guide is the shadowed transfer's visible fraction (diffuse bakes), its prior the
   unshadowed transfer of each texel's normal (diffuse SH bakes: the filter never blurs it);
2. :func:`prtkit.baking.stitch.stitch_rows` (``stitch_seams``): agreement across the seams between
   charts, which the denoiser never crosses.

They see only the finished rows, not how they were computed, so the bake stays bit-identical for
any chunking, worker count or resume.  The bundle's ``meta["lightmap_filters"]`` records what ran
(absent when nothing did).  See docs/texels.md, "Seams" and "Denoising".
"""

from __future__ import annotations

import numpy as np

from ..errors import InputError


def check_lightmap_filters(opts, put) -> None:
    """Check ``stitch_seams`` and ``denoise`` of a :class:`~prtkit.baking.options.BakeOptions`."""
    from .denoise import check_denoise

    if not isinstance(opts.stitch_seams, (bool, np.bool_)):
        raise InputError(f"stitch_seams must be True or False, got {opts.stitch_seams!r}")
    put("stitch_seams", bool(opts.stitch_seams))
    put("denoise", check_denoise(opts.denoise))
    asked = " and ".join(n for n, on in (("stitch_seams", opts.stitch_seams), ("denoise", opts.denoise)) if on)
    if asked and opts.texels is None:
        raise InputError(f"{asked}: filters a lightmap, so it needs a texel bake; add texels=N (--texels N)")
    if asked and opts.compress is not None:
        raise InputError(f"{asked}: works on raw transfer rows, not on rows streamed into wavelets; "
                         "drop compress='wavelet' (--compress)")


def filter_texel_transfer(rows, mesh, opts, transfer, direct):
    """Denoise then stitch a texel bake's transfer.

    Parameters
    ----------
    rows : prtkit.baking.texels.TexelRows
    mesh : prtkit.mesh.Mesh
        The baked mesh (its positions and normals find the seams).
    opts : BakeOptions
        ``stitch_seams``, ``denoise``, ``basis``, ``glossy``, ``samples``.
    transfer : (R, C, n2) or (R, C, n2, n2) float32
    direct : (R, 1, n2) or (R, 1, n2, n2) float32, or None

    Returns
    -------
    transfer, direct : float32 arrays of the same shapes (``direct`` None when given None)
    meta : dict, what ran (``denoise`` and ``stitch_seams`` entries)
    """
    meta: dict = {}
    R = transfer.shape[0]
    # one matrix, the transfer's columns then the direct transfer's: both get the same weights
    # (every column is filtered alike), for one pass of the filter and one solve of the stitch
    parts = [transfer] if direct is None else [transfer, direct]
    x = np.concatenate([np.asarray(a, dtype=np.float64).reshape(R, -1) for a in parts], axis=1)
    if opts.denoise:
        from .denoise import denoise_rows, unshadowed_transfer, visibility_guide

        guide = var = prior = None
        shadowed = transfer if direct is None else direct
        if not opts.glossy and shadowed.shape[1] == 1:
            guide, var = visibility_guide(shadowed, opts.basis == "sh", opts.samples)
        if not opts.glossy and opts.basis == "sh":
            # every channel of the transfer and of the direct transfer has the same prior
            n2 = transfer.shape[-1]
            u = unshadowed_transfer(rows.samples.normals, int(round(n2 ** 0.5)))
            prior = np.tile(u, (1, x.shape[1] // n2))
        x, meta["denoise"] = denoise_rows(x, rows, opts.denoise, guide, var, prior)
    if opts.stitch_seams:
        from ..atlas.seams import seam_edges
        from .stitch import stitch_rows

        x, meta["stitch_seams"] = stitch_rows(x, rows, seam_edges(rows.atlas, mesh.positions, mesh.normals))
    n = int(np.prod(transfer.shape[1:]))
    t = x[:, :n].reshape(transfer.shape).astype(np.float32)
    d = None if direct is None else x[:, n:].reshape(direct.shape).astype(np.float32)
    return t, d, meta
