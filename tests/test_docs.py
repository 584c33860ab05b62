"""The front door and the documentation: the README's size, its links and
those of docs/ resolve, every Python example in README.md and docs/ runs,
the site builds in strict mode, and the project's text speaks of the
project, not of its development."""
from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]


def test_readme_is_a_front_door():
    text = (ROOT / "README.md").read_text()
    assert len(text.splitlines()) <= 200
    for must in ("make run", "make test", "pip install", "snmotion.solve", "homography.decompose", "snm_solve_n3"):
        assert must in text, must
    assert "../shared" not in text, "the README cites the paper, it does not link outside the repository"


@pytest.mark.parametrize("page", PAGES, ids=lambda p: p.name)
def test_links_resolve(page):
    text = page.read_text()
    for target in re.findall(r"\]\(([^)#\s]+)(?:#[^)]*)?\)", text):
        if re.match(r"[a-z]+:", target):
            continue                      # an external address
        assert (page.parent / target).exists(), f"{page.name}: broken link {target}"


@pytest.mark.parametrize("page", [p for p in PAGES if "```python" in p.read_text()], ids=lambda p: p.name)
def test_python_examples_run(page, tmp_path, monkeypatch):
    """The page's python blocks, in order, in one namespace (as a reader runs them)."""
    monkeypatch.chdir(tmp_path)
    ns: dict = {}
    for block in re.findall(r"```python\n(.*?)```", page.read_text(), re.S):
        exec(compile(block, f"{page.name}", "exec"), ns)


def test_site_builds_strictly(tmp_path):
    pytest.importorskip("mkdocs")
    r = subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict", "--site-dir", str(tmp_path / "site")],
                       cwd=ROOT, capture_output=True, text=True, env=dict(os.environ, NO_MKDOCS_2_WARNING="1"))
    assert r.returncode == 0, r.stdout + r.stderr
    site = tmp_path / "site"
    api = (site / "api" / "index.html").read_text()
    for name in ("solve", "decompose", "BatchResult", "InputError", "from_points"):
        assert name in api, name
    # the notebooks, executed at build time, with their figures; the math by a MathJax the site carries
    nb = sorted((ROOT / "notebooks").glob("0*.py"))
    assert nb
    for f in nb:
        html = (site / "notebooks" / f.stem / "index.html").read_text()
        assert "jp-OutputArea" in html or "output_area" in html, f.stem
        assert re.search(r'<script src="[./]*assets/mathjax/MathJax.js', html), f.stem
        assert not re.search(r'<script[^>]+src="https?://', html), f"{f.stem} loads a script from the network"
    assert (site / "assets" / "mathjax" / "MathJax.js").exists()
    assert "<img" in (site / "notebooks" / "04_translation_circle_ellipse" / "index.html").read_text()


# words of the development process (a bracket in each, so that this file does not match itself)
_WORDS = re.compile(r"\bsess[i]ons?\b|\biss[u]es? #?\d+|\bthis r[u]n\b|tried and n[o]t kept", re.I)


def test_the_project_text_does_not_speak_of_its_development():
    files = subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True, text=True).stdout.split()
    hits = []
    for f in files:
        if re.match(r"generated/(c|python|vectors)/|\.ci/", f) or f.endswith((".json", ".png", ".svg", ".ipynb")):
            continue
        p = ROOT / f
        try:
            text = p.read_text()
        except (UnicodeDecodeError, FileNotFoundError):
            continue
        for k, line in enumerate(text.splitlines(), 1):
            if _WORDS.search(line):
                hits.append(f"{f}:{k}: {line.strip()[:100]}")
    assert not hits, "\n".join(hits[:20])


@pytest.mark.parametrize("module", ["snmotion.api", "snmotion.homography"])
def test_docstring_examples_run(module):
    import doctest
    import importlib
    res = doctest.testmod(importlib.import_module(module))
    assert res.attempted > 0 and res.failed == 0
