"""Shared fixtures of the Python tests (run by ctest -L python, or by hand:
PYTHONPATH=build/python SPACETIME_SOURCE_DIR=$PWD /usr/bin/python3 -m pytest Tests/Python)."""
import os
import pathlib

import pytest

import spacetime

SOURCE_DIR = pathlib.Path(os.environ.get("SPACETIME_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
DOUBLE_PENDULUM = SOURCE_DIR / "Setups" / "double_pendulum_swingup.xml"

spacetime.set_log_level("warn")


@pytest.fixture(scope="session")
def source_dir():
    return SOURCE_DIR


@pytest.fixture(scope="session")
def double_pendulum_result(tmp_path_factory):
    """The double pendulum swing-up solved once with the C++ Effort (Setups/ as written)."""
    tool = spacetime.load_setup(str(DOUBLE_PENDULUM))
    return tool.run(str(tmp_path_factory.mktemp("double_pendulum")))
