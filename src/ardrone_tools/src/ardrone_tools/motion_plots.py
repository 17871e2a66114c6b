"""Plots of the motion-model validation (the paper's Table 1, Figure 9 and hover statistics) from
the files `motion_validation` writes: motion_validation.json and fig9_velocity.csv."""
import csv
import json
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

SIGNALS = ("005", "010", "015", "020", "025")


def load(out_dir):
    with open(os.path.join(out_dir, "motion_validation.json")) as fh:
        figures = json.load(fh)
    trace = {"t_s": [], "command": [], "v_reported_mps": [], "v_true_mps": [], "pitch_deg": []}
    with open(os.path.join(out_dir, "fig9_velocity.csv")) as fh:
        for row in csv.DictReader(fh):
            for key in trace:
                trace[key].append(float(row[key]))
    return figures, trace


def plot_table1(figures, path):
    keys = [k for k in SIGNALS if "table1_s%s_v_mps" % k in figures]
    s = [figures["table1_s%s_signal" % k] for k in keys]
    fig, (ax_v, ax_t) = plt.subplots(1, 2, figsize=(10, 4))
    ax_v.errorbar(s, [figures["table1_s%s_paper_v_mps" % k] for k in keys],
                  yerr=[figures["table1_s%s_paper_v_std_mps" % k] for k in keys], fmt="o-", capsize=3,
                  label="AR.Drone (paper)")
    ax_v.errorbar(s, [figures["table1_s%s_v_mps" % k] for k in keys],
                  yerr=[figures["table1_s%s_v_std_mps" % k] for k in keys], fmt="s-", capsize=3,
                  label="simulator")
    ax_v.plot(s, [figures["table1_s%s_v_eq18_mps" % k] for k in keys], "k--", label="eq. 18")
    ax_v.set_xlabel("control signal s")
    ax_v.set_ylabel("mean speed, last 2 s of a 5 s pulse (m/s)")
    ax_v.legend()
    ax_v.grid(True, alpha=0.3)
    ax_t.errorbar(s, [figures["table1_s%s_paper_theta_deg" % k] for k in keys],
                  yerr=[figures["table1_s%s_paper_theta_std_deg" % k] for k in keys], fmt="o-", capsize=3,
                  label="AR.Drone (paper)")
    ax_t.errorbar(s, [figures["table1_s%s_theta_deg" % k] for k in keys],
                  yerr=[figures["table1_s%s_theta_std_deg" % k] for k in keys], fmt="s-", capsize=3,
                  label="simulator")
    ax_t.set_xlabel("control signal s")
    ax_t.set_ylabel("mean pitch (deg)")
    ax_t.legend()
    ax_t.grid(True, alpha=0.3)
    fig.suptitle("Table 1: velocity and pitch at the end of 5 s pulses")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def plot_fig9(trace, path):
    fig, ax = plt.subplots(figsize=(12, 4))
    ax.plot(trace["t_s"], trace["v_reported_mps"], color="tab:red", lw=1, label="simulator, reported velocity")
    ax.plot(trace["t_s"], trace["v_true_mps"], color="tab:gray", lw=1, ls="--", label="simulator, true velocity")
    ax2 = ax.twinx()
    ax2.step(trace["t_s"], trace["command"], where="post", color="tab:blue", lw=1, label="control signal s")
    ax2.set_ylabel("control signal s")
    # Symmetric limits on both axes so that their zeros line up.
    v_max = 1.15 * max(abs(v) for v in trace["v_reported_mps"] + trace["v_true_mps"] + [0.1])
    s_max = 1.15 * max(abs(c) for c in trace["command"] + [0.01])
    ax.set_ylim(-v_max, v_max)
    ax2.set_ylim(-s_max, s_max)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("forward velocity (m/s)")
    ax.grid(True, alpha=0.3)
    lines = ax.get_legend_handles_labels()
    lines2 = ax2.get_legend_handles_labels()
    ax.legend(lines[0] + lines2[0], lines[1] + lines2[1], loc="upper right")
    ax.set_title("Figure 9: velocity response to pulses of 0.1, 1, 2, 3, 5 s at s = 0.15")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def plot_hover(figures, path):
    names = ["velocity mean\nabs (m/s)", "velocity\nvar (m^2/s^2)", "position mean\nabs (m)", "position\nvar (m^2)"]
    paper = [figures["paper_hover_velocity_mean_abs_mps"], figures["paper_hover_velocity_var_m2ps2"],
             figures["paper_hover_position_mean_abs_m"], figures["paper_hover_position_var_m2"]]
    sim = [figures["hover_velocity_mean_abs_mps"], figures["hover_velocity_var_m2ps2"],
           figures["hover_position_mean_abs_m"], figures["hover_position_var_m2"]]
    fig, ax = plt.subplots(figsize=(8, 4))
    x = range(len(names))
    ax.bar([i - 0.2 for i in x], paper, width=0.4, label="AR.Drone (paper)")
    ax.bar([i + 0.2 for i in x], sim, width=0.4, label="simulator")
    ax.set_xticks(list(x))
    ax.set_xticklabels(names)
    ax.set_yscale("log")
    ax.legend()
    ax.set_title("Hover statistics (section 4.1.1): %d x 35 s" % figures["hover_runs"])
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def plot_all(out_dir):
    """Writes table1.png, fig9_velocity.png and hover.png into out_dir; returns their paths."""
    figures, trace = load(out_dir)
    paths = [os.path.join(out_dir, n) for n in ("table1.png", "fig9_velocity.png", "hover.png")]
    plot_table1(figures, paths[0])
    plot_fig9(trace, paths[1])
    plot_hover(figures, paths[2])
    return paths
