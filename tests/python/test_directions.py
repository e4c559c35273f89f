"""hnav.directions: walking routes and descriptions on a real OSM extract, compared with the CLI."""

import numpy as np
import pytest

import hnav

FROM, TO = (52.5135, 13.3480), (52.5153, 13.3524)


@pytest.fixture(scope="module")
def berlin_path():
    from conftest import _data_dir

    path = _data_dir() / "osm" / "berlin-siegessaeule.osm.gz"
    if not path.exists():
        pytest.skip("skipped: osm/berlin-siegessaeule.osm.gz not found")
    return path


@pytest.fixture(scope="module")
def berlin(berlin_path):
    return hnav.directions.WalkingMap(berlin_path)


def test_map_and_route_geometry(berlin):
    info = berlin.to_dict()
    assert info["graph_nodes"] == len(berlin.nodes) > 50 and info["landmarks"] == berlin.num_landmarks
    route = berlin.route(FROM, TO)
    line = route.polyline
    along = np.linalg.norm(np.diff(line, axis=0), axis=1).sum()
    assert route.length_m == pytest.approx(along, rel=1e-6)
    assert route.length_m >= np.linalg.norm(line[-1] - line[0]) - 1e-9
    assert route.decision_points >= 2 and route.start_snap_m < 200 and route.goal_snap_m < 200
    assert route.geojson()["type"] == "FeatureCollection"
    assert berlin.route("52.5135,13.3480", "52.5153,13.3524").length_m == route.length_m


def test_route_and_descriptions_match_the_cli(berlin, berlin_path, cli):
    route = berlin.route(FROM, TO)
    where = ["--map", berlin_path, "--from", "52.5135,13.3480", "--to", "52.5153,13.3524"]
    printed = cli("directions", "route", *where, "--json", "--quiet")
    ours = route.to_dict()
    for key in ("length_m", "decision_points", "start_snap_m", "goal_snap_m", "landmarks_near"):
        assert ours[key] == pytest.approx(printed[key]), key
    assert ours["mdp"]["actions"] == printed["mdp"]["actions"]
    for model, seed in (("turn-by-turn", 1), ("landmark", 5)):
        description = berlin.describe(route, model=model, seed=seed)
        text = cli("directions", "describe", *where, "--style", model, "--seed", seed, "--json", "--quiet")
        ours = description.to_dict()
        assert ours["text"] == text["text"] and ours["log_likelihood"] == pytest.approx(text["log_likelihood"])
        assert [i["action"] for i in ours["instructions"]] == [i["action"] for i in text["instructions"]]
        assert description.sentences and description.text.startswith(description.sentences[0])


def test_descriptions_are_seeded(berlin):
    route = berlin.route(FROM, TO)
    first = berlin.describe(route, model="landmark", seed=3)
    assert first.text == berlin.describe(route, model="landmark", seed=3).text
    best = berlin.describe(route, model="landmark", most_likely=True)
    assert best.log_likelihood >= first.log_likelihood - 1e-9
    assert len(first.actions) >= 1 and first.model


def test_bad_input_raises_input_error(berlin, tmp_path):
    with pytest.raises(hnav.InputError):
        berlin.route((95.0, 13.35), TO)
    with pytest.raises(hnav.InputError):
        berlin.route((52.60, 13.35), TO)  # far outside the extract
    with pytest.raises(hnav.InputError) as missing:
        berlin.describe(berlin.route(FROM, TO), model=str(tmp_path / "none.json"))
    assert missing.value.file == str(tmp_path / "none.json")
    broken = tmp_path / "broken.osm"
    broken.write_text("<osm><node id='1'")
    with pytest.raises(hnav.InputError):
        hnav.directions.WalkingMap(broken)
