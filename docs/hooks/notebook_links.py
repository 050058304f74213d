"""MkDocs hook: the quick-start notebook's links to the other pages work on the site.

In Jupyter the notebook links to the pages' sources (``theory.md``); mkdocs-jupyter renders it
as it is, so on the site those links would point at files the site does not have. Each link to
a page of the docs becomes that page's URL; a link to a page that does not exist fails the
build.
"""

from __future__ import annotations

import re

from mkdocs.exceptions import PluginError

_LINK = re.compile(r'href="([\w./-]+\.md)(#[^"]*)?"')


def on_page_content(html, page, config, files):
    """Point the notebook's ``href="page.md"`` links at the built pages."""
    if not page.file.src_uri.endswith(".ipynb"):
        return html

    def url(match: re.Match) -> str:
        target = files.get_file_from_path(match[1])
        if target is None:
            raise PluginError(f"{page.file.src_uri} links to {match[1]}, not a page of the docs")
        return f'href="{target.url_relative_to(page.file)}{match[2] or ""}"'

    return _LINK.sub(url, html)
