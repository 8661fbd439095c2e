"""mkdocs hooks (``mkdocs.yml``: ``hooks:``) that let the docs link into the rest of the repository.

The docs pages link to committed results and examples with relative paths
that leave ``docs/`` (``../results/reference/tuning/seeds.png``).  mkdocs only
knows files under ``docs/``, so :func:`on_page_markdown` rewrites such a link
to ``repo/<path>`` and :func:`on_files` adds the file it names to the site
under that path (a folder link goes to the folder's ``README.md``).  A link
whose target does not exist is left as it was, so ``mkdocs build --strict``
still reports it as broken.

:func:`on_config` drops nav entries whose page does not exist yet, so the nav
may name pages that other work adds later; every existing page stays checked.
"""

from __future__ import annotations

import re
from pathlib import Path

from mkdocs.structure.files import File

ROOT = Path(__file__).resolve().parent.parent
PREFIX = "repo"
LINK = re.compile(r"\]\(\.\./([^)#\s]+)(#[^)\s]*)?\)")
_wanted: set[str] = set()


def _target(rel: str) -> str | None:
    path = ROOT / rel
    if path.is_dir() and (path / "README.md").is_file():
        return f"{rel.rstrip('/')}/README.md"
    return rel if path.is_file() else None


def _scan(docs_dir: Path) -> None:
    for page in docs_dir.glob("*.md"):
        for rel, _ in LINK.findall(page.read_text(encoding="utf-8")):
            if (target := _target(rel)) is not None:
                _wanted.add(target)


def _existing(nav: list, docs_dir: Path) -> list:
    out = []
    for item in nav:
        if isinstance(item, dict):
            (title, value), = item.items()
            if isinstance(value, list):
                value = _existing(value, docs_dir)
                if value:
                    out.append({title: value})
            elif value.startswith("http") or (docs_dir / value).is_file():
                out.append(item)
        elif isinstance(item, str) and (docs_dir / item).is_file():
            out.append(item)
    return out


def on_config(config):
    """Keep only the nav entries whose page exists; note the out-of-docs files the pages link to."""
    docs_dir = Path(config["docs_dir"])
    config["nav"] = _existing(config["nav"] or [], docs_dir)
    _wanted.clear()
    _scan(docs_dir)
    return config


class _Static(File):
    """A repository file copied into the site as it is (a ``.md`` one is not rendered as a page)."""

    def is_documentation_page(self) -> bool:
        return False

    def is_static_page(self) -> bool:
        return False


def on_files(files, config):
    """Add every repository file a docs page links to under ``repo/``, copied as it is."""
    for rel in sorted(_wanted):
        files.append(_Static.generated(config, f"{PREFIX}/{rel}", abs_src_path=str(ROOT / rel)))
    return files


def on_page_markdown(markdown, page, config, files):
    """Rewrite ``../<path>`` links to the copies :func:`on_files` added."""
    def swap(m: re.Match) -> str:
        target = _target(m.group(1))
        return m.group(0) if target is None else f"]({PREFIX}/{target}{m.group(2) or ''})"

    return LINK.sub(swap, markdown)
