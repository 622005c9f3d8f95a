"""``build_model`` pins BLAS to one thread: the modal arrays are the same bits whatever thread count
the caller's BLAS runs with (without the pin, the eigen-solvers' sums move with it)."""
import numpy as np
import pytest

from rotordrop.blas import _loaded_openblas, single_thread_blas
from rotordrop.drop import DropCase
from rotordrop.drop.model import build_model


def _with_threads(n, fn):
    libs = _loaded_openblas()
    old = [get() for _, get in libs]
    for set_, _ in libs:
        set_(n)
    try:
        return fn()
    finally:
        for (set_, _), k in zip(libs, old):
            set_(k)


def test_the_model_is_the_same_bits_with_any_blas_thread_count():
    if not _loaded_openblas():
        pytest.skip("no OpenBLAS whose thread count can be set")
    case = DropCase(t_end_s=0.01)
    one, four = (_with_threads(n, lambda: build_model(case)) for n in (1, 4))
    for name in one.modal._fields:
        assert np.array_equal(getattr(one.modal, name), getattr(four.modal, name)), name
    assert np.array_equal(one.y0, four.y0)


def test_single_thread_blas_restores_the_thread_count():
    libs = _loaded_openblas()
    if not libs:
        pytest.skip("no OpenBLAS whose thread count can be set")

    def inside_and_after():
        with single_thread_blas() as n:
            inside = [get() for _, get in libs]
        return n, inside, [get() for _, get in libs]
    n, inside, after = _with_threads(3, inside_and_after)
    assert n == len(libs) and inside == [1] * n and after == [3] * n


def test_overlapping_blocks_in_threads_restore_the_count_once_the_last_closes():
    """A block in another thread that opens first and closes first must neither unpin this one nor
    leave the count at 1 afterwards."""
    import threading
    libs = _loaded_openblas()
    if not libs:
        pytest.skip("no OpenBLAS whose thread count can be set")
    opened, release = threading.Event(), threading.Event()

    def worker():
        with single_thread_blas():
            opened.set()
            release.wait(5)

    def scenario():
        t = threading.Thread(target=worker)
        t.start()
        opened.wait(5)
        with single_thread_blas():
            release.set()
            t.join()                                  # the worker's block closed first
            during = [get() for _, get in libs]
        return during, [get() for _, get in libs]
    during, after = _with_threads(3, scenario)
    assert during == [1] * len(libs) and after == [3] * len(libs)
