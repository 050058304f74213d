"""MkDocs hook: MathJax ships with the site, so its math renders with no network.

The django-static-mathjax package holds MathJax 3's browser build; its SVG bundle with every
TeX extension (one file: no fonts, nothing loaded on demand) is added to the site's files as
``javascripts/mathjax/tex-svg-full.js``, the path ``extra_javascript`` in mkdocs.yml names.
"""

from __future__ import annotations

from pathlib import Path

import mathjax  # the django-static-mathjax distribution
from mkdocs.structure.files import File

BUNDLE = Path(mathjax.__file__).parent / "static" / "mathjax" / "es5" / "tex-svg-full.js"
SITE_PATH = "javascripts/mathjax/tex-svg-full.js"


def on_files(files, config):
    """Add MathJax's bundle to the files the build copies into the site."""
    files.append(File.generated(config, SITE_PATH, abs_src_path=str(BUNDLE)))
    return files
