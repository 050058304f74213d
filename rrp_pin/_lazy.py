"""Exports imported on first use: a package's ``__getattr__`` (PEP 562) from a name map."""

from __future__ import annotations

import importlib
from collections.abc import Callable, Mapping
from typing import Any

__all__ = ["lazy_exports"]


def lazy_exports(
    package: str, exports: Mapping[str, str], namespace: dict[str, Any]
) -> Callable[[str], object]:
    """A module ``__getattr__`` that imports ``exports[name]`` when ``name`` is first used.

    Parameters
    ----------
    package
        The package's name, for the error of an unknown name.
    exports
        Each exported name's module.
    namespace
        The package's ``globals()``: a name, once imported, is kept there.
    """

    def __getattr__(name: str) -> object:  # noqa: N807 (the module hook's own name)
        if name not in exports:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        value = getattr(importlib.import_module(exports[name]), name)
        namespace[name] = value
        return value

    return __getattr__
