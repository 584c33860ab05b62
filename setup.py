"""Build of the compiled part of snmotion: two CPython extensions,
snmotion._native (snmotion/_native.c, with snmotion/_lanes4_n3.c .. _lanes8_n6.c)
and snmotion._estimate (the RANSAC loop, snmotion/_estimate.c), both linked
with the committed generated C solvers (generated/c/snm_n3.c .. snm_n6.c),
compiled once into a static library.  Everything else is declared in
pyproject.toml."""
import os
from concurrent.futures import ThreadPoolExecutor

from setuptools import Extension, setup
from setuptools.command.build_clib import build_clib
from setuptools.command.build_ext import build_ext

NS = (3, 4, 5, 6)

# C99 as the solvers are written and tested; -ffp-contract=off keeps a * b + c unfused, so the
# batch entry point is bitwise the single solve on FMA hardware too (see generated/c/snm_n3.h)
FLAGS = ["-std=c99", "-O2", "-ffp-contract=off"]
SOLVERS = [f"generated/c/snm_n{n}.c" for n in NS]
LANES = [f"snmotion/_lanes{w}_n{n}.c" for w in (4, 8) for n in NS]
# what the extensions are relinked after: the library's sources and the headers
DEPENDS = SOLVERS + [f"generated/c/snm_n{n}.h" for n in NS]


def _in_parallel(method):
    """method with the compiler's sources compiled side by side, one per CPU
    (the generated solvers are large; setuptools compiles one after the other)"""
    def run(self, *args):
        serial = self.compiler.compile

        def compile(sources, *a, **kw):
            with ThreadPoolExecutor(max_workers=os.cpu_count() or 1) as pool:
                return [o for part in pool.map(lambda source: serial([source], *a, **kw), sources) for o in part]
        self.compiler.compile = compile
        try:
            return method(self, *args)
        finally:
            self.compiler.compile = serial
    return run


class ParallelBuildClib(build_clib):
    build_libraries = _in_parallel(build_clib.build_libraries)


class ParallelBuildExt(build_ext):
    build_extension = _in_parallel(build_ext.build_extension)

    def run(self):
        self.run_command("build_clib")      # `build_ext --inplace` alone too: the solvers' library first
        super().run()


setup(cmdclass={"build_clib": ParallelBuildClib, "build_ext": ParallelBuildExt},
      # the solvers once, position-independent (the compiler's flags for extensions), for both extensions
      libraries=[("snmsolvers", {"sources": SOLVERS, "include_dirs": ["generated/c"], "cflags": FLAGS})],
      ext_modules=[
          # _lanes<W>_n<N>.c: the batches again on 4 and 8 lanes (AVX2, AVX-512F), chosen at import
          Extension("snmotion._native", sources=["snmotion/_native.c", *LANES], include_dirs=["generated/c"],
                    depends=DEPENDS, extra_compile_args=FLAGS, libraries=["snmsolvers", "m"]),
          Extension("snmotion._estimate", sources=["snmotion/_estimate.c"], include_dirs=["generated/c"],
                    depends=DEPENDS, extra_compile_args=FLAGS, libraries=["snmsolvers", "m"]),
      ])
