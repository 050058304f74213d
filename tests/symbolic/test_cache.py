import subprocess
import sys

import pytest

import rrp_pin
from rrp_pin.symbolic import cache
from rrp_pin.symbolic.cache import CACHE_ENV, cache_folder, rrp_equations_text
from rrp_pin.symbolic.text import text_of


@pytest.fixture
def folder(tmp_path, monkeypatch):
    monkeypatch.setenv(CACHE_ENV, str(tmp_path / "cache"))
    return tmp_path / "cache"


def test_a_miss_derives_and_stores_and_a_hit_is_a_fresh_derivation_with_its_values(
    folder, seed_arm, offset_arm
):
    first = rrp_equations_text(seed_arm)
    (stored,) = folder.glob("rrp-equations-*.json")
    assert first == text_of(rrp_pin.equations(seed_arm))
    again = rrp_equations_text(offset_arm)
    assert again == text_of(rrp_pin.equations(offset_arm))
    assert list(folder.glob("rrp-equations-*.json")) == [stored]


def test_a_warm_cache_answers_without_sympy(folder, seed_arm):
    rrp_equations_text(seed_arm)
    probe = (
        "import sys, rrp_pin; from rrp_pin.symbolic.cache import rrp_equations_text; "
        "text = rrp_equations_text(rrp_pin.build_arm(m3=4.0)); "
        "print(text.values['m3'], 'sympy' in sys.modules)"
    )
    result = subprocess.run(
        [sys.executable, "-c", probe], capture_output=True, text=True, check=True
    )
    assert result.stdout.split() == ["4.0", "False"]


def test_the_key_changes_with_the_moment_and_the_model(monkeypatch, tmp_path):
    plain, with_moment = cache._key(False), cache._key(True)
    assert plain != with_moment
    other = tmp_path / "other.xacro"
    other.write_bytes(cache.xacro_file().read_bytes() + b"<!-- changed -->")
    monkeypatch.setattr(cache, "xacro_file", lambda: other)
    assert cache._key(False) not in (plain, with_moment)


def test_a_broken_or_unwritable_cache_is_ignored(folder, seed_arm, tmp_path, monkeypatch):
    expected = rrp_equations_text(seed_arm)
    derivations = []

    class Derived:  # stands for a fresh derivation: only the cache's handling is tested
        def check(self) -> None:
            derivations.append(1)

    module = sys.modules["rrp_pin.symbolic.equations"]  # the package exports its function
    monkeypatch.setattr(module, "equations", lambda *_a, **_k: Derived())
    monkeypatch.setattr(cache, "text_of", lambda _eqs: expected)
    (stored,) = folder.glob("*.json")
    stored.write_text("{broken")
    assert rrp_equations_text(seed_arm) == expected
    assert derivations == [1]
    assert stored.read_text() == expected.to_json()
    blocker = tmp_path / "a-file"
    blocker.write_text("")
    monkeypatch.setenv(CACHE_ENV, str(blocker / "cache"))
    assert rrp_equations_text(seed_arm) == expected
    assert derivations == [1, 1]


def test_the_folder_follows_the_environment(monkeypatch, tmp_path):
    monkeypatch.setenv(CACHE_ENV, str(tmp_path / "here"))
    assert cache_folder() == tmp_path / "here"
    monkeypatch.delenv(CACHE_ENV)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    assert cache_folder() == tmp_path / "xdg" / "rrp-pin"
