"""Row-order diffuse CPCA frame (P = 8): each row's weights, id and albedo read once in storage
order, its radiance written once in place, against a per-frame cluster table held in L1/L2.

A row p of cluster k costs ``T_p . l_c = E[k, c, 0] + sum_{j < 8} w_pj E[k, c, j+1]`` for the three
channels c.  The cluster-ordered frame (:func:`prtkit.relight.kernels.diffuse_frame`) vectorises
that across the rows of one cluster and then scatters the sums back to row order; here the rows
are taken in their own order, so reads and writes are sequential and nothing is scattered, and
the per-row work is vectorised *within* the row instead, in 2-lane float64 vectors: the 8
weights are widened to four pairs ``(w0, w1) .. (w6, w7)`` (float32, float16 bits, int16 or int8:
one conversion each), and per channel a chain of four fused multiply-adds starting from
``(E[k, c, 0], 0)`` leaves the even and the odd terms in the two lanes; one horizontal add of two
channels' chains gives two finished sums.  Rows go in pairs: 2 rows x 3 channels = 6 sums = three
horizontal adds whose results are already in the output's order ``(r0c0, r0c1)``,
``(r0c2, r1c0)``, ``(r1c1, r1c2)``, so the albedo (6 contiguous values) multiplies them as three
pairs and they are stored as three pairs - no per-value inserts or extracts.

Why 2-lane vectors: the benchmark machine's cores (AMD EPYC, Zen 1) execute a 256-bit
operation as two 128-bit halves, and a lane-crossing 256-bit shuffle (``vperm2f128``) as 8
operations.  The earlier kernel (4-lane products per channel, reduced per row by lane-crossing
shuffles) measured 10.0 ns per row, this one 6.0 ns (float32 weights; float16 12.9 -> 6.9 ns,
snorm8 13.0 -> 7.4 ns; 4,096 rows in cache, one thread, CPU time, best of 9, shared machine at
load 12-15).  What is left is mostly loads: 15 16-byte table loads per row (its 27 values) plus
the weights and the albedo, against two loads per cycle; the 12 fused multiply-adds (24
float64 products, the work any float64 evaluation does) need 6 cycles.  numba does not vectorise
this by itself (its SLP vectoriser is off), so :func:`_pair8` and :func:`_one8` build the vector
code as LLVM intrinsics.  All sums in float64, in a fixed order per row (the same in the pair
and the single-row code): the result does not depend on how rows are split over threads.

Table layout (:func:`row_table`): per cluster :data:`RECORD` = 32 float64 (256 bytes, 4 cache
lines), channel c at ``10 c``: ``[E[k,c,0], 0, E[k,c,1], ..., E[k,c,8]]``, then 2 zeros;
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
#: float64 values per channel inside a record: ``(E[k,c,0], 0)`` and the 8 component values.
CHANNEL = 10

_I32 = ir.IntType(32)
_D2 = ir.VectorType(ir.DoubleType(), 2)


def row_table(Ec: np.ndarray) -> np.ndarray:
    """``Ec (K, 3, 9)`` float64 (the compiled cluster table, P = 8) -> flat ``(K * RECORD,)``
    float64, 64-byte aligned (a record never straddles more cache lines than it must)."""
    K = Ec.shape[0]
    T = aligned_table(K).reshape(K, RECORD)
    T[:] = 0.0
    for c in range(3):
        T[:, CHANNEL * c] = Ec[:, c, 0]
        T[:, CHANNEL * c + 2:CHANNEL * c + 10] = Ec[:, c, 1:9]
    return T.reshape(-1)


def aligned_table(K: int) -> np.ndarray:
    """An uninitialised flat ``(K * RECORD,)`` float64 table, 64-byte aligned."""
    buf = np.empty(K * RECORD + 8)
    start = (-buf.ctypes.data % 64) // 8
    return buf[start:start + K * RECORD]


@njit(cache=True, nogil=True, boundscheck=False)
def fill_row_table(E, J, decode, albk, tab):
    """The row table straight from the relit cluster vectors: ``E (K J, 3)`` float64 with
    ``E[k J + j, c] = A_c,kj . l_c`` (:func:`prtkit.relight.kernels.diffuse_raw_cm_frame` of
    :func:`prtkit.relight.kernels.table_rows`), times the snorm decode factors ``decode (K, J-1)``
    and then the per-cluster albedo ``albk (K, 3)`` (either of shape ``(0, 0)``: none; a
    cluster past their rows: factor 1), into
    ``tab (K * RECORD,)`` (all of it written).  The same products, in the same order, as
    :func:`row_table` of the decoded and scaled ``Ec``: the same bits."""
    K = tab.shape[0] // RECORD
    for k in range(K):
        r = tab[k * RECORD:(k + 1) * RECORD]
        for c in range(3):
            a = albk[k, c] if k < albk.shape[0] else 1.0    # x 1.0 is exact: the same bits as no multiply
            r[CHANNEL * c] = E[k * J, c] * a
            r[CHANNEL * c + 1] = 0.0
            for j in range(1, J):
                d = decode[k, j - 1] if k < decode.shape[0] else 1.0
                r[CHANNEL * c + 1 + j] = (E[k * J + j, c] * d) * a
        for i in range(3 * CHANNEL, RECORD):
            r[i] = 0.0


def _shuffle(builder, a, b, idx):
    return builder.shuffle_vector(a, b, ir.Constant(ir.VectorType(_I32, len(idx)), idx))


def _data(context, builder, aty, a):
    return cgutils.create_struct_proxy(aty)(context, builder, value=a).data


def _weight_pairs(builder, context, wty, w, iv):
    """Row ``iv`` of the ``(V, 8)`` weights ``w`` (numba type ``wty``: float32, uint16 float16
    bits, int16 or int8) as four 2-lane float64 vectors ``(w0, w1) .. (w6, w7)``, exactly."""
    dt = wty.dtype
    row = builder.gep(_data(context, builder, wty, w), [builder.mul(iv, ir.Constant(iv.type, 8))])
    if dt == types.float32:
        x = builder.load(builder.bitcast(row, ir.VectorType(ir.FloatType(), 8).as_pointer()), align=4)
    elif dt == types.uint16:
        # binary16 -> binary32 exactly (vcvtph2ps with F16C); weights are finite
        h = builder.load(builder.bitcast(row, ir.VectorType(ir.HalfType(), 8).as_pointer()), align=2)
        x = builder.fpext(h, ir.VectorType(ir.FloatType(), 8))
    else:
        ity = ir.IntType(16 if dt == types.int16 else 8)
        q = builder.load(builder.bitcast(row, ir.VectorType(ity, 8).as_pointer()), align=1)
        x = builder.sitofp(q, ir.VectorType(ir.FloatType(), 8))           # exact: |q| < 2^15
    return [builder.fpext(_shuffle(builder, x, x, [2 * m, 2 * m + 1]), _D2) for m in range(4)]


def _channel_chains(builder, context, signature, args, r):
    """The three channel chains of row ``i + r``: ``acc_c = (E0 + w0 E1 + w2 E3 + w4 E5 + w6 E7,
    w1 E2 + w3 E4 + w5 E6 + w7 E8)`` (fused multiply-adds, in this order), 2-lane float64."""
    _, w, t, _, iv = args[:5]
    bo = args[5 + r]
    wp = _weight_pairs(builder, context, signature.args[1], w, builder.add(iv, ir.Constant(iv.type, r)))
    tdata = _data(context, builder, signature.args[2], t)
    fma = cgutils.get_or_insert_function(builder.module, ir.FunctionType(_D2, [_D2, _D2, _D2]), "llvm.fma.v2f64")

    def record(off):
        p = builder.gep(tdata, [builder.add(bo, ir.Constant(bo.type, off))])
        return builder.load(builder.bitcast(p, _D2.as_pointer()), align=16)

    acc = []
    for c in range(3):
        a = record(CHANNEL * c)                                        # (E[k, c, 0], 0)
        for m in range(4):
            a = builder.call(fma, [wp[m], record(CHANNEL * c + 2 + 2 * m), a])
        acc.append(a)
    return acc


def _hadd(builder, a, b):
    """``(a0 + a1, b0 + b1)``: two finished channel sums from two chains."""
    return builder.fadd(_shuffle(builder, a, b, [0, 2]), _shuffle(builder, a, b, [1, 3]))


def _finish(context, builder, signature, args, sums, n_values):
    """``out[i, :]`` (flat, ``n_values`` from ``3 i``) = the sum pairs ``sums``, times the albedo
    pairs when ``albedo`` is an array (not None), rounded once to out's dtype."""
    o, _, _, al, iv = args[:5]
    oty, aty = signature.args[0], signature.args[3]
    f32_out = oty.dtype == types.float32
    ety = ir.FloatType() if f32_out else ir.DoubleType()
    odata = _data(context, builder, oty, o)
    adata = _data(context, builder, aty, al) if isinstance(aty, types.Array) else None
    base = builder.mul(iv, ir.Constant(iv.type, 3))
    for g, y in enumerate(sums):
        off = builder.add(base, ir.Constant(base.type, 2 * g))
        last = 2 * g + 1 == n_values                                   # a lone value (one-row tail)
        if adata is not None:
            f32_alb = aty.dtype == types.float32
            aety = ir.FloatType() if f32_alb else ir.DoubleType()
            if last:
                x = builder.load(builder.gep(adata, [off]))
                g2 = builder.insert_element(ir.Constant(ir.VectorType(aety, 2), None), x, ir.Constant(_I32, 0))
                g2 = builder.insert_element(g2, x, ir.Constant(_I32, 1))
            else:
                g2 = builder.load(builder.bitcast(builder.gep(adata, [off]), ir.VectorType(aety, 2).as_pointer()),
                                  align=4 if f32_alb else 8)
            y = builder.fmul(y, builder.fpext(g2, _D2) if f32_alb else g2)
        if f32_out:
            y = builder.fptrunc(y, ir.VectorType(ety, 2))
        if last:
            builder.store(builder.extract_element(y, ir.Constant(_I32, 0)), builder.gep(odata, [off]))
        else:
            builder.store(y, builder.bitcast(builder.gep(odata, [off]), ir.VectorType(ety, 2).as_pointer()),
                          align=4 if f32_out else 8)


def _check(W):
    return W.dtype in (types.float32, types.uint16, types.int16, types.int8)


@intrinsic
def _pair8(typingctx, out, W, tab, albedo, i, b0, b1):
    """Rows ``i, i+1``: ``out[i:i+2]`` (C-contiguous ``(V, 3)`` float32 or float64) = their sums
    against the table records at ``tab[b0:]``, ``tab[b1:]``, times ``albedo[i:i+2]`` (C-contiguous
    ``(V, 3)`` float32 or float64) unless ``albedo`` is None."""
    if not _check(W):
        return None
    sig = types.void(out, W, tab, albedo, i, b0, b1)

    def codegen(context, builder, signature, args):
        a = _channel_chains(builder, context, signature, args, 0)
        b = _channel_chains(builder, context, signature, args, 1)
        sums = [_hadd(builder, a[0], a[1]), _hadd(builder, a[2], b[0]), _hadd(builder, b[1], b[2])]
        _finish(context, builder, signature, args, sums, 6)
        return context.get_dummy_value()

    return sig, codegen


@intrinsic
def _one8(typingctx, out, W, tab, albedo, i, b0):
    """Row ``i`` alone (the last of an odd count): the same arithmetic as :func:`_pair8`."""
    if not _check(W):
        return None
    sig = types.void(out, W, tab, albedo, i, b0)

    def codegen(context, builder, signature, args):
        a = _channel_chains(builder, context, signature, args, 0)
        sums = [_hadd(builder, a[0], a[1]), _hadd(builder, a[2], a[2])]
        _finish(context, builder, signature, args, sums, 3)
        return context.get_dummy_value()

    return sig, codegen


@njit(cache=True, nogil=True, boundscheck=False)
def _rows8(ids, W, tab, albedo, out):
    # one block of rows, all indexed from 0 (slices: no negative-index wrap-around in the loop);
    # albedo None: no multiply (a separate compiled specialisation)
    n = ids.shape[0]
    for p in range(0, n - 1, 2):
        _pair8(out, W, tab, albedo, p, np.int64(ids[p]) * RECORD, np.int64(ids[p + 1]) * RECORD)
    if n % 2:
        _one8(out, W, tab, albedo, n - 1, np.int64(ids[n - 1]) * RECORD)


@njit(cache=True, nogil=True, boundscheck=False)
def diffuse_rows8(ids, W, tab, albedo, use_albedo, out, start, stop):
    """Rows ``[start, stop)``: ``out[p, c] = (E[ids[p], c, 0] + sum_j W[p, j] E[ids[p], c, j+1])``
    times ``albedo[p, c]`` when ``use_albedo``; ``tab`` the flat :func:`row_table`, ``W (V, 8)``
    in row order, ``out (V, 3)`` float64 or float32 (the float64 sum rounded once)."""
    if use_albedo:
        _rows8(ids[start:stop], W[start:stop], tab, albedo[start:stop], out[start:stop])
    else:
        _rows8(ids[start:stop], W[start:stop], tab, None, out[start:stop])
