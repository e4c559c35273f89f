"""hnav.explore: runs that match the CLI on the same files, both strategies, the benchmark, graphs and errors."""

import numpy as np
import pytest

import hnav


@pytest.fixture(scope="module")
def building(tmp_path_factory):
    """Map 1 of Fig. 3.4 (seed 3) at 0.1 m, in memory and written to files, and a seeded start."""
    plan, graph = hnav.explore.artificial_map(1, seed=3, resolution=0.1)
    directory = tmp_path_factory.mktemp("building")
    map_yaml = plan.save(directory / "map1.yaml")
    graph_yaml = directory / "map1.graph.yaml"
    graph.save(graph_yaml)
    start = tuple(hnav.explore.random_starts(plan, graph, count=1, seed=1)[0])
    return plan, graph, map_yaml, graph_yaml, start


@pytest.fixture(scope="module")
def runs(building):
    """One run of each strategy on the in-memory building (shared by the tests below)."""
    plan, graph, _, _, start = building
    return {strategy: hnav.explore.run(plan, graph, start, strategy=strategy, seed=1) for strategy in ("tsp", "greedy")}


def test_run_matches_the_cli_on_the_same_files(building, cli):
    _, _, map_yaml, graph_yaml, start = building
    ours = hnav.explore.run(map_yaml, graph_yaml, start, strategy="tsp", seed=1)  # the CLI's inputs: the files
    printed = cli("explore", "run", "--map", map_yaml, "--graph", graph_yaml, "--start", f"{start[0]!r},{start[1]!r}",
                  "--strategy", "tsp", "--seed", 1, "--json")
    assert ours.success and printed["success"]
    assert ours.travelled_m == pytest.approx(printed["travelled_m"], rel=1e-12)
    assert ours.decisions == printed["decisions"]
    assert ours.explored_fraction == pytest.approx(printed["explored_fraction"], rel=1e-12)
    result = ours.to_dict()
    assert result["travelled_m"] == ours.travelled_m and result["start"] == pytest.approx(list(start))


def test_strategies_explore_everything_and_the_trajectory_adds_up(building, runs):
    plan, graph, _, _, start = building
    for strategy, run in runs.items():
        assert run.strategy == strategy and run.success and run.termination == "no_frontiers"
        assert run.explored_fraction >= 0.99
        # The trajectory lists the cells driven through; the robot drives the straight lines between the
        # string-pulled path's corners, which 8-connected cell steps exceed by at most 1 / cos(22.5°) - 1.
        steps = np.linalg.norm(np.diff(run.trajectory, axis=0), axis=1).sum()
        assert run.travelled_m - 1e-6 <= steps <= run.travelled_m / np.cos(np.pi / 8) + 1e-6
        assert run.trajectory[0] == pytest.approx(start)
        assert run.trajectory[-1] == pytest.approx(start, abs=0.2)  # returned to the start
        assert run.progress[-1, 0] == pytest.approx(run.travelled_m, rel=0.05)
        assert run.final_map.grid.shape == plan.grid.shape
    tour = runs["tsp"].tour
    assert len(runs["greedy"].tour) == 0 and tour[0] == tour[-1] and set(tour.tolist()) == set(range(graph.num_nodes))


def test_options_change_the_run(building, runs):
    plan, graph, _, _, start = building
    options = hnav.explore.SimulatorOptions(return_to_start=False, speed_mps=1.0)
    assert options.to_dict()["speed_mps"] == 1.0 and options.beams == 360
    open_run = hnav.explore.run(plan, graph, start, options=options)
    closed_run = runs["tsp"]
    assert open_run.success and open_run.travelled_m < closed_run.travelled_m
    assert open_run.simulated_s < closed_run.simulated_s
    tour_options = hnav.explore.TourOptions(alpha4=0.0, tour_direction="nearer-first")
    assert tour_options.to_dict()["tour_direction"] == "nearer-first"
    assert hnav.explore.run(plan, graph, start, tour_options=tour_options).success
    defaults = hnav.explore.TourOptions().to_dict()  # the library's defaults, not copies of them
    assert defaults["map_metric_band_m"] == 3.0 and defaults["correction_batch_s"] == 60.0
    assert defaults["greedy_fallback_ratio"] == 3.0 and defaults["release_blocked_target"] is True
    assert defaults["declared_noise_m"] == 0.0 and defaults["replan_margin_per_noise"] == 0.05
    assert defaults["wall_side_radius_m"] == 0.0
    with pytest.raises(hnav.InputError):
        hnav.explore.run(plan, graph, start, tour_options=hnav.explore.TourOptions(greedy_fallback_ratio=0.5))


def test_bench_statistics_are_those_of_its_runs(building):
    plan, graph, _, _, _ = building
    summary = hnav.explore.bench(plan, graph, starts=2, seed=4)
    rows = summary.travelled_m
    assert rows.shape == (2, 2) and summary.starts.shape == (2, 2)
    assert summary.mean_greedy_m == pytest.approx(rows[:, 0].mean())
    assert summary.mean_tsp_m == pytest.approx(rows[:, 1].mean())
    assert summary.gain_percent == pytest.approx(100 * (rows[:, 0] - rows[:, 1]).mean() / rows[:, 0].mean())
    assert summary.failures == 0 and summary.explored_fraction_min >= 0.99
    assert summary.to_dict()["failures"] == 0


def test_graphs_are_built_and_checked():
    g = hnav.explore.Graph()
    assert g.add_node(10, (1.0, 2.0)) == 0
    assert g.add_node(11, (4.0, 6.0), label="skip", name="store") == 1
    g.add_edge(0, 1)
    assert g.edges.tolist() == [[0, 1, 5.0]]
    assert g.ids.tolist() == [10, 11] and g.labels == ["explore", "skip"]
    with pytest.raises(hnav.InputError):
        g.add_edge(0, 7)
    with pytest.raises(hnav.InputError):
        g.add_node(10, (0.0, 0.0))  # duplicate id
    with pytest.raises(hnav.InputError):
        g.add_node(12, (0.0, 0.0), label="maybe")


def test_bad_inputs_name_their_source_and_line(building, tmp_path):
    plan, graph, map_yaml, _, start = building
    bad = tmp_path / "bad.graph.yaml"
    bad.write_text("nodes:\n  - {id: 1, x: 1.0, y: 1.0}\n  - {id: 2, x: oops, y: 1.0}\nedges: []\n")
    with pytest.raises(hnav.InputError) as error:
        hnav.explore.load_graph(bad)
    assert error.value.file == str(bad) and error.value.line == 3
    with pytest.raises(hnav.InputError):
        hnav.explore.run(plan, graph, start, strategy="random")
    with pytest.raises(hnav.InputError):
        hnav.explore.run(plan, graph, (-100.0, -100.0))
    with pytest.raises(hnav.InputError) as option:
        hnav.explore.run(plan, graph, start, options=hnav.explore.SimulatorOptions(speed_mps=-1))
    assert "speed" in str(option.value)
