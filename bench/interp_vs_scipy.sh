#!/usr/bin/env bash
# Streaming throughput of `quatviz interp` against a Python pipeline doing the same job with
# scipy's Slerp (Debian's python3-scipy): ROWS key rows in, ROWS samples out, both as CSV with
# 17 significant digits. Reports seconds, rows per second, the ratio, and each one's peak memory.
#
#   bench/interp_vs_scipy.sh [ROWS]      (default 10000000; needs a release build: scripts/bench
#                                         or cmake --preset release && cmake --build --preset release)
set -euo pipefail
cd "$(dirname "$0")/.."
rows=${1:-10000000}
quatviz=build/release/apps/quatviz/quatviz
[ -x "$quatviz" ] || { echo "build the release preset first (cmake --preset release && cmake --build --preset release)" >&2; exit 1; }
python=/usr/bin/python3
"$python" -c 'import scipy' 2>/dev/null || { echo "needs Debian's python3-scipy (apt-get install python3-scipy)" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

"$python" - "$rows" "$work/keys.csv" <<'PY'
import sys, numpy as np
from scipy.spatial.transform import Rotation as R
n, path = int(sys.argv[1]), sys.argv[2]
# A smooth key track: a rotation by a growing angle about a slowly turning axis.
t = np.arange(n) * 1e-3
axis = np.stack([np.cos(0.7 * t), np.sin(0.7 * t), 0.5 * np.ones_like(t)], axis=1)
q = R.from_rotvec(axis / np.linalg.norm(axis, axis=1, keepdims=True) * (t % 3.0)[:, None]).as_quat()
np.savetxt(path, q[:, [3, 0, 1, 2]], delimiter=",", header="w,x,y,z", comments="", fmt="%.17g")
PY

measure() {  # prints "seconds peak_kib" for the command
  /usr/bin/env python3 - "$@" <<'PY'
import resource, subprocess, sys, time
t = time.perf_counter()
subprocess.run(sys.argv[1:], check=True)
dt = time.perf_counter() - t
print(f"{dt:.3f} {resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss}")
PY
}

read qt qm < <(measure "$quatviz" interp --in "$work/keys.csv" --out "$work/quatviz.csv" --scheme slerp --samples "$rows")

cat > "$work/scipy_slerp.py" <<'PY'
import sys, numpy as np
from scipy.spatial.transform import Rotation as R, Slerp
src, dst, n = sys.argv[1], sys.argv[2], int(sys.argv[3])
q = np.loadtxt(src, delimiter=",", skiprows=1)          # w,x,y,z
u = np.arange(len(q), dtype=float)
s = Slerp(u, R.from_quat(q[:, [1, 2, 3, 0]]))           # scipy is scalar-last
x = np.linspace(0, len(q) - 1, n)
out = s(x).as_quat()[:, [3, 0, 1, 2]]
np.savetxt(dst, np.column_stack([x, out]), delimiter=",", header="u,w,x,y,z", comments="", fmt="%.17g")
PY
read st sm < <(measure "$python" "$work/scipy_slerp.py" "$work/keys.csv" "$work/scipy.csv" "$rows")

"$python" - "$rows" "$qt" "$qm" "$st" "$sm" <<'PY'
import sys
rows, qt, qm, st, sm = int(sys.argv[1]), *map(float, sys.argv[2:])
print(f"{rows} rows in, {rows} samples out (slerp, CSV, 17 digits)")
print(f"{'':10s} {'seconds':>9s} {'rows/s':>12s} {'peak MiB':>9s}")
print(f"{'quatviz':10s} {qt:9.2f} {rows/qt:12.0f} {qm/1024:9.1f}")
print(f"{'scipy':10s} {st:9.2f} {rows/st:12.0f} {sm/1024:9.1f}")
print(f"quatviz / scipy throughput: {st/qt:.2f}x")
PY
