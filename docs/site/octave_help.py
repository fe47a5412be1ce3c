"""One documentation page per Octave wrapper, made from its help text.

The help text of ``bindings/octave/inst/ml_*.m`` is the comment block right
after the ``function`` line (what Octave's ``help ml_x`` prints). Its shape is
fixed by the wrappers' convention::

    % ML_NAME  One-line summary.
    %   r = ml_name(a, b)                  <- usage lines, up to the first blank
    %
    %   Free text: arguments, options, the returned struct.
    %
    %   Example:
    %     r = ml_name(1, 2);               <- Octave code
    %
    %   See also ml_other, ml_third.

so it is parsed as text: no Octave is needed. The free text keeps its line
breaks and alignment (it is laid out like a table), hence a literal block.

>>> h = parse_help("function y = ml_f(x)\\n% ML_F  Doubles.\\n%   y = ml_f(x)\\n"
...                "%\\n%   x  any array.\\n%\\n%   Example:\\n%     ml_f(2)   % 4\\n"
...                "%\\n%   See also ml_g.\\n  y = 2 * x;\\nend\\n", "ml_f")
>>> h.summary, h.usage, h.body, h.example, h.see_also
('Doubles.', ['y = ml_f(x)'], 'x  any array.', 'ml_f(2)   % 4', ['ml_g'])
"""
from __future__ import annotations

import re
import textwrap
from dataclasses import dataclass, field
from pathlib import Path


@dataclass
class Help:
    name: str
    summary: str
    usage: list = field(default_factory=list)
    body: str = ""
    example: str = ""
    see_also: list = field(default_factory=list)


def _comment_block(text: str) -> list:
    """The help lines, without their ``%``: the first run of comment lines
    after the ``function`` line (or at the top of a script)."""
    lines = text.splitlines()
    i = 0
    while i < len(lines) and not lines[i].strip():
        i += 1
    if i < len(lines) and lines[i].lstrip().startswith("function"):
        i += 1
    out = []
    while i < len(lines) and lines[i].lstrip().startswith("%"):
        s = lines[i].lstrip()
        out.append(s[2:] if s.startswith("%%") else s[1:])
        i += 1
    return out


def parse_help(text: str, name: str) -> Help:
    """Parse the help block of the wrapper ``name`` (its file's text).

    Raises ValueError naming the wrapper when the block does not open with
    ``NAME  summary`` (upper-case name, two spaces), so that a wrapper whose
    help text went missing fails the docs build instead of a blank page.
    """
    block = _comment_block(text)
    if not block:
        raise ValueError(f"{name}: no help text after the function line")
    m = re.match(r"\s*(\S+)\s+(.*\S)\s*$", block[0])
    if not m or m.group(1).lower() != name.lower():
        raise ValueError(f"{name}: the help text must open with '{name.upper()}  summary', got {block[0]!r}")
    h = Help(name=name, summary=m.group(2))
    rest = textwrap.dedent("\n".join(block[1:])).splitlines()
    # Usage lines: calls of the wrapper, and the lines continuing a call whose
    # parenthesis is still open; the free text starts at the first other line.
    i, depth = 0, 0
    call = re.compile(rf"\b{re.escape(name)}\s*\(")
    while i < len(rest) and rest[i].strip() and (depth > 0 or call.search(rest[i])):
        h.usage.append(rest[i].rstrip())
        depth += rest[i].count("(") - rest[i].count(")")
        i += 1
    h.usage = textwrap.dedent("\n".join(h.usage)).splitlines()
    body, example, see = [], [], []
    target = body
    for ln in rest[i:]:
        s = ln.strip()
        if re.match(r"(Examples?):\s*$", s):
            target = example
            continue
        if s.lower().startswith("see also"):
            target = see
            s = s[len("see also"):]
        if target is see:
            see.append(s)
        else:
            target.append(ln)
    h.body = textwrap.dedent("\n".join(body)).strip("\n")
    h.example = textwrap.dedent("\n".join(example)).strip("\n")
    h.see_also = re.findall(r"\b(ml_\w+)", " ".join(see))
    return h


def _fence(text: str, lang: str) -> str:
    # A fence longer than any backtick run inside, so the text cannot close it.
    n = max([3] + [len(r) + 1 for r in re.findall(r"`+", text)])
    return f"{'`' * n}{lang}\n{text}\n{'`' * n}\n"


def page(h: Help, known: set) -> str:
    """The MyST page of one wrapper; ``known`` are the wrappers that have a page."""
    out = [f"# {h.name}\n", f"{h.summary}\n"]
    if h.usage:
        out.append(_fence("\n".join(h.usage), "octave"))
    if h.body:
        out.append(_fence(h.body, "text"))
    if h.example:
        out.append("## Example\n")
        out.append(_fence(h.example, "octave"))
    if h.see_also:
        links = [f"[{s}]({s}.md)" if s in known else f"`{s}`" for s in h.see_also]
        out.append("See also " + ", ".join(links) + ".\n")
    out.append(f"Source: `bindings/octave/inst/{h.name}.m`.\n")
    return "\n".join(out)


def pages(inst: Path) -> dict:
    """``{file name: MyST text}``: ``<name>.md`` for every ``inst/ml_*.m`` and
    ``index.md``, a table of every wrapper with its summary."""
    files = sorted(inst.glob("ml_*.m"))
    if not files:
        raise ValueError(f"inst: no ml_*.m wrappers in {inst}")
    helps = [parse_help(f.read_text(encoding="utf-8"), f.stem) for f in files]
    known = {h.name for h in helps}
    out = {f"{h.name}.md": page(h, known) for h in helps}
    rows = "\n".join(f"| [{h.name}]({h.name}.md) | {h.summary.replace('|', '/')} |" for h in helps)
    toc = "\n".join(h.name for h in helps)
    out["index.md"] = (
        "# Octave / MATLAB functions\n\n"
        "One page per wrapper in `bindings/octave/inst/`, made from its help text "
        "(the same text `help ml_name` prints in Octave). Add both folders to the path first:\n\n"
        "```octave\naddpath('bindings/octave/inst'); addpath('build/octave');\n```\n\n"
        "Names follow one rule: a Python function `f` is `ml_f`; a class `C` is built by `ml_<c>` "
        "(a struct); a method `m` is `ml_<short>_<m>`. Bad arguments raise errors with the "
        "identifier `motionlab:invalidArgument`.\n\n"
        f"| function | summary |\n| --- | --- |\n{rows}\n\n"
        f"```{{toctree}}\n:hidden:\n:titlesonly:\n\n{toc}\n```\n")
    return out
