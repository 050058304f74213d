# The documentation site: `make docs` builds it into build/site (strict: a broken link or
# reference fails the build); `make test` runs it.
site_name: rrp-pin
site_description: Quasi-static force analysis of serial robot arms on Pinocchio
docs_dir: docs
site_dir: build/site
strict: true
theme:
  name: material
  font: false  # no web fonts: the site reads offline
  features:
    - navigation.sections
    - content.code.copy
nav:
  - Home: index.md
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
extra_javascript:
  - javascripts/mathjax.js
  - https://cdn.jsdelivr.net/npm/mathjax@3/es5/tex-mml-chtml.js
plugins:
  - search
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
