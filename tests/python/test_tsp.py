"""hnav.tsp: certified optima against brute force and TSPLIB, route kinds, options and errors."""

import itertools
import math

import numpy as np
import pytest

import hnav


def brute_force_closed(cost):
    """The shortest closed tour through every city of a cost matrix, by enumerating tours from city 0."""
    n = len(cost)
    best = math.inf
    for rest in itertools.permutations(range(1, n)):
        order = (0, *rest)
        best = min(best, sum(cost[order[i]][order[(i + 1) % n]] for i in range(n)))
    return best


def route_length(cost, tour, closed=True):
    steps = len(tour) if closed else len(tour) - 1
    return sum(cost[tour[i]][tour[(i + 1) % len(tour)]] for i in range(steps))


def test_points_give_the_brute_force_optimum():
    points = np.random.default_rng(7).uniform(0, 100, size=(8, 2))
    cost = np.linalg.norm(points[:, None, :] - points[None, :, :], axis=2)
    summary = hnav.tsp.solve(points=points, exact=True)
    assert summary.optimal and summary.termination == "optimal"
    assert sorted(summary.tour.tolist()) == list(range(8))
    assert summary.tour.dtype == np.int64 and summary.tour[0] == 0
    assert summary.length == pytest.approx(brute_force_closed(cost), rel=1e-9)
    assert summary.length == pytest.approx(route_length(cost, summary.tour), rel=1e-12)
    assert summary.lower_bound <= summary.length + 1e-9


def test_asymmetric_matrix_gives_the_brute_force_optimum():
    cost = np.random.default_rng(3).integers(1, 50, size=(7, 7)).astype(float)
    np.fill_diagonal(cost, 0)
    summary = hnav.tsp.solve(matrix=cost, exact=True, time_limit=30)
    assert summary.optimal
    assert summary.length == brute_force_closed(cost)
    assert summary.to_dict()["length"] == summary.length


def test_square_with_a_centre_and_path_kinds():
    points = [(0, 0), (10, 0), (10, 10), (0, 10)]
    closed = hnav.tsp.solve(points=points)
    assert closed.length == pytest.approx(40.0) and closed.kind == "closed"
    path = hnav.tsp.solve(points=points, start=1, end=2)
    assert path.kind == "fixed-ends" and path.tour[0] == 1 and path.tour[-1] == 2
    assert path.length == pytest.approx(30.0)  # 1 → 0 → 3 → 2
    open_path = hnav.tsp.solve(points=points, start=3, open=True)
    assert open_path.kind == "open" and open_path.tour[0] == 3 and open_path.length == pytest.approx(30.0)


def test_tsplib_optimum_and_the_cli(data_file, cli):
    burma = data_file("tsplib/burma14.tsp")
    summary = hnav.tsp.solve(file=burma, exact=True, time_limit=60)
    assert summary.name == "burma14" and summary.n == 14
    assert summary.optimal and summary.length == 3323  # TSPLIB's optimum (tsplib/optima.txt)
    printed = cli("tsp", "solve", burma, "--exact", "--json")
    ours = summary.to_dict()
    for key in ("name", "n", "length", "lower_bound", "optimal", "tour", "kind", "method"):
        assert ours[key] == printed[key], key


def test_options_take_keywords_and_round_trip():
    options = hnav.tsp.Options(method="heuristic", seed=5, threads=2)
    assert options.method == "heuristic" and options.seed == 5 and options.threads == 2
    assert options.to_dict()["threads"] == 2 and options.to_dict()["time_limit_s"] == 600.0
    assert "seed=5" in repr(options)
    with pytest.raises(TypeError):
        hnav.tsp.Options(no_such_knob=1)
    summary = hnav.tsp.solve(points=np.random.default_rng(1).uniform(size=(30, 2)), options=options)
    assert summary.method == "heuristic" and not summary.optimal and summary.termination == "heuristic"


def test_bad_input_raises_input_error():
    assert issubclass(hnav.InputError, ValueError)
    with pytest.raises(hnav.InputError) as bad:
        hnav.tsp.solve(points=[(0, 0), (1, 1)], time_limit=-1)
    assert "time_limit_s" in str(bad.value)
    with pytest.raises(hnav.InputError) as nan:
        hnav.tsp.solve(matrix=[[0, math.nan], [1, 0]])
    assert nan.value.source == "matrix" and nan.value.line is None
    with pytest.raises(hnav.InputError):
        hnav.tsp.solve(points=np.zeros((3, 3)))
    with pytest.raises(hnav.InputError):
        hnav.tsp.solve(points=[(0, 0)], matrix=[[0]])
    with pytest.raises(hnav.InputError):
        hnav.tsp.solve(points=[(0, 0), (1, 0)], start=5)
    with pytest.raises(hnav.InputError):
        hnav.tsp.Options(method="fastest")


def test_malformed_tsplib_names_file_and_line(tmp_path):
    bad = tmp_path / "bad.tsp"
    bad.write_text("NAME: bad\nTYPE: TSP\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n1 0 0\n2 x 1\n")
    with pytest.raises(hnav.InputError) as error:
        hnav.tsp.solve(file=bad)
    assert error.value.file == str(bad)
    assert error.value.line == 7
