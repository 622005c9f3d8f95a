# Sphinx configuration of the HTML book; built by `python -m rotordrop book` (rotordrop.book_html),
# which stages the pages of docs/ and the executed notebooks in build/book_src.
project = "rotordrop"
author = "the rotordrop contributors"
copyright = "the rotordrop contributors, MIT licence"
extensions = ["myst_nb", "sphinx_external_toc"]
external_toc_path = "_toc.yml"          # relative to the staged source folder
external_toc_exclude_missing = False

# the notebooks arrive executed (reused from the test suite or run once by the builder, keyed on
# notebook, package and data), so myst-nb never runs a kernel itself
nb_execution_mode = "off"
nb_merge_streams = True
myst_enable_extensions = ["dollarmath", "amsmath", "colon_fence", "deflist"]
myst_heading_anchors = 3
suppress_warnings = ["mystnb.unknown_mime_type"]

html_theme = "sphinx_book_theme"
html_title = "rotordrop: rotor drop onto touchdown bearings"
# sphinx-build runs with -c docs on the staged sources: paths here are relative to docs/, so the
# staged static folder (vendored JavaScript) is named in full
from rotordrop.book_html import STAGE  # noqa: E402

html_static_path = [str(STAGE / "_static")]
html_theme_options = {
    "show_toc_level": 2,
    "use_download_button": False,
    "use_fullscreen_button": False,
    "search_bar_text": "Search the book...",
}
html_show_sphinx = False
html_last_updated_fmt = None

# offline: MathJax, require.js and the widget manager are served from _static/vendor
# (fetched from the npm registry by rotordrop.book_assets), never from a CDN
mathjax_path = "vendor/mathjax/tex-mml-chtml.js"
nb_ipywidgets_js = {
    "vendor/require.js": {},
    # unknown widget modules would be looked up under this prefix: keep it local
    "vendor/embed-amd.js": {"data-jupyter-widgets-cdn": "_static/vendor/", "data-jupyter-widgets-cdn-only": ""},
}
