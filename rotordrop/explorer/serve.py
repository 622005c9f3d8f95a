"""The explorer as a web app: a one-cell notebook served by Voila (``python -m rotordrop app``).

Voila runs the notebook in a kernel and shows only its outputs (the widgets), not the code.
The server listens on the loopback interface (127.0.0.1) unless told otherwise.
"""
from __future__ import annotations

import sys
from pathlib import Path

__all__ = ["APP_SOURCE", "write_app_notebook", "voila_command"]

#: the app's only cell: the explorer, nothing else on the page
APP_SOURCE = ("from rotordrop.explorer import Explorer\n"
              "explorer = Explorer()\n"
              "explorer.widget")


def write_app_notebook(path) -> Path:
    """Write the app notebook (one code cell, ``APP_SOURCE``) to ``path`` and return it."""
    import nbformat
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_markdown_cell("# rotordrop · drop explorer\nMove a control; the drop reruns "
                                              "when it is released. Numbers from `rotordrop.drop.diagnostics`."),
                nbformat.v4.new_code_cell(APP_SOURCE)]
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    nbformat.write(nb, path)
    return path


def voila_command(notebook, port: int = 8866, ip: str = "127.0.0.1", browser: bool = False) -> list:
    """The ``voila`` command line that serves ``notebook`` (run with this Python)."""
    cmd = [sys.executable, "-m", "voila", str(notebook), f"--port={int(port)}", f"--Voila.ip={ip}",
           "--Voila.port_retries=0"]
    return cmd if browser else cmd + ["--no-browser"]


def serve(port: int = 8866, ip: str = "127.0.0.1", browser: bool = False, workdir="build/app"):
    """Write the app notebook under ``workdir`` and become the Voila server (Ctrl-C stops it).

    The process is replaced by Voila (``os.execv``), so stopping this process stops the server.
    """
    import os
    nb = write_app_notebook(Path(workdir) / "explorer.ipynb")
    print(f"[app] serving the explorer at http://{ip}:{port}/ (Ctrl-C to stop)", flush=True)
    cmd = voila_command(nb, port, ip, browser)
    os.execv(cmd[0], cmd)
