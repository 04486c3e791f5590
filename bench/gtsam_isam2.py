#!/usr/bin/env python3
"""GTSAM 4.3's ISAM2, with its default parameters, driving a pose graph one
pose per update: the peer of `springs incremental` (issue 20).

The drive comes from `bench/src/incremental.rs` as a plain text file, so both
smoothers see the same factors (the same information matrices and the same
σ = 1e-3 anchor on pose 0) in the same steps:

    STEP k x y theta          pose k's value in the file
    ODOM dx dy dtheta         motion k-1 -> k, when the step has odometry
    BETWEEN i j dx dy dtheta  I11 I12 I13 I22 I23 I33
    PRIOR i x y theta         I11 I12 I13 I22 I23 I33

Step k inserts pose k at the current estimate of pose k-1 composed with the
odometry (the file's value without it) and every factor of the step, in one
`ISAM2.update`; then asks for the estimate of pose k and its marginal
covariance, as ours does. Each step's wall time covers those three calls
(the factors are built before the clock starts). Writes one line per step,
`T milliseconds`, then `POSE k x y theta` for the final estimate
(`calculateEstimate`) and `BEST k x y theta` for `calculateBestEstimate`
(delta back-substituted through every clique).

    python3 bench/gtsam_isam2.py DRIVE.txt OUT.txt
"""

import sys
import time

import gtsam
import numpy as np


def information(v):
    i11, i12, i13, i22, i23, i33 = v
    return np.array([[i11, i12, i13], [i12, i22, i23], [i13, i23, i33]])


def read_drive(path):
    steps = []
    with open(path) as f:
        for line in f:
            p = line.split()
            if not p or p[0].startswith("#"):
                continue
            tag = p[0]
            if tag == "STEP":
                steps.append({"pose": int(p[1]), "file": [float(x) for x in p[2:5]],
                              "odom": None, "factors": []})
            elif tag == "ODOM":
                steps[-1]["odom"] = [float(x) for x in p[1:4]]
            elif tag == "BETWEEN":
                i, j = int(p[1]), int(p[2])
                z = [float(x) for x in p[3:6]]
                info = information([float(x) for x in p[6:12]])
                steps[-1]["factors"].append(("between", i, j, z, info))
            elif tag == "PRIOR":
                i = int(p[1])
                z = [float(x) for x in p[2:5]]
                info = information([float(x) for x in p[5:11]])
                steps[-1]["factors"].append(("prior", i, None, z, info))
            else:
                raise ValueError(f"{path}: unknown line {line!r}")
    return steps


def build(factors):
    graph = gtsam.NonlinearFactorGraph()
    for kind, i, j, z, info in factors:
        noise = gtsam.noiseModel.Gaussian.Information(info)
        if kind == "between":
            graph.add(gtsam.BetweenFactorPose2(i, j, gtsam.Pose2(*z), noise))
        else:
            graph.add(gtsam.PriorFactorPose2(i, gtsam.Pose2(*z), noise))
    return graph


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    steps = read_drive(sys.argv[1])
    isam = gtsam.ISAM2(gtsam.ISAM2Params())
    known = set()
    previous = None
    times = []
    for step in steps:
        k = step["pose"]
        graph = build(step["factors"])
        values = gtsam.Values()
        new_keys = []
        for kind, i, j, _z, _info in step["factors"]:
            for key in (i, j):
                if key is not None and key not in known and key not in new_keys:
                    new_keys.append(key)
        for key in new_keys:
            if key == k and step["odom"] is not None and previous is not None and k > 0:
                x = previous.compose(gtsam.Pose2(*step["odom"]))
            elif key == k:
                x = gtsam.Pose2(*step["file"])
            else:
                raise ValueError(f"step {k} brings pose {key} it has no value for")
            values.insert(key, x)
        start = time.perf_counter()
        isam.update(graph, values)
        now = isam.calculateEstimatePose2(k) if k in known or k in new_keys else None
        if now is not None:
            isam.marginalCovariance(k)
        elapsed = time.perf_counter() - start
        known.update(new_keys)
        if now is not None:
            previous = now
        times.append(elapsed * 1e3)
    estimate = isam.calculateEstimate()
    best = isam.calculateBestEstimate()
    with open(sys.argv[2], "w") as out:
        for t in times:
            out.write(f"T {t!r}\n")
        for tag, values in (("POSE", estimate), ("BEST", best)):
            for key in sorted(known):
                x = values.atPose2(key)
                out.write(f"{tag} {key} {x.x()!r} {x.y()!r} {x.theta()!r}\n")


if __name__ == "__main__":
    main()
