"""``snmotion``: the command line.

    snmotion solve [--backend reference] [--dps D] [--tol T] PROBLEMS.json
        (a problem with "L" is a map problem: decompose(L, x, y))
    snmotion instances --n N --kind KIND [--seed S] [--count C] [--digits D]
    snmotion run [--dps D] [--random R] [--n 3 4 5 6]
    snmotion vectors [--out generated/vectors] [--n 3 4 5 6]
    snmotion check [--n 3 4 5 6] [--trials N] [--backend c python]

Errors in the input are reported as one line ``error: ...`` on stderr naming
the problem's index, with exit status 2; a run whose results disagree with
the expectations exits with status 1.
"""
from __future__ import annotations

import argparse
import json
import sys
import time
from collections import OrderedDict

from mpmath import mp

from . import instances as inst_mod
from .compare import truth_error
from .jsonio import instance_to_json, load_problems, result_to_json
from .linalg import to_floats
from .problem import ProblemError, parse_problem
from .reference import GUARD_DIGITS, default_tol
from .reference import solve as reference_solve
from .result import FamilyError

#: Backends of ``solve``.  Each takes the list of problem dicts and the
#: options and yields one JSON-ready result per problem.  Code generation adds
#: "c" and "python" here.


def _parse_map(pr):
    """Validate a map problem {"L", "x", optional "y"} (mpmath matrices)."""
    from .problem import parse_matrix
    L = parse_matrix(pr["L"], "L")
    if L.rows != L.cols or L.rows < 3:
        raise ProblemError(f"L is {L.rows} x {L.cols}; it must be n x n with n >= 3")
    x = parse_matrix(pr["x"], "x", rows=L.rows)
    y = None if pr.get("y") is None else parse_matrix(pr["y"], "y", rows=L.rows, cols=x.cols)
    return L, x, y


def _parse_all(problems):
    parsed = []
    for k, pr in enumerate(problems):
        try:
            parsed.append(("map", _parse_map(pr)) if "L" in pr else ("points", parse_problem(pr["x"], pr["y"])))
        except ProblemError as e:
            raise e.at(k) from None
    return parsed


def _reference_backend(problems, dps, tol):
    # validate everything before solving anything: a bad problem k is
    # reported before any output is written
    from .reference import decompose
    with mp.workdps(dps + GUARD_DIGITS):
        parsed = _parse_all(problems)
    for problem, (what, pr) in zip(problems, parsed):
        if what == "map":
            res = result_to_json(decompose(*pr, dps=dps, tol=tol))
        else:
            res = result_to_json(reference_solve(pr.x, pr.y, dps=dps, tol=tol))
        yield _rounded_to_double(res) if _float_input(problem) else res


#: the fields of a JSON result that hold the answer's numbers
_VALUE_KEYS = ("U", "t", "p", "alpha", "beta", "L", "sigma", "lambda", "kappa", "normals")


def _float_input(problem: dict) -> bool:
    """True when every entry of the problem is a JSON number (a float64 value),
    none a string (an exact decimal)."""
    def numbers(a):
        return all(numbers(e) for e in a) if isinstance(a, list) else isinstance(a, (int, float))
    return all(numbers(problem[k]) for k in ("x", "y", "L") if problem.get(k) is not None)


def _rounded_to_double(res):
    """The reference's answer for float input, each value of the answer
    printed as the shortest decimal of the double nearest to it (correctly
    rounded from the working precision): no digits beyond what a float64
    answer can carry."""
    def conv(v, key=None):
        if isinstance(v, dict):
            return {k: conv(e, k) for k, e in v.items()}
        if isinstance(v, list):
            return [conv(e, key) for e in v]
        if isinstance(v, str) and key in _VALUE_KEYS:
            return repr(float(v))
        return v
    return conv(res)


def _floats(m):
    return None if m is None else to_floats(m)


def _float_problems(problems, dps):
    """Validate as for the reference, then round to double: ("points", (x, y))
    or ("map", (L, x, y))."""
    with mp.workdps(dps + GUARD_DIGITS):
        parsed = _parse_all(problems)
    out = []
    for k, (what, pr) in enumerate(parsed):
        arrays = tuple(_floats(a) for a in pr) if what == "map" else (_floats(pr.x), _floats(pr.y))
        if not all(abs(v) < float("inf") for a in arrays if a is not None for row in a for v in row):
            raise ProblemError("an entry overflows double precision", k)
        out.append((what, arrays))
    return out


def _c_backend(problems, dps, tol):
    """The generated C solver (float64)."""
    from . import cbackend
    for k, (what, arrays) in enumerate(_float_problems(problems, dps)):
        try:
            yield cbackend.decompose_json(*arrays) if what == "map" else cbackend.solve_json(*arrays)
        except cbackend.CBackendError as e:
            raise ProblemError(str(e), k) from None


def _python_backend(problems, dps, tol):
    """The generated numpy solver, one batch per n for point problems."""
    import numpy as np
    from . import pybackend
    floats = list(_float_problems(problems, dps))
    out = [None] * len(floats)
    pts = [k for k, (what, _) in enumerate(floats) if what == "points"]
    for n in sorted({len(floats[k][1][0]) for k in pts}):
        idx = [k for k in pts if len(floats[k][1][0]) == n]
        r = pybackend.solve_batch([floats[k][1][0] for k in idx], [floats[k][1][1] for k in idx])
        for j, k in enumerate(idx):
            out[k] = pybackend.result_json(r, j, n)
    for k, (what, (L, x, y)) in ((k, f) for k, f in enumerate(floats) if f[0] == "map"):
        r = pybackend.decompose_batch(np.array([L]), np.array([x]), None if y is None else np.array([y]))
        out[k] = pybackend.result_json(r, 0, len(L))
    yield from out


BACKENDS = {"reference": _reference_backend, "c": _c_backend, "numpy": _python_backend, "python": _python_backend}


def _cmd_solve_jsonl(args, tol) -> int:
    """One problem object per input line, one result per output line, each
    line solved before the next is read (memory bounded by one problem)."""
    fh = sys.stdin if args.problems == "-" else open(args.problems, encoding="utf-8")
    try:
        for k, line in enumerate(fh):
            if not line.strip():
                continue
            try:
                problems = load_problems(f"[{line}]", f"line {k + 1}")
                for res in BACKENDS[args.backend](problems, args.dps, tol):
                    sys.stdout.write(json.dumps(res) + "\n")
            except ProblemError as e:
                raise e.at(k) from None
    finally:
        if fh is not sys.stdin:
            fh.close()
    return 0


def _cmd_solve(args) -> int:
    tol = None
    if args.tol is not None:
        try:
            tol = mp.mpf(args.tol)
        except (ValueError, TypeError):
            raise ProblemError(f"--tol must be a number, got {args.tol!r}") from None
    if args.jsonl:
        try:
            return _cmd_solve_jsonl(args, tol)
        except OSError as e:
            raise ProblemError(f"cannot read {args.problems}: {e.strerror}") from None
    if args.problems == "-":
        text, source = sys.stdin.read(), "standard input"
    else:
        try:
            with open(args.problems, encoding="utf-8") as fh:
                text = fh.read()
        except OSError as e:
            raise ProblemError(f"cannot read {args.problems}: {e.strerror}") from None
        except UnicodeDecodeError:
            raise ProblemError(f"{args.problems} is not UTF-8 text") from None
        source = args.problems
    problems = load_problems(text, source)
    for res in BACKENDS[args.backend](problems, args.dps, tol):
        sys.stdout.write(json.dumps(res) + "\n")
    return 0


def _cmd_instances(args) -> int:
    try:
        params = {"t_rel": args.t_rel} if args.t_rel is not None else {}
        if params and args.kind != "small_translation":
            raise ValueError("--t-rel applies only to --kind small_translation")
        out = [instance_to_json(inst_mod.make(args.n, args.kind, s, args.digits, **params))
               for s in range(args.seed, args.seed + args.count)]
    except ValueError as e:
        raise ProblemError(str(e)) from None
    json.dump(out, sys.stdout, indent=1)
    sys.stdout.write("\n")
    return 0


def _fmt(v):
    return "-" if v is None else mp.nstr(v, 2)


def run_table(ns=(3, 4, 5, 6), random_per_n=25, dps=60, out=None) -> bool:
    """Solve the built-in set with the reference and print, per (n, kind): how
    many instances got the expected case and reason, the solution counts, how
    often the ground truth was found, and the worst residuals.  Returns True
    when everything agrees."""
    out = out or sys.stdout
    gate = mp.mpf(10) ** (-(dps // 2))
    t0 = time.perf_counter()
    rows = OrderedDict()
    with mp.workdps(dps + GUARD_DIGITS):
        for inst in inst_mod.builtin_set(ns, random_per_n):
            r = reference_solve(inst.x, inst.y, dps=dps)
            row = rows.setdefault((inst.n, inst.kind), dict(
                count=0, agreed=0, expected=inst.expected_reason or inst.expected_case,
                found=0, nsol={}, err=None, res=None, cases=set()))
            row["count"] += 1
            ok = (r.case == inst.expected_case and r.reason == inst.expected_reason
                  and r.candidate_case == inst.expected_candidate_case)
            row["agreed"] += ok
            row["cases"].add(r.case if r.case != "none" else f"none:{r.reason}")
            key = "family" if r.family is not None and r.case != "none" else str(len(r.solutions))
            row["nsol"][key] = row["nsol"].get(key, 0) + 1
            sols = list(r.solutions)
            if r.family is not None and r.family.canonical is not None:
                sols.append(r.family.canonical)
            for s in sols:
                worst = max(s.residuals.values())
                row["res"] = worst if row["res"] is None else max(row["res"], worst)
            if inst.truth is not None:
                e, _ = truth_error(r, inst.truth)
                row["found"] += e <= gate
                row["err"] = e if row["err"] is None else max(row["err"], e)
    hdr = (f"{'n':>2} {'kind':<34}{'inst':>5} {'expected':<24}{'agreed':>7} {'solutions':<14}"
           f"{'truth':>6} {'max truth err':>14} {'max residual':>13}")
    print(f"snmotion reference solver: mpmath at {dps}+{GUARD_DIGITS} digits, tol = "
          f"{mp.nstr(default_tol(dps), 2)}, truth gate = 1e-{dps // 2}", file=out)
    print(hdr, file=out)
    print("-" * len(hdr), file=out)
    all_ok = True
    for (n, kind), row in rows.items():
        nsol = " ".join(f"{k}:{v}" for k, v in sorted(row["nsol"].items()))
        truth = f"{row['found']}/{row['count']}" if row["err"] is not None else "-"
        ok = row["agreed"] == row["count"] and (row["err"] is None or row["found"] == row["count"])
        all_ok &= ok
        print(f"{n:>2} {kind:<34}{row['count']:>5} {row['expected']:<24}"
              f"{str(row['agreed']) + '/' + str(row['count']):>7} {nsol:<14}{truth:>6} "
              f"{_fmt(row['err']):>14} {_fmt(row['res']):>13}{'' if ok else '   <-- MISMATCH'}",
              file=out)
    print(f"{sum(r['count'] for r in rows.values())} instances in "
          f"{time.perf_counter() - t0:.1f} s; {'all agree' if all_ok else 'MISMATCHES'}", file=out)
    return all_ok


def _cmd_run(args) -> int:
    return 0 if run_table(tuple(args.n), args.random, args.dps) else 1


def _cmd_vectors(args) -> int:
    from .vectors import write
    for path in write(args.out, tuple(args.n)):
        print(path)
    return 0


def _cmd_check_port(args) -> int:
    from .port import check
    cmd = args.cmd[1:] if args.cmd[:1] == ["--"] else args.cmd
    if not cmd:
        print("error: check-port needs the program to run: snmotion check-port -- CMD ...", file=sys.stderr)
        return 2
    try:
        return 0 if check(cmd, tuple(args.n), args.count, args.seed, maps=not args.no_maps) else 1
    except (OSError, RuntimeError, ValueError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2


def _cmd_check(args) -> int:
    from .check import run
    return 0 if run(tuple(args.n), args.trials, tuple(args.backend), progress=not args.no_progress) else 1


def _solve_parser(s):
    s.add_argument("problems", help="JSON file with a list of problems, or - for standard input")
    s.add_argument("--backend", choices=sorted(BACKENDS), default="reference")
    s.add_argument("--dps", type=_positive_int(15), default=60, help="decimal digits (default 60)")
    s.add_argument("--tol", default=None,
                   help="scale-free tolerance for equalities and residuals (default 10^(-dps/2))")
    s.add_argument("--jsonl", action="store_true",
                   help="JSON lines: one problem object per input line, one result per output line, streamed "
                        "(an error names the line, counted from 0, and stops the run)")
    s.set_defaults(func=_cmd_solve)


def _positive_int(lo):
    def conv(s):
        try:
            v = int(s)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected an integer, got {s!r}") from None
        if v < lo:
            raise argparse.ArgumentTypeError(f"expected an integer >= {lo}, got {v}")
        return v
    return conv


#: The subcommands, each with the one line its --help starts with.
COMMANDS = {
    "solve": "solve the problems in a JSON file (points or maps); one JSON result per line",
    "decompose": "the same as solve, for map problems {\"L\", \"x\", \"y\"}",
    "instances": "write seeded instances as a JSON list of problems",
    "run": "solve the built-in instance set with the reference and print the table",
    "vectors": "write the test vectors for ports, one JSON file per n",
    "check": "check the generated backends against the reference",
    "check-port": "check an external solver (JSON lines in and out) against the reference",
}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="snmotion", description=__doc__.split("\n\n")[0])
    sub = ap.add_subparsers(dest="cmd", required=True)

    for name in ("solve", "decompose"):
        _solve_parser(sub.add_parser(name, help=COMMANDS[name], description=COMMANDS[name]))
    i = sub.add_parser("instances", help=COMMANDS["instances"], description=COMMANDS["instances"])
    i.add_argument("--n", type=_positive_int(3), required=True)
    i.add_argument("--kind", choices=list(inst_mod.KINDS), default="generic")
    i.add_argument("--seed", type=_positive_int(0), default=0)
    i.add_argument("--count", type=_positive_int(1), default=1)
    i.add_argument("--digits", type=_positive_int(20), default=80,
                   help="significant digits of the written data (default 80)")
    i.add_argument("--t-rel", dest="t_rel", default=None,
                   help="small_translation only: |t| relative to the plane's distance (default 1e-8)")
    i.set_defaults(func=_cmd_instances)

    r = sub.add_parser("run", help=COMMANDS["run"], description=COMMANDS["run"])
    r.add_argument("--n", type=_positive_int(3), nargs="+", default=[3, 4, 5, 6])
    r.add_argument("--random", type=_positive_int(0), default=25, help="random instances per n")
    r.add_argument("--dps", type=_positive_int(15), default=60)
    r.set_defaults(func=_cmd_run)

    v = sub.add_parser("vectors", help=COMMANDS["vectors"], description=COMMANDS["vectors"])
    v.add_argument("--out", default="generated/vectors")
    v.add_argument("--n", type=_positive_int(3), nargs="+", default=[3, 4, 5, 6])
    v.set_defaults(func=_cmd_vectors)

    cp = sub.add_parser("check-port", help=COMMANDS["check-port"], description=COMMANDS["check-port"],
                        epilog="CMD reads problems as JSON lines and writes results as JSON lines "
                               "(verify/port.py, docs/porting.md); e.g. snmotion check-port -- "
                               "snmotion solve --backend c --jsonl -")
    cp.add_argument("--n", type=int, nargs="+", default=[3, 4, 5, 6], choices=[3, 4, 5, 6])
    cp.add_argument("--count", type=_positive_int(0), default=1000, help="fresh instances per n (default 1000)")
    cp.add_argument("--seed", type=_positive_int(0), default=0)
    cp.add_argument("--no-maps", action="store_true",
                    help="send no problems of the map entry point (a program that only solves)")
    cp.add_argument("cmd", nargs=argparse.REMAINDER, help="-- CMD ...: the program and its arguments")
    cp.set_defaults(func=_cmd_check_port)
    c = sub.add_parser("check", help=COMMANDS["check"], description=COMMANDS["check"])
    c.add_argument("--n", type=_positive_int(3), nargs="+", default=[3, 4, 5, 6])
    c.add_argument("--trials", type=_positive_int(0), default=100, help="random instances per n")
    c.add_argument("--backend", nargs="+", choices=["c", "python"], default=["c", "python"])
    c.add_argument("--no-progress", action="store_true", help="no progress bar")
    c.set_defaults(func=_cmd_check)

    args = ap.parse_args(argv)
    try:
        return args.func(args)
    except (ProblemError, FamilyError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    except RuntimeError as e:          # a backend that cannot be built or loaded
        from .cbackend import CBackendError
        from .pybackend import PyBackendError
        if not isinstance(e, (CBackendError, PyBackendError)):
            raise
        print(f"error: {e}", file=sys.stderr)
        return 2
    except BrokenPipeError:  # pragma: no cover - e.g. piped into head
        return 0
