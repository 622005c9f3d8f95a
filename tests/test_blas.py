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
