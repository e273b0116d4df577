#!/usr/bin/python3
"""Report text from templates in doc/templates/, filled from measured results.

The prose of a report lives in its template; the scripts supply values.  A
placeholder is {REF|FORMAT}: REF names a value (how, the caller's lookup
decides: a case and key, a derived value, ...), FORMAT how to print it (see
FORMATS; default g3).  A value that was not measured prints as "n/a".  A
template may start with an HTML comment (its own description, dropped).
  paragraphs(): blank-line separated paragraphs; one whose first line is
                <!-- if A B ... --> is kept only when have(A), have(B), ...
  sections():   "## NAME" blocks, by NAME
"""
import re


def _range(fmt):
    def f(values):
        v = sorted(values)
        lo, hi = format(v[0], fmt), format(v[-1], fmt)
        return lo if lo == hi else f"{lo}-{hi}"
    return f


FORMATS = {"pct": lambda x: f"{100 * x:+.1f} %", "pct0": lambda x: f"{100 * x:.0f} %", "pct1": lambda x: f"{100 * x:.1f} %", "pct2": lambda x: f"{100 * x:.2f} %",
           "f0": lambda x: f"{x:.0f}", "f1": lambda x: f"{x:.1f}", "f2": lambda x: f"{x:.2f}", "f3": lambda x: f"{x:.3f}",
           "f4": lambda x: f"{x:.4f}", "g3": lambda x: f"{x:.3g}", "g4": lambda x: f"{x:.4g}",
           "e1": lambda x: f"{x:.1e}", "pieces": lambda c: f"{c[0]} + {c[1]}", "text": str,
           "range0": _range(".0f"), "range1": _range(".1f"), "range2": _range(".2f")}

_PLACEHOLDER = re.compile(r"\{([A-Za-z0-9_.:/*\-]+)(?:\|(\w+))?\}")


def nested(value, path):
    """follows a dotted path of keys and list indices ("remnants.0.mass_fraction")"""
    for k in path.split("."):
        if isinstance(value, dict):
            value = value.get(k)
        elif isinstance(value, list) and k.isdigit() and int(k) < len(value):
            value = value[int(k)]
        else:
            return None
    return value


def fill(text, lookup):
    def value(m):
        v = lookup(m.group(1))
        if v is None or (isinstance(v, list) and not v):
            return "n/a"
        return FORMATS[m.group(2) or "g3"](v)
    return _PLACEHOLDER.sub(value, text)


def _body(template):
    return re.sub(r"\A\s*<!--.*?-->\s*", "", template, flags=re.S)


def paragraphs(template, lookup, have=lambda name: True):
    out = []
    for para in re.split(r"\n\s*\n", _body(template)):
        lines = para.strip().splitlines()
        if not lines:
            continue
        if lines[0].startswith("<!-- if "):
            if not all(have(n) for n in lines[0][len("<!-- if "):].rstrip("-> ").split()):
                continue
            lines = lines[1:]
        out.append(fill("\n".join(lines), lookup))
    return out


def sections(template, lookup):
    out = {}
    for block in re.split(r"^## ", _body(template), flags=re.M):
        if block.strip():
            name, _, text = block.partition("\n")
            out[name.strip()] = fill(" ".join(text.split()), lookup)
    return out
