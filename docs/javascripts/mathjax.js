// MathJax for the equations (pymdownx.arithmatex, generic mode: \( \) and \[ \]) and for the
// quick-start notebook's markdown cells and LaTeX outputs ($ $ and $$ $$). MathJax itself
// ships with the site (javascripts/mathjax/, from the django-static-mathjax package) and
// draws SVG, so the math renders offline with no font files.
window.MathJax = {
  tex: {
    inlineMath: [["\\(", "\\)"], ["$", "$"]],
    displayMath: [["\\[", "\\]"], ["$$", "$$"]],
    processEscapes: true,
    processEnvironments: true,
  },
  // Only the math of these: an element of one of these classes is searched, and so are its
  // descendants without a class (the <p> of a markdown cell); any other element with a class
  // is not, nor what it holds (the rest of the page: its code, its tables, its $ signs).
  options: {
    ignoreHtmlClass: ".+",
    processHtmlClass: "arithmatex|jp-RenderedMarkdown|jp-RenderedLatex",
  },
  svg: {
    fontCache: "global",
  },
};

document$.subscribe(() => {
  MathJax.startup.output.clearCache();
  MathJax.typesetClear();
  MathJax.texReset();
  MathJax.typesetPromise();
});
