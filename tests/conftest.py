"""Test-wide settings: networks built by tests go to a temporary cache, not the repository's."""

import os
import tempfile

import pytest


@pytest.fixture(autouse=True, scope="session")
def _net_cache():
    with tempfile.TemporaryDirectory(prefix="ecosumo-test-nets-") as tmp:
        old = os.environ.get("ECOSUMO_NET_DIR")
        os.environ["ECOSUMO_NET_DIR"] = tmp
        yield tmp
        if old is None:
            os.environ.pop("ECOSUMO_NET_DIR", None)
        else:
            os.environ["ECOSUMO_NET_DIR"] = old
