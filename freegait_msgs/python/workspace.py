"""The feet's workspaces and how a commanded twist moves the feet (SPEC §1): robot knowledge that
the simulator and a hardware driver share (rear margins are computed from measured feet).

Pure Python + numpy. Every function works on the six legs at once: offsets ``p`` are foot
positions relative to each leg's nominal point in the body frame, shape (6, 2) [m], index =
leg - 1.

Each workspace is an ellipse shaped by how its leg is mounted: with ``u`` the unit vector from
the body centre to the leg's nominal point and ``t`` = ``u`` turned +90 deg, it is
{p : (p.t / a)^2 + (p.u / b)^2 <= 1}, ``a`` the tangential semi-axis (the direction the leg
swings in) and ``b`` the radial one (along the leg). Left and right legs are mirror images; front,
middle and rear legs differ by orientation. A disc is the ellipse with a = b.
"""

from __future__ import annotations

import math

import numpy as np


class Workspaces:
    """The six ellipses, as a linear map per leg to the unit disc.

    Args:
        nominal: shape (6, 2), nominal foot points in the body frame [m] (not at the centre).
        tangential: semi-axis ``a`` along ``t`` [m].
        radial: semi-axis ``b`` along ``u`` [m].
    """

    def __init__(self, nominal: np.ndarray, tangential: float, radial: float) -> None:
        u = nominal / np.linalg.norm(nominal, axis=1, keepdims=True)
        t = np.stack([-u[:, 1], u[:, 0]], axis=1)
        self.semi_axes = np.array([tangential, radial], dtype=np.float64)
        self.basis = np.stack([t, u], axis=1)  # (6, 2, 2): rows t and u of each leg
        # N p: the offset in units of the semi-axes, so the workspace is |N p| <= 1
        self._normalise = self.basis / self.semi_axes[None, :, None]
        self._entries = [tuple(n) for n in self._normalise.reshape(6, 4).tolist()]
        """Each leg's N as plain floats (n00, n01, n10, n11), for ``exits``."""
        self.extent = float(self.semi_axes.max())
        """Half side of a square around each nominal point that holds its workspace [m]."""

    def normalised(self, p: np.ndarray) -> np.ndarray:
        """shape (6, 2): ``p`` (shape (6, 2) or (6, K, 2)) in units of the semi-axes, along t
        and u; |result| <= 1 inside the workspace."""
        return np.einsum("lij,l...j->l...i", self._normalise, p)

    def contains(self, p: np.ndarray, tolerance: float = 1e-9) -> np.ndarray:
        """shape (6,) (or (6, K) for ``p`` of shape (6, K, 2)): the offset lies in its leg's
        workspace, boundary included (``tolerance`` in units of the semi-axes)."""
        n = self.normalised(p)
        return np.einsum("...i,...i", n, n) <= (1.0 + tolerance) ** 2

    def exit_distance(self, p: np.ndarray, w: np.ndarray) -> np.ndarray:
        """How far each foot can travel from ``p`` along the unit direction ``w`` (both shape
        (6, 2)) before it leaves its workspace [m], >= 0 (``exits`` on arrays)."""
        return np.array(self.exits(p.tolist(), w.tolist()))

    def exits(self, p: list, w: list) -> list[float]:
        """``exit_distance`` in plain floats: ``p``, ``w`` six (x, y) each, one float a leg.

        With P = N p and W = N w, the boundary is |P + l W| = 1: the larger root
        l = (-P.W + sqrt((P.W)^2 - W.W (P.P - 1))) / W.W. A foot outside (no crossing ahead of
        it) has 0 (as with ``np.maximum``: a zero of either sign is +0.0, a NaN stays NaN).
        In plain floats because it runs twice a slice and on six legs numpy's calls cost more
        than the arithmetic: the same IEEE operations in the same order, so the same bits.
        """
        out = []
        for (n00, n01, n10, n11), (p0, p1), (w0, w1) in zip(self._entries, p, w, strict=True):
            pt, pu = n00 * p0 + n01 * p1, n10 * p0 + n11 * p1
            wt, wu = n00 * w0 + n01 * w1, n10 * w0 + n11 * w1
            pw, ww = pt * wt + pu * wu, wt * wt + wu * wu
            disc = pw * pw - ww * (pt * pt + pu * pu - 1.0)
            exit = (math.sqrt(0.0 if disc <= 0.0 else disc) - pw) / ww
            out.append(0.0 if exit <= 0.0 else exit)
        return out

    def boundary(self, w: np.ndarray) -> np.ndarray:
        """shape (6, 2): the point of each workspace's boundary in the unit direction ``w``
        (shape (6, 2)) from its nominal point [m]."""
        return self.exit_distance(np.zeros_like(w), w)[:, None] * w

    def sample(self, rng: np.random.Generator) -> np.ndarray:
        """shape (6, 2): one offset per leg, uniform in its workspace: a point uniform in the
        unit disc (a radius and an angle per leg, drawn in that order, in the body frame), turned
        into the leg's (t, u) frame and stretched by the semi-axes. With a disc of radius r this
        is r times the point itself."""
        radius = np.sqrt(rng.random(6))
        angle = rng.uniform(-math.pi, math.pi, 6)
        unit = np.stack([radius * np.cos(angle), radius * np.sin(angle)], axis=1)
        return self.from_normalised(np.einsum("lij,lj->li", self.basis, unit))

    def from_normalised(self, n: np.ndarray) -> np.ndarray:
        """The inverse of ``normalised``: shape (6, 2) or (6, K, 2) in units of the semi-axes
        -> offsets [m]."""
        return np.einsum("lji,l...j->l...i", self.basis, n * self.semi_axes)

    def outline(self, points: int = 48) -> np.ndarray:
        """shape (6, points, 2): each workspace's boundary, as offsets [m] (closed: the last
        point is the first)."""
        theta = np.linspace(0.0, 2.0 * math.pi, points)
        unit = np.stack([np.cos(theta), np.sin(theta)], axis=1)
        return self.from_normalised(np.broadcast_to(unit, (6, points, 2)))

    def nearest(self, leg_index: int, target: np.ndarray, candidates: np.ndarray) -> int | None:
        """Index of the candidate offset (shape (K, 2)) nearest ``target`` that lies in the
        workspace of leg ``leg_index + 1``; the first on a tie; None when none does."""
        n = np.einsum("ij,kj->ki", self._normalise[leg_index], candidates)
        inside = np.flatnonzero(np.einsum("ki,ki->k", n, n) <= 1.0 + 1e-9)
        if inside.size == 0:
            return None
        return int(inside[np.argmin(np.linalg.norm(candidates[inside] - target, axis=1))])


def support_twist(
    twist: tuple[float, float, float], heading: float, feet: np.ndarray
) -> tuple[np.ndarray, float]:
    """The commanded twist scaled so that the body centre, or for a turn in place the foot
    farthest from it, moves one unit (SPEC §1): (v̂ shape (2,), ω̂ [rad/m]). A zero twist
    (standing) gives the heading's unit vector and no turn: rear margins are then measured along
    the heading."""
    vx, vy, wz = twist
    speed = math.hypot(vx, vy)
    if speed > 0.0:
        return np.array([vx, vy]) / speed, wz / speed
    if wz != 0.0:
        return np.zeros(2), math.copysign(1.0 / float(np.linalg.norm(feet, axis=1).max()), wz)
    return np.array([math.cos(heading), math.sin(heading)]), 0.0


def support_directions(points: np.ndarray, v: np.ndarray, w: float) -> np.ndarray:
    """d_i = v̂ + ω̂ × r_i for the body-frame points r_i, shape (6, 2): how far and where each
    point moves per unit of advance while supporting (SPEC §1)."""
    if w == 0.0:
        d = np.empty(points.shape)
        d[:] = v  # (np.broadcast_to is several times slower on six rows)
        return d
    return v + w * (points[:, ::-1] * [-1.0, 1.0])


def unit(d: np.ndarray, default: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The unit directions of ``d`` (shape (6, 2)) and their lengths; a point that does not move
    (on the centre of the turn) takes the unit vector of ``default``."""
    length = np.sqrt(d[:, 0] * d[:, 0] + d[:, 1] * d[:, 1])
    if length.min() > 1e-12:
        return d / length[:, None], length
    safe = np.where(length[:, None] > 1e-12, d, default / np.hypot(*default))
    return safe / np.hypot(safe[:, 0], safe[:, 1])[:, None], length


def rear_margins(
    workspaces: Workspaces, offsets: np.ndarray, feet: np.ndarray, v: np.ndarray, w: float
) -> np.ndarray:
    """shape (6,): how far each foot can still travel along -d_i (d_i at the foot) before it
    leaves its workspace [m]."""
    return np.array(support_margins(workspaces, offsets.tolist(), feet.tolist(), v, w)[2])


def support_margins(
    workspaces: Workspaces, offsets: list, points: list, v: np.ndarray, w: float
) -> tuple[list[tuple[float, float]], list[float], list[float]]:
    """Per leg, in plain floats (twice a slice, see ``Workspaces.exits``): d_i at the
    body-frame ``points`` r_i, |d_i|, and how far the foot at the offset ``offsets[i]`` can still
    travel along -d_i before it leaves its workspace [m] (``offsets``, ``points``: six (x, y)).
    The same operations as ``support_directions`` and ``unit`` on arrays, so the same bits."""
    v0, v1 = float(v[0]), float(v[1])
    if w == 0.0:
        d = [(v0, v1)] * 6
    else:
        d = [(v0 + w * -y, v1 + w * x) for x, y in points]
    length = [math.sqrt(x * x + y * y) for x, y in d]
    if min(length) > 1e-12:
        d_hat = [(x / n, y / n) for (x, y), n in zip(d, length, strict=True)]
    else:  # a foot on the centre of the turn: rare, the arrays' way
        d_hat = unit(np.array(d), fallback(v))[0].tolist()
    margin = workspaces.exits(offsets, [(-x, -y) for x, y in d_hat])
    return d, length, margin


def fallback(v: np.ndarray) -> np.ndarray:
    """A direction for points that do not move (only reachable with a linear part)."""
    return v if v[0] or v[1] else np.array([1.0, 0.0])


def convex_hull(points: list[list[float]]) -> list[tuple[float, float]]:
    """The convex hull of a few points in the plane, counter-clockwise, without collinear points
    (Andrew's monotone chain: in plain Python, faster than numpy on six feet)."""
    pts = sorted(map(tuple, points))

    def turn(o, a, b) -> float:
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    chains = []
    for ordered in (pts, pts[::-1]):  # the lower chain, then the upper one
        chain: list[tuple[float, float]] = []
        for p in ordered:
            while len(chain) >= 2 and turn(chain[-2], chain[-1], p) <= 0:
                chain.pop()
            chain.append(p)
        chains.append(chain[:-1])
    return chains[0] + chains[1]


def support_margin(feet: np.ndarray, com=(0.0, 0.0)) -> float:
    """The static stability margin [m] of a centre of mass whose ground projection is ``com``
    over the feet on the ground ``feet`` (shape (n, 2), the same frame [m]): the distance from
    ``com`` to the nearest edge of their support polygon (the feet's convex hull); negative
    outside it, -inf on fewer than three feet. The geometric stability criterion applies to any
    body, with any legs lost (SPEC §1, "A leg lost")."""
    if len(feet) < 3:
        return -math.inf
    hull = convex_hull(np.asarray(feet, dtype=float).tolist())
    if len(hull) < 3:  # the feet in a line: no area to stand in
        return -math.inf
    cx, cy = (float(v) for v in com)
    # the signed distance to each edge, positive on its left: inside the counter-clockwise hull
    return min(
        ((bx - ax) * (cy - ay) - (by - ay) * (cx - ax)) / math.hypot(bx - ax, by - ay)
        for (ax, ay), (bx, by) in zip(hull, hull[1:] + hull[:1], strict=True)
    )
