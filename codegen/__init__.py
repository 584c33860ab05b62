"""snmotion.codegen: the solvers of problem (1) written once and printed.

The generator sits above the mathematics (``snmotion.derive``), whose
exported expressions (``snmotion.derive.closed_form``, never the registry
of checks) it reads, and below the generated files
(``generated/``) and everything that loads them.  The result layout and
the status and case codes it prints are read from ``snmotion.spec``.

    ir            the statement IR and its expression language
    printers      one walk of the IR per backend: scalar C, lane C, numpy
    solve_n3      the n = 3 solve's common path as IR statements
    sympy_blocks  (21)-(51) and (37) from derive.closed_form, as IR statements
    fits          constants fitted by mpmath; Estrin's scheme, eigvec3
    tolerances    the tolerances, their values and reasons
    templates     the runtime that is not straight-line, as jinja2 templates
    files         the template environment; generate, write, snmotion codegen
"""
