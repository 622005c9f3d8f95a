"""One BLAS thread for the span of a drop: ``single_thread_blas``.

The modal reduction's eigen-solvers (``fe.modal_reduction``) sum in an order that depends on the
BLAS thread count, so the same case would give other bits on a machine with another core count,
or in a sweep worker (pinned) and a notebook (not). Idle OpenBLAS threads also keep spinning
after a call, and on a 2-core machine they take a core from the single-threaded kernel.
``drop.simulate`` runs inside ``single_thread_blas()``.
"""
from __future__ import annotations

import contextlib
import ctypes
import functools
import threading

__all__ = ["single_thread_blas"]

# (set, get) thread-count functions of the OpenBLAS builds numpy, scipy or a system may load
_BLAS_API = (("scipy_openblas_set_num_threads64_", "scipy_openblas_get_num_threads64_"),
             ("scipy_openblas_set_num_threads", "scipy_openblas_get_num_threads"),
             ("openblas_set_num_threads", "openblas_get_num_threads"))


@functools.lru_cache(maxsize=1)
def _loaded_openblas() -> tuple:
    import numpy.linalg  # noqa: F401  (load both BLAS libraries before looking for them)
    import scipy.linalg  # noqa: F401
    try:
        with open("/proc/self/maps") as fh:
            paths = sorted({ln.split()[-1] for ln in fh if "openblas" in ln.lower() and ln.split()[-1].startswith("/")})
    except OSError:                              # not Linux: leave the thread count alone
        return ()
    out = []
    for path in paths:
        try:
            lib = ctypes.CDLL(path)              # the already loaded library, not a second copy
        except OSError:
            continue
        for set_name, get_name in _BLAS_API:
            if hasattr(lib, set_name) and hasattr(lib, get_name):
                out.append((getattr(lib, set_name), getattr(lib, get_name)))
                break
    return tuple(out)


_lock = threading.Lock()
_depth = 0          # single_thread_blas blocks open in this process (any thread)
_saved = []         # the thread counts to restore when the last one closes


@contextlib.contextmanager
def single_thread_blas():
    """Run the block with every loaded OpenBLAS on one thread, then restore the thread counts.

    The thread count is process-wide, so blocks that overlap (nested, or in several threads) share
    one setting: the first to open saves the counts and sets 1, the last to close restores them.
    Yields the number of OpenBLAS libraries pinned.
    """
    global _depth, _saved
    libs = _loaded_openblas()
    with _lock:
        if _depth == 0:
            _saved = [get() for _, get in libs]
            for set_, _ in libs:
                set_(1)
        _depth += 1
    try:
        yield len(libs)
    finally:
        with _lock:
            _depth -= 1
            if _depth == 0:
                for (set_, _), n in zip(libs, _saved):
                    set_(n)
