"""Issue 4 (code generation), the parts built so far: the generated C is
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
from mpmath import mp

from derive import codegen
from verify import cbackend, instances, solve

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
        assert committed == text, ("generated code is stale; run  python -m derive codegen\n"
                                   + _diff(committed, text, name)[:4000])


def test_codegen_is_byte_identical_across_hash_seeds(tmp_path):
    outs = []
    for h in ("0", "4242"):
        d = tmp_path / h
        env = dict(os.environ, PYTHONHASHSEED=h)
        subprocess.run([sys.executable, "-m", "derive", "codegen", "--out", str(d), "--n", "3", "6"],
                       check=True, env=env, capture_output=True)
        outs.append({p.name: p.read_bytes() for p in sorted((d / "c").iterdir())})
    assert outs[0] == outs[1]
    for name, data in outs[0].items():
        assert data == (GEN / name).read_bytes()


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
    for _ in range(150):                       # random bit patterns
        out.append([struct.unpack("<d", struct.pack("<Q", rng.getrandbits(64)))[0] for _ in range(2 * size)])
    for _ in range(150):                       # random entries with specials sprinkled in
        v = [rng.gauss(0, 1) for _ in range(2 * size)]
        for _ in range(rng.randint(0, 3)):
            v[rng.randrange(2 * size)] = rng.choice(specials)
        out.append(v)
    for s in specials:                         # constant arrays
        out.append([s] * (2 * size))
    for _ in range(100):                       # huge and tiny scales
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


@pytest.mark.skipif(shutil.which(CC) is None, reason="no C compiler")
@pytest.mark.parametrize("n", NS)
def test_c_under_address_and_undefined_sanitizers(n, tmp_path):
    driver = (ROOT / "tests" / "c" / "driver.c.in").read_text().replace("@N@", str(n))
    (tmp_path / "driver.c").write_text(driver)
    exe = tmp_path / "driver"
    r = subprocess.run([CC, "-std=c99", "-g", "-O1", "-fsanitize=address,undefined", "-fno-sanitize-recover=all",
                        "-I", str(GEN), str(tmp_path / "driver.c"), str(GEN / f"snm_n{n}.c"), "-o", str(exe), "-lm"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    rng = random.Random(f"sanitize:{n}")
    problems = _instance_inputs(n) + _garbage_inputs(n, rng)
    blob = struct.pack("<i", len(problems)) + b"".join(struct.pack(f"<{len(p)}d", *p) for p in problems)
    r = subprocess.run([str(exe)], input=blob, capture_output=True)
    err = r.stderr.decode(errors="replace")
    assert r.returncode == 0, r.stdout.decode() + err[-3000:]
    assert "runtime error" not in err and "AddressSanitizer" not in err
    assert r.stdout.decode().strip() == f"checked {len(problems)}"


def _floats(m):
    return [[float(m[r, c]) for c in range(m.cols)] for r in range(m.rows)]


def _cond(L):
    s = mp.svd_r(L, compute_uv=False)
    return max(s) / min(s)


def _agree(inst, tol):
    n = inst.n
    ref = solve(inst.x, inst.y, dps=30)
    rv, res = cbackend.solve_floats(_floats(inst.x), _floats(inst.y))
    j = cbackend.result_json(rv, res, n)
    assert j["case"] == ref.case, (inst.kind, inst.seed, ref.case, ref.reason, j["case"], j["reason"])
    if ref.case == "none":
        assert j["reason"] == ref.reason, (inst.kind, inst.seed, ref.reason, j["reason"])
        return 0.0
    if ref.family is not None:
        assert res.family == 1
        return 0.0
    assert res.nsol == len(ref.solutions), (inst.kind, inst.seed)
    worst = 0.0
    with mp.workdps(30):
        for sr in ref.solutions:
            errs = []
            for k in range(res.nsol):
                sc = res.sol[k]
                e = max(max(abs(float(sr.U[r, c]) - sc.U[r * n + c]) for r in range(n) for c in range(n)),
                        max(abs(float(sr.t[r]) - sc.t[r]) for r in range(n)),
                        max(abs(float(sr.p[r] - sc.p[r])) for r in range(n)) / float(mp.norm(sr.p)),
                        max(abs(float(sr.alpha[i] - sc.alpha[i]) / float(sr.alpha[i])) for i in range(n + 1)),
                        max(abs(float(sr.beta[i] - sc.beta[i]) / float(sr.beta[i])) for i in range(n + 1)))
                errs.append(e)
            worst = max(worst, min(errs))
    if _cond(ref.L) < 1e3 and _depth_cond(inst, ref) < 1e2:
        assert worst <= tol, (inst.kind, inst.seed, worst)
    return worst


def _depth_cond(inst, ref):
    """max over solutions and points of |p| |x_i| / (p^T x_i): the condition
    number of alpha_i = 1/(p^T x_i); a point near the horizon of a candidate
    plane has a large one and its depth is correspondingly less accurate."""
    worst = 0.0
    with mp.workdps(30):
        for s in ref.solutions:
            for i in range(inst.n + 1):
                xi = inst.x[:, i]
                worst = max(worst, float(mp.norm(s.p) * mp.norm(xi) * s.alpha[i]))
    return worst


@pytest.mark.parametrize("n", NS)
def test_c_agrees_with_the_reference(n):
    """Cases and solution counts agree everywhere; values to 1e-12 on
    well-conditioned instances (cond L < 1e3 and every depth's condition
    |p| |x_i| / p^T x_i < 1e2) of the generic and special kinds."""
    worst = 0.0
    for s in range(100):
        worst = max(worst, _agree(instances.make(n, "generic", s), 1e-12))
    for kind in instances.kinds_for(n):
        for s in range(4):
            if kind == "small_translation":
                continue
            worst = max(worst, _agree(instances.make(n, kind, s), 1e-12))
    print(f"n={n}: worst relative error {worst:.2e}")


@pytest.mark.parametrize("n", NS)
def test_c_small_translation_agrees_in_case_and_count(n):
    """|t| down to 1e-8: same case and count; the error grows like 1e-16/|t|
    (reported, not gated at 1e-12)."""
    for t_rel in ("1e-2", "1e-5", "1e-8"):
        for s in range(3):
            e = _agree(instances.make(n, "small_translation", s, t_rel=t_rel), 1.0)
            assert e < 1e-14 / float(t_rel) * 1e3
