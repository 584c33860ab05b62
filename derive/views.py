"""What the paper-proof notebooks show, computed here so that no logic lives
only in a notebook (the notebooks in notebooks/ are thin views over this).
"""
from __future__ import annotations

from mpmath import mp

from . import chain as _chain
from .registry import REGISTRY, Erratum, run_check, to_latex


def entries(section_prefix: str):
    """The registered entries of a section, in paper order."""
    return [e for e in REGISTRY.values() if e.section.startswith(section_prefix)]


def checked(section_prefix: str):
    """(entry, check result) for every entry of a section."""
    return [(e, run_check(e)) for e in entries(section_prefix)]


def entry_markdown(e, r) -> str:
    """One entry as markdown with its LaTeX statement and its check's verdict."""
    head = f"**{e.id}** ({e.kind}; {e.method}): {e.label}"
    body = f"$${to_latex(e.statement)}$$" if not isinstance(e, Erratum) else (
        f"printed: $${to_latex(e.printed)}$$ corrected: $${to_latex(e.corrected)}$$ *{e.effect}*")
    verdict = ("pass" if r.ok else "FAIL") + f" ({r.seconds:.2f} s): {r.evidence}"
    derived = f"derived from {', '.join(e.derived_from)}. " if e.derived_from else ""
    return f"{head}\n\n{body}\n\n{derived}Check: {verdict}"


def circle_ellipse(x, y):
    """kappa_1, kappa_2 of (33) and the real points of (35) for data x, y
    (mpmath matrices), from the closed-form chain."""
    with mp.workdps(40):
        ch = _chain.run(x, y)
        k = x.rows
        s = ch.sigma
        middle = s[1:k - 1]
        delta = mp.exp(mp.fsum(mp.log(v) for v in middle) / len(middle))
        args = (delta, s[0], s[-1], ch.eps, k)
        k1 = _chain._f("kappa_1 (33)")(*args)
        k2 = _chain._f("kappa_2 (33)")(*args)
        pts = []
        if ch.case == "VI":
            w1 = mp.sqrt(_chain._f("w_1^2 (49)")(*args))
            w2 = mp.sqrt(_chain._f("w_2^2 (49)")(*args))
            pts = [(float(a * w1), float(b * w2)) for a in (1, -1) for b in (1, -1)]
        elif ch.case == "I":
            pts = [(1.0, 0.0), (-1.0, 0.0)]
        elif ch.case == "II":
            pts = [(0.0, 1.0), (0.0, -1.0)]
        valid = [c.alpha_signs_ok for c in ch.candidates]
        return dict(case=ch.case, kappa=(float(k1), float(k2)), points=pts, valid=valid)


def plot_circle_ellipse(ax, geom, title=""):
    """The circle and ellipse of (35) with their intersections (filled: the
    candidate survives the sign check (40) on every point)."""
    import numpy as np
    th = np.linspace(0, 2 * np.pi, 400)
    k1, k2 = geom["kappa"]
    ax.plot(np.cos(th), np.sin(th), lw=1, label="circle $w_1^2 + w_2^2 = 1$")
    ax.plot(np.cos(th) / np.sqrt(k1), np.sin(th) / np.sqrt(k2), lw=1,
            label=r"ellipse $\alpha_1^2 w_1^2 + \alpha_2^2 w_2^2 = 1$")
    for (a, b), ok in zip(geom["points"], geom["valid"] or [False] * len(geom["points"])):
        ax.plot(a, b, "o", mfc="k" if ok else "w", mec="k")
    ax.set_aspect("equal")
    ax.set_title(title or f"case {geom['case']}: $\\alpha_1^2$ = {k1:.3g}, $\\alpha_2^2$ = {k2:.3g}", fontsize=9)
