"""The docs cannot drift: config reference, xacro args, API names, links, and the notebook."""

from __future__ import annotations

import dataclasses
import importlib
import re
import types
import xml.dom.minidom
from pathlib import Path

import nbclient
import nbformat
import pytest

import rrp_pin
from rrp_pin.case import Case
from rrp_pin.config import SCHEMA
from rrp_pin.model import ArmParams, xacro_file
from rrp_pin.model.robot import RobotSpec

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


def test_the_docs_site_lists_every_page_and_builds_from_the_docs_folder():
    import yaml

    config = yaml.safe_load((ROOT / "mkdocs.yml").read_text(encoding="utf-8"))
    pages = sorted(next(iter(entry.values())) for entry in config["nav"])
    assert pages == sorted(p.name for p in DOCS.glob("*.md"))
    assert config["strict"] is True


@pytest.mark.parametrize("page", sorted([*DOCS.glob("*.md"), ROOT / "README.md"]), ids=str)
def test_relative_links_resolve(page):
    for target in re.findall(r"\]\(([^)#:]+)\)", page.read_text(encoding="utf-8")):
        assert (page.parent / target).exists(), f"{page.name} links to missing {target}"


def test_the_notebook_is_committed_without_outputs_and_runs():
    path = DOCS / "quickstart.ipynb"
    notebook = nbformat.read(path, as_version=4)
    code = [c for c in notebook.cells if c.cell_type == "code"]
    assert all(c.outputs == [] and c.execution_count is None for c in code)
    sources = "".join(c.source for c in code)
    assert "iframe" not in sources
    assert "|---" not in sources
    nbclient.NotebookClient(
        notebook, timeout=300, kernel_name="python3", resources={"metadata": {"path": DOCS}}
    ).execute()
    outputs = [o for c in code for o in c.outputs]
    assert not [o for o in outputs if o.output_type == "error"]
    kinds = {key for o in outputs for key in o.get("data", {})}
    assert {"text/markdown", "image/png", "text/html"} <= kinds
    text = "".join(o.get("text", "") for o in outputs)
    assert "27 samples; T = 2.38 s" in text
    assert "m3 = 6 kg: peak gravity τ2 3678.8 N·mm" in text
