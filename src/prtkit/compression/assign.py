"""Batched distance of every point to every cluster's affine subspace.

The CPCA assignment step needs, for each point x and cluster k with mean mu_k and orthonormal
basis B_k (P, D), the squared distance from x to the affine subspace mu_k + span(B_k^T):

    e_k(x) = ||x - mu_k||^2 - ||B_k (x - mu_k)||^2
           = ||x||^2 - 2 x.mu_k + ||mu_k||^2 - ||B_k x - c_k||^2,    c_k = B_k mu_k.

Everything that depends on x is in ``x . mu_k`` and ``B_k x``: stacking all K means and all K*P
basis rows into one (D, K + K*P) matrix turns the whole step into one GEMM per block of points,
``X_blk (b, D) @ A (D, K + K*P)``.  The largest temporary is (b, K*P); an (N, K, D) array is never
formed.  Blocks are sized to keep that temporary near ``BLOCK_BYTES``, small enough to stay in
cache while the numba reduction reads it back, and run on all worker threads (:mod:`prtkit.parallel`;
fixed block boundaries, so the result does not depend on the thread count).

For float32 signals the GEMM runs in float32 and only short-lists the two nearest subspaces of
each point; an exact float64 recheck (distance computed from ``x - mu_k`` directly) chooses among
them and the point's current cluster, so a reassignment can never increase a point's error.
"""

from __future__ import annotations

import numba
import numpy as np

from .. import parallel

#: Target size of the per-block (b, K + K*P) temporary.  Each block's GEMM runs single-threaded
#: and its reduction reads the temporary back while it is still in cache.  Measured for K = 256,
#: P = 8 on 2 cores: one candidate pass over 1M rows of D = 25 took 12.6 s with 32 MiB blocks and
#: two-threaded BLAS (9.2 GB of temporaries through memory), 1.7 s with ~4 MiB blocks on two
#: threads; on the bunny (35k rows, D = 75) 0.17 s and 0.10 s.
BLOCK_BYTES = 4 * 2 ** 20




@numba.njit(cache=True, nogil=True, inline="always")
def _distance_row(g, x, const, K, P, e):
    """``e[k] = x - 2 g[k] + const[k] - sum_p g[K + p*K + k]^2`` for all k, in g's dtype.

    ``g (K + K*P,)`` is one row of the GEMM block, ``x`` that row's squared norm.  The projections
    are laid out p-major (all clusters' p-th direction together), so every loop runs over k with
    unit stride and vectorises without reassociating anything: the sums run in the same order
    (p = 0, 1, ...) for every k, block size and thread.  Each p's K entries are taken as a 1-D
    contiguous slice, so the loops index from 0 with no offset arithmetic and no negative-index
    wrap-around to check (about twice as fast as indexing the 2-D block; the same operations in
    the same order, so the same bits).  In float32 the result only short-lists (the GEMM entries
    already carry float32 rounding); exact float64 distances decide
    (:func:`_exact_recheck_kernel`, :func:`_exact_among_kernel`).
    """
    m = g[:K]
    for k in range(K):
        e[k] = x - (m[k] + m[k]) + const[k]
    for p in range(P):
        gp = g[K + p * K:K + (p + 1) * K]
        for k in range(K):
            v = gp[k]
            e[k] -= v * v


@numba.njit(cache=True, nogil=True)
def _argmin2_kernel(G, xx, const, K, P, exclude, l1, e1, l2, e2):
    """Fused reduction of one GEMM block: two nearest subspaces per row.

    ``G (b, K + K*P)`` holds ``x.(mu_k - v_k)`` then the projections ``B_k x`` (p-major); the
    distance is :func:`_distance_row`'s.  ``exclude[i] >= 0`` forbids one cluster for row i.
    Equivalent to :meth:`SubspaceDistances.errors` followed by two argmins (tested for parity).
    """
    b = G.shape[0]
    e = np.empty(K, G.dtype)
    for i in range(b):
        _distance_row(G[i], xx[i], const, K, P, e)
        best, second = np.inf, np.inf
        kb, ks = 0, 0
        for k in range(K):
            if k == exclude[i]:
                continue
            acc = e[k]
            if acc < best:
                second, ks = best, kb
                best, kb = acc, k
            elif acc < second:
                second, ks = acc, k
        l1[i], e1[i], l2[i], e2[i] = kb, best, ks, second


@numba.njit(cache=True, nogil=True)
def _exact_recheck_kernel(X, means, bases, l1, l2, cur, e1, e2):
    """Exact float64 distances for the candidates ``l1, l2`` (and ``cur`` if >= 0) of each row.

    ``e_k(x) = ||r||^2 - ||B_k r||^2`` with ``r = x - mu_k`` computed directly (no expansion
    around the origin, so no cancellation of ||x||^2).  Rewrites ``l1, e1`` with the best
    candidate and ``l2, e2`` with the second best distinct one.  Used after a float32 GEMM has
    short-listed the candidates; including the current cluster guarantees that no row's error can
    grow when it is reassigned.
    """
    n, D = X.shape
    P = bases.shape[1]
    r = np.empty(D)
    for i in range(n):
        cands = (np.int64(l1[i]), np.int64(l2[i]), np.int64(cur[i]))
        bk, be, sk, se = -1, np.inf, -1, np.inf
        for j in range(3):
            k = cands[j]
            if k < 0 or k == bk or k == sk:
                continue
            acc = 0.0
            for d in range(D):
                r[d] = X[i, d] - means[k, d]
                acc += r[d] * r[d]
            for p in range(P):
                w = 0.0
                for d in range(D):
                    w += bases[k, p, d] * r[d]
                acc -= w * w
            if acc < be:
                sk, se = bk, be
                bk, be = k, acc
            elif acc < se:
                sk, se = k, acc
        l1[i], e1[i] = bk, be
        if sk >= 0:
            l2[i], e2[i] = sk, se


@numba.njit(cache=True, nogil=True)
def _topc_kernel(G, xx, const, K, P, cand, ends):
    """The ``c = cand.shape[1]`` nearest subspaces of each row of one GEMM block (ascending).

    Distances as :func:`_distance_row`; a small insertion sort keeps the best c: the c smallest
    by (distance, cluster index), so equal distances keep the lower index first (that of a
    stable argsort).  ``ends (b, 2)`` receives the first and the c-th distance of each row (GEMM
    precision).  The list is built in local buffers with the entry threshold (the c-th distance
    so far) held in a register, and copied out once per row.
    """
    b = G.shape[0]
    c = cand.shape[1]
    best = np.empty(c)
    idx = np.empty(c, np.int32)
    e = np.empty(K, G.dtype)
    for i in range(b):
        _distance_row(G[i], xx[i], const, K, P, e)
        for t in range(c):
            best[t] = np.inf
            idx[t] = -1
        worst = np.inf
        for k in range(K):
            acc = np.float64(e[k])
            if acc < worst:
                t = c - 1
                while t > 0 and best[t - 1] > acc:
                    best[t] = best[t - 1]
                    idx[t] = idx[t - 1]
                    t -= 1
                best[t] = acc
                idx[t] = k
                worst = best[c - 1]
        for t in range(c):
            cand[i, t] = idx[t]
        ends[i, 0], ends[i, 1] = best[0], best[c - 1]


@numba.njit(cache=True, nogil=True, fastmath={"contract", "reassoc"})
def _exact_among_kernel(X, means, bases_t, cand, cur, labels, err):
    """Exact float64 nearest subspace of each row among its candidates ``cand[i]`` and ``cur[i]``.

    ``e_k(x) = ||r||^2 - ||B_k r||^2``, ``r = x - mu_k`` computed directly (no cancellation).
    ``bases_t (K, D, P)`` holds each basis transposed, so ``B_k r`` accumulates P-wide vectors.
    Ties keep the earlier candidate; the current cluster is always a candidate, so no row's
    error can grow.  (Reassociation only reorders the D-long sums, in a fixed compiled order.)
    """
    n, D = X.shape
    P = bases_t.shape[2]
    c = cand.shape[1]
    r = np.empty(D)
    w = np.empty(P)
    for i in range(n):
        bk, be = -1, np.inf
        listed = False                         # the current cluster is usually in the list already
        for t in range(c):
            if cand[i, t] == cur[i]:
                listed = True
        for t in range(c + 1):
            k = np.int64(cur[i]) if t == c else np.int64(cand[i, t])
            if k < 0 or k == bk or (t == c and listed):
                continue
            acc = 0.0
            for d in range(D):
                r[d] = np.float64(X[i, d]) - means[k, d]
                acc += r[d] * r[d]
            for p in range(P):
                w[p] = 0.0
            for d in range(D):
                rd = r[d]
                for p in range(P):
                    w[p] += rd * bases_t[k, d, p]
            for p in range(P):
                acc -= w[p] * w[p]
            if acc < be or (acc == be and k == cur[i]):
                bk, be = k, acc
        labels[i], err[i] = bk, be


#: Width of the float32 screen's basis registers (:func:`_screen_among_kernel`): bases with at
#: most this many rows are zero-padded to it; larger P decide in float64 directly.
SCREEN_P = 8
#: Unit roundoff of float32 plus that of float64 (the exact kernel's own rounding).
_U = 2.0 ** -24 + 2.0 ** -53


def screen_bound_coefficient(D: int, P: int = SCREEN_P) -> float:
    """``gamma`` of the float32 screen's error bound (see :func:`_screen_among_kernel`).

    First-order forward error of ``e = ||r||^2 - ||B r||^2`` evaluated in float32 from float32
    copies of x, mu and B (P <= SCREEN_P rows): the sum of squares of D terms (D u ||r||^2), the P
    dot products (D u ||r|| each, so 2 D sqrt(P) u ||r||^2 in ||w||^2), their sum of squares
    (P u ||r||^2) and the rounded basis (2 sqrt(P) u ||r||^2), plus 2 for the final subtraction
    and conversion; doubled to cover second-order terms.  The terms from rounding x, mu and
    ``x - mu`` are bounded separately (``4 u S ||r||``, S = ||x|| + ||mu|| + ||r||).
    """
    sp = np.sqrt(P)
    return 2.0 * _U * (D * (1.0 + 2.0 * sp) + 2.0 * sp + P + 2.0)


@numba.njit(cache=True, nogil=True, fastmath=True, inline="always")
def _screen_distance(X, i, means32, bases32_t, k, D):
    """float32 ``(||r||^2, ||B_k r||^2)`` for row i and cluster k, ``r = x - mu_k``; the basis is
    zero-padded to 8 rows, held in eight scalar accumulators (so they stay in registers)."""
    w0 = w1 = w2 = w3 = w4 = w5 = w6 = w7 = np.float32(0.0)
    rr = np.float32(0.0)
    for d in range(D):
        rd = np.float32(X[i, d]) - means32[k, d]
        rr += rd * rd
        w0 += rd * bases32_t[k, d, 0]
        w1 += rd * bases32_t[k, d, 1]
        w2 += rd * bases32_t[k, d, 2]
        w3 += rd * bases32_t[k, d, 3]
        w4 += rd * bases32_t[k, d, 4]
        w5 += rd * bases32_t[k, d, 5]
        w6 += rd * bases32_t[k, d, 6]
        w7 += rd * bases32_t[k, d, 7]
    ww = w0 * w0 + w1 * w1 + w2 * w2 + w3 * w3 + w4 * w4 + w5 * w5 + w6 * w6 + w7 * w7
    return rr, ww


@numba.njit(cache=True, nogil=True, fastmath=True)
def _screen_among_kernel(X, means32, bases32_t, mnorm, cand, cur, gamma, labels, unsure):
    """float32 screen of :func:`_exact_among_kernel`: the nearest candidate, and whether it is certain.

    For each row, ``e_k = ||r||^2 - ||B_k r||^2`` (``r = x - mu_k`` directly, no cancellation of
    ||x||^2) of every distinct candidate in ``cand[i]`` and ``cur[i]`` is evaluated in float32
    with the forward-error bound

        delta_k = gamma ||r||^2 + 4 u S ||r|| + 4 u^2 S^2,   S = ||x|| + ||mu_k|| + ||r||,

    (gamma from :func:`screen_bound_coefficient`, u the unit roundoff; it also covers the
    exact kernel's float64 rounding).  If the screened best b satisfies ``e_b + delta_b <
    e_k - delta_k`` for every other candidate k, the float64 distances are strictly ordered the
    same way, so the exact kernel would choose b too: ``labels[i] = b``, ``unsure[i] = False``.
    Otherwise ``unsure[i] = True`` and the caller decides that row exactly.  The screen never
    decides a near-tie, so the labels are those of the exact kernel, bit for bit.
    """
    n, D = X.shape
    c = cand.shape[1]
    u = 2.0 ** -24
    ev = np.empty(c + 1, np.float64)
    dv = np.empty(c + 1, np.float64)
    ks = np.empty(c + 1, np.int64)
    for i in range(n):
        xn = 0.0
        for d in range(D):
            xn += np.float64(X[i, d]) * np.float64(X[i, d])
        xn = np.sqrt(xn)
        m = 0
        for t in range(c + 1):
            k = np.int64(cur[i]) if t == c else np.int64(cand[i, t])
            if k < 0:
                continue
            dup = False
            for v in range(m):
                if ks[v] == k:
                    dup = True
            if dup:
                continue
            rr32, ww32 = _screen_distance(X, i, means32, bases32_t, k, D)
            rr = np.float64(rr32)
            rn = np.sqrt(rr)
            S = xn + mnorm[k] + rn
            ks[m] = k
            ev[m] = rr - np.float64(ww32)
            dv[m] = gamma * rr + 4.0 * u * S * rn + 4.0 * u * u * S * S
            m += 1
        b = 0
        for v in range(1, m):
            if ev[v] < ev[b]:
                b = v
        hi = ev[b] + dv[b]
        sure = True
        for v in range(m):
            if v != b and not (hi < ev[v] - dv[v]):
                sure = False
        labels[i] = ks[b]
        unsure[i] = not sure


class SubspaceDistances:
    """Precomputed stacked matrices for fast subspace distances.

    With ``c_k = B_k mu_k`` and ``v_k = B_k^T c_k`` (the part of the mean inside the subspace), the
    cross term ``2 (B_k x) . c_k = 2 x . v_k`` folds into the mean column, so

        e_k(x) = ||x||^2 - 2 x.(mu_k - v_k) + (||mu_k||^2 - ||c_k||^2) - ||B_k x||^2

    needs the GEMM columns ``mu_k - v_k`` (K of them) and ``B_k`` rows (K*P), then a sum of squares
    over each cluster's P projections.

    Parameters
    ----------
    means : (K, D) float64
    bases : (K, P, D) float64, orthonormal rows per cluster
    dtype : numpy dtype
        Precision of the big GEMM.  float64: the distances are used as they are.  float32 (twice
        the GEMM throughput, half the memory traffic): the expansion cancels ``||x||^2`` down to
        the residual, so float32 only *short-lists* the two nearest subspaces, and
        :func:`_exact_recheck_kernel` decides among them (and the row's current cluster) in
        float64.
    """

    def __init__(self, means: np.ndarray, bases: np.ndarray, dtype=np.float64):
        K, D = means.shape
        P = bases.shape[1]
        self.K, self.P, self.D = K, P, D
        self.dtype = np.dtype(dtype)
        self.means = np.ascontiguousarray(means, dtype=np.float64)
        self.bases = np.ascontiguousarray(bases, dtype=np.float64)
        self.bases_t = np.ascontiguousarray(np.swapaxes(self.bases, 1, 2))
        c = np.einsum("kpd,kd->kp", bases, means) if P else np.zeros((K, 0))        # B_k mu_k
        v = np.einsum("kp,kpd->kd", c, bases) if P else np.zeros((K, D))             # B_k^T B_k mu_k
        # Columns: the K mean terms, then the K*P basis rows p-major (column K + p*K + k is B_k[p]).
        self.A = np.ascontiguousarray(np.concatenate([means - v, np.swapaxes(bases, 0, 1).reshape(K * P, D)]).T
                                      .astype(self.dtype))
        self.const = (np.einsum("kd,kd->k", means, means) - np.einsum("kp,kp->k", c, c)).astype(self.dtype)
        self._screen = None                    # float32 copies for assign_among, made on first use

    def _screen_arrays(self):
        """``(means32 (K, D), bases32_t (K, D, SCREEN_P) zero-padded, |mu_k| (K,), gamma)``."""
        if self._screen is None:
            bt = np.zeros((self.K, self.D, SCREEN_P), dtype=np.float32)
            bt[:, :, :self.P] = self.bases_t
            self._screen = (self.means.astype(np.float32), bt, np.sqrt(np.einsum("kd,kd->k", self.means, self.means)),
                            screen_bound_coefficient(self.D))
        return self._screen

    def block_rows(self, block_bytes: int | None = None) -> int:
        if block_bytes is None:
            block_bytes = BLOCK_BYTES
        per_row = (self.K + self.K * max(self.P, 1)) * self.dtype.itemsize
        return int(max(64, min(1 << 16, block_bytes // per_row)))

    def errors(self, X: np.ndarray, xx: np.ndarray) -> np.ndarray:
        """Squared distances ``(b, K)`` (in ``self.dtype``) of rows ``X (b, D)`` with squared norms ``xx``."""
        K, P = self.K, self.P
        G = X.astype(self.dtype, copy=False) @ self.A                                 # (b, K + K*P)
        e = G[:, :K]
        e *= -2.0
        e += xx.astype(self.dtype, copy=False)[:, None]
        e += self.const[None, :]
        if P:
            proj = G[:, K:].reshape(-1, P, K)
            e -= np.einsum("bpk,bpk->bk", proj, proj)
        return e

    def assign(self, X: np.ndarray, xx: np.ndarray, *, exclude: np.ndarray | None = None,
               current: np.ndarray | None = None, block_bytes: int | None = None):
        """Nearest subspace of every row.

        Parameters
        ----------
        X : (N, D) float array
        xx : (N,) float64 squared row norms
        exclude : (N,) int, optional
            A cluster each row may not choose (used to find a second-best home).
        current : (N,) int, optional
            Each row's current cluster, always among the exact candidates of a float32 pass.

        Returns
        -------
        labels : (N,) int32
        err : (N,) float64 squared distance to the chosen subspace (approximate: computed in
            ``self.dtype`` by the norm expansion; callers measure residuals directly)
        """
        l1, e1, _, _ = self.assign2(X, xx, exclude=exclude, current=current, block_bytes=block_bytes)
        return l1, e1

    def candidates(self, X: np.ndarray, xx: np.ndarray, count: int, block_bytes: int | None = None,
                   return_ends: bool = False):
        """``(N, count)`` int32: each row's ``count`` nearest subspaces (GEMM precision), nearest first.

        Used as candidate lists: while the clusters move little between iterations a point's best
        subspace stays among them, so :meth:`assign_among` re-decides at a fraction of a full pass.
        ``return_ends``: also return ``(N, 2)`` float64, the nearest and the count-th distance.
        """
        N = X.shape[0]
        count = int(min(count, self.K))
        cand = np.empty((N, count), dtype=np.int32)
        ends = np.empty((N, 2), dtype=np.float64)
        xxd = np.ascontiguousarray(xx, dtype=self.dtype)

        def work(s, e):
            G = X[s:e].astype(self.dtype, copy=False) @ self.A
            _topc_kernel(G, xxd[s:e], self.const, self.K, self.P, cand[s:e], ends[s:e])

        parallel.for_each_block(N, self.block_rows(block_bytes), work)
        return (cand, ends) if return_ends else cand

    def assign_among(self, X: np.ndarray, cand: np.ndarray, current: np.ndarray, errors: bool = True):
        """Exact (float64) nearest subspace of each row among ``cand (N, c)`` and ``current (N,)``.

        Returns ``(labels (N,) int32, err (N,) float64 or None)``; a row never leaves its current
        cluster for a worse one.  For P <= ``SCREEN_P`` a float32 screen
        (:func:`_screen_among_kernel`, about twice as fast) decides every row whose nearest
        candidate is certain under its error bound; the rest (near-ties, ~0.3 % of the rows on
        the 1M-vertex ogre) go through the float64 kernel, so the labels are the float64 kernel's
        bit for bit.  ``errors``: also return each row's float64 distance to its chosen cluster
        (the float64 kernel evaluated on that one candidate: the same bytes as over the list).
        """
        N = X.shape[0]
        labels = np.empty(N, dtype=np.int32)
        err = np.empty(N, dtype=np.float64) if errors else None
        cur = np.asarray(current, dtype=np.int64)
        screen = self._screen_arrays() if 0 < self.P <= SCREEN_P else None

        def work(s, e):
            Xb = np.ascontiguousarray(X[s:e])
            eb = np.empty(e - s) if err is None else err[s:e]
            if screen is None:
                _exact_among_kernel(Xb, self.means, self.bases_t, cand[s:e], cur[s:e], labels[s:e], eb)
                return
            unsure = np.empty(e - s, dtype=np.bool_)
            _screen_among_kernel(Xb, screen[0], screen[1], screen[2], cand[s:e], cur[s:e], screen[3],
                                 labels[s:e], unsure)
            rows = np.flatnonzero(unsure)
            if rows.size:
                lab, er = np.empty(rows.size, dtype=np.int32), np.empty(rows.size)
                _exact_among_kernel(np.ascontiguousarray(Xb[rows]), self.means, self.bases_t,
                                    np.ascontiguousarray(cand[s:e][rows]), cur[s:e][rows], lab, er)
                labels[s:e][rows] = lab
                eb[rows] = er
            if err is not None:
                sure = np.flatnonzero(~unsure)
                one = np.ascontiguousarray(labels[s:e][sure, None])
                er = np.empty(sure.size)
                _exact_among_kernel(np.ascontiguousarray(Xb[sure]), self.means, self.bases_t, one,
                                    one[:, 0].astype(np.int64), np.empty(sure.size, dtype=np.int32), er)
                eb[sure] = er

        parallel.for_each_block(N, 1 << 13, work)
        return labels, err

    def assign2(self, X: np.ndarray, xx: np.ndarray, *, exclude: np.ndarray | None = None,
                current: np.ndarray | None = None, block_bytes: int | None = None):
        """Best and second-best subspace of every row: ``(labels1, err1, labels2, err2)``.

        ``labels2``/``err2`` are 0/inf when K = 1.  One GEMM per block of rows, then the fused
        numba reduction :func:`_argmin2_kernel`.
        """
        N = X.shape[0]
        l1 = np.empty(N, dtype=np.int32)
        l2 = np.empty(N, dtype=np.int32)
        e1 = np.empty(N, dtype=np.float64)
        e2 = np.empty(N, dtype=np.float64)
        ex = np.full(N, -1, dtype=np.int64) if exclude is None else np.asarray(exclude, dtype=np.int64)
        xxd = np.ascontiguousarray(xx, dtype=self.dtype)
        recheck = self.dtype != np.float64
        cur = np.full(N, -1, dtype=np.int64) if current is None else np.asarray(current, dtype=np.int64)

        def work(s, e):
            blk = X[s:e]
            G = blk.astype(self.dtype, copy=False) @ self.A
            _argmin2_kernel(G, xxd[s:e], self.const, self.K, self.P, ex[s:e], l1[s:e], e1[s:e], l2[s:e], e2[s:e])
            if recheck:
                if self.K == 1:
                    l2[s:e] = -1
                _exact_recheck_kernel(np.ascontiguousarray(blk, dtype=np.float64), self.means, self.bases,
                                      l1[s:e], l2[s:e], cur[s:e], e1[s:e], e2[s:e])
                if self.K == 1:
                    l2[s:e] = 0

        parallel.for_each_block(N, self.block_rows(block_bytes), work)
        return l1, e1, l2, e2
