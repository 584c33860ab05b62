"""Issue 3: one test per registered entry, named after it (test_eq_12,
test_case_VI, test_erratum_...), in the style of SymPy's test_wester.py:
the paper reproduced item by item.  Each runs the entry's check, which raises
on failure."""
import re

import pytest

import snmotion.derive as derive
from snmotion.derive.registry import REGISTRY, CheckResult, Erratum, run_check
from snmotion.derive.report import markdown


def _make(entry_id):
    def test():
        r = run_check(REGISTRY[entry_id])
        assert r.ok, r.evidence
    test.__name__ = f"test_{entry_id}"
    test.__doc__ = REGISTRY[entry_id].label
    return test


for _id in REGISTRY:
    globals()[f"test_{_id}"] = _make(_id)


def test_registry_covers_every_equation_lemma_and_case():
    for k in range(1, 52):
        eid = "lemma_3" if k == 3 else f"eq_{k}"
        assert eid in REGISTRY, f"({k}) is not registered"
    for c in ("I", "II", "III", "IV", "V", "VI"):
        assert f"case_{c}" in REGISTRY
    for e in REGISTRY.values():
        assert e.methods and e.section and e.summary, e.id
        for dep in e.derived_from:
            assert dep in REGISTRY, f"{e.id} derives from unknown {dep}"


def test_every_erratum_has_printed_corrected_and_effect():
    errata = [e for e in REGISTRY.values() if isinstance(e, Erratum)]
    assert len(errata) >= 10
    for e in errata:
        assert e.printed is not None and e.corrected is not None and e.effect


def test_every_entry_renders_latex():
    for e in REGISTRY.values():
        assert isinstance(e.latex, str) and e.latex


def test_readme_report_table_is_current():
    """The README's table is the report's markdown (statuses are checked by
    the per-entry tests above)."""
    rows = [(e, CheckResult(e.id, True, "", 0.0)) for e in REGISTRY.values()]
    md = markdown(rows)
    text = open("README.md", encoding="utf-8").read()
    section = text.split("<!-- derive-report:begin -->\n", 1)[1].split("<!-- derive-report:end -->", 1)[0]
    assert section == md, "README report table is stale: run  snmotion report --update-readme README.md"
