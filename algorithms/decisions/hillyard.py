"""Hillyard's rigidity matrix and worst-case indicator W for a one-dimensional chain
(thesis 4.4, Figs. 4.13-4.16; issue 13 item 3).

The Nodes of a chain lie on one line at positions x_1 ... x_n. A dimension is a *strut*
between Nodes i and j fixing |x_i - x_j| = L_ij. If the Nodes are displaced by d_i and
d_j and the strut's length varies by u_ij, then (4.3.1)

    d_i - d_j = u_ij,   |u_ij| <= t_ij,

one row per strut. The chain also needs one Node (or, in Hillyard's form, the mean point,
4.3.2) fixed against rigid-body motion: the drawing's *datum*, which does not move,
d_datum = 0. Written together, R d = u (4.3.3), R the rigidity matrix: its first row fixes
the datum (the unit row e_datum, or 1/n in every column for the mean), each further row is
a strut (+1 in column i, -1 in column j).

Complete and not redundant
    The strut rows alone form the incidence matrix of a graph on the Nodes; its rank is
    n minus the number of connected pieces. The scheme fixes every Node exactly when its
    strut rows have rank n - 1 (one piece: *complete*) and has no strut too many when
    there are exactly as many struts as that rank (no closed loop: *not redundant*). A
    strut that adds no rank closes a loop with those before it (Fig. 4.14's abc); a
    piece without the datum can slide (Fig. 4.14's cd). Only then is R square and
    invertible, and F = R^-1.

W, derived
    d = F u. Node k moves by d_k = sum_j F_kj u_j, the datum's own entry u_0 = 0 since it
    is fixed exactly. Each |u_j| <= t_j independently, so the largest |d_k| is reached
    when every u_j takes the sign of F_kj ("all the variations conspire together"):

        max |d_k| = sum_j |F_kj| t_j,

    the k-th row sum of |F| over the strut columns, weighted by the tolerances. W is the
    largest over the Nodes:  W = max_k sum_j |F_kj| t_j,  the infinity norm of F's strut
    columns when every t_j = t.

    With a Node as datum: a chain (size) scheme n1-n2, n2-n3, ... gives F lower-triangular
    ones, d_k = u_1 + ... + u_(k-1), so W = (n - 1) t at the last Node; a baseline (datum)
    scheme n1-n2, n1-n3, ... gives d_k = -u_k, so W = t whatever n.

Against the thesis's closed form
    The thesis gives W_datum = T and W_size = 0.5 (n + 1 - 2/n) T. The first agrees with
    the derivation above when a Node is the datum. The second agrees with neither fixing:
    for n = 2, 3, 4, 5 it gives 1, 1.667, 2.25, 2.8 T; a Node as datum gives
    (n - 1) T = 1, 2, 3, 4 T; Hillyard's own mean point fixed (4.3.2) gives (n - 1)/2 T =
    0.5, 1, 1.5, 2 T for the chain and (2n - 3)/n T = 0.5, 1, 1.25, 1.4 T for the datum
    scheme, so W_datum = T does not hold with the mean fixed either. The thesis's form is
    (n - 1)/2 + (n - 1)/n times T: the mean-fixed chain's W plus a term we cannot derive.
    All fixings agree that a chain of more than two Nodes is worse, which is the thesis's
    conclusion; we use the datum Node, as the drawing does (9.2's datum dimensions).
"""
from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

__all__ = ["MEAN_POINT", "Strut", "SchemeAnalysis", "chain_scheme", "baseline_scheme",
           "rigidity_matrix", "analyse_scheme"]

#: Pass as the datum to fix the chain's mean point instead of a Node (Hillyard's 4.3.2).
MEAN_POINT = -1

Strut = tuple[int, int]


def chain_scheme(count: int, start: int = 0) -> tuple[Strut, ...]:
    """Size dimensioning (Fig. 4.16): each Node from its neighbour, outwards from ``start``
    both ways, so the datum Node begins the chain. Nodes are indices in position order."""
    upwards = tuple((i, i + 1) for i in range(start, count - 1))
    downwards = tuple((i, i - 1) for i in range(start, 0, -1))
    return upwards + downwards


def baseline_scheme(count: int, datum: int = 0) -> tuple[Strut, ...]:
    """Datum dimensioning (Fig. 4.15): every other Node from the datum Node."""
    return tuple((datum, j) for j in range(count) if j != datum)


def rigidity_matrix(count: int, struts: Sequence[Strut], datum: int = 0) -> np.ndarray:
    """R of 4.3.3: the datum row (e_datum, or 1/n everywhere for :data:`MEAN_POINT`),
    then one row per strut, +1 at its first Node and -1 at its second (4.3.1)."""
    rows = np.zeros((len(struts) + 1, count))
    if datum == MEAN_POINT:
        rows[0] = 1.0 / count
    else:
        rows[0, datum] = 1.0
    for row, (i, j) in enumerate(struts, start=1):
        rows[row, i] += 1.0
        rows[row, j] -= 1.0
    return rows


@dataclass(frozen=True)
class SchemeAnalysis:
    """What Hillyard's analysis finds of a scheme: the redundant struts (each closing a
    loop with those before it), the Nodes left free (in a piece without the datum), and,
    when neither, F and each Node's worst-case displacement, whose largest is W."""

    count: int
    struts: tuple[Strut, ...]
    datum: int
    redundant: tuple[Strut, ...]
    free_nodes: tuple[int, ...]
    inverse: np.ndarray | None
    displacements: np.ndarray | None

    @property
    def complete(self) -> bool:
        return not self.free_nodes

    @property
    def rigid(self) -> bool:
        """Complete and not redundant: R is square and invertible."""
        return self.complete and not self.redundant

    @property
    def worst_case(self) -> float | None:
        """W: the largest worst-case displacement of any Node, or None if not rigid."""
        return None if self.displacements is None else float(self.displacements.max())

    @property
    def worst_node(self) -> int | None:
        return None if self.displacements is None else int(np.argmax(self.displacements))


def analyse_scheme(count: int, struts: Sequence[Strut], datum: int = 0,
                   tolerances: float | Sequence[float] = 1.0) -> SchemeAnalysis:
    """Hillyard's analysis of a scheme of ``struts`` on ``count`` Nodes (4.4): rank, F and
    W = max_k sum_j |F_kj| t_j (module docstring), ``tolerances`` one t or one per strut."""
    struts = tuple((int(i), int(j)) for i, j in struts)
    incidence = rigidity_matrix(count, struts, datum)[1:]
    redundant, rank = [], 0
    for row in range(len(struts)):
        grown = int(np.linalg.matrix_rank(incidence[: row + 1])) if count > 1 else 0
        if grown == rank:
            redundant.append(struts[row])
        rank = grown
    free = _free_nodes(count, struts, datum)
    if free or redundant:
        return SchemeAnalysis(count, struts, datum, tuple(redundant), free, None, None)
    inverse = np.linalg.inv(rigidity_matrix(count, struts, datum))
    t = np.broadcast_to(np.asarray(tolerances, dtype=float), (len(struts),))
    # The datum's own column multiplies u_0 = 0: it is fixed exactly.
    displacements = np.abs(inverse[:, 1:]) @ t
    return SchemeAnalysis(count, struts, datum, (), (), inverse, displacements)


def _free_nodes(count: int, struts: tuple[Strut, ...], datum: int) -> tuple[int, ...]:
    """The Nodes in no piece with the datum (with the mean point fixed, any second piece
    leaves every Node free to slide, all pieces but one against the others)."""
    piece = list(range(count))

    def root(k: int) -> int:
        while piece[k] != k:
            k = piece[k]
        return k

    for i, j in struts:
        piece[root(i)] = root(j)
    if datum == MEAN_POINT:
        joined = len({root(k) for k in range(count)}) == 1
        return () if joined else tuple(range(count))
    return tuple(k for k in range(count) if root(k) != root(datum))
