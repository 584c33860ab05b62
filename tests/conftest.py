import hashlib
import os
import subprocess
import sys
from pathlib import Path

import pytest
from mpmath import mp

sys.path.insert(0, os.path.dirname(__file__))

from independent import violations  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent


def pytest_addoption(parser):
    parser.addoption("--update", action="store_true",
                     help="regenerate generated/ (C, numpy, test vectors) and the generated table of docs/paper.md "
                          "before the tests (the compiled extension is rebuilt when the C changed)")


def _c_digest():
    return hashlib.sha256(b"".join(p.read_bytes() for p in sorted((ROOT / "generated" / "c").glob("*.[ch]")))).hexdigest()


def pytest_configure(config):
    """--update: write the goldens once, in the controlling process (not in xdist's workers)."""
    if not config.getoption("--update") or hasattr(config, "workerinput"):
        return
    before = _c_digest()
    for cmd in (["codegen"], ["vectors"], ["report", "--update-doc", "docs/paper.md"]):
        subprocess.run([sys.executable, "-m", "snmotion", *cmd], check=True, cwd=ROOT, stdout=subprocess.DEVNULL)
    if _c_digest() != before:
        subprocess.run([sys.executable, "-m", "pip", "install", "--quiet", "--no-deps", "-e", str(ROOT)], check=True)


#: the longest tests (builds in other toolchains, a wheel, sanitized extensions), started first so that
#: the two workers of `make test` (pytest -n 2) are not left with one of them at the end
FIRST = ("tests/test_installed.py", "tests/test_ports.py", "tests/test_sanitized_extensions.py",
         "tests/test_c_builds.py")


def pytest_collection_modifyitems(config, items):
    items.sort(key=lambda item: next((k for k, f in enumerate(FIRST) if item.nodeid.startswith(f)), len(FIRST)))


DPS = 60
GATE = mp.mpf(10) ** (-(DPS // 2))      # ground truth within 10^(-dps/2)


def assert_all_satisfy_1(inst, result, tol=GATE):
    """Every returned solution (and the family's canonical member) satisfies (1),
    checked by tests/independent.py, not by the solver's own check."""
    sols = list(result.solutions)
    if result.family is not None and result.family.canonical is not None:
        sols.append(result.family.canonical)
    with mp.workdps(DPS + 20):
        for s in sols:
            bad = violations(inst.x, inst.y, s.U, s.t, s.p, s.alpha, s.beta, tol)
            assert not bad, f"{inst.kind} n={inst.n} seed={inst.seed} {s.label}: {bad}"
            if result.case != "pure_rotation":
                tn = mp.sqrt(mp.fsum(s.t[r] ** 2 for r in range(inst.n)))
                assert abs(tn - 1) < tol, f"|t| = {tn}, expected 1"
    return sols


@pytest.fixture
def gate():
    return GATE
