"""The docs cannot drift: config reference, xacro args, API names, links, and the notebook."""

from __future__ import annotations

import ast
import dataclasses
import importlib
import importlib.metadata
import importlib.util
import json
import os
import re
import subprocess
import sys
import tomllib
import types
import xml.dom.minidom
from html.parser import HTMLParser
from pathlib import Path

import nbformat
import numpy as np
import pytest

import rrp_pin
from rrp_pin.config.case import Case
from rrp_pin.config.parse import SCHEMA
from rrp_pin.robot.robot import RobotSpec
from rrp_pin.rrp import ArmParams
from rrp_pin.rrp.xacro import xacro_file

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"


def _table_rows(path: Path, first_header: str) -> list[list[str]]:
    """The body rows of the markdown table whose first header cell is ``first_header``."""
    rows, inside = [], False
    for line in path.read_text(encoding="utf-8").splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if line.startswith("|") and cells[0] == first_header:
            inside = True
            continue
        if inside and line.startswith("|"):
            if set(cells[0]) != {"-"}:
                rows.append(cells)
        elif inside:
            break
    return rows


def _defaults() -> dict[str, object]:
    out = {}
    for cls in (ArmParams, Case, RobotSpec):
        for field in dataclasses.fields(cls):
            if field.default is not dataclasses.MISSING:
                out[field.name] = field.default
    return out


def _number_text(value: object) -> str:
    if isinstance(value, tuple):
        return "[" + ", ".join(f"{v:g}" for v in value) + "]"
    if isinstance(value, float | int):
        return f"{value:g}"
    return str(value)


def test_config_reference_is_the_schema():
    rows = _table_rows(DOCS / "usage.md", "table")
    documented = [(r[0].strip("`[]"), r[1].strip("`")) for r in rows]
    assert documented == [(table, key) for table, keys in SCHEMA.items() for key in keys]
    defaults = _defaults()
    for (table, key), row in zip(documented, rows, strict=True):
        spec = SCHEMA[table][key]
        assert row[2] == spec.kind, (table, key)
        assert row[3] == spec.unit, (table, key)
        default = defaults.get(spec.field)
        if isinstance(default, float | int | tuple) and default != ():
            assert row[4] == _number_text(default), (table, key)
        elif default == () and spec.kind != "points":
            assert row[4] == "[]", (table, key)
        elif isinstance(default, str):
            assert row[4] == default, (table, key)
        else:  # None: the default is a behaviour, described in words
            assert not re.fullmatch(r"[-\d.\[\], ]+", row[4]), (table, key)


def test_xacro_args_in_the_model_doc_are_the_files():
    rows = _table_rows(DOCS / "model.md", "arg")
    documented = {}
    for name_cell, default_cell, *_ in rows:
        names = re.findall(r"`(\w+)`", name_cell)
        values = [v.strip() for v in default_cell.split(",")]
        documented.update(zip(names, values, strict=True))
    with xacro_file().open() as stream:
        doc = xml.dom.minidom.parse(stream)
    declared = {
        node.getAttribute("name"): node.getAttribute("default")
        for node in doc.getElementsByTagName("xacro:arg")
    }
    assert {k: float(v) for k, v in documented.items()} == {
        k: float(v) for k, v in declared.items()
    }


def _documented_objects() -> list[object]:
    """The objects the API page's mkdocstrings directives (``::: dotted.path``) render.

    A module stands for the members its ``members`` option lists (else its ``__all__``).
    """
    text = (DOCS / "api.md").read_text(encoding="utf-8")
    out = []
    for block in re.split(r"^(?=::: )", text, flags=re.MULTILINE)[1:]:
        path = block.split()[1]
        module_name, _, attribute = path.rpartition(".")
        try:
            target = importlib.import_module(path)
        except ModuleNotFoundError:
            target = getattr(importlib.import_module(module_name), attribute)
        if isinstance(target, types.ModuleType):
            listed = re.findall(r"^\s+- (\w+)$", block, flags=re.MULTILINE)
            out += [getattr(target, name) for name in listed or target.__all__]
        else:
            out.append(target)
    return out


def test_the_api_reference_renders_everything_the_package_exports():
    documented = _documented_objects()
    missing = [n for n in rrp_pin.__all__ if not any(getattr(rrp_pin, n) is d for d in documented)]
    assert missing == []


def _mkdocs_config() -> dict:
    import yaml

    class _Loader(yaml.SafeLoader):  # mkdocs.yml may hold MkDocs' own tags (!ENV, ...)
        pass

    _Loader.add_multi_constructor("!", lambda loader, suffix, node: None)
    return yaml.load((ROOT / "mkdocs.yml").read_text(encoding="utf-8"), Loader=_Loader)


def test_the_docs_site_lists_every_page_and_builds_from_the_docs_folder():
    config = _mkdocs_config()
    pages = sorted(next(iter(entry.values())) for entry in config["nav"])
    assert pages == sorted(p.name for p in [*DOCS.glob("*.md"), *DOCS.glob("*.ipynb")])
    assert config["strict"] is True
    assert config["use_directory_urls"] is False  # the built site opens from disk


@pytest.mark.parametrize("page", sorted([*DOCS.glob("*.md"), ROOT / "README.md"]), ids=str)
def test_relative_links_resolve(page):
    for target in re.findall(r"\]\(([^)#:]+)\)", page.read_text(encoding="utf-8")):
        assert (page.parent / target).exists(), f"{page.name} links to missing {target}"


def test_the_notebook_is_committed_without_outputs_and_runs(site):
    """The site's build runs the notebook (mkdocs-jupyter; a failing cell fails the build)."""
    path = DOCS / "quickstart.ipynb"
    notebook = nbformat.read(path, as_version=4)
    code = [c for c in notebook.cells if c.cell_type == "code"]
    assert all(c.outputs == [] and c.execution_count is None for c in code)
    sources = "".join(c.source for c in code)
    assert "iframe" not in sources
    assert "|---" not in sources
    page = (site / "quickstart.html").read_text(encoding="utf-8")
    kinds = set(re.findall(r'data-mime-type="([^"]+)"', page))
    assert {"text/markdown", "text/html", "text/latex"} <= kinds
    assert re.search(r'class="jp-RenderedImage[^>]*>\s*<img [^>]*src="data:image/png;base64,', page)
    assert "27 samples; T = 2.38 s" in page
    assert "m3 = 6 kg: peak gravity τ2 3678.8 N·mm" in page
    assert (site / "quickstart.ipynb").read_bytes() == path.read_bytes()  # to download


# --- The built site: it opens from disk and loads nothing from the network ----------------


def _docs_build_command() -> list[str]:
    """The arguments of `make docs`' ``mkdocs build`` (the Makefile's docs recipe)."""
    recipe = re.search(r"^docs:.*\n\t(.*)$", (ROOT / "Makefile").read_text(), re.MULTILINE)[1]
    return recipe.split("mkdocs build", 1)[1].split()


def _mkdocs_build(config: Path, site_dir: Path) -> subprocess.CompletedProcess:
    mkdocs = Path(sys.executable).with_name("mkdocs")
    command = [str(mkdocs), "build", *_docs_build_command(), "-f", str(config), "-d", str(site_dir)]
    env = {**os.environ, "NO_MKDOCS_2_WARNING": "1"}
    return subprocess.run(command, cwd=ROOT, env=env, capture_output=True, text=True, timeout=600)


@pytest.fixture(scope="session")
def site(tmp_path_factory) -> Path:
    """The docs site, built once per session as `make docs` builds it (strict), elsewhere.

    ``make test`` builds the site first (its ``docs`` target) and names the folder in
    ``RRP_PIN_SITE``: these tests then read that build of the same tree instead of making
    a second one.
    """
    built = os.environ.get("RRP_PIN_SITE")
    if built:
        return Path(built)
    out = tmp_path_factory.mktemp("site")
    build = _mkdocs_build(ROOT / "mkdocs.yml", out)
    assert build.returncode == 0, build.stdout + build.stderr
    return out


def test_make_docs_fails_on_a_broken_link_or_cross_reference(tmp_path):
    """`make docs`' flags: a warning fails the build (``--quiet`` would hide it from --strict)."""
    assert "--strict" in _docs_build_command()
    docs = tmp_path / "docs"
    docs.mkdir()
    code = tmp_path / "code"  # a module of the test's own: its docstrings are known
    code.mkdir()
    (code / "tiny.py").write_text(
        '"""A tiny module."""\n\n\ndef seed():\n    """The seed, made by [`made`][tiny.made]."""\n'
        '\n\ndef made():\n    """Made."""\n',
        encoding="utf-8",
    )
    (docs / "index.md").write_text(
        "[made][tiny.made] is known.\n\n::: tiny.seed\n", encoding="utf-8"
    )
    (docs / "other.md").write_text("# Other\n\n::: tiny.made\n", encoding="utf-8")
    config = tmp_path / "mkdocs.yml"
    config.write_text(
        f"site_name: t\ndocs_dir: {docs}\nnav: [index.md, other.md]\nplugins:\n  - autorefs\n"
        f"  - mkdocstrings:\n      handlers:\n        python:\n          paths: [{code}]\n",
        encoding="utf-8",
    )
    assert _mkdocs_build(config, tmp_path / "ok").returncode == 0
    # Both slips in one build: strict mode counts the warnings and fails at the end, so each
    # one's own warning line shows that it alone would fail the build.
    broken = {
        "[no such thing][tiny.NoSuchThing]": "Could not find cross-reference target",
        "[no such page](nope.md)": "nope.md",
    }
    (docs / "index.md").write_text("\n\n".join(broken) + "\n", encoding="utf-8")
    build = _mkdocs_build(config, tmp_path / "broken")
    assert build.returncode != 0, build.stderr
    warnings = [line for line in build.stderr.splitlines() if line.startswith("WARNING")]
    assert len(warnings) == len(broken), build.stderr
    for slip, message in broken.items():
        assert sum(message in line for line in warnings) == 1, (slip, build.stderr)
    assert "Aborted with 2 warnings in strict mode!" in build.stdout + build.stderr, build.stdout


class _Refs(HTMLParser):
    """What an HTML page links to and loads: (tag, attribute, url, rel) and inline scripts."""

    def __init__(self) -> None:
        super().__init__(convert_charrefs=True)
        self.refs: list[tuple[str, str, str, str]] = []
        self.inline_scripts: list[str] = []
        self._in_script = False

    def handle_starttag(self, tag, attrs):
        attributes = dict(attrs)
        for name in ("href", "src", "poster", "data"):
            if attributes.get(name) is not None:
                self.refs.append((tag, name, attributes[name], attributes.get("rel") or ""))
        self._in_script = tag == "script" and "src" not in attributes
        if self._in_script:
            self.inline_scripts.append("")

    def handle_endtag(self, tag):
        if tag == "script":
            self._in_script = False

    def handle_data(self, data):
        if self._in_script:
            self.inline_scripts[-1] += data


def _built_pages(site: Path) -> list[Path]:
    return sorted(site.rglob("*.html"))


def _parse(page: Path) -> _Refs:
    parser = _Refs()
    parser.feed(page.read_text(encoding="utf-8"))
    return parser


_REMOTE = re.compile(r"^(?:[a-z][a-z0-9+.-]*:)?//", re.IGNORECASE)
_LOADS = {"script", "img", "iframe", "embed", "source", "video", "audio", "object", "track"}


def test_every_page_of_the_site_is_built_as_a_file(site):
    config = _mkdocs_config()
    for entry in config["nav"]:
        source = next(iter(entry.values()))
        assert (site / Path(source).with_suffix(".html")).is_file(), source
    assert not [p for p in site.rglob("index.html") if p.parent != site]  # no folder URLs


def test_every_internal_link_and_asset_of_the_site_is_a_file_in_it(site):
    """What each page links to or loads resolves under ``file://`` to a file of the site."""
    from urllib.parse import unquote, urlsplit

    broken = []
    # 404.html is for a web server, which serves it for any missing path: its links are
    # root-absolute on purpose, and no link of the site leads to it.
    for page in [p for p in _built_pages(site) if p.name != "404.html"]:
        for tag, _attribute, url, _rel in _parse(page).refs:
            parts = urlsplit(url)
            if parts.scheme or url.startswith("//"):  # http(s), mailto, data: not a file
                continue
            if not parts.path:  # "#anchor" on the same page
                continue
            target = (page.parent / unquote(parts.path)).resolve()
            if target.is_dir():  # a folder URL opens as a listing from disk, not a page
                broken.append((page.name, tag, url, "a folder"))
            elif not target.is_file() or site.resolve() not in target.parents:
                broken.append((page.name, tag, url, "missing"))
    assert broken == []


_SCRIPT_LOAD = re.compile(  # an inline script that loads a URL: import, fetch, src = ...
    r"""(?:\bimport\s*\(\s*|\bimport\b[^;]*?\bfrom\s*|\bfetch\s*\(\s*|\bimportScripts\s*\(\s*"""
    r"""|\.(?:src|href)\s*=\s*)["'`]((?:https?:)?//[^"'`]+)"""
)


def test_no_page_of_the_site_loads_anything_from_the_network(site):
    """Scripts, stylesheets, images and frames all come from the site folder (or data: URLs).

    Links to other sites (``<a href="https://...">``) are fine: they load nothing. An inline
    script may name a URL only where it cannot load it: nbconvert's page imports mermaid from
    a CDN when, and only when, the notebook shows a mermaid diagram (this one shows none).
    """
    remote = []
    for page in _built_pages(site):
        parsed = _parse(page)
        for tag, _attribute, url, rel in parsed.refs:
            loads = tag in _LOADS or (
                tag == "link"
                and rel.lower() != "canonical"
                and not {"prev", "next", "alternate"} & set(rel.split())
            )
            if loads and _REMOTE.match(url):
                remote.append((page.name, tag, url))
        text = page.read_text(encoding="utf-8")
        for style in re.findall(r"<style[^>]*>(.*?)</style>", text, flags=re.DOTALL):
            remote += [
                (page.name, "style", u) for u in re.findall(r"url\(['\"]?(https?:[^)'\"]+)", style)
            ]
            remote += [
                (page.name, "style", u)
                for u in re.findall(r"@import\s+['\"](https?:[^'\"]+)", style)
            ]
        for script in parsed.inline_scripts:
            for match in _SCRIPT_LOAD.finditer(script):
                if "mermaid" in match[1] and not re.search(r'class="[^"]*jp-Mermaid', text):
                    continue  # nbconvert loads mermaid only for a diagram, and there is none
                remote.append((page.name, "inline script", match[1]))
    assert remote == []


def test_the_math_renders_offline(site):
    """The equations page's math is MathJax's to draw, and MathJax comes with the site."""
    page = site / "equations.html"
    text = page.read_text(encoding="utf-8")
    assert len(re.findall(r'<span class="arithmatex">\\\(', text)) > 10
    assert len(re.findall(r'<div class="arithmatex">\\\[', text)) >= 6
    scripts = [url for tag, _, url, _ in _parse(page).refs if tag == "script"]
    assert scripts[-2:] == ["javascripts/mathjax.js", "javascripts/mathjax/tex-svg-full.js"]
    bundle = (site / scripts[-1]).read_text(encoding="utf-8")
    assert len(bundle) > 1_000_000
    assert "MathJax" in bundle
    assert "SVG" in bundle
    config = (site / scripts[-2]).read_text(encoding="utf-8")
    assert "arithmatex" in config  # the pages' math
    assert "jp-RenderedLatex" in config  # the notebook's
    # the notebook's page: the same MathJax, not nbconvert's CDN copy
    notebook = [url for tag, _, url, _ in _parse(site / "quickstart.html").refs if tag == "script"]
    assert "javascripts/mathjax/tex-svg-full.js" in notebook
    assert not [u for u in notebook if "mathjax" in u.lower() and _REMOTE.match(u)]


# --- The newcomer's path against a real run: the README's lists, numbers and names ---------

README = ROOT / "README.md"
PAGES = sorted([*DOCS.glob("*.md"), README])


def _section(text: str, heading: str) -> str:
    """The body of the ``## heading`` section of a markdown page, up to the next ``## ``."""
    start = text.index(f"\n## {heading}\n") + len(heading) + 5
    end = text.find("\n## ", start)
    return text[start : end if end >= 0 else None]


def _list_item(section: str, first_words: str) -> str:
    """The top-level list item of ``section`` that starts with ``- first_words``."""
    lines = section.splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith(f"- {first_words}"))
    end = next((i for i in range(start + 1, len(lines)) if lines[i][:1] not in ("", " ")), None)
    return "\n".join(lines[start:end])


def _readme_columns(text: str) -> list[str]:
    """The ``reactions.csv`` columns of the README's quick start (its indented block)."""
    item = _list_item(_section(text, "Quick start"), "`reactions.csv`")
    block = [line for line in item.splitlines() if line.startswith(" " * 6)]
    return [name.strip() for name in ",".join(block).split(",") if name.strip()]


def _readme_figures(text: str) -> dict[str, str]:
    """Figure key -> file name, from the quick start's list of the figures."""
    item = _list_item(_section(text, "Quick start"), "Seven figures")
    pairs = re.findall(r'^\s+- `(\w+\.png)` \(`"(\w+)"`\)', item, flags=re.MULTILINE)
    return {key: file for file, key in pairs}


def _figure_key_comments(code: str) -> list[list[str]]:
    """The keys named by the comment of each ``make_figures(`` line and the comments after."""
    lines, out = code.splitlines(), []
    for i, line in enumerate(lines):
        if "make_figures(" in line and "#" in line:
            comment = [line.split("#", 1)[1]]
            for after in lines[i + 1 :]:
                if not after.lstrip().startswith("#"):
                    break
                comment.append(after)
            out.append(re.findall(r'"(\w+)"', " ".join(comment)))
    return out


def _notebook_code() -> str:
    notebook = nbformat.read(DOCS / "quickstart.ipynb", as_version=4)
    return "\n".join(c.source for c in notebook.cells if c.cell_type == "code")


@pytest.fixture(scope="module")
def seed_figure_keys(seed_analysis: rrp_pin.Analysis) -> list[str]:
    """The keys of ``make_figures`` on the seed case, in order."""
    import matplotlib.pyplot as plt

    figures = rrp_pin.make_figures(seed_analysis)
    for figure in figures.values():
        plt.close(figure)
    return list(figures)


def test_the_readme_lists_every_column_of_the_seed_run(seed_out):
    header = (seed_out / "reactions.csv").read_text(encoding="utf-8").splitlines()[0]
    assert _readme_columns(README.read_text(encoding="utf-8")) == header.split(",")


def test_the_readme_lists_every_figure_the_run_writes(seed_out, seed_figure_keys):
    from rrp_pin.outputs.plots import PLOT_FILES

    documented = _readme_figures(README.read_text(encoding="utf-8"))
    assert list(documented) == seed_figure_keys
    assert sorted(documented.values()) == sorted(p.name for p in seed_out.glob("*.png"))
    assert documented == {key: PLOT_FILES[key] for key in seed_figure_keys}
    count = re.search(r"^- (\w+) figures", _section(README.read_text(), "Quick start"), re.M)
    words = ["Four", "Five", "Six", "Seven", "Eight", "Nine", "Ten", "Eleven", "Twelve"]
    assert count is not None
    assert words.index(count[1]) + 4 == len(seed_figure_keys)


@pytest.mark.parametrize("where", ["README.md", "docs/*.md", "docs/quickstart.ipynb"])
def test_every_make_figures_comment_names_every_figure(where, seed_figure_keys):
    if where.endswith(".ipynb"):
        code = _notebook_code()
    else:
        code = "\n".join(p.read_text(encoding="utf-8") for p in sorted(ROOT.glob(where)))
    for keys in _figure_key_comments(code):
        assert keys == seed_figure_keys


def test_the_readme_names_every_file_of_the_seed_run_and_every_summary_key(seed_out):
    quick_start = _section(README.read_text(encoding="utf-8"), "Quick start")
    named = set(re.findall(r"`([\w.-]+\.\w+)`", quick_start))
    written = {p.name for p in seed_out.iterdir()} | {"scene.png"}  # the run had no still
    assert written - named == set()
    summary = json.loads((seed_out / "summary.json").read_text(encoding="utf-8"))
    item = _list_item(quick_start, "`summary.json`")
    assert [k for k in re.findall(r"`(\w+)`", item) if k in summary] == list(summary)


def _readme_toml() -> str:
    text = README.read_text(encoding="utf-8")
    after = text[text.index("This file is the seed case itself") :]
    return re.search(r"```toml\n(.*?)```", after, flags=re.DOTALL)[1]


def test_the_readmes_explicit_config_is_exactly_the_seed_case(seed_analysis):
    from rrp_pin.config.parse import parse_config

    case = parse_config(tomllib.loads(_readme_toml()), "README.md")
    seed = rrp_pin.seed_case()
    start, end = seed.task().points_m
    assert case == dataclasses.replace(seed, start_m=tuple(start), end_m=tuple(end))
    np.testing.assert_array_equal(case.task().points_m, seed.task().points_m)
    mine = rrp_pin.analyze(case)
    for (name, values), (seed_name, seed_values) in zip(
        mine.columns(), seed_analysis.columns(), strict=True
    ):
        assert name == seed_name
        np.testing.assert_array_equal(values, seed_values, err_msg=name)


def test_the_readmes_quasi_static_figures_are_a_runs(seed_analysis):
    text = " ".join(README.read_text(encoding="utf-8").split())
    match = re.search(
        r"\(the seed case: (`\w+` at [\d.]+ %, 1 % at [\d.]+x) the speed; the UR5 example: "
        r"(`\w+` at [\d.]+ %, 1 % at [\d.]+x) the speed, (.+?) loaded only by the motion, "
        r"(.+?) left out\)",
        text,
    )
    assert match is not None
    ur5 = rrp_pin.analyze(DOCS / "examples" / "ur5.toml").quasi_static
    for verdict, qs in ((match[1], seed_analysis.quasi_static), (match[2], ur5)):
        joint, percent, speedup = re.fullmatch(
            r"`(\w+)` at ([\d.]+) %, 1 % at ([\d.]+)x", verdict
        ).groups()
        worst = int(np.nanargmax(qs.share))
        assert joint == qs.joint_names[worst]
        assert float(percent) == round(100 * qs.share[worst], len(percent.partition(".")[2]))
        assert float(speedup) == round(qs.speedup_1pct, len(speedup.partition(".")[2]))
    moved_only = [n for n in ur5.unloaded_but_moved if n not in ur5.lightly_loaded]
    assert re.findall(r"`(\w+)`", match[3]) == moved_only
    assert re.findall(r"`(\w+)`", match[4]) == list(ur5.lightly_loaded)


def test_the_quick_start_names_exactly_make_analyze_and_make_test():
    for page in (README, DOCS / "index.md"):
        text = page.read_text(encoding="utf-8")
        heading = "Quick start" if page == README else "Start here"
        commands = re.findall(r"^    (make \w+)", _section(text, heading), flags=re.MULTILINE)
        assert commands == ["make analyze", "make test"], page.name


def _dotted_names(text: str) -> set[str]:
    return set(re.findall(r"\brrp_pin(?:\.\w+)+", text))


def _resolve(dotted: str) -> object:
    """The object a dotted name ``rrp_pin.a.b.C`` names (import the longest module prefix)."""
    parts = dotted.split(".")
    for cut in range(len(parts), 0, -1):
        try:
            target = importlib.import_module(".".join(parts[:cut]))
        except ModuleNotFoundError:
            continue
        for attribute in parts[cut:]:
            target = getattr(target, attribute)
        return target
    raise AssertionError(dotted)


@pytest.mark.parametrize("page", [*PAGES, DOCS / "quickstart.ipynb"], ids=lambda p: p.name)
def test_every_rrp_pin_name_in_the_docs_exists(page):
    text = page.read_text(encoding="utf-8")
    for dotted in sorted(_dotted_names(text)):
        try:
            _resolve(dotted)
        except AttributeError:
            pytest.fail(f"{page.name} names {dotted}, which does not exist")
    # rrp_pin.X: X is exported (or a subpackage), not only reachable by chance
    for name in re.findall(r"\brrp_pin\.(\w+)\b(?!\.)", text):
        module = importlib.util.find_spec(f"rrp_pin.{name}") if name.islower() else None
        assert name in rrp_pin.__all__ or module is not None, f"{page.name}: rrp_pin.{name}"


def test_the_api_page_says_where_what_rrp_pin_does_not_export():
    text = (DOCS / "api.md").read_text(encoding="utf-8")
    prose = "\n".join(line for line in text.splitlines() if not line.startswith(("::: ", "    ")))
    assert "Everything here is importable from `rrp_pin`" in prose
    exported = [getattr(rrp_pin, name) for name in rrp_pin.__all__]
    for path in re.findall(r"^::: (\S+)", text, flags=re.MULTILINE):
        target = _resolve(path)
        if isinstance(target, types.ModuleType) or any(target is e for e in exported):
            continue
        assert f"`{path}`" in prose, f"api.md renders {path}, not exported from rrp_pin"


_REPO_PATH = re.compile(r"(?<![\w/.-])((?:rrp_pin|tests|scripts|urdf|docs|\.ci)/[\w./*-]*)")


def _repo_paths(text: str) -> set[str]:
    return {p.rstrip(".,;:") for p in _REPO_PATH.findall(text)}


@pytest.mark.parametrize("page", PAGES, ids=lambda p: p.name)
def test_every_repo_path_the_docs_name_exists(page):
    package_dirs = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["tool"][
        "setuptools"
    ]["package-dir"]
    installed = {
        name.replace(".", "/") + "/": folder + "/" for name, folder in package_dirs.items()
    }
    for path in sorted(_repo_paths(page.read_text(encoding="utf-8"))):
        for package, folder in installed.items():  # rrp_pin/urdf/ is installed from urdf/
            if path.startswith(package):
                path = folder + path[len(package) :]
        assert list(ROOT.glob(path)), f"{page.name} names {path}, which does not exist"


def test_the_home_page_lists_every_page_of_the_site_in_order():
    nav = _mkdocs_config()["nav"]
    expected = [(t, f) for entry in nav for t, f in entry.items() if f != "index.md"]
    pages = _section((DOCS / "index.md").read_text(encoding="utf-8"), "Pages")
    listed_pages = re.findall(
        r"^- \[([^\]]+)\]\((\w[\w-]*\.(?:md|ipynb))\)", pages, flags=re.MULTILINE
    )
    assert listed_pages == expected
    readme = _section(README.read_text(encoding="utf-8"), "Documentation")
    listed = set(re.findall(r"\]\(docs/([\w-]+\.(?:md|ipynb))\)", readme))
    assert listed == {f for _, f in expected}


def _requirement_name(requirement: str) -> str:
    return re.match(r"[A-Za-z0-9._-]+", requirement)[0].lower().replace("_", "-")


def _declared_dependencies() -> dict[str, str]:
    """Each dependency of pyproject.toml -> "core" or "`<extra>` extra" (core wins)."""
    project = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]
    out = {}
    for extra, requirements in project["optional-dependencies"].items():
        for requirement in requirements:
            name = _requirement_name(requirement)
            if name != project["name"]:
                out.setdefault(name, f"`{extra}` extra")
    for requirement in project["dependencies"]:
        out[_requirement_name(requirement)] = "core"
    return out


def test_the_dependency_table_is_pyprojects():
    documented = {}
    for package, installed_by, what_for in _table_rows(README, "package"):
        assert what_for, package
        for name in re.findall(r"`([\w.-]+)(?:\[\w+\])?`", package):
            documented[name.lower()] = installed_by
    declared = _declared_dependencies()
    assert documented == declared
    assert declared["pandas"] == "core"  # the notebook and Analysis.to_dataframe need it


def test_the_notebook_runs_on_what_make_analyze_installs():
    """Every package the notebook imports is a core dependency (IPython comes with Jupyter)."""
    distributions = importlib.metadata.packages_distributions()
    core = {k for k, v in _declared_dependencies().items() if v == "core"}
    for node in ast.walk(ast.parse(_notebook_code())):
        if isinstance(node, ast.Import | ast.ImportFrom):
            names = [a.name for a in node.names] if isinstance(node, ast.Import) else [node.module]
            for top in {name.split(".")[0] for name in names}:
                if top in sys.stdlib_module_names or top in ("rrp_pin", "IPython"):
                    continue
                provided = {d.lower() for d in distributions.get(top, [top])}
                assert provided & core, f"the notebook imports {top}, not a core dependency"


def test_the_readmes_layout_names_every_module_of_the_package():
    text = _section(README.read_text(encoding="utf-8"), "Layout")
    block = "\n".join(line for line in text.splitlines() if line.startswith("    "))
    package = Path(rrp_pin.__file__).parent
    listed = {f"{name}.py" for name in re.findall(r"\b(\w+)\.py\b", block)}
    assert listed == {p.name for p in package.glob("*.py")} - {"__init__.py"}
    for folder, names in re.findall(r"^      (\w+)/ +(.*?):", block, re.MULTILINE | re.DOTALL):
        modules = {p.stem for p in (package / folder).glob("*.py")} - {"__init__"}
        modules |= {p.parent.name for p in (package / folder).glob("*/__init__.py")}
        assert set(re.split(r"[,\s]+", names.strip())) == modules, folder
    folders = {p.name for p in package.iterdir() if p.is_dir() and p.name != "__pycache__"}
    assert set(re.findall(r"^      (\w+)/", block, re.MULTILINE)) == folders


def _usage_columns(joints: tuple[str, ...], prismatic: tuple[bool, ...]) -> list[str]:
    """The column table of usage.md expanded for these joints (``<j>`` each joint in turn).

    A cell ``a_<j>_Nm`` names ``_N`` for a prismatic joint; ``x_<j>_rad`` or ``x_<j>_m``
    (or ``_m``) names its second form for one.
    """
    out = []
    for cell, *_ in _table_rows(DOCS / "usage.md", "columns"):
        names = re.findall(r"`([^`]+)`", cell)
        if "<j>" not in names[0]:
            out += [n.strip() for name in names for n in name.split(",")]
            continue
        revolute = names[0]
        if len(names) > 1:
            other = names[1]
            linear = other if "<j>" in other else revolute.rsplit("_", 1)[0] + other
        else:
            linear = revolute[: -len("_Nm")] + "_N" if revolute.endswith("_Nm") else revolute
        for joint, is_prismatic in zip(joints, prismatic, strict=True):
            out.append((linear if is_prismatic else revolute).replace("<j>", joint))
    return out


def test_the_usage_pages_columns_are_the_seed_runs(seed_out, seed_analysis):
    header = (seed_out / "reactions.csv").read_text(encoding="utf-8").splitlines()[0]
    expanded = _usage_columns(seed_analysis.joint_names, seed_analysis.prismatic)
    assert expanded == header.split(",")


def test_the_usage_pages_outputs_are_the_files_of_a_run(seed_out):
    rows = _table_rows(DOCS / "usage.md", "file")
    named = {name for row in rows for name in re.findall(r"`([\w.-]+\.\w+)`", row[0])}
    assert {p.name for p in seed_out.iterdir()} | {"scene.png"} <= named
    text = (DOCS / "usage.md").read_text(encoding="utf-8")
    summary_row = next(line for line in text.splitlines() if line.startswith("| `summary.json`"))
    summary = json.loads((seed_out / "summary.json").read_text(encoding="utf-8"))
    keys = [k for k in re.findall(r"`(\w+)`", summary_row) if k in summary]
    assert list(dict.fromkeys(keys)) == list(summary)


def _default(function: object, parameter: str) -> object:
    import inspect

    return inspect.signature(function).parameters[parameter].default


def test_the_readmes_limits_are_the_codes():
    from rrp_pin import _validate
    from rrp_pin.outputs import figure_parts, scene
    from rrp_pin.outputs.report import tables as report_tables
    from rrp_pin.robot import statics
    from rrp_pin.symbolic.exact import ExactNumbers

    near_axis = _default(rrp_pin.analyze, "near_axis_fraction")
    text = " ".join(README.read_text(encoding="utf-8").split())
    limits = {
        r"closer than ([\d.]+) % of `s3_max`": 100 * near_axis,
        r"coordinate over ([\d.]+) m is taken for millimetres": _validate.MAX_LENGTH_M,
        r"an angle within ([\de.-]+) rad of a multiple": ExactNumbers().snap_tol_rad,
        r"within the budget \(([\d.]+) s;": _default(rrp_pin.equations, "budget_s"),
        r"From (\d+) configurations on": statics.BATCH_MIN,
        r"keeps at most (\d+) key frames": scene.MAX_KEY_FRAMES,
        r"over (\d+) samples its tables show": report_tables.MAX_TABLE_ROWS,
        r"draw at most about (\d+) samples": figure_parts.MAX_PLOTTED,
    }
    for pattern, value in limits.items():
        found = re.search(pattern, text)
        assert found is not None, pattern
        assert float(found[1]) == pytest.approx(value, rel=1e-12), pattern


def test_the_theorys_holding_example_is_the_seed_runs(seed_analysis):
    text = (DOCS / "theory.md").read_text(encoding="utf-8")
    found = re.search(r"= \+([\d.]+) N·mm for the seed's 3 kg link of 125 mm", text)
    assert found is not None
    assert seed_analysis.t_s[0] == 0.0  # at home: link 3 out horizontally
    assert float(found[1]) == round(1e3 * seed_analysis.gravity[0, 1], 1)


def _python_blocks() -> list[tuple[str, int, str]]:
    out = []
    for page in PAGES:
        blocks = re.findall(r"```python\n(.*?)```", page.read_text(encoding="utf-8"), re.DOTALL)
        out += [(page.name, i, code) for i, code in enumerate(blocks)]
    return out


@pytest.mark.parametrize(("page", "index", "code"), _python_blocks(), ids=lambda v: str(v)[:12])
def test_every_python_example_of_the_docs_runs_as_pasted(page, index, code, tmp_path, monkeypatch):
    import matplotlib.pyplot as plt

    monkeypatch.chdir(tmp_path)  # the examples write into the working folder
    try:
        exec(
            compile(code, f"{page} python block {index}", "exec"), {}
        )  # as pasted: no imports given
    finally:
        plt.close("all")


def test_the_usage_pages_options_are_the_command_lines(capsys):
    from rrp_pin.cli import main

    with pytest.raises(SystemExit):
        main(["--help"])
    options = set(re.findall(r"(?<![\w-])(--[a-z][\w-]*)", capsys.readouterr().out)) - {"--help"}
    rows = _table_rows(DOCS / "usage.md", "option")
    documented = [row[0].strip("`").split()[0] for row in rows]
    assert sorted(documented) == sorted(options)
    synopsis = _section((DOCS / "usage.md").read_text(encoding="utf-8"), "The command")
    assert set(re.findall(r"\[(--[\w-]+)", synopsis)) | {"--list-robots"} == set(documented)


_SPHINX_ROLE = re.compile(r":(?:func|class|meth|mod|data|attr|exc|obj|const):(?=`|<code>)")


def test_no_page_of_the_site_shows_a_sphinx_role(site):
    """Cross-references are mkdocstrings' (``[`Case`][rrp_pin.Case]``), so none shows as text.

    A Sphinx role (``:func:`analyze```) is not MkDocs syntax: it would show raw on the page.
    """
    found = {}
    for page in _built_pages(site):
        text = page.read_text(encoding="utf-8")
        text = re.sub(r"<(script|style)\b.*?</\1>", "", text, flags=re.DOTALL)
        roles = _SPHINX_ROLE.findall(text)
        if roles:
            found[page.name] = len(roles)
    assert found == {}
