#!/usr/bin/python3
"""Check a report written by render_report.py.

    /usr/bin/python3 check_report.py OUTDIR [report_data.json]

Exit 0 when OUTDIR/report.html passes every check below, 1 naming each problem, 2 on bad usage.
* every <img> is a data:image/png;base64 payload that decodes to a valid PNG (signature, chunk CRCs,
  IHDR first with width and height > 100, IDAT that inflates to the size IHDR implies, IEND) that is
  not blank (after undoing the PNG row filters, not every pixel has the same value), has an alt text
  and sits in a <figure> with a <figcaption>;
* nothing is loaded from outside the file (no src/href other than data: or #anchors, no <link>/<script>);
* every <td class="num"> parses as a finite float;
* a <td class="na"> appears only in a paper column (class "na paper");
* a <td class="undetermined"> (a metric the data do not determine) carries its reason as a title;
* OUTDIR/report.md exists and is not empty;
* the HTML's text names every regime of the data: report_data.json is the second argument, else
  OUTDIR/report_data.json, else the source named in OUTDIR/manifest.json (written by the renderer).
Prints "N plots, M numeric cells checked". Only the standard library is used (no PIL).
"""
import base64
import binascii
import json
import math
import os
import struct
import sys
import zlib
from html.parser import HTMLParser

PNG_SIG = b"\x89PNG\r\n\x1a\n"
CHANNELS = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}


def paeth(a, b, c):
    p = a + b - c
    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
    if pa <= pb and pa <= pc:
        return a
    return b if pb <= pc else c


def unfilter(ftype, row, prev, bpp):
    """Undo one PNG filter (types 0-4) on a scanline; prev is the reconstructed row above."""
    if ftype == 0:
        return row
    out = bytearray(row)
    n = len(out)
    if ftype == 1:
        for i in range(bpp, n):
            out[i] = (out[i] + out[i - bpp]) & 255
    elif ftype == 2:
        for i in range(n):
            out[i] = (out[i] + prev[i]) & 255
    elif ftype == 3:
        for i in range(n):
            left = out[i - bpp] if i >= bpp else 0
            out[i] = (out[i] + ((left + prev[i]) >> 1)) & 255
    elif ftype == 4:
        for i in range(n):
            a = out[i - bpp] if i >= bpp else 0
            c = prev[i - bpp] if i >= bpp else 0
            out[i] = (out[i] + paeth(a, prev[i], c)) & 255
    else:
        raise ValueError(f"unknown filter type {ftype}")
    return bytes(out)


def png_problem(data):
    """None if data is a valid, non-blank PNG larger than 100x100, else what is wrong."""
    if data[:8] != PNG_SIG:
        return "no PNG signature"
    pos, chunks = 8, []
    while pos + 12 <= len(data):
        (length,) = struct.unpack(">I", data[pos:pos + 4])
        ctype, body = data[pos + 4:pos + 8], data[pos + 8:pos + 8 + length]
        crc = data[pos + 8 + length:pos + 12 + length]
        if len(body) < length or len(crc) < 4:
            return f"truncated {ctype!r} chunk"
        if zlib.crc32(ctype + body) != struct.unpack(">I", crc)[0]:
            return f"bad CRC in the {ctype.decode('latin-1')} chunk"
        chunks.append((ctype, body))
        pos += 12 + length
        if ctype == b"IEND":
            break
    if not chunks or chunks[0][0] != b"IHDR" or len(chunks[0][1]) != 13:
        return "the first chunk is not a 13-byte IHDR"
    if chunks[-1][0] != b"IEND":
        return "no IEND chunk"
    w, h, depth, ctype, _, _, interlace = struct.unpack(">IIBBBBB", chunks[0][1])
    if w <= 100 or h <= 100:
        return f"{w}x{h} pixels (want both > 100)"
    if ctype not in CHANNELS:
        return f"unknown colour type {ctype}"
    idat = b"".join(b for t, b in chunks if t == b"IDAT")
    if not idat:
        return "no IDAT data"
    try:
        raw = zlib.decompress(idat)
    except zlib.error as e:
        return f"IDAT does not inflate: {e}"
    bits = depth * CHANNELS[ctype]
    stride, bpp = (w * bits + 7) // 8, max(1, bits // 8)
    if interlace:  # Adam7: the sub-images are not split out; fall back to distinct bytes
        return None if len(set(raw)) >= 2 else "blank (one byte value in the pixel data)"
    if len(raw) < h * (stride + 1):
        return f"IDAT inflates to {len(raw)} bytes, {h * (stride + 1)} expected for {w}x{h}"
    prev, first = bytes(stride), None
    for y in range(h):
        line = raw[y * (stride + 1):(y + 1) * (stride + 1)]
        try:
            prev = unfilter(line[0], line[1:], prev, bpp)
        except ValueError as e:
            return str(e)
        if first is None:
            first = prev[:bpp]
        if prev != first * (stride // bpp) + first[:stride % bpp]:
            return None  # two distinct pixel values: not blank
    return "blank (every pixel has the same value)"


class Page(HTMLParser):
    def __init__(self):
        super().__init__()
        self.imgs, self.tds, self.external, self.text = [], [], [], []
        self.table, self.headers, self.col, self.row = None, {}, 0, None
        self.in_th = self.in_td = None
        self.fig_depth, self.fig_has_caption, self.fig_imgs = 0, False, []
        self.body_text = []

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        for key in ("src", "href"):
            v = (a.get(key) or "").strip()
            if v and not (v.startswith("data:") or v.startswith("#")):
                self.external.append(f"<{tag} {key}={v[:60]!r}>")
        if tag in ("link", "script", "iframe", "object", "embed"):
            self.external.append(f"<{tag}> element")
        if tag == "figure":
            self.fig_depth, self.fig_has_caption, self.fig_imgs = 1, False, []
        elif tag == "figcaption" and self.fig_depth:
            self.fig_has_caption = True
        elif tag == "img":
            self.imgs.append({"src": a.get("src") or "", "alt": (a.get("alt") or "").strip(),
                              "in_figure": bool(self.fig_depth), "captioned": False})
            if self.fig_depth:
                self.fig_imgs.append(self.imgs[-1])
        elif tag == "table":
            self.table = a.get("id") or f"table #{len(self.headers) + 1}"
            self.headers[self.table] = []
        elif tag == "tr":
            self.col, self.row = 0, None
        elif tag == "th":
            self.in_th = []
        elif tag == "td":
            self.in_td = {"cls": (a.get("class") or "").split(), "title": a.get("title") or "", "text": [],
                          "table": self.table, "col": self.col}

    def handle_endtag(self, tag):
        if tag == "figure" and self.fig_depth:
            for img in self.fig_imgs:
                img["captioned"] = self.fig_has_caption
            self.fig_depth = 0
        elif tag == "th" and self.in_th is not None:
            self.headers.setdefault(self.table, []).append("".join(self.in_th).strip())
            self.in_th, self.col = None, self.col + 1
        elif tag == "td" and self.in_td is not None:
            self.in_td["text"] = "".join(self.in_td["text"]).strip()
            if self.in_td["col"] == 0:
                self.row = self.in_td["text"]
            self.in_td["row"] = self.row
            self.tds.append(self.in_td)
            self.in_td, self.col = None, self.col + 1

    def handle_data(self, data):
        self.text.append(data)
        if self.in_th is not None:
            self.in_th.append(data)
        if self.in_td is not None:
            self.in_td["text"].append(data)


def regime_names(outdir, argv):
    candidates = [argv[2]] if len(argv) > 2 else [os.path.join(outdir, "report_data.json")]
    manifest = None
    try:
        with open(os.path.join(outdir, "manifest.json"), encoding="utf-8") as f:
            manifest = json.load(f)
        candidates.append(manifest.get("source", ""))
    except (OSError, ValueError):
        pass
    for path in candidates:
        if path and os.path.isfile(path):
            try:
                with open(path, encoding="utf-8") as f:
                    return [str(g.get("name")) for g in json.load(f).get("regimes") or []], path
            except (OSError, ValueError, AttributeError) as e:
                return None, f"{path}: {e}"
        if len(argv) > 2:
            return None, f"{path}: not found"
    if manifest is not None:
        return list(manifest.get("regimes") or []), "manifest.json"
    return None, "no report_data.json and no manifest.json"


def main(argv):
    if len(argv) not in (2, 3):
        print("usage: check_report.py OUTDIR [report_data.json]", file=sys.stderr)
        return 2
    outdir, problems = argv[1], []
    try:
        with open(os.path.join(outdir, "report.html"), encoding="utf-8") as f:
            page_src = f.read()
    except OSError as e:
        print(f"check_report: {e}")
        return 1
    page = Page()
    page.feed(page_src)
    page.close()
    for k, img in enumerate(page.imgs, 1):
        where = f"image {k} ({img['alt'] or 'no alt'})"
        if not img["alt"]:
            problems.append(f"{where}: no alt text")
        if not img["captioned"]:
            problems.append(f"{where}: not in a <figure> with a <figcaption>")
        prefix = "data:image/png;base64,"
        if not img["src"].startswith(prefix):
            problems.append(f"{where}: src is not a data:image/png;base64 payload")
            continue
        try:
            data = base64.b64decode(img["src"][len(prefix):], validate=True)
        except (binascii.Error, ValueError) as e:
            problems.append(f"{where}: base64 does not decode: {e}")
            continue
        bad = png_problem(data)
        if bad:
            problems.append(f"{where}: {bad}")
    problems += [f"external resource: {e}" for e in page.external]
    nnum = 0
    for td in page.tds:
        hdr = page.headers.get(td["table"], [])
        col = hdr[td["col"]] if td["col"] < len(hdr) else f"column {td['col'] + 1}"
        where = f"table '{td['table']}', row '{td['row']}', column '{col}'"
        if "num" in td["cls"]:
            nnum += 1
            try:
                v = float(td["text"])
                if not math.isfinite(v):
                    problems.append(f"{where}: numeric cell {td['text']!r} is not finite")
            except ValueError:
                problems.append(f"{where}: numeric cell {td['text']!r} is not a number")
        if "undetermined" in td["cls"] and not td["title"].strip():
            problems.append(f"{where}: 'not determined' without a reason")
        if "na" in td["cls"] and "paper" not in td["cls"]:
            problems.append(f"{where}: n/a in a value demcheck computes ({td['title'] or 'no reason given'})")
    md = os.path.join(outdir, "report.md")
    if not os.path.isfile(md) or os.path.getsize(md) == 0:
        problems.append("report.md is missing or empty")
    names, source = regime_names(outdir, argv)
    if names is None:
        problems.append(f"cannot read the regime names: {source}")
    else:
        visible = "".join(page.text)
        problems += [f"regime '{n}' (from {source}) is not mentioned in report.html" for n in names if n not in visible]
    for p in problems:
        print(f"check_report: {p}")
    print(f"{len(page.imgs)} plots, {nnum} numeric cells checked"
          + (f"; {len(problems)} problems" if problems else "; all checks pass"))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
