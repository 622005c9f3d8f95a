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


@contextlib.contextmanager
def single_thread_blas():
    """Run the block with every loaded OpenBLAS on one thread, then restore the thread counts."""
    libs = _loaded_openblas()
    old = [get() for _, get in libs]
    for set_, _ in libs:
        set_(1)
    try:
        yield len(libs)
    finally:
        for (set_, _), n in zip(libs, old):
            set_(n)
