"""Rebuild every road network of the built-in SUMO scenarios from its source, deterministically.

Each network lives in ``networks/<name>/``: its source (a netgenerate configuration, or plain
nodes / edges / connections XML) and the built ``<name>.net.xml`` beside it. The tools are the
venv's own ``netgenerate`` / ``netconvert``; SUMO stamps its output with the build time, and that
one line is replaced by a fixed comment so that rebuilding gives byte-identical files.

    python networks/build.py            # rebuild all
    python networks/build.py --check    # exit 1 if a built file differs from its source's build
"""

from __future__ import annotations

import argparse
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent

#: name -> (tool, arguments run inside networks/<name>/; the output file is added by the build)
NETWORKS: dict[str, tuple[str, list[str]]] = {
    "grid": ("netgenerate", ["-c", "grid.netgcfg"]),
    "highway": (
        "netconvert",
        ["-n", "highway.nod.xml", "-e", "highway.edg.xml", "-x", "highway.con.xml",
         "--offset.disable-normalization"],
    ),
    "roundabout": (
        "netconvert",
        ["-n", "roundabout.nod.xml", "-e", "roundabout.edg.xml", "--offset.disable-normalization"],
    ),
    "intersection": (
        "netconvert",
        ["-n", "intersection.nod.xml", "-e", "intersection.edg.xml",
         "--offset.disable-normalization"],
    ),
}

# SUMO's header comment: the build time, the tool and its full configuration (with the temporary
# output path), up to the closing "-->".
_HEADER = re.compile(r"<!-- generated on \S+ by (Eclipse SUMO \S+ [\d.]+)\n.*?-->\n", re.DOTALL)


def tool_path(tool: str) -> str:
    """The venv's SUMO tool (beside this Python), else the one on PATH."""
    beside = Path(sys.executable).parent / tool
    if beside.exists():
        return str(beside)
    found = shutil.which(tool)
    if found is None:
        raise SystemExit(f"{tool} not found beside {sys.executable} or on PATH; "
                         "install eclipse-sumo into this environment")
    return found


def build(name: str) -> str:
    """The text of ``networks/<name>/<name>.net.xml`` built from its source."""
    tool, args = NETWORKS[name]
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / f"{name}.net.xml"
        result = subprocess.run(
            [tool_path(tool), *args, "--output-file", str(out)],
            cwd=HERE / name, capture_output=True, text=True, check=False,
        )
        if result.returncode != 0:
            raise SystemExit(f"{tool} failed for {name}:\n{result.stdout}{result.stderr}")
        text = out.read_text()
    stamped = _HEADER.search(text)
    if stamped is None:
        raise SystemExit(f"{name}: unexpected header from {tool}; cannot make the build repeatable")
    fixed = (f"<!-- built by networks/build.py with {stamped.group(1)} from the sources in "
             f"networks/{name}/ -->\n")
    return text[: stamped.start()] + fixed + text[stamped.end():]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true",
                        help="compare with the built files instead of writing them")
    parser.add_argument("names", nargs="*", metavar="NAME",
                        help=f"networks to build (default all: {', '.join(NETWORKS)})")
    options = parser.parse_args(argv)
    unknown = [name for name in options.names if name not in NETWORKS]
    if unknown:
        parser.error(f"unknown network(s) {', '.join(unknown)}; choose from {', '.join(NETWORKS)}")
    stale = []
    for name in options.names or NETWORKS:
        target = HERE / name / f"{name}.net.xml"
        text = build(name)
        if options.check:
            if not target.exists() or target.read_text() != text:
                stale.append(str(target))
            continue
        # Atomic: a reader (a running env) sees the old network or the new one.
        tmp = target.with_name(f".{target.name}.tmp")
        tmp.write_text(text)
        tmp.replace(target)
        print(f"built {target.relative_to(HERE.parent)}")
    if stale:
        print("out of date (run python networks/build.py): " + ", ".join(stale))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
