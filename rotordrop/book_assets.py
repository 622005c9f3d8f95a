"""The JavaScript the HTML book needs offline, fetched from the npm registry at build time.

MathJax typesets the equations, require.js and the Jupyter widgets HTML manager bring the
explorer's widgets back from their saved state. None is committed (about 14 MB of tarballs):
``npm pack`` fetches each pinned version once into a cache folder, its sha512 is checked against
the pin below, and the files the pages load are unpacked into the book's ``_static/vendor``.
"""
from __future__ import annotations

import base64
import hashlib
import json
import shutil
import subprocess
import tarfile
from pathlib import Path

# name@version -> (npm integrity, {path in the tarball: path under _static/vendor})
VENDOR = {
    "mathjax@3.2.2": (
        "sha512-Bt+SSVU8eBG27zChVewOicYs7Xsdt40qm4+UpHyX7k0/O9NliPc+x77k1/FEsPsjKPZGJvtRZM1vO+geW0OhGw==",
        {"package/es5/tex-mml-chtml.js": "mathjax/tex-mml-chtml.js",
         # the components and fonts tex-mml-chtml.js loads on demand, relative to itself
         **{f"package/es5/{d}/": f"mathjax/{d}/" for d in ("a11y", "adaptors", "input", "output/chtml", "sre", "ui")}}),
    "requirejs@2.3.7": (
        "sha512-DouTG8T1WanGok6Qjg2SXuCMzszOo0eHeH9hDZ5Y4x8Je+9JB38HdTLT4/VA8OaUhBa0JPVHJ0pyBkM1z+pDsw==",
        {"package/require.js": "require.js"}),
    "@jupyter-widgets/html-manager@1.0.7": (
        "sha512-2xGwS7vVd2RGlKMiSqj1vYv2X59V73ygefUodhzy9Bho0mswWT/yo3Cg7MaYOqwozQjNo5k3rbJ3cETXWUwJ/g==",
        {"package/dist/embed-amd.js": "embed-amd.js"}),
}


def _integrity(path: Path) -> str:
    return "sha512-" + base64.b64encode(hashlib.sha512(path.read_bytes()).digest()).decode()


def _tarball_name(spec: str) -> str:
    name, version = spec.rsplit("@", 1)
    return f"{name.lstrip('@').replace('/', '-')}-{version}.tgz"


def fetch(spec: str, cache_dir) -> Path:
    """The npm tarball of ``spec`` (``name@version`` of ``VENDOR``), from the cache or ``npm pack``."""
    if spec not in VENDOR:
        raise ValueError(f"book asset: {spec!r} is not pinned; accepted: {sorted(VENDOR)}")
    cache_dir = Path(cache_dir)
    tgz = cache_dir / _tarball_name(spec)
    want = VENDOR[spec][0]
    if tgz.exists() and _integrity(tgz) == want:
        return tgz
    cache_dir.mkdir(parents=True, exist_ok=True)
    npm = shutil.which("npm")
    if npm is None:
        raise OSError(f"book asset {spec}: the book needs npm (Node.js) to fetch its JavaScript "
                      "from the npm registry once; install Node.js or copy the tarball into "
                      f"{cache_dir}")
    done = subprocess.run([npm, "pack", spec, "--json", "--pack-destination", str(cache_dir)],
                          capture_output=True, text=True)
    if done.returncode != 0:
        raise OSError(f"book asset {spec}: npm pack failed: {done.stderr.strip()[-500:]}")
    got = json.loads(done.stdout)[0]["filename"]
    tgz = cache_dir / got
    if _integrity(tgz) != want:
        tgz.unlink()
        raise OSError(f"book asset {spec}: integrity mismatch (expected {want})")
    return tgz


def install(static_dir, cache_dir) -> dict:
    """Unpack every ``VENDOR`` asset under ``static_dir/vendor``; return ``{spec: bytes fetched}``.

    A stamp file records what is unpacked, so an unchanged rebuild touches nothing.
    """
    vendor = Path(static_dir) / "vendor"
    stamp = vendor / "VENDOR.json"
    want = {spec: pin[0] for spec, pin in VENDOR.items()}
    sizes = {spec: fetch(spec, cache_dir).stat().st_size for spec in VENDOR}
    if stamp.exists() and json.loads(stamp.read_text()) == want:
        return sizes
    shutil.rmtree(vendor, ignore_errors=True)
    for spec, (_, mapping) in VENDOR.items():
        with tarfile.open(fetch(spec, cache_dir)) as tar:
            for member in tar.getmembers():
                if not member.isfile():
                    continue
                for src, dst in mapping.items():
                    if member.name == src or (src.endswith("/") and member.name.startswith(src)):
                        target = vendor / (dst + member.name[len(src):] if src.endswith("/") else dst)
                        target.parent.mkdir(parents=True, exist_ok=True)
                        target.write_bytes(tar.extractfile(member).read())
    stamp.write_text(json.dumps(want, indent=1))
    return sizes
