"""Shared fixtures and helpers for the quatkit pytest suite."""

import json
import pathlib

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parent.parent
VECTORS = ROOT / "testdata" / "vectors.json"

EPS64 = np.finfo(np.float64).eps
EPS32 = np.finfo(np.float32).eps


@pytest.fixture(scope="session")
def vectors():
    if not VECTORS.exists():
        pytest.skip("testdata/vectors.json is not there (tools/gen_testdata.py writes it)")
    with open(VECTORS) as f:
        return json.load(f)


@pytest.fixture
def rng():
    return np.random.default_rng(20250917)


def random_unit(rng, shape, dtype=np.float64):
    q = rng.standard_normal(tuple(np.atleast_1d(shape)) + (4,))
    q /= np.linalg.norm(q, axis=-1, keepdims=True)
    return q.astype(dtype)


def same_rotation_quats(a, b):
    """min(|a - b|, |a + b|) along the last axis: q and -q are one rotation."""
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    return np.minimum(np.linalg.norm(a - b, axis=-1), np.linalg.norm(a + b, axis=-1))
