"""The RRP arm's equations derived once, then read from a cache by every later run.

With its parameters as symbols, the RRP arm's equations do not depend on its dimensions
or masses: only on the xacro model, the code that derives them and SymPy. So the text of
a derivation (:class:`~rrp_pin.symbolic.text.EquationsText`) is kept as JSON under a key
made of those (a hash of the xacro file, of every module of :mod:`rrp_pin.symbolic`, of
the rrp-pin and SymPy versions, and of the options), and a later run fills in its own
values without importing SymPy. The folder is ``$RRP_PIN_CACHE``, else
``$XDG_CACHE_HOME/rrp-pin``, else ``~/.cache/rrp-pin``; a cache that cannot be read or
written is ignored.
"""

from __future__ import annotations

import hashlib
import os
import tempfile
from importlib import metadata
from pathlib import Path

from rrp_pin.model.arm import Arm
from rrp_pin.model.robot import Robot
from rrp_pin.model.xacro import xacro_file
from rrp_pin.symbolic.sources import rrp_values
from rrp_pin.symbolic.text import EquationsText, text_of

__all__ = ["CACHE_ENV", "cache_folder", "derived_text", "rrp_equations_text"]

CACHE_ENV = "RRP_PIN_CACHE"
"""Environment variable naming the cache folder."""

_SOURCES = Path(__file__).resolve().parent


def cache_folder() -> Path:
    """Where cached derivations are kept (see the module docstring)."""
    named = os.environ.get(CACHE_ENV)
    if named:
        return Path(named)
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "rrp-pin"


def _key(moment: bool) -> str:
    digest = hashlib.sha256()
    digest.update(xacro_file().read_bytes())
    for path in sorted(_SOURCES.glob("*.py")):
        digest.update(path.name.encode() + b"\0" + path.read_bytes())
    for package in ("rrp-pin", "sympy"):
        try:
            digest.update(f"{package}={metadata.version(package)}".encode())
        except metadata.PackageNotFoundError:
            digest.update(f"{package}=?".encode())
    digest.update(b"moment" if moment else b"no moment")
    return digest.hexdigest()[:32]


def rrp_equations_text(arm: Arm, *, moment: bool = False) -> EquationsText:
    """The text of the RRP arm's equations with ``arm``'s values, derived at most once.

    A cache miss derives them (:func:`rrp_pin.equations`, checked) and stores the text.
    """
    path = cache_folder() / f"rrp-equations-{_key(moment)}.json"
    try:
        cached = EquationsText.from_json(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        cached = None
    if cached is not None:
        return cached.with_values(rrp_values(arm))
    text = derived_text(arm, moment=moment)
    _store(path, text.to_json())
    return text


def derived_text(arm: Arm | Robot, *, moment: bool = False) -> EquationsText:
    """The text of ``arm``'s equations, derived now (:func:`rrp_pin.equations`) and checked.

    Raises
    ------
    ResultCheckError
        If a printed line is not the derived expression.
    """
    from rrp_pin.symbolic.equations import equations

    eqs = equations(arm, moment=moment)
    eqs.check()
    return text_of(eqs)


def _store(path: Path, text: str) -> None:
    """Write ``text`` to ``path`` atomically; give up quietly if the folder is not writable."""
    temporary = None
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        with tempfile.NamedTemporaryFile(
            "w", dir=path.parent, prefix=".tmp-", suffix=".json", delete=False, encoding="utf-8"
        ) as stream:
            temporary = Path(stream.name)
            stream.write(text)
        os.replace(temporary, path)
    except OSError:
        if temporary is not None:
            temporary.unlink(missing_ok=True)
