#!/usr/bin/python3
"""Render demcheck's report_data.json (schema: reports/report_data.md) into
OUTDIR/report.html (self-contained, plots inlined as base64 PNG), OUTDIR/report.md (the same tables,
for CI logs) and OUTDIR/plots/*.png.

    /usr/bin/python3 render_report.py report_data.json OUTDIR

Exit 0 on success, 2 when the JSON cannot be read or a block is malformed. A missing block leaves
its section out with one sentence naming the demcheck command that produces it.

Rules this script applies (see also check_report.py):
* Numeric cells carry class="num" and use one format per column kind: {:.4g} for measured values,
  {:.7g} for an analytic check's expected/measured (so that 0.9 and 0.9000034 differ), integers as
  integers. A null where demcheck computes a number is the text "n/a" with class="na" and the reason
  in its title. A null in a paper column (the paper does not give the value) is "—" with class
  "na paper". A field a producer does not write at all (e.g. a benchmark without items_per_second,
  order_e of the first work-precision point, which demcheck writes as 0) is "—" with class "absent".
  A stability-map error that is null for a diverged cell is "not finite" (class "nonfinite"): it is
  the measured outcome, not a missing value.
* Restitution checks (headline "largest restitution error"): an analytic check whose case or check
  name contains "restitution", or whose check name has the symbol e as a word (e =, e_in =, e_eff,
  e (elastic)), unless the check measures another quantity: names with t_c, delta, F_max, "order" or
  "drop to rest" are not restitution checks; e_t (tangential restitution) is not counted either.
  The largest |error| of those is reported with its check and tolerance.
* Work-precision order in a legend: the mean of order_e (order_tc) over the points after the first.
* The bulk work-precision order (null when noise-dominated) goes into the plot title and the table
  caption (with the block's note), not into a table cell; the reference run (reference: true, its
  error null by construction) shows "—" (class "absent") as its error and is not plotted. Error bars
  use error_stderr when present, else mu_bulk_stderr.
* Paper cells carry the regime's paper_notes (when given) as their title. Rows of the paper table for
  a field no regime carries are left out; member columns dt/t_c and seed appear when a member has them.
"""
import html
import json
import os
import re
import sys

sys.dont_write_bytecode = True  # no __pycache__ next to the script in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import report_drum  # noqa: E402
import report_plots as rp  # noqa: E402
from report_html import CSS, Cell, Report, Table, absent, fnum, num, text, undetermined  # noqa: E402,F401

def is_restitution_check(c):
    case, name = str(c.get("case", "")), str(c.get("check", ""))
    if re.search(r"t_c|delta|F_max|order|drop to rest", name):
        return False
    return "restitution" in (case + " " + name).lower() or bool(re.search(r"(^|\s)e(_in|_eff)?\s*(=|\(|$)", name))


def undetermined_reason(g, key):
    """Why a regime's metric is null: the mu_s fit's note, or the yield note that names the key."""
    if key in ("mu_s", "mu_s_stderr", "mu_s_slope"):
        return g.get("mu_s_note")
    hits = [str(n) for n in g.get("yield_notes") or [] if str(n).startswith(key + ":")]
    return "; ".join(hits) or None


def headline(r, d):
    r.heading(2, "Headline")
    regs = d.get("regimes")
    if regs:
        headers, rows = ["regime", "c_mu", "c_mu ci95 low", "c_mu ci95 high"], []
        with_mu_s = any(fnum(g.get("mu_s")) is not None for g in regs)
        if with_mu_s:
            headers += ["mu_s", "mu_s stderr"]
        for g in regs:
            ci = g.get("c_mu_ci95") or [None, None]
            row = [text(g.get("name")), num(g.get("c_mu")), num(ci[0]), num(ci[1])]
            if with_mu_s:
                why = undetermined_reason(g, "mu_s")
                if fnum(g.get("mu_s")) is None and why:
                    row += [undetermined(why), undetermined(why)]
                else:
                    row += [num(g.get("mu_s")), num(g.get("mu_s_stderr"))]
            rows.append(row)
        r.table(Table("headline-regimes", "Per regime: c_mu (95 % interval) and mu_s (± standard error)", headers, rows))
        if not with_mu_s:
            r.para("mu_s not determined: " + "; ".join(f"{g.get('name')}: {undetermined_reason(g, 'mu_s') or 'not computed'}"
                                                       for g in regs) + ".")
    items = []
    checks = (d.get("analytic") or {}).get("checks")
    if checks is not None:
        npass = sum(1 for c in checks if c.get("pass"))
        failed = [str(c.get("check")) for c in checks if not c.get("pass")]
        items.append(f"Analytic suite: {npass} of {len(checks)} checks pass, {len(failed)} fail"
                     + (": " + "; ".join(failed[:5]) + (" …" if len(failed) > 5 else "") + "." if failed else "."))
        rest = [c for c in checks if is_restitution_check(c) and fnum(c.get("error")) is not None]
        if rest:
            w = max(rest, key=lambda c: abs(c["error"]))
            items.append(f"Largest restitution error: {abs(w['error']):.3g} in '{w.get('check')}' "
                         f"(tolerance {fnum(w.get('tolerance')) or 0:.3g}, {len(rest)} restitution checks).")
    for e in d.get("bulk_work_precision") or []:
        o = fnum(e.get("order"))
        items.append(f"Bulk mu of {e.get('regime')} against dt/t_c: order "
                     + (f"{o:.2f}." if o is not None else "n/a (noise-dominated)."))
    if items:
        r.bullets(items)
    if not regs and checks is None:
        r.para("Neither `regimes` nor `analytic` is present: nothing to summarise.", "missing")


PAPER_ROWS = [  # (label, regime key, paper key)
    ("c_mu", "c_mu", "c_mu"), ("c_mu ci95 low", "ci_lo", None), ("c_mu ci95 high", "ci_hi", None),
    ("mu_s (bulk intercept)", "mu_s", "mu_s"), ("mu_s stderr", "mu_s_stderr", None),
    ("mu_s_slope (d mu/d I)", "mu_s_slope", None), ("mu_s_star", "mu_s_star", None),
    ("Pe where mu leaves the sqrt(Pe) law", "pe_leave", "pe_yield"),
    ("M where mu leaves the sqrt(Pe) law", "m_leave", "m_yield"),
    ("mu/mu_s_star at the M^-1 peak", "inv_m_peak_mu_over_mu_s_star", "inv_m_peak_mu_over_mu_s_star"),
    ("mean Pxx/Pzz - c_Y at yield", "pxx_over_pzz_minus_cY_mean", "pxx_over_pzz_minus_cY_mean"),
    ("c_Y used", "c_Y", "c_Y"), ("closed-point Pe threshold", "closed_pe", "pe_yield"),
    ("closed-point M threshold", "closed_m", "m_yield"),
    ("relative scatter of the members' c_mu", "c_mu_scatter_rel", None),
    ("closed cells", "n_closed", None), ("valid cells", "n_valid", None),
]


def regime_section(r, d):
    r.heading(2, "Rheology: mu = c_mu sqrt(Pe)")
    regs = d.get("regimes")
    if not regs:
        return r.missing("regimes")
    for g in regs:
        name = str(g.get("name"))
        names = [str(m.get("name")) for m in g.get("members") or []]
        pts = rp.Points(g)
        r.heading(3, f"{name}: {g.get('label') or ''}".rstrip(": "))
        r.para(f"{pts.n} valid cells, {int(pts.closed.sum())} closed; {len(names)} members. Closed symbols "
               f"(Pe ≥ {g.get('closed_pe')} or M ≥ {g.get('closed_m')}) are filled, open ones hollow; colour = member.")
        if pts.n == 0:
            r.para(f"{name} has no valid cells in `points`: plots (a) to (c) are left out.", "missing")
        else:
            cell_plots(r, g, pts, names, name)
        if g.get("members") or fnum(g.get("mu_s")) is not None:
            r.figure(rp.regime_bulk(g, r.plot(f"{name}_bulk_mu_I")), f"{name}: bulk mu against I",
                     "(d) bulk mu against I over the members, the fit mu_s + mu_s_slope I (star: intercept mu_s "
                     "± stderr) and the paper's mu_s (dashed).")
        member_table(r, g, name)
        report_drum.drum_section(r, g, name)
    paper_table(r, regs)


def cell_plots(r, g, pts, names, name):
    """Plots (a) to (c) of one regime from its cells."""
    r.figure(rp.regime_mu_sqrtpe(g, pts, names, r.plot(f"{name}_mu_sqrtpe")), f"{name}: mu against sqrt(Pe)",
             "(a) mu against sqrt(Pe) with the pooled fit mu = c_mu sqrt(Pe) (black, 95 % interval shaded); cf. paper Fig. 2a.")
    r.figure(rp.regime_mu_k_i(g, pts, names, r.plot(f"{name}_mu_K_I")), f"{name}: mu against K and I",
             "(b) mu against the viscoinertial number K and the inertial number I (log x); cf. Fig. 2b and S4.")
    r.figure(rp.regime_yield(g, pts, names, r.plot(f"{name}_yield")), f"{name}: Fig. 3 analogues",
             "(c) Fig. 3 analogues: mu against sqrt(Pe) (inset log-log), M^-1 against mu/mu_s*, mu against phi, "
             "mu against Pxx/Pzz - c_Y (closed cells only).")


def member_table(r, g, name):
    """The per-member table of one regime."""
    members = g.get("members") or []
    extra = [(k, h) for k, h in (("dt_over_tc", "dt/t_c"), ("seed", "seed")) if any(k in m for m in members)]
    rows = []
    for m in members:
        ci = m.get("c_mu_ci95") or [None, None]
        ov = "; ".join(f"{k} = {v}" for k, v in (m.get("overrides") or {}).items())
        rows.append([text(m.get("name")), text(ov)] + [num(m.get(k)) if k in m else absent("not written")
                                                       for k, _ in extra]
                    + [num(m.get("c_mu")), num(ci[0]), num(ci[1]), num(m.get("mu_bulk")),
                       num(m.get("mu_bulk_stderr")) if "mu_bulk_stderr" in m else absent("not written"),
                       num(m.get("I_bulk")), num(m.get("phi_bulk")), num(m.get("n_closed")), num(m.get("n_valid")),
                       num(m.get("run_wall_seconds")), num(m.get("particle_steps_per_second"))])
    r.table(Table(f"members-{name}", f"{name}: sweep members",
                  ["member", "overrides"] + [h for _, h in extra]
                  + ["c_mu", "ci95 low", "ci95 high", "mu_bulk", "mu_bulk stderr", "I_bulk", "phi_bulk",
                     "n_closed", "n_valid", "run wall s", "particle-steps/s"], rows))


def paper_table(r, regs):
    """c_mu and the yield metrics of every regime beside the paper's values."""
    r.heading(3, "c_mu and the yield metrics against the paper")
    headers, rows, not_determined = ["quantity"], [], []
    for g in regs:
        headers += [f"{g.get('name')}", f"{g.get('name')} paper"]
    for label, key, pkey in PAPER_ROWS:
        if key not in ("ci_lo", "ci_hi") and not any(key in g for g in regs):
            continue  # a field this demcheck does not write
        if key not in ("ci_lo", "ci_hi") and all(fnum(g.get(key)) is None for g in regs):
            # Not a missing number but a result: the data never showed it (e.g. the points stay
            # on the law down to the lowest bin). Said in words below the table, with the reason.
            why = [w for w in (undetermined_reason(g, key) for g in regs) if w]
            not_determined.append(f"{label} ({'; '.join(why) if why else 'not computed'})")
            continue
        row = [text(label)]
        for g in regs:
            ci = g.get("c_mu_ci95") or [None, None]
            v = {"ci_lo": ci[0], "ci_hi": ci[1]}.get(key, g.get(key))
            cell = num((g.get("paper") or {}).get(pkey) if pkey else None, paper=True)
            note = (g.get("paper_notes") or {}).get(pkey) if pkey else None
            cell.title = str(note) if note else cell.title
            why = undetermined_reason(g, key) if key not in ("ci_lo", "ci_hi") else None
            row += [undetermined(why) if fnum(v) is None and why else num(v), cell]
        rows.append(row)
    r.table(Table("paper-comparison", "demcheck against the paper (— : the paper does not give it)", headers, rows))
    if not_determined:
        r.para("Not determined from these data: " + "; ".join(not_determined) + ".")


def wp_section(r, d):
    r.heading(2, "Error against run time")
    r.heading(3, "(i) Analytic impact: work precision")
    wp = d.get("work_precision")
    if wp is None:
        r.missing("work_precision")
    else:
        series = wp.get("series") or []
        r.figure(rp.work_precision(series, r.plot("wp_analytic")), "analytic work precision",
                 "Restitution error and relative contact-time error against wall time, per contact law and scheme; "
                 "labels are t_c/dt; legend: mean observed order over the points after the first.")
        rows = []
        for s in series:
            for k, p in enumerate(s.get("points") or []):
                w, n = fnum(p.get("wall_seconds")), fnum(p.get("steps_per_contact"))
                cost = 2 * n / w if w and n else None
                first = absent("first point: no previous point to form an order (demcheck writes 0)")
                rows.append([text(s.get("law")), text(s.get("scheme")), num(s.get("e_nominal")), num(p.get("steps_per_contact")),
                             num(p.get("e_error")), num(p.get("tc_error")), num(p.get("wall_seconds")),
                             first if k == 0 else num(p.get("order_e")), first if k == 0 else num(p.get("order_tc")),
                             num(cost, why="wall_seconds is 0 or null")])
        r.table(Table("wp-analytic", "Analytic work precision (cost: 2 particles × t_c/dt ÷ wall s; the few "
                      "approach steps are not counted)", ["law", "scheme", "e", "t_c/dt", "e_error", "tc_error",
                      "wall s", "order_e", "order_tc", "particle-steps/s"], rows))
    r.heading(3, "(ii) Bulk mu against dt/t_c")
    bwp = d.get("bulk_work_precision")
    if bwp is None:
        r.missing("bulk_work_precision")
    else:
        r.figure(rp.bulk_work_precision(bwp, r.plot("wp_bulk")) if bwp else None, "bulk mu work precision",
                 "|error| of bulk mu against wall time (the reference run is not drawn), error bars: the statistical "
                 "stderr of the error; labels: dt/t_c; order in the title.")
        for e in bwp:
            r.table(bulk_wp_table(e))


def bulk_wp_table(e):
    """One regime's bulk mu against dt/t_c; the reference point (error null by construction) is marked."""
    rows = []
    for p in e.get("points") or []:
        ref = p.get("reference") or (p.get("error") is None and p.get("dt_over_tc") == e.get("reference_dt_over_tc"))
        err = absent("the reference run: errors are measured against it") if ref else num(p.get("error"))
        ese = absent("the reference run") if ref else (
            num(p.get("error_stderr")) if "error_stderr" in p else absent("not written by this demcheck"))
        rows.append([num(p.get("dt_over_tc")), num(p.get("mu_bulk")), num(p.get("mu_bulk_stderr")), err, ese,
                     num(p.get("wall_seconds")), num(p.get("particle_steps_per_second"))])
    o = fnum(e.get("order"))
    cap = (f"{e.get('regime')}: bulk mu against dt/t_c (reference dt/t_c = {e.get('reference_dt_over_tc', '—')}; "
           f"order {f'{o:.3g}' if o is not None else 'n/a'})" + (f"; {e['note']}" if e.get("note") else ""))
    return Table(f"wp-bulk-{e.get('regime')}", cap, ["dt/t_c", "mu_bulk", "mu_bulk stderr", "error", "error stderr",
                                                     "wall s", "particle-steps/s"], rows)


def analytic_section(r, d):
    r.heading(3, "(iii) Analytic suite")
    an = d.get("analytic")
    if an is None:
        return r.missing("analytic")
    checks = an.get("checks") or []
    path, skipped = rp.analytic_ratio(checks, r.plot("analytic_ratio"))
    r.figure(path, "analytic error over tolerance", f"error/tolerance against wall time; {skipped} checks with a zero "
             "wall time (they share the run of the check before them), zero tolerance or zero error are not shown.")
    rows = []
    for c in checks:
        why = str(c.get("why") or "")
        rows.append([text(c.get("case")), Cell(str(c.get("check")), "", why), num(c.get("expected"), "{:.7g}"),
                     num(c.get("measured"), "{:.7g}"), num(c.get("error")), num(c.get("tolerance")),
                     text("relative" if c.get("relative") else "absolute"),
                     Cell("pass", "pass") if c.get("pass") else Cell("FAIL", "fail", why), num(c.get("wall_seconds"))])
    r.table(Table("analytic", "Analytic checks (hover a check for why its tolerance is what it is)",
                  ["case", "check", "expected", "measured", "error", "tolerance", "error is", "verdict", "wall s"], rows))


def stability_section(r, d):
    r.heading(2, "Stability map")
    sm = d.get("stability_map")
    if sm is None:
        return r.missing("stability_map")
    r.figure(rp.stability_map(sm, r.plot("stability_map")), "stability map",
             "One panel per restitution: green stable, orange inaccurate (error above the tolerance), red unstable.")
    rows = []
    for c in sm.get("cells") or []:
        st = str(c.get("status"))
        err = num(c.get("error"))
        if err.cls == "na" and st != "stable":
            err = Cell("not finite", "nonfinite", "the error is not finite: the run diverged")
        rows.append([num(c.get("dt_over_tc")), num(c.get("stiffness")), num(c.get("restitution")),
                     Cell(st, f"st-{st}"), err, text(c.get("detail"))])
    r.table(Table("stability", f"Stability cells (tolerance {sm.get('tolerance')})",
                  ["dt/t_c", "stiffness", "restitution", "status", "error", "detail"], rows))


def bench_section(r, d):
    r.heading(2, "Benchmarks")
    b = d.get("benchmarks")
    if b is None:
        return r.missing("benchmarks")
    rows, agg = [], 0
    for x in b.get("benchmarks") or []:
        if x.get("run_type") == "aggregate":
            agg += 1
            continue
        ips = x.get("items_per_second")
        rows.append([text(x.get("name")), num(x.get("real_time")), text(x.get("time_unit")),
                     num(ips) if "items_per_second" in x else absent("the benchmark reports no items_per_second")])
    if agg:
        r.para(f"{agg} aggregate rows (BigO, RMS) are not shown.")
    r.table(Table("benchmarks", "Google Benchmark", ["name", "real time", "unit", "items/s"], rows))


def provenance_section(r, d):
    r.heading(2, "Provenance")
    p = d.get("provenance")
    if p is None:
        return r.missing("provenance")
    r.table(Table("provenance", "Provenance", ["key", "value"], [[text(k), text(v)] for k, v in p.items()]))


def main(argv):
    if len(argv) != 3:
        print("usage: render_report.py report_data.json OUTDIR", file=sys.stderr)
        return 2
    try:
        with open(argv[1], encoding="utf-8") as f:
            d = json.load(f)
        if not isinstance(d, dict):
            raise ValueError("the top level is not a JSON object")
    except (OSError, ValueError) as e:
        print(f"render_report: cannot read {argv[1]}: {e}", file=sys.stderr)
        return 2
    r = Report(argv[2])
    title = str(d.get("title") or ("demcheck report: " + str(d["name"]) if d.get("name") else "demcheck report"))
    r.heading(1, title)
    r.para(f"Report {d.get('name', '—')}, created {d.get('created', '—')}.")
    for section in (headline, regime_section, wp_section, analytic_section, stability_section, bench_section, provenance_section):
        try:
            section(r, d)
        except (AttributeError, KeyError, TypeError, ValueError, IndexError) as e:
            print(f"render_report: {argv[1]}: malformed data in {section.__name__}: {type(e).__name__}: {e}",
                  file=sys.stderr)
            return 2
    with open(os.path.join(r.outdir, "report.html"), "w", encoding="utf-8") as f:
        f.write(f'<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8"><title>{html.escape(title)}</title>'
                f"<style>{CSS}</style></head><body>\n" + "\n".join(r.h) + "\n</body></html>\n")
    with open(os.path.join(r.outdir, "report.md"), "w", encoding="utf-8") as f:
        f.write("\n".join(r.m))
    with open(os.path.join(r.outdir, "manifest.json"), "w", encoding="utf-8") as f:
        json.dump({"source": os.path.abspath(argv[1]), "regimes": [str(g.get("name")) for g in d.get("regimes") or []],
                   "plots": sorted(os.listdir(r.plots))}, f, indent=1)
    print(f"render_report: wrote {os.path.join(r.outdir, 'report.html')} and report.md "
          f"({len(os.listdir(r.plots))} plots)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
