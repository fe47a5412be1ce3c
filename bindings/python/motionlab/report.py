"""The figure report: our figures and tables beside what the papers show.

Written by :func:`motionlab.figures.run` as ``index.html`` and ``report.md``.

>>> from motionlab import report
>>> report.compare_row([0.5, 1.0], [0.25, 1.0])
['0.5 (paper 0.25, ×2)', '1 (paper 1, ×1)']
"""
from __future__ import annotations

import datetime
import html
import platform
from pathlib import Path
from typing import List


def paper_title(paper: str) -> str:
    """The heading of a paper's section: the ``TITLE`` its package declares
    (``motionlab.papers``), else the paper's name.

    >>> from motionlab import report
    >>> report.paper_title("p004")
    'Complementarity time stepping and kinodynamic RRT (seed 004)'
    >>> report.paper_title("p999")
    'p999'
    """
    from . import papers

    return papers.info(paper).title if paper in papers.names() else paper


def _num(v):
    try:
        return float(v)
    except (TypeError, ValueError):
        return None


def _fmt(v):
    x = _num(v)
    return f"{x:.4g}" if x is not None else str(v)


def compare_row(ours, paper):
    """Cells 'ours (paper p, ×ratio)' for numeric pairs."""
    out = []
    for a, b in zip(ours, paper):
        fa, fb = _num(a), _num(b)
        if fa is not None and fb is not None and fb != 0:
            out.append(f"{fa:.4g} (paper {fb:.4g}, ×{fa / fb:.3g})")
        else:
            out.append(f"{_fmt(a)} (paper {_fmt(b)})")
    return out


def _md_table(columns, rows):
    lines = ["| " + " | ".join(map(str, columns)) + " |", "|" + "---|" * len(columns)]
    for r in rows:
        lines.append("| " + " | ".join(_fmt(v) for v in r) + " |")
    return "\n".join(lines)


def _html_table(columns, rows):
    head = "".join(f"<th>{html.escape(str(c))}</th>" for c in columns)
    body = "".join("<tr>" + "".join(f"<td>{html.escape(_fmt(v))}</td>" for v in r) + "</tr>" for r in rows)
    return f"<table><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"


def write(results: List, out: Path, quick: bool = False, formats=("png",)) -> None:
    """Writes report.md and index.html for the produced items."""
    out = Path(out)
    stamp = datetime.datetime.now().strftime("%Y-%m-%d %H:%M")
    md = [f"# motionlab figure report", "",
          f"Generated {stamp} on {platform.node() or 'this machine'} "
          f"({'quick sizes' if quick else 'full size'}). Each item shows what the paper has and what we made; "
          "values marked as our choice are parameters the paper does not give.", ""]
    hp = ["<!doctype html><html><head><meta charset='utf-8'><title>motionlab figure report</title>",
          "<style>body{font-family:sans-serif;max-width:1100px;margin:auto;padding:1em}"
          "img{max-width:100%;border:1px solid #ccc}table{border-collapse:collapse;margin:.5em 0}"
          "td,th{border:1px solid #bbb;padding:3px 8px;text-align:right}td:first-child{text-align:left}th{background:#eee}"
          ".paper{color:#444;font-style:italic}.item{margin-bottom:2.5em}</style></head><body>",
          "<h1>motionlab figure report</h1>", f"<p>{html.escape(md[2])}</p>"]
    by_paper = {}
    for r in results:
        by_paper.setdefault(r.item.paper, []).append(r)
    for paper, rs in by_paper.items():
        title = paper_title(paper)
        md += [f"## {paper}: {title}", ""]
        hp.append(f"<h2>{html.escape(paper)}: {html.escape(title)}</h2>")
        # The claims table opens the paper's section: what holds, before the detail.
        rs = sorted(rs, key=lambda r: r.item.kind != "claims")
        for r in rs:
            if r.item.kind == "claims":
                md += _claims_md(r)
                hp.append(_claims_html(r))
                continue
            it = r.item
            label = f"{'Figure' if it.kind == 'fig' else 'Table'} {it.number} ({it.slug.replace('_', ' ')})"
            md += [f"### {label}", "", f"*Paper:* {it.paper_says}", ""]
            hp.append(f"<div class='item'><h3>{html.escape(label)}</h3>"
                      f"<p class='paper'>Paper: {html.escape(it.paper_says)}</p>")
            if it.kind == "fig":
                md += [f"![{it.name}]({r.path.name})", ""]
                hp.append(f"<img src='{html.escape(r.path.name)}' alt='{html.escape(it.name)}'>")
                vec = [f for f in formats if f != "png"]
                if vec:
                    names = [r.path.with_suffix("." + f).name for f in vec]
                    md += ["Vector: " + ", ".join(f"[{n}]({n})" for n in names), ""]
                    hp.append("<p>Vector: " + ", ".join(
                        f"<a href='{html.escape(n)}'>{html.escape(n)}</a>" for n in names) + "</p>")
            else:
                t = r.table
                md += ["Ours:", "", _md_table(t.columns, t.rows), ""]
                hp.append("<p>Ours:</p>" + _html_table(t.columns, t.rows))
                if t.paper:
                    md += ["Paper:", "", _md_table(t.paper["columns"], t.paper["rows"]), ""]
                    hp.append("<p>Paper:</p>" + _html_table(t.paper["columns"], t.paper["rows"]))
                    diff = _differences(t)
                    if diff:
                        md += [f"Differences: {diff}", ""]
                        hp.append(f"<p>Differences: {html.escape(diff)}</p>")
                md += [f"Data: [{r.path.name}]({r.path.name})", ""]
                hp.append(f"<p>Data: <a href='{html.escape(r.path.name)}'>{html.escape(r.path.name)}</a></p>")
            if r.notes:
                md += [f"*Ours:* {r.notes}", ""]
                hp.append(f"<p>Ours: {html.escape(r.notes)}</p>")
            extra = f"{r.seconds * 1000:.0f} ms" + (f", {r.backend}" if r.backend else "")
            md += [f"<sub>{extra}</sub>", ""]
            hp.append(f"<p><small>{html.escape(extra)}</small></p></div>")
    hp.append("</body></html>")
    (out / "report.md").write_text("\n".join(md), encoding="utf-8")
    (out / "index.html").write_text("\n".join(hp), encoding="utf-8")


def _verdict_counts(rows) -> str:
    counts = {}
    for row in rows:
        counts[row[3]] = counts.get(row[3], 0) + 1
    return ", ".join(f"{n} {v}" for v, n in counts.items())


def _claims_md(r) -> list:
    t = r.table
    return ([f"### Claims of {r.item.paper}", "",
             f"Each claim of the paper beside the value this run measured ({_verdict_counts(t.rows)}).", "",
             _md_table(t.columns, t.rows), ""]
            + ([f"*Ours:* {t.notes}", ""] if t.notes else [])
            + [f"Data: [{r.path.name}]({r.path.name})", ""])


def _claims_html(r) -> str:
    t = r.table
    return (f"<div class='item'><h3>Claims of {html.escape(r.item.paper)}</h3>"
            f"<p>Each claim of the paper beside the value this run measured "
            f"({html.escape(_verdict_counts(t.rows))}).</p>" + _html_table(t.columns, t.rows)
            + (f"<p>Ours: {html.escape(t.notes)}</p>" if t.notes else "")
            + f"<p>Data: <a href='{html.escape(r.path.name)}'>{html.escape(r.path.name)}</a></p></div>")


def _differences(t) -> str:
    """Compares each of our rows having the paper's columns with the paper's first row."""
    pc = t.paper["columns"]
    idx = [t.columns.index(c) for c in pc if c in t.columns]
    if len(idx) != len(pc) or not t.paper["rows"]:
        return ""
    parts = []
    if len(t.paper["rows"]) == len(t.rows) and len(t.rows) > 1:
        pairs = list(zip(t.rows, t.paper["rows"]))
        same = all(_num(r[i]) == _num(p[j]) for r, p in pairs for j, i in enumerate(idx))
        return "none: identical values." if same else "values differ, see the two tables."
    for r in t.rows:
        cells = compare_row([r[i] for i in idx], t.paper["rows"][0])
        parts.append(f"{r[0]}: " + ", ".join(f"{c}={v}" for c, v in zip(pc, cells)))
    return "; ".join(parts)
