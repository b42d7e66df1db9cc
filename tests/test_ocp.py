"""The control step (Eq. 2, 5, 6) and the model correction step (Eq. 3) on P-hat."""

import numpy as np
import pytest

from hotstart.control.model import ModelParams, simulate, x_slider_np
from hotstart.control.ocp import ControlStep
from hotstart.control.tasks import Task, tasks_from_config
from hotstart.study.pairs import make_steps, pair_config


def _check_solution(sol, task, params):
    assert sol.info.success, sol.info
    # Re-simulate the optimal torque on the model: the constraints must hold on that simulation.
    x = simulate(sol.tau_ff, params)
    np.testing.assert_allclose(x[0], sol.theta_ref, atol=1e-6)
    assert abs(x[0, -1] - 3 * np.pi) < 1e-6 and abs(x[1, -1]) < 1e-5
    assert x[0, 0] == np.pi and x[1, 0] == 0.0
    i_left, i_right = task.constraint_indices(150)
    xs = x_slider_np(x[0])
    assert xs[i_left] >= task.x_min - 1e-7 and xs[i_right] >= task.x_min - 1e-7
    return xs


def test_example_task_on_model(steps):
    control, _ = steps
    task, params = Task(0.0745, 48, 48), ModelParams()
    sol = control.solve(task, params)
    xs = _check_solution(sol, task, params)
    # Both slider constraints are active: the optimum leans on them.
    i_left, i_right = task.constraint_indices(150)
    assert xs[i_left] == pytest.approx(task.x_min, abs=1e-6)
    assert xs[i_right] == pytest.approx(task.x_min, abs=1e-6)
    assert sol.tau_ff[-1] == 0.0


def test_every_task_feasible_on_model(steps, config):
    control, _ = steps
    params = ModelParams.from_dict(config["model"])
    for task in tasks_from_config(config):
        _check_solution(control.solve(task, params), task, params)


def test_solver_reused_across_tasks(steps):
    control, _ = steps
    solvers = control._solvers
    cold = solvers.cold
    first = control.solve(Task(0.07, 40, 40), ModelParams())
    warm = control.solve(Task(0.07, 40, 40), ModelParams(m3=1.1), warm=first.warm)
    warm_solver = solvers._warm
    control.solve(Task(0.08, 52, 44), ModelParams(m3=1.2), warm=warm.warm)
    assert control._solvers is solvers and solvers.cold is cold
    assert warm_solver is not None and solvers._warm is warm_solver


def test_dual_warm_start_finds_the_cold_optimum_in_fewer_iterations(config):
    """Warm from a neighbouring problem's primal and dual solution: same p, fewer iterations."""
    pc = pair_config(config, 1, 11)
    task, params = Task.from_dict(pc["task"]), ModelParams.from_dict(pc["model"])
    alpha = 0.2 * np.sin(np.linspace(0, 3, 150))
    control, _ = make_steps(pc)
    previous = control.solve(task, params)
    warm = control.solve(task, params, alpha, previous.warm)
    cold = ControlStep(150, 1e-3, dual_warm_start=False).solve(task, params, alpha, previous.warm)
    assert warm.info.success and cold.info.success
    assert np.abs(warm.p - cold.p).max() < 1e-6
    assert warm.info.iterations < cold.info.iterations


def test_correction_recovers_input_error(steps):
    control, correction = steps
    task, params = Task(0.0745, 48, 48), ModelParams()
    u = control.solve(task, params).tau_ff
    k = np.arange(150)
    alpha_true = 0.8 * np.sin(2 * np.pi * k / 150) - 0.3
    theta_meas = simulate(u + alpha_true, params)[0]
    sol = correction.solve(u, theta_meas, np.zeros(150), params, (1e-4, 3.0, 3.0))
    assert sol.info.success
    assert np.abs(sol.theta_model - theta_meas).max() < 1e-4
    # alpha of the last sample does not act on the angle; the rest is recovered.
    assert np.abs(sol.alpha[:-2] - alpha_true[:-2]).max() < 0.05


@pytest.mark.parametrize("step", ["control", "correction", "drive"])
def test_step_without_parameter_derivatives_gives_the_same_derivatives(step, monkeypatch):
    """F is differentiable in x and u only (model.STEP_DERIVATIVES "ad"): the NLP's constraint
    Jacobian and Lagrangian Hessian, as IPOPT gets them, equal those of a fully differentiable F."""
    import casadi as ca

    import hotstart.control.drive_ocp as drive_ocp
    import hotstart.control.model as model
    from hotstart.control.ocp import CorrectionStep

    n, dt = 25, 1e-3
    cls = {"control": ControlStep, "correction": CorrectionStep,
           "drive": drive_ocp.DriveControlStep}[step]

    def derivatives() -> tuple[list[np.ndarray], int]:
        solver = ca.nlpsol("s", "ipopt", cls(n, dt, substeps=2, library=None).nlp())
        rng = np.random.default_rng(3)
        x = np.pi + rng.uniform(-0.5, 0.5, solver.size1_in("x0"))
        mp = ModelParams(tau_c=0.02, f_c=0.5).vector()
        data = {"control": [rng.uniform(-0.2, 0.2, 5 * n), mp],
                "correction": [rng.uniform(-0.2, 0.2, 3 * n), mp, [1e-3, 0.3, 0.3]],
                "drive": [rng.uniform(-0.2, 0.2, 5 * n), mp, [5e-3, mp[0], mp[1]]]}[step]
        p = np.concatenate(data)
        lam = rng.normal(size=solver.size1_out("lam_g"))
        jac = solver.get_function("nlp_jac_g")(x, p)[1]
        hess = solver.get_function("nlp_hess_l")(x, p, 1.0, lam)
        code = len(solver.get_function("nlp_hess_l").serialize())
        return [np.array(ca.densify(m)) for m in (jac, hess)], code

    monkeypatch.setattr(model, "STEP_DERIVATIVES", "ad")
    fast, fast_size = derivatives()
    monkeypatch.setattr(model, "STEP_DERIVATIVES", "full")
    monkeypatch.setattr(drive_ocp, "DRIVE_STEP_OPTIONS", {})
    full, full_size = derivatives()
    for a, b in zip(fast, full, strict=True):
        assert np.all(np.isfinite(a)) and np.any(a != 0)
        np.testing.assert_array_equal(a, b)
    assert fast_size < full_size  # less derivative code


def _nlp_derivatives(step: type, n: int, substeps: int) -> tuple[np.ndarray, np.ndarray]:
    """The constraint Jacobian and Lagrangian Hessian that IPOPT gets, at a random point."""
    import casadi as ca

    solver = ca.nlpsol("s", "ipopt", step(n, 1e-3, substeps=substeps, library=None).nlp())
    rng = np.random.default_rng(5)
    x = np.pi + rng.uniform(-0.5, 0.5, solver.size1_in("x0"))
    mp = ModelParams(tau_c=0.02, f_c=0.5).vector()
    if step.name == "correction_step":
        p = np.concatenate([rng.uniform(-0.2, 0.2, 3 * n), mp, [1e-3, 0.3, 0.3]])
    else:
        p = np.concatenate([rng.uniform(-0.2, 0.2, 5 * n), mp])
    lam = rng.normal(size=solver.size1_out("lam_g"))
    jac = solver.get_function("nlp_jac_g")(x, p)[1]
    hess = solver.get_function("nlp_hess_l")(x, p, 1.0, lam)
    return np.array(ca.densify(jac)), np.array(ca.densify(hess))


@pytest.mark.parametrize("step,substeps", [("control", 1), ("control", 2), ("correction", 1)])
def test_built_step_derivatives_give_the_nlp_casadi_ads_derivatives(step, substeps, monkeypatch):
    """With F's built derivatives (model.STEP_DERIVATIVES "built") the NLP's constraint Jacobian
    and Lagrangian Hessian, as IPOPT gets them, equal those of CasADi's own AD to the bit."""
    import hotstart.control.model as model
    from hotstart.control.ocp import CorrectionStep

    cls = {"control": ControlStep, "correction": CorrectionStep}[step]
    built = _nlp_derivatives(cls, 30, substeps)
    monkeypatch.setattr(model, "STEP_DERIVATIVES", "ad")
    ad = _nlp_derivatives(cls, 30, substeps)
    for a, b in zip(built, ad, strict=True):
        assert np.any(b != 0)
        np.testing.assert_array_equal(a, b)


def test_built_step_derivatives_are_the_ones_casadi_uses(monkeypatch):
    """CasADi takes F's derivatives in more than 3 directions from its cache (see
    model.STEP_DERIVATIVES). For unit seeds, the NLPs' kind, they equal AD's to the bit; for
    random seeds, adjoint seeds' own directions included, to rounding."""
    import hotstart.control.model as model

    mp = ModelParams(tau_c=0.02, f_c=0.5).vector()

    def derivatives() -> tuple[list[str], list[np.ndarray]]:
        f = model.rk4_step(model.dynamics(), 1e-3, 2)
        funs = (f.forward(5), f.reverse(1).forward(5), f.reverse(1).forward(3))
        values = []
        seeds = np.random.default_rng(12)
        for unit in (True, False):
            x, u = np.pi + seeds.uniform(-1, 1, 2), seeds.uniform(-0.3, 0.3, 1)
            for g in funs:
                args = [x, u, mp]
                for i in range(3, g.n_in()):
                    shape = g.sparsity_in(i).shape
                    if unit and g.name_in(i) in ("fwd_x", "fwd_u"):
                        col = np.arange(shape[1]) % 3 - (2 if g.name_in(i) == "fwd_u" else 0)
                        args.append((np.arange(shape[0])[:, None] == col).astype(float))
                    elif unit and g.name_in(i) == "fwd_adj_x_next":
                        args.append(np.zeros(shape))
                    else:
                        args.append(seeds.normal(size=shape))
                values += [np.array(v) for i, v in enumerate(g.call(args))
                           if not g.name_out(i).endswith("_mp")]  # structurally zero
        return [g.class_name() for g in funs], values

    kinds, built = derivatives()
    monkeypatch.setattr(model, "STEP_DERIVATIVES", "ad")
    ad_kinds, ad = derivatives()
    assert kinds == ["MXFunction", "MXFunction", "SXFunction"], kinds  # built, built, AD's
    assert ad_kinds == ["SXFunction"] * 3
    half = len(ad) // 2
    for a, b in zip(built[:half], ad[:half], strict=True):
        np.testing.assert_array_equal(a, b)
    for a, b in zip(built[half:], ad[half:], strict=True):
        assert np.abs(a - b).max() <= 1e-12 * max(np.abs(b).max(), 1.0)
        assert np.abs(b).max() > 0
    monkeypatch.setattr(model, "STEP_DERIVATIVES", "bad")
    with pytest.raises(ValueError, match="STEP_DERIVATIVES"):
        model.rk4_step(model.dynamics(), 1e-3)
