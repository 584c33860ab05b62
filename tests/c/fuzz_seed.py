"""Seed corpus for tests/c/fuzz.sh: every instance kind as a fuzz input
(mode byte 0 = solve; 1 and 2 = decompose with and without y, m = n+1)."""
import struct
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))
from snmotion.verify import instances, solve  # noqa: E402

n, out = int(sys.argv[1]), Path(sys.argv[2])
out.mkdir(parents=True, exist_ok=True)
m = n + 1
for kind in instances.kinds_for(n):
    inst = instances.make(n, kind, 0, digits=25)
    x = [float(inst.x[r, c]) for r in range(n) for c in range(m)]
    y = [float(inst.y[r, c]) for r in range(n) for c in range(m)]
    (out / f"seed-{kind}-solve").write_bytes(bytes([0]) + struct.pack(f"<{2 * n * m}d", *x, *y))
    res = solve(inst.x, inst.y, dps=25)
    if res.L is not None:
        L = [float(res.L[r, c]) for r in range(n) for c in range(n)]
        mode = 3 * (m - 1)            # m points: (byte // 3) % 8 + 1 = m
        for k in (1, 2):
            xs = [float(inst.x[r, c]) for r in range(n) for c in range(m)]
            ys = [float(inst.y[r, c]) for r in range(n) for c in range(m)]
            (out / f"seed-{kind}-decompose{k}").write_bytes(
                bytes([mode + k]) + struct.pack(f"<{n * n + 2 * n * m}d", *L, *xs, *ys))
