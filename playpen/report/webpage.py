"""Markdown to one self-contained HTML page, every picture inlined.

:func:`markdown_page` renders Markdown (tables and fenced code) with the
``markdown`` package (``<details markdown="1">`` blocks fold long parts
away) and replaces each ``<img src="name">`` that names a file
beside the report with a ``data:`` URI of that file, so the page needs
nothing beside it: it can be mailed, attached or opened from anywhere. Links
to other run files (the DOT graph, say) stay relative. A picture the page
names but the folder lacks is an error, not a broken image.
"""

from __future__ import annotations

import base64
import html
import re
from pathlib import Path

import markdown

from playpen.errors import DamagedRunFile

__all__ = ["markdown_page"]

_TYPES = {".png": "image/png", ".gif": "image/gif", ".svg": "image/svg+xml"}
_IMG = re.compile(r'<img([^>]*?) src="([^"]+)"')

_STYLE = """
body { font-family: system-ui, sans-serif; max-width: 72rem; margin: 2rem auto;
       padding: 0 1.5rem; color: #222; line-height: 1.45; }
h1 { border-bottom: 2px solid #ccc; padding-bottom: .3rem; }
h2 { margin-top: 2.5rem; border-bottom: 1px solid #ddd; padding-bottom: .2rem; }
table { border-collapse: collapse; margin: 1rem 0; font-size: .92rem; }
th, td { border: 1px solid #ccc; padding: .3rem .6rem; text-align: left; }
th { background: #f2f2f2; }
tr:nth-child(even) td { background: #fafafa; }
img { max-width: 100%; height: auto; display: block; margin: 1rem 0; }
pre { background: #f6f6f6; padding: .8rem; max-height: 28rem; overflow: auto;
      font-size: .85rem; }
code { font-size: .9em; }
details { margin: .6rem 0; }
summary { cursor: pointer; color: #235; }
"""


def _inline(folder: Path, match: re.Match) -> str:
    attributes, source = match.group(1), html.unescape(match.group(2))
    if source.startswith(("data:", "http://", "https://")):
        return match.group(0)
    path = folder / source
    kind = _TYPES.get(path.suffix.lower())
    if kind is None or not path.is_file():
        raise DamagedRunFile(f"{path}: the report shows this picture, but it is not there")
    data = base64.b64encode(path.read_bytes()).decode("ascii")
    return f'<img{attributes} src="data:{kind};base64,{data}"'


def markdown_page(text: str, folder: Path, title: str) -> str:
    """The Markdown ``text`` as a whole HTML page, its pictures (files in ``folder``) inlined."""
    body = markdown.markdown(
        text, extensions=["tables", "fenced_code", "md_in_html"], output_format="html"
    )
    body = _IMG.sub(lambda match: _inline(folder, match), body)
    return (
        "<!DOCTYPE html>\n"
        '<html lang="en">\n<head>\n<meta charset="utf-8">\n'
        '<meta name="viewport" content="width=device-width, initial-scale=1">\n'
        f"<title>{html.escape(title)}</title>\n<style>{_STYLE}</style>\n</head>\n"
        f"<body>\n{body}\n</body>\n</html>\n"
    )
