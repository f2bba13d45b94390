#!/usr/bin/env python3
"""Write an FMU's documentation/index.html from its modelDescription.xml and docs/model.md.

The page has what a tool user who opens the FMU needs: what the model is, its coordinates and
signs, its equations and timing (the model's own section of docs/model.md, the second-level
heading whose title ends in "(<model identifier>)", taken whole), every parameter, input and
output with its unit, start value, range, meaning and declared dependencies (from the model
description), the capabilities (the CoSimulation attributes, and docs/model.md's "Capabilities"),
and how to couple it (docs/model.md's "Coupling"). Both sources are the ones the build uses, so the
page cannot drift from them; a section that is missing is an error, not an empty page.

docs/model.md is read as plain Markdown of a small subset (headings, paragraphs, "-" and "1."
lists, tables, fenced code, block quotes, `code`, **bold**, *italic*, [links](#anchor)). The
output is plain XHTML (well-formed XML), the same bytes for the same inputs.

An FMI 3.0 model description (fmiVersion="3.0", written by gen_fmi3.py) gives the FMI 3.0 page:
its variables by their FMI 3.0 names, an array as one row with its dimension (``Float64[23]``),
the dependencies of its <ModelStructure> (value references), its instantiation token, the FMI
3.0 CoSimulation attributes, the sources listed in its build description (the optional fifth
argument, sources/buildDescription.xml) and docs/model.md's "FMI 3.0" part of "Using the FMUs".

Usage: gen_fmu_doc.py modelDescription.xml docs/model.md OUT.html MODEL_IDENTIFIER [buildDescription.xml]
"""
from __future__ import annotations

import html
import re
import sys

from lxml import etree

COMMON = "Using the FMUs"                   # the second-level section every page includes ...
COMMON_PARTS = ("Capabilities", "Coupling")  # ... these two parts of it
CAPABILITY_ATTRIBUTES = (
    "modelIdentifier", "needsExecutionTool", "canHandleVariableCommunicationStepSize", "canInterpolateInputs",
    "maxOutputDerivativeOrder", "canRunAsynchronuously", "canBeInstantiatedOnlyOncePerProcess",
    "canNotUseMemoryManagementFunctions", "canGetAndSetFMUstate", "canSerializeFMUstate",
    "providesDirectionalDerivative")
FMI3_PART = "FMI 3.0"                      # the part of COMMON only the FMI 3.0 pages include
FMI3_CAPABILITY_ATTRIBUTES = (
    "modelIdentifier", "needsExecutionTool", "canHandleVariableCommunicationStepSize", "maxOutputDerivativeOrder",
    "canBeInstantiatedOnlyOncePerProcess", "canGetAndSetFMUState", "canSerializeFMUState",
    "providesDirectionalDerivatives", "providesAdjointDerivatives", "providesPerElementDependencies",
    "hasEventMode", "providesIntermediateUpdate", "mightReturnEarlyFromDoStep", "canReturnEarlyAfterIntermediateUpdate",
    "providesEvaluateDiscreteStates")
FMI3_TYPES = ("Float32", "Float64", "Int8", "UInt8", "Int16", "UInt16", "Int32", "UInt32", "Int64", "UInt64",
              "Boolean", "String", "Binary", "Enumeration", "Clock")

CSS = """body { font-family: sans-serif; max-width: 62em; margin: 2em auto; padding: 0 1em; line-height: 1.45; }
table { border-collapse: collapse; margin: 0.8em 0; }
th, td { border: 1px solid #bbb; padding: 0.2em 0.5em; text-align: left; vertical-align: top; }
th { background: #eee; }
pre { background: #f6f6f6; padding: 0.6em; overflow-x: auto; }
code { background: #f3f3f3; }
nav li { margin: 0.1em 0; }"""


# ------------------------------------------------------------------ Markdown (the subset) ----

def slug(title: str) -> str:
    """GitHub's anchor of a heading: lower case, punctuation dropped, spaces to hyphens."""
    s = re.sub(r"[^\w\- ]", "", title.strip().lower())
    return s.replace(" ", "-")


def inline(text: str, anchors: set[str]) -> str:
    """Inline Markdown to XHTML; links to anchors outside the page become plain text."""
    parts = re.split(r"(`[^`]+`)", text)
    out = []
    for p in parts:
        if p.startswith("`") and p.endswith("`") and len(p) > 1:
            out.append(f"<code>{html.escape(p[1:-1], quote=False)}</code>")
            continue
        p = html.escape(p, quote=False)

        def link(m: re.Match) -> str:
            label, target = m.group(1), m.group(2)
            if target.startswith("#"):
                return f'<a href="{target}">{label}</a>' if target[1:] in anchors else label
            return f'<a href="{html.escape(target)}">{label}</a>'
        p = re.sub(r"\[([^\]]+)\]\(([^)\s]+)\)", link, p)
        p = re.sub(r"\*\*(\S(?:.*?\S)?)\*\*", r"<strong>\1</strong>", p)
        p = re.sub(r"(?<![\*\w])\*(\S(?:.*?\S)?)\*(?![\*\w])", r"<em>\1</em>", p)
        out.append(p)
    return "".join(out)


def split_row(line: str) -> list[str]:
    return [c.strip() for c in line.strip().strip("|").split("|")]


def markdown(lines: list[str], anchors: set[str], shift: int = 0) -> list[str]:
    """Blocks of the Markdown subset to XHTML lines; headings are shifted down by `shift` levels."""
    out: list[str] = []
    i = 0
    while i < len(lines):
        line = lines[i]
        if not line.strip():
            i += 1
        elif line.startswith("```"):
            j = i + 1
            while j < len(lines) and not lines[j].startswith("```"):
                j += 1
            if j == len(lines):
                raise ValueError(f"unclosed code block at line {i + 1}")
            out.append("<pre>" + html.escape("\n".join(lines[i + 1:j]), quote=False) + "</pre>")
            i = j + 1
        elif m := re.match(r"(#{1,6}) (.*)", line):
            level = min(6, len(m.group(1)) + shift)
            out.append(f'<h{level} id="{slug(m.group(2))}">{inline(m.group(2), anchors)}</h{level}>')
            i += 1
        elif line.startswith("|"):
            rows = []
            while i < len(lines) and lines[i].startswith("|"):
                rows.append(split_row(lines[i]))
                i += 1
            if len(rows) < 2 or not all(re.fullmatch(r":?-+:?", c) for c in rows[1]):
                raise ValueError(f"table without a header separator near line {i}")
            if any(len(r) != len(rows[0]) for r in rows):
                raise ValueError(f"table rows of unequal length near line {i} (a '|' inside a cell?)")
            out.append("<table>")
            out.append("<tr>" + "".join(f"<th>{inline(c, anchors)}</th>" for c in rows[0]) + "</tr>")
            for r in rows[2:]:
                out.append("<tr>" + "".join(f"<td>{inline(c, anchors)}</td>" for c in r) + "</tr>")
            out.append("</table>")
        elif re.match(r"(- |\d+\. )", line):
            tag = "ul" if line.startswith("- ") else "ol"
            items: list[str] = []
            while i < len(lines) and (re.match(r"(- |\d+\. )", lines[i]) or
                                      (lines[i].startswith("  ") and items)):
                if lines[i].startswith("  "):
                    items[-1] += " " + lines[i].strip()
                else:
                    items.append(re.sub(r"^(- |\d+\. )", "", lines[i]))
                i += 1
            out.append(f"<{tag}>" + "".join(f"<li>{inline(t, anchors)}</li>" for t in items) + f"</{tag}>")
        elif line.startswith(">"):
            quote = []
            while i < len(lines) and lines[i].startswith(">"):
                quote.append(lines[i].lstrip(">").strip())
                i += 1
            out.append(f"<blockquote><p>{inline(' '.join(quote), anchors)}</p></blockquote>")
        else:
            para = []
            while i < len(lines) and lines[i].strip() and not re.match(r"(```|#{1,6} |\||- |\d+\. |>)", lines[i]):
                para.append(lines[i].strip())
                i += 1
            out.append(f"<p>{inline(' '.join(para), anchors)}</p>")
    return out


def sections(text: str) -> dict[str, list[str]]:
    """Second-level sections of the document: title -> its lines (sub-headings included)."""
    out: dict[str, list[str]] = {}
    current = None
    fence = False
    for line in text.splitlines():
        fence ^= line.startswith("```")
        if not fence and line.startswith("## "):
            current = line[3:].strip()
            out[current] = []
        elif current is not None:
            out[current].append(line)
    return out


def parts(lines: list[str]) -> dict[str, list[str]]:
    """Third-level parts of one section: title -> its lines, heading included."""
    out: dict[str, list[str]] = {}
    current = None
    fence = False
    for line in lines:
        fence ^= line.startswith("```")
        if not fence and line.startswith("### "):
            current = line[4:].strip()
            out[current] = [line]
        elif current is not None:
            out[current].append(line)
    return out


def headings(lines: list[str]) -> list[str]:
    fence, out = False, []
    for line in lines:
        fence ^= line.startswith("```")
        if not fence and (m := re.match(r"#{1,6} (.*)", line)):
            out.append(m.group(1))
    return out


# ------------------------------------------------------------------ the model description ----

def unit_of(sv, typedefs) -> tuple[str, str]:
    """(unit, display unit) of a ScalarVariable, from its own attributes or its declared type."""
    t = next(c for c in sv if isinstance(c.tag, str))
    unit, display = t.get("unit"), t.get("displayUnit")
    dt = typedefs.get(t.get("declaredType"))
    if dt is not None:
        tt = next(c for c in dt if isinstance(c.tag, str))
        unit = unit or tt.get("unit")
        display = display or tt.get("displayUnit")
    return unit or "", display or ""


def is_fmi3(root) -> bool:
    return root.get("fmiVersion", "").startswith("3")


def unit_of3(v, typedefs) -> tuple[str, str]:
    """(unit, display unit) of an FMI 3.0 variable, from its own attributes or its declared type."""
    unit, display = v.get("unit"), v.get("displayUnit")
    dt = typedefs.get(v.get("declaredType"))
    if dt is not None:
        unit = unit or dt.get("unit")
        display = display or dt.get("displayUnit")
    return unit or "", display or ""


def variables3(root) -> list[dict]:
    """The variables of an FMI 3.0 model description; an array's type shows its dimensions."""
    tdefs = root.find("TypeDefinitions")
    typedefs = {t.get("name"): t for t in (tdefs if tdefs is not None else []) if isinstance(t.tag, str)}
    vs = [v for v in root.find("ModelVariables") if isinstance(v.tag, str) and v.tag in FMI3_TYPES]
    names = {v.get("valueReference"): v.get("name") for v in vs}
    deps = {}
    structure = root.find("ModelStructure")
    for u in (structure.findall("Output") if structure is not None else []):
        d = u.get("dependencies")
        deps[u.get("valueReference")] = None if d is None else [names[k] for k in d.split()]
    out = []
    for v in vs:
        dims = [d.get("start") or "?" for d in v.findall("Dimension")]
        unit, display = unit_of3(v, typedefs)
        out.append(dict(name=v.get("name"), causality=v.get("causality", "local"),
                        variability=v.get("variability", "continuous"),
                        type=v.tag + "".join(f"[{n}]" for n in dims), unit=unit, display=display,
                        start=v.get("start", ""), min=v.get("min", ""), max=v.get("max", ""),
                        description=v.get("description", ""), depends=deps.get(v.get("valueReference"), "n/a")))
    return out


def variables(root) -> list[dict]:
    if is_fmi3(root):
        return variables3(root)
    typedefs = {t.get("name"): t for t in root.iter("SimpleType")}
    svs = root.find("ModelVariables").findall("ScalarVariable")
    names = [sv.get("name") for sv in svs]
    deps = {}
    outputs = root.find("ModelStructure/Outputs")
    for u in (outputs if outputs is not None else []):
        d = u.get("dependencies")
        deps[int(u.get("index"))] = None if d is None else [names[int(k) - 1] for k in d.split()]
    out = []
    for index, sv in enumerate(svs, 1):
        t = next(c for c in sv if isinstance(c.tag, str))
        unit, display = unit_of(sv, typedefs)
        out.append(dict(name=sv.get("name"), causality=sv.get("causality", "local"),
                        variability=sv.get("variability", "continuous"), type=t.tag, unit=unit, display=display,
                        start=t.get("start", ""), min=t.get("min", ""), max=t.get("max", ""),
                        description=sv.get("description", ""), depends=deps.get(index, "n/a")))
    return out


def cell(x: str) -> str:
    return f"<td>{html.escape(x, quote=False)}</td>"


def unit_cell(v: dict) -> str:
    u = v["unit"]
    shown = f"{u} (display {v['display']})" if v["display"] else u
    return f'<td class="unit">{html.escape(shown, quote=False)}</td>'


def variable_tables(vs: list[dict]) -> list[str]:
    out = []
    groups = [("Parameters", lambda v: v["causality"] in ("parameter", "calculatedParameter")),
              ("Inputs", lambda v: v["causality"] == "input"),
              ("Outputs", lambda v: v["causality"] == "output"),
              ("Other variables", lambda v: v["causality"] not in ("parameter", "calculatedParameter", "input", "output"))]
    for title, keep in groups:
        rows = [v for v in vs if keep(v)]
        if not rows:
            continue
        out.append(f'<h3 id="variables-{slug(title)}">{title} ({len(rows)})</h3>')
        if title == "Parameters":
            out.append("<table><tr><th>name</th><th>unit</th><th>variability</th><th>type</th><th>start</th>"
                       "<th>min</th><th>max</th><th>meaning</th></tr>")
            for v in rows:
                out.append(f'<tr class="variable parameter">{cell(v["name"])}{unit_cell(v)}{cell(v["variability"])}'
                           f'{cell(v["type"])}{cell(v["start"])}{cell(v["min"])}{cell(v["max"])}'
                           f'{cell(v["description"])}</tr>')
        elif title == "Outputs":
            out.append("<table><tr><th>name</th><th>unit</th><th>type</th><th>meaning</th>"
                       "<th>depends at the same instant on</th></tr>")
            for v in rows:
                d = v["depends"]
                dep = "every input (not declared)" if d is None else ", ".join(d) if d else "no input"
                out.append(f'<tr class="variable output">{cell(v["name"])}{unit_cell(v)}{cell(v["type"])}'
                           f'{cell(v["description"])}<td class="depends">{html.escape(dep, quote=False)}</td></tr>')
        else:
            out.append("<table><tr><th>name</th><th>unit</th><th>type</th><th>start</th><th>meaning</th></tr>")
            for v in rows:
                out.append(f'<tr class="variable {v["causality"]}">{cell(v["name"])}{unit_cell(v)}{cell(v["type"])}'
                           f'{cell(v["start"])}{cell(v["description"])}</tr>')
        out.append("</table>")
    return out


# ------------------------------------------------------------------ the page ----

def page(md_path: str, doc_path: str, identifier: str, build_path: str | None = None) -> str:
    root = etree.parse(md_path).getroot()
    fmi3 = is_fmi3(root)
    cs = root.find("CoSimulation")
    if cs is None or cs.get("modelIdentifier") != identifier:
        raise ValueError(f"{md_path}: CoSimulation modelIdentifier is not {identifier!r}")
    with open(doc_path, encoding="utf-8") as fh:
        doc = sections(fh.read())
    own = [t for t in doc if t.endswith(f"({identifier})")]
    if len(own) != 1:
        raise ValueError(f"{doc_path}: needs one second-level section titled '... ({identifier})', found {own}")
    common = parts(doc.get(COMMON, []))
    missing = [p for p in COMMON_PARTS + ((FMI3_PART,) if fmi3 else ()) if p not in common]
    if missing:
        raise ValueError(f"{doc_path}: section '{COMMON}' lacks {missing}")
    model_lines = [f"## {own[0]}"] + doc[own[0]]
    anchors = {slug(h) for h in headings(model_lines)} | {"variables", "capabilities", "coupling"}
    if anchors & {"variables", "capabilities", "coupling"} != {"variables", "capabilities", "coupling"} or \
            len(anchors) != len(headings(model_lines)) + 3:
        raise ValueError(f"{doc_path}: headings of '{own[0]}' repeat, or clash with the page's own")

    name = root.get("modelName", identifier)
    head = [("model identifier", identifier), ("FMI version", root.get("fmiVersion", "")),
            ("version", root.get("version", "")),
            ("instantiation token", root.get("instantiationToken", "")) if fmi3 else ("GUID", root.get("guid", "")),
            ("generated", root.get("generationDateAndTime", "")), ("generation tool", root.get("generationTool", "")),
            ("author", root.get("author", "")), ("license", root.get("license", ""))]
    out = ['<?xml version="1.0" encoding="UTF-8"?>', "<!DOCTYPE html>",
           '<html xmlns="http://www.w3.org/1999/xhtml" lang="en">', "<head>", '<meta charset="utf-8"/>',
           f"<title>{html.escape(name)}: documentation</title>", f"<style>{CSS}</style>", "</head>", "<body>",
           f"<h1>{html.escape(name)}</h1>", f"<p>{html.escape(root.get('description', ''), quote=False)}</p>",
           "<table>" + "".join(f"<tr><th>{k}</th>{cell(v)}</tr>" for k, v in head if v) + "</table>",
           "<p>This page is generated from the FMU's modelDescription.xml and the project's model "
           "document (docs/model.md in the railfmu repository) when the FMU is built.</p>",
           "<nav><h2>Contents</h2><ul>",
           f'<li><a href="#{slug(own[0])}">The model</a></li>',
           '<li><a href="#variables">Variables: parameters, inputs, outputs</a></li>',
           '<li><a href="#capabilities">Capabilities</a></li>',
           '<li><a href="#coupling">Coupling</a></li>', "</ul></nav>"]
    out += markdown(model_lines, anchors)

    out.append('<h2 id="variables">Variables</h2>')
    out.append("<p>Every variable of the model description, in its order; SI units (a display unit, "
               "where given, is what a tool may show).</p>")
    out += variable_tables(variables(root))

    out.append('<h2 id="capabilities">Capabilities</h2>')
    attributes = FMI3_CAPABILITY_ATTRIBUTES if fmi3 else CAPABILITY_ATTRIBUTES
    out.append("<table><tr><th>CoSimulation attribute</th><th>value</th></tr>"
               + "".join(f"<tr>{cell(a)}{cell(cs.get(a))}</tr>" for a in attributes if cs.get(a) is not None)
               + "</table>")
    cats = [(c.get("name"), c.get("description", "")) for c in root.iter("Category")]
    if cats:
        out.append("<table><tr><th>log category</th><th>what</th></tr>"
                   + "".join(f"<tr>{cell(n)}{cell(d)}</tr>" for n, d in cats) + "</table>")
    de = root.find("DefaultExperiment")
    if de is not None:
        out.append("<p>Default experiment: " + html.escape(", ".join(f"{k} = {v}" for k, v in de.attrib.items()),
                                                           quote=False) + ".</p>")
    srcs = [f.get("name") for f in cs.iter("File")]
    if build_path is not None:
        srcs += [f.get("name") for f in etree.parse(build_path).getroot().iter("SourceFile")]
    if srcs:
        out.append("<p>C sources (in <code>sources/</code>, to build the FMU on another platform): "
                   + ", ".join(f"<code>{html.escape(s)}</code>" for s in srcs) + ".</p>")
    if fmi3:
        out.append("<p>This is the FMI 3.0 FMU of the model. The capabilities are written for its FMI 2.0 "
                   "interface (the same model code, stepper and checks); what differs in FMI 3.0 follows them.</p>")
    out += markdown(common["Capabilities"][1:], anchors)
    if fmi3:
        out.append('<h3 id="fmi-30">FMI 3.0</h3>')
        out += markdown(common[FMI3_PART][1:], anchors)

    out.append('<h2 id="coupling">Coupling</h2>')
    out += markdown(common["Coupling"][1:], anchors)
    out += ["</body>", "</html>", ""]
    return "\n".join(out)


def main(argv: list[str]) -> int:
    if len(argv) not in (4, 5):
        sys.exit(__doc__)
    md_path, doc_path, out_path, identifier = argv[:4]
    try:
        text = page(md_path, doc_path, identifier, argv[4] if len(argv) == 5 else None)
        etree.fromstring(text.encode("utf-8"))  # well-formed, or no page
    except (ValueError, etree.XMLSyntaxError) as exc:
        sys.exit(f"gen_fmu_doc.py: {exc}")
    with open(out_path, "w", encoding="utf-8") as fh:
        fh.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
