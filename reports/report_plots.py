"""Figures for render_report.py (matplotlib, Agg backend). Each function writes one PNG and returns
its path, or None when there is nothing to draw. Nulls in the data arrive as None and become NaN;
points that are not finite (or not positive on a log axis) are left out of a plot, never invented.
"""
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Patch, Rectangle  # noqa: E402

plt.rcParams.update({
    "font.size": 9, "axes.titlesize": 10, "axes.labelsize": 9, "legend.fontsize": 7.5,
    "legend.framealpha": 0.85, "axes.grid": True, "grid.alpha": 0.3, "savefig.dpi": 110,
})
PAPER_MU_S = {2: (0.277, "Trulsson 2012"), 3: (0.382, "Chialvo & Sundaresan 2013")}
STATUS_COLOURS = {"stable": "#2ca02c", "inaccurate": "#ff7f0e", "unstable": "#d62728"}
FIELDS = ("mu", "Pe", "M", "I", "K", "phi", "Pxx_over_Pzz")


def arr(values, n=None):
    """A list with None for null -> float array with NaN (padded or cut to n)."""
    out = np.array([np.nan if v is None else float(v) for v in (values or [])], dtype=float)
    if n is not None:
        out = np.concatenate([out[:n], np.full(max(0, n - out.size), np.nan)])
    return out


def fnum(v):
    """A finite float, or None."""
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        return None
    return float(v) if math.isfinite(v) else None


def member_colour(i):
    cmap = plt.get_cmap("tab10" if i < 10 else "tab20")
    return cmap(i % cmap.N)


def save(fig, path):
    fig.savefig(path, metadata={"Software": None})
    plt.close(fig)
    return path


class Points:
    """The `points` block of a regime as arrays of equal length."""

    def __init__(self, regime):
        p = regime.get("points") or {}
        self.n = len(p.get("mu") or [])
        self.member = arr(p.get("member"), self.n)
        closed = arr(p.get("closed"), self.n)
        self.closed = np.nan_to_num(closed) > 0.5
        for key in FIELDS:
            setattr(self, key, arr(p.get(key), self.n))


def ok(x, log):
    good = np.isfinite(x)
    return good & (x > 0) if log else good


def scatter_members(ax, pts, x, y, names, logx=False, logy=False, closed_only=False):
    """Closed cells filled, open cells hollow, one colour per member. Returns points drawn."""
    drawn = 0
    for i, _ in enumerate(names):
        sel = (pts.member == i) & ok(x, logx) & ok(y, logy)
        c = member_colour(i)
        cl, op = sel & pts.closed, sel & ~pts.closed
        ax.scatter(x[cl], y[cl], s=16, color=c, edgecolors=c, linewidths=0.8, zorder=3)
        if not closed_only:
            ax.scatter(x[op], y[op], s=16, facecolors="none", edgecolors=c, linewidths=0.8, zorder=3)
            drawn += int(op.sum())
        drawn += int(cl.sum())
    stray = ((pts.member < 0) | (pts.member >= len(names)) | ~np.isfinite(pts.member)) & ok(x, logx) & ok(y, logy)
    if closed_only:
        stray &= pts.closed
    if stray.any():  # a member index outside `members`: drawn in grey rather than dropped
        ax.scatter(x[stray], y[stray], s=16, color="0.55", marker="d", zorder=3, label="member not listed")
        drawn += int(stray.sum())
    if logx:
        ax.set_xscale("log")
    if logy:
        ax.set_yscale("log")
    return drawn


def member_legend(ax, names, extra=(), closed_only=False, loc="best"):
    handles = [Line2D([], [], ls="", marker="o", color=member_colour(i), label=n) for i, n in enumerate(names)]
    handles.append(Line2D([], [], ls="", marker="o", color="0.3", label="closed (Pe ≥ 0.49 or M ≥ 0.7)"))
    if not closed_only:
        handles.append(Line2D([], [], ls="", marker="o", mfc="none", color="0.3", label="open"))
    ax.legend(handles=handles + list(extra), loc=loc)


def empty_note(ax, text):
    ax.text(0.5, 0.5, text, ha="center", va="center", transform=ax.transAxes, fontsize=9, color="0.35", wrap=True)
    ax.set_axis_off()


def fit_line(ax, c_mu, ci, xmax, sqrt_axis=True):
    """mu = c_mu sqrt(Pe) in black (with the 95 % interval shaded); x is sqrt(Pe) or Pe."""
    if c_mu is None or not xmax:
        return []
    x = np.linspace(0, xmax, 100) if sqrt_axis else np.geomspace(xmax * 1e-3, xmax, 100)
    s = x if sqrt_axis else np.sqrt(x)
    ax.plot(x, c_mu * s, color="k", lw=1.3, zorder=4)
    if ci and None not in ci:
        ax.fill_between(x, ci[0] * s, ci[1] * s, color="k", alpha=0.12, lw=0, zorder=2)
    return [Line2D([], [], color="k", label=f"fit μ = {c_mu:.3g}√Pe")]


def regime_mu_sqrtpe(reg, pts, names, path):
    """Paper Fig. 2a: mu against sqrt(Pe) with the fit."""
    fig, ax = plt.subplots(figsize=(6.4, 4.4), layout="constrained")
    x = np.sqrt(pts.Pe)
    scatter_members(ax, pts, x, pts.mu, names)
    xmax = float(np.nanmax(x)) * 1.05 if np.isfinite(x).any() else None
    extra = fit_line(ax, fnum(reg.get("c_mu")), reg.get("c_mu_ci95"), xmax)
    pe = fnum(reg.get("closed_pe"))
    if pe is not None:
        ax.axvline(math.sqrt(pe), color="0.4", ls=":", lw=1)
        extra.append(Line2D([], [], color="0.4", ls=":", label=f"√Pe = √{pe:g}"))
    ax.set_xlim(left=0)
    ax.set_ylim(bottom=0)
    ax.set(xlabel="√Pe", ylabel="μ", title=f"{reg.get('name')}: μ against √Pe (cf. paper Fig. 2a)")
    member_legend(ax, names, extra, loc="upper left")
    return save(fig, path)


def regime_mu_k_i(reg, pts, names, path):
    """Paper Fig. 2b and S4: mu against K and against I, log x."""
    fig, axes = plt.subplots(1, 2, figsize=(9.6, 3.9), sharey=True, layout="constrained")
    for ax, key, label in ((axes[0], "K", "K = √(I² + 5 I_ν)"), (axes[1], "I", "I")):
        if scatter_members(ax, pts, getattr(pts, key), pts.mu, names, logx=True) == 0:
            empty_note(ax, f"no finite, positive {key}")
        ax.set(xlabel=label, title=f"μ against {key} (cf. Fig. {'2b' if key == 'K' else 'S4'})")
    axes[0].set_ylabel("μ")
    member_legend(axes[1], names, loc="upper left")
    fig.suptitle(str(reg.get("name")))
    return save(fig, path)


def regime_yield(reg, pts, names, path):
    """Paper Fig. 3 analogues (2x2)."""
    fig, axes = plt.subplots(2, 2, figsize=(9.6, 7.6), layout="constrained")
    c_mu, ci = fnum(reg.get("c_mu")), reg.get("c_mu_ci95")
    ax = axes[0, 0]
    x = np.sqrt(pts.Pe)
    scatter_members(ax, pts, x, pts.mu, names)
    xmax = float(np.nanmax(x)) * 1.05 if np.isfinite(x).any() else None
    fit_line(ax, c_mu, ci, xmax)
    ax.set_xlim(left=0)
    ax.set_ylim(bottom=0)
    ax.set(xlabel="√Pe", ylabel="μ", title="(a) μ against √Pe; inset log–log μ(Pe)")
    ins = ax.inset_axes([0.6, 0.1, 0.37, 0.37])
    scatter_members(ins, pts, pts.Pe, pts.mu, names, logx=True, logy=True)
    good = ok(pts.Pe, True)
    if good.any():
        fit_line(ins, c_mu, ci, float(np.nanmax(pts.Pe[good])) * 1.2, sqrt_axis=False)
        ins.set_xlim(float(np.nanmin(pts.Pe[good])) / 1.5, float(np.nanmax(pts.Pe[good])) * 1.5)
    ins.tick_params(labelsize=6.5)
    ins.grid(False)
    member_legend(ax, names, [Line2D([], [], color="k", label="fit")], loc="upper left")

    ax = axes[0, 1]
    mu_star = fnum(reg.get("mu_s_star"))
    if mu_star is None or mu_star <= 0:
        empty_note(ax, "M⁻¹ against μ/μ*_s omitted:\nmu_s_star is null")
    else:
        with np.errstate(divide="ignore", invalid="ignore"):
            inv_m = np.where(pts.M > 0, 1.0 / pts.M, np.nan)
        if scatter_members(ax, pts, pts.mu / mu_star, inv_m, names, logy=True) == 0:
            empty_note(ax, "no cell with finite M > 0")
        else:
            ax.axvline(1.0, color="k", ls="--", lw=1)
        ax.set(xlabel="μ/μ*_s", ylabel="M⁻¹ = T/(d|∇T|)",
               title=f"(b) M⁻¹ against μ/μ*_s (μ*_s = {mu_star:.3g})")

    ax = axes[1, 0]
    if scatter_members(ax, pts, pts.phi, pts.mu, names) == 0:
        empty_note(ax, "no finite phi")
    ax.set(xlabel="φ (2D: 2/3 of the disk area fraction, as the paper)", ylabel="μ", title="(c) μ against φ")

    ax = axes[1, 1]
    c_y = fnum(reg.get("c_Y"))
    c_y = 0.98 if c_y is None else c_y
    if scatter_members(ax, pts, pts.Pxx_over_Pzz - c_y, pts.mu, names, closed_only=True) == 0:
        empty_note(ax, "no closed cell with finite Pxx/Pzz")
    else:
        ax.axvline(0.0, color="k", ls="--", lw=1)
    ax.set(xlabel=f"P_xx/P_zz − c_Y (c_Y = {c_y:g})", ylabel="μ", title="(d) μ against P_xx/P_zz − c_Y (closed only)")
    fig.suptitle(f"{reg.get('name')}: yield-transition analogues of paper Fig. 3")
    return save(fig, path)


def regime_bulk(reg, path):
    """Bulk mu against I over the members with mu_s + slope I and the paper's mu_s."""
    members = reg.get("members") or []
    fig, ax = plt.subplots(figsize=(6.4, 4.2), layout="constrained")
    xs = []
    for i, m in enumerate(members):
        x, y = fnum(m.get("I_bulk")), fnum(m.get("mu_bulk"))
        if x is not None and y is not None:
            ax.scatter([x], [y], s=36, color=member_colour(i), zorder=3, label=str(m.get("name")))
            xs.append(x)
    mu_s, slope, err = fnum(reg.get("mu_s")), fnum(reg.get("mu_s_slope")), fnum(reg.get("mu_s_stderr"))
    xmax = max(xs) * 1.15 if xs else 0.1
    if mu_s is not None:
        if slope is not None:
            x = np.linspace(0, xmax, 50)
            ax.plot(x, mu_s + slope * x, color="k", lw=1.3, label=f"μ = {mu_s:.3g} + {slope:.3g} I")
        ax.errorbar([0], [mu_s], yerr=[[err or 0], [err or 0]], fmt="*", ms=11, color="k", capsize=3,
                    zorder=4, label=f"μ_s = {mu_s:.3g}" + (f" ± {err:.2g}" if err is not None else ""))
    dim = reg.get("dimension") if reg.get("dimension") in PAPER_MU_S else 2
    ref, who = PAPER_MU_S[dim]
    ax.axhline(ref, color="0.3", ls="--", lw=1.1, label=f"paper μ_s^{dim}D = {ref} ({who})")
    ax.set_xlim(-0.02 * xmax, xmax)
    ax.set(xlabel="I (bulk)", ylabel="μ (bulk)", title=f"{reg.get('name')}: bulk μ against I over the members")
    ax.legend(loc="upper left")
    return save(fig, path)


def work_precision(series, path):
    """Analytic e_error and tc_error against wall seconds, one line per (law, scheme)."""
    fig, axes = plt.subplots(1, 2, figsize=(10.4, 4.4), layout="constrained")
    for si, s in enumerate(series):
        pts = s.get("points") or []
        c = member_colour(si)
        for ax, key, okey in ((axes[0], "e_error", "order_e"), (axes[1], "tc_error", "order_tc")):
            xy = [(fnum(p.get("wall_seconds")), fnum(p.get(key)), p.get("steps_per_contact")) for p in pts]
            xy = [(x, y, n) for x, y, n in xy if x and y and x > 0 and y > 0]
            orders = [fnum(p.get(okey)) for p in pts[1:]]
            orders = [o for o in orders if o is not None]
            order = f"{sum(orders) / len(orders):.2f}" if orders else "n/a"
            ax.plot([a for a, _, _ in xy], [b for _, b, _ in xy], "-o", ms=4, color=c,
                    label=f"{s.get('law')}/{s.get('scheme')} (order {order})")
            for k, (x, y, n) in enumerate(xy):
                dx, dy = ((4, 3), (4, -9), (-12, 4), (-12, -10))[si % 4]
                ax.annotate(f"{n:g}", (x, y), xytext=(dx, dy), textcoords="offset points",
                            fontsize=6.5, color=c)
    for ax, what in ((axes[0], "|e − e_ref|"), (axes[1], "|t_c − t_c,ref|/t_c,ref")):
        ax.set(xscale="log", yscale="log", xlabel="wall seconds (best of repeats)", ylabel=what)
        ax.legend(loc="lower left")
    axes[0].set_title("restitution error against run time (labels: t_c/dt)")
    axes[1].set_title("contact-time error against run time (labels: t_c/dt)")
    return save(fig, path)


def bulk_work_precision(entries, path):
    """|error| of bulk mu against wall time with the statistical stderr as error bars."""
    n = len(entries)
    cols = min(n, 3)
    rows = (n + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(4.6 * cols, 3.9 * rows), squeeze=False, layout="constrained")
    for k, e in enumerate(entries):
        ax = axes[k // cols, k % cols]
        pts = [p for p in (e.get("points") or []) if not p.get("reference")
               and (fnum(p.get("wall_seconds")) or 0) > 0 and fnum(p.get("error")) not in (None, 0.0)]
        order = fnum(e.get("order"))
        ax.set_title(f"{e.get('regime')}: order " + (f"{order:.2f}" if order is not None else "n/a (noise-dominated)"))
        if not pts:
            empty_note(ax, "no point with a finite, non-zero error")
            continue
        x = np.array([p["wall_seconds"] for p in pts], float)
        y = np.abs(np.array([p["error"] for p in pts], float))
        se = np.array([fnum(p.get("error_stderr", p.get("mu_bulk_stderr"))) or 0.0 for p in pts])
        floor = max(min(y.min(), se[se > 0].min() if (se > 0).any() else y.min()) / 3, 1e-12)
        lower = y - np.maximum(y - se, floor)
        ax.errorbar(x, y, yerr=[lower, se], fmt="o-", color="C0", ms=5, capsize=3)
        for p, xi, yi in zip(pts, x, y):
            ax.annotate(f"{p.get('dt_over_tc'):g}", (xi, yi), xytext=(5, 4), textcoords="offset points", fontsize=7)
        ref = fnum(e.get("reference_dt_over_tc"))
        ax.set(xscale="log", yscale="log", xlabel="wall seconds (point labels: dt/t_c)",
               ylabel="|μ_bulk − μ_bulk,ref| ± stderr" + (f" (ref. dt/t_c = {ref:g})" if ref else ""))
        ax.margins(x=0.12, y=0.08)
    for k in range(n, rows * cols):
        axes[k // cols, k % cols].set_axis_off()
    return save(fig, path)


def analytic_ratio(checks, path):
    """error/tolerance against wall seconds for the analytic suite."""
    good, bad, skipped = [], [], 0
    for c in checks:
        w, e, t = fnum(c.get("wall_seconds")), fnum(c.get("error")), fnum(c.get("tolerance"))
        if not (w and e and t) or w <= 0 or t <= 0 or e == 0:
            skipped += 1
            continue
        (good if c.get("pass") else bad).append((w, abs(e) / t))
    fig, ax = plt.subplots(figsize=(6.4, 4.2), layout="constrained")
    if good:
        ax.scatter(*zip(*good), s=18, color=STATUS_COLOURS["stable"], label=f"pass ({len(good)})")
    if bad:
        ax.scatter(*zip(*bad), s=30, marker="x", color=STATUS_COLOURS["unstable"], label=f"fail ({len(bad)})")
    if not good and not bad:
        empty_note(ax, "no check with wall time, error and tolerance all > 0")
    else:
        ax.axhline(1.0, color="k", ls="--", lw=1, label="error = tolerance")
        ax.set(xscale="log", yscale="log")
        ax.legend(loc="lower right")
    ax.set(xlabel="wall seconds", ylabel="error / tolerance",
           title=f"analytic suite: error/tolerance ({skipped} checks not shown)")
    return save(fig, path), skipped


def _edges(values):
    v = np.array(sorted(set(values)), float)
    if v.size == 1:
        return {v[0]: (v[0] / 1.5, v[0] * 1.5)}
    mids = np.sqrt(v[:-1] * v[1:])
    lo = np.concatenate([[v[0] ** 2 / mids[0]], mids])
    hi = np.concatenate([mids, [v[-1] ** 2 / mids[-1]]])
    return {a: (b, c) for a, b, c in zip(v, lo, hi)}


def stability_map(smap, path):
    """One panel per restitution: cells on log dt/t_c by log stiffness, coloured by status."""
    cells = [c for c in smap.get("cells") or []
             if (fnum(c.get("dt_over_tc")) or 0) > 0 and (fnum(c.get("stiffness")) or 0) > 0]
    if not cells:
        return None
    es = sorted({fnum(c.get("restitution")) for c in cells}, key=lambda v: (v is None, v or 0))
    xe = _edges([c["dt_over_tc"] for c in cells] + [v for v in smap.get("dt_over_tc") or [] if fnum(v)])
    ye = _edges([c["stiffness"] for c in cells] + [v for v in smap.get("stiffness") or [] if fnum(v)])
    fig, axes = plt.subplots(1, len(es), figsize=(4.2 * len(es) + 1.2, 3.8), squeeze=False, layout="constrained")
    for ax, e in zip(axes[0], es):
        for c in cells:
            if fnum(c.get("restitution")) != e:
                continue
            (x0, x1), (y0, y1) = xe[c["dt_over_tc"]], ye[c["stiffness"]]
            colour = STATUS_COLOURS.get(c.get("status"), "0.6")
            ax.add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, facecolor=colour, edgecolor="white", lw=1.5))
        ax.set(xscale="log", yscale="log", xlim=(min(a for a, _ in xe.values()), max(b for _, b in xe.values())),
               ylim=(min(a for a, _ in ye.values()), max(b for _, b in ye.values())),
               xlabel="dt/t_c", ylabel="stiffness", title=f"e = {e:g}" if e is not None else "e = n/a")
        ax.set_xticks(sorted(xe), [f"{v:g}" for v in sorted(xe)])
        ax.set_yticks(sorted(ye), [f"{v:.0e}" for v in sorted(ye)])
        ax.minorticks_off()
        ax.grid(False)
    handles = [Patch(color=v, label=k) for k, v in STATUS_COLOURS.items()]
    axes[0][-1].legend(handles=handles, loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0)
    tol = fnum(smap.get("tolerance"))
    fig.suptitle("stability map" + (f" (inaccurate: error > {tol:g})" if tol is not None else ""))
    return save(fig, path)
