"""The statement IR and its printers (codegen/ir.py, codegen/printers.py):
small programs printed by each printer against goldens written out by hand,
the expression language's limits, and the n = 3 common path run by an
interpreter of the IR (written here, apart from the printers) against the
numpy printer's code, value for value."""
import ast
import importlib.util
import math
from pathlib import Path

import numpy as np
import pytest

from snmotion.codegen import ir, printers, solve_general, solve_n3
from snmotion.codegen.ir import Decl, Exit, Let, Out, Program, Repeat, Set, Skip, When

ROOT = Path(__file__).resolve().parent.parent

SMALL = Program("small", {"a": ("x", 0), "b": ("x", 1)}, [
    Let("s", "a - (b - a) * 2.0"),
    Let("m", "(s > 0.0) & ~(b < HUGE_VAL)"),
    Decl(("v",)), Set("v", "sel(m, -s, 1.0)"),
    When("m", (Let("w", "sqrt(fabs(v))"), Set("v", "v / (a * w)"))),
    Exit("~(v < SNM_TOL_GP) | m", "out"),
    Out("f[0]", "v"),
    Skip("m", (Let("k", "v * v"),), ("k",)),
], {"out": "leave"})


def test_small_program_scalar_c():
    text = "\n".join(printers.CPrinter({"out": "return -1;"}).block(SMALL.body))
    assert text == """\
    const double s = a - (b - a) * 2.0;
    const int m = (s > 0.0) & !(b < HUGE_VAL);
    double v;
    v = (m ? -s : 1.0);
    if (m) {
        const double w = sqrt(fabs(v));
        v = v / (a * w);
    }
    if (!(v < SNM_TOL_GP) | m) return -1;
    out->f[0] = v;
    double k = 0.0;
    if (m) {
        k = v * v;
    }"""


def test_small_program_lanes():
    text = "\n".join(printers.LanePrinter({"out": "leave"}, width=2).block(SMALL.body))
    assert text == """\
    const snm_v2 s = a - (b - a) * 2.0;
    const snm_m2 m = (s > 0.0) & ~(b < HUGE_VAL);
    snm_v2 v;
    v = v2_sel(m, -s, SNM_V2C(1.0));
    if (v2_any(m)) {
        const snm_v2 w = v2_sqrt(v2_fabs(v));
        v = v2_sel(m, v / (a * w), v);
    }
    SNM_LEAVE(~(v < SNM_TOL_GP) | m);
    const snm_v2 k = v * v;"""


def test_small_program_numpy():
    text = "\n".join(printers.NumpyPrinter().block(SMALL.body))
    assert text == """\
    s = a - (b - a) * 2.0
    m = (s > 0.0) & ~(b < np.inf)
    v = np.where(m, -s, 1.0)
    if np.any(m):
        w = np.sqrt(np.abs(v))
        v = np.where(m, v / (a * w), v)
    gone |= ~(v < TOL_GP) | m
    res['f[0]'] = v
    k = v * v"""


#: Newton's iteration for sqrt(a): a Repeat whose problems stop at different iterations
ROOT2 = Program("root", {"a": ("x", 0)}, [
    Decl(("r",)), Set("r", "a"),
    Repeat(30, (Let("q", "0.5 * (r + a / r)"), Let("big", "fabs(q - r) > 1e-15 * q"),
                When("big", (Set("r", "q"),))), "~big"),
    Out("f[0]", "r"),
], {})


def test_repeat_printed_by_each_printer():
    assert "\n".join(printers.CPrinter({}).block(ROOT2.body)) == """\
    double r;
    r = a;
    for (int it1 = 0; it1 < 30; ++it1) {
        const double q = 0.5 * (r + a / r);
        const int big = fabs(q - r) > 1e-15 * q;
        if (big) {
            r = q;
        }
        if (!big) break;
    }
    out->f[0] = r;"""
    assert "\n".join(printers.LanePrinter({}, width=2).block(ROOT2.body)) == """\
    snm_v2 r;
    r = a;
    snm_m2 act1 = live;
    for (int it1 = 0; it1 < 30; ++it1) {
        const snm_v2 q = 0.5 * (r + a / r);
        const snm_m2 big = v2_fabs(q - r) > 1e-15 * q;
        if (v2_any(big)) {
            r = v2_sel(big & act1, q, r);
        }
        act1 &= ~(~big);
        if (!v2_any(act1)) break;
    }"""
    numpy_text = "\n".join(printers.NumpyPrinter().block(ROOT2.body))
    assert "for _ in range(30):" in numpy_text and "idx1 = np.nonzero(~gone)[0]" in numpy_text


def test_numpy_repeat_is_the_interpreters_row_by_row():
    """Rows that stop at different iterations (and rows gone before the loop)
    get what the interpreter gives each alone."""
    body = "\n".join(printers.NumpyPrinter().block(ROOT2.body))
    a = np.array([2.0, 1e-300, 7.0, 1e300, 0.25, 3.0])
    gone = np.array([False, False, True, False, False, False])
    env = {"np": np, "res": {},
           "_rows": lambda v, B: np.array(np.broadcast_to(v, (B,))), "_at": lambda v, i: v[i] if np.ndim(v) else v}
    exec("def f(a, gone, B):\n" + body + "\n    return res\n", env)
    out = env["f"](a, gone, len(a))["f[0]"]
    for k in range(len(a)):
        if gone[k]:
            assert out[k] == a[k]      # untouched
            continue
        _, outs, _ = interpret(ROOT2, {"a": float(a[k]), "__n__": 3})
        assert out[k] == outs["f[0]"], k


def test_precedence_is_kept():
    # the printed text keeps the tree: the right operand of - and / is parenthesised
    p = printers.CPrinter({})
    assert p.expr("a - (b + c)") == "a - (b + c)"
    assert p.expr("(a - b) + c") == "a - b + c"
    assert p.expr("a / (b * c)") == "a / (b * c)"
    assert p.expr("-(a * b)") == "-(a * b)"
    assert p.expr("(a < b) | (c < d) & e") == "(a < b) | ((c < d) & e)"
    assert p.expr("-(-a)") == "-(-a)"                      # never C's decrement "--"
    assert p.expr("a & (b & c)") == "a & (b & c)" and p.expr("(a & b) & c") == "a & b & c"


@pytest.mark.parametrize("bad", ["a ** 2", "a.b", "f(a)", "a < b < c", "a % b", "'s'", "a[0]", "a if b else c",
                                 "1 / 2"])
def test_expression_language_refuses(bad):
    with pytest.raises(ValueError):
        ir.parse(bad)


def test_lane_when_of_a_constant_is_a_vector():
    prog = [Decl(("v",)), Set("v", "a"), When("m", (Set("v", "0.0"),))]
    text = "\n".join(printers.LanePrinter({}, width=4, masks={"m"}).block(prog))
    assert "v = v4_sel(m, SNM_V4C(0.0), v);" in text


def test_check_finds_undefined_and_unknown():
    with pytest.raises(ValueError, match="not defined"):
        ir.check(Program("p", {}, [Let("a", "b + 1.0")], {}))
    with pytest.raises(ValueError, match="unknown label"):
        ir.check(Program("p", {"b": ("x", 0)}, [Exit("b > 0.0", "nowhere")], {}))
    with pytest.raises(ValueError, match="undeclared"):
        ir.check(Program("p", {"b": ("x", 0)}, [Set("b", "1.0")], {}))


def test_prune_drops_unread_values_only():
    p = Program("p", {"a": ("x", 0)}, [Let("u", "a * 2.0"), Let("dead", "u + 1.0"), Out("f", "u")], {})
    assert [s.name for s in ir.prune(p).body if isinstance(s, Let)] == ["u"]


# an interpreter of the IR on Python floats (IEEE double, as numpy's float64)

def _eval(t, env):
    if isinstance(t, ast.Constant):
        return float(t.value)
    if isinstance(t, ast.Name):
        return {"HUGE_VAL": math.inf, "DBL_EPSILON": 2.0 ** -52}.get(t.id, env.get(t.id, _CONST.get(t.id)))
    if isinstance(t, ast.BinOp):
        a, b = _eval(t.left, env), _eval(t.right, env)
        op = type(t.op)
        if op is ast.BitAnd:
            return a and b
        if op is ast.BitOr:
            return a or b
        if op is ast.Div:   # Python raises where IEEE gives +-inf or NaN
            return a / b if b != 0.0 else (math.copysign(math.inf, a) * math.copysign(1.0, b) if a == a and a != 0.0 else math.nan)
        return {ast.Add: a + b, ast.Sub: a - b, ast.Mult: a * b}[op]
    if isinstance(t, ast.Compare):
        a, b = _eval(t.left, env), _eval(t.comparators[0], env)
        return {ast.Lt: a < b, ast.Gt: a > b, ast.LtE: a <= b, ast.GtE: a >= b, ast.Eq: a == b,
                ast.NotEq: a != b}[type(t.ops[0])]
    if isinstance(t, ast.UnaryOp):
        v = _eval(t.operand, env)
        return (not v) if isinstance(t.op, ast.Invert) else -v
    f, args = t.func.id, [_eval(a, env) for a in t.args]
    if f == "sel":
        return args[1] if args[0] else args[2]
    if f == "sqrt":
        return math.sqrt(args[0]) if args[0] >= 0.0 else math.nan
    if f == "fabs":
        return abs(args[0])
    if f in ("exp", "log"):   # numpy's (the printed code's), which need not be libm's to the last bit
        with np.errstate(all="ignore"):
            return float(getattr(np, f)(np.array([args[0]]))[0])
    n = env["__n__"]
    e = math.frexp(args[0])[1] - 1
    if f == "pow2_scale":
        return math.ldexp(1.0, -(e + 1))
    if f in ("det_shift", "det_scale"):
        k = e // n
        return math.ldexp(1.0, -k) if f == "det_shift" else \
            float(np.power(math.ldexp(abs(args[0]), -n * k), -1.0 / n))
    k = e // 3
    return {"rcbrt": 1.0 / float(np.cbrt(args[0])), "pow2_third": math.ldexp(1.0, -k),
            "pow2_third_inv": math.ldexp(1.0, k)}[f]


_CONST = {"SNM_TOL_GP": 1e-8, "SNM_TOL_COND": 1e-6, "SNM_TOL_EQ": 1e-10, "SNM_TOL_KAPPA": 8.0, "SNM_TOL_DEPTH": 1e-12, "SNM_TOL_RES": 1e-8,
          **{k: float.fromhex(v) if v.startswith("0x") else float(v) for k, v in solve_n3.CONSTANTS.items()}}


def interpret(prog, env):
    """(exit label or None, outs, env) of running prog on one problem."""
    outs = {}

    def run(body):
        for s in body:
            if isinstance(s, (Let, Set)):
                env[s.name] = _eval(ir.parse(s.expr), env)
            elif isinstance(s, Exit) and _eval(ir.parse(s.cond), env):
                return s.label
            elif isinstance(s, When) and _eval(ir.parse(s.cond), env):
                if run(s.body):
                    return "impossible"
            elif isinstance(s, Skip):
                if _eval(ir.parse(s.cond), env):
                    if run(s.body):
                        return "impossible"
                else:   # kept values are read only where cond holds: NaN elsewhere must not matter
                    env.update({k: math.nan for k in s.keep})
            elif isinstance(s, Repeat):
                for _ in range(s.count):
                    if run(s.body):
                        return "impossible"
                    if _eval(ir.parse(s.until), env):
                        break
            elif isinstance(s, Out):
                outs[s.field] = _eval(ir.parse(s.expr), env)
        return None
    return run(prog.body), outs, env


def _numpy_module(n=3):
    spec = importlib.util.spec_from_file_location(f"snm_n{n}_ir_test", ROOT / "generated" / "python" / f"snm_n{n}.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_tolerances_of_the_interpreter_are_the_generated_ones():
    mod = _numpy_module()
    for k in ("TOL_GP", "TOL_COND", "TOL_EQ", "TOL_KAPPA", "TOL_DEPTH", "TOL_RES", "FAST_LO", "FAST_HI", "ORTH", "H_REFINE"):
        assert getattr(mod, k) == _CONST["SNM_" + k]


@pytest.mark.parametrize("n", [3, 4, 6])
def test_numpy_common_path_is_the_program(n):
    """Every value the numpy printer's _common gives is the interpreter's, bit
    for bit, and its rows that leave are the interpreter's exits (the
    programs of codegen.solve_n3 and, for n >= 4, codegen.solve_general)."""
    from snmotion.verify import instances
    from snmotion.verify.linalg import to_floats
    prog = ir.prune(solve_n3.program() if n == 3 else solve_general.program(n))
    rng = np.random.default_rng(5)
    xs, ys = [], []
    kinds = ("generic", "eps_minus", "small_translation", "case_I", "near_normal", "pure_rotation")
    for kind in kinds:
        for s in range(6 if n == 3 else 3):
            inst = instances.make(n, kind, s, digits=25)
            xs.append(np.array(to_floats(inst.x)))
            ys.append(np.array(to_floats(inst.y)))
    for _ in range(12 if n == 3 else 4):
        xs.append(rng.standard_normal((n, n + 1)))
        ys.append(rng.standard_normal((n, n + 1)))
    x, y = np.array(xs), np.array(ys)
    mod = _numpy_module(n)
    with np.errstate(all="ignore"):
        gone, res, sols = mod._common(x, y)
    labels = []
    for b in range(len(x)):
        env = {name: float((x if arr == "x" else y)[b].reshape(-1)[k]) for name, (arr, k) in prog.inputs.items()}
        env["__n__"] = n
        label, outs, env = interpret(prog, env)
        labels.append(label)
        assert bool(gone[b]) == (label is not None), (b, label)
        if label is not None:
            continue
        for f, v in outs.items():
            assert np.asarray(res[f]).reshape(-1)[b] == v or (v != v), (b, f)
        for (ok, fields), sol in zip(sols, prog.solutions):
            assert bool(np.broadcast_to(ok, gone.shape)[b]) == bool(env[sol["accept"]])
            if env[sol["accept"]]:
                for f in ("U", "t", "p", "alpha", "beta"):
                    assert list(fields[f][b]) == [env[v] for v in sol[f]], (b, f)
                assert fields["residual"][b] == env[sol["residual"]]
                if "error" in sol:
                    assert fields["error"][b] == env[sol["error"]]
    # both kinds of rows are exercised
    assert labels.count(None) >= (10 if n == 3 else 5) and len(set(labels)) >= (3 if n == 3 else 2)


@pytest.mark.parametrize("n", [3, 4])
def test_numpy_batches_in_chunks_are_row_for_row_the_same(n):
    """The numpy backend solves _CHUNK rows at a time; across chunk boundaries
    every row gets what the same problem gets anywhere else in the batch."""
    from snmotion.verify import instances, pybackend
    from snmotion.verify.linalg import to_floats
    mod = pybackend.module(n)
    kinds = ("generic", "eps_minus", "case_I", "pure_rotation", "not_in_general_position")
    insts = [instances.make(n, k, s, digits=25) for k in kinds for s in range(4)]
    x = np.array([to_floats(i.x) for i in insts], dtype=float)
    y = np.array([to_floats(i.y) for i in insts], dtype=float)
    B = 2 * mod._CHUNK + 3
    reps = -(-B // len(x))
    X, Y = np.tile(x, (reps, 1, 1))[:B], np.tile(y, (reps, 1, 1))[:B]
    out = mod.solve(X, Y)
    one = mod.solve(x, y)
    for key, arr in out.items():
        assert arr.shape[0] == B
        assert np.array_equal(arr, np.tile(one[key], (reps,) + (1,) * (arr.ndim - 1))[:B], equal_nan=True), key


def test_small_program_ports():
    """the printers of the ports (Go, TypeScript, Rust) on the small program
    and the Repeat, each against its golden"""
    go = printers.GoPrinter({"out": "return -1"})
    assert "\n".join(go.block(SMALL.body, read_after=["k"])) == """\
\ts := a - (b - a) * 2.0
\tm := (s > 0.0) && !(b < hugeVal)
\tvar v float64
\tv = sel(m, -s, 1.0)
\tif m {
\t\tw := math.Sqrt(math.Abs(v))
\t\tv = v / (a * w)
\t}
\tif !(v < SNM_TOL_GP) || m {
\t\treturn -1
\t}
\tout.f[0] = v
\tvar k float64
\tif m {
\t\tk = v * v
\t}"""
    assert "\n".join(printers.TsPrinter({"out": "return -1"}).block(SMALL.body)) == """\
  const s = a - (b - a) * 2.0;
  const m = (s > 0.0) && !(b < Infinity);
  let v: number = 0;
  v = (m ? -s : 1.0);
  if (m) {
    const w = Math.sqrt(Math.abs(v));
    v = v / (a * w);
  }
  if (!(v < SNM_TOL_GP) || m) { return -1; }
  out.f[0] = v;
  let k: number = 0;
  if (m) {
    k = v * v;
  }"""
    assert "\n".join(printers.RustPrinter({}).block(ROOT2.body)) == """\
    let mut r: f64 = 0.0;
    r = a;
    for _ in 0..30 {
        let q = 0.5 * (r + a / r);
        let big = f64::abs(q - r) > 1e-15 * q;
        if big {
            r = q;
        }
        if !big { break; }
    }
    out.f[0] = r;"""


def test_port_printers_types():
    """Rust keeps integers only in integer expressions (the result's codes);
    Go selects integers with seli and marks what nothing reads"""
    body = [Let("e", "sel(m, 1, -1)"), Let("g", "1 - x / 2"), Out("eps", "e"), Let("unused", "x * 2.0")]
    rust = "\n".join(printers.RustPrinter({}).block(body))
    assert "let e = (if m { 1 } else { -1 });" in rust and "let g = 1.0 - x / 2.0;" in rust
    go = "\n".join(printers.GoPrinter({}).block(body, read_after=[]))
    assert "e := seli(m, 1, -1)" in go and "\t_ = unused" in go and "_ = e\n" not in go + "\n"


def test_java_printer_splits_into_methods_and_shares_values_as_fields():
    """JavaPrinter with a budget of 12 nodes a method: each run of statements
    is a method (the When and the Repeat split inside), the inputs are loaded
    where read, a value seen by two methods is a field, a method with a
    guard returns its code or GO_ON."""
    class Tiny(printers.JavaPrinter):
        BUDGET = 12
    pr = Tiny({"out": "return fail(out, -1)"})
    core = "\n".join(pr.program(SMALL.body, ["k"], {"a": "x[0]", "b": "x[1]"}))
    assert core == """\
        part0(x, y, out);
        part1(x, y, out);
        part2(x, y, out);
        part3(x, y, out);
        if (m) {
            part4(x, y, out);
            part5(x, y, out);
        }
        {
            final int code = part6(x, y, out);
            if (code != GO_ON) return code;
        }
        part7(x, y, out);
        part8(x, y, out);"""
    head = "(final double[] x, final double[] y, final Result out) {"
    assert pr.methods()[1] == f"""\
private void part1{head}
    final double b = x[1];
    m = (s > 0.0) && !(b < Double.POSITIVE_INFINITY);
}}"""
    assert pr.methods()[6] == f"""\
private int part6{head}
    if (!(v < SNM_TOL_GP) || m) {{ return fail(out, -1); }}
    return GO_ON;
}}"""
    assert pr.methods()[8] == f"""\
private void part8{head}
    k = 0.0;
    if (m) {{
        k = v * v;
    }}
}}"""
    assert pr.field_lines() == ["private double s, v, w, k;", "private boolean m;"]
    # the Repeat's body split: its stopping mask a field, the loop in the caller
    pr = Tiny({})
    assert "\n".join(pr.program(ROOT2.body, [], {"a": "x[0]"})) == """\
        part0(x, y, out);
        for (int it1 = 0; it1 < 30; it1++) {
            part1(x, y, out);
            part2(x, y, out);
            part3(x, y, out);
            if (!big) { break; }
        }
        part4(x, y, out);"""
    assert pr.field_lines() == ["private double r, q;", "private boolean big;"]
    # within the budget: one method, locals only
    pr = printers.JavaPrinter({"out": "return fail(out, -1)"})
    assert "\n".join(pr.program(SMALL.body, ["k"], {"a": "x[0]", "b": "x[1]"})) == """\
        {
            final int code = part0(x, y, out);
            if (code != GO_ON) return code;
        }"""
    assert pr.field_lines() == ["private double k;"]
    assert "final double s = a - (b - a) * 2.0;" in pr.methods()[0]
    with pytest.raises(ValueError, match="names the Java framing uses"):
        printers.JavaPrinter({}).program([Let("out", "1.0")], [], {})
    with pytest.raises(ValueError, match="names the Java framing uses"):
        printers.JavaPrinter({}).program([Let("it1", "1.0")], [], {})
    with pytest.raises(ValueError, match="under the framing's names"):
        printers.JavaPrinter({}).program([Let("s", "1.0")], ["s"], {})
    with pytest.raises(ValueError, match="an integer that is not a code"):
        printers.JavaPrinter({}).program([Let("one", "1"), Let("h", "one / 2.0")], ["h"], {})
