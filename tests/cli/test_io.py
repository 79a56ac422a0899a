"""Atomic writes: all or nothing, ordinary permissions, no temporary files left behind."""

from __future__ import annotations

import os
import stat

import pytest

from traffic_dqn.io import atomic_path, atomic_write_text


def test_a_failed_write_keeps_the_old_file_and_leaves_nothing(tmp_path):
    target = tmp_path / "metrics.csv"
    atomic_write_text(target, "old\n")
    with pytest.raises(RuntimeError), atomic_path(target) as tmp:
        tmp.write_text("half a fi")
        raise RuntimeError("crash mid-write")
    assert target.read_text() == "old\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["metrics.csv"]


def test_a_written_file_has_ordinary_permissions_and_keeps_its_suffix(tmp_path):
    seen = []
    with atomic_path(tmp_path / "sub" / "drive.mp4") as tmp:
        seen.append(tmp.name)
        tmp.write_bytes(b"x")
    assert seen[0].endswith(".mp4")  # writers that choose a format by extension still work
    mode = stat.S_IMODE(os.stat(tmp_path / "sub" / "drive.mp4").st_mode)
    umask = os.umask(0)
    os.umask(umask)
    assert mode == 0o666 & ~umask
