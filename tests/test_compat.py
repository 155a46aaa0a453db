"""quatkit.compat.scipy beyond scipy's own suite (make scipy-suite runs that): the import
does not pull in scipy, the numbers are the native core's, scipy objects are accepted,
mutation replaces the native object, the deviations list stays short."""

import pickle
import subprocess
import sys

import numpy as np
import pytest

import quatkit
from quatkit.compat import scipy as compat
from quatkit.compat.scipy import Rotation, RotationSpline, Slerp


def test_import_does_not_import_scipy():
    code = "import sys, quatkit.compat.scipy as c; c.Rotation.random(3).as_matrix(); print('scipy' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.strip()
    assert out == "False"


def test_scalar_last_and_native_numbers():
    r = Rotation.from_quat([0, 0, np.sin(0.3), np.cos(0.3)])
    assert r.single and r.shape == () and bool(r)
    n = quatkit.Rotation.from_quat([np.cos(0.3), 0, 0, np.sin(0.3)])
    assert r.native == n
    assert np.array_equal(r.as_matrix(), n.as_matrix())  # the same core computation, bit for bit
    assert np.array_equal(r.as_quat(scalar_first=True), n.as_quat())
    assert np.array_equal(Rotation.from_quat(n.as_quat(), scalar_first=True).as_quat(), r.as_quat())


def test_mutation_replaces_the_native_object():
    r = Rotation.random(4, rng=1)
    before = r.native
    r[1] = Rotation.identity()
    assert r.native is not before and before[1] != quatkit.Rotation.identity()  # native stays immutable
    assert np.array_equal(r[1].as_quat(), [0, 0, 0, 1])
    with pytest.raises(TypeError, match="Single rotation is not subscriptable"):
        Rotation.identity()[0] = Rotation.identity()
    with pytest.raises(TypeError, match="value must be a Rotation"):
        r[0] = 1


def test_scipy_objects_are_accepted():
    sp = pytest.importorskip("scipy.spatial.transform")
    s = sp.Rotation.from_rotvec([[0.1, 0.2, 0.3], [0.0, -1.0, 0.5]])
    r = Rotation.from_rotvec([[0.3, 0.0, 0.0], [0.0, 0.0, 0.2]])
    assert np.allclose((r * s).as_matrix(), (sp.Rotation.from_quat(r.as_quat()) * s).as_matrix(), atol=1e-15)
    assert np.all(r.approx_equal(s, atol=10))
    assert Slerp([0, 1], s)(0.5).approx_equal(sp.Slerp([0, 1], s)(0.5), atol=1e-12)
    assert len(Rotation.concatenate([r, s])) == 4


def test_pickle_copy_repr():
    r = Rotation.random(rng=2, shape=(2, 3))
    assert np.array_equal(pickle.loads(pickle.dumps(r)).as_quat(), r.as_quat())
    assert repr(Rotation.identity()).startswith("Rotation.from_matrix(array([[1., 0., 0.],")


def test_pow_reduce_groups_through_compat():
    g = Rotation.create_group("T")
    assert np.all(g.reduce(g).magnitude() < 1e-15)
    p = Rotation.from_rotvec([0, 0, 1.2])
    assert np.allclose((p ** -0.5).as_rotvec(), [0, 0, -0.6], atol=1e-15)
    with pytest.raises(ValueError, match="Array exponent must be a scalar"):
        p ** np.array([1.0, 2.0])
    with pytest.raises(NotImplementedError, match="modulus"):
        pow(p, 2, 3)


def test_spline_rates_are_body_frame_and_extrapolate():
    keys = Rotation.from_rotvec([[0, 0, 0], [0, 0, 1.0]])
    s = RotationSpline([0.0, 1.0], keys)
    assert np.allclose(s([-1.0, 2.0]).as_rotvec()[:, 2], [-1.0, 2.0], atol=1e-14)
    assert np.allclose(s(0.5, 1), [0, 0, 1.0], atol=1e-14)
    keys = Rotation.from_rotvec([[0, 0, 0], [0, 1.0, 0.3], [0.5, 1.0, 0.0]])
    s = RotationSpline([0.0, 1.0, 2.0], keys)
    native = quatkit.RotationSpline([0.0, 1.0, 2.0], keys.native, start="secant", end="secant")
    t = np.linspace(0, 2, 9)
    assert np.allclose(s(t, 1), native(t).apply(native(t, 1), inverse=True), atol=1e-15)


def test_gimbal_lock_warning_is_scipys():
    r = Rotation.from_euler("xyz", [0.1, np.pi / 2, 0.3])
    with pytest.warns(UserWarning, match="Gimbal lock detected"):
        a = r.as_euler("xyz")
    assert Rotation.from_euler("xyz", a).approx_equal(r, atol=1e-15)  # exact angles all the same


def test_unknown_operands_are_not_implemented():
    assert Rotation.identity().__mul__(object()) is NotImplemented
    assert compat.RigidTransform.identity().__mul__(object()) is NotImplemented


def test_setitem_with_ellipsis_and_scipys_tuple_index():
    r = Rotation.identity(shape=(3, 2))
    r[1] = Rotation.from_rotvec([0, 0, 0.5])
    r[...] = r  # the whole array
    r[(0, 2),] = Rotation.from_rotvec([0.25, 0, 0])  # a tuple indexes the first axis, as in scipy
    assert np.allclose(r.magnitude(), [[0.25, 0.25], [0.5, 0.5], [0.25, 0.25]], atol=1e-15)


def test_deviations_are_few_and_documented():
    assert len(compat.DEVIATIONS) + len(compat.KNOWN_GAPS) <= 0.02 * 636  # scipy 1.17.1's tests
    assert not compat.KNOWN_GAPS and not compat.PENDING
    for test_id in compat.DEVIATIONS:
        assert test_id.split("::")[0] in ("test_rotation.py", "test_rotation_groups.py", "test_rotation_spline.py", "test_rigid_transform.py")
    assert "gimbal lock" in compat.__doc__ and "_backend" in compat.__doc__


def test_runner_rewrites_only_the_public_import():
    sys.path.insert(0, str(__import__("pathlib").Path(__file__).resolve().parent.parent / "tools"))
    import scipy_suite

    src = "import numpy as np\nfrom scipy.spatial.transform import Rotation, Slerp\nfrom scipy._lib._array_api import (\n    make_xp_test_case,\n)\n\ndef test(): pass\n"
    out = scipy_suite.rewrite(src, "x.py")
    assert "from quatkit.compat.scipy import Rotation, Slerp" in out
    assert "from scipy.spatial.transform import" not in out
    assert out.index("def make_xp_test_case") > out.index("from scipy._lib._array_api import")
