import os
import pathlib
import subprocess

import numpy as np
import pytest

import srsplan
from iiwa_oracle import Chain

SOURCE_DIR = pathlib.Path(os.environ.get("SRSPLAN_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
SRSPLAN_BINARY = os.environ.get("SRSPLAN_BINARY", str(SOURCE_DIR / "build" / "app" / "srsplan"))
IIWA_URDF = SOURCE_DIR / "meshes" / "iiwa14" / "urdf" / "iiwa14.urdf"
SCENARIOS = SOURCE_DIR / "scenarios"


def run_cli(*args, cwd=None):
    """The srsplan program (the command line the module must agree with)."""
    return subprocess.run([SRSPLAN_BINARY, *map(str, args)], capture_output=True, text=True, cwd=cwd)


@pytest.fixture(scope="session")
def model():
    return srsplan.RobotModel.from_urdf(str(IIWA_URDF))


@pytest.fixture(scope="session")
def chain():
    return Chain(str(IIWA_URDF), "iiwa_flange")


@pytest.fixture()
def rng():
    return np.random.default_rng(20261221)
