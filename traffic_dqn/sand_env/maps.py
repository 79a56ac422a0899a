"""Sand maps: the built-in maps of the original program and the files a map can be read from.

Coordinates
    A map is a ``numpy.uint8`` array ``sand`` of shape ``(width, height)`` (800 x 600 by default,
    one cell per pixel of the original window), indexed ``sand[x, y]`` with ``y`` growing **up**
    (origin bottom-left, as in Kivy). 1 = sand (slows the car), 0 = road. Images store rows from
    the top down, so reading and writing a PNG flips ``y``.

Painting
    With the original's 20-cell brush, stamped along every stroke without gaps (:mod:`.painting`,
    whose :data:`BRUSH`, :func:`stamp` and :func:`stamp_stroke` this module names too).

Map sources accepted by :func:`load_map`
    * a built-in name, one of :data:`BUILTIN_MAPS`: ``task1`` (empty), ``task2`` (S-shaped
      corridor), ``task3`` (open field with seven wall strokes), ``complex`` (winding corridors).
      They are stroke sources under ``maps/`` next to this module, traced from the paper's
      screenshots (no map data of the original exists).
    * ``random:<index>`` -- generated map number ``index`` (:mod:`.random_maps`).
    * ``.toml`` -- a stroke source, small and hand-editable::

          width = 800          # the size the points are given in (default 800 x 600); a map of
          height = 600         # another size gets the points scaled, the brush unscaled
          brush = 20           # default brush side for every stroke, in cells (default 20)
          [[stroke]]
          points = [[0, 420], [60, 410], [150, 350]]   # map coordinates, y up; may leave the map
          brush = 24           # optional, this stroke only

      The only keys are ``width``, ``height``, ``brush`` and ``stroke``; a stroke has only
      ``points`` and ``brush``.
    * ``.png`` -- exactly ``width`` x ``height`` pixels (any size with ``width = height =
      None``, as the sand env reads a map file: a SUMO network's map is larger). A pixel is
      **road** if it is fully transparent or every one of its R, G and B channels is below 64
      (black-ish); anything else is sand. :func:`save_map` writes sand as green (64, 255, 64),
      the colour of the original's strokes, and road as black, so that save -> load gives back
      the same array.
    * ``.npy`` -- a 2-D array of shape ``(width, height)`` (indexed ``[x, y]``, y up) holding only
      the values 0 and 1, of bool, integer or float dtype (the original program's own ``sand``
      is float64).
    * a ``numpy.ndarray`` (the Python API: ``gym.make("traffic_dqn/Sand-v0", map=array)``),
      checked exactly as a ``.npy`` file.

Every problem with a map source raises :class:`MapError`, whose message names the file, what is
wrong and how to fix it.
"""

from __future__ import annotations

import math
import os
from pathlib import Path

import numpy as np
from PIL import Image

from traffic_dqn.config import read_toml
from traffic_dqn.errors import TrafficDqnError
from traffic_dqn.io import atomic_path
from traffic_dqn.sand_env.painting import BRUSH, DEFAULT_HEIGHT, DEFAULT_WIDTH, stamp, stamp_stroke
from traffic_dqn.sand_env.random_maps import PREFIX as RANDOM_PREFIX
from traffic_dqn.sand_env.random_maps import random_map

__all__ = [
    "BRUSH",
    "BUILTIN_MAPS",
    "MapError",
    "builtin_map",
    "load_map",
    "save_map",
    "stamp",
    "stamp_stroke",
]


class MapError(TrafficDqnError, ValueError):
    """A map source that cannot be used; the message names the file, the problem and the fix."""


BUILTIN_MAPS: tuple[str, ...] = ("task1", "task2", "task3", "complex")
BUILTIN_DIR = Path(__file__).parent / "maps"

ROAD_MAX_CHANNEL = 64
"""A PNG pixel whose R, G and B are all below this (or whose alpha is 0) is road."""
SAND_RGB = (64, 255, 64)
ROAD_RGB = (0, 0, 0)

MAP_SUFFIXES = (".png", ".npy", ".toml")
ARRAY_SOURCE = "the map array"
"""How messages name a map given as a numpy array (it has no file name)."""
SOURCE_KEYS = ("width", "height", "brush", "stroke")
STROKE_KEYS = ("points", "brush")


def builtin_map(name: str, width: int = DEFAULT_WIDTH, height: int = DEFAULT_HEIGHT) -> np.ndarray:
    """Render the built-in map ``name`` (one of :data:`BUILTIN_MAPS`) at ``width`` x ``height``."""
    if name not in BUILTIN_MAPS:
        raise MapError(
            f"unknown built-in map {name!r}; the built-in maps are {', '.join(BUILTIN_MAPS)}"
        )
    return _load_stroke_source(BUILTIN_DIR / f"{name}.toml", width, height)


def load_map(
    spec: str | os.PathLike[str] | np.ndarray,
    width: int | None = DEFAULT_WIDTH,
    height: int | None = DEFAULT_HEIGHT,
) -> np.ndarray:
    """Load a map from a built-in name, a ``.png``, ``.npy`` or stroke-source ``.toml`` file, or
    a numpy array.

    Returns a new ``uint8`` array of shape ``(width, height)``; raises :class:`MapError` for any
    unusable source. ``width = height = None`` takes a ``.png`` or ``.npy`` file (or an array)
    at its own size (a stroke source or a built-in map is then drawn at 800 x 600).
    """
    if (width is None) != (height is None):
        raise ValueError("give both width and height, or neither (None: the source's own size)")
    if isinstance(spec, np.ndarray):
        return _checked_sand(spec, ARRAY_SOURCE, width, height)
    if not isinstance(spec, str | os.PathLike):
        raise MapError(
            f"map {spec!r} ({type(spec).__name__}) is not a map source; give a built-in map name "
            f"({', '.join(BUILTIN_MAPS)}), the path of a {', '.join(MAP_SUFFIXES)} file, or a "
            "2-D numpy array of 0 (road) and 1 (sand) indexed [x, y]"
        )
    if isinstance(spec, str) and spec in BUILTIN_MAPS:
        return builtin_map(spec, width or DEFAULT_WIDTH, height or DEFAULT_HEIGHT)
    index = parse_random_source(spec)
    if index is not None:
        return random_map(index, width or DEFAULT_WIDTH, height or DEFAULT_HEIGHT)
    path = Path(spec)
    suffix = path.suffix.lower()
    if suffix not in MAP_SUFFIXES:
        raise MapError(
            f"{path}: not a map source; give a built-in map name ({', '.join(BUILTIN_MAPS)}) "
            f"or a file ending in {', '.join(MAP_SUFFIXES)}"
        )
    if not path.is_file():
        raise MapError(f"{path}: map file not found; check the path")
    if suffix == ".png":
        return _load_png(path, width, height)
    if suffix == ".npy":
        return _load_npy(path, width, height)
    return _load_stroke_source(path, width or DEFAULT_WIDTH, height or DEFAULT_HEIGHT)


def parse_random_source(spec: object) -> int | None:
    """The index in a ``"random:<index>"`` map source, ``None`` for any other source."""
    if not isinstance(spec, str) or not spec.startswith(RANDOM_PREFIX):
        return None
    digits = spec[len(RANDOM_PREFIX):]
    if not digits.isdigit():
        raise MapError(f"{spec!r}: a generated map is named 'random:<index>' with a whole number "
                       f"index >= 0, e.g. 'random:17' (or 'random' for a new map each episode)")
    return int(digits)


def save_map(sand: np.ndarray, path: str | os.PathLike[str]) -> Path:
    """Write ``sand`` to ``path`` as ``.png`` or ``.npy`` (by suffix) and return the path.

    Missing folders are created. The array goes to a temporary file in the same folder that is
    then moved into place, so a reader never sees half a file and an invalid array never
    replaces an existing good one.
    """
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix not in (".png", ".npy"):
        raise MapError(f"{path}: cannot save a map as {suffix or 'no suffix'!r}; use .png or .npy")
    _check_sand_values(np.asarray(sand), path, expected_shape=None)
    sand = np.asarray(sand).astype(np.uint8)
    try:
        with atomic_path(path) as temp:
            if suffix == ".png":
                _sand_to_image(sand).save(temp, format="PNG")
            else:
                np.save(temp, sand, allow_pickle=False)
    except OSError as error:
        raise MapError(
            f"{path}: cannot write the map ({error}); check that the folder is writable"
        ) from None
    return path


def _load_png(path: Path, width: int | None, height: int | None) -> np.ndarray:
    try:
        with Image.open(path) as image:
            image.load()
            rgba = np.asarray(image.convert("RGBA"))
    except (OSError, ValueError, SyntaxError, Image.DecompressionBombError) as error:
        raise MapError(f"{path}: not a readable PNG image ({error}); re-export it as PNG") from None
    rows, columns = rgba.shape[:2]
    if width is not None and (columns, rows) != (width, height):
        raise MapError(
            f"{path}: image is {columns} x {rows} pixels, expected {width} x {height} "
            "(one pixel per map cell); resize or crop it to the map size"
        )
    road = (rgba[..., :3].max(axis=2) < ROAD_MAX_CHANNEL) | (rgba[..., 3] == 0)
    # Image row 0 is the top (y = height - 1): flip rows, then make x the first index.
    return np.ascontiguousarray((~road)[::-1].T, dtype=np.uint8)


def _sand_to_image(sand: np.ndarray) -> Image.Image:
    rgb = np.where(sand.T[::-1, :, None] == 1, SAND_RGB, ROAD_RGB).astype(np.uint8)
    return Image.fromarray(rgb)


def _load_npy(path: Path, width: int | None, height: int | None) -> np.ndarray:
    try:
        array = np.load(path, allow_pickle=False)
    except (OSError, ValueError, EOFError) as error:
        raise MapError(
            f"{path}: not a readable .npy array ({error}); write it with numpy.save"
        ) from None
    return _checked_sand(array, path, width, height)


def _checked_sand(
    array: np.ndarray, source: Path | str, width: int | None, height: int | None
) -> np.ndarray:
    expected = None if width is None else (width, height)
    _check_sand_values(array, source, expected_shape=expected)
    return array.astype(np.uint8)


def _check_sand_values(
    array: np.ndarray, path: Path | str, expected_shape: tuple[int, int] | None
) -> None:
    """Raise MapError unless ``array`` is a 2-D 0/1 array of bool, integer or float dtype (and
    shape)."""
    if array.ndim != 2:
        raise MapError(
            f"{path}: map array has {array.ndim} dimensions, shape {array.shape}; "
            "a map is 2-D, indexed [x, y]"
        )
    if expected_shape is not None and array.shape != expected_shape:
        hint = (
            " (it looks transposed: index it [x, y], not [row, column])"
            if array.shape == expected_shape[::-1]
            else ""
        )
        raise MapError(
            f"{path}: map array has shape {array.shape}, expected (width, height) = "
            f"{expected_shape}{hint}"
        )
    if array.dtype.kind not in "biuf":
        raise MapError(
            f"{path}: map array has dtype {array.dtype}; use bool or an integer dtype (uint8)"
        )
    if array.size and not np.isin(array, (0, 1)).all():  # NaN is neither
        unexpected = np.unique(array[~np.isin(array, (0, 1))])[:5].tolist()
        dtype = " (a float array may hold only 0.0 and 1.0)" if array.dtype.kind == "f" else ""
        raise MapError(
            f"{path}: map array holds values other than 0 and 1 (for example {unexpected})"
            f"{dtype}; use 1 for sand and 0 for road"
        )


def _load_stroke_source(path: Path, width: int, height: int) -> np.ndarray:
    source = read_toml(path, "map stroke source", MapError)

    _check_keys(source, SOURCE_KEYS, path, "the file")
    source_width = _positive_int(source, "width", DEFAULT_WIDTH, path, "the file")
    source_height = _positive_int(source, "height", DEFAULT_HEIGHT, path, "the file")
    default_brush = _positive_int(source, "brush", BRUSH, path, "the file")
    strokes = source.get("stroke", [])
    if not isinstance(strokes, list) or not all(isinstance(s, dict) for s in strokes):
        raise MapError(f"{path}: 'stroke' must be a list of [[stroke]] tables")

    sand = np.zeros((width, height), dtype=np.uint8)
    scale = np.array([width / source_width, height / source_height])
    for number, stroke in enumerate(strokes, start=1):
        where = f"stroke {number}"
        _check_keys(stroke, STROKE_KEYS, path, where)
        points = _stroke_points(stroke, path, where)
        brush = _positive_int(stroke, "brush", default_brush, path, where)
        stamp_stroke(sand, points * scale, brush)
    return sand


def _check_keys(table: dict, valid: tuple[str, ...], path: Path, where: str) -> None:
    unknown = sorted(set(table) - set(valid))
    if unknown:
        raise MapError(
            f"{path}: unknown key(s) {', '.join(map(repr, unknown))} in {where}; "
            f"the valid keys are {', '.join(valid)}"
        )


def _positive_int(table: dict, key: str, default: int, path: Path, where: str) -> int:
    value = table.get(key, default)
    # bool is an int subclass; 'brush = true' is a mistake, not 1.
    if isinstance(value, bool) or not isinstance(value, int) or value < 1:
        raise MapError(f"{path}: {key!r} in {where} must be a positive whole number, got {value!r}")
    return value


def _stroke_points(stroke: dict, path: Path, where: str) -> np.ndarray:
    points = stroke.get("points")
    if points is None:
        raise MapError(f"{path}: {where} has no 'points'; give points = [[x, y], ...]")
    valid = isinstance(points, list) and len(points) > 0 and all(map(_is_point, points))
    if not valid:
        raise MapError(
            f"{path}: 'points' in {where} must be a non-empty list of [x, y] number pairs, "
            f"e.g. points = [[0, 420], [60, 410]]"
        )
    return np.array(points, dtype=float)


def _is_point(point: object) -> bool:
    return (
        isinstance(point, list)
        and len(point) == 2
        # bool is an int subclass, and TOML allows inf and nan.
        and all(
            isinstance(c, int | float) and not isinstance(c, bool) and math.isfinite(c)
            for c in point
        )
    )
