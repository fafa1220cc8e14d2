"""Plan the paper's Table I mission and draw its rotor thrusts against their bounds, and the
path, with matplotlib.

    python python/examples/plot_plan.py                   # writes table_i_plan.png
    python python/examples/plot_plan.py --degrees 3/7 --out plan37.png
"""

import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import quadplan  # noqa: E402


def figure(plan):
    """The figure: thrusts (23) with their bounds (47), x/y/z over time, the path."""
    t = np.linspace(0.0, plan.tf, 1001)
    s = plan.sample(t)
    fig = plt.figure(figsize=(12, 4.5))
    ax = fig.add_subplot(1, 3, 1)
    for i in range(4):
        (line,) = ax.plot(t, s[f"thrust{i + 1}"], label=f"rotor {i + 1}")
        ax.axhline(plan.thrust_upper[i], color=line.get_color(), ls="--", lw=0.8)
        ax.plot(plan.t_thrust_max[i], plan.thrust_max[i], "o", color=line.get_color(), ms=4)
    ax.axhline(plan.thrust_lower[0], color="k", ls="--", lw=0.8, label="bounds (47), dashed")
    b = plan.binding
    ax.set_title(f"thrusts, t_f = {plan.tf:.4f} s (binding: rotor {b['rotor']} {b['side']})")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("normalised thrust (23)")
    ax.legend(fontsize=8)

    ax = fig.add_subplot(1, 3, 2)
    for name in ("x", "y", "z"):
        ax.plot(t, s[name], label=name)
    ax.set_title("flat outputs")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("m")
    ax.legend(fontsize=8)

    ax = fig.add_subplot(1, 3, 3, projection="3d")
    ax.plot(s["x"], s["y"], s["z"])
    ax.set_title("path")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_zlabel("z (m)")
    fig.tight_layout()
    return fig


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--degrees", default="5/9", choices=["5/9", "3/7"])
    ap.add_argument("--out", default="table_i_plan.png")
    args = ap.parse_args(argv)
    plan = quadplan.plan(quadplan.Mission.table_i(args.degrees))
    figure(plan).savefig(args.out, dpi=110)
    print(f"t_f = {plan.tf:.4f} s, wrote {args.out}")


if __name__ == "__main__":
    main()
