"""The approximate model P-hat: geometry and dynamics (Appendix, Eq. 11-12)."""

import numpy as np

from hotstart.control.model import ModelParams, crank_terms, energy, simulate, x_slider_np


def test_slider_position_at_dead_points():
    x = x_slider_np(np.array([np.pi, 2 * np.pi, 3 * np.pi, 0.0]))
    np.testing.assert_allclose(x, [0.0, 0.1, 0.0, 0.1], atol=1e-15)


def test_slider_stays_within_stroke():
    x = x_slider_np(np.linspace(0, 2 * np.pi, 721))
    assert x.min() >= -1e-15 and x.max() <= 0.1 + 1e-15


def test_inertia_positive_and_symmetric():
    mp = ModelParams().vector()
    theta = np.linspace(0, 2 * np.pi, 73)
    j = np.array([float(crank_terms()(t, mp)[0]) for t in theta])
    assert j.min() > 0
    np.testing.assert_allclose(j, j[::-1], rtol=1e-12)  # J(theta) = J(2 pi - theta)


def test_energy_conserved_without_damping():
    params = ModelParams(b_m=0.0, b_s=0.0)
    x = simulate(np.zeros(2001), params, dt=1e-3, substeps=4, x0=(np.pi, 30.0))
    e = energy()
    levels = np.array([float(e(x[:, k], params.vector())) for k in range(0, 2001, 50)])
    assert np.ptp(levels) / levels[0] < 1e-6
    assert x[0, -1] - np.pi > 10 * np.pi  # it really turned: several revolutions


def test_damping_dissipates_energy():
    params = ModelParams()
    x = simulate(np.zeros(500), params, dt=1e-3, substeps=2, x0=(np.pi, 30.0))
    e = energy()
    assert float(e(x[:, -1], params.vector())) < 0.9 * float(e(x[:, 0], params.vector()))
