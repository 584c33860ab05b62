"""Build of the compiled part of snmotion: two CPython extensions,
snmotion._native (snmotion/_native.c, with snmotion/_lanes4_n3.c .. _lanes8_n6.c)
and snmotion._estimate (the RANSAC loop,
snmotion/_estimate.c), each with the committed generated C solvers
(generated/c/snm_n3.c .. snm_n6.c).  Everything else is declared in
pyproject.toml."""
import os
from concurrent.futures import ThreadPoolExecutor

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

NS = (3, 4, 5, 6)

# C99 as the solvers are written and tested; -ffp-contract=off keeps a * b + c unfused, so the
# batch entry point is bitwise the single solve on FMA hardware too (see generated/c/snm_n3.h)
FLAGS = ["-std=c99", "-O2", "-ffp-contract=off"]
SOLVERS = [f"generated/c/snm_n{n}.c" for n in NS]
LANES = [f"snmotion/_lanes{w}_n{n}.c" for w in (4, 8) for n in NS]



class ParallelBuildExt(build_ext):
    """build_ext compiling the sources of an extension side by side, one per
    CPU (the generated solvers are large; setuptools compiles one after the
    other)."""

    def build_extension(self, ext):
        compiler, serial = self.compiler, self.compiler.compile

        def compile(sources, *args, **kwargs):
            with ThreadPoolExecutor(max_workers=os.cpu_count() or 1) as pool:
                objects = pool.map(lambda source: serial([source], *args, **kwargs), sources)
                return [o for part in objects for o in part]
        compiler.compile = compile
        try:
            super().build_extension(ext)
        finally:
            compiler.compile = serial


setup(cmdclass={"build_ext": ParallelBuildExt}, ext_modules=[
    # _lanes<W>_n<N>.c: the batches again on 4 and 8 lanes (AVX2, AVX-512F), chosen at import
    Extension("snmotion._native", sources=["snmotion/_native.c", *SOLVERS, *LANES],
              include_dirs=["generated/c"],
              extra_compile_args=FLAGS, libraries=["m"]),
    Extension("snmotion._estimate", sources=["snmotion/_estimate.c", *SOLVERS], include_dirs=["generated/c"],
              extra_compile_args=FLAGS, libraries=["m"]),
])
