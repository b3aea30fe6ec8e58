"""The manual builds and its links hold.

The Markdown links of README.md, docs/ and examples/*/README.md point at files that exist;
``mkdocs build --strict`` builds the site (API reference included) without a warning, and
every link and picture in the built pages resolves inside the site. No network: external
links are not followed.
"""

from __future__ import annotations

import re
import subprocess
import sys
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import unquote, urlsplit

import pytest

ROOT = Path(__file__).resolve().parent.parent
PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").rglob("*.md")), *sorted((ROOT / "examples").glob("*/README.md"))]
LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)\)")
FENCED = re.compile(r"^```.*?^```", re.S | re.M)


def local_links(path: Path) -> list[str]:
    text = FENCED.sub("", path.read_text(encoding="utf-8"))
    text = re.sub(r"`[^`]*`", "", text)  # code spans are not links
    out = []
    for target in LINK.findall(text):
        parts = urlsplit(target)
        if parts.scheme or target.startswith("#"):
            continue
        if target.startswith("subsume.") or "." not in parts.path.split("/")[-1]:
            continue  # a mkdocstrings cross-reference ([text][subsume.x]) or a bare anchor name
        out.append(unquote(parts.path))
    return out


def test_markdown_links_point_at_files():
    broken = []
    for page in PAGES:
        for target in local_links(page):
            if not (page.parent / target).exists():
                broken.append(f"{page.relative_to(ROOT)}: {target}")
    assert broken == []
    assert local_links(ROOT / "README.md"), "the README links into docs/"


class Refs(HTMLParser):
    def __init__(self) -> None:
        super().__init__()
        self.refs: list[str] = []
        self.ids: set[str] = set()

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        for name, value in attrs:
            if name in ("href", "src") and value:
                self.refs.append(value)
            if name == "id" and value:
                self.ids.add(value)


@pytest.mark.slow
def test_the_site_builds_strictly_and_its_links_resolve(tmp_path):
    site = tmp_path / "site"
    res = subprocess.run(
        [sys.executable, "-m", "mkdocs", "build", "--strict", "--site-dir", str(site)],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert res.returncode == 0, res.stdout[-3000:] + res.stderr[-3000:]
    assert "WARNING" not in res.stderr, res.stderr[-3000:]
    # 404.html is served for any missing path, so its links are absolute from the site's root
    pages = sorted(p for p in site.rglob("*.html") if p.name != "404.html")
    parsed = {}
    for page in pages:
        p = Refs()
        p.feed(page.read_text(encoding="utf-8"))
        parsed[page] = p
    broken = []
    for page, p in parsed.items():
        for ref in p.refs:
            parts = urlsplit(ref)
            if parts.scheme or ref.startswith(("//", "mailto:")):
                continue
            target = (page.parent / unquote(parts.path)).resolve() if parts.path else page
            if target.is_dir():
                target = target / "index.html"
            if not target.exists():
                broken.append(f"{page.relative_to(site)}: {ref}")
            elif parts.fragment and target.suffix == ".html" and target in parsed:
                if parts.fragment not in parsed[target].ids:
                    broken.append(f"{page.relative_to(site)}: {ref} (no such anchor)")
    assert broken == []
    # the API reference is there, one page per part, with the services' docs in it
    api = (site / "api" / "sim" / "index.html").read_text(encoding="utf-8")
    assert 'id="subsume.sim.trials.run_trials"' in api and 'id="subsume.sim.episodes.run_episodes"' in api
    assert (site / "api" / "genetics" / "index.html").exists() and (site / "decisions" / "index.html").exists()
