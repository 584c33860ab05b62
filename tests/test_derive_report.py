"""`snmotion report`: JSON fields, exit status, unknown entries."""
import json
import subprocess
import sys

import snmotion.derive as derive
from snmotion.derive import report
from snmotion.derive.registry import REGISTRY


def test_report_json_has_the_fields_and_exits_zero(tmp_path):
    out = tmp_path / "r.json"
    r = subprocess.run([sys.executable, "-m", "snmotion", "report", "--only", "eq_12", "erratum_29_inverse",
                        "--json", str(out)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    data = json.loads(out.read_text())
    assert [d["id"] for d in data] == ["eq_12", "erratum_29_inverse"]
    for d in data:
        assert {"id", "kind", "method", "status", "derived_from", "statement_latex", "seconds"} <= set(d)
        assert d["status"] == "pass"
    assert data[1]["kind"] == "erratum" and data[1]["printed_latex"] and data[1]["corrected_latex"]
    assert "2 entries" in r.stdout


def test_report_exits_non_zero_when_a_check_fails(monkeypatch, capsys):
    e = REGISTRY["eq_25"]

    def broken():
        raise AssertionError("deliberately broken")
    monkeypatch.setattr(e, "check", broken)
    assert report.main(["--only", "eq_25"]) == 1
    assert "FAIL" in capsys.readouterr().out


def test_report_rejects_unknown_entries():
    r = subprocess.run([sys.executable, "-m", "snmotion", "report", "--only", "eq_99"], capture_output=True,
                       text=True)
    assert r.returncode == 2 and "unknown entries: eq_99" in r.stderr and "Traceback" not in r.stderr
    r = subprocess.run([sys.executable, "-m", "snmotion", "frobnicate"], capture_output=True, text=True)
    assert r.returncode == 2 and "unknown command" in r.stderr
