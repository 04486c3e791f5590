"""Writes the seed corpus of both fuzz targets (fuzz/corpus/<target>/).

solve_bytes inputs follow the decoder of src/lib.rs byte for byte: an
ordering byte, a header byte (poses + 9·landmarks + 45·scalars), the initial
values, then factors (kind, pose, pose, landmark, scalar, scalar, numbers,
noise, kernel). Run: python3 fuzz/seed_corpus.py
"""
import math
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))


def num(x):
    b = x * 16 + 128
    if b == int(b) and 0 <= b <= 255:
        return bytes([0, int(b)])  # the grid: (byte - 128) / 16
    return bytes([255]) + struct.pack("<d", x)  # raw bits


def sig(s):
    return bytes([0, round((math.log10(s) + 8) * 16)])


def sigmas(*ss):
    return bytes([0]) + b"".join(sig(s) for s in ss)


def factor(kind, p=0, q=0, l=0, s=0, t=0):
    return bytes([kind, p, q, l, s, t])


L2 = bytes([0])
HUBER = bytes([210, 1, 0, 43])  # a kernel: huber, k = 43/32


def lin(vars_, coeffs, z, info):
    s = vars_[0]
    t = vars_[1] if len(vars_) > 1 else vars_[0]
    b = factor(6, 0, 0, 0, s, t) + bytes([1 if len(vars_) == 2 else 0])
    return b + b"".join(num(c) for c in coeffs) + num(z) + num(info) + L2


def solve_bytes():
    out = {}
    d = bytes([0, 4 + 9 * 1])
    for x, y, t in [(0, 0, 0), (1, 0.125, 1.5), (1, 1, 3.125), (0, 1, -1.625)]:
        d += num(x) + num(y) + num(t)
    d += num(0.5) + num(0.5)
    d += factor(0, 0) + num(0) * 3 + sigmas(0.01, 0.01, 0.01) + L2
    for i in range(4):
        d += factor(1, i, (i + 1) % 4) + num(1) + num(0) + num(1.5625)
        d += sigmas(0.1, 0.1, 0.05) + (HUBER if i == 3 else L2)
    d += factor(2, 1, 0, 0) + num(0.75) + num(0.5) + sigmas(0.1, 0.05) + L2
    d += factor(3, 2, 0, 0) + num(-2.0) + sigmas(0.05) + L2
    out["square_loop_landmark"] = d

    d = bytes([1, 45 * 3]) + num(0) * 3
    d += lin([0], [1], 0, 1) + lin([0, 1], [-1, 1], 1, 1)
    d += lin([1, 2], [-1, 1], 1, 1) + lin([2], [1], 1.5, 1)
    out["worked_example_scalars"] = d

    d = bytes([4, 2 + 9 * 2])
    d += num(0) * 3 + num(1) + num(0) + num(0)
    d += num(2) + num(1) + num(2) + num(-1)
    info = [100, 0, 0, 100, 0, 1000]  # upper triangle, row-major
    d += factor(1, 0, 1) + num(1) + num(0) + num(0) + bytes([2])
    d += b"".join(num(v) for v in info) + L2
    d += factor(4, 0, 0, 0) + num(2) + num(1) + sigmas(0.1, 0.1) + L2
    d += factor(4, 1, 0, 1) + num(1) + num(-1) + sigmas(0.1, 0.1) + L2
    d += factor(5, 0, 0, 1) + num(2) + num(-1) + sigmas(1, 1) + L2
    out["no_prior_points"] = d

    d = bytes([2, 3])
    d += num(0) * 3 + num(1) + num(0) * 2 + num(2) + num(0) * 2
    d += factor(0, 0) + num(0) * 3 + sigmas(1, 1, 1) + L2
    d += factor(1, 0, 1) + bytes([225]) + num(0) * 2 + sigmas(1, 1, 1) + L2
    d += factor(1, 1, 2) + bytes([222]) + num(0) * 2 + sigmas(1, 1, 1) + L2
    d += factor(1, 0, 2) + num(2) + num(0) * 2 + bytes([2])
    d += bytes([228]) + num(0) * 2 + bytes([228]) + num(0) + bytes([229]) + L2
    d += factor(1, 1, 2) + num(1) + num(0) * 2 + bytes([3])
    d += b"".join(num(v) for v in [1, 0.5, 0, 0, 1, 0, 0, 0, 1]) + L2
    out["extremes"] = d
    return out


G2O = {
    "square.g2o": """VERTEX_SE2 0 0 0 0
VERTEX_SE2 1 1.1 0 1.5
VERTEX_SE2 2 1 0.9 3.1
VERTEX_SE2 3 0.1 1 -1.6
EDGE_SE2 0 1 1 0 1.5707963 100 0 0 100 0 400
EDGE_SE2 1 2 1 0 1.5707963 100 0 0 100 0 400
EDGE_SE2 2 3 1 0 1.5707963 100 0 0 100 0 400
EDGE_SE2 3 0 1 0 1.5707963 100 0 0 100 0 400
""",
    "points_prior_fix.g2o": """# poses, points, a prior and a FIX
VERTEX_SE2 10 0 0 0
VERTEX_SE2 20 1 0 0.1
VERTEX_XY 30 2 1
VERTEX_POINT_XY 31 -1 2
EDGE_PRIOR_SE2 10 0 0 0 1e6 0 0 1e6 0 1e6
EDGE_SE2 10 20 1 0 0.1 100 0 0 100 0 1000
EDGE_SE2_XY 10 30 2 1 10 0 10
EDGE_SE2_POINT_XY 20 31 -2 2 10 1 10
FIX 20
VERTEX_SE3:QUAT 99 0 0 0 0 0 0 1
""",
    "toro.graph": """VERTEX2 0 0 0 0
VERTEX2 1 1 0 0
VERTEX2 2 2 0 0.5
EDGE2 0 1 1 0 0 100 0 100 1000 0 0
EDGE2 1 2 1 0 0.5 2.7e12 0 2.7e12 1e1 0 0
EDGE2 2 0 -2 0.5 -0.5 1 0 1 1 0 0\r
FIX 0
""",
    "errors.g2o": """VERTEX_SE2 0 0 0 0
VERTEX_SE2 1 1 0 0
EDGE_SE2 0 1 1 0 0 1 0 0 1 0 1
EDGE_SE2 0 1 nan 0 0 1 0 0 1 0 1
EDGE_SE2 0 1 1e300 0 0 1 0 0 1 0 1
EDGE_SE2 0 1 1 0 0 0 0 0 0 0 0
EDGE2 0 1 1 0 0 1 0 1 1 0 0
""",
    "disconnected.g2o": """VERTEX_SE2 0 0 0 0
VERTEX_SE2 1 1 0 0
VERTEX_SE2 2 5 5 0
VERTEX_SE2 3 6 5 0
EDGE_SE2 0 1 1 0 0 1 0 0 1 0 1
EDGE_SE2 2 3 1 0 0 1 0 0 1 0 1
""",
    # A byte-order mark before the first tag (an edge), and terminal escapes
    # and a NUL in an unknown tag: read, not echoed raw.
    "bom_escapes.g2o": "\ufeffEDGE_SE2 0 1 1 0 0 1 0 0 1 0 1\n"
    "VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0\n"
    "PWN\x1b]0;owned\x07\x1b[2J\x00 1 2\n",
}

if __name__ == "__main__":
    for target, files in [("solve_bytes", solve_bytes()), ("g2o_reader", G2O)]:
        folder = os.path.join(HERE, "corpus", target)
        os.makedirs(folder, exist_ok=True)
        for name, data in files.items():
            mode = "wb" if isinstance(data, bytes) else "w"
            extra = {} if isinstance(data, bytes) else {"encoding": "utf-8", "newline": ""}
            with open(os.path.join(folder, name), mode, **extra) as f:
                f.write(data)
