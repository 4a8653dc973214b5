"""The rotating-drum part of a regime in render_report.py: a table of each member's dynamic angle of
repose and flowing-layer depth, and the profiles of mu, Pe, M and the velocity along the surface
across the flowing layer (summary.json 'drum.profile' of each member, copied into report_data.json
as members[].drum_profile). Nulls become NaN and are left out of the lines.
"""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import report_plots as rp  # noqa: E402
from report_html import Table, absent, num, text  # noqa: E402

PANELS = (("mu", "mu"), ("pe", "Pe"), ("m", "M = d |grad T| / T"), ("velocity_along", "velocity along the surface"))


def has_drum(g):
    return any("angle_of_repose_deg" in m for m in g.get("members") or [])


def profiles(g, path):
    """Four panels against depth below the surface, one line per member; closed cells filled."""
    members = [m for m in g.get("members") or [] if m.get("drum_profile")]
    if not members:
        return None
    fig, axes = plt.subplots(1, 4, figsize=(12, 3.6), sharey=True)
    for i, m in enumerate(members):
        prof = m["drum_profile"]
        depth = rp.arr([p.get("depth") for p in prof])
        closed = np.array([bool(p.get("closed")) for p in prof])
        for ax, (key, _) in zip(axes, PANELS):
            y = rp.arr([p.get(key) for p in prof])
            c = rp.member_colour(i)
            ax.plot(y, depth, "-", color=c, lw=1, label=str(m.get("name")))
            ax.plot(y[closed], depth[closed], "o", color=c, ms=3)
            ax.plot(y[~closed], depth[~closed], "o", mfc="none", color=c, ms=3)
    for ax, (key, label) in zip(axes, PANELS):
        ax.set_xlabel(label)
        if key == "pe":
            ax.axvline(0.49, color="k", ls="--", lw=0.8)
        if key == "m":
            ax.axvline(0.7, color="k", ls="--", lw=0.8)
        if key == "velocity_along":
            ax.axvline(0.0, color="k", lw=0.8)
    axes[0].set_ylabel("depth below the surface [d]")
    axes[0].invert_yaxis()
    axes[0].legend(loc="lower left")
    fig.suptitle("Profiles across the flowing layer (normal to the surface through the axis)")
    fig.tight_layout()
    return rp.save(fig, path)


def drum_section(r, g, name):
    """Table and profile figure of a regime whose members are drums."""
    if not has_drum(g):
        return
    rows = []
    for m in g.get("members") or []:
        rows.append([text(m.get("name")),
                     num(m.get("fluid_viscosity")) if "fluid_viscosity" in m else absent("not written"),
                     num(m.get("angle_of_repose_deg")), num(m.get("flowing_layer_depth")), num(m.get("c_mu"))])
    r.table(Table(f"drum-{name}", f"{name}: dynamic angle of repose and flowing layer",
                  ["member", "eta_f", "angle of repose [deg]", "flowing layer [d]", "c_mu"], rows))
    r.figure(profiles(g, r.plot(f"{name}_drum_profiles")), f"{name}: profiles across the flowing layer",
             "mu, Pe, M and the velocity along the surface against depth, on the normal to the surface through "
             "the drum axis; filled: closed cells (Pe ≥ 0.49 or M ≥ 0.7, dashed); the layer ends where the "
             "velocity changes sign, below it the bed turns with the drum.")
