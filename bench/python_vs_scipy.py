#!/usr/bin/python3
"""quatviz's Python module against scipy.spatial.transform on the same arrays, in one run.

    PYTHONPATH=build/release/python /usr/bin/python3 bench/python_vs_scipy.py [N]

Each row times both on fresh random data each pass (the median of 5 passes; N = 10^6 by
default), float64, and prints milliseconds, the ratio, and the instruction set quatviz's
batched kernels ran on. Needs Debian's python3-scipy.
"""
import statistics
import sys
import time

import numpy as np
from scipy.spatial.transform import Rotation, RotationSpline, Slerp

import quatviz as qv

n = int(sys.argv[1]) if len(sys.argv) > 1 else 1_000_000
rng = np.random.default_rng(2026)


def quats(m):
    q = rng.normal(size=(m, 4))
    return q / np.linalg.norm(q, axis=1, keepdims=True)


def median_ms(make, run, passes=5):
    times = []
    for _ in range(passes):
        data = make()
        t = time.perf_counter()
        run(*data)
        times.append((time.perf_counter() - t) * 1e3)
    return statistics.median(times)


rows = []


def row(name, make, ours, theirs):
    a, b = median_ms(make, ours), median_ms(make, theirs)
    rows.append((name, a, b))


row("as_matrix", lambda: (quats(n),), lambda q: qv.as_matrix(q), lambda q: Rotation.from_quat(q).as_matrix())
row("from_matrix", lambda: (qv.as_matrix(quats(n)),), lambda m: qv.from_matrix(m), lambda m: Rotation.from_matrix(m).as_quat())
row("as_euler ZYX", lambda: (quats(n),), lambda q: qv.as_euler(q, "ZYX"), lambda q: Rotation.from_quat(q).as_euler("ZYX"))
row("from_euler ZYX", lambda: (rng.uniform(-3, 3, (n, 3)),), lambda e: qv.from_euler("ZYX", e),
    lambda e: Rotation.from_euler("ZYX", e).as_quat())
row("from_rotvec", lambda: (rng.normal(size=(n, 3)),), lambda v: qv.from_rotvec(v), lambda v: Rotation.from_rotvec(v).as_quat())
row("as_rotvec", lambda: (quats(n),), lambda q: qv.as_rotvec(q), lambda q: Rotation.from_quat(q).as_rotvec())
row("rotate (apply)", lambda: (quats(n), rng.normal(size=(n, 3))), lambda q, v: qv.rotate(q, v),
    lambda q, v: Rotation.from_quat(q).apply(v))
row("multiply", lambda: (quats(n), quats(n)), lambda a, b: qv.multiply(a, b),
    lambda a, b: (Rotation.from_quat(a) * Rotation.from_quat(b)).as_quat())
keys = 1000


def slerp_data():
    k = qv.unflip(quats(keys))
    return k, np.sort(rng.uniform(0, keys - 1, n))


row("slerp curve at times", slerp_data, lambda k, t: qv.Curve(k, scheme="slerp")(t),
    lambda k, t: Slerp(np.arange(keys), Rotation.from_quat(k))(t).as_quat())
row("slerp curve, compiled track", slerp_data, lambda k, t: qv.Curve(k, scheme="slerp").sample_fast(t),
    lambda k, t: Slerp(np.arange(keys), Rotation.from_quat(k))(t).as_quat())
row("RotationSpline at times", slerp_data, lambda k, t: qv.Curve(k, np.arange(keys, dtype=float), scheme="rotation-spline")(t),
    lambda k, t: RotationSpline(np.arange(keys), Rotation.from_quat(k))(t).as_quat())
row("mean", lambda: (quats(n),), lambda q: qv.mean(q), lambda q: Rotation.from_quat(q).mean().as_quat())


def pairs():
    return quats(n), quats(n), rng.uniform(0, 1, n)


def scipy_pair_slerp(a, b, t):
    # scipy's fastest equivalent for independent pairs: r0 * exp(t * log(r0⁻¹ r1)).
    r0, r1 = Rotation.from_quat(a), Rotation.from_quat(b)
    return (r0 * Rotation.from_rotvec(t[:, None] * (r0.inv() * r1).as_rotvec())).as_quat()


row("slerp of pairs", pairs, lambda a, b, t: qv.slerp(a, b, t), scipy_pair_slerp)
row("slerp of pairs, fast mode", pairs, lambda a, b, t: qv.slerp(a, b, t, mode="fast"), scipy_pair_slerp)

# The overhead of one call on one quaternion (microseconds, the median of 2000 calls each).
one = quats(1)[0]
one_r = Rotation.from_quat(one)
v = np.array([0.3, -0.2, 0.9])


def per_call_us(f, calls=2000):
    times = []
    for _ in range(calls):
        t = time.perf_counter()
        f()
        times.append(time.perf_counter() - t)
    return statistics.median(times) * 1e6


overhead = [
    ("as_matrix of one", per_call_us(lambda: qv.as_matrix(one)), per_call_us(lambda: Rotation.from_quat(one).as_matrix())),
    ("rotate one vector", per_call_us(lambda: qv.rotate(one, v)), per_call_us(lambda: one_r.apply(v))),
]

print(f"N = {n}, float64, medians of 5 passes on fresh data; quatviz's kernels: {qv.batch_isa()}")
print(f"{'operation':30s} {'quatviz ms':>11s} {'scipy ms':>10s} {'ratio':>7s}")
for name, a, b in rows:
    print(f"{name:30s} {a:11.1f} {b:10.1f} {b / a:6.1f}x")
print(f"{'one call':30s} {'quatviz us':>11s} {'scipy us':>10s}")
for name, a, b in overhead:
    print(f"{name:30s} {a:11.2f} {b:10.2f} {b / a:6.1f}x")
