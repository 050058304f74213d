// The quick-start notebook's page: nbconvert's template loads MathJax from the URL that
// mkdocs.yml's mkdocs-jupyter option custom_mathjax_url names, a CDN by default. This file is
// that URL: MathJax itself is loaded on every page by extra_javascript, from the site.
