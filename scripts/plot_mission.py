#!/usr/bin/env python3
"""Plots the reference mission recorded by mission-runner (out/mission.csv).

Writes PNG figures to the output directory:
  fig5_longitudinal.png  Fig. 5 Longitudinal motion parameters
  fig6_lateral.png       Fig. 6 Lateral motion parameters
  fig7_roll.png          Fig. 7 Roll motion parameters
  flight_data.png        altitude, speed and dynamic pressure against time

Figures 5-7 cover the powered flight (lift-off to the end of mission, phase 8, plus a
short margin; --t-max overrides): after the cut-off only the roll is controlled and the
start-frame Euler angles of the tumbling vehicle are of no interest. The flight-data
figure covers the whole record (including the coast after the cut-off).

The desired angles of the CSV are those of the active angle set (column angle_set):
start-frame angles (1) in the ascent, geographic angles (2) in the injection. Each is
plotted against the measured angle of its own set.

Usage: plot_mission.py [--csv out/mission.csv] [--out out] [--t-max SECONDS]
Dependencies: matplotlib, numpy (pyproject.toml, extra plot; ./fly-mission runs it in .venv).
"""

import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

END_OF_MISSION = 8
PHASE_NAMES = {
    1: "vertical",
    2: "pitch-over",
    3: "constant pitch",
    4: "gravity turn",
    5: "coast",
    6: "a raise",
    7: "circularisation",
    8: "end",
}


def read_csv(path):
    data = np.genfromtxt(path, delimiter=",", names=True)
    if data.size == 0 or data.ndim == 0:
        sys.exit(f"plot_mission: {path} has no samples")
    return data


def masked(values, mask):
    out = np.array(values, dtype=float)
    out[~mask] = np.nan
    return out


def phase_lines(ax, d):
    """Light vertical lines at the guidance phase changes."""
    t, ph = d["time_s"], d["phase"]
    for i in np.nonzero(np.diff(ph) != 0)[0]:
        ax.axvline(t[i + 1], color="0.85", lw=0.8, zorder=0)


def finish(fig, axes, d, t_max, path, title):
    for ax in axes:
        ax.grid(True, lw=0.4, alpha=0.6)
        ax.set_xlim(d["time_s"][0], t_max)
        phase_lines(ax, d)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(loc="best", fontsize=7)
    axes[-1].set_xlabel("time t [s]")
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    print(f"wrote {path}")


def phase_panel(ax, d):
    ax.step(d["time_s"], d["phase"], where="post", color="k", lw=1.0)
    ax.set_ylabel("guidance phase")
    ax.set_yticks(range(1, 9))
    ax.set_yticklabels([f"{k} {PHASE_NAMES[k]}" for k in range(1, 9)], fontsize=7)
    ax.set_ylim(0.5, 8.5)


def angle_panel(ax, w, angle, sym):
    """An attitude angle (`pitch` or `yaw`) in both angle sets with its desired value, each
    desired curve shown only while the command law uses its set (start frame in the ascent,
    geographic in the injection)."""
    start = w["angle_set"] == 1
    geo = w["angle_set"] == 2
    desired = w[f"{angle}_desired_deg"]
    ax.plot(w["time_s"], w[f"{angle}_deg"], lw=0.9, label=f"{angle} ${sym}$ (start frame)")
    ax.plot(w["time_s"], masked(desired, start), "--", lw=0.9, label=f"desired {angle} ${sym}_d$ (start frame, ascent)")
    ax.plot(w["time_s"], w[f"geographic_{angle}_deg"], lw=0.7, alpha=0.8, label=f"geographic {angle} ${sym}_g$")
    ax.plot(
        w["time_s"], masked(desired, geo), "--", lw=0.9, label=f"desired {angle} ${sym}_{{gd}}$ (geographic, injection)"
    )
    ax.set_ylabel(f"{angle} [deg]")


def fig5(w, t_max, path):
    fig, ax = plt.subplots(5, 1, figsize=(9, 12), sharex=True)
    ax[0].plot(w["time_s"], w["delta_n_deg"], lw=0.8)
    ax[0].set_ylabel("pitch thrust deflection\n$\\delta_n$ [deg]")
    ax[1].plot(w["time_s"], w["climb_angle_deg"], lw=0.8)
    ax[1].set_ylabel("climb angle $\\gamma$ [deg]")
    angle_panel(ax[2], w, "pitch", "\\theta")
    ax[3].plot(w["time_s"], w["alpha_deg"], lw=0.8)
    ax[3].set_ylabel("incidence $\\alpha$ [deg]")
    phase_panel(ax[4], w)
    finish(fig, ax, w, t_max, path, "Fig. 5 Longitudinal motion parameters")


def fig6(w, t_max, path):
    fig, ax = plt.subplots(6, 1, figsize=(9, 14), sharex=True)
    ax[0].plot(w["time_s"], w["delta_m_deg"], lw=0.8)
    ax[0].set_ylabel("yaw thrust deflection\n$\\delta_m$ [deg]")
    angle_panel(ax[1], w, "yaw", "\\psi")
    ax[2].plot(w["time_s"], w["beta_deg"], lw=0.8)
    ax[2].set_ylabel("sideslip $\\beta$ [deg]")
    ax[3].plot(w["time_s"], w["track_angle_deg"], lw=0.8)
    ax[3].set_ylabel("track angle $\\chi$ [deg]")
    ax[4].plot(w["time_s"], w["inclination_deg"], lw=0.8)
    ax[4].set_ylabel("inclination $i$ [deg]")
    phase_panel(ax[5], w)
    finish(fig, ax, w, t_max, path, "Fig. 6 Lateral motion parameters")


def fig7(w, t_max, path):
    fig, ax = plt.subplots(4, 1, figsize=(9, 10), sharex=True)
    ax[0].plot(w["time_s"], w["roll_rate_deg_s"], lw=0.8)
    ax[0].set_ylabel("roll rate $p$ [deg/s]")
    ax[1].plot(w["time_s"], w["roll_deg"], lw=0.8, label="roll $\\varphi$ (start frame)")
    ax[1].plot(w["time_s"], w["geographic_roll_deg"], lw=0.7, alpha=0.8, label="geographic roll $\\varphi_g$")
    ax[1].set_ylabel("roll [deg]")
    ax[2].plot(w["time_s"], w["delta_l"], lw=0.8)
    ax[2].set_ylabel("roll RCS deflection\n$\\delta_l$ [-]")
    phase_panel(ax[3], w)
    finish(fig, ax, w, t_max, path, "Fig. 7 Roll motion parameters")


def flight_data(d, t_powered, path):
    fig, ax = plt.subplots(3, 1, figsize=(9, 10))
    t = d["time_s"]
    ax[0].plot(t, d["altitude_m"] / 1e3, lw=0.9)
    ax[0].set_ylabel("altitude h [km]")
    ax[1].plot(t, d["speed_m_s"], lw=0.9)
    ax[1].set_ylabel("Earth-relative speed V [m/s]")
    w = t <= t_powered
    ax[2].plot(t[w], d["dynamic_pressure_pa"][w] / 1e3, lw=0.9)
    ax[2].set_ylabel("dynamic pressure q [kPa]")
    ax[2].set_xlim(t[0], t_powered)
    for a in ax[:2]:
        a.set_xlim(t[0], t[-1])
    for a in ax:
        a.grid(True, lw=0.4, alpha=0.6)
        a.set_xlabel("time t [s]")
        phase_lines(a, d)
    ax[2].set_title("powered flight", fontsize=9)
    fig.suptitle("Altitude, speed and dynamic pressure")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    print(f"wrote {path}")


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--csv", default=os.path.join("out", "mission.csv"))
    p.add_argument("--out", default="out")
    p.add_argument("--t-max", type=float, default=None, help="end of the time axis of figures 5-7 [s]")
    a = p.parse_args(argv)
    d = read_csv(a.csv)
    t = d["time_s"]
    end = np.nonzero(d["phase"] == END_OF_MISSION)[0]
    if a.t_max is not None:
        t_max = a.t_max
    elif end.size:
        t_max = min(t[end[0]] + 20.0, t[-1])
    else:
        t_max = t[-1]
    w = d[t <= t_max]
    os.makedirs(a.out, exist_ok=True)
    fig5(w, t_max, os.path.join(a.out, "fig5_longitudinal.png"))
    fig6(w, t_max, os.path.join(a.out, "fig6_lateral.png"))
    fig7(w, t_max, os.path.join(a.out, "fig7_roll.png"))
    flight_data(d, t_max, os.path.join(a.out, "flight_data.png"))


if __name__ == "__main__":
    main()
