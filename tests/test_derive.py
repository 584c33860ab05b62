"""One test per registered entry, named after it (test_eq_12, test_case_VI,
test_erratum_...), in the style of SymPy's test_wester.py: the paper
reproduced item by item.  Each runs the entry's check, which raises on
failure.  Each erratum has a second test, test_<erratum>_printed_form_fails,
that puts the printed form in place of the corrected one and expects its
check to fail."""
import pytest
import sympy as sp

import snmotion.derive as derive
from snmotion.derive.registry import NUMERIC_METHODS, REGISTRY, CheckResult, Erratum, is_bare_boolean, run_check
from snmotion.derive.report import markdown, summary


def _make(entry_id):
    def test():
        r = run_check(REGISTRY[entry_id])
        assert r.ok, r.evidence
    test.__name__ = f"test_{entry_id}"
    test.__doc__ = REGISTRY[entry_id].label
    return test


def _make_printed(entry_id):
    def test():
        e = REGISTRY[entry_id]
        with pytest.raises(AssertionError):
            e.prop("printed")
    test.__name__ = f"test_{entry_id}_printed_form_fails"
    test.__doc__ = f"{entry_id}: the check fails when the printed form replaces the corrected one"
    return test


for _id in REGISTRY:
    globals()[f"test_{_id}"] = _make(_id)
    if isinstance(REGISTRY[_id], Erratum):
        globals()[f"test_{_id}_printed_form_fails"] = _make_printed(_id)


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
    assert len(errata) >= 15
    for e in errata:
        assert e.printed is not None and e.corrected is not None and e.effect and callable(e.prop)


def test_at_least_nine_claims():
    assert sum(1 for e in REGISTRY.values() if e.kind == "claim") >= 9


def test_every_entry_renders_latex():
    for e in REGISTRY.values():
        assert isinstance(e.latex, str) and e.latex


def test_no_statement_is_a_bare_boolean():
    """Every statement displays as the relation it states: no component is a
    truth value that SymPy evaluated, and none renders as True/False."""
    for e in REGISTRY.values():
        parts = [e.statement] + ([e.printed, e.corrected] if isinstance(e, Erratum) else [])
        for part in parts:
            assert not is_bare_boolean(part), e.id
            for s in part if isinstance(part, (tuple, list)) else (part,):
                assert not isinstance(s, (bool, sp.logic.boolalg.BooleanAtom)), e.id
                assert sp.latex(s) not in ("True", "False", r"\text{True}", r"\text{False}"), e.id


def test_no_derivation_step_rests_on_numbers_alone():
    """Only the definitions (1), (4), (15) and the cited theorem (2) are
    checked on data alone, and each says why."""
    numeric = {e.id for e in REGISTRY.values() if e.kind != "erratum"
               and all(m in NUMERIC_METHODS for m in e.methods)}
    assert numeric == {"eq_1", "eq_2", "eq_4", "eq_15"}, numeric
    for i in numeric:
        assert REGISTRY[i].numeric_why


def test_summary_counts_kinds_methods_and_numeric_entries():
    sm = summary(REGISTRY.values())
    assert sm["total"] == len(REGISTRY) == sum(sm["by_kind"].values())
    assert sm["by_kind"]["erratum"] == sum(isinstance(e, Erratum) for e in REGISTRY.values())
    assert sm["by_method"]["symbolic general n"] == sum("symbolic general n" in e.methods for e in REGISTRY.values())
    assert [i for i, _ in sm["numeric_only"]] == ["eq_1", "eq_2", "eq_4", "eq_15"]


def test_docs_report_table_is_current():
    """The annotated paper's table (docs/paper.md) is the report's markdown (statuses are checked by
    the per-entry tests above)."""
    rows = [(e, CheckResult(e.id, True, "", 0.0)) for e in REGISTRY.values()]
    md = markdown(rows)
    text = open("docs/paper.md", encoding="utf-8").read()
    section = text.split("<!-- derive-report:begin -->\n", 1)[1].split("<!-- derive-report:end -->", 1)[0]
    assert section == md, "docs/paper.md's report table is stale: run  snmotion report --update-doc docs/paper.md"
