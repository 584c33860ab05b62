"""The ports printed from the statements (generated/go): each port's own
tests in its own toolchain (the shared vectors of generated/vectors, or the
folder in SNM_VECTORS, and bad input), as `make ports-test` runs them.  A
missing toolchain skips its port with a message naming it, unless
SNM_REQUIRE_PORTS=1 (CI), which makes it a failure.  The tests also run on
a copy of the vectors with one expected value changed, which must fail."""
from __future__ import annotations

import json
import os
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
VECTORS = ROOT / "generated" / "vectors"
#: (port, its folder, the toolchain command, the test command)
PORTS = [("go", ROOT / "generated" / "go", "go", ["go", "test", "-count=1", "./..."])]


def _toolchain(cmd):
    path = shutil.which(cmd)
    if path is None:
        msg = f"the {cmd} toolchain is not installed: its port's tests are skipped"
        if os.environ.get("SNM_REQUIRE_PORTS") == "1":
            pytest.fail(msg + " (SNM_REQUIRE_PORTS=1)")
        pytest.skip(msg)
    return path


def _run(cmd, folder, vectors=None):
    # offline: nothing is fetched (no module proxy, no toolchain download)
    env = dict(os.environ, GOPROXY="off", GOTOOLCHAIN="local", GOFLAGS="-mod=mod")
    if vectors is not None:
        env["SNM_VECTORS"] = str(vectors)
    return subprocess.run(cmd, cwd=folder, env=env, capture_output=True, text=True, timeout=600)


@pytest.mark.parametrize("port, folder, tool, cmd", PORTS, ids=[p[0] for p in PORTS])
def test_port_passes_the_vectors(port, folder, tool, cmd):
    _toolchain(tool)
    vectors = os.environ.get("SNM_VECTORS")
    r = _run(cmd, folder, Path(vectors).resolve() if vectors else VECTORS)
    assert r.returncode == 0, r.stdout[-4000:] + r.stderr[-2000:]


@pytest.mark.parametrize("port, folder, tool, cmd", PORTS, ids=[p[0] for p in PORTS])
def test_port_fails_on_a_wrong_vector(port, folder, tool, cmd, tmp_path):
    _toolchain(tool)
    for n in (3, 4, 5, 6):
        data = json.loads((VECTORS / f"snm_n{n}.json").read_text())
        if n == 5:       # one expected value off by 1e-6 (far above its value_tol)
            v = next(v for v in data["vectors"] if v["expected"]["solutions"])
            u = v["expected"]["solutions"][0]["U"]
            u[0][0] = repr(float(u[0][0]) + 1e-6)
        (tmp_path / f"snm_n{n}.json").write_text(json.dumps(data))
    r = _run(cmd, folder, tmp_path)
    assert r.returncode != 0 and "off by" in r.stdout, r.stdout[-2000:]
