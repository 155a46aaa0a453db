"""Hypothesis fuzz of every constructor and operation with hostile arrays.

Random shapes (0-size, length-1 axes, up to 4 dimensions), dtypes (float64, float32, ints,
bool, float16, complex, object, byte-swapped), layouts (C, Fortran, strided, negative
strides, 0-d, views of views, unaligned, read-only, lists) and values (0, ±5e-324, 1e-300,
±1e300, ±1.7e308, NaN, ±inf and mixes). The rules checked on every call:

* only ordinary ``Exception`` subclasses escape (never PanicException/BaseException, never a
  SystemError, never a crash);
* every returned Rotation is unit to 2 ulp of its dtype;
* a finite-input operation returns no NaN anywhere;
* indexing and reshape agree with NumPy on the quaternion array; pickling is bit-exact.

Besides the random draws, a deterministic corner grid (the ``test_grid_*`` tests) runs every
constructor and the main operations on every shape × pattern (all huge, all subnormal,
huge-and-tiny, ramps, NaN, inf, …) × dtype × layout, and reports the kinds of failure seen.

Deterministic under the Makefile's ``--hypothesis-seed``: nothing here draws OS entropy
(every ``Rotation.random`` gets an explicit seed) and the example database is off.
"""

import copy
import pickle
import re
import warnings

import numpy as np
import pytest
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

import quatkit
from quatkit import Quaternion, Rotation

from hostile_support import assert_ordinary_exception, assert_unit_rotation, has_nan

FUZZ = settings(
    max_examples=100,
    deadline=None,
    database=None,
    phases=[Phase.explicit, Phase.generate, Phase.shrink],
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large, HealthCheck.filter_too_much],
)

NAN, INF = float("nan"), float("inf")
FINITE_EXTREMES = [0.0, -0.0, 5e-324, -5e-324, 1e-300, -1e-300, 1e300, -1e300, 1.7e308, -1.7e308, 1.0, -1.0, 0.5, 2.0, 3.0]
EXTREMES = FINITE_EXTREMES + [NAN, INF, -INF]
HUGE = [1.7e308, -1.7e308, 1e308, -1e308, 1e300, -1e300]
TINY = [5e-324, -5e-324, 1e-300, -1e-300, 2.2250738585072014e-308, 0.0]

DTYPES = ["float64", "float32", "int64", "int32", "uint8", "bool", "float16", "complex128", "object", ">f8", ">f4"]
LAYOUTS = ["C", "F", "strided", "reversed", "view-of-view", "unaligned", "readonly", "list"]


# ---------------------------------------------------------------------------------------
# Strategies


def value_strategy(finite=False):
    extremes = FINITE_EXTREMES if finite else EXTREMES
    return st.one_of(
        st.sampled_from(extremes),
        st.floats(-4.0, 4.0, allow_nan=False, width=64),
        st.floats(allow_nan=not finite, allow_infinity=not finite, width=64),
    )


@st.composite
def value_arrays(draw, shape, finite=False):
    """float64 values of ``shape``: all ordinary, all extreme (all huge, all tiny), or a mix."""
    mode = draw(st.sampled_from(["ordinary", "ordinary", "extreme", "mixed", "huge", "tiny"]))
    if mode == "ordinary":
        elems = st.floats(-3.0, 3.0, allow_nan=False, width=64)
    elif mode == "huge":
        elems = st.sampled_from(HUGE)
    elif mode == "tiny":
        elems = st.sampled_from(TINY)
    elif mode == "extreme":
        elems = st.sampled_from(FINITE_EXTREMES if finite else EXTREMES)
    else:
        elems = value_strategy(finite)
    return draw(hnp.arrays(np.float64, shape, elements=elems))


def cast(values, dtype):
    """``values`` (float64) in ``dtype``, as a hostile caller would have them."""
    with np.errstate(all="ignore"), warnings.catch_warnings():
        warnings.simplefilter("ignore")
        if dtype in ("int64", "int32", "uint8"):
            return np.clip(np.nan_to_num(values), -1e9, 1e9).astype(dtype)
        if dtype == "bool":
            return values != 0
        if dtype == "object":
            return values.astype(object)
        if dtype == "complex128":
            return values.astype(complex)
        return values.astype(dtype)


def relayout(a, layout, axis=0):
    """``a`` with the same values in another memory layout (or as a nested list)."""
    if layout == "C" or a.ndim == 0 and layout in ("strided", "reversed"):
        return np.array(a, order="C")  # (np.ascontiguousarray would make a 0-d array 1-d)
    if layout == "F":
        return np.array(a, order="F")
    if layout == "strided":
        axis %= a.ndim
        big = np.repeat(a, 2, axis=axis)
        return big[(slice(None),) * axis + (slice(None, None, 2),)]
    if layout == "reversed":
        axis %= a.ndim
        return np.flip(np.flip(a, axis).copy(), axis)
    if layout == "view-of-view":
        if a.ndim == 0:
            return a[np.newaxis][0, ...][...]
        return a[np.newaxis][0].view()[...]
    if layout == "unaligned":
        if a.dtype == object or a.dtype.itemsize == 1:
            return a
        buf = np.zeros(a.nbytes + 1, np.uint8)
        u = buf[1:].view(a.dtype).reshape(a.shape) if a.size else np.empty(a.shape, a.dtype)
        u[...] = a
        return u
    if layout == "readonly":
        r = np.array(a)
        r.flags.writeable = False
        return r
    assert layout == "list", layout
    return a.tolist()


@st.composite
def laid_out(draw, a):
    return relayout(a, draw(st.sampled_from(LAYOUTS)), draw(st.integers(0, 3)))


@st.composite
def hostile_arrays(draw, tail, finite=False, max_lead_dims=3, wrong_tail=True):
    """An array-like whose last axes are usually ``tail``: random leading shape (0-size and
    length-1 axes included), dtype, layout and values."""
    lead = draw(hnp.array_shapes(min_dims=0, max_dims=max_lead_dims, min_side=0, max_side=3))
    if wrong_tail:
        tails = [tail] * 6 + [t for t in [(), (1,), (2,), (3,), (4,), (5,), (3, 3), (4, 4)] if t != tail]
        tail = draw(st.sampled_from(tails))
    shape = tuple(lead) + tuple(tail)
    values = draw(value_arrays(shape, finite))
    dtype = draw(st.sampled_from(DTYPES)) if draw(st.booleans()) else "float64"
    return draw(laid_out(cast(values, dtype)))


@st.composite
def reals(draw, finite=False):
    """A real operand: Python float/int, NumPy scalar, 0-d array, small array or list."""
    kind = draw(st.sampled_from(["float", "int", "np.float64", "np.float32", "0-d", "array", "list"]))
    x = draw(value_strategy(finite))
    if kind == "float":
        return x
    if kind == "int":
        return draw(st.integers(-10, 10) | st.sampled_from([0, 2**63, -(2**70), 10**400]))
    if kind == "np.float64":
        return np.float64(x)
    if kind == "np.float32":
        with np.errstate(all="ignore"):
            return np.float32(x)
    if kind == "0-d":
        return np.array(x)
    a = draw(hostile_arrays((), finite=finite, max_lead_dims=2, wrong_tail=False))
    return a if kind == "array" else np.asarray(a).tolist()


def seeds():
    return st.integers(0, 2**32)


@st.composite
def rotations(draw, dtype=None, max_dims=2):
    """A valid Rotation (random, exact special ones, or from ordinary quaternions)."""
    dt = dtype or draw(st.sampled_from([np.float64, np.float32]))
    shape = tuple(draw(hnp.array_shapes(min_dims=0, max_dims=max_dims, min_side=0, max_side=3)))
    how = draw(st.sampled_from(["random", "random", "special", "quat"]))
    if how == "random":
        return Rotation.random(shape, rng=draw(seeds()), dtype=dt)
    if how == "special":
        specials = np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 0, 1], [1, 1, 0, 0], [0, 1, 1, 0], [1, 1, 1, 1],
                             [-1, 0, 0, 0], [0.6, 0, 0.8, 0]], dtype=dt)
        idx = draw(hnp.arrays(np.intp, shape, elements=st.integers(0, len(specials) - 1)))
        return Rotation.from_quat(specials[idx])
    q = draw(hnp.arrays(np.float64, shape + (4,), elements=st.floats(-3, 3, allow_nan=False)))
    q[..., 0] += 3.5  # away from zero
    return Rotation.from_quat(q.astype(dt))


@st.composite
def quaternions(draw):
    """A Quaternion (float64 or float32) with hostile finite components."""
    dt = draw(st.sampled_from([np.float64, np.float32]))
    shape = tuple(draw(hnp.array_shapes(min_dims=0, max_dims=2, min_side=0, max_side=3)))
    vals = draw(value_arrays(shape + (4,), finite=True))
    with np.errstate(all="ignore"):
        v = vals.astype(dt)
    v[~np.isfinite(v)] = 0  # float32 overflow of a finite float64
    return Quaternion(v)


# ---------------------------------------------------------------------------------------
# The checks


def finite_input(*xs):
    """Every number in the inputs is finite (strings and other non-numbers count as not)."""
    for x in xs:
        if x is None or isinstance(x, (Rotation, str, bool)):
            continue
        if isinstance(x, Quaternion):
            continue  # a Quaternion holds finite components only
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                a = np.asarray(x)
                if a.dtype == object:
                    a = a.astype(complex)
        except (TypeError, ValueError, OverflowError):
            return False
        if a.dtype.kind in "biu":
            continue
        if a.dtype.kind not in "fc" or not np.all(np.isfinite(a)):
            return False
    return True


def check_value(v, finite, what):
    """A returned value: Rotations unit, no NaN from finite input."""
    if isinstance(v, Rotation):
        assert_unit_rotation(v, what=what)
    elif isinstance(v, (tuple, list)):
        for i, x in enumerate(v):
            check_value(x, finite, f"{what}[{i}]")
    elif finite:
        assert not has_nan(v), f"{what}: NaN from finite input: {v!r}"


def attempt(what, f, *inputs, finite=None):
    """Calls ``f()``; only ordinary exceptions may escape; the result is checked."""
    fin = finite_input(*inputs) if finite is None else finite
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            v = f()
        except AssertionError:
            raise  # a check of ours inside f (indexing/reshape/pickle agreement)
        except BaseException as e:  # noqa: B036 - the point is to see what escapes
            assert_ordinary_exception(e)
            return False, e
    check_value(v, fin, what)
    return True, v


# ---------------------------------------------------------------------------------------
# Constructors


def _rotation_constructors():
    """name -> data -> (callable, inputs...)"""

    def from_quat(d):
        x, sf = d.draw(hostile_arrays((4,))), d.draw(st.booleans())
        return (lambda: Rotation.from_quat(x, scalar_first=sf)), x

    def new(d):
        x, sf = d.draw(hostile_arrays((4,))), d.draw(st.booleans())
        return (lambda: Rotation(x, scalar_first=sf)), x

    def from_quaternion(d):
        q = d.draw(quaternions())
        return (lambda: Rotation.from_quat(q)), q

    def from_matrix(d):
        m, o = d.draw(hostile_arrays((3, 3))), d.draw(st.booleans())
        return (lambda: Rotation.from_matrix(m, orthogonalize=o)), m

    def from_scaled_matrix(d):
        m = d.draw(rotations()).as_matrix()
        e = d.draw(st.sampled_from([1.0, 1e-300, 1e300, 1e308, 5e-324, 2.0]))
        return (lambda: Rotation.from_matrix(m * e, orthogonalize=True)), e

    def from_rotvec(d):
        v, deg = d.draw(hostile_arrays((3,))), d.draw(st.booleans())
        return (lambda: Rotation.from_rotvec(v, degrees=deg)), v

    def from_axis_angle(d):
        ax, an, deg = d.draw(hostile_arrays((3,))), d.draw(reals()), d.draw(st.booleans())
        return (lambda: Rotation.from_axis_angle(ax, an, degrees=deg)), ax, an

    def from_euler(d):
        seq = d.draw(st.sampled_from(["xyz", "ZXZ", "zyx", "XYX", "x", "xy", "YZ", "xyq", "", "xyzx", "xYz"]))
        an, deg = d.draw(hostile_arrays((len(seq) if 1 < len(seq) <= 3 else 3,))), d.draw(st.booleans())
        return (lambda: Rotation.from_euler(seq, an, degrees=deg)), an

    def from_davenport(d):
        ax = d.draw(st.sampled_from([np.eye(3), np.eye(3)[:2], np.eye(3)[0], [[1e300, 0, 0], [0, 1e-300, 0], [0, 0, 5e-324]],
                                     [[1, 0, 0], [1, 1e-12, 0], [0, 0, 1]], np.eye(3, dtype=np.float32)]))
        order = d.draw(st.sampled_from(["e", "i", "extrinsic", "intrinsic", "x"]))
        an = d.draw(hostile_arrays((len(np.atleast_2d(ax)),)))
        return (lambda: Rotation.from_davenport(ax, order, an)), ax, an

    def from_mrp(d):
        v = d.draw(hostile_arrays((3,)))
        return (lambda: Rotation.from_mrp(v)), v

    def from_gibbs(d):
        v = d.draw(hostile_arrays((3,)))
        return (lambda: Rotation.from_gibbs(v)), v

    def from_two_vectors(d):
        a, b = d.draw(hostile_arrays((3,))), d.draw(hostile_arrays((3,)))
        return (lambda: Rotation.from_two_vectors(a, b)), a, b

    def align_vectors(d):
        n = d.draw(st.integers(0, 4))
        a = d.draw(hostile_arrays((n, 3), max_lead_dims=0, wrong_tail=d.draw(st.booleans())))
        b = d.draw(hostile_arrays((n, 3), max_lead_dims=0, wrong_tail=d.draw(st.booleans())))
        w = d.draw(st.one_of(st.none(), hostile_arrays((n,), max_lead_dims=0)))
        return (lambda: Rotation.align_vectors(a, b, weights=w)), a, b, w

    def identity(d):
        shape, dt = d.draw(shape_args()), d.draw(dtype_args())
        return (lambda: Rotation.identity(shape, dtype=dt)),

    def random(d):
        shape, rng, dt = d.draw(shape_args()), d.draw(rng_args()), d.draw(dtype_args())
        return (lambda: Rotation.random(shape, rng=rng, dtype=dt)),

    def concatenate(d):
        rs = d.draw(st.lists(st.one_of(rotations(max_dims=2), st.sampled_from([None, 1.0, Quaternion(1, 0, 0, 0)])), max_size=4))
        return (lambda: Rotation.concatenate(rs)),

    def from_unit(d):
        x = d.draw(hostile_arrays((4,)))
        return (lambda: quatkit._core._rotation_from_unit(x)), x

    return {
        "Rotation": new, "from_quat": from_quat, "from_quat-Quaternion": from_quaternion, "from_matrix": from_matrix,
        "from_matrix-scaled-rotation": from_scaled_matrix, "from_rotvec": from_rotvec, "from_axis_angle": from_axis_angle,
        "from_euler": from_euler, "from_davenport": from_davenport, "from_mrp": from_mrp, "from_gibbs": from_gibbs,
        "from_two_vectors": from_two_vectors, "align_vectors": align_vectors, "identity": identity, "random": random,
        "concatenate": concatenate, "_rotation_from_unit (unpickling)": from_unit,
    }


def shape_args():
    small = st.integers(0, 4)
    return st.one_of(
        st.none(), small, st.tuples(), st.tuples(small), st.tuples(small, small), st.tuples(small, st.just(1), small),
        st.lists(small, max_size=3), st.builds(np.int64, small), st.sampled_from([-1, (2, -1), 2.5, "3", (1.0,), True, 2**63, 2**64, -(2**63)]),
    )


def dtype_args():
    return st.sampled_from([None, np.float64, np.float32, "float32", "float64", np.dtype("f4"), np.int32, "f2", complex, object, "nonsense"])


def rng_args():
    return st.one_of(seeds(), st.builds(np.int64, st.integers(0, 2**62)), st.builds(lambda s: np.random.default_rng(s), seeds()),
                     st.sampled_from([-1, 2**100, -(2**100), 1.5, "seed", np.uint64(2**64 - 1)]))


ROTATION_CONSTRUCTORS = _rotation_constructors()


@FUZZ
@given(data=st.data())
@pytest.mark.parametrize("ctor", list(ROTATION_CONSTRUCTORS))
def test_rotation_constructors(ctor, data):
    """Constructors: only ordinary exceptions; results unit to 2 ulp; no NaN from finite input."""
    f, *inputs = ROTATION_CONSTRUCTORS[ctor](data)
    attempt(ctor, f, *inputs)


@FUZZ
@given(x=hostile_arrays((4,)), dtype=dtype_args())
def test_quaternion_from_components(x, dtype):
    """Quaternion(components): only ordinary exceptions; no NaN in a finite-input result."""
    ok, q = attempt("Quaternion(components)", lambda: Quaternion(x, dtype=dtype), x)
    if ok:
        assert isinstance(q, Quaternion) and q.dtype in (np.float64, np.float32)


@FUZZ
@given(w=reals(), x=reals(), y=reals(), z=reals(), dtype=dtype_args())
def test_quaternion_from_w_x_y_z(w, x, y, z, dtype):
    """Quaternion(w, x, y, z) with numbers and arrays that may broadcast: as above."""
    attempt("Quaternion(w, x, y, z)", lambda: Quaternion(w, x, y, z, dtype=dtype), w, x, y, z)


@FUZZ
@given(x=st.one_of(reals(), st.sampled_from([None, "2", 1j, [], [[]], object()])), dtype=dtype_args())
def test_quaternion_from_one_real(x, dtype):
    """Quaternion(s): a real quaternion or an ordinary exception."""
    attempt("Quaternion(s)", lambda: Quaternion(x, dtype=dtype), x)


# ---------------------------------------------------------------------------------------
# Rotation operations


def _numpy_key(key):
    return (key if isinstance(key, tuple) else (key,)) + (slice(None),)


@st.composite
def index_keys(draw, shape):
    """Basic, advanced and odd keys for the leading ``shape``."""
    kind = draw(st.sampled_from(["basic", "basic", "int-array", "bool-mask", "bool", "odd"]))
    if kind == "basic":
        return draw(hnp.basic_indices(shape, allow_newaxis=True, allow_ellipsis=True))
    if kind == "int-array" and len(shape) > 0 and all(shape):
        return draw(hnp.integer_array_indices(shape, result_shape=hnp.array_shapes(min_dims=1, max_dims=2, max_side=3)))
    if kind == "bool-mask" and len(shape) > 0:
        k = draw(st.integers(1, len(shape)))
        return draw(hnp.arrays(np.bool_, shape[:k]))
    if kind == "bool":
        return draw(st.sampled_from([True, False, np.True_, np.False_]))
    return draw(st.sampled_from([0, -1, 3, -4, 10**30, 1.0, "a", [0, 2], [True], (0, 0, 0, 0, 0), [[0]], slice(None, None, -1),
                                 slice(10**30, None), np.int64(1), None, Ellipsis, (Ellipsis, Ellipsis), [], np.array([], np.intp)]))


def _rot_ops():
    """name -> data -> (callable, inputs...)"""

    def two(d, same_dtype=True):
        a = d.draw(rotations())
        b = d.draw(rotations(dtype=a.dtype.type if same_dtype and d.draw(st.integers(0, 5)) else None))
        return a, b

    def compose(d):
        a, b = two(d)
        return (lambda: a * b),

    def apply(d):
        r = d.draw(rotations())
        v = d.draw(hostile_arrays((3,)))
        inv = d.draw(st.booleans())
        return (lambda: r.apply(v, inverse=inv)), v

    def unary(name, *args, **kwargs):
        def op(d):
            r = d.draw(rotations())
            return (lambda: getattr(r, name)(*args, **kwargs)),
        return op

    def as_quat(d):
        r = d.draw(rotations())
        c, sf = d.draw(st.booleans()), d.draw(st.booleans())
        return (lambda: r.as_quat(canonical=c, scalar_first=sf)),

    def as_euler(d):
        r = d.draw(rotations())
        seq = d.draw(st.sampled_from(["xyz", "ZXZ", "zyx", "XYX", "xy", "xyq"]))
        deg = d.draw(st.booleans())
        return (lambda: r.as_euler(seq, degrees=deg, suppress_warnings=True)),

    def as_davenport(d):
        r = d.draw(rotations())
        axes = d.draw(st.sampled_from([np.eye(3), np.eye(3)[[2, 0, 2]], [[1, 0, 0], [0, 1, 0], [0, 0, 2]], np.eye(3)[:2]]))
        order = d.draw(st.sampled_from(["e", "i"]))
        return (lambda: r.as_davenport(axes, order, suppress_warnings=True)),

    def distance(d):
        a, b = two(d)
        metric = d.draw(st.sampled_from(["angle", "chordal", "x"]))
        return (lambda: a.distance(b, metric=metric)),

    def approx_equal(d):
        a, b = two(d)
        atol = d.draw(st.one_of(st.none(), value_strategy()))
        deg = d.draw(st.booleans())
        return (lambda: a.approx_equal(b, atol=atol, degrees=deg)), atol

    def eq(d):
        a, b = two(d)
        return (lambda: (a == b, a != b)),

    def eq_minus(d):
        # from the same raw quaternions: normalize(-q) is -normalize(q) exactly
        dt = d.draw(st.sampled_from([np.float64, np.float32]))
        shape = tuple(d.draw(hnp.array_shapes(min_dims=0, max_dims=2, min_side=0, max_side=3)))
        with np.errstate(all="ignore"):
            q = d.draw(hnp.arrays(np.float64, shape + (4,), elements=value_strategy(finite=True))).astype(dt)
        q[..., 0] = np.where(np.all(q == 0, axis=-1), 1, q[..., 0])
        return (lambda: Rotation.from_quat(q) == Rotation.from_quat(-q)), q

    def mean(d):
        r = d.draw(rotations(max_dims=3))
        w = d.draw(st.one_of(st.none(), hostile_arrays(tuple(r.shape), max_lead_dims=0, wrong_tail=d.draw(st.booleans()))))
        axis = d.draw(st.one_of(st.none(), st.integers(-4, 3), st.tuples(st.integers(-3, 2)), st.tuples(st.integers(0, 2), st.integers(0, 2))))
        return (lambda: r.mean(weights=w, axis=axis)), w

    def interp(fname):
        def op(d):
            a, b = two(d)
            t = d.draw(reals())
            return (lambda: getattr(quatkit, fname)(a, b, t)), t
        return op

    def power(d):
        r = d.draw(rotations())
        t = d.draw(reals())
        if not hasattr(Rotation, "__pow__"):
            return (lambda: None),
        return (lambda: r ** t), t

    def getitem(d):
        r = d.draw(rotations(max_dims=3))
        key = d.draw(index_keys(tuple(r.shape)))
        return (lambda: _index_agrees(r, key)),

    def reshape(d):
        r = d.draw(rotations(max_dims=3))
        shape = d.draw(st.lists(st.integers(-1, 5), max_size=4).map(tuple))
        as_tuple = d.draw(st.booleans())
        return (lambda: _reshape_agrees(r, shape, as_tuple)),

    def astype(d):
        r = d.draw(rotations())
        dt = d.draw(dtype_args())
        return (lambda: r.astype(dt)),

    def roundtrip(d):
        r = d.draw(rotations(max_dims=3))
        return (lambda: _pickle_agrees(r)),

    def iterate(d):
        r = d.draw(rotations(max_dims=3))
        return (lambda: (list(r), len(r))),

    return {
        "compose": compose,
        "apply": apply,
        "inv": unary("inv"),
        "as_quat": as_quat,
        "as_matrix": unary("as_matrix"),
        "as_rotvec": unary("as_rotvec", degrees=True),
        "as_axis_angle": unary("as_axis_angle"),
        "as_euler": as_euler,
        "as_davenport": as_davenport,
        "as_mrp": unary("as_mrp"),
        "as_gibbs": unary("as_gibbs"),
        "magnitude": unary("magnitude"),
        "renormalized": unary("renormalized"),
        "distance": distance,
        "approx_equal": approx_equal,
        "eq-ne": eq,
        "eq-minus-q": eq_minus,
        "mean": mean,
        "slerp": interp("slerp"),
        "nlerp": interp("nlerp"),
        "lerp": interp("lerp"),
        "pow": power,
        "getitem": getitem,
        "reshape": reshape,
        "astype": astype,
        "pickle": roundtrip,
        "iterate": iterate,
    }


ROTATION_OPS = _rot_ops()


def _index_agrees(r, key):
    """``r[key]``; where NumPy can index the quaternion array, the result agrees with it."""
    comps = r.as_quat()
    try:
        expected = comps[_numpy_key(key)]
    except BaseException as e:  # noqa: B036
        expected = e
    try:
        got = r[key]
    except BaseException as e:  # noqa: B036
        assert_ordinary_exception(e)
        raise
    assert not isinstance(expected, BaseException), f"r[{key!r}] worked where NumPy raised {expected!r}"
    assert got.shape == expected.shape[:-1], f"r[{key!r}].shape = {got.shape}, NumPy: {expected.shape[:-1]}"
    assert np.array_equal(got.as_quat(), expected), f"r[{key!r}] differs from NumPy's"
    return got


def _reshape_agrees(r, shape, as_tuple):
    try:
        expected = np.empty(r.shape).reshape(shape).shape
    except BaseException as e:  # noqa: B036
        expected = e
    got = r.reshape(shape) if as_tuple else r.reshape(*shape)
    assert not isinstance(expected, BaseException), f"reshape{shape} worked where NumPy raised {expected!r}"
    assert got.shape == expected
    assert np.array_equal(got.as_quat().reshape(-1, 4), r.as_quat().reshape(-1, 4))
    return got


def _pickle_agrees(x):
    for proto in range(2, pickle.HIGHEST_PROTOCOL + 1):
        back = pickle.loads(pickle.dumps(x, protocol=proto))
        assert type(back) is type(x) and back.shape == x.shape and back.dtype == x.dtype
        a = back.as_quat() if isinstance(x, Rotation) else np.asarray(back.components)
        b = x.as_quat() if isinstance(x, Rotation) else np.asarray(x.components)
        assert a.tobytes() == b.tobytes(), "pickle round trip is not bit-exact"
    c, dc = copy.copy(x), copy.deepcopy(x)
    assert type(c) is type(x) and type(dc) is type(x)
    return back


@FUZZ
@given(data=st.data())
@pytest.mark.parametrize("op", list(ROTATION_OPS))
def test_rotation_operations(op, data):
    """Operations on rotations: only ordinary exceptions; Rotations unit; no NaN from finite input;
    indexing/reshape as NumPy; pickle bit-exact."""
    f, *inputs = ROTATION_OPS[op](data)
    ok, v = attempt(op, f, *inputs)
    if ok and op == "eq-minus-q":
        assert np.all(v), "q and -q are the same rotation"


# ---------------------------------------------------------------------------------------
# Quaternion operations


def _q_ops():
    def binary(sym):
        f = {"+": lambda a, b: a + b, "-": lambda a, b: a - b, "*": lambda a, b: a * b, "/": lambda a, b: a / b}[sym]

        def op(d):
            a = d.draw(quaternions())
            other = d.draw(st.one_of(quaternions(), reals()))
            if d.draw(st.booleans()):
                return (lambda: f(a, other)), other
            return (lambda: f(other, a)), other
        return op

    def power(d):
        q = d.draw(quaternions())
        t = d.draw(reals())
        return (lambda: q ** t), t

    def unary(name):
        def op(d):
            q = d.draw(quaternions())
            return (lambda: getattr(q, name)()),
        return op

    def dot(d):
        a, b = d.draw(quaternions()), d.draw(quaternions())
        return (lambda: a.dot(b)),

    def eq(d):
        a = d.draw(quaternions())
        b = d.draw(st.one_of(quaternions(), st.just(a), reals()))
        return (lambda: (a == b, a != b)),

    def getitem(d):
        q = d.draw(quaternions())
        key = d.draw(index_keys(tuple(q.shape)))
        return (lambda: _q_index_agrees(q, key)),

    def reshape(d):
        q = d.draw(quaternions())
        shape = d.draw(st.lists(st.integers(-1, 5), max_size=4).map(tuple))
        return (lambda: q.reshape(shape)),

    def astype(d):
        q = d.draw(quaternions())
        dt = d.draw(dtype_args())
        return (lambda: q.astype(dt)),

    def roundtrip(d):
        q = d.draw(quaternions())
        return (lambda: _pickle_agrees(q)),

    def to_rotation(d):
        q = d.draw(quaternions())
        return (lambda: Rotation(q)),

    def attributes(d):
        q = d.draw(quaternions())
        return (lambda: (q.w, q.x, q.y, q.z, q.scalar, q.vector, q.components, abs(q), -q, +q, np.asarray(q),
                         np.asarray(q, dtype=np.float32))),

    return {
        "add": binary("+"), "sub": binary("-"), "mul": binary("*"), "div": binary("/"), "pow": power,
        "neg": unary("__neg__"), "abs": unary("__abs__"), "norm": unary("norm"), "conj": unary("conj"),
        "inverse": unary("inverse"), "normalized": unary("normalized"), "exp": unary("exp"), "log": unary("log"),
        "dot": dot, "eq-ne": eq, "getitem": getitem, "reshape": reshape, "astype": astype, "pickle": roundtrip,
        "Rotation(q)": to_rotation, "attributes": attributes,
    }


def _q_index_agrees(q, key):
    comps = np.asarray(q.components)
    try:
        expected = comps[_numpy_key(key)]
    except BaseException as e:  # noqa: B036
        expected = e
    got = q[key]
    assert not isinstance(expected, BaseException), f"q[{key!r}] worked where NumPy raised {expected!r}"
    assert got.shape == expected.shape[:-1], f"q[{key!r}].shape = {got.shape}, NumPy: {expected.shape[:-1]}"
    assert np.array_equal(np.asarray(got.components), expected)
    return got


QUATERNION_OPS = _q_ops()


@FUZZ
@given(data=st.data())
@pytest.mark.parametrize("op", list(QUATERNION_OPS))
def test_quaternion_operations(op, data):
    """Quaternion algebra with hostile finite components and real operands: only ordinary
    exceptions; no NaN from finite input (an overflow is inf or a ValueError, not inf − inf)."""
    f, *inputs = QUATERNION_OPS[op](data)
    attempt(op, f, *inputs)


# ---------------------------------------------------------------------------------------
# Trajectories and Jacobians


@FUZZ
@given(data=st.data())
@pytest.mark.parametrize("kind", ["Slerp", "Squad", "RotationSpline"])
def test_interpolators(kind, data):
    """Slerp/Squad/RotationSpline with hostile times and evaluation points: ordinary
    exceptions only; unit rotations; no NaN in rates from finite input."""
    dt = data.draw(st.sampled_from([np.float64, np.float32]))
    n = data.draw(st.integers(0, 5))
    times = data.draw(hostile_arrays((n,), finite=data.draw(st.booleans()), max_lead_dims=0, wrong_tail=False))
    keys = Rotation.random(n, rng=data.draw(seeds()), dtype=dt)
    ok, interp = attempt(kind, lambda: getattr(quatkit, kind)(times, keys), times)
    if not ok:
        return
    t = data.draw(reals(finite=data.draw(st.booleans())))
    order = data.draw(st.sampled_from([0, 0, 1, 2, 3, -1]))
    attempt(f"{kind}(t, order={order})", lambda: interp(t, order), t)


def _bounded_max_step(times, max_step):
    """``max_step``, unless it would ask for 10^4 … 2^34 steps (a legitimate but endless
    integration calling Python each step; beyond 2^32 per interval quatkit refuses)."""
    if max_step is None or not max_step > 0:
        return max_step
    try:
        with np.errstate(all="ignore"), warnings.catch_warnings():
            warnings.simplefilter("ignore")
            t = np.asarray(times, dtype=np.float64).ravel()
            steps = (np.max(t) - np.min(t)) / max_step if t.size else 0.0
    except (TypeError, ValueError, OverflowError):
        return max_step
    if np.isfinite(steps) and 1e4 < steps < 2.0**34:
        return None
    return max_step


@FUZZ
@given(data=st.data())
def test_integrate_angular_velocity(data):
    """integrate_angular_velocity with hostile samples or callables, times and max_step."""
    n = data.draw(st.integers(0, 4))
    times = data.draw(hostile_arrays((n,), finite=data.draw(st.booleans()), max_lead_dims=0, wrong_tail=False))
    if data.draw(st.booleans()):
        omega = data.draw(hostile_arrays((n, 3), max_lead_dims=0, wrong_tail=data.draw(st.booleans())))
        max_step = None
    else:
        value = data.draw(hostile_arrays((3,), max_lead_dims=0, wrong_tail=data.draw(st.booleans())))
        omega = lambda t: value  # noqa: E731
        max_step = data.draw(st.one_of(st.none(), st.sampled_from([0.1, 1e-300, 5e-324, 1e308, -1.0, NAN])))
        max_step = _bounded_max_step(times, max_step)
    initial = data.draw(st.one_of(st.none(), rotations(max_dims=0)))
    attempt("integrate_angular_velocity",
            lambda: quatkit.integrate_angular_velocity(omega, times, initial=initial, max_step=max_step),
            times, omega if not callable(omega) else value, max_step)


@FUZZ
@given(data=st.data())
def test_angular_velocity(data):
    """angular_velocity of hostile rotations/times."""
    n = data.draw(st.integers(0, 5))
    r = Rotation.random(n, rng=data.draw(seeds()), dtype=data.draw(st.sampled_from([np.float64, np.float32])))
    times = data.draw(hostile_arrays((n,), max_lead_dims=0, wrong_tail=False))
    frame = data.draw(st.sampled_from(["world", "body", "x"]))
    attempt("angular_velocity", lambda: quatkit.angular_velocity(r, times, frame=frame), times)


@FUZZ
@given(v=hostile_arrays((3,)))
@pytest.mark.parametrize("name", ["left_jacobian", "right_jacobian", "left_jacobian_inv", "right_jacobian_inv"])
def test_so3_jacobians(name, v):
    """The SO(3) Jacobians of hostile rotation vectors: finite matrices or ordinary exceptions."""
    attempt(name, lambda: getattr(quatkit.so3, name)(v), v)


# ---------------------------------------------------------------------------------------
# The corner grid: every dtype, layout, extreme pattern and shape, deterministically (what
# random draws reach only now and then: all-huge, all-subnormal, mixed dtypes of 0-size...)


def _cycle(vals):
    return lambda n: np.resize(np.array(vals, dtype=float), n)


def _ordinary(n):
    return np.random.default_rng(7).standard_normal(n)


def _ordinary_with(v, at):
    def fill(n):
        a = _ordinary(n)
        if n:
            a[at] = v
        return a
    return fill


GRID_PATTERNS = {
    "ordinary": _ordinary,
    "zeros": lambda n: np.zeros(n),
    "ones": lambda n: np.ones(n),
    "huge": _cycle([1.7e308]),
    "huge-signs": _cycle([1.7e308, -1.7e308, 1e308, -1e300]),
    "tiny": _cycle([5e-324]),
    "tiny-mix": _cycle([5e-324, -1e-300, 0.0, 2.2250738585072014e-308]),
    "huge-and-tiny": _cycle([1e300, 5e-324, -1.7e308, 1e-300]),
    "one-huge": _cycle([1.7e308, 1.0, -2.0, 0.5]),
    "one-subnormal": _cycle([0.0, 5e-324, 0.0, 0.0]),
    "ramp-huge": lambda n: np.resize(np.array([-1.7e308, -1e308, 0.0, 1e308, 1.7e308]), n),
    "ramp-subnormal": lambda n: np.arange(n) * 5e-324,
    "nan": _ordinary_with(NAN, 0),
    "inf": _ordinary_with(-INF, -1),
}
GRID_SHAPES = [(), (0,), (1,), (2,), (3, 1), (1, 2, 1)]


def grid(tail, shapes=GRID_SHAPES, patterns=tuple(GRID_PATTERNS), all_dtypes=True, layouts=LAYOUTS):
    """(label, array-like) for every shape × pattern × dtype × layout (every layout for
    float64/float32, C order for the other dtypes)."""
    for shape in shapes:
        full = tuple(shape) + tuple(tail)
        n = int(np.prod(full, dtype=np.int64))
        for pname in patterns:
            values = GRID_PATTERNS[pname](n).reshape(full)
            for dtype in DTYPES if all_dtypes else ["float64", "float32"]:
                arr = cast(values, dtype)
                for layout in layouts if dtype in ("float64", "float32") else ["C"]:
                    yield f"{pname}/{dtype}/{layout}/{full}", relayout(arr, layout, -1)


def run_grid(what, cases):
    """Runs every (label, callable, inputs) case through ``attempt``; fails with the kinds of
    failure seen (messages with their numbers blanked), each with a count and a first example."""
    kinds = {}
    total = 0
    for label, f, inputs in cases:
        try:
            attempt(f"{what}", f, *inputs)
        except AssertionError as e:
            total += 1
            msg = str(e).splitlines()[0]
            blanked = re.sub(r"[-+]?(\d+\.?\d*(e[-+]?\d+)?|nan|inf)", "#", msg)
            key = re.split(r"[\[(]", blanked, maxsplit=1)[0][:100]
            count, example = kinds.get(key, (0, f"{label}: {msg[:200]}"))
            kinds[key] = (count + 1, example)
    lines = [f"  {n} x {ex}" for n, ex in sorted(kinds.values(), key=lambda v: -v[0])]
    assert not total, f"{total} hostile inputs broke {what}, {len(kinds)} kinds:\n" + "\n".join(lines[:10])


def _align_with(x):
    return Rotation.align_vectors(x, x)


GRID_CONSTRUCTORS = {
    "Rotation.from_quat": ((4,), lambda x: Rotation.from_quat(x)),
    "Rotation.from_quat-scalar-last": ((4,), lambda x: Rotation.from_quat(x, scalar_first=False)),
    "Rotation(quat)": ((4,), lambda x: Rotation(x)),
    "Rotation.from_matrix": ((3, 3), lambda x: Rotation.from_matrix(x)),
    "Rotation.from_matrix-orthogonalize": ((3, 3), lambda x: Rotation.from_matrix(x, orthogonalize=True)),
    "Rotation.from_rotvec": ((3,), lambda x: Rotation.from_rotvec(x)),
    "Rotation.from_rotvec-degrees": ((3,), lambda x: Rotation.from_rotvec(x, degrees=True)),
    "Rotation.from_mrp": ((3,), lambda x: Rotation.from_mrp(x)),
    "Rotation.from_gibbs": ((3,), lambda x: Rotation.from_gibbs(x)),
    "Rotation.from_euler-xyz": ((3,), lambda x: Rotation.from_euler("xyz", x)),
    "Rotation.from_euler-ZXZ-degrees": ((3,), lambda x: Rotation.from_euler("ZXZ", x, degrees=True)),
    "Rotation.from_euler-x": ((), lambda x: Rotation.from_euler("x", x)),
    "Rotation.from_davenport": ((3,), lambda x: Rotation.from_davenport(np.eye(3), "e", x)),
    "Rotation.from_davenport-axes": ((3,), lambda x: Rotation.from_davenport(x, "i", 0.5)),
    "Rotation.from_axis_angle-axis": ((3,), lambda x: Rotation.from_axis_angle(x, 0.7)),
    "Rotation.from_axis_angle-angle": ((), lambda x: Rotation.from_axis_angle([0.0, 0.6, 0.8], x)),
    "Rotation.from_two_vectors-a": ((3,), lambda x: Rotation.from_two_vectors(x, [1.0, 2.0, -0.5])),
    "Rotation.from_two_vectors-b": ((3,), lambda x: Rotation.from_two_vectors([0.3, -1.0, 0.2], x)),
    "Rotation.align_vectors": ((3,), _align_with),
    "Rotation.align_vectors-b": ((3,), lambda x: Rotation.align_vectors(np.eye(3), x)),
    "Rotation.align_vectors-int-b": ((3,), lambda x: Rotation.align_vectors(x, np.ones(np.shape(x), np.int64))),
    "Quaternion(components)": ((4,), lambda x: Quaternion(x)),
    "Quaternion(components, dtype=float32)": ((4,), lambda x: Quaternion(x, dtype=np.float32)),
    "Quaternion(w, x, y, z)": ((), lambda x: Quaternion(x, 0.5, x, -1.0)),
    "Quaternion(s)": ((), lambda x: Quaternion(x)),
    "_rotation_from_unit (unpickling)": ((4,), lambda x: quatkit._core._rotation_from_unit(x)),
    "so3.left_jacobian": ((3,), lambda x: quatkit.so3.left_jacobian(x)),
    "so3.right_jacobian": ((3,), lambda x: quatkit.so3.right_jacobian(x)),
    "so3.left_jacobian_inv": ((3,), lambda x: quatkit.so3.left_jacobian_inv(x)),
    "so3.right_jacobian_inv": ((3,), lambda x: quatkit.so3.right_jacobian_inv(x)),
}


@pytest.mark.parametrize("name", list(GRID_CONSTRUCTORS))
def test_grid_constructors(name):
    """Every constructor on the corner grid: ordinary exceptions only, unit rotations, no NaN
    from finite input."""
    tail, make = GRID_CONSTRUCTORS[name]
    run_grid(name, ((label, (lambda x=x: make(x)), (x,)) for label, x in grid(tail)))


def _fingerprint(v):
    """What a result is, bit for bit."""
    if isinstance(v, Rotation):
        return ("Rotation", tuple(v.shape), str(v.dtype), v.as_quat().tobytes())
    if isinstance(v, Quaternion):
        return ("Quaternion", tuple(v.shape), str(v.dtype), np.asarray(v.components).tobytes())
    if isinstance(v, np.ndarray):
        return ("ndarray", v.shape, str(v.dtype), v.tobytes())
    if isinstance(v, tuple):
        return tuple(_fingerprint(x) for x in v)
    return (type(v).__name__, repr(v))


def _outcome(f):
    with warnings.catch_warnings(), np.errstate(all="ignore"):
        warnings.simplefilter("ignore")
        try:
            return ("returns", _fingerprint(f()))
        except BaseException as e:  # noqa: B036
            return ("raises", type(e).__name__, str(e)[:120])


LAYOUT_SENSITIVE = dict(
    (name, spec) for name, spec in GRID_CONSTRUCTORS.items()
) | {
    "Rotation.apply": ((3,), lambda x: Rotation.random(2, rng=1).apply(x)),
    "Rotation.apply-single": ((3,), lambda x: Rotation.random(rng=2).apply(x, inverse=True)),
    "slerp-t": ((), lambda x: quatkit.slerp(Rotation.identity(), Rotation.random(rng=1), x)),
    "Rotation.mean-weights": ((), lambda x: Rotation.random((1, 2), rng=1).mean(weights=x)),
    "quaternion * array": ((), lambda x: Quaternion(1.0, 2.0, 3.0, 4.0) * x),
    "quaternion ** array": ((), lambda x: Quaternion(1.0, 2.0, 3.0, 4.0) ** x),
}


@pytest.mark.parametrize("name", list(LAYOUT_SENSITIVE))
def test_grid_layout_does_not_change_the_answer(name):
    """The same values in any memory layout (Fortran, strided, reversed, views of views,
    unaligned, read-only, byte-swapped) give the same answer bit for bit, or the same
    exception type, as the C-contiguous native array."""
    tail, make = LAYOUT_SENSITIVE[name]
    mismatches = []
    for shape in GRID_SHAPES:
        full = tuple(shape) + tuple(tail)
        n = int(np.prod(full, dtype=np.int64))
        for pname, fill in GRID_PATTERNS.items():
            values = fill(n).reshape(full)
            for dtype, variants in (("float64", [("F", None), ("strided", None), ("reversed", None), ("view-of-view", None),
                                                 ("unaligned", None), ("readonly", None), ("C", ">f8")]),
                                    ("float32", [("F", None), ("strided", None), ("reversed", None), ("view-of-view", None),
                                                 ("unaligned", None), ("readonly", None), ("C", ">f4")])):
                ref_arr = cast(values, dtype)
                ref = _outcome(lambda: make(np.array(ref_arr, order="C")))
                for layout, other_dtype in variants:
                    x = relayout(cast(values, other_dtype) if other_dtype else ref_arr, layout, -1)
                    got = _outcome(lambda: make(x))
                    if got[:2] != ref[:2]:
                        what = f"{layout} {other_dtype or dtype}"
                        mismatches.append(f"{pname}/{full}: {what} {got[0]} {got[1:] if got[0] == 'raises' else ''} "
                                          f"where C {dtype} {ref[0]} {ref[1:] if ref[0] == 'raises' else ''}")
    assert not mismatches, f"{len(mismatches)} layouts changed the answer of {name}:\n" + "\n".join(m[:260] for m in mismatches[:8])


_GRID_ROTATIONS = [
    ("single", lambda: Rotation.random(rng=1)),
    ("batch", lambda: Rotation.random(2, rng=2)),
    ("column", lambda: Rotation.random((3, 1), rng=3)),
    ("single-float32", lambda: Rotation.random(rng=4, dtype=np.float32)),
    ("batch-float32", lambda: Rotation.random((1, 2), rng=5, dtype=np.float32)),
]


@pytest.mark.parametrize("inverse", [False, True], ids=["apply", "apply-inverse"])
def test_grid_apply(inverse):
    """``apply`` of every rotation kind to the grid of vectors."""
    cases = []
    for rname, make in _GRID_ROTATIONS:
        r = make()
        for label, v in grid((3,)):
            cases.append((f"{rname} x {label}", (lambda r=r, v=v: r.apply(v, inverse=inverse)), (v,)))
    run_grid("Rotation.apply", cases)


@pytest.mark.parametrize("fname", ["slerp", "nlerp", "lerp"])
def test_grid_interpolation_parameter(fname):
    """slerp/nlerp/lerp with the grid of ``t`` (extrapolation to ±1.7e308 included)."""
    f = getattr(quatkit, fname)
    pairs = []
    for dt in (np.float64, np.float32):
        a, b = Rotation.random(rng=1, dtype=dt), Rotation.random(rng=2, dtype=dt)
        pairs += [(f"distinct-{np.dtype(dt).name}", a, b), (f"same-{np.dtype(dt).name}", a, a),
                  (f"nearly-opposite-{np.dtype(dt).name}", a, a * Rotation.from_rotvec(np.array([np.pi - 1e-7, 0, 0], dt)))]
    cases = []
    for pname, a, b in pairs:
        for label, t in grid((), shapes=[(), (2,), (3, 1)]):
            cases.append((f"{pname} x {label}", (lambda a=a, b=b, t=t: f(a, b, t)), (t,)))
    run_grid(fname, cases)


def test_grid_mean_weights():
    """``mean(weights=...)`` with the grid of weights (shapes of the rotations and broadcast)."""
    cases = []
    for r, axis in [(Rotation.random(3, rng=1), None), (Rotation.random((2, 3), rng=2), None),
                    (Rotation.random((2, 3), rng=3), 1), (Rotation.random(3, rng=4, dtype=np.float32), None)]:
        for label, w in grid((), shapes=[(), (3,), (2, 3), (1, 3), (2,)]):
            cases.append((f"{r.shape}/{r.dtype}/axis={axis} x {label}", (lambda r=r, w=w, axis=axis: r.mean(weights=w, axis=axis)), (w,)))
    run_grid("Rotation.mean", cases)


_Q_BINARY = {"+": lambda a, b: a + b, "-": lambda a, b: a - b, "*": lambda a, b: a * b, "/": lambda a, b: a / b,
             "**": lambda a, b: a ** b}


@pytest.mark.parametrize("op", list(_Q_BINARY))
def test_grid_quaternion_with_real_operand(op):
    """``q op x`` and ``x op q`` for hostile quaternions and the grid of real operands."""
    f = _Q_BINARY[op]
    qs = [Quaternion(1.0, 2.0, 3.0, 4.0), Quaternion(np.full(4, 1.7e308)), Quaternion(np.full(4, 5e-324)),
          Quaternion(0.0), Quaternion(np.ones((2, 4), np.float32))]
    cases = []
    for q in qs:
        for label, x in grid((), shapes=[(), (2,), (3, 1)], all_dtypes=True):
            cases.append((f"{q!r:.40} {op} {label}", (lambda q=q, x=x: f(q, x)), (x,)))
            if op != "**":
                cases.append((f"{label} {op} {q!r:.40}", (lambda q=q, x=x: f(x, q)), (x,)))
    run_grid(f"quaternion {op}", cases)


_Q_UNARY = {
    "exp": lambda q: q.exp(), "log": lambda q: q.log(), "normalized": lambda q: q.normalized(),
    "inverse": lambda q: q.inverse(), "norm": lambda q: q.norm(), "conj": lambda q: q.conj(), "neg": lambda q: -q,
    "dot": lambda q: q.dot(q), "q*q": lambda q: q * q, "q+q": lambda q: q + q, "q-q": lambda q: q - q,
    "q/q": lambda q: q / q, "q**0.5": lambda q: q ** 0.5, "q**2": lambda q: q ** 2, "q**-1": lambda q: q ** -1,
    "Rotation(q)": lambda q: Rotation(q), "Rotation.from_quat(q)": lambda q: Rotation.from_quat(q),
}


@pytest.mark.parametrize("op", list(_Q_UNARY))
def test_grid_quaternion_algebra(op):
    """The algebra of quaternions with the grid's finite extreme components."""
    f = _Q_UNARY[op]
    finite = [p for p in GRID_PATTERNS if p not in ("nan", "inf")]
    cases = []
    for label, x in grid((4,), patterns=finite, all_dtypes=False, layouts=["C"]):
        try:
            with np.errstate(all="ignore"):
                q = Quaternion(x)
        except Exception:  # noqa: BLE001 - float32 overflow of the pattern; the constructor has its own tests
            continue
        cases.append((label, (lambda q=q: f(q)), (q,)))
    run_grid(op, cases)


@pytest.mark.parametrize("kind", ["Slerp", "Squad", "RotationSpline"])
def test_grid_interpolator_times(kind):
    """Slerp/Squad/RotationSpline built on the grid of times and evaluated at them, between
    them and at rates: ordinary exceptions only, unit rotations, no NaN."""
    cls = getattr(quatkit, kind)
    cases = []
    for label, times in grid((), shapes=[(2,), (3,), (4,)]):
        n = len(times)
        keys = Rotation.random(n, rng=n)
        cases.append((label, (lambda t=times, k=keys: cls(t, k)), (times,)))
        try:
            with np.errstate(all="ignore"), warnings.catch_warnings():
                warnings.simplefilter("ignore")
                tt = np.asarray(times, dtype=np.float64)
                mid = tt[:-1] / 2 + tt[1:] / 2
        except (TypeError, ValueError):
            continue
        for where, x in (("at the keys", tt), ("between", mid)):
            for order in (0, 1, 2):
                cases.append((f"{label} {where}, order {order}",
                              (lambda t=times, k=keys, x=x, o=order: cls(t, k)(x, o)), (times,)))
    run_grid(kind, cases)


def test_grid_integrate_angular_velocity():
    """integrate_angular_velocity with the grid of sampled rates and of times."""
    cases = []
    for label, w in grid((3,), shapes=[(2,), (3,)]):
        n = np.shape(np.asarray(w, dtype=object))[0]
        times = np.linspace(0.0, 1.0, n)
        cases.append((f"omega {label}", (lambda w=w, t=times: quatkit.integrate_angular_velocity(w, t)), (w,)))
        if np.shape(np.asarray(w, dtype=object)) == (n, 3):
            v = np.asarray(w)[0]
            cases.append((f"omega(t) {label}", (lambda v=v, t=times: quatkit.integrate_angular_velocity(lambda s: v, t)), (v,)))
    for label, t in grid((), shapes=[(2,), (3,)]):
        n = len(np.asarray(t, dtype=object))
        cases.append((f"times {label}", (lambda t=t, n=n: quatkit.integrate_angular_velocity(np.full((n, 3), 0.5), t)), (t,)))
        cases.append((f"times {label} omega(t)", (lambda t=t: quatkit.integrate_angular_velocity(lambda s: [0.5, -0.25, 1.0], t)), (t,)))
    run_grid("integrate_angular_velocity", cases)
