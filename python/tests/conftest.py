"""Shared fixtures: where the CLI, the sources and the bundled data are (set by ctest)."""

import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("DISCOVERAGE_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
DATA_DIR = SOURCE_DIR / "data"
OFFICE = DATA_DIR / "scenarios" / "office.yaml"
OFFICE_MAP = DATA_DIR / "maps" / "office.txt"
ROOMS_MAP = DATA_DIR / "maps" / "rooms.txt"


@pytest.fixture(scope="session")
def cli():
    """Runs the `discoverage` program; returns the CompletedProcess (text)."""
    program = os.environ.get("DISCOVERAGE_CLI", str(SOURCE_DIR / "build" / "release" / "apps" / "discoverage"))
    if not os.path.exists(program):
        pytest.skip("the discoverage program is not built (set DISCOVERAGE_CLI)")

    def run(*args, check=True):
        return subprocess.run([program, *map(str, args)], capture_output=True, text=True, check=check)

    return run


def cli_error(completed):
    """The message the CLI printed after 'discoverage: error: '."""
    assert completed.returncode == 2, completed.stderr
    prefix = "discoverage: error: "
    line = completed.stderr.strip().splitlines()[-1]
    assert line.startswith(prefix), completed.stderr
    return line[len(prefix):]
