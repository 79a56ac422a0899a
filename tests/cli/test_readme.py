"""The README's two commands come first, as CI and users run them, and its Python example runs."""

from __future__ import annotations

import re
from pathlib import Path

from tests.helpers import ROOT

README = (ROOT / "README.md").read_text()


def test_the_first_commands_are_run_sh_and_test_sh():
    first = re.search(r"```bash\n(.*?)```", README, re.S)[1]
    assert [line.split("#")[0].strip() for line in first.splitlines()] == [
        "bash run.sh", "bash test.sh"]


def test_the_python_example_runs(tmp_path, monkeypatch):
    (example,) = re.findall(r"```python\n(.*?)```", README, re.S)
    monkeypatch.chdir(tmp_path)  # it trains into runs/readme
    namespace: dict = {}
    exec(compile(example, "README.md", "exec"), namespace)
    assert namespace["info"]["reward_term"] == "away" and namespace["reward"] == -0.2
    assert namespace["brain"] == Path("runs/readme/brain.pt")
    assert (tmp_path / "runs" / "readme" / "brain.pt").is_file()
