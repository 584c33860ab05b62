"""Code generation: the generated C is
committed and regenerates byte for byte, compiles warning-free as strict C99,
survives random, degenerate and garbage input under ASan/UBSan, and agrees
with the mpmath reference (cases, solution counts, values)."""
import difflib
import os
import random
import shutil
import struct
import subprocess
import sys
from pathlib import Path

import pytest

from snmotion.codegen import files as codegen, fits
from snmotion.verify import instances
from snmotion.verify.check import compare

ROOT = Path(__file__).resolve().parent.parent
GEN = ROOT / "generated" / "c"
NS = [3, 4, 5, 6]
CC = os.environ.get("CC", "cc")


def _diff(old: str, new: str, name: str) -> str:
    return "".join(difflib.unified_diff(old.splitlines(True), new.splitlines(True), f"committed/{name}",
                                        f"regenerated/{name}", n=2))


@pytest.mark.parametrize("n", NS)
def test_generated_c_is_current(n):
    for name, text in codegen.generate(n).items():
        committed = (GEN / name).read_text()
        assert committed == text, ("generated code is stale; run  snmotion codegen\n"
                                   + _diff(committed, text, name)[:4000])


@pytest.mark.parametrize("n", NS)
def test_generated_python_is_current(n):
    committed = (ROOT / "generated" / "python" / f"snm_n{n}.py").read_text()
    text = codegen.generate_python(n)
    assert committed == text, ("generated code is stale; run  snmotion codegen\n"
                               + _diff(committed, text, f"snm_n{n}.py")[:4000])


def test_generated_makefile_is_current():
    assert (GEN / "Makefile").read_text() == codegen.makefile()


@pytest.mark.parametrize("port", sorted(codegen.PORTS))
def test_generated_ports_are_current(port):
    for name, text in codegen.PORTS[port]().items():
        committed = (GEN.parent / port / name).read_text()
        assert committed == text, (f"generated/{port}/{name} is stale; run  snmotion codegen\n"
                                   + _diff(committed, text, name)[:4000])


def test_generated_build_files_are_current():
    for name, text in codegen.build_files().items():
        assert (GEN / name).read_text() == text, f"generated/c/{name} is stale; run  snmotion codegen"


def test_codegen_is_byte_identical_across_hash_seeds(tmp_path):
    outs = []
    for h in ("0", "4242"):
        d = tmp_path / h
        env = dict(os.environ, PYTHONHASHSEED=h)
        subprocess.run([sys.executable, "-m", "snmotion", "codegen", "--out", str(d)],
                       check=True, env=env, capture_output=True)
        outs.append({str(p.relative_to(d)): p.read_bytes() for p in sorted(d.rglob("*")) if p.is_file()})
    assert outs[0] == outs[1]
    assert {k.split("/")[0] for k in outs[0]} == {"c", "python", *codegen.PORTS}
    for name, data in outs[0].items():      # every file: the C, the numpy modules and the ports
        assert data == (GEN.parent / name).read_bytes(), name


def test_generated_headers_say_where_they_come_from():
    for n in NS:
        text = (GEN / f"snm_n{n}.c").read_text()
        assert text.startswith("/* GENERATED FILE - DO NOT EDIT.")
        assert "SymPy" in text and "Operation counts" in text and "SNM_TOL_EQ" in text
        for eq in ("(15)", "(19)", "(37)", "(40)", "(49)"):
            assert eq in text


@pytest.mark.parametrize("n", NS)
def test_c_compiles_as_strict_c99(n, tmp_path):
    r = subprocess.run([CC, "-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-O2", "-c",
                        str(GEN / f"snm_n{n}.c"), "-o", str(tmp_path / "a.o")], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr


def _garbage_inputs(n, rng):
    m = n + 1
    size = n * m
    out = []
    specials = [float("nan"), float("inf"), -float("inf"), 1e308, -1e308, 5e-324, 0.0, -0.0, 1e-300, 1e300]
    for _ in range(1000):                      # random bit patterns
        out.append([struct.unpack("<d", struct.pack("<Q", rng.getrandbits(64)))[0] for _ in range(2 * size)])
    for _ in range(1000):                      # random entries with specials sprinkled in
        v = [rng.gauss(0, 1) for _ in range(2 * size)]
        for _ in range(rng.randint(0, 3)):
            v[rng.randrange(2 * size)] = rng.choice(specials)
        out.append(v)
    for s in specials:                         # constant arrays
        out.append([s] * (2 * size))
    for _ in range(500):                       # huge and tiny scales
        sc = 10.0 ** rng.randint(-300, 300)
        out.append([rng.gauss(0, 1) * sc for _ in range(2 * size)])
    return out


def _instance_inputs(n):
    out = []
    for kind in instances.kinds_for(n):
        for s in range(3):
            inst = instances.make(n, kind, s, digits=25)
            out.append([float(inst.x[r, c]) for r in range(n) for c in range(n + 1)]
                       + [float(inst.y[r, c]) for r in range(n) for c in range(n + 1)])
    return out


def _sanitized_driver(name, n, tmp_path, problems, flags=()):
    """Build tests/c/<name>.c.in for n under ASan/UBSan (and the extra compiler
    flags), feed it the problems (an int count, then each problem's doubles) on
    stdin, require a clean exit with no sanitizer report, and return its stdout."""
    (tmp_path / f"{name}.c").write_text((ROOT / "tests" / "c" / f"{name}.c.in").read_text().replace("@N@", str(n)))
    exe = tmp_path / (name + "".join(flags).replace("-", "_").replace("=", "_"))   # one build per set of flags
    if not exe.exists():
        r = subprocess.run([CC, "-std=c99", "-g", "-O0", "-fsanitize=address,undefined", "-fno-sanitize-recover=all",
                            *flags, "-I", str(GEN), "-I", str(ROOT / "tests" / "c"), str(tmp_path / f"{name}.c"),
                            str(GEN / f"snm_n{n}.c"), "-o", str(exe), "-lm"],
                           capture_output=True, text=True)
        assert r.returncode == 0, r.stderr
    blob = struct.pack("<i", len(problems)) + b"".join(struct.pack(f"<{len(p)}d", *p) for p in problems)
    r = subprocess.run([str(exe)], input=blob, capture_output=True)
    err = r.stderr.decode(errors="replace")
    assert r.returncode == 0, r.stdout.decode() + err[-3000:]
    assert "runtime error" not in err and "AddressSanitizer" not in err
    return r.stdout.decode().strip()


@pytest.mark.skipif(shutil.which(CC) is None, reason="no C compiler")
@pytest.mark.parametrize("n", NS)
def test_c_under_address_and_undefined_sanitizers(n, tmp_path):
    rng = random.Random(f"sanitize:{n}")
    problems = _instance_inputs(n) + _garbage_inputs(n, rng)
    assert _sanitized_driver("driver", n, tmp_path, problems) == f"checked {len(problems)}"


def _agree(inst, gate, backend="c"):
    """verify.check.compare (the comparison the `verify check` command prints):
    case and count must agree; values within `gate` on well-conditioned instances."""
    c = compare(inst, backend)
    assert c.case_agrees and c.count_agrees, (inst.kind, inst.seed, c.detail)
    worst = max(c.errors.values()) if c.errors else 0.0
    if c.well_conditioned:
        assert worst <= gate, (inst.kind, inst.seed, c.errors)
    return worst


@pytest.mark.parametrize("backend", ["c", "python"])
@pytest.mark.parametrize("n", NS)
def test_backend_agrees_with_the_reference(n, backend):
    """Cases and solution counts agree everywhere; values to 1e-12 on the
    well-conditioned instances (verify.check.well_conditioned) of the generic
    and special kinds."""
    worst = 0.0
    for s in range(100):
        worst = max(worst, _agree(instances.make(n, "generic", s), 1e-12, backend))
    for kind in instances.kinds_for(n):
        for s in range(4):
            if kind == "small_translation":
                continue
            worst = max(worst, _agree(instances.make(n, kind, s), 1e-12, backend))
    print(f"n={n}: worst relative error {worst:.2e}")


@pytest.mark.parametrize("backend", ["c", "python"])
@pytest.mark.parametrize("n", NS)
def test_small_translation_agrees_in_case_and_count(n, backend):
    """|t| down to 1e-8: same case and count; the error grows like 1e-14 d/|t|
    (bounded here by 1e-11 d/|t|, not gated at 1e-12)."""
    for t_rel in ("1e-2", "1e-5", "1e-8"):
        for s in range(3):
            e = _agree(instances.make(n, "small_translation", s, t_rel=t_rel), 1.0, backend)
            assert e < 1e-11 / float(t_rel)


def _arrays(insts):
    import numpy as np
    f = [[[float(i.x[r, c]) for c in range(i.n + 1)] for r in range(i.n)] for i in insts]
    g = [[[float(i.y[r, c]) for c in range(i.n + 1)] for r in range(i.n)] for i in insts]
    return np.array(f), np.array(g)


@pytest.mark.parametrize("n", NS)
def test_python_batch_equals_one_by_one_and_has_no_nan(n):
    """A mixed batch (every kind, plus garbage rows) gives row for row what
    each problem gives alone, and valid rows hold only finite numbers."""
    import numpy as np
    from snmotion.verify import pybackend
    insts = [instances.make(n, k, s, digits=25) for k in instances.kinds_for(n) for s in range(2)]
    x, y = _arrays(insts)
    rng = np.random.default_rng(n)
    junk = rng.standard_normal((6,) + x.shape[1:])
    junk[0, 0, 0] = np.nan
    junk[1, 1, 1] = np.inf
    junk[2] = 0.0
    junk[3] *= 1e300
    x = np.concatenate([x, junk])
    y = np.concatenate([y, rng.standard_normal(junk.shape)])
    r = pybackend.solve_batch(x, y)
    assert r["status"][len(insts)] == -2 and r["status"][len(insts) + 1] == -2 and r["status"][len(insts) + 2] == -3
    for k in range(len(x)):
        one = pybackend.solve_batch(x[k:k + 1], y[k:k + 1])
        assert one["status"][0] == r["status"][k]
        assert np.array_equal(one["U"][0], r["U"][k]) and np.array_equal(one["alpha"][0], r["alpha"][k])
        for key in ("U", "t", "p", "alpha", "beta"):
            assert np.isfinite(r[key][k, :r["nsol"][k]]).all()
        if r["status"][k] > 0:
            assert (r["alpha"][k, :r["nsol"][k]] > 0).all() and (r["beta"][k, :r["nsol"][k]] > 0).all()


def test_python_backend_rejects_bad_shapes():
    from snmotion.verify import pybackend
    mod = pybackend.module(3)
    with pytest.raises(ValueError, match=r"shape \(batch, 3, 4\)"):
        mod.solve([[1, 2, 3]], [[1, 2, 3]])


def test_codegen_on_request_for_n_7(tmp_path):
    """Any n >= 3 on request: n = 7 generates, compiles as strict C99, and its
    numpy module agrees with the reference in case and count."""
    import importlib.util

    import numpy as np
    from snmotion.verify import solve
    subprocess.run([sys.executable, "-m", "snmotion", "codegen", "--out", str(tmp_path), "--n", "7"], check=True,
                   capture_output=True)
    r = subprocess.run([CC, "-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-O2", "-c",
                        str(tmp_path / "c" / "snm_n7.c"), "-o", str(tmp_path / "a.o")], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    spec = importlib.util.spec_from_file_location("snm_n7", tmp_path / "python" / "snm_n7.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    for kind in ("generic", "case_II", "multiplicity_fails"):
        inst = instances.make(7, kind, 0, digits=40)
        ref = solve(inst.x, inst.y, dps=30)
        x = np.array([[float(inst.x[a, b]) for b in range(8)] for a in range(7)])
        y = np.array([[float(inst.y[a, b]) for b in range(8)] for a in range(7)])
        out = mod.solve(x, y)
        want = len(ref.solutions) if ref.case != "none" else {"multiplicity_fails": -5}[ref.reason]
        assert out["status"][0] == want, (kind, out["status"][0], ref.case, ref.reason)


def test_codegen_for_n_9_prints_powers_above_8(tmp_path):
    """n = 9: (21) has eps / delta^9, printed as a product (the IR has no pow);
    the C compiles as strict C99."""
    files = codegen.generate(9)
    (tmp_path / "snm_n9.h").write_text(files["snm_n9.h"])
    (tmp_path / "snm_n9.c").write_text(files["snm_n9.c"])
    assert "pow(" not in files["snm_n9.c"].split("static void closed_form_scalars", 1)[1].split("}", 1)[0]
    r = subprocess.run([CC, "-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-O1", "-c",
                        str(tmp_path / "snm_n9.c"), "-o", str(tmp_path / "a.o")], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "def solve" in codegen.generate_python(9)


def test_codegen_rejects_n_below_3():
    r = subprocess.run([sys.executable, "-m", "snmotion", "codegen", "--n", "2"], capture_output=True, text=True)
    assert r.returncode == 2 and "n must be >= 3" in r.stderr


@pytest.mark.skipif(shutil.which(CC) is None, reason="no C compiler")
@pytest.mark.parametrize("n", NS)
def test_fuzz_target_replays_seeds_and_regression_inputs(n, tmp_path):
    """The libFuzzer target (tests/c/fuzz.c.in) built with the system compiler
    and a replay main, under ASan/UBSan: the seed corpus of every instance
    kind and every input in tests/c/crashes/n<n>/ (crashes the fuzzer found,
    kept as regression tests) run without a violated invariant."""
    (tmp_path / "fuzz.c").write_text((ROOT / "tests" / "c" / "fuzz.c.in").read_text().replace("@N@", str(n)))
    exe = tmp_path / "replay"
    r = subprocess.run([CC, "-std=c99", "-g", "-O0", "-fsanitize=address,undefined", "-fno-sanitize-recover=all",
                        "-I", str(GEN), "-I", str(ROOT / "tests" / "c"), str(tmp_path / "fuzz.c"),
                        str(ROOT / "tests" / "c" / "replay_main.c"), str(GEN / f"snm_n{n}.c"), "-o", str(exe), "-lm"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    seeds = tmp_path / "seeds"
    subprocess.run([sys.executable, str(ROOT / "tests" / "c" / "fuzz_seed.py"), str(n), str(seeds)], check=True)
    files = sorted(seeds.iterdir()) + sorted(p for p in (ROOT / "tests" / "c" / "crashes" / f"n{n}").glob("*") if p.name != ".keep")
    r = subprocess.run([str(exe), *map(str, files)], capture_output=True)
    err = r.stderr.decode(errors="replace")
    assert r.returncode == 0, err[-3000:]
    assert "runtime error" not in err and "AddressSanitizer" not in err
    assert r.stdout.decode().strip() == f"replayed {len(files)}"


def _solve_any(backend, x, y):
    if backend == "c":
        from snmotion.verify import cbackend
        rv, res = cbackend.solve_floats(x.tolist(), y.tolist())
        return cbackend.raw_result(rv, res, x.shape[0])
    from snmotion.verify import pybackend
    return pybackend.raw_result(pybackend.solve_batch([x.tolist()], [y.tolist()]), 0, x.shape[0])


@pytest.mark.parametrize("backend", ["c", "python"])
@pytest.mark.parametrize("n", NS)
def test_any_finite_magnitude_gives_the_same_motion(n, backend):
    """Columns scaled by 1e-200 .. 1e150 (squared lengths far outside what
    products of minors survive): the same status, case, U, t, p, with alpha_i
    and beta_i divided by the column's scale (both backends rescale columns
    exactly by powers of 2)."""
    import numpy as np
    from snmotion.verify.linalg import to_floats
    for s in range(8):
        inst = instances.make(n, "generic", s, digits=25)
        x, y = np.array(to_floats(inst.x)), np.array(to_floats(inst.y))
        want = _solve_any(backend, x, y)
        assert want["status"] > 0
        rng = np.random.default_rng(s)
        for sx, sy in ((1e40, 1e-40), (1e-100, 1e100), (1e150, 1.0), (1e-150, 1e-150), (1e-200, 1.0)):
            ex, ey = rng.uniform(0.5, 2, n + 1) * sx, rng.uniform(0.5, 2, n + 1) * sy
            got = _solve_any(backend, x * ex, y * ey)
            assert (got["status"], got["case"]) == (want["status"], want["case"]), (s, sx, sy)
            for a in want["solutions"]:
                errs = [max(np.abs(np.subtract(a[k], b[k])).max() for k in ("U", "t", "p")) +
                        np.abs(np.array(b["alpha"]) * ex / a["alpha"] - 1).max() +
                        np.abs(np.array(b["beta"]) * ey / a["beta"] - 1).max() for b in got["solutions"]]
                assert min(errs) < 1e-11, (s, sx, sy, errs)


def test_start_trigonometry_polynomials_match_mpmath():
    """The n = 3 start's cos(phi), sin(phi), phi = acos(r) / 3, from the fitted
    polynomials F, G (evaluated in float64 in the C's operation order)
    against mpmath at 30 digits on 4001 points of [-1, 1], endpoints included:
    within 2e-15 (the start needs about 1e-13; the fits' own error is ~1e-15)."""
    import math

    import mpmath as mp

    F, ef, G, eg = fits.trig_fits()
    assert len(F) == 17 and len(G) == 19 and ef < 2e-15 and eg < 2e-15
    worst = 0.0
    with mp.workdps(30):
        for k in range(4001):
            r = -1.0 + 2.0 * k / 4000
            z = math.sqrt(0.5 + 0.5 * r)
            c = fits.estrin_eval(F, 2.0 * z - 1.0)
            s = fits.estrin_eval(G, 2.0 * z - 1.0) * math.sqrt(0.5 - 0.5 * r)
            phi = mp.acos(mp.mpf(r)) / 3
            worst = max(worst, float(abs(c - mp.cos(phi))), float(abs(s - mp.sin(phi))))
    assert worst < 2e-15, worst
    import re

    code = re.sub(r"/\*.*?\*/", "", (GEN / "snm_n3.c").read_text(), flags=re.S)   # without comments
    assert not re.search(r"\b(acos|cos|sin)\(", code)
    start = code.split("static void start_n3(", 1)[1].split("\n}\n", 1)[0]   # the coefficients, inline
    assert all(repr(c) in start for c in F + G)


@pytest.mark.skipif(shutil.which(CC) is None, reason="no C compiler")
def test_n3_inverse_cube_root_matches_mpmath(tmp_path):
    """rcbrt, the n = 3 scale |det L0|^(-1/3) (no libm cbrt), compiled from the
    generated file, against mpmath at 40 digits: every binade from the least
    subnormal to the largest double (a random mantissa each), 20000 random
    points of [1/2, 8] and the extremes; within 3 ulp (2.2 seen; libm's
    1 / cbrt(a) is two roundings too).  Its start polynomial's error is the
    one the comment states."""
    import math

    import mpmath as mp

    coef, err = fits.rcbrt_fit()
    assert len(coef) == 5 and err < 1e-4 and f"relative error {err:.1e}" in (GEN / "snm_n3.c").read_text()
    (tmp_path / "rc.c").write_text(f'#include "{GEN / "snm_n3.c"}"\n#include <stdio.h>\n'
                                   'int main(void) { double a; while (scanf("%la", &a) == 1) printf("%a\\n", rcbrt(a));'
                                   ' return 0; }\n')
    r = subprocess.run([CC, "-std=c99", "-O2", "-I", str(GEN), str(tmp_path / "rc.c"), "-o", str(tmp_path / "rc"), "-lm"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    rng = random.Random("rcbrt")
    xs = [math.ldexp(rng.uniform(1, 2), e) for e in range(-1074, 1024)] + [rng.uniform(0.5, 8) for _ in range(20000)]
    xs = [v for v in xs if 0 < v < math.inf] + [5e-324, 2.2250738585072014e-308, 1.7976931348623157e308, 1.0, 8.0, 0.125]
    out = subprocess.run([str(tmp_path / "rc")], input="\n".join(v.hex() for v in xs), capture_output=True,
                         text=True).stdout.split()
    assert len(out) == len(xs)
    worst = 0.0
    with mp.workdps(40):
        for v, o in zip(xs, out):
            exact = mp.mpf(v) ** (mp.mpf(-1) / 3)
            worst = max(worst, float(abs(mp.mpf(float.fromhex(o)) - exact)) / math.ulp(float(exact)))
    assert worst <= 3.0, worst
    assert worst > 0.5   # not a tautology: the fit and the two Newton steps leave some error


@pytest.mark.skipif(shutil.which(CC) is None, reason="no C compiler")
@pytest.mark.parametrize("n", NS)
def test_batch_entry_point_is_bitwise_the_single_solve(n, tmp_path):
    """snm_solve_batch_n<n> (two problems in the lanes of a vector,
    solve_lanes, printed from the statements of codegen/solve_n3.py or, for
    n >= 4, codegen/solve_general.py, whereas snm_solve_n4..6 is the template's
    C: two implementations of one arithmetic) writes for every problem bitwise
    what snm_solve_n<n> writes,
    for the instances of every kind and the garbage of the sanitizer test (NaN,
    inf, zeros, huge and tiny scales, random bits), in two different pairings;
    NULL pointers and count < 0 get their status; all under ASan/UBSan.  The
    special kinds and the garbage do leave the vector path (counted by the
    SNM_TEST_HOOKS build), 60 generic problems never do.  For n = 3 also: the
    plain loop of an SNM_NO_VECTOR build, the portable vector forms of an
    SNM_GENERIC_VECTOR build and the four- and eight-lane builds (SNM_LANES)
    are bitwise the same too (for every n the extension's four- and
    eight-lane builds are, tests/test_api.py)."""
    rng = random.Random(f"batch:{n}")
    problems = _instance_inputs(n) + _garbage_inputs(n, rng)
    rng.shuffle(problems)
    out = _sanitized_driver("batch", n, tmp_path, problems, ["-DSNM_TEST_HOOKS"])
    assert out.startswith(f"batch ok {len(problems)}")
    # the garbage and the special kinds leave the vector path (solve_lanes) ...
    assert int(out.split("fallbacks ")[1]) > 0
    # ... generic problems stay on it: every pair of both batches there
    generic = []
    for s in range(60):
        inst = instances.make(n, "generic", s, digits=25)
        generic.append([float(inst.x[r, c]) for r in range(n) for c in range(n + 1)]
                       + [float(inst.y[r, c]) for r in range(n) for c in range(n + 1)])
    assert _sanitized_driver("batch", n, tmp_path, generic, ["-DSNM_TEST_HOOKS"]) == \
        f"batch ok {len(generic)} fallbacks 0"
    if n == 3:
        # the plain loop for compilers without GCC/Clang vectors, and the portable
        # vector forms (no SSE2 sqrt, movemask) that other targets such as ARM compile
        assert _sanitized_driver("batch", n, tmp_path, problems, ["-DSNM_NO_VECTOR"]) == f"batch ok {len(problems)}"
        assert _sanitized_driver("batch", n, tmp_path, problems + generic, ["-DSNM_GENERIC_VECTOR"]) == \
            f"batch ok {len(problems) + len(generic)}"
        # four and eight lanes (SNM_LANES), portable, and with the instructions the CPU has
        flags = Path("/proc/cpuinfo").read_text().split() if Path("/proc/cpuinfo").exists() else []
        for lanes, isa in ((4, "avx2"), (8, "avx512f")):
            builds = [[f"-DSNM_LANES={lanes}"]] + ([[f"-DSNM_LANES={lanes}", f"-m{isa}"]] if isa in flags else [])
            for extra in builds:
                assert _sanitized_driver("batch", n, tmp_path, problems + generic, extra) == \
                    f"batch ok {len(problems) + len(generic)}", extra
