"""The quatviz Python module against its definitions, against scipy where scipy is installed
(skipped, saying so, where not), and its errors. Run by ctest (python_tests) with
PYTHONPATH=build/<preset>/python and Debian's python3."""

import math

import numpy as np
import pytest

import quatviz as qv

try:
    from scipy.spatial.transform import Rotation, Slerp, RotationSpline
    HAVE_SCIPY = True
except ImportError:  # the peer checks skip without it
    HAVE_SCIPY = False

needs_scipy = pytest.mark.skipif(not HAVE_SCIPY, reason="scipy is not installed (Debian: python3-scipy)")


def random_quats(n, seed=1, dtype=np.float64):
    rng = np.random.default_rng(seed)
    q = rng.normal(size=(n, 4))
    return (q / np.linalg.norm(q, axis=1, keepdims=True)).astype(dtype)


def test_conversions_round_trip_and_keep_dtype():
    for dtype, tol in ((np.float64, 1e-12), (np.float32, 2e-5)):
        q = qv.canonicalize(random_quats(500, 2, dtype))
        assert q.dtype == dtype
        m = qv.as_matrix(q)
        assert m.shape == (500, 3, 3) and m.dtype == dtype
        np.testing.assert_allclose(np.einsum("nij,nkj->nik", m, m), np.broadcast_to(np.eye(3), (500, 3, 3)), atol=8 * tol)
        np.testing.assert_allclose(qv.canonicalize(qv.from_matrix(m)), q, atol=tol)
        np.testing.assert_allclose(qv.canonicalize(qv.from_rotvec(qv.as_rotvec(q))), q, atol=tol)
        np.testing.assert_allclose(qv.canonicalize(qv.from_mrp(qv.as_mrp(q))), q, atol=tol)
        for seq in ("XYZ", "zxz", "ZYX", "yxy"):
            np.testing.assert_allclose(qv.canonicalize(qv.from_euler(seq, qv.as_euler(q, seq))), q, atol=20 * tol)
        axis, angle = qv.as_axis_angle(q)
        np.testing.assert_allclose(qv.canonicalize(qv.from_axis_angle(axis, angle)), q, atol=tol)


def test_shapes_leading_dimensions_and_empty_arrays():
    q = random_quats(24, 3).reshape(2, 3, 4, 4)
    assert qv.as_matrix(q).shape == (2, 3, 4, 3, 3)
    assert qv.as_rotvec(q).shape == (2, 3, 4, 3)
    assert qv.multiply(q, q).shape == q.shape
    empty = np.zeros((0, 4))
    assert qv.as_matrix(empty).shape == (0, 3, 3)
    assert qv.multiply(empty, empty).shape == (0, 4)
    assert qv.rotate(empty, np.zeros((0, 3))).shape == (0, 3)
    assert qv.slerp(empty, empty, np.zeros(0)).shape == (0, 4)


def test_scalar_last_is_scipys_order():
    q = random_quats(10, 4)
    xyzw = q[:, [1, 2, 3, 0]]
    np.testing.assert_allclose(qv.as_matrix(xyzw, scalar_last=True), qv.as_matrix(q), atol=1e-15)
    np.testing.assert_allclose(qv.multiply(xyzw, xyzw, scalar_last=True), qv.multiply(q, q)[:, [1, 2, 3, 0]], atol=1e-15)
    m = qv.as_matrix(q)
    np.testing.assert_allclose(qv.from_matrix(m, scalar_last=True), qv.from_matrix(m)[:, [1, 2, 3, 0]], atol=0)
    np.testing.assert_allclose(np.abs(qv.from_matrix(m, scalar_last=True)), np.abs(xyzw), atol=1e-15)


def test_algebra_follows_the_conventions():
    a, b = random_quats(100, 5), random_quats(100, 6)
    v = np.random.default_rng(7).normal(size=(100, 3))
    # a * b applies b first.
    np.testing.assert_allclose(qv.rotate(qv.multiply(a, b), v), qv.rotate(a, qv.rotate(b, v)), atol=1e-12)
    np.testing.assert_allclose(qv.multiply(a, qv.inverse(a)), np.tile([1.0, 0, 0, 0], (100, 1)), atol=1e-14)
    # The Hamilton product by its table: i j = k.
    np.testing.assert_allclose(qv.multiply([0, 1.0, 0, 0], [0, 0, 1.0, 0]), [0, 0, 0, 1.0])
    # exp and log: for w ≥ 0, log is half the rotation vector; exp inverts it.
    c = qv.canonicalize(a)
    np.testing.assert_allclose(qv.log(c) * 2, qv.as_rotvec(c), atol=1e-12)
    np.testing.assert_allclose(qv.exp(qv.log(a)), a, atol=1e-13)
    # One rotation for many vectors.
    np.testing.assert_allclose(qv.rotate(a[0], v), qv.rotate(np.tile(a[0], (100, 1)), v), atol=1e-15)
    # Distances: sign-blind rotation angle and the geodesic on S^3.
    assert float(qv.distance(a[0], -a[0])) == pytest.approx(0, abs=1e-7)
    assert float(qv.distance(a[0], -a[0], sign_blind=False)) == pytest.approx(math.pi, abs=1e-7)
    assert qv.distance(a, b).shape == (100,)
    walk = qv.multiply(a[0], qv.from_rotvec(np.cumsum(np.full((10, 3), 0.2), axis=0)))
    flipped = walk * np.array([1, -1, 1, -1, -1, 1, -1, 1, 1, -1])[:, None]
    u = qv.unflip(flipped)
    assert np.all(np.sum(u[1:] * u[:-1], axis=1) >= 0)
    np.testing.assert_allclose(np.abs(np.sum(u * walk, axis=1)), 1, atol=1e-15)


def test_slerp_paths_modes_and_broadcasting():
    a, b = random_quats(50, 8), random_quats(50, 9)
    t = np.linspace(0, 1, 50)
    exact = qv.slerp(a, b, t)
    fast = qv.slerp(a, b, t, mode="fast")
    assert np.max(qv.distance(exact, fast)) <= 2e-5  # the fast mode's bound (docs: batch.hpp)
    # One pair along many t: the slerp curve through the two keys (which takes the short way too).
    assert np.max(qv.distance(qv.slerp(a[0], b[0], t), qv.Curve(np.stack([a[0], b[0]]), scheme="slerp")(t))) < 1e-12
    # The shortest path never turns by more than π; the raw one follows S^3 as given.
    raw = qv.slerp(a, -a, np.full(50, 0.5), path="raw")
    assert np.all(np.isfinite(raw))
    np.testing.assert_allclose(qv.slerp(a, b, 0.0), a, atol=1e-15)
    one = qv.slerp(a[0], b[0], t)
    assert one.shape == (50, 4)


@needs_scipy
def test_against_scipy():
    q = random_quats(400, 10)
    r = Rotation.from_quat(q[:, [1, 2, 3, 0]])
    np.testing.assert_allclose(qv.as_matrix(q), r.as_matrix(), atol=1e-14)
    np.testing.assert_allclose(qv.as_rotvec(q), r.as_rotvec(), atol=1e-12)
    np.testing.assert_allclose(qv.as_mrp(q), r.as_mrp(), atol=1e-12)
    for seq in ("XYZ", "xyz", "ZXZ", "zyx"):
        np.testing.assert_allclose(qv.as_euler(q, seq, degrees=True), r.as_euler(seq, degrees=True), atol=1e-9)
    v = np.random.default_rng(11).normal(size=(400, 3))
    np.testing.assert_allclose(qv.rotate(q, v), r.apply(v), atol=1e-12)
    np.testing.assert_allclose(qv.as_matrix(qv.from_scipy(r)), r.as_matrix(), atol=1e-15)
    np.testing.assert_allclose(qv.to_scipy(q).as_matrix(), r.as_matrix(), atol=1e-15)
    # Slerp at given times, and the mean, as scipy's.
    keys = qv.unflip(random_quats(8, 12))
    times = np.array([0, 0.5, 1.5, 2, 3.5, 4, 5.5, 7.0])
    at = np.random.default_rng(13).uniform(0, 7, 200)
    ours = qv.Curve(keys, times, scheme="slerp")(at)
    theirs = Slerp(times, Rotation.from_quat(keys[:, [1, 2, 3, 0]]))(at).as_matrix()
    np.testing.assert_allclose(qv.as_matrix(ours), theirs, atol=1e-12)
    np.testing.assert_allclose(qv.as_matrix(qv.mean(q)), r.mean().as_matrix(), atol=1e-12)
    # RotationSpline: the C2 rotation spline, values and angular rates.
    spline = RotationSpline(times, Rotation.from_quat(keys[:, [1, 2, 3, 0]]))
    q_ours, w_ours, _ = qv.Curve(keys, times, scheme="rotation-spline").evaluate(at, order=1)
    np.testing.assert_allclose(qv.as_matrix(q_ours), spline(at).as_matrix(), atol=1e-12)
    body = qv.rotate(qv.inverse(q_ours), w_ours)  # scipy's rates are in the body frame
    np.testing.assert_allclose(body, spline(at, 1), atol=1e-9)
    # align_vectors(a, b) maps b onto a.
    b = np.random.default_rng(14).normal(size=(30, 3))
    a = r[:1].apply(b) + 1e-3 * np.random.default_rng(15).normal(size=(30, 3))
    rot, rmsd, rssd = qv.align(a, b)
    theirs, theirs_rssd = Rotation.align_vectors(a, b)
    np.testing.assert_allclose(qv.as_matrix(rot), theirs.as_matrix(), atol=1e-9)
    assert rssd == pytest.approx(theirs_rssd, rel=1e-9)


def test_curves_frames_and_projections():
    keys = qv.unflip(random_quats(6, 16))
    c = qv.Curve(keys, scheme="catmull-rom", ends="extrapolate")
    lo, hi = c.domain
    u = np.linspace(lo, hi, 101)
    q = c(u)
    np.testing.assert_allclose(np.linalg.norm(q, axis=1), 1, atol=1e-14)
    np.testing.assert_allclose(np.abs(np.sum(c.sample_fast(u) * q, axis=1)), 1, atol=1e-13)
    q0, w, a = c.evaluate(u)
    np.testing.assert_allclose(q0, q, atol=1e-15)
    report = c.continuity()
    assert report["max_value_jump"] < 1e-12 and report["max_velocity_jump"] < 1e-6 * max(1.0, report["max_speed"])
    s = np.linspace(0, 2 * math.pi, 200, endpoint=False)
    circle = np.stack([np.cos(s), np.sin(s), np.zeros_like(s)], axis=1)
    f = qv.frames(circle, "parallel", closed=True)
    tangent = qv.rotate(f, np.tile([1.0, 0, 0], (200, 1)))
    np.testing.assert_allclose(tangent, np.stack([-np.sin(s), np.cos(s), np.zeros_like(s)], axis=1), atol=1e-3)
    p = qv.project(q, "polar")
    np.testing.assert_allclose(p, q[:, 1:] / (1 + q[:, :1]), atol=1e-15)
    np.testing.assert_allclose(qv.project(q), q[:, 1:], atol=0)
    r = qv.random(1000, seed=42)
    assert r.shape == (1000, 4) and np.array_equal(r, qv.random(1000, seed=42))


def test_errors_are_value_errors_that_name_the_problem():
    with pytest.raises(ValueError, match=r"shape \(\.\.\., 4\), got \(3, 3\)"):
        qv.as_matrix(np.zeros((3, 3)))
    with pytest.raises(ValueError, match="quaternion 1 has length 2"):
        qv.rotate(np.array([[1.0, 0, 0, 0], [2.0, 0, 0, 0]]), np.zeros((2, 3)))
    with pytest.raises(ValueError, match="not one of the 24|XYW"):
        qv.from_euler("XYW", np.zeros((1, 3)))
    with pytest.raises(ValueError, match="nearest=True"):
        qv.from_matrix(np.diag([1.0, 1.0, 2.0]))
    batch = qv.as_matrix(random_quats(3000))
    batch[2500] = -batch[2500]
    with pytest.raises(ValueError, match=r"matrix 2500: .*reflection") as caught:
        qv.from_matrix(batch, nearest=True)
    assert "nearest=True" not in str(caught.value)
    with pytest.raises(ValueError, match="unknown|scheme"):
        qv.Curve(random_quats(4), scheme="wobbly")
    with pytest.raises(ValueError, match="not finite"):
        qv.as_rotvec(np.array([[np.nan, 0, 0, 1.0]]))
    with pytest.raises(ValueError, match="south pole"):
        qv.project(np.array([[-1.0, 0, 0, 0]]), "polar")


def test_conversions_take_any_nonzero_quaternion_and_refuse_zero():
    # q = 2^e u at scales whose |q|² underflows or overflows (float64 1e-310, 1e-322 and 9e307;
    # float32 1e-39, 4e-44 and 1.7e38), against the same q scaled back by 2^-e, which is exact
    # (a subnormal q keeps only the digits it has, and the reference has those same digits).
    unit = random_quats(5, seed=4)
    for dtype, exponents, tol in ((np.float64, (-1030, -1070, 1023), 1e-12), (np.float32, (-130, -143, 127), 1e-5)):
        u = unit.astype(dtype)
        for e in exponents:
            q = np.ldexp(u, e).astype(dtype)
            assert np.all(np.any(q != 0, axis=1)), (dtype, e)
            ref = np.ldexp(q, -e).astype(dtype)
            for name, f in (("as_matrix", qv.as_matrix), ("as_rotvec", qv.as_rotvec), ("as_mrp", qv.as_mrp),
                            ("as_euler", lambda x: qv.as_euler(x, "ZYX"))):
                got, want = f(q), f(ref)
                assert np.all(np.isfinite(got)), (name, dtype, e)
                np.testing.assert_allclose(got, want, atol=4 * tol, err_msg=f"{name} {dtype.__name__} 2^{e}")
    # The inverse of a huge quaternion is small (subnormal past 1.8e308), that of a tiny one is
    # huge or overflows, which is said.
    big = np.array([1e308, -1e308, 1e308, -1e308])
    np.testing.assert_allclose(qv.inverse(big), np.array([1, 1, -1, 1]) * 2.5e-309, rtol=1e-9, atol=0)
    # |big| = 2e308 itself overflows: its rotation is that of (1, -1, 1, -1)/2.
    np.testing.assert_allclose(qv.as_matrix(big), qv.as_matrix(np.array([0.5, -0.5, 0.5, -0.5])), atol=1e-15)
    np.testing.assert_allclose(qv.inverse(np.array([1e-30, 0, 0, 0], dtype=np.float32)), [1e30, 0, 0, 0], rtol=1e-6)
    with pytest.raises(ValueError, match="inverse overflows"):
        qv.inverse(np.array([1e-310, 0, 0, 0]))
    for f in (qv.as_matrix, qv.as_rotvec, qv.as_mrp, lambda q: qv.as_euler(q, "xyz"), qv.as_axis_angle):
        with pytest.raises(ValueError, match="quaternion 1 is zero: no rotation"):
            f(np.array([[1.0, 0, 0, 0], [0, -0.0, 0, 0]]))
    with pytest.raises(ValueError, match="quaternion 0 is zero: it has no inverse"):
        qv.inverse(np.zeros(4))
    # rotate turns vectors up to the largest float64 (and float32), and names one whose image
    # overflows.
    quarter = np.array([[0.7071067811865476, 0.7071067811865476, 0, 0]] * 2)
    huge = np.array([[1.7976931348623157e308, 0, 1e308], [1.0, 2.0, 3.0]])
    np.testing.assert_allclose(qv.rotate(quarter, huge), [[1.7976931348623157e308, -1e308, 0], [1, -3, 2]],
                               rtol=1e-15, atol=1e293)
    np.testing.assert_allclose(qv.rotate(quarter[0].astype(np.float32), np.array([3.4e38, 0, 1e38], dtype=np.float32)),
                               [3.4e38, -1e38, 0], rtol=1e-6, atol=1e32)
    with pytest.raises(ValueError, match="vector 0 rotated overflows"):
        qv.rotate(np.array([0.8880738339771153, 0, 0.3250575836718682, -0.3250575836718682]), np.full(3, 1.7e308))
    # Functions of unit quaternions quote the length as it is, not as its underflowing square.
    with pytest.raises(ValueError, match=r"quaternion 0 has length 1e-310, not 1"):
        qv.log(np.array([1e-310, 0, 0, 0]))


@pytest.mark.skipif(not qv.has_renderer, reason="built without the renderer")
def test_demos_render_to_arrays_and_notebook_figures():
    names = [d.name for d in qv.demos()]
    assert "s1-projection" in names and "rigid-motions" in names
    d = next(d for d in qv.demos() if d.name == "s3-projection")
    assert any(p.name == "theta" and p.kind == "number" and p.min == 0 for p in d.params)
    image = qv.render("s1-projection", size=(160, 120))
    assert image.shape == (120, 160, 3) and image.dtype == np.uint8
    assert image.std() > 5  # a picture, not a blank
    other = qv.render("s1-projection", size=(160, 120), angle=2.5)
    assert np.abs(image.astype(int) - other.astype(int)).mean() > 0.1
    png = qv.figure("s1-projection", size=(64, 48))._repr_png_()
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    with pytest.raises(ValueError, match="wobble"):
        qv.render("s1-projection", size=(64, 48), wobble=1)


def test_dtypes_and_strides_are_handled():
    q = random_quats(20, 21)
    wide = np.zeros((20, 8))
    wide[:, ::2] = q
    strided = wide[:, ::2]                  # not contiguous: read through a copy
    assert not strided.flags["C_CONTIGUOUS"]
    np.testing.assert_array_equal(qv.as_matrix(strided), qv.as_matrix(q))
    np.testing.assert_array_equal(qv.multiply(strided, q[::-1]), qv.multiply(q, q[::-1].copy()))
    ints = qv.as_matrix(np.array([[1, 0, 0, 0]]))   # integers are computed in float64
    assert ints.dtype == np.float64
    np.testing.assert_array_equal(ints[0], np.eye(3))
    f32 = q.astype(np.float32)
    assert qv.rotate(f32, np.ones((20, 3), np.float32)).dtype == np.float32
    assert qv.slerp(f32, f32[::-1], np.float32(0.25)).dtype == np.float32
    scalar_last = qv.multiply(q[:, [1, 2, 3, 0]], q[:, [1, 2, 3, 0]], scalar_last=True)
    np.testing.assert_allclose(scalar_last[:, [3, 0, 1, 2]], qv.multiply(q, q), atol=1e-15)
    with pytest.raises(ValueError, match=r"shape \(\.\.\., 3\)"):
        qv.rotate(q, np.zeros((20, 4)))
    with pytest.raises(ValueError, match="20 rotations for 3 vectors"):
        qv.rotate(q, np.zeros((3, 3)))


@pytest.mark.skipif(not qv.has_renderer, reason="built without the renderer")
def test_the_projected_point_takes_its_hemispheres_colour():
    # s3-projection's point (and its "north"/"south" line) is drawn in the hemisphere's colour:
    # orange (0.93, 0.45, 0.13) for q0 >= 0, blue (0.16, 0.42, 0.86) for q0 < 0. theta = 1 has
    # q0 = cos(0.5) > 0, theta = 5 has q0 = cos(2.5) < 0. Pixels are sorted by hue (shading
    # changes their brightness); the rest of the figure (axes, ball, orbit) is the same in both.
    def counts(image):
        r, g, b = (image[..., c].astype(int) for c in range(3))
        orange = np.sum((r > b + 80) & (g > 60) & (g < r - 40))
        blue = np.sum((b > r + 80) & (b > 120))
        return orange, blue

    north_orange, north_blue = counts(qv.render("s3-projection", size=(640, 480), theta=1.0))
    south_orange, south_blue = counts(qv.render("s3-projection", size=(640, 480), theta=5.0))
    assert north_orange > south_orange + 100
    assert south_blue > north_blue + 100
