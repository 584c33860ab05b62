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


def count_vs_spread(n=3, spreads=("0.1", "0.3", "1", "3"), seeds=30, dps=30):
    """For generic scenes whose points spread over `spread` times the plane's
    distance: how many instances have 1 and 2 solutions (the count the paper
    puts at two)."""
    from collections import Counter
    from ..verify import instances, solve
    out = {}
    for sp in spreads:
        c = Counter()
        for s in range(seeds):
            inst = instances.make(n, "generic", s, spread=sp)
            c[len(solve(inst.x, inst.y, dps=dps).solutions)] += 1
        out[sp] = dict(sorted(c.items()))
    return out


def plot_solutions_3d(ax, inst, result):
    """n = 3: the points in the first frame, the truth's plane, and each
    solution's plane and second eye position (-U^T t in the first frame)."""
    import numpy as np
    with mp.workdps(30):
        X = np.array([[float(inst.x[r, i] * inst.truth.alpha[i]) for r in range(3)] for i in range(4)])
        ax.scatter(*X.T, c="k", s=20, label="points")
        ax.scatter([0], [0], [0], c="r", marker="^", s=40, label="eye 1")
        colors = ["tab:blue", "tab:orange"]
        for k, s in enumerate(result.solutions):
            U = np.array([[float(s.U[r, c]) for c in range(3)] for r in range(3)])
            t = np.array([float(v) for v in s.t])
            p = np.array([float(v) for v in s.p])
            P = np.array([[float(inst.x[r, i] * s.alpha[i]) for r in range(3)] for i in range(4)])
            eye2 = -U.T @ t
            ax.scatter(*P.T, c=colors[k], s=12, alpha=0.7)
            ax.scatter(*eye2, c=colors[k], marker="^", s=40, label=f"solution {k + 1}: eye 2")
            c0 = P.mean(axis=0)
            e1 = np.cross(p, [1.0, 0.3, 0.1])
            e1 /= np.linalg.norm(e1)
            e2 = np.cross(p / np.linalg.norm(p), e1)
            r = 1.2 * np.abs(P - c0).max()
            g = np.linspace(-r, r, 2)
            A, B = np.meshgrid(g, g)
            S = c0[None, None, :] + A[..., None] * e1 + B[..., None] * e2
            ax.plot_surface(S[..., 0], S[..., 1], S[..., 2], color=colors[k], alpha=0.15)
    ax.legend(fontsize=7)


def two_solution_instance(n=3, spread="0.3", limit=50):
    """The first seeded generic instance with two solutions, and its result."""
    from ..verify import instances, solve
    for s in range(limit):
        inst = instances.make(n, "generic", s, spread=spread)
        res = solve(inst.x, inst.y)
        if len(res.solutions) == 2:
            return inst, res
    raise LookupError(f"no two-solution instance among {limit} seeds")


def plot_count_vs_spread(ax, table):
    """Bars: fraction of instances with 1 and with 2 solutions per spread."""
    import numpy as np
    sps = list(table)
    tot = [sum(table[s].values()) for s in sps]
    one = np.array([table[s].get(1, 0) for s in sps]) / np.array(tot)
    two = np.array([table[s].get(2, 0) for s in sps]) / np.array(tot)
    xs = np.arange(len(sps))
    ax.bar(xs - 0.2, one, 0.4, label="1 solution")
    ax.bar(xs + 0.2, two, 0.4, label="2 solutions")
    ax.set_xticks(xs, [f"{s}" for s in sps])
    ax.set_xlabel("spread of the points on the plane / plane distance")
    ax.set_ylabel("fraction of instances")
    ax.legend(fontsize=8)


def summary_markdown() -> str:
    """The report's summary: counts by kind and by method, and the entries
    that rest on numbers alone, as markdown."""
    from .report import summary, summary_lines
    return "\n".join(summary_lines(summary(REGISTRY.values()), md=True))


class Section:
    """The registered entries of one section of the paper as a notebook
    shows them: ``show(*ids)`` runs their checks and displays them,
    ``rest()`` displays the section's entries not shown yet and says how many
    were shown in all."""

    def __init__(self, prefix: str):
        self.prefix = prefix
        self.shown: set = set()

    def show(self, *ids):
        from IPython.display import Markdown, display
        for i in ids:
            e = REGISTRY[i]
            display(Markdown(entry_markdown(e, run_check(e))))
            self.shown.add(i)

    def rest(self):
        rest = [e.id for e in entries(self.prefix) if e.id not in self.shown]
        self.show(*rest)
        print(f"{len(self.shown)} registered entries of this section shown, {len(rest)} of them in this last cell")
