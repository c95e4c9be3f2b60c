"""The smallest compiled function: loading it readies numba's compiler in a worker process.

A process's first compiled function, even one loaded from the cache, pays numba's one-time setup
(its typing and lowering registries: ~0.3 s); :func:`ecosumo.study.orchestrator.prepare_worker`
loads this one while the worker waits for its first batch, so the batch does not pay it.
"""

from __future__ import annotations

from numba import njit


@njit(cache=True, nogil=True)
def one_more(x):
    """``x + 1``."""
    return x + 1

