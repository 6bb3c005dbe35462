import os
import pathlib
import sys

import pytest

sys.path.insert(0, os.path.dirname(__file__))

SOURCE = pathlib.Path(os.environ.get("RADIANT_SOURCE_DIR",
                                     pathlib.Path(__file__).resolve().parents[2]))


@pytest.fixture(scope="session")
def source():
    return SOURCE


@pytest.fixture(scope="session")
def program():
    """The radiant program of the same build as the wheel."""
    exe = os.environ.get("RADIANT_PROGRAM", str(SOURCE / "build" / "bin" / "radiant"))
    if not os.access(exe, os.X_OK):
        pytest.fail(f"no radiant program at {exe} (set RADIANT_PROGRAM)")
    return exe


@pytest.fixture(scope="session")
def cornell(source):
    return str(source / "scenes" / "cornell-box.xml")
