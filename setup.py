"""Build of the compiled part of snmotion: two CPython extensions,
snmotion._native (snmotion/_native.c, with snmotion/_lanes4.c and _lanes8.c)
and snmotion._estimate (the RANSAC loop,
snmotion/_estimate.c), each with the committed generated C solvers
(generated/c/snm_n3.c .. snm_n6.c).  Everything else is declared in
pyproject.toml."""
from setuptools import Extension, setup

NS = (3, 4, 5, 6)

# C99 as the solvers are written and tested; -ffp-contract=off keeps a * b + c unfused, so the
# batch entry point is bitwise the single solve on FMA hardware too (see generated/c/snm_n3.h)
FLAGS = ["-std=c99", "-O2", "-ffp-contract=off"]
SOLVERS = [f"generated/c/snm_n{n}.c" for n in NS]

setup(ext_modules=[
    # _lanes4.c, _lanes8.c: the n = 3 batch again on 4 and 8 lanes (AVX2, AVX-512F), chosen at import
    Extension("snmotion._native", sources=["snmotion/_native.c", *SOLVERS, "snmotion/_lanes4.c", "snmotion/_lanes8.c"],
              include_dirs=["generated/c"],
              extra_compile_args=FLAGS, libraries=["m"]),
    Extension("snmotion._estimate", sources=["snmotion/_estimate.c", *SOLVERS], include_dirs=["generated/c"],
              extra_compile_args=FLAGS, libraries=["m"]),
])
