"""Printers of the statement IR (``codegen.ir``): one walk of a program per
backend.  Each printer is an expression printer (precedence, names of the
intrinsics) and a statement printer (declarations, guards, masked
updates); what a guard's label does and how results are stored is the
framing of the backend, which lives in its template file.

    CPrinter      scalar C99: masks are ints, a guard is a branch
    LanePrinter   C on GCC/Clang vectors of W doubles, one problem per lane
    NumpyPrinter  numpy on (B,) arrays, the batch axis as the lanes
"""
from __future__ import annotations

import ast
import dataclasses
from dataclasses import dataclass

from . import ir

_C_BIN = {ast.Add: ("+", 12), ast.Sub: ("-", 12), ast.Mult: ("*", 13), ast.Div: ("/", 13),
          ast.BitAnd: ("&", 8), ast.BitOr: ("|", 6)}
_C_CMP = {ast.Lt: ("<", 10), ast.Gt: (">", 10), ast.LtE: ("<=", 10), ast.GtE: (">=", 10),
          ast.Eq: ("==", 9), ast.NotEq: ("!=", 9)}
_PY_BIN = {ast.Add: ("+", 10), ast.Sub: ("-", 10), ast.Mult: ("*", 11), ast.Div: ("/", 11),
           ast.BitAnd: ("&", 8), ast.BitOr: ("|", 6)}
_PY_CMP = {ast.Lt: ("<", 5), ast.Gt: (">", 5), ast.LtE: ("<=", 5), ast.GtE: (">=", 5),
           ast.Eq: ("==", 5), ast.NotEq: ("!=", 5)}
_ATOM = 100


class _Expr:
    """Precedence-aware printing of the expression language; subclasses name
    the operators and calls."""
    BIN = _C_BIN
    CMP = _C_CMP
    UNARY = 14

    def __init__(self, masks=()):
        self.masks = set(masks)

    def expr(self, text: str) -> str:
        return self._p(ir.parse(text))[0]

    def _wrap(self, node, prec, strict=False):
        s, p = self._p(node)
        return f"({s})" if (p < prec or (strict and p == prec)) else s

    def _logic_child(self, node, op, left=True):
        # a comparison or another operator under & or | is parenthesised
        # (compilers warn on the precedence otherwise); so is a right operand
        # of the same operator, to keep the tree as written
        s, p = self._p(node)
        same = left and isinstance(node, ast.BinOp) and type(node.op) is type(op)
        return s if (p == _ATOM or same or isinstance(node, ast.UnaryOp)) else f"({s})"

    def _p(self, t):
        if isinstance(t, ast.Constant):
            return self.const(t.value), _ATOM
        if isinstance(t, ast.Name):
            return self.name(t.id), _ATOM
        if isinstance(t, ast.BinOp):
            op, prec = self.BIN[type(t.op)]
            if isinstance(t.op, (ast.BitAnd, ast.BitOr)):
                return f"{self._logic_child(t.left, t.op)} {op} {self._logic_child(t.right, t.op, left=False)}", prec
            return f"{self._wrap(t.left, prec)} {op} {self._wrap(t.right, prec, strict=True)}", prec
        if isinstance(t, ast.Compare):
            op, prec = self.CMP[type(t.ops[0])]
            return f"{self._wrap(t.left, prec + 1)} {op} {self._wrap(t.comparators[0], prec + 1)}", prec
        if isinstance(t, ast.UnaryOp):
            if isinstance(t.op, ast.Invert):
                return self.invert(t.operand)
            nested = isinstance(t.operand, ast.UnaryOp) and isinstance(t.operand.op, ast.USub)
            return f"-{self._wrap(t.operand, self.UNARY, strict=nested)}", self.UNARY   # never "--"
        if isinstance(t, ast.Call):
            return self.call(t.func.id, t.args), _ATOM
        raise ValueError(ast.dump(t))   # pragma: no cover (ir.parse admits nothing else)

    def const(self, v):
        return repr(v)

    def name(self, n):
        return n

    def invert(self, operand):
        return f"~{self._wrap(operand, self.UNARY)}", self.UNARY

    def args(self, args):
        return ", ".join(self._p(a)[0] for a in args)


class CPrinter(_Expr):
    """Scalar C99.  labels: label -> the C statement a guard runs (a return
    or a goto of the framing)."""
    real, mask = "double", "int"

    def __init__(self, labels: dict, masks=(), out="out->"):
        super().__init__(masks)
        self.labels = labels
        self.out = out
        self.loops = 0        # Repeats printed so far (their loop variables' numbers)
        self.loop = None      # in a Repeat of lane code: (the iterating lanes' mask, the loop's own names)

    def invert(self, operand):
        return f"!{self._wrap(operand, self.UNARY)}", self.UNARY

    def call(self, fn, args):
        if fn == "sel":
            (m, pm), a, b = self._p(args[0]), self._p(args[1])[0], self._p(args[2])[0]
            return f"({m} ? {a} : {b})" if pm >= self.UNARY else f"(({m}) ? {a} : {b})"
        return f"{fn}({self.args(args)})"

    # statements
    def block(self, body, indent="    ") -> list[str]:
        lines = []
        for s in body:
            lines += self.stmt(s, indent)
        return lines

    def _type(self, s_name, expr):
        if ir.is_mask(expr, self.masks):
            self.masks.add(s_name)
            return self.mask
        return self.real

    def stmt(self, s, ind) -> list[str]:
        if isinstance(s, ir.Comment):
            return [f"{ind}/* {s.text} */"]
        if isinstance(s, ir.Decl):
            if s.kind == "mask":
                self.masks |= set(s.names)
            return [f"{ind}{self.mask if s.kind == 'mask' else self.real} {', '.join(s.names)};"]
        if isinstance(s, ir.Let):
            return [f"{ind}const {self._type(s.name, s.expr)} {s.name} = {self.expr(s.expr)};"]
        if isinstance(s, ir.Set):
            return [f"{ind}{s.name} = {self.expr(s.expr)};"]
        if isinstance(s, ir.Out):
            return [f"{ind}{self.out}{s.field} = {self.expr(s.expr)};"]
        if isinstance(s, ir.Exit):
            return [f"{ind}if ({self.expr(s.cond)}) {self.labels[s.label]}"]
        if isinstance(s, ir.When):
            return [f"{ind}if ({self.expr(s.cond)}) {{"] + self.block(s.body, ind + "    ") + [f"{ind}}}"]
        if isinstance(s, ir.Scope):
            return [f"{ind}{{"] + self.block(s.body, ind + "    ") + [f"{ind}}}"]
        if isinstance(s, ir.Skip):
            return self.skip(s, ind)
        if isinstance(s, ir.Repeat):
            return self.repeat(s, ind)
        raise TypeError(s)   # pragma: no cover

    def repeat(self, s, ind):
        """a for loop that breaks when until holds"""
        self.loops += 1
        it = f"it{self.loops}"
        return ([f"{ind}for (int {it} = 0; {it} < {s.count}; ++{it}) {{"] + self.block(s.body, ind + "    ") +
                [f"{ind}    if ({self.expr(s.until)}) break;", f"{ind}}}"])

    def skip(self, s, ind):
        """the kept values declared before the branch, assigned in it"""
        body = ir.kept_as_sets(s)
        for t in s.body:
            if isinstance(t, ir.Let) and t.name in s.keep:
                self._type(t.name, t.expr)
        reals = [k for k in s.keep if k not in self.masks]
        masks = [k for k in s.keep if k in self.masks]
        # zero where the body is skipped (never read there; compilers cannot always tell)
        head = ([f"{ind}{self.real} {' = 0.0, '.join(reals)} = 0.0;"] if reals else []) + \
               ([f"{ind}{self.mask} {' = 0, '.join(masks)} = 0;"] if masks else [])
        return head + [f"{ind}if ({self.expr(s.cond)}) {{"] + self.block(body, ind + "    ") + [f"{ind}}}"]


class LanePrinter(CPrinter):
    """C on vectors of `width` lanes (GCC/Clang vector extensions), one
    problem per lane.  Guards of "leave" labels become SNM_LEAVE(mask),
    those of "resume" labels SNM_DROP(mask) (macros of the framing); a When
    runs when some lane needs it, its Sets as lane selects; Outs are left to
    the framing, which stores them lane by lane."""

    def __init__(self, kinds: dict, width: int = 2, masks=()):
        super().__init__({}, masks)
        self.kinds = kinds
        self.width = width
        self.real, self.mask = f"snm_v{width}", f"snm_m{width}"

    def invert(self, operand):
        return _Expr.invert(self, operand)

    def _const_like(self, node):
        return all(isinstance(n, (ast.Constant, ast.BinOp, ast.UnaryOp, ast.operator, ast.unaryop, ast.Load))
                   or (isinstance(n, ast.Name) and ir.is_constant(n.id)) for n in ast.walk(node))

    def call(self, fn, args):
        if fn == "sel":
            m = self._p(args[0])[0]
            a, b = (f"SNM_V{self.width}C({self._p(x)[0]})" if self._const_like(x) else self._p(x)[0]
                    for x in args[1:])
            return f"v{self.width}_sel({m}, {a}, {b})"
        if fn in ir.LANEWISE or fn in ("exp", "log"):
            (a,) = args
            if not isinstance(a, ast.Name):
                raise ValueError(f"{fn} takes a name in lane code")
            return f"({self.real}){{" + ", ".join(f"{fn}({a.id}[{k}])" for k in range(self.width)) + "}"
        return f"v{self.width}_{fn}({self.args(args)})"

    def block(self, body, indent="    ") -> list[str]:
        lines, pending = [], []

        def flush():
            if pending:
                conds = [self.expr(pending[0])] if len(pending) == 1 else [self._logic(c) for c in pending]
                lines.append(f"{indent}SNM_LEAVE({' | '.join(conds)});")
                pending.clear()
        for s in body:
            if isinstance(s, ir.Exit) and self.kinds[s.label] == "leave":
                pending.append(s.cond)
                continue
            flush()
            lines += self.stmt(s, indent)
        flush()
        return lines

    def _logic(self, cond):
        s, p = self._p(ir.parse(cond))
        return s if p == _ATOM or p >= self.UNARY else f"({s})"

    def _vec(self, expr):
        """expr, a constant made a vector"""
        t = ir.parse(expr)
        return f"SNM_V{self.width}C({self.expr(expr)})" if self._const_like(t) else self.expr(expr)

    def skip(self, s, ind):
        return self.block(s.body, ind)

    def repeat(self, s, ind):
        """the loop while some live lane iterates: the Sets of values declared
        outside it change the iterating lanes only (act, from the framing's
        live lanes)"""
        self.loops += 1
        act, it = f"act{self.loops}", f"it{self.loops}"
        outer, self.loop = self.loop, (act, ir.local_names(s.body))
        body = self.block(s.body, ind + "    ")
        self.loop = outer
        return [f"{ind}{self.mask} {act} = live;",
                f"{ind}for (int {it} = 0; {it} < {s.count}; ++{it}) {{"] + body + \
            [f"{ind}    {act} &= ~({self.expr(s.until)});", f"{ind}    if (!v{self.width}_any({act})) break;",
             f"{ind}}}"]

    def _lane_mask(self, name, cond=None):
        """the lanes a Set of name changes: cond, and in a loop the iterating ones"""
        loop = self.loop
        masks = ([cond] if cond else []) + ([loop[0]] if loop and name not in loop[1] else [])
        return " & ".join(masks) if masks else None

    def stmt(self, s, ind) -> list[str]:
        if isinstance(s, ir.Out):
            return []
        if isinstance(s, ir.Let) and self._const_like(ir.parse(s.expr)):
            return [f"{ind}const {self.real} {s.name} = {self._vec(s.expr)};"]
        if isinstance(s, ir.Set):
            m = self._lane_mask(s.name)
            if m:
                return [f"{ind}{s.name} = v{self.width}_sel({m}, {self._vec(s.expr)}, {s.name});"]
            return [f"{ind}{s.name} = {self._vec(s.expr)};"]
        if isinstance(s, ir.Exit):
            return [f"{ind}SNM_DROP({self.expr(s.cond)});"]
        if isinstance(s, ir.When):
            if not ir.parse(s.cond).__class__ is ast.Name:
                raise ValueError("When takes a mask name in lane code")
            body = []
            for t in s.body:
                if isinstance(t, ir.Set):
                    m = self._lane_mask(t.name, s.cond)
                    body.append(f"{ind}    {t.name} = v{self.width}_sel({m}, {self._vec(t.expr)}, {t.name});")
                else:
                    body += self.stmt(t, ind + "    ")
            return [f"{ind}if (v{self.width}_any({s.cond})) {{"] + body + [f"{ind}}}"]
        return super().stmt(s, ind)


class NumpyPrinter(_Expr):
    """numpy on (B,) arrays: every guard adds its rows to `gone` (the
    framing solves those again by the general code); Outs go into the dict
    `res`.  A Repeat is a Python loop on the rows still iterating (not gone,
    until not yet true), which ends when none is left (the template defines
    _rows and _at)."""
    BIN = _PY_BIN
    CMP = _PY_CMP
    UNARY = 12
    CONSTANTS = {"HUGE_VAL": "np.inf"}

    def name(self, n):
        if ir.is_constant(n):
            return self.CONSTANTS.get(n, n[4:] if n.startswith("SNM_") else n)
        return n

    def const(self, v):
        return repr(float(v)) if isinstance(v, int) else repr(v)

    def __init__(self, masks=()):
        super().__init__(masks)
        self.loops = 0

    def call(self, fn, args):
        if fn == "sel":
            return f"np.where({self.args(args)})"
        if fn == "fabs":
            return f"np.abs({self.args(args)})"
        if fn in ("sqrt", "exp", "log"):
            return f"np.{fn}({self.args(args)})"
        return f"_{fn}({self.args(args)})"

    def block(self, body, indent="    ") -> list[str]:
        lines = []
        for s in body:
            lines += self.stmt(s, indent)
        return lines

    def stmt(self, s, ind) -> list[str]:
        if isinstance(s, ir.Comment):
            return [f"{ind}# {s.text}"]
        if isinstance(s, ir.Decl):
            return []
        if isinstance(s, (ir.Let, ir.Set)):
            return [f"{ind}{s.name} = {self.expr(s.expr)}"]
        if isinstance(s, ir.Repeat):
            return self.repeat(s, ind)
        if isinstance(s, ir.Out):
            return [f"{ind}res[{s.field!r}] = {self.expr(s.expr)}"]
        if isinstance(s, ir.Exit):
            return [f"{ind}gone |= {self.expr(s.cond)}"]
        if isinstance(s, ir.When):
            body = []
            for t in s.body:
                if isinstance(t, ir.Set):
                    body.append(f"{ind}    {t.name} = np.where({self.expr(s.cond)}, {self.expr(t.expr)}, {t.name})")
                else:
                    body += self.stmt(t, ind + "    ")
            return [f"{ind}if np.any({self.expr(s.cond)}):"] + body
        if isinstance(s, (ir.Scope, ir.Skip)):
            return self.block(s.body, ind)
        raise TypeError(s)   # pragma: no cover

    def repeat(self, s, ind):
        """The loop on the rows still iterating only: the values it reads
        and sets are taken at those rows (idx) before it, a row that stops
        puts its values back, and the loop ends when no row is left."""
        self.loops += 1
        k = self.loops
        inner = ir.local_names(s.body)
        carried = [v for v in dict.fromkeys(t.name for t in ir._flat(s.body) if isinstance(t, ir.Set))
                   if v not in inner]
        read = []
        for t in ir._flat(s.body):
            if isinstance(t, (ir.Let, ir.Set, ir.When)):
                read += sorted(ir.names(t.cond if isinstance(t, ir.When) else t.expr))
        read = [v for v in dict.fromkeys(read + sorted(ir.names(s.until))) if v not in inner and v not in carried]
        idx, keep = f"idx{k}", f"keep{k}"
        lines = [f"{ind}{idx} = np.nonzero(~gone)[0]"]
        lines += [f"{ind}F_{v} = _rows({v}, B)" for v in carried]
        lines += [f"{ind}F_{v} = {v}" for v in read]
        lines += [f"{ind}{v} = _at(F_{v}, {idx})" for v in carried + read]
        lines += [f"{ind}for _ in range({s.count}):", f"{ind}    if {idx}.size == 0:", f"{ind}        break"]
        lines += self.block(s.body, ind + "    ")
        lines += [f"{ind}    {keep} = np.broadcast_to(~np.asarray({self.expr(s.until)}), {idx}.shape)",
                  f"{ind}    if not {keep}.all():"]
        lines += [f"{ind}        F_{v}[{idx}[~{keep}]] = {v}[~{keep}]" for v in carried]
        lines += [f"{ind}        {idx} = {idx}[{keep}]"]
        lines += [f"{ind}        {v} = _at({v}, {keep})" for v in carried + read]
        lines += [f"{ind}for _v, _f in (" + ", ".join(f"({v}, F_{v})" for v in carried) + ",):",
                  f"{ind}    _f[{idx}] = _v"]
        lines += [f"{ind}{v} = F_{v}" for v in carried + read]
        return lines


class _LaneOf(CPrinter):
    """Scalar C of one lane of vector values: every name v is v[lane]."""

    def __init__(self, lane):
        super().__init__({})
        self.lane = lane

    def name(self, n):
        return n if ir.is_constant(n) else f"{n}[{self.lane}]"


def lane_scalar(expr: str, lane: int) -> str:
    """expr for lane `lane` of the vector values it reads, as scalar C."""
    return _LaneOf(lane).expr(expr)



class _Scalar(_Expr):
    """What the printers of the ports share (one problem per call; masks are
    the language's booleans and & and | its && and ||: the expressions are
    pure, so either way): the statements as the language spells them,
    through the few forms each subclass gives.  labels: label -> the
    statement a guard runs; ints: the runtime's integer constants (the
    result's codes); out: the result's name; field(name): a field's name;
    rename: calls under other names (the per-n runtime)."""
    INDENT = "    "
    END = ";"                  # the end of a simple statement
    CONSTANTS: dict = {}
    CALLS: dict = {}

    def __init__(self, labels: dict, ints=(), out="out", field=None, rename=None, masks=()):
        super().__init__(masks)
        self.labels, self.ints, self.out, self.rename = labels, set(ints), out, rename or {}
        self.field = field or (lambda f: f)
        self.int_names: set = set()
        self.loops = 0

    def name(self, n):
        return self.CONSTANTS.get(n, n)

    def invert(self, operand):
        return f"!{self._wrap(operand, self.UNARY)}", self.UNARY

    def _is_int(self, node) -> bool:
        """whether an expression is an integer (an int literal, a code, a sel of them)"""
        if isinstance(node, ast.Constant):
            return isinstance(node.value, int) and not isinstance(node.value, bool)
        if isinstance(node, ast.Name):
            return node.id in self.ints or node.id in self.int_names
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub):
            return self._is_int(node.operand)
        if isinstance(node, ast.Call) and node.func.id == "sel":
            return self._is_int(node.args[1]) and self._is_int(node.args[2])
        return False

    def call(self, fn, args):
        if fn == "sel":
            return self.select(args)
        return f"{self.CALLS.get(fn, self.rename.get(fn, fn))}({self.args(args)})"

    # the forms of the language
    def select(self, args) -> str:
        raise NotImplementedError

    def declare(self, names, mask: bool) -> list[str]:
        """mutable values, zero (false) until set"""
        raise NotImplementedError

    def let(self, name, expr) -> str:
        raise NotImplementedError

    def loop(self, count) -> str:
        """the head of a loop of count iterations"""
        raise NotImplementedError

    def cond(self, expr) -> str:
        """an if's condition as the language writes it"""
        return self.expr(expr)

    def block(self, body, indent=None, read_after=None) -> list[str]:
        """body's statements; read_after: the names the framing reads after
        it (for a language that must know what is never read: Go)."""
        indent = self.INDENT if indent is None else indent
        lines = []
        for s in body:
            lines += self.stmt(s, indent)
        return lines

    def _target(self, field):
        base, _, idx = field.partition("[")
        return f"{self.out}.{self.field(base)}" + (f"[{idx}" if idx else "")

    def _if(self, cond, body, ind):
        return [f"{ind}if {self.cond(cond)} {{"] + self.block(body, ind + self.INDENT) + [f"{ind}}}"]

    def stmt(self, s, ind) -> list[str]:
        e = self.END
        if isinstance(s, ir.Comment):
            return [f"{ind}// {s.text}"]
        if isinstance(s, ir.Decl):
            if s.kind == "mask":
                self.masks |= set(s.names)
            return [ind + line for line in self.declare(s.names, s.kind == "mask")]
        if isinstance(s, ir.Let):
            if ir.is_mask(s.expr, self.masks):
                self.masks.add(s.name)
            elif self._is_int(ir.parse(s.expr)):
                self.int_names.add(s.name)
            return [f"{ind}{self.let(s.name, s.expr)}"]
        if isinstance(s, ir.Set):
            return [f"{ind}{s.name} = {self.expr(s.expr)}{e}"]
        if isinstance(s, ir.Out):
            return [f"{ind}{self._target(s.field)} = {self.expr(s.expr)}{e}"]
        if isinstance(s, ir.Exit):
            return self.guard(s.cond, self.labels[s.label], ind)
        if isinstance(s, ir.When):
            return self._if(s.cond, s.body, ind)
        if isinstance(s, ir.Scope):
            return [f"{ind}{{"] + self.block(s.body, ind + self.INDENT) + [f"{ind}}}"]
        if isinstance(s, ir.Skip):
            # the kept values declared before the branch, assigned in it
            for t in s.body:
                if isinstance(t, ir.Let) and t.name in s.keep and ir.is_mask(t.expr, self.masks):
                    self.masks.add(t.name)
            reals = [k for k in s.keep if k not in self.masks]
            masks = [k for k in s.keep if k in self.masks]
            head = (self.declare(reals, False) if reals else []) + (self.declare(masks, True) if masks else [])
            return [ind + line for line in head] + self._if(s.cond, ir.kept_as_sets(s), ind)
        if isinstance(s, ir.Repeat):
            self.loops += 1
            return ([f"{ind}{self.loop(s.count)} {{"] + self.block(s.body, ind + self.INDENT)
                    + self.guard(s.until, "break", ind + self.INDENT) + [f"{ind}}}"])
        raise TypeError(s)   # pragma: no cover

    def guard(self, cond, what, ind) -> list[str]:
        """`if cond { what }`: a guard's statement, or a loop's break"""
        return [f"{ind}if {self.cond(cond)} {{ {what}{self.END} }}"]


class GoPrinter(_Scalar):
    """Go: sel(m, a, b) the runtime's sel (seli where both sides are ints),
    no semicolons, and `_ = name` for the values nothing reads (Go refuses
    unused locals)."""
    BIN = {ast.Add: ("+", 4), ast.Sub: ("-", 4), ast.Mult: ("*", 5), ast.Div: ("/", 5),
           ast.BitAnd: ("&&", 2), ast.BitOr: ("||", 1)}
    CMP = {ast.Lt: ("<", 3), ast.Gt: (">", 3), ast.LtE: ("<=", 3), ast.GtE: (">=", 3),
           ast.Eq: ("==", 3), ast.NotEq: ("!=", 3)}
    UNARY = 6
    INDENT = "\t"
    END = ""
    read = frozenset()          # the names read anywhere (block's read_after sets them)
    CONSTANTS = {"HUGE_VAL": "hugeVal", "DBL_EPSILON": "dblEpsilon"}
    CALLS = {"sqrt": "math.Sqrt", "fabs": "math.Abs", "exp": "math.Exp", "log": "math.Log"}

    def select(self, args):
        return f"{'seli' if self._is_int(ast.Call(ast.Name('sel'), args, [])) else 'sel'}({self.args(args)})"

    def declare(self, names, mask):
        return [f"var {', '.join(names)} {'bool' if mask else 'float64'}"]

    def let(self, name, expr):
        return f"{name} := {self.expr(expr)}"

    def loop(self, count):
        it = f"it{self.loops}"
        return f"for {it} := 0; {it} < {count}; {it}++"

    def guard(self, cond, what, ind):     # gofmt's form: the statement on its own line
        return [f"{ind}if {self.cond(cond)} {{", f"{ind}\t{what}", f"{ind}}}"]

    def block(self, body, indent=None, read_after=None) -> list[str]:
        """body's statements; read_after (at the top level): the names the
        framing reads after it.  Each block ends with `_ = name` for the
        values it defines that nothing reads."""
        indent = self.INDENT if indent is None else indent
        if read_after is not None:
            self.read = set(read_after) | ir.read_names(body)
        defined = []
        for s in body:
            if isinstance(s, ir.Let):
                defined.append(s.name)
            elif isinstance(s, ir.Decl):
                defined += list(s.names)
            elif isinstance(s, ir.Skip):
                defined += list(s.keep)
        return super().block(body, indent) + [f"{indent}_ = {v}" for v in dict.fromkeys(defined)
                                              if v not in self.read]


class TsPrinter(_Scalar):
    """TypeScript: sel(m, a, b) the conditional operator, a Let a const;
    every number is a double (the result's codes too)."""
    BIN = {ast.Add: ("+", 11), ast.Sub: ("-", 11), ast.Mult: ("*", 12), ast.Div: ("/", 12),
           ast.BitAnd: ("&&", 4), ast.BitOr: ("||", 3)}
    CMP = {ast.Lt: ("<", 9), ast.Gt: (">", 9), ast.LtE: ("<=", 9), ast.GtE: (">=", 9),
           ast.Eq: ("===", 8), ast.NotEq: ("!==", 8)}
    UNARY = 14
    INDENT = "  "
    CONSTANTS = {"HUGE_VAL": "Infinity", "DBL_EPSILON": "Number.EPSILON"}
    CALLS = {"sqrt": "Math.sqrt", "fabs": "Math.abs", "exp": "Math.exp", "log": "Math.log"}

    def select(self, args):
        return f"({self._wrap(args[0], 3)} ? {self._wrap(args[1], 3)} : {self._wrap(args[2], 3)})"

    def cond(self, expr):
        return f"({self.expr(expr)})"

    def declare(self, names, mask):
        ty, zero = ("boolean", "false") if mask else ("number", "0")
        return [f"let {', '.join(f'{v}: {ty} = {zero}' for v in names)};"]

    def let(self, name, expr):
        return f"const {name} = {self.expr(expr)};"

    def loop(self, count):
        it = f"it{self.loops}"
        return f"for (let {it} = 0; {it} < {count}; {it}++)"


class _TypedNumbers(_Scalar):
    """A statically typed port: a number is a float literal but in an
    integer expression (the result's codes), which stays an int."""

    def __init__(self, *args, **kw):
        super().__init__(*args, **kw)
        self.in_int = False       # printing an integer expression

    def const(self, v):
        return repr(v) if self.in_int or isinstance(v, float) else repr(float(v))

    def expr(self, text: str) -> str:
        t = ir.parse(text)
        outer, self.in_int = self.in_int, self._is_int(t)
        try:
            return self._p(t)[0]
        finally:
            self.in_int = outer


class RustPrinter(_TypedNumbers):
    """Rust: && and || bind looser than comparisons there (as needed), which
    do not chain; sel(m, a, b) an if-expression; no implicit int -> float."""
    BIN = {ast.Add: ("+", 10), ast.Sub: ("-", 10), ast.Mult: ("*", 11), ast.Div: ("/", 11),
           ast.BitAnd: ("&&", 4), ast.BitOr: ("||", 3)}
    CMP = {ast.Lt: ("<", 5), ast.Gt: (">", 5), ast.LtE: ("<=", 5), ast.GtE: (">=", 5),
           ast.Eq: ("==", 5), ast.NotEq: ("!=", 5)}
    UNARY = 13
    CONSTANTS = {"HUGE_VAL": "f64::INFINITY", "DBL_EPSILON": "f64::EPSILON"}
    CALLS = {"sqrt": "f64::sqrt", "fabs": "f64::abs", "exp": "f64::exp", "log": "f64::ln"}

    def _p(self, t):
        if isinstance(t, ast.Compare):      # comparisons do not chain in Rust: parenthesise their operands
            op, prec = self.CMP[type(t.ops[0])]
            return f"{self._wrap(t.left, prec + 1, strict=True)} {op} " \
                   f"{self._wrap(t.comparators[0], prec + 1, strict=True)}", prec
        return super()._p(t)

    def select(self, args):
        return f"(if {self._p(args[0])[0]} {{ {self._p(args[1])[0]} }} else {{ {self._p(args[2])[0]} }})"

    def declare(self, names, mask):
        ty, zero = ("bool", "false") if mask else ("f64", "0.0")
        return [f"let mut {v}: {ty} = {zero};" for v in names]

    def let(self, name, expr):
        return f"let {name} = {self.expr(expr)};"

    def loop(self, count):
        return f"for _ in 0..{count}"


@dataclass(frozen=True)
class _Call:
    """JavaPrinter: a call of the method that holds a part of a body"""
    method: int


class JavaPrinter(_TypedNumbers):
    """Java: a method's bytecode is limited (64 KiB, and HotSpot compiles no
    method above 8000 bytes), so a body is split into methods of about
    BUDGET expression nodes each, in program order; a Skip, Repeat or When
    too large for one is split inside.  A value that more than one method
    sees is a field of the solver object (so a solver is one per thread),
    the others are locals; each method loads the inputs it reads from x and
    y.  A method that can end the problem returns its code, or GO_ON.
    params: the methods' parameters (as PARAMS), part: their names' stem,
    prefix: the fields' (a second program printed into the same class)."""
    BIN = TsPrinter.BIN
    CMP = {**TsPrinter.CMP, ast.Eq: ("==", 8), ast.NotEq: ("!=", 8)}
    UNARY = 14
    CONSTANTS = {"HUGE_VAL": "Double.POSITIVE_INFINITY"}
    CALLS = {"sqrt": "Math.sqrt", "fabs": "Math.abs", "exp": "Math.exp", "log": "Math.log"}
    BUDGET = 2400
    #: the framing's own names (the parameters, a part's code, the loops' it<k>) and Java's keywords that could
    #: be names; FRAMED: the core's and the solver's names (the map entry's runtime's too), which a field or a value
    #: the core reads must not be
    RESERVED = frozenset({"x", "y", "out", "code", "GO_ON", "int", "double", "boolean", "final", "new", "case",
                          "default", "char", "byte", "short", "long", "float", "this", "if", "for", "do", "goto"})
    FRAMED = frozenset({"s", "q", "xs", "ys", "ex", "ey", "N", "M", "accQ", "accX", "accY", "candDf", "candOk", "candP",
                        "candT", "candU", "decA", "decC", "decCw", "decEb", "decFam", "decL0", "decLx", "decP",
                        "decQ", "decTolRes", "decV", "decW", "decX", "decX0", "memN", "memP", "memT", "memU"})
    #: a method's parameters, as declared and as passed
    PARAMS = ("final double[] x, final double[] y, final Result out", "x, y, out")

    def __init__(self, *args, params=None, part="part", prefix="", **kw):
        super().__init__(*args, **kw)
        if params is not None:
            self.PARAMS = params
        self.part, self.prefix = part, prefix
        self.inputs: dict = {}               # input name -> its load
        self.parts: list = []                # the methods' bodies (statements, _Calls among them)
        self.printed: dict = {}              # method number -> its text
        self.fields: dict = {}               # field name -> its Java type
        self.shared: set = set()

    def select(self, args):
        return f"({self._wrap(args[0], 3)} ? {self._wrap(args[1], 3)} : {self._wrap(args[2], 3)})"

    def cond(self, expr):
        return f"({self.expr(expr)})"

    def name(self, n):
        return self.prefix + n if n in self.shared else super().name(n)

    def _type(self, name, mask):
        ty = "boolean" if mask else ("int" if name in self.int_names else "double")
        if name in self.shared:
            if self.fields.setdefault(name, ty) != ty:
                raise ValueError(f"{name} is a {self.fields[name]} and a {ty}")
        return ty

    def declare(self, names, mask):
        zero = "false" if mask else "0.0"
        for v in names:
            self._type(v, mask)
        own = [v for v in names if v not in self.shared]
        return [f"{self.name(v)} = {zero};" for v in names if v in self.shared] + \
            ([f"{'boolean' if mask else 'double'} {', '.join(f'{v} = {zero}' for v in own)};"] if own else [])

    def let(self, name, expr):
        ty = self._type(name, name in self.masks)
        return f"{self.name(name)} = {self.expr(expr)};" if name in self.shared else \
            f"final {ty} {name} = {self.expr(expr)};"

    def loop(self, count):
        it = f"it{self.loops}"
        return f"for (int {it} = 0; {it} < {count}; {it}++)"

    # the split into methods
    @staticmethod
    def _cost(st) -> int:
        """a statement's size: its expressions' nodes, and its body's"""
        expr = getattr(st, "expr", None) or getattr(st, "cond", None) or getattr(st, "until", None)
        own = 2 + (sum(1 for _ in ast.walk(ir.parse(expr))) if expr else 0)
        if isinstance(st, ir.Comment):
            return 0
        if isinstance(st, ir.Decl):
            return 2 * len(st.names)
        return own + sum(JavaPrinter._cost(t) for t in getattr(st, "body", ()))

    def _split(self, body) -> list:
        """body as statements of one method: runs of statements become
        _Calls of new methods, too large a nested body is split itself"""
        out, run, size = [], [], 0

        def flush():
            nonlocal run, size
            if run:
                self.parts.append(run)
                out.append(_Call(len(self.parts) - 1))
            run, size = [], 0
        for st in body:
            c = self._cost(st)
            if c > self.BUDGET and isinstance(st, (ir.Skip, ir.Repeat, ir.When, ir.Scope)):
                flush()
                out.append(dataclasses.replace(st, body=tuple(self._split(st.body))))
                continue
            if size + c > self.BUDGET:
                flush()
            run.append(st)
            size += c
        flush()
        return out

    def _seen(self, body) -> set:
        """the names a method's statements define or read (not its calls')"""
        seen = set()
        for st in self._flat(body):
            if isinstance(st, (ir.Let, ir.Set)):
                seen.add(st.name)
            elif isinstance(st, ir.Decl):
                seen |= set(st.names)
            elif isinstance(st, ir.Skip):
                seen |= set(st.keep)
            for e in (getattr(st, "expr", None), getattr(st, "cond", None), getattr(st, "until", None)):
                seen |= ir.names(e) if e else set()
        return seen

    def _flat(self, body):
        for st in body:
            if isinstance(st, _Call):
                continue
            yield st
            if hasattr(st, "body"):
                yield from self._flat(st.body)

    def _exits(self, body) -> bool:
        """whether a method's statements, or those of the methods it calls, can end the problem"""
        for st in body:
            if isinstance(st, ir.Exit) or (isinstance(st, _Call) and self._exits(self.parts[st.method])) or (
                    hasattr(st, "body") and self._exits(st.body)):
                return True
        return False

    def program(self, body, read_after, inputs) -> list[str]:
        """The lines of the solver's core for body (inputs: name -> its
        load; the core reads read_after); the parts' methods are in
        .methods() after it, the fields in .field_lines()."""
        self.inputs = dict(inputs)
        for st in ir.Program("", {}, body, {}).statements():    # the masks and ints, before the split hides them
            if isinstance(st, ir.Decl) and st.kind == "mask":
                self.masks |= set(st.names)
            elif isinstance(st, ir.Let) and ir.is_mask(st.expr, self.masks):
                self.masks.add(st.name)
            elif isinstance(st, ir.Let) and self._is_int(ir.parse(st.expr)):
                if not any(isinstance(t, ast.Name) and t.id in self.ints for t in ast.walk(ir.parse(st.expr))):
                    raise ValueError(f"{st.name} = {st.expr}: an integer that is not a code (Java would keep it an "
                                     "int, and divide it as one)")
                self.int_names.add(st.name)
        seen = self._seen(body)
        reserved = self.RESERVED | set(self.PARAMS[1].split(", "))
        clash = {nm for nm in seen if nm in reserved or (nm.startswith("it") and nm[2:].isdigit())}
        if clash:
            raise ValueError(f"names the Java framing uses: {sorted(clash)}")
        top = self._split(body)
        seen = [self._seen(top) | set(read_after)] + [self._seen(p) for p in self.parts]
        count: dict = {}
        for s in seen:
            for nm in s - set(self.inputs):
                count[nm] = count.get(nm, 0) + 1
        self.shared = {nm for nm, c in count.items() if c > 1}
        # the core's locals (s, q) would hide a field it reads; a field named as the solver's is declared twice
        framed = (set(read_after) & self.FRAMED) | (self.shared & (self.FRAMED - {"s", "q"}))
        if framed:
            raise ValueError(f"values under the framing's names: {sorted(framed)}")
        return self._loads(seen[0], self.INDENT * 2) + self.block(top, self.INDENT * 2)

    def _loads(self, seen, ind=None):
        ind = self.INDENT if ind is None else ind
        return [f"{ind}final double {nm} = {ld};" for nm, ld in self.inputs.items() if nm in seen]

    def stmt(self, s, ind) -> list[str]:
        if isinstance(s, ir.Set):
            return [f"{ind}{self.name(s.name)} = {self.expr(s.expr)};"]
        if not isinstance(s, _Call):
            return super().stmt(s, ind)
        k, body = s.method, self.parts[s.method]
        if k not in self.printed:
            exits = self._exits(body)
            lines = self._loads(self._seen(body)) + self.block(body)
            head = f"private {'int' if exits else 'void'} {self.part}{k}({self.PARAMS[0]}) {{"
            self.printed[k] = "\n".join([head] + lines + ([f"{self.INDENT}return GO_ON;"] if exits else []) + ["}"])
        if self._exits(body):
            return [f"{ind}{{", f"{ind}{self.INDENT}final int code = {self.part}{k}({self.PARAMS[1]});",
                    f"{ind}{self.INDENT}if (code != GO_ON) return code;", f"{ind}}}"]
        return [f"{ind}{self.part}{k}({self.PARAMS[1]});"]

    def methods(self) -> list[str]:
        return [self.printed[k] for k in sorted(self.printed)]

    def field_lines(self) -> list[str]:
        by_type: dict = {}
        for nm, ty in self.fields.items():
            by_type.setdefault(ty, []).append(nm)
        return [f"private {ty} {', '.join(self.prefix + v for v in names[i:i + 12])};" for ty, names in by_type.items()
                for i in range(0, len(names), 12)]
