r"""A reader of the LaTeX rrp-pin prints, written for the tests from the notation alone.

It knows the report's notation (``\mathrm{C}_{23}`` is ``cos(theta2 + theta3)``, a
decimal is the exact rational it writes) and the few constructs SymPy's printer uses
(``\frac``, ``\left( \right)``, powers, ``\cdot 10^{-5}``, ``\sin{\left(x \right)}``),
and nothing of rrp-pin's printer: so reading a printed line back and comparing it with
the expression tests the printing.
"""

from __future__ import annotations

import re

import sympy

_FIXED = (r"\left(", r"\right)", r"\frac", r"\cdot", r"\sqrt", r"\pi", "{", "}", "^", "+", "-")


class LatexReader:
    """Reads one right-hand side, given the LaTeX name of each symbol and the angles."""

    def __init__(self, names: dict[sympy.Symbol, str], angles: list[sympy.Symbol]) -> None:
        self.by_name = {latex: symbol for symbol, latex in names.items()}
        self.angles = angles
        words = sorted(self.by_name, key=len, reverse=True)
        pattern = "|".join(
            [
                r"\\mathrm\{[CS]\}_\{[0-9,]+\}",
                r"\\(?:sin|cos)",
                *(re.escape(w) for w in words),
                *(re.escape(f) for f in _FIXED),
                r"[0-9]+(?:\.[0-9]+)?",
            ]
        )
        self.token = re.compile(pattern)

    def read(self, text: str) -> sympy.Expr:
        """The expression ``text`` writes."""
        self.tokens = self._tokens(text)
        self.at = 0
        value = self._sum()
        if self.at != len(self.tokens):
            raise ValueError(f"unread: {self.tokens[self.at :]}")
        return value

    def _tokens(self, text: str) -> list[str]:
        out, at = [], 0
        while at < len(text):
            if text[at].isspace():
                at += 1
                continue
            match = self.token.match(text, at)
            if match is None:
                raise ValueError(f"cannot read {text[at : at + 20]!r}")
            out.append(match.group())
            at = match.end()
        return out

    def _peek(self) -> str | None:
        return self.tokens[self.at] if self.at < len(self.tokens) else None

    def _take(self, expected: str | None = None) -> str:
        token = self.tokens[self.at]
        if expected is not None and token != expected:
            raise ValueError(f"expected {expected}, read {token}")
        self.at += 1
        return token

    def _sum(self) -> sympy.Expr:
        total = sympy.Integer(0)
        sign = 1
        if self._peek() == "-":
            self._take()
            sign = -1
        total += sign * self._product()
        while self._peek() in ("+", "-"):
            sign = 1 if self._take() == "+" else -1
            total += sign * self._product()
        return total

    def _product(self) -> sympy.Expr:
        value = self._power()
        while self._peek() not in (None, "+", "-", "}", r"\right)"):
            if self._peek() == r"\cdot":
                self._take()
            value *= self._power()
        return value

    def _power(self) -> sympy.Expr:
        base = self._atom()
        if self._peek() == "^":
            self._take()
            self._take("{")
            exponent = self._sum()
            self._take("}")
            return base**exponent
        return base

    def _group(self) -> sympy.Expr:
        self._take("{")
        value = self._sum()
        self._take("}")
        return value

    def _atom(self) -> sympy.Expr:
        token = self._take()
        if token == r"\left(":
            value = self._sum()
            self._take(r"\right)")
            return value
        if token == r"\frac":
            return self._group() / self._group()
        if token == r"\sqrt":
            return sympy.sqrt(self._group())
        if token == r"\pi":
            return sympy.pi
        if token in (r"\sin", r"\cos"):
            function = sympy.sin if token == r"\sin" else sympy.cos
            self._take("{")
            self._take(r"\left(")
            value = self._sum()
            self._take(r"\right)")
            self._take("}")
            return function(value)
        if token.startswith(r"\mathrm"):
            function = sympy.cos if token[8] == "C" else sympy.sin
            digits = token[token.index("_{") + 2 : -1]
            indices = digits.split(",") if "," in digits else list(digits)
            return function(sum(self.angles[int(i) - 1] for i in indices))
        if token in self.by_name:
            return self.by_name[token]
        if token[0].isdigit():
            return sympy.Rational(token)
        raise ValueError(f"unexpected {token}")
