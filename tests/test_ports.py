"""The ports printed from the statements (generated/go, generated/ts,
generated/rust, generated/java): each port's own tests in its own toolchain (the shared
vectors of generated/vectors, or the folder in SNM_VECTORS, and bad
input), as `make ports-test` runs them; the same tests on a copy of the
vectors with one expected value changed, which must fail; and snmotion
check-port on the port's program.  One test per port, so that a port is
built once at a time.  A missing toolchain skips its port with a message
naming it, unless SNM_REQUIRE_PORTS=1 (CI), which makes it a failure."""
from __future__ import annotations

import json
import os
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
VECTORS = ROOT / "generated" / "vectors"
#: (port, its folder, the toolchain commands, the test command)
PORTS = [
    ("go", ROOT / "generated" / "go", ("go",), "go test -count=1 ./..."),
    # the compiler pinned by package.json and its lock file, installed once into generated/ts/node_modules
    ("ts", ROOT / "generated" / "ts", ("node", "npm"),
     "(test -d node_modules || npm ci --no-audit --no-fund --silent) && npx tsc -p . && node --test dist/test/"),
    # no dependencies: nothing to fetch
    ("rust", ROOT / "generated" / "rust", ("cargo",), "cargo test --offline --quiet 2>&1"),
    # the JDK alone: javac, then the plain runner
    ("java", ROOT / "generated" / "java", ("javac", "java"), "sh build.sh test 2>&1"),
]


def _toolchain(cmds):
    for cmd in cmds:
        if shutil.which(cmd) is None:
            msg = f"the {cmd} toolchain is not installed: its port's tests are skipped"
            if os.environ.get("SNM_REQUIRE_PORTS") == "1":
                pytest.fail(msg + " (SNM_REQUIRE_PORTS=1)")
            pytest.skip(msg)


def _run(cmd, folder, vectors):
    # offline for Go (no module proxy, no toolchain download); npm reads its registry for the pinned compiler
    env = dict(os.environ, GOPROXY="off", GOTOOLCHAIN="local", GOFLAGS="-mod=mod", SNM_VECTORS=str(vectors))
    return subprocess.run(["sh", "-c", cmd], cwd=folder, env=env, capture_output=True, text=True, timeout=900)


def _corrupted(tmp_path):
    """the vectors with one expected value of n = 5 off by 1e-6 (far above its value_tol)"""
    tmp_path.mkdir()
    for n in (3, 4, 5, 6):
        data = json.loads((VECTORS / f"snm_n{n}.json").read_text())
        if n == 5:
            v = next(v for v in data["vectors"] if v["expected"]["solutions"])
            u = v["expected"]["solutions"][0]["U"]
            u[0][0] = repr(float(u[0][0]) + 1e-6)
        (tmp_path / f"snm_n{n}.json").write_text(json.dumps(data))
    return tmp_path


@pytest.mark.parametrize("port, folder, tools, cmd", PORTS, ids=[p[0] for p in PORTS])
def test_port_passes_the_vectors_fails_a_wrong_one_and_passes_check_port(port, folder, tools, cmd, tmp_path):
    _toolchain(tools)
    vectors = os.environ.get("SNM_VECTORS")
    r = _run(cmd, folder, Path(vectors).resolve() if vectors else VECTORS)
    assert r.returncode == 0, r.stdout[-4000:] + r.stderr[-2000:]
    r = _run(cmd, folder, _corrupted(tmp_path / "vectors"))
    assert r.returncode != 0 and "off by" in r.stdout, r.stdout[-2000:] + r.stderr[-1000:]
    _check_port(port, tmp_path)        # in the same test: one build of a port at a time
    if port == "java":
        _java_methods_are_compiled(folder)


def _java_methods_are_compiled(folder):
    """Every method of the Java solvers within HotSpot's HugeMethodLimit
    (8000 bytes of bytecode; above it the JIT never compiles a method), as
    JavaPrinter's split into methods is meant to keep them."""
    sizes = {}
    for n in (3, 4, 5, 6):
        out = subprocess.run(["javap", "-c", "-p", "-cp", str(folder / "build" / "main"), f"snmotion.SolverN{n}"],
                             capture_output=True, text=True, check=True).stdout
        method = None
        for line in out.splitlines():
            if line.startswith("  ") and not line.startswith("   ") and "(" in line:
                method = f"SolverN{n}.{line.split('(')[0].split()[-1]}"
            elif method and line.strip().split(":")[0].isdigit():
                sizes[method] = int(line.strip().split(":")[0])     # the last instruction's offset
    assert len(sizes) > 20 and max(sizes.values()) < 8000, sorted(sizes.items(), key=lambda kv: -kv[1])[:5]


#: each port's program for snmotion check-port: (port, the toolchain commands, its build, its command line)
CHECK_PORT = [
    ("go", ("go",), "go build -o {tmp}/snmcheck ./cmd/snmcheck", ["{tmp}/snmcheck"]),
    ("ts", ("node", "npm"), "(test -d node_modules || npm ci --no-audit --no-fund --silent) && npx tsc -p .",
     ["node", "{folder}/dist/src/snmcheck.js"]),
    ("rust", ("cargo",), "cargo build --release --offline --quiet --bin snmcheck 2>&1",
     ["{folder}/target/release/snmcheck"]),
    ("java", ("javac", "java"), "sh build.sh 2>&1",
     ["java", "-cp", "{folder}/build/main:{folder}/build/test", "snmotion.SnmCheck"]),
]


def _check_port(port, tmp_path):
    """snmotion check-port runs a program speaking JSON lines against the
    reference: the port's program agrees on the vectors' instances and fresh
    ones of every kind; for the Go port's, a program around it that drops a
    problem's solutions is caught (exit 1)."""
    _, _, build, cmd = next(c for c in CHECK_PORT if c[0] == port)
    folder = ROOT / "generated" / port
    r = _run(build.format(tmp=tmp_path), folder, VECTORS)
    assert r.returncode == 0, r.stdout + r.stderr
    exe = [c.format(tmp=tmp_path, folder=folder) for c in cmd]
    from snmotion.cli import main
    assert main(["check-port", "--n", "3", "6", "--count", "5", "--", *exe]) == 0
    if port != "go":
        return
    wrong = tmp_path / "wrong.py"
    wrong.write_text(
        "import json, subprocess, sys\n"
        f"out = subprocess.run({exe!r}, input=sys.stdin.read(), capture_output=True, text=True).stdout\n"
        "done = False\n"
        "for line in out.splitlines():\n"
        "    r = json.loads(line)\n"
        "    if not done and r['solutions']:      # the first solved problem: its solutions dropped\n"
        "        r['solutions'], done = [], True\n"
        "    print(json.dumps(r))\n")
    import sys
    assert main(["check-port", "--n", "3", "--count", "0", "--", sys.executable, str(wrong)]) == 1
