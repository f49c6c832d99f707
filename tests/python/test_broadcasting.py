# numpy broadcasting of Derivation.evaluate and mean_velocity_at: scalars,
# 1-D and 2-D inputs, shapes, and values against a direct evaluation of the
# harmonics, element by element with math.cos/sin from the exact Fractions.
import math

import numpy as np
import pytest

import bristlebot

AT = {"xi": 2, "lambda": "1/2", "tan_alpha": "3/4", "c": "1/3"}


@pytest.fixture(scope="module")
def d():
    return bristlebot.derive(order=6, at=AT)


def direct(d, name, eta, tau):
    """sum_j eta^j sum_k (cos_jk cos k tau + sin_jk sin k tau), from the exact coefficients."""
    return sum(eta ** j * sum(float(h.cos) * math.cos(h.k * tau) + float(h.sin) * math.sin(h.k * tau) for h in order)
               for j, order in enumerate(d.series[name]))


def test_scalars_give_floats(d):
    v = d.evaluate(0.1, 0.7)
    assert set(v) == {"theta", "w", "n", "f"}
    for name, x in v.items():
        assert isinstance(x, float)
        assert x == pytest.approx(direct(d, name, 0.1, 0.7), rel=1e-14, abs=1e-16)
    m = d.mean_velocity_at(0.1)
    assert isinstance(m, float)
    assert m == pytest.approx(sum(float(c) * 0.1 ** j for j, c in enumerate(d.mean_velocity)), rel=1e-14)
    # The normal force at eta = 0 is the rest value 1 at every tau.
    assert d.evaluate(0.0, 2.0)["n"] == 1.0


def test_one_dimensional(d):
    tau = np.linspace(0, 2 * np.pi, 17)
    v = d.evaluate(0.15, tau)
    for name in v:
        assert v[name].shape == (17,)
        for i, t in enumerate(tau):
            assert v[name][i] == pytest.approx(direct(d, name, 0.15, t), rel=1e-13, abs=1e-15)
    etas = np.array([0.0, 0.05, 0.1, 0.2])
    m = d.mean_velocity_at(etas)
    assert m.shape == (4,)
    assert m[0] == 0.0 and np.all(m[1:] < 0)  # the robot moves backwards at this point
    for e, x in zip(etas, m):
        assert x == pytest.approx(sum(float(c) * e ** j for j, c in enumerate(d.mean_velocity)), rel=1e-14)


def test_two_dimensional_grid(d):
    eta = np.linspace(0.0, 0.3, 5)[:, None]       # (5, 1)
    tau = np.linspace(0.0, 2 * np.pi, 7)[None, :]  # (1, 7)
    v = d.evaluate(eta, tau, names=["theta", "w"])
    assert set(v) == {"theta", "w"}
    for name, x in v.items():
        assert x.shape == (5, 7)
        for i in range(5):
            for k in range(7):
                assert x[i, k] == pytest.approx(direct(d, name, eta[i, 0], tau[0, k]), rel=1e-13, abs=1e-15)
    m = d.mean_velocity_at(np.full((2, 3), 0.1))
    assert m.shape == (2, 3) and np.all(m == d.mean_velocity_at(0.1))
    # The period mean of w over a fine tau grid is the mean velocity.
    tau_fine = np.linspace(0, 2 * np.pi, 257)[:-1]
    w = d.evaluate(np.array([[0.1], [0.2]]), tau_fine[None, :])["w"]
    assert w.mean(axis=1) == pytest.approx(d.mean_velocity_at(np.array([0.1, 0.2])), rel=1e-12)


def test_incompatible_shapes_raise(d):
    with pytest.raises(ValueError):
        d.evaluate(np.zeros(3), np.zeros(4))


def test_symbolic_derivation_cannot_be_evaluated():
    d = bristlebot.derive(order=2, at={"xi": 2, "lambda": "1/2"})
    assert not d.numeric and d.mean_velocity_values is None
    with pytest.raises(bristlebot.UsageError, match=r"needs a value for every parameter; .*c.*tan_alpha.*symbolic"):
        d.mean_velocity_at(0.1)
    with pytest.raises(ValueError, match="evaluate"):
        d.evaluate(0.1, 0.0)
