"""The HTML book builds offline, with warnings as errors, and its pages load nothing remote.

The suite's ``testpaths`` run the notebooks first (nbmake leaves their executed twins), so this
build reuses them and executes only notebooks whose twin is stale or missing.
"""
import re

import pytest

from rotordrop.book import notebooks
from rotordrop.book_html import DEFAULT_OUT, build, remote_loads


@pytest.fixture(scope="module")
def book():
    out = build(DEFAULT_OUT, strict=True, progress=lambda msg: None)
    return DEFAULT_OUT, out


def test_front_page_and_every_chapter(book):
    out, info = book
    assert (out / "index.html").exists() and info["index"].endswith("index.html")
    for nb in notebooks():
        assert (out / "notebooks" / f"{nb.stem}.html").exists(), nb.stem
    for page in ("paper_notes", "notation", "bibliography", "speed"):
        assert (out / f"{page}.html").exists(), page


def test_no_page_loads_a_remote_resource(book):
    out, _ = book
    assert remote_loads(out) == []
    # and the scripts that make it work are the vendored ones, present on disk
    page = (out / "notebooks" / "10_explorer.html").read_text()
    for script in re.findall(r'<script[^>]+src="([^"]+)"', page):
        assert not script.startswith(("http:", "https:", "//")), script
        assert (out / "notebooks" / script.split("?")[0]).resolve().exists(), script


def test_equations_widgets_and_figures_are_in_the_pages(book):
    out, _ = book
    fe = (out / "notebooks" / "01_rotor_fe_model.html").read_text()
    assert 'class="math' in fe and "vendor/mathjax/tex-mml-chtml.js" in fe       # typeset offline
    assert re.search(r'<img[^>]+src="[^"]*\.png"', fe)                            # the figures
    explorer = (out / "notebooks" / "10_explorer.html").read_text()
    assert "application/vnd.jupyter.widget-state+json" in explorer               # static widget state
    assert "application/vnd.jupyter.widget-view+json" in explorer


def test_every_chapter_01_to_08_has_hidden_exercise_solutions(book):
    out, _ = book
    chapters = [nb.stem for nb in notebooks() if "01" <= nb.stem[:2] <= "08"]
    assert len(chapters) >= 8
    for stem in chapters:
        page = (out / "notebooks" / f"{stem}.html").read_text()
        assert 'id="exercises"' in page, stem
        # myst-nb folds a hide-cell cell into a closed <details> element: the solution is hidden
        assert page.count("<details") >= 2 and "hide-cell" in page, stem


def _table_cell_counts(text: str) -> list:
    """Cells per row of every markdown table in ``text``: one list of counts per table."""
    import re
    tables, current = [], []
    for line in text.splitlines() + [""]:
        if line.startswith("|"):
            current.append(len(re.split(r"(?<!\\)\|", line.strip())) - 2)
        elif current:
            tables.append(current)
            current = []
    return tables


def test_markdown_tables_render_with_one_cell_count_per_table():
    from rotordrop.book import ROOT, markdown_table
    assert _table_cell_counts(markdown_table(["a", "b"], [["max |y|", "x"]])) == [[2, 2, 2]]
    for path in (ROOT / "README.md", ROOT / "figures" / "reproduction_summary.md"):
        tables = _table_cell_counts(path.read_text())
        assert tables, path
        for counts in tables:
            assert len(set(counts)) == 1, f"{path.name}: a table with rows of {sorted(set(counts))} cells"
