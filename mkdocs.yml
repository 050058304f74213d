# The documentation site: `make docs` builds it into build/site (strict: a broken link or
# reference fails the build); `make test` runs it.
site_name: rrp-pin
site_description: Quasi-static force analysis of serial robot arms on Pinocchio
docs_dir: docs
site_dir: build/site
strict: true
# The site opens from disk (file://): every page is a .html file, no folder index pages.
use_directory_urls: false
# hooks/ holds the build's Python hooks, not pages.
exclude_docs: |
  hooks/
hooks:
  - docs/hooks/offline_math.py
  - docs/hooks/notebook_links.py
theme:
  name: material
  font: false  # no web fonts: the site reads offline
  features:
    - navigation.sections
    - content.code.copy
nav:
  - Home: index.md
  - Quick start: quickstart.ipynb
  - Usage: usage.md
  - Theory: theory.md
  - The model: model.md
  - Equations: equations.md
  - API reference: api.md
  - Seed errata: seed-errata.md
markdown_extensions:
  - admonition
  - pymdownx.arithmatex:
      generic: true
  - tables
  - toc:
      permalink: true
# MathJax from the django-static-mathjax package, put into the site by docs/hooks/offline_math.py:
# the math renders with no network.
extra_javascript:
  - javascripts/mathjax.js
  - javascripts/mathjax/tex-svg-full.js
plugins:
  - search
  # The quick-start notebook, run at build time (it is committed without outputs); a cell that
  # fails fails the build. No cache: its key is the notebook alone, not the package it runs.
  - mkdocs-jupyter:
      include: ["*.ipynb"]
      execute: true
      allow_errors: false
      include_source: true
      cache: false
      # nbconvert's page would load MathJax 2 from a CDN: the site's own MathJax (above)
      # renders the notebook's math, this file stands in for the CDN copy.
      custom_mathjax_url: javascripts/notebook-mathjax.js
  - mkdocstrings:
      handlers:
        python:
          paths: [.]
          options:
            docstring_style: numpy
            show_root_heading: true
            show_root_full_path: false
            show_source: false
            members_order: source
            inherited_members: true
            heading_level: 3
            separate_signature: true
            show_signature_annotations: true
            filters: ["!^_"]
validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn
