"""The explorer app: Voila serves it on a loopback port; the page comes back with the widgets."""
import os
import signal
import socket
import subprocess
import time
import urllib.request

import pytest

from rotordrop.explorer.serve import APP_SOURCE, voila_command, write_app_notebook

STARTUP_LIMIT_S = 90.0


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_app_notebook_holds_only_the_explorer(tmp_path):
    import nbformat
    nb = nbformat.read(write_app_notebook(tmp_path / "app.ipynb"), as_version=4)
    code = [c.source for c in nb.cells if c.cell_type == "code"]
    assert code == [APP_SOURCE]
    cmd = voila_command(tmp_path / "app.ipynb", port=1234)
    assert "--Voila.ip=127.0.0.1" in cmd and "--no-browser" in cmd and "--port=1234" in cmd


def test_voila_serves_the_explorer_on_loopback(tmp_path):
    pytest.importorskip("voila")
    nb = write_app_notebook(tmp_path / "explorer.ipynb")
    port = _free_port()
    env = {**os.environ, "ROTORDROP_CACHE_DIR": str(tmp_path / "cache"), "JUPYTER_RUNTIME_DIR": str(tmp_path / "rt")}
    log = open(tmp_path / "voila.log", "w")
    proc = subprocess.Popen(voila_command(nb, port), stdout=log, stderr=subprocess.STDOUT, cwd=tmp_path, env=env,
                            start_new_session=True)
    try:
        deadline, page = time.monotonic() + STARTUP_LIMIT_S, None
        while time.monotonic() < deadline and proc.poll() is None:
            try:
                with urllib.request.urlopen(f"http://127.0.0.1:{port}/", timeout=STARTUP_LIMIT_S) as r:
                    page = r.read().decode()
                break
            except OSError:
                time.sleep(0.5)
        assert page is not None, f"voila did not answer: {(tmp_path / 'voila.log').read_text()[-2000:]}"
        assert "drop explorer" in page                                  # the app's heading
        assert "application/vnd.jupyter.widget-view+json" in page       # the Explorer widget, rendered
        assert "Traceback" not in page
    finally:
        os.killpg(proc.pid, signal.SIGTERM)                              # voila and its kernel
        try:
            proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait(timeout=10)
        log.close()
