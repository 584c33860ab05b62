"""The generated C as C and C++ users build it: a C++ translation unit
including every header and linking every solver, the refusal of
-ffast-math, and the CMake (add_subdirectory and an installed package) and
pkg-config files of generated/c.

The programs solve the first test vector of each n and print the return
value; the tests compare it with the vector's expected solution count, which
the 60-digit reference computed (generated/vectors)."""
from __future__ import annotations

import json
import os
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
GEN = ROOT / "generated" / "c"
NS = (3, 4, 5, 6)
CXX = os.environ.get("CXX", "g++")
CC = os.environ.get("CC", "cc")


def _first_vector(n):
    v = json.loads((ROOT / "generated" / "vectors" / f"snm_n{n}.json").read_text())["vectors"][0]
    flat = lambda a: ", ".join(str(float(e)) for row in a for e in row)   # noqa: E731
    return flat(v["x"]), flat(v["y"]), len(v["expected"]["solutions"]) or (1 if v["expected"]["family"] else 0)


def _program(lang: str) -> tuple[str, list[int]]:
    """A main() that solves the first vector of each n and prints the return values."""
    inc = "".join(f'#include "snm_n{n}.h"\n' for n in NS)
    body, want = [], []
    for n in NS:
        x, y, k = _first_vector(n)
        want.append(k)
        body.append(f"    {{ static const double x[] = {{{x}}}, y[] = {{{y}}}; snm_result_n{n} r;\n"
                    f"      printf(\"%d\\n\", snm_solve_n{n}(x, y, &r)); }}\n")
    head = "#include <cstdio>\n" if lang == "c++" else "#include <stdio.h>\n"
    return head + inc + "int main(void)\n{\n" + "".join(body) + "    return 0;\n}\n", want


def _run(cmd, **kw):
    r = subprocess.run(cmd, capture_output=True, text=True, **kw)
    assert r.returncode == 0, f"{' '.join(map(str, cmd))}\n{r.stdout}\n{r.stderr}"
    return r.stdout


def _objects(tmp_path, flags=("-O0",)):   # the headers and the link are tested; -O0 compiles fastest
    objs = []
    for n in NS:
        o = tmp_path / f"snm_n{n}.o"
        _run([CC, "-std=c99", *flags, "-c", str(GEN / f"snm_n{n}.c"), "-o", str(o)])
        objs.append(str(o))
    return objs


@pytest.mark.skipif(shutil.which(CXX) is None, reason="no C++ compiler")
def test_cxx_program_includes_every_header_and_links_the_solvers(tmp_path):
    src, want = _program("c++")
    (tmp_path / "main.cpp").write_text(src)
    main_o = tmp_path / "main.o"
    _run([CXX, "-std=c++17", "-Wall", "-Wextra", "-Werror", "-pedantic", f"-I{GEN}", "-c",
          str(tmp_path / "main.cpp"), "-o", str(main_o)])
    exe = tmp_path / "main"
    _run([CXX, str(main_o), *_objects(tmp_path), "-o", str(exe), "-lm"])
    assert [int(v) for v in _run([str(exe)]).split()] == want


def test_solver_refuses_fast_math_but_its_header_does_not(tmp_path):
    for flag in ("-ffast-math", "-ffinite-math-only"):
        r = subprocess.run([CC, "-std=c99", flag, "-c", str(GEN / "snm_n3.c"), "-o", str(tmp_path / "f.o")],
                           capture_output=True, text=True)
        assert r.returncode != 0 and "must not be compiled with -ffast-math" in r.stderr, r.stderr
    src, _ = _program("c")
    (tmp_path / "user.c").write_text(src)
    _run([CC, "-std=c99", "-ffast-math", "-Wall", "-Werror", f"-I{GEN}", "-c", str(tmp_path / "user.c"),
          "-o", str(tmp_path / "user.o")])


CONSUMER = """cmake_minimum_required(VERSION 3.16)
project(consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
if(SNMOTION_SUBDIR)
  add_subdirectory(${{SNMOTION_SUBDIR}} snmotion)
else()
  find_package(snmotion {version} REQUIRED)
endif()
add_executable(app main.cpp)
target_compile_options(app PRIVATE -Wall -Wextra -Werror)
target_link_libraries(app PRIVATE {libs})
"""


def _cmake_consumer(tmp_path, name, defs, build_type="Release"):
    from snmotion import __version__
    src, want = _program("c++")
    d = tmp_path / name
    d.mkdir()
    (d / "main.cpp").write_text(src)
    (d / "CMakeLists.txt").write_text(CONSUMER.format(version=__version__,
                                                      libs=" ".join(f"snmotion::snm_n{n}" for n in NS)))
    _run(["cmake", "-S", str(d), "-B", str(d / "build"), f"-DCMAKE_BUILD_TYPE={build_type}", *defs])
    _run(["cmake", "--build", str(d / "build")])
    assert [int(v) for v in _run([str(d / "build" / "app")]).split()] == want


@pytest.mark.skipif(shutil.which("cmake") is None, reason="no cmake")
def test_cmake_add_subdirectory_installed_package_and_pkg_config(tmp_path):
    src_copy = tmp_path / "snmotion-c"
    shutil.copytree(GEN, src_copy)
    # the consumer compiles the solvers itself: a Debug build (-O0) is as good a test of the CMake files
    _cmake_consumer(tmp_path, "subdir", [f"-DSNMOTION_SUBDIR={src_copy}"], build_type="Debug")
    prefix = tmp_path / "prefix"
    _run(["cmake", "-S", str(src_copy), "-B", str(tmp_path / "lib-build"), "-DCMAKE_BUILD_TYPE=Release"])
    _run(["cmake", "--build", str(tmp_path / "lib-build")])
    _run(["cmake", "--install", str(tmp_path / "lib-build"), "--prefix", str(prefix)])
    assert (prefix / "include" / "snm_n3.h").exists()
    _cmake_consumer(tmp_path, "package", [f"-DCMAKE_PREFIX_PATH={prefix}"])
    if shutil.which("pkg-config") is None:
        pytest.skip("no pkg-config")
    pcdir = next(prefix.glob("lib*/pkgconfig"))
    env = dict(os.environ, PKG_CONFIG_PATH=str(pcdir))
    flags = _run(["pkg-config", "--cflags", "--libs", "--static", "snmotion"], env=env).split()
    csrc, want = _program("c")
    (tmp_path / "pc.c").write_text(csrc)
    _run([CC, "-std=c99", "-Wall", "-Werror", str(tmp_path / "pc.c"), "-o", str(tmp_path / "pc"), *flags])
    assert [int(v) for v in _run([str(tmp_path / "pc")]).split()] == want
