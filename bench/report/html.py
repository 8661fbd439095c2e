"""``report.html``: the report page as one self-contained HTML file, beside ``report.md``.

The Markdown page is converted with Python-Markdown (tables, fenced code)
and every PNG it shows is embedded as a base64 ``data:`` URI, so the file can
be mailed or attached on its own; links to other files of the report folder
(PDF figures, CSV tables) stay relative.  ``depthbench-report --open`` opens it
in the default browser.
"""

from __future__ import annotations

import base64
import html
import re
from pathlib import Path

from bench.results import write_text

STYLE = """
body { font-family: system-ui, sans-serif; max-width: 72rem; margin: 2rem auto; padding: 0 1rem;
       line-height: 1.45; color: #222; }
table { border-collapse: collapse; font-size: 0.85rem; margin: 1rem 0; }
th, td { border: 1px solid #ccc; padding: 0.2rem 0.45rem; text-align: right; }
th:first-child, td:first-child { text-align: left; }
img { max-width: 100%; height: auto; }
pre { background: #f6f6f6; padding: 0.6rem; overflow-x: auto; font-size: 0.8rem; }
code { font-size: 0.9em; }
"""
_IMG = re.compile(r'<img([^>]*?)src="([^"]+\.png)"')


def _inline(match: re.Match, folder: Path) -> str:
    src = match.group(2)
    path = (folder / src).resolve()
    if src.startswith(("http:", "https:", "data:")) or not path.is_file():
        return match.group(0)
    data = base64.b64encode(path.read_bytes()).decode("ascii")
    return f'<img{match.group(1)}src="data:image/png;base64,{data}"'


def markdown_to_html(text: str, folder: Path, title: str) -> str:
    """A whole HTML document from Markdown ``text`` whose image links are relative to ``folder``."""
    import markdown

    body = markdown.markdown(text, extensions=["tables", "fenced_code"], output_format="html")
    body = _IMG.sub(lambda m: _inline(m, folder), body)
    return (f"<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
            f"<title>{html.escape(title)}</title>\n<style>{STYLE}</style>\n</head>\n<body>\n{body}\n"
            "</body>\n</html>\n")


def write_html(report_md: Path) -> Path:
    """Write ``report.html`` beside ``report_md`` and return its path."""
    text = report_md.read_text(encoding="utf-8")
    first = next((line[2:] for line in text.splitlines() if line.startswith("# ")), "depthbench report")
    return write_text(report_md.with_suffix(".html"), markdown_to_html(text, report_md.parent, first))
