#!/usr/bin/python3
"""The data tools against scipy's Rotation and Slerp on the same inputs (docs/cli.md's table of
what maps to which scipy call): conversions in radians and degrees, MRPs, composition, apply,
mean, align_vectors, and Slerp at given times. Exits 77 (skipped) where Debian's python3-scipy
is not installed, saying so.

    tests/peer/scipy_peer.py PATH/TO/quatviz
"""
import io
import os
import subprocess
import sys
import tempfile

try:
    import numpy as np
    from scipy.spatial.transform import Rotation, Slerp
except ImportError as e:
    print(f"skipped: the scipy peer check needs Debian's python3-numpy and python3-scipy ({e})")
    sys.exit(77)

QUATVIZ = sys.argv[1]
failures = []


def run(args, text=None):
    r = subprocess.run([QUATVIZ] + args, input=text, capture_output=True, text=True)
    if r.returncode != 0:
        raise SystemExit(f"quatviz {' '.join(args)} failed: {r.stderr}")
    return np.loadtxt(io.StringIO(r.stdout), delimiter=",", skiprows=1, ndmin=2)


def check(name, got, want, tol):
    err = float(np.max(np.abs(np.asarray(got) - np.asarray(want))))
    print(f"{name}: max difference {err:.3g} (tolerance {tol:g})")
    if not err <= tol:
        failures.append(name)


def table(header, rows):
    return header + "\n" + "\n".join(",".join(repr(float(v)) for v in row) for row in rows) + "\n"


rng = np.random.default_rng(20261217)
rot = Rotation.random(300, random_state=7)
q = rot.as_quat()[:, [3, 0, 1, 2]]  # scalar first, as quatviz writes
with tempfile.NamedTemporaryFile("w", suffix=".csv", delete=False) as f:
    f.write(table("w,x,y,z", q))
    quats = f.name


def canonical(x):
    return x * np.where(x[:, :1] < 0, -1, 1)


check("as_matrix", run(["convert", "--from", "quat", "--to", "matrix", "--in", quats, "--out", "-"]),
      rot.as_matrix().reshape(-1, 9), 1e-15)
check("as_rotvec(degrees=True)", run(["convert", "--from", "quat", "--to", "rotvec", "--degrees", "--in", quats, "--out", "-"]),
      rot.as_rotvec(degrees=True), 1e-12)
check("as_mrp", run(["convert", "--from", "quat", "--to", "mrp", "--in", quats, "--out", "-"]), rot.as_mrp(), 1e-15)
for seq in ["XYZ", "zxz", "ZYX", "xzy"]:
    check(f"as_euler('{seq}', degrees=True)",
          run(["convert", "--from", "quat", "--to", f"euler:{seq}", "--degrees", "--in", quats, "--out", "-"]),
          rot.as_euler(seq, degrees=True), 1e-11)
    angles = rot.as_euler(seq, degrees=True)
    got = run(["convert", "--from", f"euler:{seq}", "--degrees", "--to", "quat", "--in", "-", "--out", "-"],
              table("a1,a2,a3", angles))
    check(f"from_euler('{seq}', degrees=True)", canonical(got),
          canonical(Rotation.from_euler(seq, angles, degrees=True).as_quat()[:, [3, 0, 1, 2]]), 1e-15)
check("from_mrp", canonical(run(["convert", "--from", "mrp", "--to", "quat", "--in", "-", "--out", "-"], table("mx,my,mz", rot.as_mrp()))),
      canonical(q), 1e-15)
c = Rotation.from_quat([0.1, 0.7, -0.3, 0.6])
got = run(["convert", "--from", "quat", "--to", "quat", "--inverse", "--compose-with", "0.6,0.1,0.7,-0.3", "--in", quats, "--out", "-"])
check("r.inv() * c", canonical(got), canonical((rot.inv() * c).as_quat()[:, [3, 0, 1, 2]]), 1e-15)
v = rng.normal(size=(300, 3))
got = run(["apply", "--in", "-", "--out", "-"], table("w,x,y,z,vx,vy,vz", np.hstack([q, v])))
check("apply", got[:, 4:], rot.apply(v), 1e-14)
w = rng.uniform(0.1, 2, size=300)
b = rng.normal(size=(10, 3))
a = rot[3].apply(b) + 0.02 * rng.normal(size=(10, 3))
got = run(["align", "--in", "-", "--out", "-"], table("ax,ay,az,bx,by,bz,weight", np.hstack([a, b, w[:10, None]])))
want, rssd = Rotation.align_vectors(a, b, weights=w[:10])
check("align_vectors", canonical(got[:, :4]), canonical(want.as_quat()[None, [3, 0, 1, 2]]), 1e-14)
# scipy finds rssd from the eigenvalue (a difference of sums: about 1e-14 absolute); quatviz sums
# the residuals themselves.
check("align_vectors rssd", got[:, 4], [rssd], 1e-12)
# The mean of a cluster (weights from a column).
cluster = (rot[0] * Rotation.from_rotvec(0.3 * rng.normal(size=(50, 3))))
got = run(["mean", "--in", "-", "--out", "-"], table("w,x,y,z,weight", np.hstack([cluster.as_quat()[:, [3, 0, 1, 2]], w[:50, None]])))
check("mean(weights)", canonical(got), canonical(cluster.mean(weights=w[:50]).as_quat()[None, [3, 0, 1, 2]]), 1e-14)
# Slerp at given times, in any order, with repeats.
times = np.cumsum(rng.uniform(0.2, 1.0, size=20))
keys = Rotation.random(20, random_state=3)
kq = keys.as_quat()[:, [3, 0, 1, 2]]
for i in range(1, 20):  # quatviz unflips by default; scipy's Slerp takes the shortest path
    if np.dot(kq[i - 1], kq[i]) < 0:
        kq[i] = -kq[i]
with tempfile.NamedTemporaryFile("w", suffix=".csv", delete=False) as f:
    f.write(table("t,w,x,y,z", np.hstack([times[:, None], kq])))
    keyfile = f.name
query = np.concatenate([rng.uniform(times[0], times[-1], size=200), times[:3], times[:3]])
got = run(["interp", "--in", keyfile, "--times", "--scheme", "slerp", "--at", "-", "--out", "-"], table("t", query[:, None]))
want = Slerp(times, keys)(query).as_quat()[:, [3, 0, 1, 2]]
check("Slerp(times, rotations)(query)", canonical(got[:, 1:5]), canonical(want), 1e-14)

# RotationSpline: the C2 spline through the same timed keys, smooth and far apart; scipy's rates
# are body-frame (Rᵀω, Rᵀα), quatviz's space-frame, so they are compared in the body frame.
from scipy.spatial.transform import RotationSpline
for label, spline_keys in [("walk", Rotation.from_rotvec(np.cumsum(0.4 * rng.normal(size=(15, 3)), axis=0))),
                           ("far apart", Rotation.random(15, random_state=11))]:
    st = np.cumsum(rng.uniform(0.3, 1.5, size=15))
    sq = spline_keys.as_quat()[:, [3, 0, 1, 2]]
    for i in range(1, 15):
        if np.dot(sq[i - 1], sq[i]) < 0:
            sq[i] = -sq[i]
    with tempfile.NamedTemporaryFile("w", suffix=".csv", delete=False) as f:
        f.write(table("t,w,x,y,z", np.hstack([st[:, None], sq])))
        spline_file = f.name
    query = np.linspace(st[0], st[-1], 401)
    got = run(["interp", "--in", spline_file, "--times", "--scheme", "rotation-spline", "--at", "-", "--velocity",
               "--acceleration", "--out", "-"], table("t", query[:, None]))
    os.unlink(spline_file)
    spline = RotationSpline(st, spline_keys)
    check(f"RotationSpline ({label})", canonical(got[:, 1:5]), canonical(spline(query).as_quat()[:, [3, 0, 1, 2]]), 1e-14)
    body = Rotation.from_quat(got[:, [2, 3, 4, 1]])
    w, a = spline(query, 1), spline(query, 2)
    check(f"RotationSpline ({label}) angular rate / max", body.apply(got[:, 5:8], inverse=True) / np.abs(w).max(), w / np.abs(w).max(), 1e-8)
    check(f"RotationSpline ({label}) angular acceleration / max", body.apply(got[:, 8:11], inverse=True) / np.abs(a).max(),
          a / np.abs(a).max(), 1e-5)

os.unlink(quats)
os.unlink(keyfile)
if failures:
    print("FAILED: " + ", ".join(failures))
    sys.exit(1)
print("all agree with scipy")
