"""Build the HTML book: ``python -m rotordrop book [--out DIR]`` (default ``build/book``).

Sphinx + myst-nb + sphinx-book-theme, configured in ``docs/conf.py``, with the table of contents
in ``docs/_toc.yml`` (which globs ``notebooks/*``: a new ``notebooks/NN_name.py`` joins the book
without an edit). The pages are staged in ``build/book_src``: the ``docs/*.md`` pages and each
notebook's executed ``.ipynb`` twin, reused when fresh (``rotordrop.book.is_fresh``, after
``pytest`` or ``reproduce``) and executed otherwise, so nothing runs twice and nothing goes
stale when ``rotordrop/`` or ``data/`` change. myst-nb itself never executes. Only files whose
content changed are rewritten, so Sphinx rebuilds only those pages: an unchanged rebuild takes
seconds. The JavaScript comes from ``rotordrop.book_assets``; the pages load nothing remote.
"""
from __future__ import annotations

import re
import shutil
import time
from pathlib import Path

from .book import ROOT, ensure_executed, notebooks, twin

DOCS = ROOT / "docs"
BUILD = ROOT / "build"
DEFAULT_OUT = BUILD / "book"
STAGE = BUILD / "book_src"
VENDOR_CACHE = BUILD / "book_vendor_cache"
# attributes through which a page makes the browser load something (links a reader clicks, <a href>,
# are not loads); a URL with a scheme and a host is remote
_LOAD_ATTR = re.compile(r"<(?!a\b)[a-zA-Z][^>]*?\b(?:src|href|data|poster|data-jupyter-widgets-cdn)\s*=\s*"
                        r"[\"']\s*((?:https?:)?//[^\"']*)", re.I)
_CSS_URL = re.compile(r"url\(\s*[\"']?\s*((?:https?:)?//[^)\"']*)", re.I)
_CSS_IMPORT = re.compile(r"@import\s+[\"']((?:https?:)?//[^\"']*)", re.I)


class BookBuildError(RuntimeError):
    """The book did not build (a Sphinx warning under ``strict``, a missing page, a remote load)."""


def _write_if_changed(path: Path, data: bytes) -> bool:
    if path.exists() and path.read_bytes() == data:
        return False
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(data)
    return True


def _staged_notebook(path: Path) -> bytes:
    """The executed twin without per-run timing, so an unchanged rerun stages identical bytes."""
    import nbformat
    nb = nbformat.read(twin(path), as_version=4)
    for cell in nb.cells:
        cell.metadata.pop("execution", None)
    return nbformat.writes(nb).encode()


def stage(progress=print) -> Path:
    """Fill ``STAGE`` with the docs pages and the executed notebooks; return it."""
    ran = ensure_executed(progress=progress)
    wanted = set()
    for page in sorted(DOCS.glob("*.md")) + [DOCS / "_toc.yml"]:
        _write_if_changed(STAGE / page.name, page.read_bytes())
        wanted.add(STAGE / page.name)
    for nb in notebooks():
        target = STAGE / "notebooks" / twin(nb).name
        _write_if_changed(target, _staged_notebook(nb))
        wanted.add(target)
    for old in list(STAGE.glob("*.md")) + list((STAGE / "notebooks").glob("*.ipynb")):
        if old not in wanted:                  # a page removed from docs/ or notebooks/
            old.unlink()
    if ran:
        progress(f"[book] executed {len(ran)} notebook(s); reused {len(notebooks()) - len(ran)}")
    return STAGE


def build(out=None, strict: bool = True, progress=print) -> dict:
    """Build the book into ``out`` (default ``build/book``); return timings and fetched sizes.

    ``strict`` turns every Sphinx warning into an error (what CI runs).
    """
    import subprocess
    import sys

    from . import book_assets
    t0 = time.perf_counter()
    out = Path(out) if out else DEFAULT_OUT
    out.mkdir(parents=True, exist_ok=True)     # fail on a bad --out before executing anything
    src = stage(progress)
    t_stage = time.perf_counter() - t0
    fetched = book_assets.install(src / "_static", VENDOR_CACHE)
    doctrees = BUILD / f"book_doctrees_{out.resolve().name}"
    argv = ["-b", "html", "-c", str(DOCS), "-d", str(doctrees), "-q", str(src), str(out)]
    if strict:
        argv[:0] = ["-W", "--keep-going"]
    # in a child process: sphinx-external-toc scans the interpreter's live objects for Sphinx's
    # collector and trips over dead weak references left by whatever ran before (the test suite)
    status = subprocess.run([sys.executable, "-m", "sphinx", *argv]).returncode
    if status != 0:
        raise BookBuildError(f"book: sphinx-build failed with status {status} (warnings are errors); "
                           "see the messages above")
    index = out / "index.html"
    if not index.exists():
        raise BookBuildError(f"book: {index} was not written")
    remote = remote_loads(out)
    if remote:
        raise BookBuildError(f"book: pages load remote resources: {remote[:5]}")
    return {"index": str(index), "stage_s": t_stage, "total_s": time.perf_counter() - t0,
            "vendor_bytes": fetched}


def remote_loads(out) -> list:
    """``(file, url)`` for every resource a built HTML or CSS file would fetch from the network.

    >>> import tempfile, pathlib
    >>> d = pathlib.Path(tempfile.mkdtemp())
    >>> _ = (d / "a.html").write_text('<a href="https://doi.org/x">ok</a><script src="https://cdn.x/y.js"></script>')
    >>> _ = (d / "b.css").write_text('@font-face { src: url("//fonts.x/f.woff"); }')
    >>> [(f, u) for f, u in remote_loads(d)]
    [('a.html', 'https://cdn.x/y.js'), ('b.css', '//fonts.x/f.woff')]
    """
    out = Path(out)
    hits = []
    for path in sorted(out.rglob("*")):
        if path.suffix not in (".html", ".css"):
            continue
        text = path.read_text(errors="replace")
        # comments are not loads; strip them before looking
        comment = r"<!--.*?-->" if path.suffix == ".html" else r"/\*.*?\*/"
        scan = re.sub(comment, "", text, flags=re.S)
        pats = (_LOAD_ATTR, _CSS_URL, _CSS_IMPORT) if path.suffix == ".html" else (_CSS_URL, _CSS_IMPORT)
        for pat in pats:
            hits += [(path.relative_to(out).as_posix(), m.group(1)) for m in pat.finditer(scan)]
    return hits


def clean():
    """Remove the staged sources and doctrees (not the fetched tarballs)."""
    shutil.rmtree(STAGE, ignore_errors=True)
    for d in BUILD.glob("book_doctrees_*"):
        shutil.rmtree(d, ignore_errors=True)
