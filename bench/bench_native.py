"""The n = 3 solver against OpenCV natively (`make bench-native`).

One C++ process per set of compiler flags (bench/bench_native.cpp, with
generated/c/snm_n3.c compiled at those flags; OpenCV is Debian's
libopencv-dev, built with its own), the same generic scenes
(verify.scenes, "front", K = I) for every method, each method checked for
finding the truth in every scene, then 31 interleaved rounds over all
scenes; medians with their range, and ratios to OpenCV's method with the
same input.

PoseLib and COLMAP are not in this table: the registries this project
builds from carry PoseLib only as compiled Python wheels (poselib on PyPI,
no source distribution) and COLMAP as Debian's `colmap` program and the
pycolmap wheels (no library or headers), so neither can be linked from C++
here; docs/peers.md compares them from Python (`make bench-peers`).

    python bench/bench_native.py [--count 2000] [--update-doc docs/performance.md]
"""
from __future__ import annotations

import argparse
import statistics
import struct
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from docpage import stamp, update_section  # noqa: E402
from snmotion.verify import scenes  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
GEN = ROOT / "generated" / "c"
FLAGS = (("-O2",), ("-O3", "-march=native"))
#: each method and the OpenCV method with the same input (its ratio's denominator)
PAIRS = {"ours: snm_solve_n3": "OpenCV: getPerspectiveTransform", "ours: snm_solve_batch_n3": "OpenCV: getPerspectiveTransform",
         "ours: snm_decompose_n3": "OpenCV: decomposeHomographyMat"}


def _opencv_flags() -> list[str]:
    try:
        out = subprocess.run(["pkg-config", "--cflags", "--libs", "opencv4"], capture_output=True, text=True,
                             check=True).stdout.split()
    except (OSError, subprocess.CalledProcessError):
        sys.exit("bench_native: OpenCV's C++ library is not installed (Debian: apt-get install libopencv-dev; "
                 "`make bench-native` does it)")
    # only the modules the driver uses (the full list links every OpenCV module)
    keep = ("-lopencv_core", "-lopencv_imgproc", "-lopencv_calib3d", "-lopencv_features2d", "-lopencv_flann")
    return [f for f in out if not f.startswith("-lopencv_") or f in keep]


def blob(count: int) -> bytes:
    out = [struct.pack("<i", count)]
    for s in range(count):
        sc = scenes.make("front", s)
        out.append(np.concatenate([sc.x.ravel(), sc.y.ravel(), sc.H.ravel(), sc.U.ravel(), sc.t, sc.p])
                   .astype("<f8").tobytes())
    return b"".join(out)


def run(flags, data: bytes, cv: list[str], td: Path) -> list[tuple[str, int, int, float, list[float]]]:
    exe = td / ("bench" + "".join(flags).replace("=", "_").replace("-", "_"))
    obj = td / (exe.name + ".o")
    subprocess.run(["cc", "-std=c99", *flags, "-I", str(GEN), "-c", str(GEN / "snm_n3.c"), "-o", str(obj)], check=True)
    subprocess.run(["c++", "-std=c++17", *flags, "-I", str(GEN), str(ROOT / "bench" / "bench_native.cpp"), str(obj),
                    "-o", str(exe), *cv, "-lm"], check=True)
    out = subprocess.run([str(exe)], input=data, capture_output=True, check=True).stdout.decode()
    rows = []
    for line in out.splitlines():
        name, found, count, tol, *ns = line.split("\t")
        rows.append((name, int(found), int(count), float(tol), [float(v) for v in ns]))
    return rows


def versions() -> str:
    cc = subprocess.run(["cc", "--version"], capture_output=True, text=True).stdout.splitlines()[0]
    cv = subprocess.run(["pkg-config", "--modversion", "opencv4"], capture_output=True, text=True).stdout.strip()
    return f"{cc}; OpenCV {cv} (Debian's libopencv-dev)"


def table(results: dict, count: int) -> str:
    lines = [f"Measured by `make bench-native` on {stamp()}; {versions()}. {count} generic scenes, 31 interleaved "
             "rounds in one process per row of flags; ns per call, median (min-max); found: scenes where a returned "
             "pose is within tol of the truth.", "",
             "| flags | method | ns per call | ratio to OpenCV (same input) | found (tol) |", "|---|---|---|---|---|"]
    for flags, rows in results.items():
        med = {name: statistics.median(ns) for name, _, _, _, ns in rows}
        for name, found, n, tol, ns in rows:
            peer = next((p for k, p in PAIRS.items() if name.startswith(k)), None)
            base = next((v for k, v in med.items() if peer and k.startswith(peer)), None)
            ratio = f"{med[name] / base:.3f}" if base else "1"
            lines.append(f"| {' '.join(flags)} | {name} | {med[name]:.0f} ({min(ns):.0f}-{max(ns):.0f}) | {ratio} | "
                         f"{found}/{n} ({tol:g}) |")
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--count", type=int, default=2000)
    ap.add_argument("--update-doc", metavar="PAGE", help="write the table into the page's bench-native section")
    a = ap.parse_args(argv)
    cv = _opencv_flags()
    data = blob(a.count)
    with tempfile.TemporaryDirectory() as td:
        results = {flags: run(flags, data, cv, Path(td)) for flags in FLAGS}
    text = table(results, a.count)
    print(text)
    if a.update_doc:
        update_section(a.update_doc, "bench-native", text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
