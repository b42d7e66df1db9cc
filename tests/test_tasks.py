"""Tasks and the input parametrization (Eq. 9-10)."""

import numpy as np
import pytest

from hotstart.control.tasks import Task, interpolation_matrix, tasks_from_config, tau_from_p


def test_parametrization_at_breakpoints():
    task, n = Task(0.0745, 48, 48), 150
    p = np.array([9.5, -4.5, 6.1, -8.9])
    tau = tau_from_p(p, task, n)
    knots = task.breakpoints(n) - 1
    np.testing.assert_allclose(tau[knots], [*p, 0.0])
    assert list(task.breakpoints(n)) == [1, 48, 102, 149, 150]


def test_parametrization_is_linear_between_breakpoints():
    task, n = Task(0.07, 40, 52), 150
    m = interpolation_matrix(task, n)
    np.testing.assert_allclose(m.sum(axis=1)[:-1], 1.0)  # partition of unity before sample N
    tau = m @ np.array([1.0, 2.0, 3.0, 4.0])
    assert np.allclose(np.diff(tau[: 39], 2), 0.0)  # straight from sample 1 to k_left
    assert tau[-1] == 0.0


def test_constraint_samples_are_zero_based():
    assert Task(0.0745, 48, 40).constraint_indices(150) == (47, 109)


def test_infeasible_breakpoints_rejected():
    with pytest.raises(ValueError, match="k_left"):
        Task(0.07, 100, 60).check(150)


def test_config_tasks_grid(config):
    tasks = tasks_from_config(config)
    assert len(tasks) == 24 and len(set(tasks)) == 24
    assert Task(0.0745, 48, 48) in tasks
