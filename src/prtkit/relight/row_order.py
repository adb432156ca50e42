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

``precision="float32"`` (opt-in, float32 output; :func:`diffuse_rows8_f32`, the section
"float32 precision" below): the same pass in 4-lane float32 vectors on the table rounded once to
float32, within ``7 u |a| sum_j |w_j E_j|`` (u = 2^-24) of this kernel's float32 output.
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


# ---------------------------------------------------------------------------- float32 precision
# ``precision="float32"`` (opt-in, float32 output): the same row-order pass with the table and
# the sums in single precision, 4-lane float32 vectors (one native 128-bit operation each on
# Zen 1, where the float64 kernel above needs two 2-lane operations for the same products).
#
# Table (:func:`fill_row_table32`): per cluster :data:`RECORD32` = 28 float32 (112 bytes: a
# multiple of 16, so no 16-byte load straddles a cache line): ``[E0_0, E0_1, E0_2, 0]`` (the
# three channels' mean terms), then channel c at ``4 + 8 c``: ``[E1, ..., E8]`` - the float64
# :func:`fill_row_table` values (snorm decode and per-cluster albedo folded in) each rounded
# once to float32; K = 256 make 28 KB, inside Zen 1's 32 KB L1.  A row's weights are two 4-lane
# float32 vectors ``wa = (w0..w3)``, ``wb = (w4..w7)`` (float16 and the snorm integers convert
# exactly); per channel ``acc = fma(wb, (E5..E8), fma(wa, (E1..E4), (E0_c, 0, 0, 0)))``, the
# start vector cut out of the mean-term vector by one shuffle against zero (one load instead of
# three mostly-zero ones) - lane 0 holds ``E0 + w0 E1 + w4 E5``, lane m
# ``w_m E_m+1 + w_m+4 E_m+5`` - and the channel sum is ``(acc0 + acc2) + (acc1 + acc3)``.  Rows
# go in fours: their 12 chains, four at a time, reduce by a 4 x 4 transpose folded into the adds
# (:func:`_reduce4`: in-lane shuffles, no lane crossing, no ``haddps``) to 3 vectors that are
# already the 12 outputs in memory order, multiplied by the 12 contiguous albedo values and
# stored as three 16-byte vectors.  The 1-3 rows left over take the same chains and the same
# reduction tree one at a time, so each output has one fixed sequence of operations wherever the
# thread split falls: 1 and 2 threads give the same bytes.
#
# Measured (4,096 rows in cache, K = 256, float32 albedo, one thread, CPU time, interleaved
# best of 9, shared 2-core machine at load ~3): float64 kernel -> this one, float32 weights
# 7.5 -> 4.0 ns per row, float16 7.6 -> 4.7, snorm16 7.8 -> 4.7, snorm8 7.8 -> 4.8 ns.
#
# Error (u = 2^-24): each table value carries one rounding (<= u relative), each chain value
# two fma roundings and two adds: ``|S32 - S| <= (5 u + O(u^2)) sum_j |w_j E_j|``, S the exact
# sum of the float64 table's terms (``E_0`` counted as a term); the albedo multiply adds one
# rounding (two for a float64 albedo, rounded to float32 first).  Against the float64 frame's
# float32 output (itself ``S`` rounded once): ``|out32p - out64| <= 7 u |a| sum_j |w_j E_j|``
# (8 u with a float64 albedo), i.e. a few float32 ulps of the sum of |terms|.

#: float32 values per cluster record of the float32 row-order table.
RECORD32 = 28
#: float32 values per channel inside a float32 record (its 8 component values, from offset 4).
CHANNEL32 = 8

_F4 = ir.VectorType(ir.FloatType(), 4)


def aligned_table32(K: int) -> np.ndarray:
    """An uninitialised flat ``(K * RECORD32,)`` float32 table, 64-byte aligned."""
    buf = np.empty(K * RECORD32 + 16, np.float32)
    start = (-buf.ctypes.data % 64) // 4
    return buf[start:start + K * RECORD32]


@njit(cache=True, nogil=True, boundscheck=False)
def fill_row_table32(tab, tab32):
    """The float32 table from the float64 one: ``tab (K * RECORD,)`` (:func:`fill_row_table` /
    :func:`row_table` layout) -> ``tab32 (K * RECORD32,)`` (all of it written), each value
    rounded once to float32."""
    K = tab32.shape[0] // RECORD32
    for k in range(K):
        tab32[k * RECORD32 + 3] = np.float32(0.0)
        for c in range(3):
            s = k * RECORD + CHANNEL * c
            tab32[k * RECORD32 + c] = np.float32(tab[s])
            d = k * RECORD32 + 4 + CHANNEL32 * c
            for j in range(8):
                tab32[d + j] = np.float32(tab[s + 2 + j])


def _weight_quads(builder, context, wty, w, iv):
    """Row ``iv`` of the ``(V, 8)`` weights ``w`` as two 4-lane float32 vectors ``(w0..w3)``,
    ``(w4..w7)``, exactly (the conversions of :func:`_weight_pairs`, without the widening)."""
    dt = wty.dtype
    row = builder.gep(_data(context, builder, wty, w), [builder.mul(iv, ir.Constant(iv.type, 8))])
    if dt == types.float32:
        x = builder.load(builder.bitcast(row, ir.VectorType(ir.FloatType(), 8).as_pointer()), align=4)
    elif dt == types.uint16:
        h = builder.load(builder.bitcast(row, ir.VectorType(ir.HalfType(), 8).as_pointer()), align=2)
        x = builder.fpext(h, ir.VectorType(ir.FloatType(), 8))        # binary16 -> binary32 exactly
    else:
        ity = ir.IntType(16 if dt == types.int16 else 8)
        q = builder.load(builder.bitcast(row, ir.VectorType(ity, 8).as_pointer()), align=1)
        x = builder.sitofp(q, ir.VectorType(ir.FloatType(), 8))           # exact: |q| < 2^15
    return [_shuffle(builder, x, x, [0, 1, 2, 3]), _shuffle(builder, x, x, [4, 5, 6, 7])]


def _chains32(builder, context, signature, args, r):
    """The three channel chains of row ``i + r`` (4-lane float32, see the section comment)."""
    _, w, t, _, iv = args[:5]
    bo = args[5 + r]
    wq = _weight_quads(builder, context, signature.args[1], w, builder.add(iv, ir.Constant(iv.type, r)))
    tdata = _data(context, builder, signature.args[2], t)
    fma = cgutils.get_or_insert_function(builder.module, ir.FunctionType(_F4, [_F4, _F4, _F4]), "llvm.fma.v4f32")

    def record(off):
        p = builder.gep(tdata, [builder.add(bo, ir.Constant(bo.type, off))])
        return builder.load(builder.bitcast(p, _F4.as_pointer()), align=16)

    e0 = record(0)                                                     # (E0_0, E0_1, E0_2, 0)
    zero = ir.Constant(_F4, [0.0] * 4)
    acc = []
    for c in range(3):
        a = _shuffle(builder, e0, zero, [c, 4, 4, 4])                  # (E0_c, 0, 0, 0)
        a = builder.call(fma, [wq[0], record(4 + CHANNEL32 * c), a])
        a = builder.call(fma, [wq[1], record(4 + CHANNEL32 * c + 4), a])
        acc.append(a)
    return acc


def _reduce4(builder, a, b, c, d):
    """``(sum a, sum b, sum c, sum d)`` of four 4-lane vectors, each ``(x0 + x2) + (x1 + x3)``: a
    4 x 4 transpose folded into the adds (``unpcklps``/``unpckhps``, ``movlhps``/``movhlps``:
    4 in-lane shuffles and 3 adds).  Not ``haddps``: 4 operations each on Zen 1, 9 of them for 12
    sums measured slower."""
    ab = builder.fadd(_shuffle(builder, a, b, [0, 4, 1, 5]), _shuffle(builder, a, b, [2, 6, 3, 7]))
    cd = builder.fadd(_shuffle(builder, c, d, [0, 4, 1, 5]), _shuffle(builder, c, d, [2, 6, 3, 7]))
    return builder.fadd(_shuffle(builder, ab, cd, [0, 1, 4, 5]), _shuffle(builder, ab, cd, [2, 3, 6, 7]))


def _finish32(context, builder, signature, args, sums, n_values):
    """``out`` (flat float32, ``n_values`` from ``3 i``) = the 4-lane sums ``sums``, times the
    albedo (float32, or float64 rounded to float32) when it is an array."""
    o, _, _, al, iv = args[:5]
    aty = signature.args[3]
    odata = _data(context, builder, signature.args[0], o)
    adata = _data(context, builder, aty, al) if isinstance(aty, types.Array) else None
    base = builder.mul(iv, ir.Constant(iv.type, 3))
    if n_values == 12:
        for g, y in enumerate(sums):
            off = builder.add(base, ir.Constant(base.type, 4 * g))
            if adata is not None:
                f32_alb = aty.dtype == types.float32
                vty = _F4 if f32_alb else ir.VectorType(ir.DoubleType(), 4)
                av = builder.load(builder.bitcast(builder.gep(adata, [off]), vty.as_pointer()),
                                  align=4 if f32_alb else 8)
                y = builder.fmul(y, av if f32_alb else builder.fptrunc(av, _F4))
            builder.store(y, builder.bitcast(builder.gep(odata, [off]), _F4.as_pointer()), align=4)
        return
    y = sums[0]                                                        # one row: lanes 0-2
    for c in range(3):
        off = builder.add(base, ir.Constant(base.type, c))
        v = builder.extract_element(y, ir.Constant(_I32, c))
        if adata is not None:
            a = builder.load(builder.gep(adata, [off]))
            v = builder.fmul(v, a if aty.dtype == types.float32 else builder.fptrunc(a, ir.FloatType()))
        builder.store(v, builder.gep(odata, [off]))


@intrinsic
def _quad8f(typingctx, out, W, tab32, albedo, i, b0, b1, b2, b3):
    """Rows ``i .. i+3`` in float32: ``out[i:i+4]`` (C-contiguous ``(V, 3)`` float32) = their sums
    against the float32 records at ``tab32[b0:]`` .. ``tab32[b3:]``, times ``albedo[i:i+4]``
    (C-contiguous ``(V, 3)`` float32 or float64) unless ``albedo`` is None."""
    if not _check(W) or out.dtype != types.float32 or tab32.dtype != types.float32:
        return None
    sig = types.void(out, W, tab32, albedo, i, b0, b1, b2, b3)

    def codegen(context, builder, signature, args):
        ch = []
        for r in range(4):
            ch += _chains32(builder, context, signature, args, r)
        sums = [_reduce4(builder, *ch[4 * g:4 * g + 4]) for g in range(3)]        # memory order
        _finish32(context, builder, signature, args, sums, 12)
        return context.get_dummy_value()

    return sig, codegen


@intrinsic
def _one8f(typingctx, out, W, tab32, albedo, i, b0):
    """Row ``i`` alone (1-3 rows left after the fours): the same operations as :func:`_quad8f`."""
    if not _check(W) or out.dtype != types.float32 or tab32.dtype != types.float32:
        return None
    sig = types.void(out, W, tab32, albedo, i, b0)

    def codegen(context, builder, signature, args):
        a = _chains32(builder, context, signature, args, 0)
        s = _reduce4(builder, a[0], a[1], a[2], a[2])
        _finish32(context, builder, signature, args, [s], 3)
        return context.get_dummy_value()

    return sig, codegen


@njit(cache=True, nogil=True, boundscheck=False)
def _rows8f(ids, W, tab32, albedo, out):
    n = ids.shape[0]
    n4 = n - n % 4
    for p in range(0, n4, 4):
        _quad8f(out, W, tab32, albedo, p, np.int64(ids[p]) * RECORD32, np.int64(ids[p + 1]) * RECORD32,
                np.int64(ids[p + 2]) * RECORD32, np.int64(ids[p + 3]) * RECORD32)
    for p in range(n4, n):
        _one8f(out, W, tab32, albedo, p, np.int64(ids[p]) * RECORD32)


@njit(cache=True, nogil=True, boundscheck=False)
def diffuse_rows8_f32(ids, W, tab32, albedo, use_albedo, out, start, stop):
    """:func:`diffuse_rows8` in single precision (see the section comment): ``tab32`` the flat
    :func:`fill_row_table32` table, ``out (V, 3)`` float32, C-contiguous."""
    if use_albedo:
        _rows8f(ids[start:stop], W[start:stop], tab32, albedo[start:stop], out[start:stop])
    else:
        _rows8f(ids[start:stop], W[start:stop], tab32, None, out[start:stop])
