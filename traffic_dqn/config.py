"""Strict, frozen configuration objects.

Every component's settings are a frozen dataclass. :func:`from_dict` builds one from a plain mapping
(a TOML table, ``--set`` overrides, keyword arguments) and refuses what it does not know: an unknown
key is an error that lists the valid ones, so a typo never silently falls back to a default.
A field declared with :func:`ranged` states its valid range beside the key, and
:func:`check_ranges` (called by the dataclass's ``__post_init__``) refuses a value outside it;
no float is NaN or infinite. A range with no upper bound in what its value means still has a
``cap``, the most a machine can honour (:data:`MAX_TICKS` for tick counts).
:func:`read_toml` refuses files over :data:`MAX_TOML_BYTES` before parsing them, and files
nested deeper than :data:`MAX_TOML_DEPTH`.
A name that becomes a folder (a run's, a study's) is one path component of printable characters
(:func:`check_name`).
"""

from __future__ import annotations

import dataclasses
import difflib
import importlib.resources
import math
import tomllib
import types
import typing
from collections.abc import Mapping
from pathlib import Path
from typing import Any, TypeVar

from traffic_dqn.errors import TrafficDqnError

T = TypeVar("T")

#: the largest seed (numpy's legacy seeding, which every seeded library accepts, takes 32 bits)
MAX_SEED = 2**32 - 1
#: the most ticks of any count (a budget, an interval): 10^12, years of training at any speed
MAX_TICKS = 10**12
#: the most ticks one greedy drive covers, all its episodes together (it keeps a byte a tick)
MAX_DRIVE_TICKS = 10**8
#: the largest recipe or study file read (1 MiB: the shipped ones are under 10 KiB)
MAX_TOML_BYTES = 2**20
#: the deepest nesting of tables and lists in a recipe or study file (the shipped ones: 3)
MAX_TOML_DEPTH = 16
#: the longest name of a folder (most file systems' limit, in bytes of UTF-8)
MAX_NAME_BYTES = 255


class ConfigError(TrafficDqnError, ValueError):
    """A configuration value or key is wrong; the message names it and says what is valid."""


def check_name(name: str, what: str) -> str:
    """``name`` if it can name one folder: one path component (not ``.``, ``..`` or empty, no
    ``/`` or ``\\``) of printable characters, at most :data:`MAX_NAME_BYTES` bytes; else a
    ConfigError saying so (``what``: e.g. ``"--name"``, ``"study name"``)."""
    problem = (
        "it is empty" if not name else
        f"{name!r} is not a folder of its own" if name in (".", "..") else
        "it holds a / or \\ (a path, not a name)" if any(c in name for c in "/\\") else
        "it holds a control character or a line break" if not name.isprintable() else
        f"it is longer than {MAX_NAME_BYTES} bytes" if len(name.encode()) > MAX_NAME_BYTES else
        None)
    if problem is not None:
        shown = name if len(name) <= 60 else f"{name[:57]}..."
        raise ConfigError(f"{what} {shown!r}: a folder is named after it and {problem}: give "
                          f"a plain file name of printable characters, e.g. my_run")
    return name


def _data_depth(data: Any) -> int:
    """How deep tables and lists nest in parsed TOML (dotted keys nest without brackets)."""
    deepest, stack = 0, [(data, 0)]
    while stack:
        value, depth = stack.pop()
        deepest = max(deepest, depth)
        if deepest > MAX_TOML_DEPTH:
            break
        children = value.values() if isinstance(value, dict) else value if isinstance(
            value, list) else ()
        stack.extend((child, depth + 1) for child in children)
    return deepest


def read_toml(path: str | Path, what: str, error: type[Exception] = ConfigError) -> dict[str, Any]:
    """Read a TOML file; a missing, unreadable, oversized, too deeply nested or malformed one is
    one ``error`` naming it (the size is checked before it is parsed)."""
    path = Path(path)
    try:
        with open(path, "rb") as f:
            raw = f.read(MAX_TOML_BYTES + 1)
        if len(raw) > MAX_TOML_BYTES:
            raise error(f"{what} {path} is over {MAX_TOML_BYTES:,} bytes, too big for a {what} "
                        f"file: is it the right file?")
        text = raw.decode()
    except FileNotFoundError:
        raise error(f"{what} {path} not found: check the path") from None
    except (OSError, UnicodeDecodeError) as err:
        raise error(f"cannot read {what} {path}: {err}") from None
    too_deep = (f"{what} {path} nests tables or lists more than {MAX_TOML_DEPTH} deep: a "
                f"{what} needs a few levels; is it the right file?")
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as err:
        raise error(f"{what} {path} is not valid TOML ({err}): fix the syntax there") from None
    except RecursionError:  # the parser recurses once per level of brackets
        raise error(too_deep) from None
    if _data_depth(data) > MAX_TOML_DEPTH:
        raise error(too_deep)
    return data


def _describe_fields(cls: type) -> str:
    return ", ".join(f.name for f in dataclasses.fields(cls))


def unknown_key_message(key: str, valid: list[str], where: str) -> str:
    close = difflib.get_close_matches(key, valid, n=1)
    hint = f" Did you mean {close[0]!r}?" if close else ""
    return f"unknown key {key!r} in {where}.{hint} Valid keys: {', '.join(valid)}."


def _coerce(value: Any, annotation: Any, where: str) -> Any:
    """Check (and gently convert) one value against a field's type annotation."""
    origin = typing.get_origin(annotation)
    args = typing.get_args(annotation)
    if dataclasses.is_dataclass(annotation):
        if isinstance(value, annotation):
            return value
        if not isinstance(value, Mapping):
            raise ConfigError(f"{where} must be a table of {_describe_fields(annotation)}")
        return from_dict(annotation, value, where)
    if origin in (typing.Union, types.UnionType):
        errors = []
        for option in args:
            if option is type(None):
                if value is None:
                    return None
                continue
            try:
                return _coerce(value, option, where)
            except ConfigError as err:
                errors.append(str(err))
        raise ConfigError(errors[0] if errors else f"{where}: invalid value {value!r}")
    if origin is typing.Literal:
        if value not in args:
            raise ConfigError(f"{where} = {value!r} is not one of {', '.join(map(repr, args))}")
        return value
    if origin is tuple:
        if not isinstance(value, list | tuple):
            raise ConfigError(f"{where} must be a list, got {value!r}")
        if len(args) == 2 and args[1] is Ellipsis:
            return tuple(_coerce(v, args[0], f"{where}[{i}]") for i, v in enumerate(value))
        if len(value) != len(args):
            raise ConfigError(f"{where} must have {len(args)} items, got {len(value)}")
        pairs = enumerate(zip(value, args, strict=True))
        return tuple(_coerce(v, a, f"{where}[{i}]") for i, (v, a) in pairs)
    if annotation is float:
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise ConfigError(f"{where} must be a number, got {value!r}")
        return float(value)
    if annotation is int:
        if isinstance(value, bool) or not isinstance(value, int):
            if isinstance(value, float) and value.is_integer():
                return int(value)
            raise ConfigError(f"{where} must be an integer, got {value!r}")
        return value
    if annotation is bool:
        if not isinstance(value, bool):
            raise ConfigError(f"{where} must be true or false, got {value!r}")
        return value
    if annotation is str:
        if not isinstance(value, str):
            raise ConfigError(f"{where} must be a string, got {value!r}")
        return value
    return value


def from_dict(cls: type[T], data: Mapping[str, Any], where: str | None = None) -> T:
    """Build the dataclass ``cls`` from ``data``, rejecting unknown keys and ill-typed values."""
    where = where or cls.__name__
    hints = typing.get_type_hints(cls)
    valid = [f.name for f in dataclasses.fields(cls) if f.init]
    kwargs = {}
    for key, value in data.items():
        if key not in valid:
            raise ConfigError(unknown_key_message(key, valid, where))
        kwargs[key] = _coerce(value, hints[key], f"{where}.{key}")
    try:
        return cls(**kwargs)
    except (TypeError, ValueError) as err:
        if isinstance(err, ConfigError):
            raise
        raise ConfigError(f"{where}: {err}") from None


def to_dict(obj: Any) -> dict[str, Any]:
    """The inverse of :func:`from_dict`: plain dicts, lists and scalars (TOML-writable)."""
    out = {}
    for field in dataclasses.fields(obj):
        value = getattr(obj, field.name)
        if dataclasses.is_dataclass(value):
            value = to_dict(value)
        elif isinstance(value, tuple):
            value = [list(v) if isinstance(v, tuple) else v for v in value]
        if value is not None:
            out[field.name] = value
    return out


@dataclasses.dataclass(frozen=True)
class Range:
    """Bounds of a number: ``ge`` / ``gt`` below, ``le`` / ``lt`` above (None: unbounded), the
    bounds of what the value means; and ``cap``, the most a machine can honour (a value that
    means something beyond it, a buffer of 10^13 transitions, would crash or never finish)."""

    ge: float | None = None
    gt: float | None = None
    le: float | None = None
    lt: float | None = None
    cap: float | None = None

    def __contains__(self, value: float) -> bool:
        return ((self.ge is None or value >= self.ge) and (self.gt is None or value > self.gt)
                and (self.le is None or value <= self.le) and (self.lt is None or value < self.lt)
                and (self.cap is None or value <= self.cap))

    def over_cap(self, value: float) -> bool:
        return self.cap is not None and value > self.cap

    def __str__(self) -> str:
        low, high = _first(self.ge, self.gt), _first(self.le, self.lt)
        if low is not None and high is not None:
            return (f"in {'[' if self.ge is not None else '('}{_number(low)}, {_number(high)}"
                    f"{']' if self.le is not None else ')'}")
        if low is not None:
            return f"{'>=' if self.ge is not None else '>'} {_number(low)}"
        return f"{'<=' if self.le is not None else '<'} {_number(high)}"


def _first(*values: float | None) -> float | None:
    return next((v for v in values if v is not None), None)


def _number(value: float) -> str:
    return str(int(value)) if float(value).is_integer() else repr(value)


def ranged(default: Any = dataclasses.MISSING, *, ge: float | None = None, gt: float | None = None,
           le: float | None = None, lt: float | None = None, cap: float | None = None) -> Any:
    """A dataclass field whose value must lie in the range (see :func:`check_ranges`)."""
    return dataclasses.field(default=default, metadata={"range": Range(ge, gt, le, lt, cap)})


def check_ranges(obj: Any, section: str | None) -> None:
    """A ConfigError naming ``section.key`` for the first field of ``obj`` outside its
    :func:`ranged` range, or a float field that is NaN or infinite."""
    for f in dataclasses.fields(obj):
        value = getattr(obj, f.name)
        if isinstance(value, bool) or not isinstance(value, int | float):
            continue
        key = f"{section}.{f.name}" if section else f.name
        if isinstance(value, float) and not math.isfinite(value):
            raise ConfigError(f"{key} = {value} is not a finite number: give a finite value")
        valid = f.metadata.get("range")
        if valid is not None and value not in valid:
            if valid.over_cap(value) and value in dataclasses.replace(valid, cap=None):
                raise ConfigError(f"{key} = {value!r} is out of range: it must be at most "
                                  f"{valid.cap:,}, the most traffic_dqn takes (what a machine "
                                  f"can honour)")
            raise ConfigError(f"{key} = {value!r} is out of range: it must be {valid}")


def shipped_folder(package: str, checkout_folder: str) -> Path:
    """A folder of data files the wheel ships as ``package`` (the repository's top-level
    ``checkout_folder``, e.g. ``networks/`` as ``traffic_dqn.networks``), else the checkout's own
    folder (running from source without ``pip install``)."""
    try:
        return Path(str(importlib.resources.files(package)))
    except ModuleNotFoundError:
        return Path(__file__).resolve().parents[1] / checkout_folder
