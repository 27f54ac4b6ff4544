"""SymPy results as display math for the book: aligned equations, derivatives as dots.

:func:`typeset` renders expressions, equations and dicts of them as one aligned block
(``IPython.display.Math``), wrapped to fit a phone's screen; :func:`dot_notation` writes
time derivatives as dots and the multiple-scales derivatives as the paper's ``D_n``.
SymPy and IPython are imported when a function is called.
"""

from __future__ import annotations

__all__ = ["dot_notation", "typeset", "LINE_CHARS", "PHONE_CHARS"]


def _index_of(var) -> str | None:
    """``"1"`` for the slow time ``T_1`` (a Symbol named ``T_1``), else None."""
    name = getattr(var, "name", "")
    return name[2:] if name.startswith("T_") and name[2:].isdigit() else None


def _operator_symbol(name: str):
    """A symbol printed as ``name`` but bracketed when raised to a power.

    ``(D_0 x_1)^2`` must not read as ``D_0 (x_1^2)``.
    """
    import sympy as sp
    from sympy.printing.precedence import PRECEDENCE

    cls = _OPERATOR_CLASS.get("cls")
    if cls is None:

        class OperatorSymbol(sp.Symbol):
            precedence = PRECEDENCE["Mul"]

        cls = _OPERATOR_CLASS["cls"] = OperatorSymbol
    return cls(name)


_OPERATOR_CLASS: dict = {}


def dot_notation(expr):
    r"""Compact notation for derivatives of unknown functions, for display.

    ``q(t)`` and its time derivatives become ``q``, ``\dot q``, ``\ddot q``.
    Functions of the slow times ``T_0, T_1, ...`` of the multiple-scales
    method become plain letters, and their partial derivatives the paper's
    operators: ``∂²x₁/∂T₀²`` is ``D_0^2 x_1`` and ``∂²x₁/∂T₁∂T₀`` is
    ``D_1 D_0 x_1``. Works on expressions, equations, matrices, dicts and
    lists of them.
    """
    import sympy as sp

    if isinstance(expr, dict):
        return {k: dot_notation(v) for k, v in expr.items()}
    if isinstance(expr, (list, tuple)):
        return type(expr)(dot_notation(v) for v in expr)
    if not isinstance(expr, sp.Basic):
        return expr
    rule = {}
    for d in expr.atoms(sp.Derivative):
        f = d.expr
        if not isinstance(f, sp.core.function.AppliedUndef):
            continue
        name = sp.latex(sp.Symbol(f.func.__name__))
        n = d.derivative_count
        if len(f.args) == 1 and set(d.variables) == {f.args[0]} and _index_of(f.args[0]) is None:
            accent = {1: r"\dot", 2: r"\ddot", 3: r"\dddot"}.get(n)
            rule[d] = sp.Symbol(accent + "{" + name + "}" if accent else f"{name}^{{({n})}}")
        elif all(_index_of(v) is not None for v, _ in d.variable_count):
            ops = []
            for v, c in sorted(d.variable_count, key=lambda vc: -int(_index_of(vc[0]))):
                op = r"\mathrm{D}_{" + _index_of(v) + "}"
                ops.append(op if c == 1 else f"{op}^{{{c}}}")
            rule[d] = _operator_symbol(" ".join(ops) + " " + name)
    out = expr.xreplace(rule)
    funcs = {
        f: sp.Symbol(f.func.__name__)
        for f in out.atoms(sp.core.function.AppliedUndef)
        if all(isinstance(v, sp.Symbol) for v in f.args)
        and (len(f.args) == 1 or all(_index_of(v) is not None for v in f.args))
    }
    return out.xreplace(funcs)


class _Pair:
    """An unevaluated ``lhs = rhs`` (``sympy.Eq`` of a matrix evaluates to a bool)."""

    def __init__(self, lhs, rhs):
        self.lhs, self.rhs = lhs, rhs


#: A wrapped line is also broken before a term that would take it past this many
#: characters of LaTeX source (a rough measure of its printed width). It is the phone's
#: measure, :data:`PHONE_CHARS`, since every display must fit a 390 px screen.
LINE_CHARS = 100

#: Without ``wrap``, a sum whose LaTeX is longer than this many characters (about the width
#: of a 390 px phone's column, where the book's stylesheet shows display math at the size
#: of the text) is broken before the term that would take a line past it.
PHONE_CHARS = 100


def _latex_lines(expr, wrap):
    import sympy as sp

    if not isinstance(expr, sp.Add) or (wrap is None and len(sp.latex(expr)) <= PHONE_CHARS):
        return [sp.latex(expr)]
    limit = LINE_CHARS if wrap is not None else PHONE_CHARS
    wrap = wrap if wrap is not None else len(expr.args)
    terms = expr.as_ordered_terms()
    lines, cur, count = [], "", 0
    for k, term in enumerate(terms):
        tex = sp.latex(term)
        if k > 0:
            tex = tex if tex.startswith("-") else "+ " + tex
        if count and (count >= wrap or len(cur) + len(tex) > limit):
            lines.append(cur)
            cur, count = "", 0
        cur += " " + tex
        count += 1
    lines.append(cur)
    return lines


def typeset(
    items, *, names=None, wrap: int | None = None, dots: bool = True, hanging: bool = False
):
    """Typeset SymPy results as one aligned block of display math.

    Parameters
    ----------
    items : sympy expression, Eq, (lhs, rhs) pair, or a dict / list of them
        A bare expression ``e`` is shown as ``e = 0``; an ``Eq`` or a pair
        ``(lhs, rhs)`` as ``lhs = rhs`` (aligned at the ``=``, the right
        side wrapped; use a pair for matrices, which ``Eq`` would compare).
        Dict keys label the lines: plain text, or LaTeX between ``$`` signs.
    names : sequence of str, optional
        Labels for a list (LaTeX allowed).
    wrap : int, optional
        Break a long sum after this many terms per line. By default a sum whose LaTeX
        is longer than :data:`PHONE_CHARS` is broken before the term that would take a
        line past it, so that it fits a phone's screen.
    dots : bool
        Use dot notation for time derivatives (:func:`dot_notation`).
    hanging : bool
        Put the right side of each equation on the lines below its left
        side, indented, instead of aligning at the ``=`` (for equations too
        wide for the page even when wrapped).

    Returns
    -------
    IPython.display.Math
        Renders with MathJax in the book and in Jupyter.
    """
    import sympy as sp
    from IPython.display import Math

    if isinstance(items, dict):
        names, items = list(items.keys()), list(items.values())
    elif not isinstance(items, list):
        items = [items]
    if dots:
        items = [
            tuple(dot_notation(list(v))) if isinstance(v, tuple) else dot_notation(v) for v in items
        ]
    rows = []
    for k, item in enumerate(items):
        label = ""
        if names is not None:
            nm = str(names[k])
            label = (nm.replace("$", "") if "$" in nm else rf"\text{{{nm}:}}") + r"\quad "
        if isinstance(item, tuple) and len(item) == 2:  # (lhs, rhs), e.g. a matrix
            item = _Pair(*item)
        if isinstance(item, (sp.Equality, _Pair)) and hanging:  # lhs = / rhs lines below
            lines = _latex_lines(item.rhs, wrap)
            rows.append(f"& {label}{sp.latex(item.lhs)} =")
            rows.extend(f"& \\qquad {ln}" for ln in lines)
            continue
        if isinstance(item, (sp.Equality, _Pair)):  # lhs = (wrapped) rhs, aligned at "="
            lines = _latex_lines(item.rhs, wrap)
            rows.append(f"{label}{sp.latex(item.lhs)} &= {lines[0]}")
        else:  # (wrapped) expression = 0
            lines = _latex_lines(item, wrap)
            lines[-1] += " = 0"
            rows.append(f"{label}& {lines[0]}")
        rows.extend(f"& \\qquad {ln}" for ln in lines[1:])
    return Math(r"\begin{aligned}" + r" \\ ".join(rows) + r"\end{aligned}")
