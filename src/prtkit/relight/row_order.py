"""Row-order diffuse CPCA frame (P = 8): each row's weights, id and albedo read once in storage
order, its radiance written once in place, against a per-frame cluster table held in L1/L2.

A row p of cluster k costs ``T_p . l_c = E[k, c, 0] + sum_{j < 8} w_pj E[k, c, j+1]`` for the three
channels c.  The cluster-ordered frame (:func:`prtkit.relight.kernels.diffuse_frame`) vectorises
that across the rows of one cluster and then scatters the sums back to row order; here the rows
are taken in their own order, so reads and writes are sequential and nothing is scattered, and
the per-row work is vectorised *within* the row instead: the 8 weights are widened to two
4-lane float64 vectors (float32, float16 bits, int16 or int8: one vector conversion each) and
multiplied by the cluster's three 8-long table rows (two fused multiply-adds per channel), then
the three 4-lane products are reduced together by two shuffle-add steps.  numba does not
vectorise this by itself (its SLP vectoriser is off), so :func:`_row8` builds the vector code
as an LLVM intrinsic.  All sums in float64, in a fixed order per row: the result does not depend
on how rows are split over threads.

Table layout (:func:`row_table`): per cluster 32 float64 (256 bytes, 4 cache lines):
``[E[k,0,0], E[k,1,0], E[k,2,0], 0, E[k,0,1:9], E[k,1,1:9], E[k,2,1:9], 0, 0, 0, 0]``;
K = 256 clusters make 64 KB.
"""

from __future__ import annotations

import numpy as np
from llvmlite import ir
from numba import njit, types
from numba.core import cgutils
from numba.extending import intrinsic

#: float64 values per cluster record of the row-order table (see the module docstring).
RECORD = 32

_I32 = ir.IntType(32)


def row_table(Ec: np.ndarray) -> np.ndarray:
    """``Ec (K, 3, 9)`` float64 (the compiled cluster table, P = 8) -> flat ``(K * RECORD,)`` float64."""
    K = Ec.shape[0]
    T = np.zeros((K, RECORD))
    T[:, 0:3] = Ec[:, :, 0]
    T[:, 4:28] = Ec[:, :, 1:9].reshape(K, 24)
    return T.reshape(-1)


def _shuffle(builder, a, b, idx):
    return builder.shuffle_vector(a, b, ir.Constant(ir.VectorType(_I32, len(idx)), idx))


@intrinsic
def _row8(typingctx, W, i, tab, base):
    """``(s0, s1, s2)`` float64: the three channel sums of row ``i`` of ``W (V, 8)`` (float32,
    uint16 float16 bits, int16 or int8, C-contiguous) against the table record at ``tab[base:]``."""
    if W.dtype not in (types.float32, types.uint16, types.int16, types.int8):
        return None
    sig = types.UniTuple(types.float64, 3)(W, i, tab, base)
    dt = W.dtype

    def codegen(context, builder, signature, args):
        w, iv, t, bo = args
        d4 = ir.VectorType(ir.DoubleType(), 4)
        wdata = cgutils.create_struct_proxy(signature.args[0])(context, builder, value=w).data
        row = builder.gep(wdata, [builder.mul(iv, ir.Constant(iv.type, 8))])
        if dt == types.float32:
            x = builder.load(builder.bitcast(row, ir.VectorType(ir.FloatType(), 8).as_pointer()), align=4)
        elif dt == types.uint16:
            # binary16 -> binary32 exactly (one vcvtph2ps with F16C); weights are finite
            h = builder.load(builder.bitcast(row, ir.VectorType(ir.HalfType(), 8).as_pointer()), align=2)
            x = builder.fpext(h, ir.VectorType(ir.FloatType(), 8))
        else:
            ity = ir.IntType(16 if dt == types.int16 else 8)
            q = builder.load(builder.bitcast(row, ir.VectorType(ity, 8).as_pointer()), align=1)
            x = builder.sitofp(q, ir.VectorType(ir.FloatType(), 8))       # exact: |q| < 2^15
        lo, hi = _shuffle(builder, x, x, [0, 1, 2, 3]), _shuffle(builder, x, x, [4, 5, 6, 7])
        lo, hi = builder.fpext(lo, d4), builder.fpext(hi, d4)
        tdata = cgutils.create_struct_proxy(signature.args[2])(context, builder, value=t).data

        def record(off):
            p = builder.gep(tdata, [builder.add(bo, ir.Constant(bo.type, off))])
            return builder.load(builder.bitcast(p, d4.as_pointer()), align=8)

        fma = cgutils.get_or_insert_function(builder.module, ir.FunctionType(d4, [d4, d4, d4]), "llvm.fma.v4f64")
        # per channel c: lanes m of w[0:4] E[c, 1:5] + w[4:8] E[c, 5:9]
        p = [builder.call(fma, [hi, record(8 * c + 8), builder.fmul(lo, record(8 * c + 4))]) for c in range(3)]
        z = ir.Constant(d4, [0.0] * 4)
        # pairwise lane sums: a = [p0_01, p1_01, p0_23, p1_23], b = [p2_01, 0, p2_23, 0]
        a = builder.fadd(_shuffle(builder, p[0], p[1], [0, 4, 2, 6]), _shuffle(builder, p[0], p[1], [1, 5, 3, 7]))
        b = builder.fadd(_shuffle(builder, p[2], z, [0, 4, 2, 6]), _shuffle(builder, p[2], z, [1, 5, 3, 7]))
        s = builder.fadd(_shuffle(builder, a, b, [0, 1, 4, 5]), _shuffle(builder, a, b, [2, 3, 6, 7]))
        r = builder.fadd(record(0), s)                                    # + E[c, 0]
        out = cgutils.get_null_value(context.get_value_type(signature.return_type))
        for c in range(3):
            out = builder.insert_value(out, builder.extract_element(r, ir.Constant(_I32, c)), c)
        return out

    return sig, codegen


@intrinsic
def _scale_store(typingctx, out, p, r0, r1, r2, albedo):
    """``out[p, 0:3] = (r0, r1, r2) * albedo[p, 0:3]`` as one 4-lane multiply (the albedo widened
    to float64, the products rounded once to out's dtype); ``out``, ``albedo`` C-contiguous (n, 3)."""
    sig = types.void(out, p, r0, r1, r2, albedo)
    f32_out = out.dtype == types.float32
    f32_alb = albedo.dtype == types.float32

    def codegen(context, builder, signature, args):
        o, pv, a0, a1, a2, al = args
        d4 = ir.VectorType(ir.DoubleType(), 4)
        adata = cgutils.create_struct_proxy(signature.args[5])(context, builder, value=al).data
        odata = cgutils.create_struct_proxy(signature.args[0])(context, builder, value=o).data
        off = builder.mul(pv, ir.Constant(pv.type, 3))
        r = ir.Constant(d4, ir.Undefined)
        g = ir.Constant(d4, ir.Undefined)
        for c, v in enumerate((a0, a1, a2)):
            x = builder.load(builder.gep(adata, [builder.add(off, ir.Constant(off.type, c))]))
            if f32_alb:
                x = builder.fpext(x, ir.DoubleType())
            g = builder.insert_element(g, x, ir.Constant(_I32, c))
            r = builder.insert_element(r, v, ir.Constant(_I32, c))
        y = builder.fmul(r, g)
        ety = ir.FloatType() if f32_out else ir.DoubleType()
        if f32_out:
            y = builder.fptrunc(y, ir.VectorType(ety, 4))
        base = builder.gep(odata, [off])
        lo = _shuffle(builder, y, y, [0, 1])
        builder.store(lo, builder.bitcast(base, ir.VectorType(ety, 2).as_pointer()), align=4 if f32_out else 8)
        builder.store(builder.extract_element(y, ir.Constant(_I32, 2)),
                      builder.gep(odata, [builder.add(off, ir.Constant(off.type, 2))]))
        return context.get_dummy_value()

    return sig, codegen


@njit(cache=True, nogil=True, boundscheck=False)
def _rows8_albedo(ids, W, tab, albedo, out):
    # one block of rows, all indexed from 0 (slices: no negative-index wrap-around in the loop)
    for p in range(ids.shape[0]):
        r = _row8(W, p, tab, np.int64(ids[p]) * RECORD)
        _scale_store(out, p, r[0], r[1], r[2], albedo)


@njit(cache=True, nogil=True, boundscheck=False)
def _rows8_plain(ids, W, tab, out):
    for p in range(ids.shape[0]):
        r = _row8(W, p, tab, np.int64(ids[p]) * RECORD)
        out[p, 0] = r[0]
        out[p, 1] = r[1]
        out[p, 2] = r[2]


@njit(cache=True, nogil=True, boundscheck=False)
def diffuse_rows8(ids, W, tab, albedo, use_albedo, out, start, stop):
    """Rows ``[start, stop)``: ``out[p, c] = (E[ids[p], c, 0] + sum_j W[p, j] E[ids[p], c, j+1])``
    times ``albedo[p, c]`` when ``use_albedo``; ``tab`` the flat :func:`row_table`, ``W (V, 8)``
    in row order, ``out (V, 3)`` float64 or float32 (the float64 sum rounded once)."""
    if use_albedo:
        _rows8_albedo(ids[start:stop], W[start:stop], tab, albedo[start:stop], out[start:stop])
    else:
        _rows8_plain(ids[start:stop], W[start:stop], tab, out[start:stop])
