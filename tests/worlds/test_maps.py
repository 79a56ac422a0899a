"""Tests for traffic_dqn.sand_env.maps: built-in maps, stamping, map files and their errors."""


import gymnasium as gym
import numpy as np
import pytest
from PIL import Image

import traffic_dqn  # noqa: F401 - registers the envs
from tests.helpers import road_component
from traffic_dqn.sand_env.maps import (
    BRUSH,
    BUILTIN_MAPS,
    MapError,
    builtin_map,
    load_map,
    save_map,
    stamp,
    stamp_stroke,
)

WIDTH, HEIGHT = 800, 600
CENTRE = (400, 300)
GOAL_A = (10, HEIGHT - 10)
GOAL_B = (WIDTH - 10, 10)


def distance_to_sand(sand, point):
    xs, ys = np.nonzero(sand)
    return np.hypot(xs - point[0], ys - point[1]).min()


def write_toml(path, text):
    path.write_text(text, encoding="utf-8")
    return path


# --- built-in maps ---------------------------------------------------------------------------


@pytest.mark.parametrize("name", BUILTIN_MAPS)
def test_builtin_map_shape_dtype_and_values(name):
    sand = builtin_map(name)
    assert sand.shape == (WIDTH, HEIGHT)
    assert sand.dtype == np.uint8
    assert set(np.unique(sand).tolist()) <= {0, 1}


@pytest.mark.parametrize("name", BUILTIN_MAPS)
def test_builtin_map_is_a_fresh_array(name):
    first = load_map(name)
    first[:] = 1
    assert load_map(name).sum() < first.sum()


def test_task1_is_all_road():
    assert load_map("task1").sum() == 0


@pytest.mark.parametrize("name", ["task2", "task3", "complex"])
def test_walled_maps_have_sand_but_open_goals(name):
    sand = load_map(name)
    assert 0.02 < sand.mean() < 0.25
    # The screenshots keep both goal corners clear; the goal flips within 100 cells of it.
    # (task2's lower bank meets the bottom border about 45 cells from B.)
    assert distance_to_sand(sand, GOAL_A) > 90
    assert distance_to_sand(sand, GOAL_B) > 40


@pytest.mark.parametrize("name", ["task1", "task3", "complex"])
def test_centre_start_is_road(name):
    assert load_map(name)[CENTRE] == 0


def test_task2_start_lies_on_the_upper_bank_as_in_the_screenshot():
    # task2_game.png's upper-right stroke passes within 5 pixels of the window centre, so the
    # original car started on sand there; the rebuilt map keeps that.
    sand = load_map("task2")
    assert sand[CENTRE] == 1
    assert distance_to_sand(1 - sand, CENTRE) < 15


def test_task2_corridor_leads_from_a_to_b_and_is_closed():
    corridor = road_component(load_map("task2"), GOAL_A)
    assert corridor[GOAL_B]
    # The banks run border to border: the bottom-left and top-right fields are cut off.
    assert not corridor[100, 100]
    assert not corridor[700, 500]


@pytest.mark.parametrize("name", ["task3", "complex"])
def test_goals_are_connected_by_road(name):
    assert road_component(load_map(name), GOAL_A)[GOAL_B]


def test_builtin_map_scales_to_another_size():
    small = builtin_map("task2", width=400, height=300)
    assert small.shape == (400, 300)
    assert road_component(small, (5, 295))[395, 5]


def test_unknown_builtin_lists_the_builtin_maps():
    with pytest.raises(MapError) as caught:
        builtin_map("task4")
    for name in BUILTIN_MAPS:
        assert name in str(caught.value)


def test_map_error_is_a_value_error():
    assert issubclass(MapError, ValueError)


# --- stamping --------------------------------------------------------------------------------


def test_stamp_is_a_brush_square_centred_on_the_cell():
    sand = np.zeros((100, 100), dtype=np.uint8)
    stamp(sand, 50, 40)
    xs, ys = np.nonzero(sand)
    # The original's sand[x - 10 : x + 10, y - 10 : y + 10].
    assert (xs.min(), xs.max(), ys.min(), ys.max()) == (40, 59, 30, 49)
    assert sand.sum() == BRUSH * BRUSH


def test_stamp_with_brush_one_sets_one_cell_and_value_zero_erases():
    sand = np.zeros((10, 10), dtype=np.uint8)
    stamp(sand, 3, 7, brush=1)
    assert sand.sum() == 1 and sand[3, 7] == 1
    stamp(sand, 3, 7, brush=1, value=0)
    assert sand.sum() == 0


@pytest.mark.parametrize(
    ("x", "y", "cells"),
    [
        (0, 0, 10 * 10),  # bottom-left corner: the original stamped nothing within 10 cells
        (5, 50, 15 * 20),  # near the left border
        (50, 3, 20 * 13),  # near the bottom border
        (99, 99, 11 * 11),  # top-right corner: the square reaches 9 cells right and up
        (-5, 50, 5 * 20),  # centre off the map, brush still reaches in
        (-30, 50, 0),  # entirely off the map
    ],
)
def test_stamp_is_clipped_at_every_border(x, y, cells):
    sand = np.zeros((100, 100), dtype=np.uint8)
    stamp(sand, x, y)
    assert sand.sum() == cells


def test_fast_stroke_leaves_no_gaps():
    sand = np.zeros((WIDTH, HEIGHT), dtype=np.uint8)
    # Two points 700 cells apart: the original would have stamped twice.
    stamp_stroke(sand, [(50, 50), (750, 550)])
    t = np.linspace(0, 1, 5000)
    xs = (50 + t * 700).astype(int)
    ys = (50 + t * 500).astype(int)
    assert sand[xs, ys].all()
    assert sand[xs, ys + 8].all()  # and the brush's width around it


def test_stroke_along_the_border_covers_it():
    sand = np.zeros((200, 100), dtype=np.uint8)
    stamp_stroke(sand, [(0, 0), (199, 0), (199, 99)])
    assert sand[:, :10].all()
    assert sand[190:, :].all()


def test_stroke_of_one_point_is_one_stamp():
    stroke = np.zeros((60, 60), dtype=np.uint8)
    single = np.zeros((60, 60), dtype=np.uint8)
    stamp_stroke(stroke, [(30, 30)])
    stamp(single, 30, 30)
    assert np.array_equal(stroke, single)


# --- file round trips ------------------------------------------------------------------------


@pytest.fixture
def random_sand():
    return (np.random.default_rng(0).random((WIDTH, HEIGHT)) < 0.3).astype(np.uint8)


@pytest.mark.parametrize("suffix", [".png", ".npy"])
def test_save_then_load_round_trips_exactly(tmp_path, random_sand, suffix):
    path = save_map(random_sand, tmp_path / f"map{suffix}")
    assert path == tmp_path / f"map{suffix}"
    loaded = load_map(path)
    assert loaded.dtype == np.uint8
    assert np.array_equal(loaded, random_sand)
    assert sorted(p.name for p in tmp_path.iterdir()) == [f"map{suffix}"]


def test_save_accepts_bool_arrays(tmp_path):
    sand = np.zeros((30, 20), dtype=bool)
    sand[3, 4] = True
    loaded = load_map(save_map(sand, tmp_path / "map.npy"), width=30, height=20)
    assert loaded.dtype == np.uint8 and loaded[3, 4] == 1 and loaded.sum() == 1


def test_png_puts_y_up(tmp_path):
    sand = np.zeros((30, 20), dtype=np.uint8)
    sand[2, 0] = 1  # bottom row of the map
    save_map(sand, tmp_path / "map.png")
    pixels = np.asarray(Image.open(tmp_path / "map.png").convert("RGB"))
    assert pixels.shape == (20, 30, 3)
    assert pixels[19, 2].max() >= 64  # last image row, column x
    assert pixels.max(axis=2).astype(bool).sum() == 1


def test_png_reading_rule(tmp_path):
    rgba = np.zeros((1, 6, 4), dtype=np.uint8)
    rgba[0] = [
        (63, 63, 63, 255),  # black-ish: road
        (64, 0, 0, 255),  # one channel at 64: sand
        (255, 255, 255, 0),  # fully transparent: road
        (255, 255, 255, 255),  # white: sand
        (64, 255, 64, 255),  # the screenshots' green: sand
        (0, 0, 0, 255),  # black: road
    ]
    Image.fromarray(rgba).save(tmp_path / "map.png")
    assert load_map(tmp_path / "map.png", width=6, height=1)[:, 0].tolist() == [0, 1, 0, 1, 1, 0]


def test_grey_png_reads_too(tmp_path):
    grey = np.zeros((20, 30), dtype=np.uint8)
    grey[0, 0] = 255  # top-left pixel
    Image.fromarray(grey).save(tmp_path / "map.png")
    sand = load_map(tmp_path / "map.png", width=30, height=20)
    assert sand[0, 19] == 1 and sand.sum() == 1


def test_stroke_source_file(tmp_path):
    path = write_toml(
        tmp_path / "walls.toml",
        "width = 100\nheight = 50\nbrush = 4\n"
        "[[stroke]]\npoints = [[10, 10], [89, 10]]\n"
        "[[stroke]]\npoints = [[50.5, 40]]\nbrush = 1\n",
    )
    sand = load_map(path, width=100, height=50)
    # Brush 4 covers x - 2 .. x + 1: columns 8 .. 90, rows 8 .. 11; brush 1 sets cell (50, 40).
    assert sand[8:91, 8:12].all() and sand[50, 40] == 1
    assert sand.sum() == 83 * 4 + 1
    # At twice the size the points scale, the brush does not: columns 18 .. 179.
    assert load_map(path, width=200, height=100).sum() == 162 * 4 + 1


def test_builtin_name_does_not_need_a_file(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert load_map("task3").sum() > 0


# --- bad input -------------------------------------------------------------------------------


def assert_map_error(path, *fragments, **load_kwargs):
    with pytest.raises(MapError) as caught:
        load_map(path, **load_kwargs)
    message = str(caught.value)
    assert path.name in message
    for fragment in fragments:
        assert fragment in message
    return message


def test_missing_file(tmp_path):
    assert_map_error(tmp_path / "nothing.png", "not found")


def test_unknown_suffix_names_the_accepted_sources(tmp_path):
    path = tmp_path / "map.jpg"
    path.write_bytes(b"x")
    assert_map_error(path, ".png", ".npy", ".toml", "task2")


def test_corrupt_png(tmp_path):
    path = tmp_path / "broken.png"
    path.write_bytes(b"\x89PNG\r\n\x1a\n this is not an image")
    assert_map_error(path, "PNG")


def test_png_of_the_wrong_size_says_both_sizes(tmp_path):
    path = tmp_path / "small.png"
    Image.new("RGB", (640, 480)).save(path)
    assert_map_error(path, "640 x 480", "800 x 600")


def test_corrupt_npy(tmp_path):
    path = tmp_path / "broken.npy"
    path.write_bytes(b"not numpy at all")
    assert_map_error(path, ".npy")


@pytest.mark.parametrize(
    ("array", "fragment"),
    [
        (np.zeros((800, 600, 3), dtype=np.uint8), "3 dimensions"),
        (np.zeros((600, 800), dtype=np.uint8), "transposed"),
        (np.zeros((10, 10), dtype=np.uint8), "(10, 10)"),
        (np.full((800, 600), 0.5, dtype=np.float32), "0.0 and 1.0"),
        (np.zeros((800, 600), dtype=np.complex64), "complex64"),
        (np.full((800, 600), 2, dtype=np.uint8), "0 and 1"),
    ],
)
def test_bad_npy_arrays(tmp_path, array, fragment):
    path = tmp_path / "bad.npy"
    np.save(path, array)
    assert_map_error(path, fragment)


def test_float_npy_of_zeros_and_ones_loads(tmp_path):
    """The original program's own ``sand`` is a float64 array of 0.0 and 1.0."""
    sand = np.zeros((800, 600))
    sand[100:120, 200:220] = 1.0
    np.save(tmp_path / "original.npy", sand)
    loaded = load_map(tmp_path / "original.npy")
    assert loaded.dtype == np.uint8 and loaded.sum() == 400 and loaded[110, 210] == 1


@pytest.mark.parametrize(
    ("values", "fragment"),
    [(np.nan, "nan"), (7, "[7]"), (-1, "[-1]"), (0.5, "0.0 and 1.0")],
)
def test_map_arrays_are_checked_as_npy_files(values, fragment):
    sand = np.zeros((800, 600), dtype=np.asarray(values).dtype)
    sand[5, 5] = values
    with pytest.raises(MapError, match="map array") as caught:
        gym.make("traffic_dqn/Sand-v0", map=sand)
    assert fragment in str(caught.value)


@pytest.mark.parametrize("source", [None, 3, 2.5, b"task1", [[0, 1], [1, 0]]])
def test_a_map_that_is_no_source_is_a_map_error(source):
    with pytest.raises(MapError, match="not a map source.*numpy array"):
        gym.make("traffic_dqn/Sand-v0", map=source)


def test_float_map_array_of_zeros_and_ones_drives():
    sand = np.zeros((200, 100))
    sand[:, :10] = 1.0
    env = gym.make("traffic_dqn/Sand-v0", map=sand)
    env.reset(seed=0)
    assert env.unwrapped.sand.dtype == np.uint8 and env.unwrapped.sand.sum() == 2000
    assert sand.sum() == 2000  # the caller's array is not changed


def test_pickled_npy_is_refused(tmp_path):
    path = tmp_path / "objects.npy"
    np.save(path, np.array([{"sand": 1}], dtype=object), allow_pickle=True)
    assert_map_error(path)


def test_toml_syntax_error(tmp_path):
    assert_map_error(write_toml(tmp_path / "bad.toml", "width = \n"), "TOML")


def test_unknown_toml_key_lists_the_valid_keys(tmp_path):
    path = write_toml(tmp_path / "bad.toml", "widht = 800\n")
    assert_map_error(path, "'widht'", "width, height, brush, stroke")


def test_unknown_stroke_key_lists_the_valid_keys(tmp_path):
    path = write_toml(tmp_path / "bad.toml", "[[stroke]]\npoints = [[0, 0]]\ncolour = 'green'\n")
    assert_map_error(path, "'colour'", "stroke 1", "points, brush")


@pytest.mark.parametrize(
    "stroke",
    [
        "brush = 20",  # no points
        "points = []",
        "points = [[1, 2, 3]]",
        "points = [[1, 'a']]",
        "points = [[1, true]]",
        "points = [[1, inf]]",
        "points = [1, 2]",
    ],
)
def test_bad_stroke_points(tmp_path, stroke):
    path = write_toml(tmp_path / "bad.toml", f"[[stroke]]\n{stroke}\n")
    assert_map_error(path, "points")


@pytest.mark.parametrize("setting", ["brush = 0", "brush = true", "brush = 2.5", "width = -1"])
def test_bad_sizes(tmp_path, setting):
    assert_map_error(write_toml(tmp_path / "bad.toml", f"{setting}\n"), "positive whole number")


def test_stroke_must_be_tables(tmp_path):
    assert_map_error(write_toml(tmp_path / "bad.toml", "stroke = [1, 2]\n"), "[[stroke]]")


def test_save_with_unknown_suffix(tmp_path):
    with pytest.raises(MapError, match=r"map\.bmp"):
        save_map(np.zeros((8, 6), dtype=np.uint8), tmp_path / "map.bmp")
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("suffix", [".png", ".npy"])
@pytest.mark.parametrize(
    "bad",
    [
        np.full((8, 6), 3, dtype=np.uint8),
        np.full((8, 6), 0.5),
        np.zeros(8, dtype=np.uint8),
    ],
)
def test_invalid_save_keeps_the_existing_file(tmp_path, suffix, bad):
    good = np.zeros((8, 6), dtype=np.uint8)
    good[1, 2] = 1
    path = save_map(good, tmp_path / f"map{suffix}")
    before = path.read_bytes()
    with pytest.raises(MapError, match=path.name):
        save_map(bad, path)
    assert path.read_bytes() == before
    assert [p.name for p in tmp_path.iterdir()] == [path.name]
