"""Clustered principal component analysis (Sloan, Hall, Hart and Snyder 2003) on a plain matrix.

Problem.  Given N signals x_i (rows of X, N x D), find K clusters and for each cluster k an affine
subspace mu_k + span(B_k^T) of dimension P (B_k: P x D, orthonormal rows) minimising the total
squared reconstruction error

    E = sum_i || x_i - mu_{k(i)} - B_{k(i)}^T w_i ||^2,   w_i = B_{k(i)} (x_i - mu_{k(i)}).

P = 0 is vector quantisation (k-means); K = 1 is global PCA.

Algorithm (a k-means whose representatives are subspaces; "iterative CPCA" of the paper):

1. Initialise: greedy k-means++ seeds, then a few Lloyd (k-means) iterations.
2. Fit: for fixed labels, each cluster's optimal subspace is its mean plus its top-P principal
   directions (Eckart-Young; :mod:`.subspace`).
3. Reassign: every point moves to the cluster whose *subspace* (not centroid) reconstructs it with
   the least squared error, all K distances by one GEMM per block of points (:mod:`.assign`).
4. Re-seed starved clusters (fewer than ``min_cluster_size`` members): the cluster with the
   largest total residual is split in two along the principal direction of its residuals, one half
   taking over the starved cluster, whose former members move to their next-best cluster.
   At a fixed point, size balancing moves the worst-fitted rows into clusters of at most P
   members (which reconstruct up to P + 1 rows exactly, :func:`_fill_exact_clusters`), then
   split-merge escapes are tried (:func:`_split_merge`).
5. Repeat 2-4 until the relative decrease of E is below ``tol`` or ``iterations`` are done.

Monotonicity.  With fixed subspaces, reassignment cannot increase E (each point's current cluster
is among its choices); with fixed labels the refit cannot increase E (it is optimal).  Floating
point (a float32 GEMM choosing between near-ties) could still break this, and a re-seed is a
heuristic move, so both are *checked*: a re-seed is kept only if it does not increase E, and an
iteration whose refitted error exceeds the previous one is rejected and ends the run.  The error
history is therefore non-increasing by construction.

Numerics.  The data are centred by their global mean first (E is translation invariant, and
``||x||^2 - 2 x.mu + ||mu||^2`` cancels far less on centred data).  Cluster fits and all reported
errors are float64 and measured directly from residual vectors.  For large signals (glossy
transfer, D = 625 or 1875) the iterations can run in the span of the top ``working_dim`` global
principal directions, which is exact for every subspace inside that span, with a final
full-dimensional refit on the final labels (which again cannot increase E).

Speed.  Every heavy step runs on :mod:`prtkit.parallel` workers over fixed blocks of rows or groups of
clusters, so the bytes do not depend on the thread count.  Between full assignment passes each
point re-decides exactly among its remembered nearest subspaces (a float32 screen with a
rigorous error bound decides the clear cases, the float64 kernel the near-ties: the float64
kernel's labels, bit for bit; :meth:`.assign.SubspaceDistances.assign_among`).  From ``INCREMENTAL_MIN_ROWS``
rows on (diffuse D), the refit uses per-cluster moments updated by the moved rows only
(:mod:`.moments`; errors from trailing eigenvalues inside the iterations, the final model refitted
and measured from the rows), and rows whose short lists are tight get fresh lists every
iteration between sparser full passes.  Above ``2 FIT_SAMPLE_PER_CLUSTER K`` rows the clusters are
first placed on a uniform sample, then the iterations continue on all rows.
"""

from __future__ import annotations

import dataclasses
from typing import Callable

import numpy as np

from ..errors import InputError
from .assign import SubspaceDistances
from .seeding import kmeans_plus_plus
from .moments import ClusterMoments, cluster_order
from .subspace import SCATTER_MAX_DIM, fit_clusters, principal_directions, subspaces_of_scatters

#: Signal dimension above which iterations run in a reduced global-PCA span by default.
AUTO_WORKING_DIM_ABOVE = 512
#: Default size of that span.
DEFAULT_WORKING_DIM = 384
#: Re-seed trials per iteration (each refits a few clusters); the rest wait for the next one.
MAX_RESEED_ATTEMPTS = 32
#: Split-merge escape moves tried per run (each costs about one assignment pass).
DEFAULT_ESCAPES = 8
#: Size-balancing moves (rows into clusters of at most P members, :func:`_fill_exact_clusters`)
#: tried per run, at fixed points before the escapes.
MAX_FILLS = 4
#: k-means++ seeding runs on a uniform sample of this many points per cluster (when N is larger).
SEED_SAMPLE_PER_CLUSTER = 32
#: Above this many rows per cluster (times 2), fitting runs on a uniform sample of that many rows
#: per cluster, then continues on all rows for at most FULL_DATA_ITERATIONS (see fit_cpca).  The
#: sample only places the clusters: on the 1M-vertex ogre the all-rows iterations still lower the
#: error by ~0.15 % each at iteration 25 (2.54e-3 after 1, 2.40e-3 after 6, 2.266e-3 after 30,
#: below the 2.280e-3 of 30 all-rows iterations from k-means), so they get the same cap as
#: ``iterations``; each costs one exact pass over the short lists plus an incremental refit.
FIT_SAMPLE_PER_CLUSTER = 256
FULL_DATA_ITERATIONS = 30
#: In that all-rows stage, a full assignment pass (fresh candidate lists) every this many
#: iterations; in between, the rows with tight lists get fresh ones every iteration (see _run).
FULL_DATA_CANDIDATE_EVERY = 10
#: The same, in the all-rows stage after a sub-sampled fit (whose start already is one full pass
#: against the sample's subspaces).  Measured on the 1M-vertex ogre (30 all-rows iterations):
#: every 10 (two scheduled passes) 2.2665e-3 in 73.1 CPU-s, every 15 (one) 2.2655e-3 in 68.4,
#: none 2.2947e-3 in 55.9 (worse than the 2.2800e-3 of the previous configuration).
FROM_SAMPLE_CANDIDATE_EVERY = 15
REFRESH_RATIO = 4.0


def _fit_sample_size(N: int, K: int, sample) -> int | None:
    """Rows of the sub-sampled fitting stage, or None to fit on all N rows."""
    if sample is None:
        m = FIT_SAMPLE_PER_CLUSTER * K
        return m if N > 2 * m else None
    m = int(sample)
    return None if m <= 0 or m >= N else max(m, K)


#: From this many rows on, the iterations refit from incrementally updated moments and refresh
#: tight candidate lists between sparser full passes (see :func:`_run`); below it the exact
#: per-row refit is cheap and every decision uses directly measured residuals.
INCREMENTAL_MIN_ROWS = 20_000


def _large_run_options(N: int, D: int) -> dict:
    """:func:`_run` options for an (N, D) working matrix.  Incremental moments cost K D^2 floats
    and D^2 per moved row: only for D up to ``SCATTER_MAX_DIM`` (diffuse transfer, D = 25 or 75)."""
    if N < INCREMENTAL_MIN_ROWS or D > SCATTER_MAX_DIM:
        return {}
    return {"incremental": True, "full_every": FULL_DATA_CANDIDATE_EVERY, "refresh_ratio": REFRESH_RATIO}


#: Candidate subspaces kept per point between full assignment passes (see :func:`_run`).
DEFAULT_CANDIDATES = 8
#: A full assignment pass every this many iterations when candidate lists are used.
CANDIDATE_FULL_EVERY = 4


@dataclasses.dataclass
class CPCAResult:
    """Result of :func:`fit_cpca` (also returned by :func:`fit_pca` and :func:`fit_vq`).

    Attributes
    ----------
    labels : (N,) int32
        Cluster of each row.
    means : (K, D) float64
        Cluster means, in the coordinates of the input.
    bases : (K, P, D) float64
        Orthonormal principal directions of each cluster (rows).
    weights : (N, P) float64
        Coordinates of each row in its cluster's basis: ``B_k (x - mu_k)``.
    error : float
        Final total squared error ``sum ||x - mu_k - B_k^T w||^2``.
    energy : float
        ``sum ||x||^2`` of the input (denominator of the relative error).
    history : list of float
        Total squared error after each accepted iteration (first entry: after initialisation);
        non-increasing.
    iterations : int
        CPCA iterations run (not counting the k-means initialisation).
    converged : bool
        True if the run stopped on ``tol`` or a fixed point, False if on the iteration cap.
    seed : int
    restart : int
        Which restart produced this result.
    """

    labels: np.ndarray
    means: np.ndarray
    bases: np.ndarray
    weights: np.ndarray
    error: float
    energy: float
    history: list
    iterations: int
    converged: bool
    seed: int = 0
    restart: int = 0

    @property
    def relative_error(self) -> float:
        """``error / energy``: relative squared error (0 for an all-zero input)."""
        return self.error / self.energy if self.energy > 0 else 0.0

    @property
    def relative_history(self) -> list:
        return [e / self.energy if self.energy > 0 else 0.0 for e in self.history]

    def reconstruct(self) -> np.ndarray:
        """``(N, D)`` float64 reconstruction ``mu_k + B_k^T w``."""
        rec = self.means[self.labels].copy()
        if self.bases.shape[1]:
            rec += np.einsum("np,npd->nd", self.weights, self.bases[self.labels])
        return rec


# ---------------------------------------------------------------------- validation
def check_matrix(X, K: int, P: int) -> np.ndarray:
    """Validate the signal matrix and (K, P); return X as a float array (no copy if possible)."""
    X = np.asarray(X)
    if X.ndim != 2:
        raise InputError(f"signal must be a 2-D (N, D) array, got shape {X.shape}")
    if X.dtype.kind not in "fiu":
        raise InputError(f"signal must be numeric, got dtype {X.dtype}")
    if X.dtype.kind != "f":
        X = X.astype(np.float64)
    N, D = X.shape
    if N == 0 or D == 0:
        raise InputError(f"signal is empty (shape {X.shape}); nothing to compress")
    if not np.all(np.isfinite(X)):
        bad = int(np.count_nonzero(~np.all(np.isfinite(X), axis=1)))
        raise InputError(f"signal contains NaN or Inf in {bad} of {N} rows; re-bake or fix the transfer")
    if isinstance(K, bool) or int(K) != K or K < 1:
        raise InputError(f"clusters must be an integer >= 1, got {K!r}")
    if K > N:
        raise InputError(f"clusters = {K} exceeds the number of vertices ({N}); use at most {N}")
    if isinstance(P, bool) or int(P) != P or P < 0:
        raise InputError(f"pca must be an integer >= 0, got {P!r}")
    if P > D:
        raise InputError(f"pca = {P} exceeds the signal dimension ({D}); use at most {D}")
    return X


# ---------------------------------------------------------------------- cluster state
class _State:
    """Labels plus per-cluster mean, basis and residual, in the working coordinates ``Z``.

    ``incremental=True``: the clusters' moments are kept up to date from the rows that move
    (:class:`~.moments.ClusterMoments`) and each refit costs one batched eigen-decomposition, not
    a pass over the members; the residuals are then the trailing eigenvalue sums (accurate to
    ~``D eps lambda_max`` per cluster) until :meth:`measure_exactly` refits from the rows.
    """

    def __init__(self, Z: np.ndarray, labels: np.ndarray, K: int, P: int, seed: int, incremental: bool = False):
        self.Z, self.K, self.P, self.seed = Z, K, P, seed
        R = Z.shape[1]
        self.labels = np.asarray(labels, dtype=np.int32).copy()
        self.means = np.zeros((K, R))
        self.bases = np.zeros((K, P, R))
        self.errs = np.zeros(K)
        self._index()
        self.moments = ClusterMoments(Z, self.labels, self.order, self.starts, K) if incremental else None
        self.refit(range(K))

    def measure_exactly(self):
        """Refit every cluster from its rows, residuals measured directly (ends incremental mode)."""
        self.moments = None
        self.refit(range(self.K))

    def _index(self):
        self.order, self.sizes, self.starts = cluster_order(self.labels, self.K)

    def members(self, k: int) -> np.ndarray:
        return self.order[self.starts[k]:self.starts[k + 1]]

    def zz_row(self, i: int) -> np.ndarray:
        """``(1,)`` float64: the squared norm of row ``i`` of ``Z``."""
        z = self.Z[i].astype(np.float64)
        return np.array([z @ z])

    def refit(self, clusters):
        R = self.Z.shape[1]
        todo = []
        for k in clusters:
            if self.sizes[k] == 0:
                # An empty cluster keeps a harmless placeholder (origin, coordinate axes) until it
                # is re-seeded; it contributes no error.
                self.means[k] = 0.0
                self.bases[k] = principal_directions(np.zeros((0, R)), self.P)
                self.errs[k] = 0.0
            else:
                todo.append(int(k))
        if self.moments is None:
            mu, B, e = fit_clusters(self.Z, self.order, self.starts, todo, self.P, seeds=[self.seed + k for k in todo])
        else:
            mu, S = self.moments.mean_and_scatter(todo)
            if self.P:
                B, e = subspaces_of_scatters(S, self.P)
            else:
                B, e = np.zeros((len(todo), 0, R)), np.einsum("kdd->k", S)
            e = np.clip(e, 0.0, None)            # trailing eigenvalues of a PSD matrix: >= -round-off
        self.means[todo], self.bases[todo], self.errs[todo] = mu, B, e

    def relabel(self, labels):
        moved = np.flatnonzero(labels != self.labels)
        changed = np.flatnonzero(np.bincount(np.concatenate([self.labels[moved], labels[moved]]), minlength=self.K))
        if self.moments is not None:
            self.moments.move(moved, self.labels[moved], labels[moved])
        self.labels = np.asarray(labels, dtype=np.int32).copy()
        self._index()
        self.refit(changed)

    @property
    def total(self) -> float:
        return float(self.errs.sum())

    def snapshot(self):
        return ((self.labels.copy(), self.means.copy(), self.bases.copy(), self.errs.copy()),
                None if self.moments is None else self.moments.snapshot())

    def restore(self, snap):
        arrays, moments = snap
        self.labels, self.means, self.bases, self.errs = (a.copy() for a in arrays)
        if moments is not None:
            self.moments.restore(moments)
        self._index()


def _split_into(st: _State, w: int, s: int, xx: np.ndarray, dtype) -> bool:
    """Move cluster ``s`` onto half of cluster ``w``; keep the move only if E does not increase.

    ``w`` is split along the principal direction of its residuals (the direction its subspace
    explains worst): members on the positive side become cluster ``s``.  The former members of
    ``s`` move to their best other cluster.  Returns True if the move was kept.
    """
    mw = st.members(w)
    if mw.size < 2:
        return False
    Yc = st.Z[mw].astype(np.float64) - st.means[w]
    Rw = Yc - (Yc @ st.bases[w].T) @ st.bases[w] if st.P else Yc
    u = principal_directions(Rw - Rw.mean(axis=0), 1, seed=st.seed + w)[0]
    t = Rw @ u
    side = t > 0
    if side.all() or not side.any():
        side = t > np.median(t)
    if side.all() or not side.any():
        return False
    snap, before = st.snapshot(), st.total
    new = st.labels.copy()
    ms = st.members(s)
    if ms.size:
        dist = SubspaceDistances(st.means, st.bases, dtype)
        home, _ = dist.assign(st.Z[ms], xx[ms], exclude=np.full(ms.size, s))
        new[ms] = home
    new[mw[side]] = s
    st.relabel(new)
    if st.total <= before:
        return True
    st.restore(snap)
    return False


def _reseed_starved(st: _State, xx: np.ndarray, min_size: int, dtype) -> int:
    """Re-seed clusters with fewer than ``min_size`` members by splitting the worst cluster.

    Returns the number of re-seeds kept (each is kept only if it does not increase the error).
    """
    kept = 0
    tried: set[int] = set()
    attempts = MAX_RESEED_ATTEMPTS
    for s in [int(k) for k in np.flatnonzero(st.sizes < min_size)]:
        if st.sizes[s] >= min_size:
            continue
        while True:
            if attempts <= 0:
                return kept
            attempts -= 1
            # Worst cluster: largest total residual among those big enough to give half away.
            big = (st.sizes >= 2 * max(min_size, 1)) & (st.errs > 0)
            big[s] = False
            big[list(tried)] = False
            if not big.any():
                return kept
            w = int(np.argmax(np.where(big, st.errs, -np.inf)))
            if _split_into(st, w, s, xx, dtype):
                kept += 1
                break
            tried.add(w)
    return kept


def _row_residuals(st: _State) -> np.ndarray:
    """Each row's squared distance to its own cluster's subspace, ``(N,)`` float64, measured
    directly from ``r = z - mu_k`` (``||r||^2 - ||B_k r||^2``)."""
    res = np.zeros(st.Z.shape[0])
    for k in np.flatnonzero(st.sizes):
        m = st.members(int(k))
        r = st.Z[m].astype(np.float64) - st.means[k]
        w = r @ st.bases[k].T if st.P else np.zeros((m.size, 0))
        res[m] = np.einsum("nd,nd->n", r, r) - np.einsum("np,np->n", w, w)
    return res


def _fill_exact_clusters(st: _State, min_size: int) -> bool:
    """Size balancing: move the worst-fitted rows into clusters with fewer than P + 1 members.

    A cluster with n <= P + 1 members is reconstructed exactly (its mean and P directions span
    the affine hull of its rows), so while it has fewer than P + 1 members it can take another row
    at no cost; the donor cluster loses that row's residual (and its refit can only lower its error
    further).  Reassignment never makes this trade, because it moves a row to the subspace that
    already reconstructs it best.  On small meshes (spot: 12.6 rows per cluster at K = 256) many
    converged clusters hold 2-9 rows.  The rows with the largest residuals (from clusters that keep
    more than P + 1 and at least ``min_size`` members) go, worst first, to the spare cluster with
    room whose subspace is nearest.  Kept only if the total error falls.  Returns True if kept.
    """
    P = st.P
    spare = np.flatnonzero((st.sizes >= 1) & (st.sizes <= P))
    if P == 0 or spare.size == 0:
        return False
    room = (P + 1 - st.sizes[spare]).astype(np.int64)
    res = _row_residuals(st)
    keep = np.maximum(P + 2, min_size)
    donors = st.sizes >= keep
    left = st.sizes.copy()
    new = st.labels.copy()
    dist = SubspaceDistances(st.means[spare], st.bases[spare], np.float64)
    for i in np.argsort(-res, kind="stable"):                # worst-fitted first
        i = int(i)
        if room.sum() == 0 or res[i] <= 0:
            break
        k = int(st.labels[i])
        if not donors[k] or left[k] - 1 < keep - 1:
            continue
        e = dist.errors(st.Z[i:i + 1].astype(np.float64), st.zz_row(i))[0]
        e = np.where(room > 0, e, np.inf)
        j = int(np.argmin(e))
        new[i] = spare[j]
        room[j] -= 1
        left[k] -= 1
    if np.array_equal(new, st.labels):
        return False
    snap, before = st.snapshot(), st.total
    st.relabel(new)
    if st.total < before * (1.0 - 1e-12):
        return True
    st.restore(snap)
    return False


def _split_merge(st: _State, xx: np.ndarray, dtype, candidates: int = 3) -> bool:
    """One escape move from a local minimum: dissolve the cheapest cluster, split the worst.

    Lloyd-type iterations cannot leave a configuration where two true clusters share one
    representative while another true cluster is cut in two (no single reassignment helps).  The
    cost of dissolving cluster j is ``sum over its members of (e_second - e_best)``, from the
    two smallest subspace distances of every point; the worst cluster (largest residual) is split
    along its residual direction into j's slot.  Tried for the ``candidates`` cheapest j; a move is
    kept only if it lowers the total error (in the spirit of Patane and Russo's enhanced LBG).
    """
    K = st.K
    if K < 2:
        return False
    dist = SubspaceDistances(st.means, st.bases, dtype)
    _, e1, _, e2 = dist.assign2(st.Z, xx)
    cost = np.bincount(st.labels, weights=np.clip(e2 - e1, 0.0, None), minlength=K)
    w = int(np.argmax(st.errs))
    before = st.total
    if before <= 0:
        return False
    for j in np.argsort(cost, kind="stable")[:candidates + 1]:
        j = int(j)
        if j == w or cost[j] >= st.errs[w]:
            continue
        snap = st.snapshot()
        if _split_into(st, w, j, xx, dtype) and st.total < before * (1.0 - 1e-9):
            return True
        st.restore(snap)
    return False


class _CandidateLists:
    """Which assignment pass each iteration of :func:`_run` makes, and the short lists between.

    A full pass compares every row with all K subspaces (one GEMM per block of rows) and, when
    candidate lists are used (``candidates > 0`` and ``K > candidates``), records each row's
    ``candidates`` nearest subspaces; the iterations in between re-decide among those and the
    current cluster only.  Rows whose list was tight (see :func:`_run`, ``refresh_ratio``) get a
    fresh list every iteration.

    Attributes
    ----------
    cand : (N, candidates) int or None
        The current lists (None until the first full pass, or when lists are not used).
    tight : (N,) bool or None
        Rows refreshed between full passes.
    force_full : bool
        Set by the caller to make the next iteration a full pass.
    """

    def __init__(self, K: int, candidates: int, full_every: int, refresh_ratio, initial_candidates, initial_ends):
        self.n = candidates
        self.use = candidates > 0 and K > candidates
        self.cand = initial_candidates if self.use else None
        self.full_every = full_every
        self.refresh_ratio = refresh_ratio
        self.tight = None
        if refresh_ratio is not None and initial_ends is not None:
            self.tight = initial_ends[:, 1] < refresh_ratio * initial_ends[:, 0]
        self.since_full = 0
        self.force_full = self.cand is None

    def _is_tight(self, ends: np.ndarray) -> np.ndarray:
        """Rows whose last candidate is less than ``refresh_ratio`` times as far as the first:
        ``ends (n, 2)`` (first and last GEMM distances) -> ``(n,)`` bool."""
        return ends[:, 1] < self.refresh_ratio * ends[:, 0]

    def _full_pass(self, dist, Z, xx) -> None:
        """Fresh candidate lists for every row (and the tight rows among them)."""
        self.cand, ends = dist.candidates(Z, xx, self.n, return_ends=True)
        if self.refresh_ratio is not None:
            self.tight = self._is_tight(ends)
        del ends
        self.since_full = 0

    def _refresh_tight(self, dist, Z, xx) -> None:
        """Between full passes: fresh lists for the tight rows only."""
        self.since_full += 1
        if self.tight is not None and self.tight.any():
            rows = np.flatnonzero(self.tight)
            self.cand[rows], ends = dist.candidates(Z[rows], xx[rows], self.n, return_ends=True)
            self.tight[rows] = self._is_tight(ends)

    def assign(self, dist, Z, xx, labels, it: int, iterations: int):
        """New labels of iteration ``it``: ``(labels (N,) int32, full)``, ``full`` True on a full pass.

        Parameters
        ----------
        dist : SubspaceDistances
            The current clusters' subspaces.
        Z : (N, R) float; xx : (N,) float64, squared norms of the rows; labels : (N,) int32, current
        it, iterations : int
            This iteration (from 0) and the cap.
        """
        if not self.use:
            new, _ = dist.assign(Z, xx, current=labels)
            self.force_full = False
            return new, True
        # A scheduled full pass on the last iteration could only confirm convergence the cap
        # is about to end anyway; rows with tight lists are still refreshed.
        scheduled = self.since_full + 1 >= self.full_every and (self.refresh_ratio is None or it + 1 < iterations)
        full = self.force_full or self.cand is None or scheduled
        if full:
            self._full_pass(dist, Z, xx)
        else:
            self._refresh_tight(dist, Z, xx)
        new, _ = dist.assign_among(Z, self.cand, labels, errors=False)
        self.force_full = False
        return new, full


class _Progress:
    """The error record of one :func:`_run`: current error, history, escape moves left, outcome.

    Attributes
    ----------
    E : float
        Total squared error of the current state, in the working coordinates.
    history : list of float
        ``E + offset`` after initialisation and after each accepted move.
    converged : bool
    """

    def __init__(self, st: _State, xx: np.ndarray, min_size: int, dtype, offset: float, escapes):
        self.st, self.xx, self.min_size, self.dtype, self.offset = st, xx, min_size, dtype, offset
        self.E = st.total
        self.prev = self.E
        self.history = [self.E + offset]
        self.converged = False
        self.escapes_left = DEFAULT_ESCAPES if escapes is None else int(escapes)
        self.fills_left = MAX_FILLS

    def escape(self) -> bool:
        """Try one split-merge move; on success record the new error and keep iterating."""
        if self.escapes_left <= 0:
            return False
        self.escapes_left -= 1
        if not _split_merge(self.st, self.xx, self.dtype):
            return False
        self.E = self.st.total
        self.history.append(self.E + self.offset)
        return True

    def fill(self) -> bool:
        """Try one size-balancing move (:func:`_fill_exact_clusters`); on success record the new
        error and keep iterating."""
        if self.fills_left <= 0:
            return False
        self.fills_left -= 1
        if not _fill_exact_clusters(self.st, self.min_size):
            return False
        self.E = self.st.total
        self.history.append(self.E + self.offset)
        return True

    def settle(self, full: bool, lists: _CandidateLists) -> bool:
        """At a fixed point or below ``tol``: True to go on, False (converged) to stop.

        Going on means confirming on a full pass (after a short-list pass), or iterating from a
        kept escape move; either way the next iteration is a full pass.
        """
        if not full or self.fill() or self.escape():
            lists.force_full = True
            return True
        self.converged = True
        return False

    def move(self, new: np.ndarray) -> bool:
        """Relabel to ``new (N,)`` and re-seed starved clusters; False (state restored, converged)
        if the error rose, which only floating-point near-ties can cause."""
        st = self.st
        snap = st.snapshot()
        st.relabel(new)
        _reseed_starved(st, self.xx, self.min_size, self.dtype)
        if st.total > self.E:
            # Keep the better, earlier state.
            st.restore(snap)
            self.converged = True
            return False
        self.prev, self.E = self.E, st.total
        self.history.append(self.E + self.offset)
        return True

    def measure_exactly(self) -> None:
        """End incremental mode: refit from the rows, and let the measured error end the history
        (replacing the last entry unless that would make the history increase)."""
        self.st.measure_exactly()
        self.E = self.st.total
        if len(self.history) < 2 or self.E + self.offset <= self.history[-2]:
            self.history[-1] = self.E + self.offset

    def relative(self, energy: float) -> float:
        """``(E + offset) / energy`` (0 for zero energy)."""
        return (self.E + self.offset) / energy if energy > 0 else 0.0


def _run(Z, xx, labels, K, P, *, iterations, tol, min_size, dtype, seed, progress, stage, energy, offset,
         escapes=None, candidates=0, full_every=CANDIDATE_FULL_EVERY, initial_candidates=None, incremental=False,
         refresh_ratio=None, initial_ends=None):
    """Alternate fit / reassign / re-seed from ``labels``; return (state, history, its, converged).

    At a fixed point (or when the decrease falls below ``tol``) up to ``escapes`` split-merge moves
    (:func:`_split_merge`) are tried; after a kept move the iterations resume.

    ``candidates > 0``: a full pass (one GEMM against every subspace) also records each point's
    ``candidates`` nearest subspaces; the next ``full_every - 1`` iterations re-decide among those
    and the current cluster only, exactly, in float64 (a fraction of a full pass).  Convergence
    and escapes are only ever decided on a full pass, so the stopping rule is unchanged (the
    iteration cap stops the run either way).  ``initial_candidates (N, c)``: lists to start from.

    ``refresh_ratio``: between full passes, the rows whose list was tight at its last refresh
    (its last candidate less than ``refresh_ratio`` times as far as its first, in the GEMM's
    distances) get fresh lists every iteration: a cluster outside a loose list would have to come
    that many times closer to matter.  (On the 1M-vertex ogre ~3 % of the rows are tight for
    ratio 4.)  ``initial_ends (N, 2)``: the first and last distances of ``initial_candidates``.

    ``incremental``: refits from moments updated by the moved rows (see :class:`_State`); the
    final model is refitted from the rows and its directly measured error ends the history (it
    replaces the last entry when it differs from it only by the eigenvalue round-off).
    """
    st = _State(Z, labels, K, P, seed, incremental=incremental)
    _reseed_starved(st, xx, min_size, dtype)
    run = _Progress(st, xx, min_size, dtype, offset, escapes)
    lists = _CandidateLists(K, candidates, full_every, refresh_ratio, initial_candidates, initial_ends)
    its = 0
    for it in range(iterations):
        dist = SubspaceDistances(st.means, st.bases, dtype)
        new, full = lists.assign(dist, Z, xx, st.labels, it, iterations)
        its = it + 1
        if np.array_equal(new, st.labels):
            if run.settle(full, lists):
                continue
            break
        if not run.move(new):
            break
        if progress is not None:
            progress(f"{stage} iteration {its}/{iterations}: relative error {(run.E + offset) / energy:.4e}"
                     if energy > 0 else f"{stage} iteration {its}/{iterations}")
        if run.prev - run.E <= tol * run.prev and not run.settle(full, lists):
            break
    if incremental:
        run.measure_exactly()
    if progress is not None:
        progress(f"{stage} {'converged' if run.converged else 'stopped at the iteration cap'} after {its} "
                 f"iteration{'s' if its != 1 else ''}: relative error {run.relative(energy):.4e}")
    return st, run.history, its, run.converged


def _working_coordinates(Xc: np.ndarray, working_dim, P: int, seed: int):
    """Coordinates in which to iterate: ``(Z, Q or None, out-of-span energy)``.

    For large D the iterations run on ``Z = Xc Q^T``, Q = the top ``working_dim`` global principal
    directions (from the ``(D, D)`` scatter matrix, accumulated in the working precision, and one
    float64 eigen-decomposition).  Distances between points and subspaces that lie in span(Q) are
    exact in these coordinates up to the energy outside span(Q), which is the same for every
    cluster and is carried as a constant.
    """
    N, D = Xc.shape
    if working_dim is None:
        working_dim = DEFAULT_WORKING_DIM if D > AUTO_WORKING_DIM_ABOVE else 0
    R = int(working_dim)
    if R <= 0 or R >= min(N, D):
        return Xc, None, 0.0
    if R < P:
        raise InputError(f"working_dim = {R} is smaller than pca = {P}")
    if D <= N:
        S = np.zeros((D, D))
        for s in range(0, N, 8192):
            blk = Xc[s:s + 8192]
            S += (blk.T @ blk).astype(np.float64)
        _, V = np.linalg.eigh(S)
        Q = np.ascontiguousarray(V[:, ::-1][:, :R].T)                      # (R, D)
    else:
        Q = principal_directions(Xc.astype(np.float64), R, seed=seed)
    Z = np.ascontiguousarray(Xc @ Q.T.astype(Xc.dtype))
    out = float(np.einsum("ij,ij->", Xc, Xc, dtype=np.float64) - np.einsum("ij,ij->", Z, Z, dtype=np.float64))
    return Z, Q, max(out, 0.0)


def _check_options(iterations: int, kmeans_iterations: int, tol: float, restarts: int) -> None:
    """Raise :class:`InputError` for a negative iteration count or ``tol``, or ``restarts < 1``."""
    if iterations < 0 or kmeans_iterations < 0:
        raise InputError("iterations must be >= 0")
    if not (tol >= 0):
        raise InputError(f"tol must be >= 0, got {tol!r}")
    if restarts < 1:
        raise InputError(f"restarts must be >= 1, got {restarts!r}")


def _centred(X: np.ndarray, store):
    """The rows of ``X (N, D)`` centred by their mean: ``(gmean (D,) float64, Xc (N, D) store, energy)``.

    Centred in float64 and stored in ``store`` (float32 or float64) a block of rows at a time (a
    whole-matrix float64 temporary would be 8 bytes per entry twice over: 400 MB for 1M x 25);
    ``energy`` is ``sum ||x||^2`` of the uncentred input, in float64.
    """
    N = X.shape[0]
    gmean = X.mean(axis=0, dtype=np.float64)
    Xc = np.empty(X.shape, dtype=store)
    for s in range(0, N, 1 << 16):
        Xc[s:s + (1 << 16)] = X[s:s + (1 << 16)].astype(np.float64) - gmean
    energy = float(np.einsum("ij,ij->", X, X, dtype=np.float64))
    return gmean, Xc, energy


@dataclasses.dataclass
class _Problem:
    """What every restart of :func:`fit_cpca` shares: the prepared data and the options.

    Attributes
    ----------
    Xc : (N, D) float32 or float64
        Centred input rows (global mean ``gmean (D,)`` float64 removed).
    Z : (N, R) same dtype
        Working coordinates (``Xc`` itself, or ``Xc Q^T`` in a reduced span ``Q (R, D)``).
    zz : (N,) float64
        Squared norms of the rows of ``Z``.
    Q : (R, D) or None; out_of_span : float
        The reduced span and the energy outside it (0 without one).
    energy : float
        ``sum ||x||^2`` of the input.
    dtype : numpy dtype
        Precision of the assignment GEMMs (that of ``Xc``).
    """

    Xc: np.ndarray
    gmean: np.ndarray
    energy: float
    Z: np.ndarray
    zz: np.ndarray
    Q: np.ndarray | None
    out_of_span: float
    K: int
    P: int
    dtype: type
    min_size: int
    n_cand: int
    seed: int
    iterations: int
    tol: float
    kmeans_iterations: int
    sample: int | None
    restarts: int
    progress: Callable[[str], None] | None


def _restart_seed(seed: int, r: int) -> int:
    """Seed of restart ``r``: ``seed`` itself for the first, then derived by ``SeedSequence``."""
    return seed if r == 0 else int(np.random.SeedSequence([seed, r]).generate_state(1)[0])


def _initial_labels(pb: _Problem, Zf: np.ndarray, zzf: np.ndarray, rng, rseed: int) -> np.ndarray:
    """k-means++ seeds, nearest-seed labels, then ``kmeans_iterations`` Lloyd iterations.

    ``Zf (n, R)``, ``zzf (n,)``: the rows fitted (all of them or the sample); returns ``(n,)``
    int32 labels (all zero for K = 1).  Draws from ``rng`` (the restart's generator).
    """
    K, Nf = pb.K, Zf.shape[0]
    if K == 1:
        return np.zeros(Nf, dtype=np.int32)
    if Nf > SEED_SAMPLE_PER_CLUSTER * K:
        # D^2 sampling needs a pass over the points per seed; a uniform sample of
        # SEED_SAMPLE_PER_CLUSTER points per cluster keeps its O(log K) guarantee on the
        # sample at a fraction of the cost (the Lloyd and CPCA passes then see every point).
        sub = np.sort(rng.choice(Nf, SEED_SAMPLE_PER_CLUSTER * K, replace=False))
        seeds = sub[kmeans_plus_plus(Zf[sub], zzf[sub], K, rng)]
    else:
        seeds = kmeans_plus_plus(Zf, zzf, K, rng)
    C = Zf[seeds].astype(np.float64)
    d = SubspaceDistances(C, np.zeros((K, 0, pb.Z.shape[1])), pb.dtype)
    labels, _ = d.assign(Zf, zzf)
    if pb.kmeans_iterations and pb.P > 0:
        st, _, _, _ = _run(Zf, zzf, labels, K, 0, iterations=pb.kmeans_iterations, tol=0.0,
                           min_size=1, dtype=pb.dtype, seed=rseed, progress=None, stage="k-means",
                           energy=pb.energy, offset=pb.out_of_span)
        labels = st.labels
    return labels


def _iterate_all_rows(pb: _Problem, labels: np.ndarray, rseed: int):
    """CPCA iterations on all N rows from ``labels (N,)``: ``(state, history, its, converged)``."""
    K, P, Z = pb.K, pb.P, pb.Z
    return _run(Z, pb.zz, labels, K, P, iterations=pb.iterations if P or K > 1 else 0,
                tol=pb.tol, min_size=pb.min_size, dtype=pb.dtype, seed=rseed,
                progress=pb.progress, stage="cpca" if P else "vq", energy=pb.energy,
                offset=pb.out_of_span, candidates=pb.n_cand, **_large_run_options(Z.shape[0], Z.shape[1]))


def _iterate_from_sample(pb: _Problem, Zf, zzf, labels, size_f: int, m: int, rseed: int):
    """CPCA on the sample ``Zf (m, R)`` from ``labels (m,)``, then on all rows from its subspaces.

    After the sample's iterations, one full pass over all rows builds candidate lists against the
    sample's subspaces and takes the exact nearest among them as the starting labels; at most
    ``FULL_DATA_ITERATIONS`` all-rows iterations follow.  Returns ``(state, history, its,
    converged)`` of the all-rows stage, ``its`` counting both stages.
    """
    K, P, Z, zz, n_cand, dtype = pb.K, pb.P, pb.Z, pb.zz, pb.n_cand, pb.dtype
    e_sample = float(zzf.sum())
    st, _, its_s, _ = _run(Zf, zzf, labels, K, P, iterations=pb.iterations, tol=pb.tol, min_size=size_f,
                           dtype=dtype, seed=rseed, progress=pb.progress,
                           stage=f"cpca (sample of {m} rows)" if P else f"vq (sample of {m} rows)",
                           energy=e_sample, offset=0.0, candidates=n_cand)
    dist = SubspaceDistances(st.means, st.bases, dtype)
    cand0, ends0 = dist.candidates(Z, zz, n_cand, return_ends=True) if n_cand and K > n_cand else (None, None)
    if cand0 is not None:
        full_labels, _ = dist.assign_among(Z, cand0, cand0[:, 0], errors=False)
    else:
        full_labels, _ = dist.assign(Z, zz)
    st, history, its, converged = _run(Z, zz, full_labels, K, P, iterations=min(pb.iterations, FULL_DATA_ITERATIONS),
                                       tol=pb.tol, min_size=pb.min_size, dtype=dtype, seed=rseed,
                                       progress=pb.progress, stage="cpca (all rows)" if P else "vq (all rows)",
                                       energy=pb.energy, offset=pb.out_of_span, candidates=n_cand,
                                       initial_candidates=cand0, incremental=Z.shape[1] <= SCATTER_MAX_DIM,
                                       full_every=FROM_SAMPLE_CANDIDATE_EVERY,
                                       refresh_ratio=REFRESH_RATIO, initial_ends=ends0)
    del cand0, ends0
    return st, history, its + its_s, converged


def _full_space_model(pb: _Problem, st: _State, history: list, rseed: int):
    """The final model in the input's D dimensions: ``means (K, D)``, ``bases (K, P, D)``, ``errs (K,)``.

    Without a reduced span this is the state's own.  With one, the clusters are refitted in the
    full space on the final labels (optimal for those labels, so the error can only fall below
    the reduced-span value; its error is appended to ``history``); should round-off make it
    worse, the reduced model is lifted back instead (rows of Q are orthonormal, so the lifted
    bases stay orthonormal).
    """
    if pb.Q is None:
        return st.means, st.bases, st.errs
    full = _State(pb.Xc, st.labels, pb.K, pb.P, rseed)
    if full.total <= history[-1]:
        history.append(full.total)
        return full.means, full.bases, full.errs
    return st.means @ pb.Q, st.bases @ pb.Q, st.errs + pb.out_of_span / pb.K


def _cluster_weights(Xc: np.ndarray, labels: np.ndarray, means: np.ndarray, bases: np.ndarray) -> np.ndarray:
    """Each row's coordinates in its cluster's basis, ``B_k (x - mu_k)``: ``(N, P)`` float64.

    ``Xc (N, D)`` centred rows, ``labels (N,)``, ``means (K, D)`` and ``bases (K, P, D)`` float64.
    """
    K, P = bases.shape[0], bases.shape[1]
    weights = np.zeros((Xc.shape[0], P))
    order, _, starts = cluster_order(labels, K)
    for k in range(K):
        m = order[starts[k]:starts[k + 1]]
        if m.size and P:
            weights[m] = (Xc[m].astype(np.float64) - means[k]) @ bases[k].T
    return weights


def _fit_restart(pb: _Problem, r: int) -> CPCAResult:
    """Restart ``r`` of :func:`fit_cpca`: initialise, iterate (on a sample first if large), lift."""
    N, K = pb.Z.shape[0], pb.K
    rseed = _restart_seed(pb.seed, r)
    rng = np.random.default_rng(rseed)
    m = _fit_sample_size(N, K, pb.sample)
    if m is not None:
        # Sub-sampled fitting: every stage below runs on a uniform sample of m rows; then all N
        # rows are assigned to the sample's subspaces and the iterations continue on the full
        # data (a handful, from near the optimum) - the reported error is the full data's.
        idx = np.sort(rng.choice(N, m, replace=False))
        Zf, zzf = np.ascontiguousarray(pb.Z[idx]), pb.zz[idx]
        size_f = max(1, min(pb.min_size, m // K))
    else:
        Zf, zzf, size_f = pb.Z, pb.zz, pb.min_size
    labels = _initial_labels(pb, Zf, zzf, rng, rseed)
    if m is None:
        st, history, its, converged = _iterate_all_rows(pb, labels, rseed)
    else:
        st, history, its, converged = _iterate_from_sample(pb, Zf, zzf, labels, size_f, m, rseed)
    means, bases, errs = _full_space_model(pb, st, history, rseed)
    labels = st.labels
    weights = _cluster_weights(pb.Xc, labels, means, bases)
    return CPCAResult(labels=labels.astype(np.int32), means=means + pb.gmean[None, :],
                      bases=bases, weights=weights, error=float(errs.sum()), energy=pb.energy,
                      history=history, iterations=its, converged=converged, seed=pb.seed, restart=r)


def fit_cpca(X, clusters: int, pca: int, *, seed: int = 0, iterations: int = 30, tol: float = 1e-4,
             kmeans_iterations: int = 10, restarts: int = 1, min_cluster_size: int | None = None,
             working_dim: int | None = None, candidates: int | None = None, sample: int | None = None,
             progress: Callable[[str], None] | None = None) -> CPCAResult:
    """Clustered PCA of the rows of ``X``.

    Parameters
    ----------
    X : (N, D) float array
        One signal per row (for prtkit: one vertex's transfer).  float32 input is stored centred in
        float32; the assignment GEMMs, fits and errors are float64.
    clusters : int
        K, 1 <= K <= N.
    pca : int
        P, the dimension of each cluster's affine subspace, 0 <= P <= D.
    seed : int
        Seeds the k-means++ initialisation (and the randomized PCA, if used).  Same inputs and
        seed give bit-identical results.
    iterations : int
        Cap on CPCA iterations (after the k-means initialisation).
    tol : float
        Stop when an iteration lowers the total error by less than ``tol`` times its value.
    kmeans_iterations : int
        Lloyd iterations between the k-means++ seeding and the CPCA iterations.
    restarts : int
        Independent initialisations (seeds derived from ``seed``); the lowest error is kept.
    min_cluster_size : int, optional
        Clusters smaller than this are starved and re-seeded; default ``max(1, P // 2 + 1)``
        (a cluster with at most P members is fitted exactly, which wastes its basis).
    working_dim : int, optional
        Iterate in the span of this many global principal directions (then refit in full
        dimension).  Default: the full space for D <= 512, else 384.  0 forces the full space.
    sample : int, optional
        Fit on a uniform sample of this many rows, then assign every row and iterate on all of
        them (at most ``FULL_DATA_ITERATIONS`` more).  Default: ``FIT_SAMPLE_PER_CLUSTER * K``
        rows when N is more than twice that, else all rows; 0 forces all rows.
    candidates : int, optional
        Nearest subspaces remembered per point at each full assignment pass; the iterations in
        between re-decide among them exactly (see :func:`_run`).  Default
        :data:`DEFAULT_CANDIDATES`; 0 makes every pass a full one.
    progress : callable(str), optional
        Receives one line per iteration.

    Returns
    -------
    CPCAResult

    Notes
    -----
    Runs on ``prtkit.parallel.count()`` threads (``PRTKIT_THREADS``; default: the CPUs
    this process may use); the result is the same, byte for byte, for any thread count.
    """
    X = check_matrix(X, clusters, pca)
    K, P = int(clusters), int(pca)
    n_cand = DEFAULT_CANDIDATES if candidates is None else int(candidates)
    _check_options(iterations, kmeans_iterations, tol, restarts)
    N, D = X.shape
    # Storage precision of the centred signal: the input's (float32 halves the memory of glossy
    # transfer).  The assignment GEMM runs in the same precision; in float32 it only short-lists
    # the two nearest subspaces and an exact float64 recheck decides (see assign.py): the norm
    # expansion cancels ~||x||^2 down to residuals of 1e-5 ||x||^2, below float32 resolution.
    store = np.float64 if X.dtype == np.float64 else np.float32
    min_size = max(1, P // 2 + 1) if min_cluster_size is None else int(min_cluster_size)
    if min_size * K > N:
        min_size = max(1, N // K)
    gmean, Xc, energy = _centred(X, store)
    Z, Q, out_of_span = _working_coordinates(Xc, working_dim, P, seed)
    zz = np.einsum("ij,ij->i", Z, Z, dtype=np.float64)
    pb = _Problem(Xc=Xc, gmean=gmean, energy=energy, Z=Z, zz=zz, Q=Q, out_of_span=out_of_span, K=K, P=P,
                  dtype=store, min_size=min_size, n_cand=n_cand, seed=seed, iterations=iterations, tol=tol,
                  kmeans_iterations=kmeans_iterations, sample=sample, restarts=restarts, progress=progress)
    best: CPCAResult | None = None
    for r in range(restarts):
        res = _fit_restart(pb, r)
        if progress is not None and restarts > 1:
            progress(f"restart {r + 1}/{restarts}: relative error {res.relative_error:.4e}")
        if best is None or res.error < best.error:
            best = res
    return best


def fit_vq(X, clusters: int, *, seed: int = 0, iterations: int = 30, tol: float = 1e-4,
           restarts: int = 1, progress=None) -> CPCAResult:
    """Vector quantisation: k-means (greedy k-means++ then Lloyd), each row -> its cluster mean.

    This is :func:`fit_cpca` with P = 0, where distance to a 0-dimensional affine subspace is
    distance to the centroid and the iteration is exactly Lloyd's.
    """
    return fit_cpca(X, clusters, 0, seed=seed, iterations=iterations, tol=tol, restarts=restarts,
                    min_cluster_size=1, progress=progress)


def fit_pca(X, pca: int, *, seed: int = 0) -> CPCAResult:
    """Global PCA: the mean plus the top-P principal directions of all rows (one cluster).

    Computed directly (one principal-direction solve on the centred matrix), not through the
    CPCA iteration, so the two can be checked against each other.
    """
    X = check_matrix(X, 1, pca)
    N, D = X.shape
    P = int(pca)
    energy = float(np.einsum("ij,ij->", X, X, dtype=np.float64))
    mean = X.mean(axis=0, dtype=np.float64)
    Xc = X.astype(np.float64) - mean
    B = principal_directions(Xc, P, seed=seed)
    W = Xc @ B.T
    R = Xc - W @ B
    err = float(np.einsum("ij,ij->", R, R))
    return CPCAResult(labels=np.zeros(N, dtype=np.int32), means=mean[None, :], bases=B[None],
                      weights=W, error=err, energy=energy, history=[err], iterations=0,
                      converged=True, seed=seed)


def fit_method(X, method: str, clusters: int, pca: int, *, seed: int = 0, iterations: int = 30, tol: float = 1e-4,
               restarts: int = 1, progress=None) -> CPCAResult:
    """The fit of one compression ``method`` ("pca", "vq" or "cpca") of the rows of ``X``:
    :func:`fit_pca` (P), :func:`fit_vq` (K) or :func:`fit_cpca` (K, P)."""
    if method == "pca":
        return fit_pca(X, pca, seed=seed)
    if method == "vq":
        return fit_vq(X, clusters, seed=seed, iterations=iterations, tol=tol, restarts=restarts, progress=progress)
    return fit_cpca(X, clusters, pca, seed=seed, iterations=iterations, tol=tol, restarts=restarts, progress=progress)
