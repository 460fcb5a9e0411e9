"""Shared paths of the Python tests: the repository's models, examples and test problems."""

import os
import pathlib

import pytest

ROOT = pathlib.Path(os.environ.get("SIPLINE_SOURCE_DIR",
                                   pathlib.Path(__file__).resolve().parents[2]))
MODELS = ROOT / "models"
SIP_DATA = ROOT / "tests" / "sip" / "data"
EXAMPLES = ROOT / "examples"


@pytest.fixture(scope="session")
def root():
    return ROOT
