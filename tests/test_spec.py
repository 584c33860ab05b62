"""snmotion.spec, the one table of the result layout and of the status and
case codes: it prints the committed headers' section byte for byte, its
values are the headers' defines, its ctypes, cffi and numpy views have the
sizes and offsets the compiled extension reports, and the enums, the numpy
backend and the JSON names are its."""
from __future__ import annotations

import ctypes
import importlib.util
import os
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from snmotion import codes, spec

ROOT = Path(__file__).resolve().parent.parent
GEN = ROOT / "generated" / "c"
NS = [3, 4, 5, 6]


def _header(n: int) -> str:
    return (GEN / f"snm_n{n}.h").read_text()


@pytest.mark.parametrize("n", NS)
def test_c_declarations_are_the_committed_header_section(n):
    h = _header(n)
    start = h.index(f"#define SNM_N{n}_MAXSOL")
    end = h.index(f"}} snm_result_n{n};\n") + len(f"}} snm_result_n{n};\n")
    assert spec.c_declarations(n) == h[start:end]


@pytest.mark.parametrize("n", [7, 12])
def test_c_declarations_compile_to_the_layout_for_any_n(n, tmp_path):
    """For an n without a committed header (snmotion codegen --n 7): strict
    C99, and the compiler lays the structs out as spec.layout says."""
    cc = os.environ.get("CC", "cc")
    if shutil.which(cc) is None:
        pytest.skip(f"no C compiler {cc!r}")
    size, sol_size, rfields, sfields = spec.layout(n)
    res, sol = f"snm_result_n{n}", f"snm_solution_n{n}"
    prints = [f'    printf("%zu %zu\\n", sizeof({res}), sizeof({sol}));']
    prints += [f'    printf("%zu\\n", offsetof({t}, {q}));' for t, fields in ((res, rfields), (sol, sfields))
               for q, *_ in fields]
    src = tmp_path / "decl.c"
    src.write_text("#include <stddef.h>\n#include <stdio.h>\n" + spec.c_declarations(n)
                   + "int main(void)\n{\n" + "\n".join(prints) + "\n    return 0;\n}\n")
    exe = tmp_path / "decl"
    r = subprocess.run([cc, "-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", str(src), "-o", str(exe)],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    out = [int(v) for v in subprocess.run([str(exe)], capture_output=True, text=True, check=True).stdout.split()]
    assert out == [size, sol_size, *(f[1] for f in rfields), *(f[1] for f in sfields)]


@pytest.mark.parametrize("n", NS)
def test_values_are_the_header_defines(n):
    h = _header(n)
    statuses = {m[0]: int(m[1]) for m in re.findall(r"#define SNM_([A-Z_]+)\s+\((-\d+)\)", h)}
    assert statuses == {s.name: s.value for s in spec.STATUSES if s.value < 0}
    cases = {m[0]: int(m[1]) for m in re.findall(r"#define SNM_CASE_([A-Z_]+)\s+(\d+)", h)}
    assert cases == {c.name: c.value for c in spec.CASES}
    assert int(re.search(rf"#define SNM_N{n}_MAXSOL (\d+)", h)[1]) == spec.MAXSOL
    # the members of each typedef, read from the header: (type, name, extent)
    for fields, name in ((spec.SOLUTION, f"snm_solution_n{n}"), (spec.RESULT, f"snm_result_n{n}")):
        body = re.search(r"typedef struct \{\n([^{}]*)\n\} " + name + ";", h)[1]
        body = re.sub(r"/\*.*?\*/", "", body, flags=re.S)
        members = re.findall(r"(\w+) (\w+)(?:\[(\w+)\])?;", body)
        want = [("snm_solution_n%d" % n if f.ctype == "solution" else f.ctype, f.name,
                 "" if not f.extent else f"SNM_N{n}_MAXSOL" if f.extent == "MAXSOL" else str(spec.extent(f, n)))
                for f in fields]
        assert members == want, name


@pytest.mark.parametrize("n", NS)
def test_views_have_the_compiled_layout(n):
    nat = pytest.importorskip("snmotion._native")
    size, sol_size, rfields, sfields = nat.layout(n)
    assert spec.layout(n) == (size, sol_size, rfields, sfields)
    assert spec.solution_width(n) * 8 == sol_size == 8 * (n * n + 2 * n + 2 * (n + 1) + 2)
    assert spec.offsets(n) == {f[0]: f[1] for f in rfields}
    # ctypes
    Sol, Res = spec.ctypes_structs(n)
    assert (ctypes.sizeof(Res), ctypes.sizeof(Sol)) == (size, sol_size)
    assert [(q, getattr(Res, q).offset) for q, *_ in rfields] == [f[:2] for f in rfields]
    assert [(q, getattr(Sol, q).offset) for q, *_ in sfields] == [f[:2] for f in sfields]
    # the numpy views of snmotion.api
    from snmotion.api import _c_layout
    rsize, rdt, sdt = _c_layout(n)
    assert (rsize, rdt.itemsize, sdt.itemsize) == (size, size, sol_size)
    assert [rdt.fields[f.array_key][1] for f in spec.RESULT] == [f[1] for f in rfields]
    assert [sdt.fields[f.name][1] for f in spec.SOLUTION] == [f[1] for f in sfields]
    # the leading int fields the api reads with struct
    assert spec.struct_format(("status", "kase", "eps", "family"), n) == "=iiii"
    assert spec.struct_format(("family",), n) == "=12xi"
    # the solution spans, doubles within a solution
    spans = spec.solution_spans(n)
    assert [(q, spans[q][0] * 8, "d", spans[q][1] - spans[q][0]) for q, *_ in sfields] == sfields


@pytest.mark.parametrize("n", NS)
def test_cffi_view_has_the_compiled_layout(n):
    pytest.importorskip("cffi")
    nat = pytest.importorskip("snmotion._native")
    from snmotion.verify import cfast
    ffi = cfast.module(n).ffi                # cffi also checks the cdef's defines and offsets when it compiles
    size, sol_size, rfields, sfields = nat.layout(n)
    res, sol = f"snm_result_n{n}", f"snm_solution_n{n}"
    assert (ffi.sizeof(res), ffi.sizeof(sol)) == (size, sol_size)
    assert [(q, ffi.offsetof(res, q)) for q, *_ in rfields] == [f[:2] for f in rfields]
    assert [(q, ffi.offsetof(sol, q)) for q, *_ in sfields] == [f[:2] for f in sfields]
    lib = cfast.module(n).lib
    assert {s.name: getattr(lib, f"SNM_{s.name}") for s in spec.STATUSES[1:]} == \
        {s.name: s.value for s in spec.STATUSES[1:]}


def test_enums_are_the_spec():
    assert [(s.name, s.value) for s in codes.Status] == [(s.name, s.value) for s in spec.STATUSES]
    assert [(c.name, c.value) for c in codes.Case] == [(c.name, c.value) for c in spec.CASES]
    assert [s.reason for s in codes.Status] == [s.reason for s in spec.STATUSES]
    assert [c.label for c in codes.Case] == [c.label for c in spec.CASES]
    assert [s.has_map for s in codes.Status] == [s.has_map for s in spec.STATUSES]
    assert codes.STATUS == {s.value: s.reason for s in spec.STATUSES if s.value < 0}
    assert codes.CASES == {c.value: c.label for c in spec.CASES}
    assert codes.Status.SOLVED.reason is None and codes.Case.PURE_ROTATION.label == "pure_rotation"
    assert not hasattr(codes.Status, "code") and len(codes.Status) == len(spec.STATUSES)
    # the public Solution and the reference's reasons use the spec's names
    from snmotion import Solution
    from snmotion.verify.result import REASONS
    assert Solution._fields == tuple(f.name for f in spec.SOLUTION)
    assert set(REASONS) <= set(codes.STATUS.values())


def test_spec_imports_only_the_standard_library():
    import sys
    text = (ROOT / "snmotion" / "spec.py").read_text()
    imported = set(re.findall(r"^(?:from|import) ([\w.]+)", text, re.M))
    assert imported <= set(sys.stdlib_module_names) | {"__future__"}, imported


def _numpy_module(n):
    path = ROOT / "generated" / "python" / f"snm_n{n}.py"
    found = importlib.util.spec_from_file_location(f"_spec_np_n{n}", path)
    mod = importlib.util.module_from_spec(found)
    found.loader.exec_module(mod)
    return mod, path.read_text()


@pytest.mark.parametrize("n", NS)
def test_numpy_backend_arrays_are_the_spec(n):
    mod, text = _numpy_module(n)
    assert {k: getattr(mod, k) for k in spec.numpy_names()} == spec.numpy_names()
    for f in spec.array_fields():             # the allocations of its _State
        lhs = f'"{f.name}": ' if f in spec.SOLUTION else f"self.{f.name} = "
        assert lhs + spec.numpy_zeros(f) in text, f.name
    rng = np.random.default_rng(n)
    x = rng.normal(size=(2, n, n + 1)) + 3 * np.eye(n, n + 1)[None]
    for out, m in ((mod.solve(x, x + 0.01 * rng.normal(size=x.shape)), n + 1),
                   (mod.decompose(np.eye(n)[None], rng.normal(size=(1, n, 7))), 7)):
        assert list(out) == [f.array_key for f in spec.array_fields()]
        for f in spec.array_fields():
            assert out[f.array_key].shape[1:] == spec.array_shape(f, n, m), f.name
            assert out[f.array_key].dtype.kind == ("i" if f.ctype == "int" else "f"), f.name


def test_c_batch_arrays_have_the_spec_keys():
    import snmotion
    x = np.random.default_rng(0).normal(size=(3, 3, 4))
    r = snmotion.solve(x, x)
    assert list(r._arrays) == [f.array_key for f in spec.array_fields()]
    for q in (f.name for f in spec.SOLUTION):
        assert getattr(r, q).shape[1:] == spec.array_shape(next(f for f in spec.SOLUTION if f.name == q), 3)
