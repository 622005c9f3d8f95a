"""Keep numba's on-disk cache of the drop kernels consistent with every source they are built from.

numba checks a cached function against its *own* source file only. The drop kernels are compiled
from several files -- ``kernel.rhs`` inlines the contact, ball-set and thrust laws of
``contact.py``, ``bearing.py`` and ``thrust.py``; ``lawson.integrate_lawson`` and
``imex.integrate_imex`` inline ``kernel.rhs_split`` and ``recording`` -- so an edit to one of them
would leave a stale compiled kernel in use, with no error. ``ensure_fresh`` runs before any kernel is compiled: it hashes those sources and, when the
hash differs from the one stamped beside the cache, removes the cached machine code so that numba
compiles again (once; later processes load the new cache).

>>> import tempfile, pathlib
>>> root = pathlib.Path(tempfile.mkdtemp())
>>> for name in SOURCES:
...     (root / name).parent.mkdir(parents=True, exist_ok=True); _ = (root / name).write_text("x = 1\\n")
>>> cached = root / "drop" / "__pycache__" / "kernel.rhs-1.py311.nbi"
>>> cached.parent.mkdir(); _ = cached.write_text("stale")
>>> ensure_fresh(root), cached.exists()        # no stamp yet: the cache cannot be trusted
(True, False)
>>> _ = cached.write_text("fresh"); ensure_fresh(root), cached.exists()
(False, True)
>>> _ = (root / "contact.py").write_text("x = 2\\n"); ensure_fresh(root), cached.exists()
(True, False)
"""
from __future__ import annotations

import hashlib
import os
from pathlib import Path

import numba as nb

__all__ = ["SOURCES", "sources_digest", "ensure_fresh", "inlined_jit"]

_PKG = Path(__file__).resolve().parent.parent
#: every file whose code ends up inside a compiled drop kernel (relative to the package)
SOURCES = ("contact.py", "bearing.py", "thrust.py", "drop/layout.py", "drop/kernel.py", "drop/lawson.py",
           "drop/lagged.py", "drop/recording.py", "drop/imex.py")
STAMP_NAME = "rotordrop_kernel_sources.sha256"

#: ``njit`` for the small functions of the kernels' hot loops: compiled into each compiled caller
#: at numba's IR level, where a call cost more than their arithmetic (the Newton evaluation's
#: contact, friction and ball-set laws, the integrators' stage and error helpers; docs/speed.md,
#: "Fewer calls"). The same operations, so the same bits; still cached and callable from Python.
#: Their callers' cached code holds them, hence ``ensure_fresh`` over all of ``SOURCES``.
inlined_jit = nb.njit(cache=True, inline="always")


def sources_digest(root=None) -> str:
    """SHA-256 over the kernel sources under ``root`` (the installed package by default)."""
    root = Path(root) if root is not None else _PKG
    h = hashlib.sha256()
    for name in SOURCES:
        h.update(name.encode())
        h.update((root / name).read_bytes())
    return h.hexdigest()


def ensure_fresh(root=None) -> bool:
    """Remove cached kernels compiled from other sources; True if the cache was reset."""
    root = Path(root) if root is not None else _PKG
    digest = sources_digest(root)
    stamp = root / "drop" / "__pycache__" / STAMP_NAME
    try:
        if stamp.read_text().strip() == digest:
            return False
    except OSError:
        pass
    for folder in {(root / name).parent / "__pycache__" for name in SOURCES}:
        for f in list(folder.glob("*.nbi")) + list(folder.glob("*.nbc")):
            try:
                f.unlink()
            except OSError:            # another process got there first
                pass
    try:
        stamp.parent.mkdir(parents=True, exist_ok=True)
        tmp = stamp.with_suffix(f".{os.getpid()}.tmp")
        tmp.write_text(digest + "\n")
        os.replace(tmp, stamp)
    except OSError:                    # a read-only install: numba then cannot cache either
        pass
    return True
