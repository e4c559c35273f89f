"""hnav.map: maps as numpy arrays, save/load round trips, coordinates, and errors naming the file."""

import numpy as np
import pytest

import hnav


def small_map():
    grid = np.zeros((20, 30), dtype=np.int8)
    grid[0, :] = grid[-1, :] = 100
    grid[:, 0] = grid[:, -1] = 100
    grid[5:8, 10:12] = -1
    return hnav.map.Map(grid, resolution=0.1, origin=(-1.0, 2.0))


def test_grid_is_a_shared_view_with_ros_rows():
    m = small_map()
    assert (m.width, m.height, m.resolution) == (30, 20, 0.1)
    assert m.grid.shape == (20, 30) and m.grid.dtype == np.int8
    m.grid[3, 4] = 100  # writes through to the map
    assert m.grid[3, 4] == 100
    info = m.to_dict()
    assert info["occupied"] == int((m.grid >= 50).sum())
    assert info["unknown"] == int((m.grid < 0).sum())
    assert info["free"] == m.width * m.height - info["occupied"] - info["unknown"]
    assert info["free_area_m2"] == pytest.approx(info["free"] * 0.01)


def test_cell_and_world_coordinates_are_inverse():
    m = small_map()
    x, y = m.cell_to_world(4, 3)
    assert (x, y) == pytest.approx((-1.0 + 0.45, 2.0 + 0.35))
    assert m.world_to_cell((x, y)) == (4, 3)
    assert m.world_to_cell((-5.0, 0.0)) is None


def test_save_and_load_round_trip(tmp_path):
    m = small_map()
    yaml = m.save(tmp_path / "small.yaml")
    loaded = hnav.map.load(yaml)
    assert np.array_equal(loaded.grid, m.grid)
    assert loaded.origin == pytest.approx(m.origin)
    assert loaded.resolution == pytest.approx(0.1)


def test_intel_map_matches_the_cli(data_file, cli):
    intel = data_file("maps/intel.yaml")
    m = hnav.map.load(intel)
    printed = cli("map", "info", intel, "--json")
    for key, value in m.to_dict().items():
        assert printed[key] == pytest.approx(value), key


def test_bad_maps_raise_input_error(tmp_path):
    with pytest.raises(hnav.InputError) as missing:
        hnav.map.load(tmp_path / "none.yaml")
    assert missing.value.file == str(tmp_path / "none.yaml")
    bad = tmp_path / "bad.yaml"
    bad.write_text("image: bad.pgm\nresolution: -1\norigin: [0, 0, 0]\n")
    with pytest.raises(ValueError) as negative:
        hnav.map.load(bad)
    assert "resolution" in str(negative.value)
    with pytest.raises(hnav.InputError):
        hnav.map.Map(np.zeros((4, 4)), resolution=0)
    with pytest.raises(hnav.InputError):
        hnav.map.Map(np.zeros(4))
