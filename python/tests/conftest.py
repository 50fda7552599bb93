import pathlib

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
SPECS = ROOT / "specs"
DATA = SPECS / "data"


@pytest.fixture
def specs():
    return SPECS


@pytest.fixture
def data_dir():
    return DATA


def load_json_matrices(path):
    import json

    with open(path) as f:
        return {k: np.array(v, dtype=float) for k, v in json.load(f).items()}


def load_text_matrix(path):
    """A CSV / whitespace text matrix as lmi reads it (`#` comments)."""
    rows = []
    for line in open(path):
        line = line.split("#", 1)[0].replace(",", " ").split()
        if line:
            rows.append([float(x) for x in line])
    return np.array(rows)
