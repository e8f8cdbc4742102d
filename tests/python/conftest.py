"""Fixtures of papilio's Python tests (run by ctest: tests/python/CMakeLists.txt).

ctest passes the built package on PYTHONPATH and, in the environment, the built CLI
(PAPILIO_BINARY) and the reference data (PAPILIO_SHARED_DIR); a test that needs either fails
loudly when it is missing."""
import json
import os
import pathlib
import subprocess

import pytest


def _required_path(variable):
    value = os.environ.get(variable)
    assert value, f"{variable} is not set (run the Python tests through ctest)"
    path = pathlib.Path(value)
    assert path.exists(), f"{variable}={value} does not exist"
    return path


@pytest.fixture(scope="session")
def shared():
    """../shared/data"""
    return _required_path("PAPILIO_SHARED_DIR") / "data"


@pytest.fixture(scope="session")
def flights(shared):
    """The released butterfly flights, flight01.txt ... flight12.txt."""
    paths = sorted((shared / "butterfly-flights").glob("flight*.txt"))
    assert len(paths) == 12, f"expected 12 shared flights in {shared}, found {len(paths)}"
    return paths


class Cli:
    """The built `papilio` executable."""

    def __init__(self, binary):
        self.binary = str(binary)

    def run(self, *args, check=True):
        done = subprocess.run([self.binary, *map(str, args)], capture_output=True, text=True)
        if check:
            assert done.returncode == 0, f"papilio {' '.join(map(str, args))} failed: {done.stderr}"
        return done

    def json(self, *args):
        """Runs a command with --json - and returns its JSON."""
        return json.loads(self.run(*args, "--json", "-").stdout)


@pytest.fixture(scope="session")
def cli():
    return Cli(_required_path("PAPILIO_BINARY"))
