"""QuatViz: quaternion geometry over numpy arrays, from the same C++ as the quatviz tools.

Quaternions are arrays of shape (..., 4), scalar first (w, x, y, z) as Hanson's notes write
q = (q0, q⃗), or scalar last (x, y, z, w, scipy's order) with ``scalar_last=True``. float32 input
is computed and returned as float32; any other numeric input as float64. Rotations are active and
right-handed, angles in radians unless ``degrees=True``; ``a * b`` (``multiply(a, b)``) applies b
first. Bad input raises ValueError with the library's message (the argument, the index, the
value). Long calls release the GIL; an empty array gives an empty array.

The conventions are docs/conventions.md's; this module is documented in docs/python.md.
"""

from __future__ import annotations

import struct
import zlib
from dataclasses import dataclass, field
from typing import Optional, Sequence

import numpy as np

from . import _quatviz as _q

__all__ = [
    "as_matrix", "from_matrix", "from_rotvec", "as_rotvec", "from_axis_angle", "as_axis_angle", "from_mrp", "as_mrp",
    "from_euler", "as_euler", "multiply", "inverse", "rotate", "log", "exp", "slerp", "distance", "canonicalize",
    "unflip", "mean", "align", "random", "project", "frames", "Curve", "from_scipy", "to_scipy", "demos", "render",
    "figure", "Figure", "Demo", "Param", "batch_isa", "has_renderer",
]

has_renderer: bool = bool(_q.has_renderer)


def _array(x) -> np.ndarray:
    """A C-contiguous float32 (kept) or float64 array, without a copy where it already is one."""
    a = np.asarray(x)
    if a.dtype == np.float32:
        return np.ascontiguousarray(a)
    return np.ascontiguousarray(a, dtype=np.float64)


# --- conversions --------------------------------------------------------------------------

def as_matrix(q, *, scalar_last: bool = False) -> np.ndarray:
    """The rotation matrices (..., 3, 3) of quaternions (..., 4); any non-zero q (normalized)."""
    return _q.as_matrix(_array(q), scalar_last)


def from_matrix(m, *, nearest: bool = False, scalar_last: bool = False) -> np.ndarray:
    """Unit quaternions (w ≥ 0) of rotation matrices (..., 3, 3), by Shepperd's method.

    A matrix further than 1e-6 (1e-4 in float32) from orthonormal raises ValueError naming it,
    unless ``nearest=True``, which takes the nearest rotation (the orthogonal polar factor).
    """
    return _q.from_matrix(_array(m), nearest, scalar_last)


def from_rotvec(v, *, degrees: bool = False, scalar_last: bool = False) -> np.ndarray:
    """Quaternions of rotation vectors (..., 3): the axis times the angle."""
    return _q.from_rotvec(_array(v), degrees, scalar_last)


def as_rotvec(q, *, degrees: bool = False, scalar_last: bool = False) -> np.ndarray:
    """Rotation vectors (..., 3) of quaternions, angle in [0, π] (sign-blind); any non-zero q."""
    return _q.as_rotvec(_array(q), degrees, scalar_last)


def from_axis_angle(axis, angle, *, degrees: bool = False, scalar_last: bool = False) -> np.ndarray:
    """Quaternions (cos θ/2, n̂ sin θ/2) of axes (..., 3) (normalized; zero raises) and angles (...)."""
    axis = _array(axis)
    n = np.linalg.norm(axis, axis=-1, keepdims=True)
    if np.any(n == 0):
        raise ValueError("from_axis_angle: a zero axis has no direction")
    angle = np.asarray(angle, dtype=axis.dtype)
    return from_rotvec(axis / n * angle[..., None], degrees=degrees, scalar_last=scalar_last)


def as_axis_angle(q, *, degrees: bool = False, scalar_last: bool = False):
    """(axes (..., 3), angles (...)) of quaternions, angle in [0, π]; the identity gives axis x̂; any non-zero q."""
    v = as_rotvec(q, degrees=degrees, scalar_last=scalar_last)
    angle = np.linalg.norm(v, axis=-1)
    axis = np.zeros_like(v)
    axis[..., 0] = 1
    nz = angle > 0
    axis[nz] = v[nz] / angle[nz][..., None]
    return axis, angle


def from_mrp(p, *, scalar_last: bool = False) -> np.ndarray:
    """Quaternions of modified Rodrigues parameters (..., 3), p = n̂ tan(θ/4)."""
    return _q.from_mrp(_array(p), scalar_last)


def as_mrp(q, *, scalar_last: bool = False) -> np.ndarray:
    """Modified Rodrigues parameters of quaternions, |p| ≤ 1 (the shorter of the two); any non-zero q."""
    return _q.as_mrp(_array(q), scalar_last)


def from_euler(seq: str, angles, *, degrees: bool = False, scalar_last: bool = False) -> np.ndarray:
    """Quaternions of Euler angles (..., 3) in scipy's names: "XYZ" intrinsic, "xyz" extrinsic, 24 of them."""
    return _q.from_euler(seq, _array(angles), degrees, scalar_last)


def as_euler(q, seq: str, *, degrees: bool = False, scalar_last: bool = False) -> np.ndarray:
    """Euler angles (..., 3) of quaternions in the sequence seq (scipy's ranges; at gimbal lock a3 = 0); any non-zero q."""
    return _q.as_euler(_array(q), seq, degrees, scalar_last)


def from_scipy(rotation, *, scalar_last: bool = False) -> np.ndarray:
    """The quaternions of a scipy.spatial.transform.Rotation (scalar first unless scalar_last)."""
    q = np.asarray(rotation.as_quat())  # scipy: scalar last
    return q if scalar_last else q[..., [3, 0, 1, 2]]


def to_scipy(q, *, scalar_last: bool = False):
    """A scipy.spatial.transform.Rotation of quaternions (needs scipy)."""
    from scipy.spatial.transform import Rotation  # imported here: scipy is optional

    q = np.asarray(q, dtype=np.float64)
    return Rotation.from_quat(q if scalar_last else q[..., [1, 2, 3, 0]])


# --- algebra and kernels -------------------------------------------------------------------

def multiply(a, b, *, scalar_last: bool = False) -> np.ndarray:
    """The Hamilton products a b (b first), element by element; either side may be one quaternion."""
    return _q.multiply(_array(a), _array(b), scalar_last)


def inverse(q, *, scalar_last: bool = False) -> np.ndarray:
    """q⁻¹ = q*/|q|²; a zero quaternion raises."""
    return _q.inverse(_array(q), scalar_last)


def rotate(q, v, *, scalar_last: bool = False) -> np.ndarray:
    """The vectors v (..., 3) rotated by the unit quaternions q (as many, or one), q v q*."""
    return _q.rotate(_array(q), _array(v), scalar_last)


def log(q, *, scalar_last: bool = False) -> np.ndarray:
    """The logarithm of unit quaternions as vectors (..., 3): (θ/2) n̂, half the rotation vector."""
    return _q.log(_array(q), scalar_last)


def exp(v, *, scalar_last: bool = False) -> np.ndarray:
    """exp of vectors (..., 3): (cos |v|, v̂ sin |v|), log's inverse."""
    return _q.exp(_array(v), scalar_last)


def slerp(a, b, t, *, path: str = "shortest", mode: str = "exact", scalar_last: bool = False) -> np.ndarray:
    """Spherical linear interpolation of unit quaternions, by the batched kernels.

    a, b: (N, 4) or one quaternion each; t: (N,) or one number. path="shortest" takes the shorter
    way (b negated when a·b < 0, as for rotations), "raw" the points of S^3 as given (the notes'
    curves). mode="exact" is within 2e-15 rad in float64 (4e-7 in float32); "fast" within 2e-5 rad,
    in less time (Eberly's polynomial either way: docs/performance.md).
    """
    return _q.slerp(_array(a), _array(b), _array(t), path, mode, scalar_last)


def distance(a, b, *, sign_blind: bool = True, scalar_last: bool = False) -> np.ndarray:
    """Angles between unit quaternions: the rotation angle between them in [0, π] (sign-blind, the
    default), or the geodesic distance on S^3 (sign_blind=False, so q and −q are π apart)."""
    return _q.distance(_array(a), _array(b), sign_blind, scalar_last)


def canonicalize(q, *, scalar_last: bool = False) -> np.ndarray:
    """Each quaternion with w ≥ 0 (the first non-zero component positive where w = 0)."""
    return _q.canonicalize(_array(q), scalar_last)


def unflip(q, *, scalar_last: bool = False) -> np.ndarray:
    """A sequence (N, 4) with each quaternion's sign chosen so that its dot with the one before is ≥ 0."""
    return _q.unflip(_array(q), scalar_last)


def mean(q, weights=None, *, scalar_last: bool = False) -> np.ndarray:
    """The chordal L2 mean of rotations (N, 4) with optional weights (N,): Markley's eigenvector method."""
    return _q.mean(_array(q), None if weights is None else _array(weights), scalar_last)


def align(a, b, weights=None, *, scalar_last: bool = False):
    """(q, rmsd, rssd): the rotation that best maps the vectors b (N, 3) onto a (Horn's method), as
    scipy's align_vectors(a, b)."""
    return _q.align(_array(a), _array(b), None if weights is None else _array(weights), scalar_last)


def random(n: int, seed: int = 0, *, scalar_last: bool = False) -> np.ndarray:
    """n rotations uniformly distributed on SO(3), the same for a seed on every machine (float64)."""
    if n < 0:
        raise ValueError(f"random: n = {n} is negative")
    return _q.random(int(n), int(seed) & 0xFFFFFFFFFFFFFFFF, scalar_last)


def project(q, mode: str = "parallel", *, scalar_last: bool = False) -> np.ndarray:
    """Unit quaternions projected to R^3: "parallel" (the vector part q⃗, q0 inferred) or "polar"
    (stereographic from the south pole, q⃗/(1 + q0)); the south pole itself raises."""
    return _q.project(_array(q), mode, scalar_last)


def frames(points, kind: str = "parallel", *, closed: bool = False, scalar_last: bool = False) -> np.ndarray:
    """The frames (N, 4) of a space curve through points (N, 3): "frenet", "parallel" (parallel
    transport) or "rmf" (rotation-minimizing); each frame's first axis is the tangent."""
    return _q.frames(np.ascontiguousarray(points, dtype=np.float64), kind, closed, scalar_last)


class Curve:
    """A quaternion curve through keys (N, 4), with optional strictly increasing times (N,).

    scheme: slerp, bezier, catmull-rom, bspline, decasteljau, squad, kochanek-bartels, min-accel,
    rotation-spline; space: sphere, euclid, expmap, expmap-base; ends: open, extrapolate, clamp,
    closed; knots (catmull-rom without times): uniform, centripetal, chordal, or alpha in [0, 1];
    tension, continuity, bias: kochanek-bartels. Computed in float64.
    """

    def __init__(self, keys, times=None, *, scheme: str = "catmull-rom", space: str = "sphere", ends: str = "open",
                 knots: Optional[str] = None, alpha: Optional[float] = None, tension: float = 0.0,
                 continuity: float = 0.0, bias: float = 0.0, keep_signs: bool = False, scalar_last: bool = False):
        self._c = _q.Curve(np.ascontiguousarray(keys, dtype=np.float64),
                           None if times is None else np.ascontiguousarray(times, dtype=np.float64), scheme, space, ends,
                           knots, alpha, float(tension), float(continuity), float(bias), keep_signs, scalar_last)

    @property
    def domain(self) -> tuple[float, float]:
        """The parameter range (u, or t with times)."""
        return self._c.domain

    def __call__(self, u) -> np.ndarray:
        """The curve's quaternions at the parameters u (any shape)."""
        return self._c(np.ascontiguousarray(u, dtype=np.float64))

    def evaluate(self, u, order: int = 2):
        """(q, ω, α) at u: the quaternions, the space-frame angular velocity and its derivative
        per unit of the parameter (order 0: zeros for ω and α; 1: zeros for α)."""
        return self._c.evaluate(np.ascontiguousarray(u, dtype=np.float64), int(order))

    def sample_fast(self, u) -> np.ndarray:
        """The quaternions at u through the curve's compiled track (the batched kernels, within
        1e-13 rad of evaluation); fastest on sorted u."""
        return self._c.sample_fast(np.ascontiguousarray(u, dtype=np.float64))

    def continuity(self, samples_per_segment: int = 8) -> dict:
        """The measured jumps at the joints: value, velocity and acceleration, with the largest
        |ω| and |α| to read them against."""
        return self._c.continuity(int(samples_per_segment))


# --- pictures ------------------------------------------------------------------------------

@dataclass(frozen=True)
class Param:
    """One parameter of a demo: its name (keyword with '-' as '_'), kind, help, range or
    choices, and default (as text)."""
    name: str
    kind: str
    help: str
    default: str
    min: Optional[float] = None
    max: Optional[float] = None
    choices: Sequence[str] = field(default_factory=tuple)


@dataclass(frozen=True)
class Demo:
    """A demo of the notes: name, title, caption, the notes' section, its loop (0: still), params."""
    name: str
    title: str
    caption: str
    section: str
    duration: float
    params: Sequence[Param]


def demos() -> list[Demo]:
    """Every demo of the notes, in their order, with its parameters."""
    if not has_renderer:
        raise ValueError("demos: this quatviz was built without the renderer (QUATVIZ_BUILD_GL=OFF)")
    out = []
    for d in _q.demos():
        params = tuple(Param(p["name"], p["kind"], p["help"], p["default"], p.get("min"), p.get("max"),
                             tuple(p.get("choices", ()))) for p in d["params"])
        out.append(Demo(d["name"], d["title"], d["caption"], d["section"], d["duration"], params))
    return out


def render(demo: str, size: tuple[int, int] = (1280, 960), time: float = 0.0, samples: int = 4, **params) -> np.ndarray:
    """The demo rendered headless (EGL; no display needed) as an (H, W, 3) uint8 array.

    params are the demo's parameters by name, '-' written '_' (render("s1-projection", theta=1.2));
    numbers, integers, toggles and choices as Python values, anything else as the text that
    quatviz render --set takes. Unknown names and out-of-range values raise ValueError.
    """
    if not has_renderer:
        raise ValueError("render: this quatviz was built without the renderer (QUATVIZ_BUILD_GL=OFF)")
    width, height = size
    return _q.render(demo, int(width), int(height), float(time), params, int(samples))


def _png(image: np.ndarray) -> bytes:
    """An 8-bit RGB PNG of an (H, W, 3) uint8 array (zlib and struct only)."""
    h, w, _ = image.shape
    raw = b"".join(b"\x00" + image[y].tobytes() for y in range(h))

    def chunk(tag: bytes, data: bytes) -> bytes:
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)

    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(raw, 6)) + chunk(b"IEND", b""))


class Figure:
    """A rendered demo that shows itself inline in Jupyter (_repr_png_); .image is the array."""

    def __init__(self, image: np.ndarray):
        self.image = image

    def _repr_png_(self) -> bytes:
        return _png(self.image)

    def save(self, path: str) -> None:
        """Writes the figure as a PNG file."""
        with open(path, "wb") as f:
            f.write(_png(self.image))


def figure(demo: str, size: tuple[int, int] = (1280, 960), time: float = 0.0, samples: int = 4, **params) -> Figure:
    """render(...) as a Figure, for notebooks."""
    return Figure(render(demo, size, time, samples, **params))


def batch_isa() -> str:
    """The instruction set the batched kernels run on here: "avx512", "avx2" or "baseline"."""
    return _q.batch_isa()
