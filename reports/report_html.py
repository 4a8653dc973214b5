"""The document model of render_report.py: table cells with their classes, tables that render to
HTML and Markdown, and the Report that collects HTML, Markdown and inlined figures."""
import base64
import html
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import report_plots as rp  # noqa: E402

PRODUCERS = {
    "regimes": "`demcheck analyze` over the sweep members, gathered by `demcheck report`",
    "analytic": "`demcheck verify --json FILE`",
    "work_precision": "`demcheck verify --work-precision --json FILE`",
    "bulk_work_precision": "`demcheck report` over a dt/t_c sweep of a regime",
    "stability_map": "`demcheck verify --stability-map --json FILE`",
    "benchmarks": "`demcheck_bench --benchmark_format=json` (Google Benchmark)",
    "provenance": "`demcheck report` (build provenance, as `demcheck --version` prints it)",
}

CSS = """body{font-family:sans-serif;margin:1.5em auto;max-width:1200px;color:#222;line-height:1.35}
h1{font-size:1.5em}h2{border-bottom:1px solid #ccc;margin-top:1.6em}h3{margin-top:1.2em}
table{border-collapse:collapse;margin:.6em 0 1.2em;font-size:.85em}caption{text-align:left;font-weight:bold;padding:.3em 0}
th,td{border:1px solid #ccc;padding:2px 6px;vertical-align:baseline}th{background:#f2f2f2}
td.num{text-align:right;font-variant-numeric:tabular-nums;white-space:nowrap}td.na,td.absent,td.undetermined{color:#888;text-align:center}
td.paper{background:#f7f7ff}td.pass{color:#1a7f1a}td.fail{color:#c00;font-weight:bold}
td.st-stable{background:#dff0d8}td.st-inaccurate{background:#fcf0d6}td.st-unstable{background:#f6d5d5}
figure{margin:1em 0}figure img{max-width:100%;border:1px solid #ddd}figcaption{font-size:.85em;color:#444}
.missing{color:#666;font-style:italic}ul.headline li{margin:.2em 0}"""


class Cell:
    def __init__(self, text, cls="", title=""):
        self.text, self.cls, self.title = text, cls, title


def fnum(v):
    return rp.fnum(v)


def num(v, fmt="{:.4g}", why="null in report_data.json (not finite or not computed)", paper=False):
    """A numeric cell; null -> n/a (or — in a paper column)."""
    x = fnum(v)
    if x is None:
        if paper:
            return Cell("—", "na paper", "the paper does not give this value")
        return Cell("n/a", "na", why)
    text = str(v) if isinstance(v, int) and not isinstance(v, bool) else fmt.format(x)
    return Cell(text, "num paper" if paper else "num")


def text(v, cls=""):
    return Cell("—" if v in (None, "") else str(v), cls)


def absent(why):
    return Cell("—", "absent", why)


def undetermined(why):
    """A metric these data do not determine (a result, not a missing number): the reason in the title."""
    return Cell("not determined", "undetermined", why)


class Table:
    def __init__(self, tid, caption, headers, rows):
        self.tid, self.caption, self.headers, self.rows = tid, caption, headers, rows

    def html(self):
        out = [f'<table id="{html.escape(self.tid)}"><caption>{html.escape(self.caption)}</caption><thead><tr>']
        out += [f"<th>{html.escape(h)}</th>" for h in self.headers] + ["</tr></thead><tbody>"]
        for row in self.rows:
            out.append("<tr>")
            for c in row:
                attrs = (f' class="{c.cls}"' if c.cls else "") + (f' title="{html.escape(c.title)}"' if c.title else "")
                out.append(f"<td{attrs}>{html.escape(c.text)}</td>")
            out.append("</tr>")
        return "".join(out) + "</tbody></table>"

    def md(self):
        esc = lambda s: s.replace("|", "\\|").replace("\n", " ")  # noqa: E731
        out = [f"**{esc(self.caption)}**", "", "| " + " | ".join(map(esc, self.headers)) + " |",
               "|" + "|".join("---:" if any("num" in r[i].cls for r in self.rows if i < len(r)) else "---"
                              for i in range(len(self.headers))) + "|"]
        out += ["| " + " | ".join(esc(c.text) for c in row) + " |" for row in self.rows]
        return "\n".join(out) + "\n"


class Report:
    def __init__(self, outdir):
        self.outdir, self.plots = outdir, os.path.join(outdir, "plots")
        os.makedirs(self.plots, exist_ok=True)
        for old in os.listdir(self.plots):  # stale plots of an earlier run would be listed in the manifest
            if old.endswith(".png"):
                os.remove(os.path.join(self.plots, old))
        self.h, self.m = [], []

    def heading(self, level, title):
        self.h.append(f"<h{level}>{html.escape(title)}</h{level}>")
        self.m.append("#" * level + " " + title + "\n")

    def para(self, s, cls=""):
        attr = f' class="{cls}"' if cls else ""
        self.h.append(f"<p{attr}>{html.escape(s)}</p>")
        self.m.append(s + "\n")

    def bullets(self, items):
        self.h.append('<ul class="headline">' + "".join(f"<li>{html.escape(i)}</li>" for i in items) + "</ul>")
        self.m.append("\n".join(f"- {i}" for i in items) + "\n")

    def table(self, t):
        self.h.append(t.html())
        self.m.append(t.md())

    def missing(self, block):
        self.para(f"No `{block}` block in report_data.json, so this section is left out; it comes from "
                  f"{PRODUCERS[block]}.", "missing")

    def figure(self, path, alt, caption):
        if not path:
            return self.para(f"(no plot: {alt}: nothing to draw)", "missing")
        with open(path, "rb") as f:
            b64 = base64.b64encode(f.read()).decode("ascii")
        name = os.path.basename(path)
        self.h.append(f'<figure><img src="data:image/png;base64,{b64}" alt="{html.escape(alt)}">'
                      f"<figcaption>{html.escape(caption)}</figcaption></figure>")
        self.m.append(f"![{alt}](plots/{name})\n\nFigure: {caption}\n")

    def plot(self, name):
        return os.path.join(self.plots, re.sub(r"[^A-Za-z0-9_.-]+", "_", name) + ".png")
