"""MkDocs hook: the site carries its own MathJax (from the jupyter-server-mathjax
package), so formulas render without network access."""
from __future__ import annotations

import os
import shutil


def on_post_build(config, **kwargs):
    import jupyter_server_mathjax
    src = os.path.join(os.path.dirname(jupyter_server_mathjax.__file__), "static")
    dst = os.path.join(config["site_dir"], "assets", "mathjax")
    if os.path.exists(dst):
        shutil.rmtree(dst)
    shutil.copytree(src, dst, ignore=shutil.ignore_patterns("*.md"))
