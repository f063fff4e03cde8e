"""Navigation metrics: the reference check value and hand-computed cases on a small graph."""

from __future__ import annotations

import networkx as nx
import pytest

from vlncl.errors import VlnclError
from vlncl.metrics import Geodesic, cls, dtw, episode_metrics, ndtw, oracle_success, sdtw, spl, success, trajectory_length


@pytest.fixture
def line():
    """a - b - c - d - e on a line, 2 m apart, plus a 'x' branch 2 m off b."""
    g = nx.Graph()
    for u, v in [("a", "b"), ("b", "c"), ("c", "d"), ("d", "e"), ("b", "x")]:
        g.add_edge(u, v, weight=2.0)
    return g, Geodesic(g)


def test_ndtw_reference_check_value():
    """The reference implementation's doctest value: DTW 3.0 gives nDTW 0.7788 (|R| = 4, d_th = 3)."""
    g = nx.Graph()
    g.add_edge("p", "r", weight=0.75)
    d = Geodesic(g)
    # DTW([p], [r, r, r, r]) = 4 * 0.75 = 3.0 -> nDTW = exp(-3 / (3 * 4)) = 0.7788
    assert dtw(d, ["p"], ["r"] * 4) == pytest.approx(3.0)
    assert ndtw(d, ["p"], ["r"] * 4) == pytest.approx(0.7788, abs=1e-4)


def test_hand_computed(line):
    g, d = line
    ref = ["a", "b", "c", "d"]
    # Stops at c: 2 m from the goal d -> success (NE < 3); TL 4 m; SPL = 6 / max(4, 6) = 1.
    assert success(d, ["a", "b", "c"], "d") == 1.0
    assert trajectory_length(g, ["a", "b", "c"]) == 4.0
    assert spl(d, g, ["a", "b", "c"], "a", "d") == pytest.approx(1.0)
    # Detour to x and back, then to e: TL 2+2+2+2+2+2 = 12, NE 2 -> success; SPL = 6 / 12.
    traj = ["a", "b", "x", "b", "c", "d", "e"]
    assert trajectory_length(g, traj) == 12.0
    assert spl(d, g, traj, "a", "d") == pytest.approx(0.5)
    # Stops at a: NE 6 -> failure; but OSR counts the best point on the way.
    assert success(d, ["a"], "d") == 0.0
    assert oracle_success(d, ["a", "b", "c", "b", "a"], "d") == 1.0
    # SDTW uses <= 3 m; SR uses < 3 m.
    g2 = nx.Graph()
    g2.add_edge("u", "v", weight=3.0)
    d2 = Geodesic(g2)
    assert success(d2, ["u"], "v") == 0.0 and sdtw(d2, ["u"], ["u", "v"]) > 0.0
    m = episode_metrics(g, d, ref, ref)
    assert m["sr"] == m["spl"] == m["ndtw"] == m["sdtw"] == pytest.approx(1.0)
    assert cls(d, g, ref, ref) == pytest.approx(1.0)


def test_non_edge_move_is_an_error(line):
    g, d = line
    with pytest.raises(VlnclError, match="from a to c, which is not an edge"):
        episode_metrics(g, d, ["a", "c", "d"], ["a", "b", "c", "d"])
