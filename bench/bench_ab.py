"""The generated C of the working tree against that of a git revision, timed in
one process in alternating rounds (the best round of each over 1000 generic
instances per n).  On a shared machine whose noise between runs reaches 1.5x,
this is how a change of a few per cent is measured; the medians of
`bench_c.py` are for the absolute table.

    python bench/bench_ab.py [--rev REV] [--n 3 4] [--flags="-O3 -march=native"] [--batch]

REV defaults to HEAD (the last commit); the printout is ns per solve of REV
(A) and of the working tree (B), and B / A; --batch times one
snm_solve_batch_n call per round instead of the loop over snm_solve_n.
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile
from pathlib import Path

from bench_c import problem_blob
from snmotion.verify import instances
from snmotion.verify.linalg import to_floats

ROOT = Path(__file__).resolve().parent.parent
GEN = ROOT / "generated" / "c"
CC = os.environ.get("CC", "cc")


def _blob(n, count):
    probs = [instances.make(n, "generic", s, digits=25) for s in range(count)]
    return problem_blob(n, [to_floats(p.x) for p in probs], [to_floats(p.y) for p in probs])


def ab(n, rev, flags, count=1000, batch=False):
    # every public function of the header is renamed per build (A_..., B_...),
    # so the two objects link side by side; snm_solve_n is A_solve / B_solve
    names = sorted(set(re.findall(rf"\bint (snm_\w+_n{n})\(", (GEN / f"snm_n{n}.h").read_text())))
    names.remove(f"snm_solve_n{n}")
    names.insert(0, f"snm_solve_n{n}")
    with tempfile.TemporaryDirectory() as td:
        td = Path(td)
        old = subprocess.run(["git", "show", f"{rev}:generated/c/snm_n{n}.c"], cwd=ROOT, capture_output=True,
                             text=True)
        if old.returncode != 0:
            sys.exit(f"bench_ab: no generated/c/snm_n{n}.c at {rev}: {old.stderr.strip()}")
        (td / "a.c").write_text(old.stdout)
        objs = []
        for tag, src in (("A", td / "a.c"), ("B", GEN / f"snm_n{n}.c")):
            obj = td / f"{tag}.o"
            ren = [f"-D{s}={tag}_{s}" for s in names[1:]] + [f"-D{names[0]}={tag}_solve"]
            subprocess.run([CC, "-std=c99", *flags, "-I", str(GEN), *ren, "-c", str(src), "-o", str(obj)], check=True)
            objs.append(str(obj))
        drv = td / "ab.c"
        drv.write_text((ROOT / "bench" / "bench_ab.c.in").read_text().replace("@N@", str(n)))
        exe = td / "ab"
        subprocess.run([CC, "-std=c99", "-O2", *(["-DBATCH"] if batch else []), "-I", str(GEN), str(drv), *objs,
                        "-o", str(exe), "-lm"], check=True)
        out = subprocess.run([str(exe)], input=_blob(n, count), capture_output=True, check=True).stdout.split()
        return float(out[0]), float(out[1])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rev", default="HEAD")
    ap.add_argument("--n", type=int, nargs="+", default=[3, 4, 5, 6])
    ap.add_argument("--flags", default="-O2", help='compiler flags of both builds, one string (default "-O2")')
    ap.add_argument("--batch", action="store_true", help="time snm_solve_batch_n instead of the loop")
    a = ap.parse_args()
    if subprocess.run(["git", "rev-parse", "--verify", "--quiet", f"{a.rev}^{{commit}}"], cwd=ROOT,
                      capture_output=True).returncode != 0:
        sys.exit(f"bench_ab: {a.rev!r} is not a commit of this repository")
    print(f"{'n':>2} {a.rev + ' (A) ns':>16} {'tree (B) ns':>12} {'B/A':>6}")
    for n in a.n:
        ta, tb = ab(n, a.rev, a.flags.split(), batch=a.batch)
        print(f"{n:>2} {ta:>16.0f} {tb:>12.0f} {tb / ta:>6.3f}")


if __name__ == "__main__":
    sys.exit(main())
