"""The statement IR of the generated solvers.

A program is a list of statements on named real and mask values; loops
with fixed bounds are unrolled when the program is built, the one loop
statement is an iteration with a bound and a stopping test (Repeat), and
there are no branches other than guards:

    Decl(names)          declares mutable reals (or masks) for later Sets
    Let(name, expr)      a new value, constant within its scope
    Set(name, expr)      assigns a declared value
    When(cond, body)     the Sets of body take effect where cond holds
    Exit(cond, label)    the problem leaves the program at label where cond holds
    Out(field, expr)     a field of the result, known at this point
    Scope(body)          temporaries of body are not seen after it
    Skip(cond, body, keep)  body may be skipped where cond is false; of its
                         values only keep are read after it (and only where
                         cond holds)
    Repeat(count, body, until)  body at most count times, for each problem
                         until the mask until (of values of body) holds after
                         an iteration; its Sets of names declared outside it
                         are the only values seen after it
    Comment(text)

Right-hand sides are expressions in a small language written in Python's
syntax (parsed by ``ast``, so the order of operations is the one written):
numbers, names, + - * /, comparisons (which give masks), & | ~ on masks,
and the calls ``sqrt``, ``fabs``, ``exp``, ``log``, ``sel(mask, a, b)`` (a
where mask holds, else b) and the scalar runtime functions of ``LANEWISE``.  Names beginning
with SNM_ and those of ``CONSTANTS`` are constants of the runtime.

One program is printed by each printer (``codegen.printers``) with one walk:
scalar C, where a mask is an int and a guard a branch; C on vectors of W
lanes, where each lane is one problem; numpy, where the batch axis plays
the lanes.  The printers share the expression tree, so the problems in the
lanes of the vector code compute what the scalar code computes, operation
by operation.
"""
from __future__ import annotations

import ast
import dataclasses
from dataclasses import dataclass, field
from functools import lru_cache

#: calls every printer knows
INTRINSICS = ("sqrt", "fabs", "sel", "exp", "log")
#: scalar runtime functions (bit manipulation), applied lane by lane in vector code
LANEWISE = ("rcbrt", "pow2_third", "pow2_third_inv", "pow2_scale", "det_shift", "det_scale")
#: constants of C's headers that programs may read (besides the SNM_ macros)
CONSTANTS = ("HUGE_VAL", "DBL_EPSILON")


def is_constant(name: str) -> bool:
    """Whether a name in an expression is a constant of the runtime."""
    return name.startswith("SNM_") or name in CONSTANTS


@dataclass(frozen=True)
class Decl:
    names: tuple
    kind: str = "real"


@dataclass(frozen=True)
class Let:
    name: str
    expr: str


@dataclass(frozen=True)
class Set:
    name: str
    expr: str


@dataclass(frozen=True)
class When:
    cond: str
    body: tuple


@dataclass(frozen=True)
class Exit:
    cond: str
    label: str


@dataclass(frozen=True)
class Out:
    field: str
    expr: str


@dataclass(frozen=True)
class Scope:
    body: tuple


@dataclass(frozen=True)
class Skip:
    cond: str
    body: tuple
    keep: tuple


@dataclass(frozen=True)
class Repeat:
    count: int
    body: tuple
    until: str


@dataclass(frozen=True)
class Comment:
    text: str


@dataclass
class Program:
    """A solve written as statements.  inputs: the names loaded from the
    problem's arrays; labels: label -> "leave" (the problem is solved again
    from the start by the general code) or "resume" (it goes on in the
    general code from the values in ``resume``); solutions: per candidate,
    its acceptance mask and solution field -> names."""
    name: str
    inputs: dict
    body: list
    labels: dict
    resume: list = field(default_factory=list)
    solutions: list = field(default_factory=list)

    def statements(self):
        """Every statement, nested ones after their parent, in order."""
        return _flat(self.body)

    def read_after(self) -> set:
        """The names read after the program: its resume values and its solutions'."""
        read = set(self.resume)
        for sol in self.solutions:
            for v in sol.values():
                read |= set(v) if isinstance(v, list) else {v}
        return read


@lru_cache(maxsize=None)
def parse(expr: str) -> ast.expr:
    """The expression tree of expr; only the language above is accepted."""
    tree = ast.parse(expr, mode="eval").body
    for node in ast.walk(tree):
        if isinstance(node, ast.Call):
            if not isinstance(node.func, ast.Name) or node.func.id not in INTRINSICS + LANEWISE or node.keywords:
                raise ValueError(f"unknown call in {expr!r}")
        elif isinstance(node, ast.Compare):
            if len(node.ops) != 1:
                raise ValueError(f"chained comparison in {expr!r}")
        elif not isinstance(node, (ast.BinOp, ast.UnaryOp, ast.Name, ast.Constant, ast.Load, ast.operator,
                                   ast.unaryop, ast.cmpop)):
            raise ValueError(f"{type(node).__name__} is not in the expression language: {expr!r}")
        if isinstance(node, ast.Constant) and not isinstance(node.value, (int, float)):
            raise ValueError(f"constant {node.value!r} in {expr!r}")
        if isinstance(node, ast.BinOp) and not isinstance(node.op, (ast.Add, ast.Sub, ast.Mult, ast.Div,
                                                                    ast.BitAnd, ast.BitOr)):
            raise ValueError(f"operator {type(node.op).__name__} in {expr!r}")
        if isinstance(node, ast.BinOp) and isinstance(node.op, ast.Div) and all(
                isinstance(v, ast.Constant) and isinstance(v.value, int) for v in (node.left, node.right)):
            raise ValueError(f"integer division {expr!r}: C would truncate it (write the numbers as floats)")
        if isinstance(node, ast.UnaryOp) and not isinstance(node.op, (ast.USub, ast.Invert)):
            raise ValueError(f"operator {type(node.op).__name__} in {expr!r}")
    return tree


@lru_cache(maxsize=None)
def names(expr: str) -> frozenset:
    """The value names an expression reads (constants excluded)."""
    tree = parse(expr)
    funcs = {id(c.func) for c in ast.walk(tree) if isinstance(c, ast.Call)}
    return frozenset(n.id for n in ast.walk(tree)
                     if isinstance(n, ast.Name) and not is_constant(n.id) and id(n) not in funcs)


def is_mask(expr: str, masks) -> bool:
    """Whether expr is a mask, given the names known to be masks."""
    t = parse(expr)
    return _is_mask(t, masks)


def _is_mask(t, masks) -> bool:
    if isinstance(t, ast.Compare):
        return True
    if isinstance(t, ast.Name):
        return t.id in masks
    if isinstance(t, ast.UnaryOp) and isinstance(t.op, ast.Invert):
        return True
    if isinstance(t, ast.BinOp) and isinstance(t.op, (ast.BitAnd, ast.BitOr)):
        return True
    return False


def check(program: Program) -> None:
    """Every name is defined before it is read, every label is declared,
    every declared name is assigned by Set only; raises ValueError."""
    defined = set(program.inputs)
    decl = set()

    def walk(body, scope):
        local = set(scope)
        for s in body:
            if isinstance(s, Decl):
                for nm in s.names:
                    if nm in local:
                        raise ValueError(f"{nm} declared twice")
                    local.add(nm)
                    decl.add(nm)
            elif isinstance(s, (Let, Set)):
                missing = names(s.expr) - local
                if missing:
                    raise ValueError(f"{s.name} = {s.expr}: {sorted(missing)} not defined")
                if isinstance(s, Let):
                    if s.name in local:
                        raise ValueError(f"{s.name} defined twice in one scope")
                    local.add(s.name)
                elif s.name not in decl or s.name not in local:
                    raise ValueError(f"Set of undeclared {s.name}")
            elif isinstance(s, (Exit, When, Out)):
                e = s.cond if not isinstance(s, Out) else s.expr
                missing = names(e) - local
                if missing:
                    raise ValueError(f"{type(s).__name__} {e}: {sorted(missing)} not defined")
                if isinstance(s, Exit) and s.label not in program.labels:
                    raise ValueError(f"unknown label {s.label}")
                if isinstance(s, When):
                    for t in s.body:
                        if not isinstance(t, (Let, Set, Comment)):
                            raise ValueError("When holds Let and Set only")
                    walk(s.body, local)
            elif isinstance(s, Scope):
                walk(s.body, local)
            elif isinstance(s, Repeat):
                inner = walk(s.body, local)
                missing = names(s.until) - inner
                if missing:
                    raise ValueError(f"Repeat until {s.until}: {sorted(missing)} not defined")
                for t in s.body:
                    if isinstance(t, (Exit, Out, Skip)):
                        raise ValueError("Repeat holds no Exit, Out or Skip")
            elif isinstance(s, Skip):
                missing = names(s.cond) - local
                if missing:
                    raise ValueError(f"Skip {s.cond}: {sorted(missing)} not defined")
                inner = walk(s.body, local)
                if set(s.keep) - inner:
                    raise ValueError(f"Skip keeps undefined {sorted(set(s.keep) - inner)}")
                local |= set(s.keep)
        return local

    top = walk(program.body, defined)
    missing = program.read_after() - top
    if missing:
        raise ValueError(f"results read names not defined at the top level: {sorted(missing)}")


def prune(program: Program) -> Program:
    """program without the Lets whose values nothing reads (repeated until
    none is left), so that no printer declares an unused value."""
    body = list(program.body)
    while True:
        read = program.read_after() | read_names(body)

        def drop(b):
            out = []
            for st in b:
                if isinstance(st, Let) and st.name not in read:
                    continue
                if isinstance(st, When):
                    st = When(st.cond, tuple(drop(st.body)))
                elif isinstance(st, Scope):
                    st = Scope(tuple(drop(st.body)))
                elif isinstance(st, Skip):
                    st = Skip(st.cond, tuple(drop(st.body)), st.keep)
                elif isinstance(st, Repeat):
                    st = Repeat(st.count, tuple(drop(st.body)), st.until)
                out.append(st)
            return out
        new = drop(body)
        if len(list(_flat(new))) == len(list(_flat(body))):
            return dataclasses.replace(program, body=new)
        body = new


def read_names(body) -> set:
    """The value names the statements of body read (nested ones too)."""
    read = set()
    for st in _flat(body):
        if isinstance(st, (Let, Set, Out)):
            read |= names(st.expr)
        elif isinstance(st, (Exit, When, Skip)):
            read |= names(st.cond)
        elif isinstance(st, Repeat):
            read |= names(st.until)
    return read


def kept_as_sets(skip: Skip) -> list:
    """A Skip's body with the Lets of its kept values as Sets (a printer
    declares those before the branch)."""
    keep = set(skip.keep)
    return [Set(t.name, t.expr) if isinstance(t, Let) and t.name in keep else t for t in skip.body]


def local_names(body) -> set:
    """The names a body defines for itself (its Lets and Decls, nested ones
    too): in a Repeat, what is not carried from one iteration to the next."""
    return {t.name for t in _flat(body) if isinstance(t, Let)} | \
        {nm for t in _flat(body) if isinstance(t, Decl) for nm in t.names}


def _flat(body):
    for st in body:
        yield st
        if isinstance(st, (When, Scope, Skip, Repeat)):
            yield from _flat(st.body)
