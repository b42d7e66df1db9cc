"""The paper's figures drawn from run records (Fig. 3, 5 and 6)."""

from __future__ import annotations

import io

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from ..base.runtime import write_atomic  # noqa: E402
from ..control.tasks import Task, tau_from_p  # noqa: E402

plt.rcParams.update({"figure.dpi": 110, "savefig.dpi": 150, "font.size": 9,
                     "axes.grid": True, "grid.alpha": 0.3})


def save_figure(fig: plt.Figure, *paths: str) -> None:
    """Save ``fig`` to each path (format from the suffix), atomically, and close it."""
    for path in paths:
        buf = io.BytesIO()
        fig.savefig(buf, format=str(path).rsplit(".", 1)[-1], bbox_inches="tight",
                    metadata={"CreationDate": None} if str(path).endswith(".pdf") else {})
        write_atomic(path, buf.getvalue())
    plt.close(fig)


def _constraint_markers(ax, task: Task, n: int, **kw) -> None:
    i_left, i_right = task.constraint_indices(n)
    ax.plot([i_left + 1, i_right + 1], [task.x_min * 1e3] * 2, "v", ms=7, **kw)


def input_parametrization(record: dict) -> plt.Figure:
    """Fig. 3: tau(p) by linear interpolation over the breakpoints (Eq. 9-10)."""
    task = Task(record["x_min"], record["k_left"], record["k_right"])
    n = record["N"]
    p = np.asarray(record["p"][-1])
    tau = tau_from_p(p, task, n)
    k = np.arange(1, n + 1)
    knots = task.breakpoints(n)
    fig, ax = plt.subplots(figsize=(6, 3))
    ax.plot(k, tau, color="C0", label=r"$\tau$ = interpolation of $[p_1, p_2, p_3, p_4, 0]$")
    ax.plot(knots, np.append(p, 0.0), "o", color="C3", label="breakpoints")
    names = [r"$p_1$", r"$p_2$", r"$p_3$", r"$p_4$", "0"]
    offsets = [(6, 4), (6, -12), (6, 4), (-22, -4), (-12, 6)]
    for x, y, name, off in zip(knots, np.append(p, 0.0), names, offsets, strict=True):
        ax.annotate(name, (x, y), textcoords="offset points", xytext=off)
    xlab = ["1", r"$k_{left}$", r"$N-k_{right}$", r"$N-1, N$"]
    values = ["1", knots[1], knots[2], f"{n - 1}, {n}"]
    ticks = [f"{lab}\n({v})" for lab, v in zip(xlab, values, strict=True)]
    ax.set_xticks(knots[[0, 1, 2, 4]], ticks)
    ax.set_xlabel("sample k")
    ax.set_ylabel(r"feedforward torque $\tau$ [N m]")
    ax.set_title(f"Input parametrization, task x_min = {task.x_min}, k_left = {task.k_left}, "
                 f"k_right = {task.k_right} (system {record['system']}, last ILC iteration)")
    ax.legend(loc="lower left")
    return fig


def tasks_figure(tasks: list[Task], n: int, record: dict | None = None) -> plt.Figure:
    """Fig. 5: the tasks' x_min, k_left and k_right, over a slider displacement for context."""
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(9, 3.4), gridspec_kw={"width_ratios": [3, 2]})
    levels = sorted({t.x_min for t in tasks})
    colors = {x: f"C{i}" for i, x in enumerate(levels)}
    if record is not None and record["n_iterations"]:
        ax1.plot(np.arange(1, n + 1), np.asarray(record["x_slider"][-1]) * 1e3, color="0.5",
                 label=f"x_slider, system {record['system']} task {record['task']:02d} (converged)")
    for t in tasks:
        _constraint_markers(ax1, t, n, color=colors[t.x_min], alpha=0.7)
    for x in levels:
        ax1.plot([], [], "v", color=colors[x], label=f"x_min = {x * 1e3:.1f} mm")
    ax1.set_xlabel("sample k")
    ax1.set_ylabel("slider position [mm]")
    ax1.set_title(r"Constraints $x_{slider}(k) \geq x_{min}$ at $k_{left}$ and $N - k_{right}$")
    ax1.legend(loc="lower center", fontsize=7)
    handles = []
    for j, x in enumerate(reversed(levels)):
        pts = np.array([(t.k_left, t.k_right) for t in tasks if t.x_min == x])
        ax2.scatter(pts[:, 0], pts[:, 1], s=60 * (len(levels) - j) ** 2, facecolors="none",
                    edgecolors=colors[x], linewidths=1.5)
        # Legend markers of one size that fits the legend box (the rings' sizes do not).
        handles.append(plt.Line2D([], [], ls="", marker="o", ms=7, mfc="none", mew=1.5,
                                  mec=colors[x], label=f"x_min = {x * 1e3:.1f} mm"))
    ax2.set_xlabel(r"$k_{left}$")
    ax2.set_ylabel(r"$k_{right}$")
    ax2.set_title(f"{len(tasks)} tasks: (k_left, k_right) for each x_min")
    ax2.margins(0.15)
    ax2.legend(handles=handles, fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1.0),
               title="ring size: x_min", title_fontsize=7)
    fig.tight_layout()
    return fig


def benchmark_ilc(record: dict) -> plt.Figure:
    """Fig. 6: motor torque, slider displacement and cost J over the ILC iterations."""
    n = record["N"]
    task = Task(record["x_min"], record["k_left"], record["k_right"])
    k = np.arange(1, n + 1)
    its = record["n_iterations"]
    cmap = plt.get_cmap("viridis")
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.4))
    for i in range(its):
        c = cmap(i / max(its - 1, 1))
        ends = i in (0, its - 1)
        axes[0].plot(k, record["tau"][i], color=c, lw=1.2 if ends else 0.7)
        axes[1].plot(k, np.asarray(record["x_slider"][i]) * 1e3, color=c,
                     lw=1.2 if ends else 0.7, label=f"{i + 1}" if ends else None)
    _constraint_markers(axes[1], task, n, color="C3", label="constraints")
    axes[0].set_xlabel("sample k")
    axes[0].set_ylabel(r"motor torque $\tau$ [N m]")
    axes[0].set_title("Torque (feedforward + PID) per iteration")
    axes[1].set_xlabel("sample k")
    axes[1].set_ylabel(r"$x_{slider}$ [mm]")
    axes[1].set_title("Slider displacement per iteration")
    axes[1].legend(title="iteration", fontsize=7)
    inset = axes[1].inset_axes([0.36, 0.08, 0.3, 0.35])
    lo, hi = task.constraint_indices(n)
    for i in range(its):
        inset.plot(k, np.asarray(record["x_slider"][i]) * 1e3,
                   color=cmap(i / max(its - 1, 1)), lw=0.8)
    inset.plot([lo + 1], [task.x_min * 1e3], "v", color="C3")
    inset.set_xlim(lo - 6, lo + 8)
    inset.set_ylim(task.x_min * 1e3 - 5, task.x_min * 1e3 + 3)
    inset.tick_params(labelsize=6)
    it_axis = np.arange(1, its + 1)
    axes[2].plot(it_axis, record["J"], "o-", label=r"$\mathcal{J}$")
    axes[2].plot(it_axis, record["E"], "s--", ms=3, label="E")
    conv = record["iterations_to_converge"]
    if conv is not None:
        axes[2].axvline(conv, color="C2", ls=":", label=f"converged at {conv}")
    axes[2].set_xlabel("iteration")
    axes[2].set_ylabel("cost")
    axes[2].set_title(r"$\mathcal{J} = E + \gamma \sum \nu$")
    axes[2].legend(fontsize=7)
    fig.suptitle(f"Benchmark ILC, system {record['system']}, task {record['task']:02d} "
                 f"(x_min = {task.x_min}, k_left = {task.k_left}, k_right = {task.k_right})")
    fig.tight_layout()
    return fig


def loss_curves(curves, metrics: dict) -> plt.Figure:
    """Training and held-out loss of the network per epoch (held-out: a tenth of the sim set)."""
    fig, ax = plt.subplots(figsize=(6, 3.4))
    ax.semilogy(curves["epoch"], curves["train_loss"],
                label="training (simulated + real, weighted)")
    ax.semilogy(curves["epoch"], curves["holdout_loss"], label="held-out simulated")
    ax.axhline(metrics["holdout_loss_burner_shuffled"], color="C3", ls=":",
               label="held-out, burner runs shuffled")
    ax.set_xlabel("epoch")
    ax.set_ylabel("MSE(p) + MSE(theta_ref), standardized")
    ax.set_title(f"Network training: {metrics['simulated_train']} simulated + "
                 f"{metrics['real_train']} real pairs")
    ax.legend(fontsize=7)
    return fig


def _box(ax, x, y, text, color="#dde8f5"):
    """A block centred at (x, y) that grows with its text, so no label leaves its block."""
    return ax.text(x, y, text, ha="center", va="center", fontsize=7.5, multialignment="center",
                   bbox={"boxstyle": "square,pad=0.5", "facecolor": color, "edgecolor": "k"})


def _arrow(ax, a, b, label=None):
    """An arrow from block ``a`` to block ``b``, clipped at both blocks' edges."""
    (xa, ya), (xb, yb) = a.get_position(), b.get_position()
    ax.annotate("", xy=(xb, yb), xytext=(xa, ya),
                arrowprops={"arrowstyle": "->", "lw": 1, "shrinkA": 0, "shrinkB": 0,
                            "patchA": a.get_bbox_patch(), "patchB": b.get_bbox_patch()})
    if label:
        ax.text((xa + xb) / 2, (ya + yb) / 2 + 0.14, label, ha="center", fontsize=7,
                color="0.3")


def network_architecture(state_dict: dict) -> plt.Figure:
    """Fig. 7: the two-legged network, every width read from the saved weights."""
    def shape(name):
        return tuple(state_dict[f"{name}.weight"].shape)  # (out, in)

    b1, b2 = shape("burner_leg.0"), shape("burner_leg.2")
    t1, ph = shape("trunk.0"), shape("p_head")
    h1, h2 = shape("theta_head.0"), shape("theta_head.2")
    n_task = t1[1] - b2[0]
    fig, ax = plt.subplots(figsize=(10, 3.6))
    ax.set_xlim(-0.5, 12.4)
    ax.set_ylim(-0.3, 3.3)
    ax.axis("off")
    burner = _box(ax, 0.5, 2.5, f"burner run\nx_slider ({b1[1]})", "#f5e6c8")
    leg1 = _box(ax, 2.7, 2.5, f"linear + sigmoid\n{b1[0]}")
    leg2 = _box(ax, 4.9, 2.5, f"linear + sigmoid\n{b2[0]}")
    task = _box(ax, 0.5, 0.8, f"task ({n_task})\nx_min,\nk_left, k_right", "#f5e6c8")
    cat = _box(ax, 6.4, 1.65, f"concatenate\n{t1[1]}", "#eeeeee")
    trunk = _box(ax, 8.3, 1.65, f"linear + sigmoid\n{t1[0]}")
    p_out = _box(ax, 10.6, 2.7, f"p ({ph[0]})\nlinear", "#d5f0d5")
    neck = _box(ax, 9.2, 0.45, f"linear + sigmoid\n{h1[0]} (bottleneck)")
    theta = _box(ax, 11.5, 0.45, f"theta_ref ({h2[0]})\nlinear", "#d5f0d5")
    fig.canvas.draw()  # the blocks' sizes are known once their text is laid out
    _arrow(ax, burner, leg1, f"/{b1[1]}")
    _arrow(ax, leg1, leg2, f"/{b1[0]}")
    _arrow(ax, leg2, cat, f"/{b2[0]}")
    _arrow(ax, task, cat, f"/{n_task}")
    _arrow(ax, cat, trunk, f"/{t1[1]}")
    _arrow(ax, trunk, p_out, f"/{t1[0]}")
    _arrow(ax, trunk, neck, f"/{t1[0]}")
    _arrow(ax, neck, theta, f"/{h1[0]}")
    n_weights = sum(int(np.prod(v.shape)) for v in state_dict.values())
    ax.set_title(f"Burner-run network (read from its saved weights): two legs, {n_weights} "
                 "weights", fontsize=9)
    return fig


def hotstart_comparison(runs: dict[str, dict]) -> plt.Figure:
    """Fig. 8: first-iteration torque and slider displacement, J over the iterations."""
    first = next(iter(runs.values()))
    n = first["N"]
    task = Task(first["x_min"], first["k_left"], first["k_right"])
    k = np.arange(1, n + 1)
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.4))
    for i, (name, rec) in enumerate(runs.items()):
        c, ls = (f"C{i}", "-") if name != "oracle" else ("0.45", "--")
        if name == "oracle":
            name = "oracle (ceiling: uses the answer)"
        conv = rec["iterations_to_converge"]
        label = f"{name} (converged at {conv})" if conv else f"{name} (not converged)"
        axes[0].plot(k, rec["tau"][0], color=c, ls=ls, label=name)
        axes[1].plot(k, np.asarray(rec["x_slider"][0]) * 1e3, color=c, ls=ls, label=name)
        axes[2].plot(np.arange(1, rec["n_iterations"] + 1), rec["J"], "o", color=c, ls=ls, ms=4,
                     label=label)
    _constraint_markers(axes[1], task, n, color="C3", label="constraints")
    axes[0].set_xlabel("sample k")
    axes[0].set_ylabel(r"$\tau_1$ [N m]")
    axes[0].set_title("Torque, first iteration")
    axes[1].set_xlabel("sample k")
    axes[1].set_ylabel(r"$x_{slider,1}$ [mm]")
    axes[1].set_title("Slider displacement, first iteration")
    axes[2].set_xlabel("iteration")
    axes[2].set_ylabel(r"$\mathcal{J}$")
    axes[2].set_title("Cost over the iterations")
    for ax in axes:
        ax.legend(fontsize=7)
    fig.suptitle(f"Benchmark and hot starts, system {first['system']}, task {first['task']:02d} "
                 f"(x_min = {task.x_min}, k_left = {task.k_left}, k_right = {task.k_right})")
    fig.tight_layout()
    return fig


def learning_curve(table) -> plt.Figure:
    """Held-out loss of the network against the number of simulated training samples."""
    fig, ax = plt.subplots(figsize=(5, 3.2))
    ax.loglog(table["simulated_train"], table["holdout_loss"], "o-", label="held-out simulated")
    ax.loglog(table["simulated_train"], table["real_train_loss"], "s--",
              label="real training pairs")
    ax.set_xlabel("simulated training samples")
    ax.set_ylabel("loss after training")
    ax.set_title("Learning curve of the burner-run network")
    ax.legend(fontsize=7)
    return fig


METHOD_NAMES = {"direct": "direct", "burner": "burner-run", "copy": "copy (baseline)",
                "mean": "mean (baseline)", "oracle": "oracle (reference)",
                "transfer": "transfer (baseline)", "drive_model": "drive model (baseline)",
                "true_model": "true model (reference)"}
FIDELITY_LABELS = {"consistent_sim_only": "consistent, simulated set only"}


def method_label(method: str, fidelity: str = "") -> str:
    """A method's name in figures, with the simulator fidelity of a burner-run variant."""
    base = METHOD_NAMES.get(method, METHOD_NAMES.get(method.split("_")[0], method))
    if method.startswith("burner") and fidelity:
        return f"{base}, {FIDELITY_LABELS.get(fidelity, fidelity)}"
    return base


def table1_intervals(rows, summary, unit: str = "split", level: float = 0.95) -> plt.Figure:
    """Each Table I cell over the splits (or fleets): the values of each, the mean and its
    interval at ``level``, and the paper's value."""
    from .evidence import level_label

    metrics = [("iterations_saved", "iterations saved [%]"),
               ("initial_motion", "initial-motion improvement [%]")]
    from .table1 import shown_systems

    systems = shown_systems(list(summary["system"].unique()))
    keys = summary[["method", "fidelity"]].drop_duplicates().values.tolist()
    fig, axes = plt.subplots(len(metrics), 1, figsize=(max(7, 1.1 * len(keys) * len(systems) / 3),
                                                       7), squeeze=False)
    width = 0.8 / len(systems)
    for ax, (metric, ylabel) in zip(axes[:, 0], metrics, strict=True):
        for j, s in enumerate(systems):
            for i, (method, fidelity) in enumerate(keys):
                x = i + (j - (len(systems) - 1) / 2) * width
                cell = rows[(rows.method == method) & (rows.fidelity == fidelity)
                            & (rows.metric == metric) & (rows.system == s)]
                row = summary[(summary.method == method) & (summary.fidelity == fidelity)
                              & (summary.metric == metric) & (summary.system == s)]
                if row.empty:
                    continue
                r = row.iloc[0]
                ax.scatter(np.full(len(cell), x), cell["value"], s=6, color=f"C{j}", alpha=0.5,
                           label=(f"system {s}" if s.isdigit() else s) if i == 0 else None)
                if np.isfinite(r["ci_low"]):
                    ax.errorbar(x, r["mean"], yerr=[[r["mean"] - r["ci_low"]],
                                                    [r["ci_high"] - r["mean"]]],
                                fmt="o", color=f"C{j}", ms=4, capsize=2)
                if np.isfinite(r["paper"]):
                    ax.plot(x, r["paper"], "k*", ms=7,
                            label="paper" if (i, j) == (0, 0) else None)
        ax.axhline(0, color="0.3", lw=0.8)
        ax.set_xticks(range(len(keys)))
        ax.set_xticklabels([method_label(m, f) for m, f in keys], rotation=20, ha="right",
                           fontsize=7)
        ax.set_ylabel(ylabel)
        ax.legend(fontsize=7, ncol=len(systems) + 1, loc="lower left")
    star = ", the paper's value (star)" if summary["paper"].notna().any() else ""
    axes[0, 0].set_title(f"Table I over {unit}s: {unit} values (dots), mean and Student-t "
                         f"{level_label(level)} interval (bars){star}")
    fig.tight_layout()
    return fig


def precision_curve(table) -> plt.Figure:
    """Iterations saved against initial-motion improvement (pooled): the segment of starts
    between benchmark and converged, and every method of Table I."""
    fig, ax = plt.subplots(figsize=(6.4, 4.6))
    seg = table[table["kind"] == "segment"].sort_values("lam")
    ax.plot(seg["initial_motion"], seg["iterations_saved"], "o-", color="0.4",
            label="segment (1 - lam) converged + lam benchmark")
    for _, r in seg.iterrows():
        ax.annotate(f"{r['lam']:g}", (r["initial_motion"], r["iterations_saved"]), fontsize=7,
                    xytext=(3, 3), textcoords="offset points")
    methods = table[table["kind"] == "method"]
    for i, (_, r) in enumerate(methods.iterrows()):
        ax.plot(r["initial_motion"], r["iterations_saved"], "s", color=f"C{i}",
                label=method_label(r["method"], r["fidelity"]))
    ax.axhline(0, color="0.3", lw=0.8)
    ax.axvline(0, color="0.3", lw=0.8)
    ax.set_xlabel("initial-motion improvement [%] (pooled)")
    ax.set_ylabel("iterations saved [%] (pooled)")
    ax.set_title("How precise must a hot start be? (default split, validation pairs)")
    ax.legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    return fig


def training_fraction(table, level: float = 0.95) -> plt.Figure:
    """Table I's average (and system-1-alone) values against the training fraction, with the
    intervals at ``level`` over the splits."""
    from .evidence import level_label

    metrics = [("iterations_saved", "iterations saved [%]"),
               ("initial_motion", "initial-motion improvement [%]")]
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.8))
    for ax, (metric, ylabel) in zip(axes, metrics, strict=True):
        block = table[table["metric"] == metric]
        for i, ((method, scope), b) in enumerate(block.groupby(["method", "scope"], sort=False)):
            b = b.sort_values("fraction")
            ls = "-" if scope == "validation pairs (average)" else "--"
            ax.errorbar(100 * b["fraction"], b["mean"],
                        yerr=[b["mean"] - b["ci_low"], b["ci_high"] - b["mean"]],
                        color=f"C{i // 2}", ls=ls, marker="o", ms=4, capsize=2,
                        label=f"{method_label(method)}: {scope}")
        ax.axhline(0, color="0.3", lw=0.8)
        ax.set_xlabel("training pairs [% of all pairs]")
        ax.set_ylabel(ylabel)
        ax.legend(fontsize=6.5)
    fig.suptitle(f"How much training data? Mean over splits and Student-t {level_label(level)} "
                 "interval")
    fig.tight_layout()
    return fig


def prior_shift(table, level: float = 0.95) -> plt.Figure:
    """Iterations saved and initial motion (pooled) of the consistent network and of the
    drive_model start for each drive prior, with the default's interval (at ``level``) over the
    splits."""
    from .evidence import level_label

    metrics = [("iterations_saved", "iterations saved [%]"),
               ("initial_motion", "initial-motion improvement [%]")]
    settings = list(dict.fromkeys(table["setting"]))
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.2))
    for ax, (metric, ylabel) in zip(axes, metrics, strict=True):
        for k, (start, marker) in enumerate((("network", "o"), ("drive_model", "s"))):
            block = table[(table.metric == metric) & (table.start == start)].set_index("setting")
            x = np.arange(len(settings)) + (k - 0.5) * 0.2
            ax.plot(x, block.loc[settings, "value_pooled"], marker, color=f"C{k}",
                    label="consistent network" if start == "network" else "drive_model start")
            default = block[block["default"]].iloc[0]
            ax.axhspan(default["splits_ci_low_pooled"], default["splits_ci_high_pooled"],
                       color=f"C{k}", alpha=0.15,
                       label=f"default, {level_label(level)} interval over splits ({start})")
        ax.axhline(0, color="0.3", lw=0.8)
        ax.set_xticks(range(len(settings)))
        ax.set_xticklabels(settings, rotation=20, ha="right", fontsize=8)
        ax.set_ylabel(ylabel)
    axes[0].legend(fontsize=7, loc="lower left")
    fig.suptitle("Priors that can be wrong: each drive prior of the consistent simulator "
                 "(pooled, default split)", fontsize=10)
    fig.tight_layout()
    return fig
