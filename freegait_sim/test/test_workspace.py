"""The workspaces' geometry, worked out by hand for one leg of each orientation."""

import math

import numpy as np
import pytest

from freegait_msgs.workspace import Workspaces
from freegait_sim.hexapod import HexapodParams

A, B = 0.036, 0.025  # default semi-axes: tangential, radial [m]
# Leg 1's nominal point (0.1, 0.08): u = (0.1, 0.08) / 0.128062 = (0.780869, 0.624695), t = u
# turned +90 deg = (-0.624695, 0.780869). Leg 3 (0, 0.08): u = (0, 1), t = (-1, 0). Leg 5
# (-0.1, 0.08): u = (-0.780869, 0.624695), t = (-0.624695, -0.780869).
T = {
    1: np.array([-0.08, 0.1]) / math.sqrt(0.0164),
    3: np.array([-1.0, 0.0]),
    5: np.array([-0.08, -0.1]) / math.sqrt(0.0164),
}
U = {leg: np.array([t[1], -t[0]]) for leg, t in T.items()}  # t turned -90 deg
# Along the diagonal (t + u) / sqrt(2): (l / (sqrt(2) a))^2 + (l / (sqrt(2) b))^2 = 1, so
# l = sqrt(2) a b / sqrt(a^2 + b^2) = 1.414214 * 0.0009 / 0.0438292 = 0.0290398 m.
DIAGONAL = 0.0290398
# From p = 0.01 t, along u: (0.01 / a)^2 + (l / b)^2 = 1, l = b sqrt(1 - 0.0771605) = 0.0240161.
FROM_P_ALONG_U = 0.0240161


@pytest.fixture
def ellipses() -> Workspaces:
    return HexapodParams().workspaces()


def along(leg: int, direction) -> np.ndarray:
    """shape (6, 2): ``direction`` for leg ``leg``, +x for the others."""
    w = np.tile([1.0, 0.0], (6, 1))
    w[leg - 1] = direction
    return w


def at(leg: int, point) -> np.ndarray:
    p = np.zeros((6, 2))
    p[leg - 1] = point
    return p


@pytest.mark.parametrize("leg", [1, 3, 5])  # front, middle, rear (left side)
def test_axes_follow_how_the_leg_is_mounted(ellipses, leg):
    by_hand = {
        1: [[-0.624695, 0.780869], [0.780869, 0.624695]],
        3: [[-1.0, 0.0], [0.0, 1.0]],
        5: [[-0.624695, -0.780869], [-0.780869, 0.624695]],
    }
    assert ellipses.basis[leg - 1] == pytest.approx(np.array(by_hand[leg]), abs=1e-6)


@pytest.mark.parametrize("leg", [1, 3, 5])
@pytest.mark.parametrize(
    ("start", "direction", "distance"),
    [
        ((0, 0), "t", A),
        ((0, 0), "-t", A),
        ((0, 0), "u", B),
        ((0, 0), "-u", B),
        ((0, 0), "diagonal", DIAGONAL),
        ((0.01, 0), "-t", A + 0.01),  # from p = 0.01 t backwards along t: 0.046
        ((0.01, 0), "t", A - 0.01),  # 0.026
        ((0.01, 0), "u", FROM_P_ALONG_U),
        ((A, 0), "t", 0.0),  # on the boundary, leaving
        ((A, 0), "-t", 2 * A),  # on the boundary, crossing the whole ellipse
    ],
)
def test_exit_distance_by_hand(ellipses, leg, start, direction, distance):
    t, u = T[leg], U[leg]
    w = {"t": t, "-t": -t, "u": u, "-u": -u, "diagonal": (t + u) / math.sqrt(2)}[direction]
    p = start[0] * t + start[1] * u
    got = ellipses.exit_distance(at(leg, p), along(leg, w))[leg - 1]
    assert got == pytest.approx(distance, abs=1e-6)


@pytest.mark.parametrize("leg", [1, 3, 5])
def test_landing_point_and_containment_at_the_boundary(ellipses, leg):
    t, u = T[leg], U[leg]
    # the boundary in direction t is a t; the landing point with fraction 0.9 is 0.0324 t
    assert ellipses.boundary(along(leg, t))[leg - 1] == pytest.approx(A * t, abs=1e-9)
    landing = 0.9 * ellipses.boundary(along(leg, t))[leg - 1]
    assert landing == pytest.approx(0.0324 * t, abs=1e-9)
    diagonal = math.sqrt(2) * A * B / math.hypot(A, B) * (t + u) / math.sqrt(2)  # exact
    for point in (A * t, -A * t, B * u, -B * u, diagonal):
        assert ellipses.contains(at(leg, point))[leg - 1]
        assert not ellipses.contains(at(leg, 1.001 * point))[leg - 1]
    # inside the disc of radius b but not of a: an ellipse, not a disc
    assert ellipses.contains(at(leg, 0.03 * t))[leg - 1]
    assert not ellipses.contains(at(leg, 0.03 * u))[leg - 1]


def test_straight_ahead_the_middle_legs_reach_farthest():
    # Heading +x: middle legs swing along x (t = -x or +x), a = 0.036. Front and rear legs are
    # tilted: 1 / sqrt((0.624695 / a)^2 + (0.780869 / b)^2) = 1 / sqrt(301.12 + 975.60) = 0.027987.
    ahead = HexapodParams().workspaces().boundary(np.tile([1.0, 0.0], (6, 1)))
    assert ahead[:, 0] == pytest.approx([0.027987, 0.027987, A, A, 0.027987, 0.027987], abs=1e-6)
    assert ahead[:, 1] == pytest.approx([0.0] * 6)


def test_left_and_right_legs_are_mirror_images(ellipses):
    mirror = np.array([1.0, -1.0])
    rng = np.random.default_rng(0)
    points = rng.uniform(-0.04, 0.04, (6, 200, 2))
    for left, right in ((1, 2), (3, 4), (5, 6)):
        mirrored = points.copy()
        mirrored[right - 1] = points[left - 1] * mirror
        inside = ellipses.contains(mirrored)
        assert np.array_equal(inside[left - 1], inside[right - 1])
        assert 0 < inside[left - 1].sum() < 200
        w = rng.normal(size=(6, 2))
        w /= np.linalg.norm(w, axis=1, keepdims=True)
        p = ellipses.sample(rng)
        p[right - 1], w[right - 1] = p[left - 1] * mirror, w[left - 1] * mirror
        exits = ellipses.exit_distance(p, w)
        assert exits[left - 1] == pytest.approx(exits[right - 1], abs=1e-12)


def test_uniform_samples_fill_the_ellipse(ellipses):
    rng = np.random.default_rng(1)
    samples = np.stack([ellipses.sample(rng) for _ in range(4000)], axis=1)  # (6, 4000, 2)
    assert ellipses.contains(samples).all()
    n = ellipses.normalised(samples)
    # uniform in the ellipse: the normalised radius squared is uniform on [0, 1]
    assert np.mean(np.einsum("lki,lki->lk", n, n), axis=1) == pytest.approx([0.5] * 6, abs=0.02)
    # it fills the long axis: along t the samples reach 0.95 a
    assert (np.abs(n[..., 0]).max(axis=1) > 0.95).all()


def test_outline_lies_on_the_boundary(ellipses):
    outline = ellipses.outline(points=30)
    assert outline.shape == (6, 30, 2)
    n = ellipses.normalised(outline)
    assert np.einsum("lki,lki->lk", n, n) == pytest.approx(np.ones((6, 30)))
    assert outline[:, 0] == pytest.approx(outline[:, -1])


def test_a_disc_is_the_ellipse_with_equal_axes():
    discs = HexapodParams(workspace_shape="disc").workspaces()
    w = np.array([[math.cos(k), math.sin(k)] for k in range(6)])
    # p = (0.01, 0.02) along -x: p.h + sqrt((p.h)^2 - |p|^2 + r^2) with h = +x: 0.0323607
    p = np.tile([0.01, 0.02], (6, 1))
    assert discs.exit_distance(np.zeros((6, 2)), w) == pytest.approx([0.03] * 6)
    assert discs.exit_distance(p, np.tile([-1.0, 0.0], (6, 1))) == pytest.approx(
        [0.01 + math.sqrt(0.0005)] * 6
    )


def test_nearest_candidate_inside_the_legs_own_workspace(ellipses):
    t, u = T[3], U[3]
    target = 0.03 * t
    candidates = np.array([0.03 * u, 0.02 * t + 0.002 * u, 0.01 * t, 0.037 * t])
    # 0.03 u and 0.037 t are outside leg 3's ellipse; of the others 0.02 t + 0.002 u is nearer
    assert ellipses.nearest(2, target, candidates) == 1
    assert ellipses.nearest(2, target, candidates[[0, 3]]) is None


def test_exit_distances_are_the_array_formula_bit_for_bit(ellipses):
    """``exits`` (plain floats) against the formula on arrays it replaced: the same bits, a foot
    outside or on the boundary heading out gives +0.0 (never -0.0), a NaN stays NaN."""
    rng = np.random.default_rng(2)
    n = ellipses._normalise
    for _ in range(300):
        p = rng.uniform(-0.05, 0.05, (6, 2))
        w = rng.normal(size=(6, 2))
        w /= np.linalg.norm(w, axis=1, keepdims=True)
        pt, pu = (
            n[:, 0, 0] * p[:, 0] + n[:, 0, 1] * p[:, 1],
            n[:, 1, 0] * p[:, 0] + n[:, 1, 1] * p[:, 1],
        )
        wt, wu = (
            n[:, 0, 0] * w[:, 0] + n[:, 0, 1] * w[:, 1],
            n[:, 1, 0] * w[:, 0] + n[:, 1, 1] * w[:, 1],
        )
        pw, ww = pt * wt + pu * wu, wt * wt + wu * wu
        disc = np.maximum(pw * pw - ww * (pt * pt + pu * pu - 1.0), 0.0)
        want = np.maximum((np.sqrt(disc) - pw) / ww, 0.0)
        assert ellipses.exit_distance(p, w).tobytes() == want.tobytes()
    boundary = ellipses.boundary(np.tile([1.0, 0.0], (6, 1)))
    out = ellipses.exit_distance(boundary, np.tile([1.0, 0.0], (6, 1)))
    assert out.tobytes() == np.zeros(6).tobytes()
    p = np.zeros((6, 2))
    p[2, 0] = math.nan
    got = ellipses.exit_distance(p, np.tile([1.0, 0.0], (6, 1)))
    assert math.isnan(got[2]) and np.isfinite(np.delete(got, 2)).all()
