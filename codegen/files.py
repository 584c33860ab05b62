"""``snmotion codegen``: the C99 and numpy solvers of problem (1) for fixed n,
printed into generated/.

Each file is a template in codegen/templates (jinja2) filled in with what
is computed here: the SymPy blocks of (21)-(51) and (37)
(``codegen.sympy_blocks``), the fitted constants (``codegen.fits``), the
tolerances (``codegen.tolerances``); the loops over the coordinates are
unrolled in the templates (accept.c.j2, jacobi.c.j2, candidates.c.j2).

The output is deterministic: no timestamps, no hash-ordered iteration; the
header names the SymPy version, because a different version may print a
different (equally correct) expression.
"""
from __future__ import annotations

import argparse
import functools
import os
import sys

import jinja2
import sympy as sp

from .. import spec
from . import complete, fits, ir, map_entry, printers, solve_general, solve_n3, sympy_blocks
from .tolerances import TOLERANCES, comment as tol_comment

DEFAULT_OUT = "generated"
TEMPLATES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "templates")

#: the CMake and pkg-config files copied beside the generated C (@VERSION@ filled in)
BUILD_TEMPLATES = ("CMakeLists.txt", "snmotionConfig.cmake.in", "snmotion.pc.in")


@functools.lru_cache(maxsize=1)
def environment() -> jinja2.Environment:
    """The one template environment: strict (an unknown name is an error),
    block tags on their own lines leave no blank line, files end as written."""
    env = jinja2.Environment(loader=jinja2.FileSystemLoader(TEMPLATES), undefined=jinja2.StrictUndefined,
                             keep_trailing_newline=True, trim_blocks=True, lstrip_blocks=True,
                             autoescape=False)
    env.filters["load"] = lambda k, v: f"{v}_{k} = {v}[{k}]"   # the load of entry k of array v
    env.globals["seq"] = lambda prefix, count: ", ".join(f"{prefix}{k}" for k in range(count))
    env.filters["lane"] = lambda name, lane: f"{name}[{lane}]"
    env.filters["lane_of"] = lambda lane, name: f"{name}[{lane}]"
    env.filters["lane_call"] = lambda lane, fn, name: f"{fn}({name}[{lane}])"
    env.filters["lane_ptr"] = lambda lane, v: f"{v} + (size_t)slot[{lane}] * N * M"
    env.filters["lane_load"] = lambda lane, arr, k: f"{arr}l[{lane}][{k}]"
    env.filters["lane_expr"] = lambda expr, lane: printers.lane_scalar(expr, lane)
    return env


def render(name: str, **context) -> str:
    return environment().get_template(name).render(**context)


def _tolerance_values() -> dict:
    return {k[4:].lower(): v for k, (v, _) in TOLERANCES.items()}


@functools.lru_cache(maxsize=None)
def block_context(n: int) -> dict:
    """The SymPy blocks (codegen.sympy_blocks) of closed_form_scalars and
    motion, printed as C and numpy statements; the templates load the
    inputs and store the outputs."""
    sc = sympy_blocks.statements(sympy_blocks.scalar_pairs(n), {f"out[{k}]": f"o{k}" for k in range(8)}, "")
    names = {f"L[{k}]": f"L_{k}" for k in range(n * n)}
    names.update({f"{v}[{r}]": f"{v}_{r}" for v in ("u", "p", "t") for r in range(n)})
    names.update({f"U[{k}]": f"U_{k}" for k in range(n * n)})
    mo = sympy_blocks.statements(sympy_blocks.motion_pairs(n), names, "")
    c, py = printers.CPrinter({}), printers.NumpyPrinter()
    return {"scalar_c": "\n".join(c.block(sc)), "motion_c": "\n".join(c.block(mo)),
            "scalar_py": "\n".join(py.block(sc)), "motion_py": "\n".join(py.block(mo)),
            "ops": sympy_blocks.ops(n)}


def generate_python(n: int, sympy_version: str | None = None) -> str:
    """The numpy module for n (generated/python/snm_n<n>.py)."""
    n3 = common_n3_context() if n == 3 else common_general_context(n)
    return render("snm.py.j2", n=n, m=n + 1, nn=n * n, sympy=sympy_version or sp.__version__, spec=spec, **n3,
                  tols=tol_comment("#   ", strip=4), **block_context(n), **_tolerance_values())


def generate(n: int, sympy_version: str | None = None) -> dict[str, str]:
    """The files for one n: {"snm_n3.h": ..., "snm_n3.c": ...}."""
    if not isinstance(n, int) or n < 3:
        raise ValueError(f"n must be an integer >= 3, got {n!r}")
    ver = sympy_version or sp.__version__
    m = n + 1
    ctx = dict(n=n, m=m, nn=n * n, nm=n * m, sympy=ver, tols=tol_comment(), spec=spec, **block_context(n))
    h = render("header_comment.j2", what=f"Header of the n = {n} solver.", **ctx) + render("snm.h.j2", **ctx)
    n3 = dict(fits.start_context(), **fits.rcbrt_context(), **common_n3_context()) if n == 3 else \
        common_general_context(n)
    c = (render("header_comment.j2", what=f"The n = {n} solver of problem (1), C99, libm only, no allocation.", **ctx)
         + render("snm.c.j2", orth_test=solve_n3.ORTH_TEST,
                  **_tolerance_values(), **n3, **ctx))
    return {f"snm_n{n}.h": h, f"snm_n{n}.c": c}


SOLUTION_FIELDS = tuple(f.name for f in spec.SOLUTION)


#: the vector widths of snm_solve_batch_n3 (SNM_LANES)
LANE_WIDTHS = (2, 4, 8)


def _printed(prog: ir.Program, n: int) -> dict:
    """What the lane framing (lanes.c.j2) and the numpy module fill in from a
    common path: its inputs, Outs and solutions, printed as C on each of
    LANE_WIDTHS lanes and as numpy."""
    m = n + 1
    return {"inputs": [(name, arr, k) for name, (arr, k) in prog.inputs.items()],
            "outs": [(s.field, s.expr) for s in prog.body if isinstance(s, ir.Out)],
            "lane_bodies": {w: "\n".join(printers.LanePrinter(prog.labels, w).block(prog.body)) for w in LANE_WIDTHS},
            "numpy_loads": [(name, f"{arr}[:, {k // m}, {k % m}]") for name, (arr, k) in prog.inputs.items()],
            "numpy_body": "\n".join(printers.NumpyPrinter().block(prog.body)),
            "solutions": prog.solutions, "sol_fields": SOLUTION_FIELDS}


def _map_load(arr: str, k: int) -> str:
    """How snm_decompose_n3's framing (map_core_n3.c.j2) reads input k of
    array arr of codegen.solve_n3.map_core: the map A, x_0 (x has stride m)
    and the values of solve_n3.MAP_INPUTS."""
    if arr == "A":
        return f"A[{k}]"
    if arr == "x":
        return ("x[0]", "x[m]", f"x[{k} * m]")[min(k, 2)]
    return {"adet": "det_a", "ev": "(double)out->eps", "tol_eq": "out->tol_eq", "tol_kappa": "out->tol_kappa"}[arr]


@functools.lru_cache(maxsize=1)
def common_n3_context() -> dict:
    """What solve_core_n3.c.j2, lanes.c.j2 and the numpy module fill in:
    the n = 3 common path (codegen.solve_n3) printed as scalar C, as C on
    each of LANE_WIDTHS lanes and as numpy."""
    prog = ir.prune(solve_n3.program())
    ir.check(prog)

    def scalar_body(labels):
        return "\n".join(printers.CPrinter(labels).block(prog.body))
    consts = solve_n3.CONSTANTS
    numpy_values = [repr(float.fromhex(consts[k]) if consts[k].startswith("0x") else float(consts[k]))
                    for k in ("SNM_FAST_LO", "SNM_FAST_HI", "SNM_ORTH", "SNM_H_REFINE")]
    res = prog.resume
    front = ir.prune(solve_n3.map_front())
    core = ir.prune(solve_n3.map_core())
    for p in (front, core):
        ir.check(p)
    start = ir.prune(solve_n3.start_program())
    ir.check(start)
    return dict(_printed(prog, 3),
                loads=[f"{name} = {arr}[{k}]" for name, (arr, k) in prog.inputs.items()], body=scalar_body,
                start_loads=[f"{name} = {arr}[{k}]" for name, (arr, k) in start.inputs.items()],
                start_body="\n".join(printers.CPrinter({"identity": "goto identity;"}).block(start.body)),
                n3_constants_c=consts, n3_constants=numpy_values,
                map_front={"loads": [f"{name} = A[{k}]" for name, (_, k) in front.inputs.items()],
                           "body": "\n".join(printers.CPrinter({"singular": "return 0;"}).block(front.body)),
                           "resume": front.resume},
                map_core={"loads": [f"{name} = {_map_load(arr, k)}" for name, (arr, k) in core.inputs.items()],
                          "body": "\n".join(printers.CPrinter({"general": "goto general;", "resume": "goto resume;"})
                                             .block(core.body)),
                          "L0": [v for v in core.resume if v.startswith("L0_")]},
                common_c="solve_core", common_ir="solve_n3.py",
                resume={"L0": [v for v in res if v.startswith("L0_")], "na": [v for v in res if v.startswith("na")],
                        "inb": [v for v in res if v.startswith("inb")]})


@functools.lru_cache(maxsize=None)
def complete_program(n: int) -> ir.Program:
    """codegen.complete's whole solve for n, pruned and checked."""
    prog = ir.prune(complete.program(n))
    ir.check(prog)
    return prog


@functools.lru_cache(maxsize=None)
def complete_c(n: int) -> str:
    """The whole solve for n (codegen.complete) printed as scalar C in its
    test framing (templates/complete.c.j2: snm_complete_n<n> beside the
    generated snm_n<n>.c, which it includes); for tests/test_complete.py,
    not one of the generated files."""
    prog = complete_program(n)
    labels = {"nonfinite": "goto nonfinite;", "rescale": "return SNM_RESCALE;"}
    labels.update({k: f"return fail(out, SNM_{k.upper()});" for k in prog.labels if k not in labels})
    return render("complete.c.j2", n=n, nm=n * (n + 1),
                  loads=[f"{name} = {arr}[{k}]" for name, (arr, k) in prog.inputs.items()],
                  body="\n".join(printers.CPrinter(labels).block(prog.body)), solutions=prog.solutions,
                  sol_fields=SOLUTION_FIELDS)


#: the n of the ports (generated/go, generated/ts, generated/rust)
PORT_NS = (3, 4, 5, 6)

#: the runtime's integer constants (status and case codes): a printer of a typed language keeps them ints
_CODES = frozenset({f"SNM_{s.name}" for s in spec.STATUSES} | {f"SNM_CASE_{c.name}" for c in spec.CASES})


@functools.lru_cache(maxsize=None)
def map_program(n: int) -> ir.Program:
    """codegen.map_entry's straight-line part of the map entry for n, pruned and checked."""
    prog = ir.prune(map_entry.program(n))
    ir.check(prog)
    return prog


def _port_map(n: int, printer, fail: str, **kw) -> dict:
    """The map entry's straight-line part (codegen.map_entry) printed by a
    port's printer: its body, the inputs' loads (from the arrays A and x0)
    and the names the port's runtime reads after it (map_entry.results).
    fail: as for _port_solver (each status is a fail with its code)."""
    prog = map_program(n)
    labels = {k: fail.format(f"SNM_{k.upper()}") for k in prog.labels}
    pr, loads, body = _port_print(prog, n, printer, labels, **kw)
    return {"map_body": body, "map_loads": loads, "map_printer": pr, "map_results": prog.resume}


def _port_print(prog: ir.Program, n: int, printer, labels: dict, **kw):
    """prog printed by a port's printer (labels: label -> its statement):
    (the printer, the inputs' loads, the body's text)."""
    pr = printer(labels, ints=_CODES, rename={"det_shift": f"det_shift_n{n}", "det_scale": f"det_scale_n{n}"}, **kw)
    loads = [(name, f"{arr}[{k}]") for name, (arr, k) in prog.inputs.items()]
    # a printer that splits the body into methods (Java) loads the inputs where they are read
    body = pr.program(prog.body, prog.read_after(), dict(loads)) if hasattr(pr, "program") else \
        pr.block(prog.body, read_after=prog.read_after())
    return pr, loads, "\n".join(body)


def _port_solver(n: int, printer, nonfinite: str, fail: str, **kw) -> dict:
    """The whole solve for n printed by a port's printer (a printers._Scalar
    class): its labels (nonfinite: the statement that fails a problem with a
    value not finite and asks for the rescaling otherwise; each status as
    fail with the code's name in {}), the per-n runtime under the names
    _n<n>, the inputs' loads; what the port's solver template fills in."""
    prog = complete_program(n)
    # a column out of range (rescale) may hold an infinity: the finiteness test decides, as in the C's solve_core
    labels = {"nonfinite": nonfinite, "rescale": nonfinite}
    labels.update({k: fail.format(f"SNM_{k.upper()}") for k in prog.labels if k not in labels})
    pr, loads, body = _port_print(prog, n, printer, labels, **kw)
    return {"n": n, "m": n + 1, "nm": n * (n + 1), "maxsol": spec.MAXSOL, "spec": spec, "body": body,
            "loads": loads, "printer": pr, "solutions": prog.solutions, "sol_fields": SOLUTION_FIELDS,
            "extent": lambda f: spec.extent(f, n)}


def _decimal(v: str) -> str:
    """a C constant as a decimal number (JavaScript and Rust have no hex floats)"""
    return repr(float.fromhex(v)) if v.startswith("0x") else v


def _go_name(name: str) -> str:
    """the Go name of a result field: tol_eq -> TolEq, L -> L"""
    return "".join(w[:1].upper() + w[1:] for w in name.split("_"))


def _go_type(f, n: int) -> str:
    base = {"int": "int", "double": "float64", "solution": f"SolutionN{n}"}[f.ctype]
    return base if not f.extent else f"[{spec.extent(f, n)}]{base}"


def generate_go() -> dict[str, str]:
    """The Go port (generated/go): codegen.complete's whole solve for each n
    printed by printers.GoPrinter into templates/go, with the runtime, the
    module file and the tests of the shared vectors."""
    out = {"go.mod": render("go/go.mod.j2"),
           "snm.go": render("go/runtime.go.j2", spec=spec, rcbrt=fits.rcbrt_context(), tolerances=TOLERANCES,
                            n3_constants=solve_n3.CONSTANTS),
           "snm_test.go": render("go/snm_test.go.j2", ns=PORT_NS),
           "cmd/snmcheck/main.go": render("go/cmd_snmcheck.go.j2", ns=PORT_NS)}
    for n in PORT_NS:
        ctx = _port_solver(n, printers.GoPrinter, f"return nonfiniteN{n}(x, y, out)",
                           f"return failN{n}(out, {{}})", field=_go_name)
        ctx.update(_port_map(n, printers.GoPrinter, f"return failN{n}(out, {{}})", field=_go_name))
        out[f"snm_n{n}.go"] = render("go/snm_n.go.j2", go_name=_go_name, go_type=lambda f, n=n: _go_type(f, n), **ctx)
    return out


def _ts_name(name: str) -> str:
    """the TypeScript name of a result field: tol_eq -> tolEq, L -> L"""
    head, *rest = name.split("_")
    return head + "".join(w[:1].upper() + w[1:] for w in rest)


def generate_ts() -> dict[str, str]:
    """The TypeScript port (generated/ts): codegen.complete's whole solve
    for each n printed by printers.TsPrinter into templates/ts, with the
    runtime, the index, the tests of the shared vectors and the package
    files (package.json pins the compiler; its lock file is npm's)."""
    from .._version import __version__
    out = {"package.json": render("ts/package.json.j2", version=__version__),
           "tsconfig.json": render("ts/tsconfig.json.j2"),
           "src/snm.ts": render("ts/runtime.ts.j2", spec=spec, rcbrt=fits.rcbrt_context(), tolerances=TOLERANCES,
                                n3_constants={k: _decimal(v) for k, v in solve_n3.CONSTANTS.items()}),
           "src/index.ts": render("ts/index.ts.j2", ns=PORT_NS),
           "src/snmcheck.ts": render("ts/snmcheck.ts.j2", ns=PORT_NS),
           "test/vectors.test.ts": render("ts/vectors.test.ts.j2", ns=PORT_NS),
           "test/bench.ts": render("ts/bench.ts.j2")}
    for n in PORT_NS:
        ctx = _port_solver(n, printers.TsPrinter, "return nonfinite(x, y, out)",
                           "return fail(out, {})", field=_ts_name)
        ctx.update(_port_map(n, printers.TsPrinter, "return fail(out, {})", field=_ts_name))
        out[f"src/snm_n{n}.ts"] = render("ts/snm_n.ts.j2", ts_name=_ts_name, **ctx)
    return out


def _rs_type(f, n: int) -> str:
    base = {"int": "i32", "double": "f64", "solution": f"SolutionN{n}"}[f.ctype]
    return base if not f.extent else f"[{base}; {spec.extent(f, n)}]"


def generate_rust() -> dict[str, str]:
    """The Rust port (generated/rust): codegen.complete's whole solve for
    each n printed by printers.RustPrinter into templates/rust, with the
    runtime, the crate file and the tests of the shared vectors."""
    from .._version import __version__
    out = {"Cargo.toml": render("rust/Cargo.toml.j2", version=__version__),
           "src/lib.rs": render("rust/lib.rs.j2", ns=PORT_NS, spec=spec, rcbrt=fits.rcbrt_context(),
                                tolerances=TOLERANCES,
                                n3_constants={k: _decimal(v) for k, v in solve_n3.CONSTANTS.items()}),
           "tests/vectors.rs": render("rust/vectors.rs.j2", ns=PORT_NS),
           "json/json.rs": render("rust/json.rs.j2"),
           "src/bin/snmcheck.rs": render("rust/snmcheck.rs.j2", ns=PORT_NS)}
    for n in PORT_NS:
        ctx = _port_solver(n, printers.RustPrinter, "return nonfinite(x, y, out)",
                           "return fail(out, {})")
        ctx.update(_port_map(n, printers.RustPrinter, "return fail(out, {})"))
        out[f"src/snm_n{n}.rs"] = render("rust/snm_n.rs.j2", rs_type=lambda f, n=n: _rs_type(f, n), **ctx)
    return out


def generate_java() -> dict[str, str]:
    """The Java port (generated/java, Maven's source layout, built by javac
    alone): codegen.complete's whole solve for each n printed by
    printers.JavaPrinter into templates/java (the core split into methods
    the JIT compiles), with the runtime, the tests of the shared vectors,
    the check-port program and the benchmark."""
    out = {"src/main/java/snmotion/Snm.java": render("java/Snm.java.j2", ns=PORT_NS, spec=spec,
                                                      rcbrt=fits.rcbrt_context(), tolerances=TOLERANCES,
                                                      n3_constants=solve_n3.CONSTANTS),
           "src/test/java/snmotion/Json.java": render("java/Json.java.j2"),
           "src/test/java/snmotion/Answer.java": render("java/Answer.java.j2", ns=PORT_NS),
           "src/test/java/snmotion/VectorsTest.java": render("java/VectorsTest.java.j2", ns=PORT_NS),
           "src/test/java/snmotion/SnmCheck.java": render("java/SnmCheck.java.j2", ns=PORT_NS),
           "src/test/java/snmotion/Bench.java": render("java/Bench.java.j2"),
           "build.sh": render("java/build.sh.j2")}
    for n in PORT_NS:
        ctx = _port_solver(n, printers.JavaPrinter, "return nonfinite(x, y, out)",
                           "return fail(out, {})", field=_ts_name)
        # the map entry's program in the same class: its own methods' names and parameters, its fields prefixed
        ctx.update(_port_map(n, printers.JavaPrinter, "return fail(out, {})", field=_ts_name, part="mapPart",
                             params=("final double[] A, final double[] x0, final Result out", "A, x0, out"),
                             prefix="map_"))
        pr, mp = ctx["printer"], ctx["map_printer"]
        out[f"src/main/java/snmotion/SolverN{n}.java"] = render(
            "java/SolverN.java.j2", java_name=_ts_name, fields=pr.field_lines(), methods=pr.methods(),
            params=pr.PARAMS[0], map_fields=mp.field_lines(), map_methods=mp.methods(), map_params=mp.PARAMS[0],
            map_name=mp.name, **ctx)
    return out


#: the ports, each printed into generated/<port> by its generator
PORTS = {"go": generate_go, "ts": generate_ts, "rust": generate_rust, "java": generate_java}


@functools.lru_cache(maxsize=None)
def common_general_context(n: int) -> dict:
    """What lanes.c.j2 and the numpy module fill in for n >= 4: the common
    path (codegen.solve_general) printed as C on each of LANE_WIDTHS lanes
    and as numpy (the scalar snm_solve_n<n> is the template's general code,
    whose arithmetic these statements repeat operation by operation)."""
    prog = ir.prune(solve_general.program(n))
    ir.check(prog)
    return dict(_printed(prog, n), common_c=f"snm_solve_n{n}", common_ir="solve_general.py")


def makefile() -> str:
    return render("Makefile.j2")


def build_files() -> dict:
    """The CMake and pkg-config files beside the generated C, from
    derive/templates (the package version filled in)."""
    from .._version import __version__
    tdir = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "derive", "templates")
    out = {}
    for name in BUILD_TEMPLATES:
        with open(os.path.join(tdir, name), encoding="utf-8") as fh:
            out[name] = fh.read().replace("@VERSION@", __version__)
    return out


def write_port(out_dir: str, port: str) -> list[str]:
    """One port alone into out_dir/<port> (codegen --port)."""
    written = []
    for name, text in PORTS[port]().items():
        path = os.path.join(out_dir, port, name)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w", encoding="utf-8", newline="\n") as fh:
            fh.write(text)
        written.append(path)
    return written


def write(out_dir: str, ns=(3, 4, 5, 6)) -> list[str]:
    cdir = os.path.join(out_dir, "c")
    os.makedirs(cdir, exist_ok=True)
    written = []
    files = [("Makefile", makefile()), *build_files().items()]
    for n in ns:
        files += list(generate(n).items())
    pdir = os.path.join(out_dir, "python")
    os.makedirs(pdir, exist_ok=True)
    for n in ns:
        path = os.path.join(pdir, f"snm_n{n}.py")
        with open(path, "w", encoding="utf-8", newline="\n") as fh:
            fh.write(generate_python(n))
        written.append(path)
    for name, text in files:
        path = os.path.join(cdir, name)
        with open(path, "w", encoding="utf-8", newline="\n") as fh:
            fh.write(text)
        written.append(path)
    # the ports solve n = 3..6: written where every one of those is asked for (a request for other n is not theirs)
    for port in (PORTS if set(PORT_NS) <= set(ns) else {}):
        written += write_port(out_dir, port)
    return written


def main(argv=None, prog: str = "snmotion codegen") -> int:
    ap = argparse.ArgumentParser(prog=prog, description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", default=DEFAULT_OUT, help="output folder (default: generated)")
    ap.add_argument("--n", type=int, nargs="+", default=[3, 4, 5, 6])
    ap.add_argument("--port", choices=sorted(PORTS), help="write this port alone (generated/<port>)")
    args = ap.parse_args(argv)
    if args.port:
        for path in write_port(args.out, args.port):
            print(path)
        return 0
    bad = [k for k in args.n if k < 3]
    if bad:
        print(f"error: n must be >= 3, got {bad}", file=sys.stderr)
        return 2
    for path in write(args.out, args.n):
        print(path)
    return 0
