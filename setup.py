"""Build of the compiled part of snmotion: one CPython extension,
snmotion._native, from snmotion/_native.c and the committed generated C
solvers (generated/c/snm_n3.c .. snm_n6.c).  Everything else is declared in
pyproject.toml."""
from setuptools import Extension, setup

NS = (3, 4, 5, 6)

setup(ext_modules=[Extension(
    "snmotion._native",
    sources=["snmotion/_native.c", *[f"generated/c/snm_n{n}.c" for n in NS]],
    include_dirs=["generated/c"],
    # C99 as the solvers are written and tested; -ffp-contract=off keeps a * b + c unfused, so the
    # batch entry point is bitwise the single solve on FMA hardware too (see generated/c/snm_n3.h)
    extra_compile_args=["-std=c99", "-O2", "-ffp-contract=off"],
    libraries=["m"],
)])
