"""Where the SymPy derivation and the printed paper differ.

Two lists, as data for the book's errata page:

:data:`ERRATA`
    Real discrepancies: a printed equation that the derivation contradicts
    (a factor, a dropped term). Later equations may or may not inherit them;
    the ``note`` says which.
:data:`APPROXIMATIONS`
    Places where the paper silently truncates at first order in ``kappa``
    (or in ``kappa, a**2, b**2``). The derivation in
    :mod:`pendulum.multiscale` keeps the exact ``kappa`` dependence; the
    printed forms agree with it to the stated order. Not errors, but they
    matter numerically (see the ``note`` of ``sigma_x``).

Each entry names the paper's equation label, the printed form and the
derived one (LaTeX), and the pytest node id of the test that proves the
derived form (``tests/test_errata.py`` checks those tests exist).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

__all__ = ["Erratum", "ERRATA", "APPROXIMATIONS", "all_entries", "as_markdown"]

_MS = "tests/test_multiscale.py::"
_LG = "tests/test_lagrangian.py::"


@dataclass(frozen=True)
class Erratum:
    """One difference between a printed equation and the derivation.

    Attributes
    ----------
    label : str
        The paper's ``\\label`` of the equation, e.g. ``"eq:to solve x3"``.
    printed : str
        What the paper prints (LaTeX, the differing part).
    derived : str
        What the derivation gives (LaTeX), with ``\\omega = \\sqrt{1-\\kappa}``.
    test : str
        Pytest node id of the test that proves ``derived``.
    kind : str
        ``"error"`` (a wrong factor or sign), ``"omission"`` (a dropped term)
        or ``"approximation"`` (a silent first-order truncation).
    note : str
        Consequences, in one or two sentences of Markdown: math in ``$...$``, and the
        paper's equations as ``{eq:label}``, which the book replaces by the printed
        number (:func:`pendulum.paper.eq`).
    """

    label: str
    printed: str
    derived: str
    test: str
    kind: str = "error"
    note: str = ""

    def as_dict(self) -> dict[str, str]:
        """The entry as a plain dict (for tables)."""
        return asdict(self)


ERRATA: tuple[Erratum, ...] = (
    Erratum(
        label="eq:to solve x3",
        printed=(
            r"(1-\kappa)\Big[(1-\kappa)A^3e^{i(3-\frac32\kappa)T_0}"
            r"+AB^2e^{i(3-\frac12\kappa)T_0}+\bar{A}B^2e^{i(1+\frac12\kappa)T_0}\Big]"
        ),
        derived=(
            r"2(1-\kappa)\Big[(1-\kappa)A^3e^{3i\omega T_0}"
            r"+AB^2e^{i(2+\omega)T_0}+\bar{A}B^2e^{i(2-\omega)T_0}\Big]"
        ),
        test=_MS + "test_erratum_to_solve_x3_factor_two",
        kind="error",
        note=(
            "A factor 2 is missing from the non-secular forcing of $x_3$. It is a misprint only: "
            r"the prefactor $(1-\kappa)/4$ of {eq:full x3} ($= 2(1-\kappa)/8$ with $A = a/2$) "
            "already contains it, so {eq:full x3}, {eq:short x3} and {eq:x & y final} are "
            "unaffected."
        ),
    ),
    Erratum(
        label="eq:2 order equation No.2",
        printed=r"-2i(1-\tfrac12\kappa)\,\mathrm{D}_1A\,e^{i(1-\frac12\kappa)T_0}",
        derived=r"-2i\omega\,\mathrm{D}_1A\,e^{i\omega T_0}+cc",
        test=_MS + "test_erratum_second_order_forcing_drops_cc",
        kind="omission",
        note=(
            "The right-hand sides of the second-order equations are printed without their "
            r"complex conjugate (the other equations of the section carry $+\,cc$). Harmless: "
            r"the secular condition $\mathrm{D}_1A = \mathrm{D}_1B = 0$ ({eq:D_1AB}) reads the "
            r"coefficient of $e^{i\omega T_0}$ only."
        ),
    ),
)


APPROXIMATIONS: tuple[Erratum, ...] = (
    Erratum(
        label="eq:two omegas",
        printed=(
            r"\lambda_-^2\simeq-(1-\kappa)\omega_y^2,\ "
            r"\lambda_+^2\simeq-\frac{1+\kappa}{\gamma}\omega_X^2"
        ),
        derived=(
            r"\lambda_\mp^2=\omega_y^2\,\frac{-(1+(1+\gamma)\kappa)\pm"
            r"\sqrt{(1+(1+\gamma)\kappa)^2-4\gamma\kappa}}{2\gamma\kappa}"
        ),
        test=_LG + "test_two_omegas_first_order_roots",
        kind="approximation",
        note=(
            "Stated in the paper as a first-order approximation; the exact roots agree to "
            r"$O(\kappa^2)$."
        ),
    ),
    Erratum(
        label="eq:1 order solution",
        printed=r"x_1=A\,e^{i(1-\frac12\kappa)T_0}+cc",
        derived=r"x_1=A\,e^{i\omega T_0}+cc,\quad\omega=\sqrt{1-\kappa}",
        test=_MS + "test_first_order_solution",
        kind="approximation",
        note=(
            r"The printed frequency solves $\mathrm{D}_0^2x_1+(1-\kappa)x_1=0$ only to first "
            r"order (residual $\tfrac14\kappa^2 x_1$)."
        ),
    ),
    Erratum(
        label="eq:to solve x3",
        printed=r"-2i(1-\tfrac12\kappa)\mathrm{D}_2A+2(1-2\kappa)A^2\bar{A}",
        derived=r"-2i\omega\,\mathrm{D}_2A+2(1-\kappa)^2A^2\bar{A}",
        test=_MS + "test_third_order_secular_coefficient",
        kind="approximation",
        note=r"The secular (resonant) coefficient agrees to first order in $\kappa$.",
    ),
    Erratum(
        label="eq:solve A",
        printed=r"-i(1-\tfrac12\kappa)\mathrm{D}_2A+(1-2\kappa)A^2\bar{A}=0",
        derived=r"-i\omega\,\mathrm{D}_2A+(1-\kappa)^2A^2\bar{A}=0",
        test=_MS + "test_secular_condition_eq_solve_A",
        kind="approximation",
        note=r"Half the secular coefficient above; agrees to first order in $\kappa$.",
    ),
    Erratum(
        label="eq:A",
        printed=r"\mathrm{D}_2\theta=-\tfrac14a_0^2(1-\tfrac32\kappa)",
        derived=r"\mathrm{D}_2\theta=-\tfrac14a_0^2(1-\kappa)^{3/2}",
        test=_MS + "test_polar_solution_eq_A",
        kind="approximation",
        note=(
            r"$(1-\kappa)^{3/2} = 1 - \tfrac32\kappa + O(\kappa^2)$, so the printed rate agrees "
            "with the derived one to first order."
        ),
    ),
    Erratum(
        label="eq:full x3",
        printed=(
            r"\sigma_x\equiv(1-\tfrac12\kappa)-\tfrac{1-\frac32\kappa}{4}\varepsilon^2a_0^2"
            r"\simeq1-\tfrac14\varepsilon^2a_0^2-\tfrac12\kappa"
        ),
        derived=r"\sigma_x=\sqrt{1-\kappa}-\tfrac14(1-\kappa)^{3/2}\varepsilon^2a_0^2",
        test=_MS + "test_slow_frequencies",
        kind="approximation",
        note=(
            r"The definition of $\sigma_x$ under {eq:full x3}. Agrees to first order; the error "
            r"$1 - \kappa/2 - \sqrt{1-\kappa} = \kappa^2/8 + \dots$ is $1.3\times10^{-3}$ at "
            r"$\kappa = 0.1$, i.e. 2.5 % of $\Delta\sigma$ there "
            "(`pendulum.multiscale.sigma_x(form='exact-kappa')` removes it; "
            "`tests/test_multiscale.py::test_kappa_sweep_against_numerics` measures both)."
        ),
    ),
    Erratum(
        label="eq:x & y final",
        printed=(
            r"\frac{(1-\kappa)ab^2}{2b^2-a^2-4\kappa},\ "
            r"\frac{(1-\kappa)a^2b}{2a^2-b^2+4\kappa}"
        ),
        derived=(
            r"\frac{(1-\kappa)ab^2}{2[1-\kappa-(2\sigma_y-\sigma_x)^2]},\ "
            r"\frac{(1-\kappa)a^2b}{2[1-(2\sigma_x-\sigma_y)^2]}"
        ),
        test=_MS + "test_final_solution_eq_x_y_final",
        kind="approximation",
        note=(
            r"The side-line denominators are truncated at first order in $\kappa$, $a^2$, "
            "$b^2$; the test shows the printed form is exactly that truncation."
        ),
    ),
    Erratum(
        label="eq:T",
        printed=r"T\simeq\frac{4\pi}{a^2-b^2+2\kappa}",
        derived=(
            r"T=\frac{\pi}{\Delta\sigma},\ \Delta\sigma=1-\tfrac14b^2-\sqrt{1-\kappa}"
            r"+\tfrac14(1-\kappa)^{3/2}a^2"
        ),
        test=_MS + "test_modulation_period_eq_T",
        kind="approximation",
        note=(
            r"The printed form uses the first-order $\Delta\sigma = (a^2-b^2+2\kappa)/4$. It is "
            r"finite at $\kappa = 0$, where a release from rest shows no modulation (and "
            r"negative there when $a < b$, since then $\sigma_x > \sigma_y$)."
        ),
    ),
)


def all_entries() -> tuple[Erratum, ...]:
    """:data:`ERRATA` followed by :data:`APPROXIMATIONS`."""
    return ERRATA + APPROXIMATIONS


def as_markdown(*, entries=None) -> str:
    """A Markdown table (label, printed, derived, test) for the book.

    Parameters
    ----------
    entries : sequence of Erratum, optional
        Default :data:`ERRATA`.
    """
    entries = ERRATA if entries is None else entries
    lines = [
        "| equation | printed | derived | kind | test |",
        "|---|---|---|---|---|",
    ]
    for e in entries:
        lines.append(f"| `{e.label}` | ${e.printed}$ | ${e.derived}$ | {e.kind} | `{e.test}` |")
    return "\n".join(lines)
