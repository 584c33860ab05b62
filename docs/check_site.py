"""Look at the built site in a real browser (``make docs-check``; not in CI).

Headless Debian chromium opens the home page, the API reference and every
notebook page from build/site, takes a screenshot of each into
build/site-check/, and reads the rendered DOM back: the check fails if any
raw TeX delimiter ($$, \\( or \\[) is left in a notebook's text after
MathJax ran, if MathJax did not render (no MathJax output element), or if a
link inside the site points at a file that does not exist."""
from __future__ import annotations

import re
import shutil
import subprocess
import sys
from html.parser import HTMLParser
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SITE = ROOT / "build" / "site"
OUT = ROOT / "build" / "site-check"


class _Text(HTMLParser):
    def __init__(self):
        super().__init__()
        self.skip = 0
        self.text = []
        self.links = []

    def handle_starttag(self, tag, attrs):
        if tag in ("script", "style"):
            self.skip += 1
        for k, v in attrs:
            if k in ("href", "src") and v:
                self.links.append(v)

    def handle_endtag(self, tag):
        if tag in ("script", "style"):
            self.skip -= 1

    def handle_data(self, data):
        if not self.skip:
            self.text.append(data)


def _browser() -> str:
    for name in ("chromium", "chromium-browser", "google-chrome"):
        if shutil.which(name):
            return name
    sys.exit("no chromium: apt-get install chromium")


def main() -> int:
    if not (SITE / "index.html").exists():
        sys.exit("build the site first: make docs")
    OUT.mkdir(parents=True, exist_ok=True)
    chrome = _browser()
    pages = [SITE / "index.html", SITE / "api" / "index.html", SITE / "paper" / "index.html",
             *sorted((SITE / "notebooks").glob("0*/index.html"))]
    bad = []
    for page in pages:
        name = page.parent.name if page.parent != SITE else "home"
        flags = [chrome, "--headless", "--no-sandbox", "--disable-gpu", "--allow-file-access-from-files",
                 "--virtual-time-budget=15000", "--window-size=1280,1800"]
        subprocess.run([*flags, f"--screenshot={OUT / (name + '.png')}", page.as_uri()], capture_output=True,
                       timeout=120)
        dom = subprocess.run([*flags, "--dump-dom", page.as_uri()], capture_output=True, text=True,
                             timeout=120).stdout
        p = _Text()
        p.feed(dom)
        text = "".join(p.text)
        if "notebooks" in page.parts or page.parent.name == "paper":
            if re.search(r"\$\$|\\\(|\\\[", text):
                bad.append(f"{name}: raw TeX left in the rendered text")
            src = _Text()
            src.feed(page.read_text())
            has_tex = re.search(r"\$\$|\\\(|\\\[", "".join(src.text))     # TeX in the page as built
            if has_tex and not re.search(r"class=\"MathJax(_Display|_CHTML)?\"|<mjx-", dom):
                bad.append(f"{name}: MathJax did not render")
        for link in p.links:
            if re.match(r"[a-z]+:|#|//", link):
                continue
            target = (page.parent / link.split("#")[0].split("?")[0])
            if link.split("#")[0] and not (target.exists() or (target / "index.html").exists()):
                bad.append(f"{name}: broken link {link}")
        print(f"{name}: screenshot {OUT / (name + '.png')}, {len(dom)} bytes of DOM")
    for b in bad:
        print("FAIL", b)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
