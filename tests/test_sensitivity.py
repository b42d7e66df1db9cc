"""The burner run's exact sensitivities (control/sensitivity.py) against finite differences of the
plant's own run, CasADi's forward mode on the rollout, and its compiled C code."""

from __future__ import annotations

import dataclasses

import casadi as ca
import numpy as np
import pytest

from hotstart.control.model import ModelParams, x_slider_np
from hotstart.control.plant import Plant, PlantParams, Structure, rollout_function
from hotstart.control.sensitivity import (
    PARAMETERS,
    compile_sensitivity,
    sensitivity_function,
    x_slider_sensitivity,
    x_slider_slope,
)

N = 40  # samples: a short run keeps CasADi's virtual machine quick
NAMES = ("m3", "Jm", "k_t", "tau_c", "b_m", "T_lag", "play")


@pytest.fixture(scope="module")
def machine(config) -> PlantParams:
    """System 2 without its encoder's rounding (delay 2 ticks, lag 3.5 ms, play 2.5 mrad)."""
    return dataclasses.replace(PlantParams.from_config(config["systems"][1]), cpr=0)


def inputs(n: int) -> tuple[np.ndarray, np.ndarray]:
    """A feedforward torque and a reference that swing the crank through its play."""
    t = np.arange(n) / n
    return 0.4 * np.sin(2 * np.pi * t), np.pi + 0.6 * np.sin(np.pi * t) ** 2


def plant_of(machine: PlantParams, library: str | None = None) -> Plant:
    return Plant(machine, N, 1e-3, 2, 10, "linear", (0.05, 0.3), library=library)


def with_value(machine: PlantParams, name: str, value: float) -> PlantParams:
    if name in ModelParams.names():
        return dataclasses.replace(machine, model=dataclasses.replace(machine.model,
                                                                      **{name: value}))
    return dataclasses.replace(machine, **{name: value})


def value_of(machine: PlantParams, name: str) -> float:
    return float(machine.vector()[PARAMETERS.index(name)])


def test_the_slope_is_the_derivative_of_the_rigs_geometry():
    theta = np.linspace(0.0, 2 * np.pi, 37)
    h = 1e-6
    fd = (x_slider_np(theta + h) - x_slider_np(theta - h)) / (2 * h)
    np.testing.assert_allclose(x_slider_slope(theta, 0.05, 0.3), fd, atol=1e-9)
    assert x_slider_slope(np.array([np.pi / 2]), 0.05, 0.3)[0] == pytest.approx(-0.05)


def test_sensitivities_are_the_plants_own_finite_differences(machine):
    """Each column against central differences of Plant.run (the rollout, not this module), the
    play's through the initial state as well. The machine starts at rest on the play's edge,
    where a larger play moves the run by a rounding-level step (about 6e-10 m, whatever the
    increase): the play's column is the derivative from below, its difference a backward one."""
    tau_ff, theta_ref = inputs(N)
    x, dx = x_slider_sensitivity(plant_of(machine), tau_ff, theta_ref, NAMES)
    assert dx.shape == (N, len(NAMES))
    np.testing.assert_array_equal(x, plant_of(machine).run(tau_ff, theta_ref).x_slider)
    for j, name in enumerate(NAMES):
        v = value_of(machine, name)
        h = 1e-5 * v
        up = plant_of(with_value(machine, name, v + h)).run(tau_ff, theta_ref).x_slider
        down = plant_of(with_value(machine, name, v - h)).run(tau_ff, theta_ref).x_slider
        fd = (x - down) / h if name == "play" else (up - down) / (2 * h)
        scale = np.max(np.abs(fd))
        assert scale > 0, name
        assert np.max(np.abs(dx[:, j] - fd)) < 1e-4 * scale, name


def test_sensitivities_agree_with_casadis_forward_mode_on_the_rollout(machine):
    """The per-stage Jacobians give CasADi's own forward derivative of the whole rollout."""
    tau_ff, theta_ref = inputs(N)
    plant = plant_of(machine)
    s = plant.structure
    nt = 2 * N
    roll = rollout_function(s, 5e-4, nt)
    u = np.vstack([np.repeat(tau_ff, 2), plant.reference_ticks(theta_ref), np.zeros(nt)])
    pp = ca.MX.sym("pp", len(PARAMETERS))
    _, out = roll(plant.initial_state(float(theta_ref[0])), u, pp)
    jac = ca.Function("j", [pp], [ca.jacobian(out[0, :].T, pp)])(machine.vector())
    reference = np.asarray(jac)[:, [PARAMETERS.index(n) for n in NAMES if n != "play"]]
    fn = sensitivity_function(s, 5e-4, nt, tuple(n for n in NAMES if n != "play"))
    z0 = plant.initial_state(float(theta_ref[0]))
    theta, dtheta = fn(z0, u, machine.vector(), np.zeros((s.state_size, len(NAMES) - 1)))
    np.testing.assert_allclose(np.asarray(dtheta).T, reference, rtol=1e-9,
                               atol=1e-12 * np.max(np.abs(reference)))
    np.testing.assert_array_equal(np.asarray(theta).ravel(),
                                  np.asarray(roll(z0, u, machine.vector())[1])[0])


def test_the_compiled_sensitivities_match_the_virtual_machine(machine, tmp_path):
    tau_ff, theta_ref = inputs(N)
    structure = plant_of(machine).structure
    library = str(tmp_path / f"sensitivity_{structure.key}.so")
    compile_sensitivity(structure, NAMES, library, 5e-4, 2 * N)
    x_vm, dx_vm = x_slider_sensitivity(plant_of(machine), tau_ff, theta_ref, NAMES)
    x_c, dx_c = x_slider_sensitivity(plant_of(machine), tau_ff, theta_ref, NAMES, library)
    np.testing.assert_array_equal(x_c, x_vm)
    np.testing.assert_allclose(dx_c, dx_vm, rtol=1e-12, atol=1e-15)
    with pytest.raises(ValueError, match="number of parameters"):
        x_slider_sensitivity(plant_of(machine), tau_ff, theta_ref, NAMES[:-1], library)


def test_refuses_a_quantized_run_and_an_unknown_parameter():
    with pytest.raises(ValueError, match="encoder rounding"):
        sensitivity_function(Structure(2, 10, True, True, True), 5e-4, 4, ("m3",))
    with pytest.raises(ValueError, match="not a machine parameter: mass"):
        sensitivity_function(Structure(2, 10, True, True, False), 5e-4, 4, ("mass",))
