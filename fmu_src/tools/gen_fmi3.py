#!/usr/bin/env python3
"""Derive the FMI 3.0 interface of an FMU from its FMI 2.0 modelDescription.xml, the single source
of truth: names, value references, types, units, start values, ranges and dependencies are read
from it and never written twice.

    gen_fmi3.py md     FMI2_MD OUT.xml MODEL_IDENTIFIER   the FMI 3.0 modelDescription.xml
    gen_fmi3.py build  FMI2_MD OUT.xml MODEL_IDENTIFIER   sources/buildDescription.xml
    gen_fmi3.py header FMI2_MD OUT.h   MODEL_IDENTIFIER   the C tables of the FMI 3.0 layer

The rules (README "FMI 3.0"):
  * Real -> Float64, Integer -> Int32, Boolean -> Boolean; SimpleTypes -> Float64Type/Int32Type/
    BooleanType; units, log categories and the default experiment as they are.
  * An indexed family without a tail, `x[1]` .. `x[n]` (n >= 2), whose value references are
    consecutive and whose type, causality, variability, initial, min and max agree, becomes one
    array `x` of n elements with the value reference of `x[1]` and `<Dimension start="n"/>`;
    the references of x[2] .. x[n] are not FMI 3 variables. If the elements have different
    declared types (q mixes lengths and angles) the array has none, i.e. no unit, and its
    description lists every element's meaning and unit. Everything else stays a scalar with
    its FMI 2 name (`wheelset[1].y`, `load[3].Fz`: structured names, valid in FMI 3 too).
  * ModelStructure: Outputs and InitialUnknowns by value reference; an array is listed once,
    its dependencies the union of its elements'. The per-element dependencies are kept in the
    C header, for fmi3GetVariableDependencies.
"""
from __future__ import annotations

import re
import sys
from dataclasses import dataclass, field
from xml.sax.saxutils import escape, quoteattr

from lxml import etree

TYPE3 = {"Real": "Float64", "Integer": "Int32", "Boolean": "Boolean"}
#: FMI 2 dependenciesKind -> fmi3DependencyKind (fmi3FunctionTypes.h)
KIND3 = {"dependent": "fmi3Dependent", "constant": "fmi3Constant", "fixed": "fmi3Fixed",
         "tunable": "fmi3Tunable", "discrete": "fmi3Discrete"}
FAMILY = re.compile(r"([^\[\]]+)\[(\d+)\]")


@dataclass
class Scalar:
    """One FMI 2 ScalarVariable."""
    index: int              # 1-based position in ModelVariables (FMI 2 ModelStructure refers to it)
    name: str
    vr: int
    attrs: dict             # causality, variability, initial, description
    type: str               # Real, Integer, Boolean
    tattrs: dict            # declaredType, start, min, max, unit, ...


@dataclass
class Var3:
    """One FMI 3 variable: a scalar, or an array of consecutive scalars."""
    name: str
    elems: list = field(default_factory=list)

    @property
    def vr(self) -> int:
        return self.elems[0].vr

    @property
    def is_array(self) -> bool:
        return len(self.elems) > 1


def read_scalars(root) -> list[Scalar]:
    out = []
    for k, sv in enumerate(root.find("ModelVariables").findall("ScalarVariable"), start=1):
        t = next(c for c in sv if isinstance(c.tag, str))
        if t.tag not in TYPE3:
            sys.exit(f"{sv.get('name')}: type {t.tag} has no FMI 3 mapping here")
        out.append(Scalar(k, sv.get("name"), int(sv.get("valueReference")), dict(sv.attrib), t.tag, dict(t.attrib)))
    return out


def group(scalars: list[Scalar]) -> list[Var3]:
    """Scalars into FMI 3 variables, in the FMI 2 order of their first element."""
    families: dict[str, list[Scalar]] = {}
    for s in scalars:
        m = FAMILY.fullmatch(s.name)
        if m:
            families.setdefault(m.group(1), []).append(s)

    def same(a: Scalar, b: Scalar) -> bool:
        keys = ("causality", "variability", "initial")
        return a.type == b.type and all(a.attrs.get(k) == b.attrs.get(k) for k in keys) and \
            all(a.tattrs.get(k) == b.tattrs.get(k) for k in ("min", "max"))

    arrays: dict[int, Var3] = {}   # vr of the first element -> array
    member: set[int] = set()
    for head, items in families.items():
        items = sorted(items, key=lambda s: int(FAMILY.fullmatch(s.name).group(2)))
        idx = [int(FAMILY.fullmatch(s.name).group(2)) for s in items]
        if len(items) < 2 or idx != list(range(1, len(items) + 1)):
            continue
        if any(items[k + 1].vr != items[k].vr + 1 for k in range(len(items) - 1)):
            continue
        if not all(same(items[0], s) for s in items[1:]):
            continue
        if any(s.name == head for s in scalars):
            continue
        arrays[items[0].vr] = Var3(head, items)
        member.update(s.vr for s in items)
    out = []
    for s in scalars:
        if s.vr in arrays:
            out.append(arrays[s.vr])
        elif s.vr not in member:
            out.append(Var3(s.name, [s]))
    return out


def unit_of(s: Scalar, types: dict) -> str:
    dt = s.tattrs.get("declaredType")
    unit = s.tattrs.get("unit") or (types[dt].get("unit") if dt in types else None)
    return unit or "1"


def fmt_start(v: Var3) -> str | None:
    starts = [s.tattrs.get("start") for s in v.elems]
    if all(x is None for x in starts):
        return None
    if any(x is None for x in starts):
        sys.exit(f"{v.name}: some elements have a start value and some do not")
    return " ".join(starts)


def var_xml(v: Var3, types: dict) -> str:
    s0 = v.elems[0]
    a = {"name": v.name, "valueReference": str(v.vr)}
    for k in ("causality", "variability", "initial"):
        if k in s0.attrs:
            a[k] = s0.attrs[k]
    declared = {s.tattrs.get("declaredType") for s in v.elems}
    units = {unit_of(s, types) for s in v.elems}
    if v.is_array:
        if len(units) == 1 and len(declared) == 1:
            desc = f"{v.name}[1..{len(v.elems)}]: " + "; ".join(
                f"[{k}] {s.attrs.get('description', '')}" for k, s in enumerate(v.elems, 1))
        else:
            desc = (f"{len(v.elems)} elements in SI units, each its own (the array has no unit): " + "; ".join(
                f"[{k}] {s.attrs.get('description', '')} ({unit_of(s, types)})" for k, s in enumerate(v.elems, 1)))
        a["description"] = desc
    elif "description" in s0.attrs:
        a["description"] = s0.attrs["description"]
    for k in ("declaredType", "quantity", "unit", "displayUnit", "relativeQuantity", "nominal", "unbounded"):
        vals = {s.tattrs.get(k) for s in v.elems}
        if len(vals) == 1 and None not in vals:
            a[k] = vals.pop()
    for k in ("min", "max"):
        if k in s0.tattrs:
            a[k] = s0.tattrs[k]
    start = fmt_start(v)
    if start is not None:
        a["start"] = start
    attrs = " ".join(f"{k}={quoteattr(val)}" for k, val in a.items())
    tag = TYPE3[s0.type]
    if v.is_array:
        return f'    <{tag} {attrs}>\n      <Dimension start="{len(v.elems)}"/>\n    </{tag}>'
    return f"    <{tag} {attrs}/>"


def structure(root, scalars: list[Scalar], vars3: list[Var3]):
    """FMI 3 ModelStructure entries, and the per-element output dependencies
    [(dependent scalar vr, independent scalar vr, kind)] in FMI 2 order."""
    by_index = {s.index: s for s in scalars}
    owner = {s.vr: v for v in vars3 for s in v.elems}
    ms = root.find("ModelStructure")

    def entries(section: str):
        node = ms.find(section)
        out: dict[int, dict] = {}
        per_elem = []
        if node is None:
            return out, per_elem
        for u in node.findall("Unknown"):
            s = by_index[int(u.get("index"))]
            v = owner[s.vr]
            e = out.setdefault(v.vr, {"deps": None if u.get("dependencies") is None else [], "kinds": []})
            if u.get("dependencies") is None:
                e["deps"] = None
                continue
            deps = [by_index[int(i)] for i in u.get("dependencies").split()]
            kinds = u.get("dependenciesKind", "").split() or ["dependent"] * len(deps)
            for d, kd in zip(deps, kinds):
                per_elem.append((s.vr, d.vr, KIND3[kd]))
                if e["deps"] is not None:
                    pair = (owner[d.vr].vr, kd)
                    if pair not in zip(e["deps"], e["kinds"]):
                        e["deps"].append(pair[0])
                        e["kinds"].append(kd)
        return out, per_elem

    outputs, per_elem = entries("Outputs")
    initial, _ = entries("InitialUnknowns")
    return outputs, initial, per_elem


def unknown_xml(tag: str, vr: int, e: dict) -> str:
    if e["deps"] is None:
        return f'    <{tag} valueReference="{vr}"/>'
    kinds = set(e["kinds"])
    kind = "" if kinds <= {"dependent"} else f' dependenciesKind="{" ".join(e["kinds"])}"'
    return f'    <{tag} valueReference="{vr}" dependencies="{" ".join(map(str, e["deps"]))}"{kind}/>'


def model_description(root, scalars, vars3, ident: str) -> str:
    cs = root.find("CoSimulation")
    types = {}
    for st in root.iter("SimpleType"):
        t = next(c for c in st if isinstance(c.tag, str))
        types[st.get("name")] = dict(t.attrib, _tag=t.tag, _desc=st.get("description"))
    head = {k: root.get(k) for k in ("modelName", "description", "author", "version", "copyright", "license",
                                      "generationTool", "generationDateAndTime", "variableNamingConvention")
            if root.get(k) is not None}
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             "<!-- The FMI 3.0 interface, generated by fmu_src/tools/gen_fmi3.py from the FMI 2.0 model description "
             "(the single source of truth): do not edit. -->",
             '<fmiModelDescription fmiVersion="3.0" ' + " ".join(f"{k}={quoteattr(v)}" for k, v in head.items())
             + f" instantiationToken={quoteattr(root.get('guid'))}>"]

    def bool_attr(k: str) -> str:
        return cs.get(k, "false")
    lines.append(f'  <CoSimulation modelIdentifier="{ident}" needsExecutionTool="{bool_attr("needsExecutionTool")}" '
                 f'canBeInstantiatedOnlyOncePerProcess="{bool_attr("canBeInstantiatedOnlyOncePerProcess")}" '
                 f'canGetAndSetFMUState="{bool_attr("canGetAndSetFMUstate")}" '
                 f'canSerializeFMUState="{bool_attr("canSerializeFMUstate")}" '
                 f'providesDirectionalDerivatives="{bool_attr("providesDirectionalDerivative")}" '
                 'providesAdjointDerivatives="false" providesPerElementDependencies="true" '
                 f'canHandleVariableCommunicationStepSize="{bool_attr("canHandleVariableCommunicationStepSize")}" '
                 f'maxOutputDerivativeOrder="{cs.get("maxOutputDerivativeOrder", "0")}" '
                 'providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" '
                 'canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" '
                 'providesEvaluateDiscreteStates="false"/>')
    ud = root.find("UnitDefinitions")
    if ud is not None:
        lines.append("  <UnitDefinitions>")
        for u in ud.findall("Unit"):
            inner = "".join(etree.tostring(c, encoding="unicode").strip() for c in u if isinstance(c.tag, str))
            lines.append(f"    <Unit name={quoteattr(u.get('name'))}>{inner}</Unit>")
        lines.append("  </UnitDefinitions>")
    if types:
        lines.append("  <TypeDefinitions>")
        for name, t in types.items():
            a = {"name": name}
            if t["_desc"]:
                a["description"] = t["_desc"]
            a.update({k: v for k, v in t.items() if not k.startswith("_")})
            lines.append(f"    <{TYPE3[t['_tag']]}Type " + " ".join(f"{k}={quoteattr(v)}" for k, v in a.items()) + "/>")
        lines.append("  </TypeDefinitions>")
    lc = root.find("LogCategories")
    if lc is not None:
        lines.append("  <LogCategories>")
        for c in lc.findall("Category"):
            lines.append("    <Category " + " ".join(f"{k}={quoteattr(v)}" for k, v in c.attrib.items()) + "/>")
        lines.append("  </LogCategories>")
    de = root.find("DefaultExperiment")
    if de is not None:
        lines.append("  <DefaultExperiment " + " ".join(f"{k}={quoteattr(v)}" for k, v in de.attrib.items()) + "/>")
    lines.append("  <ModelVariables>")
    lines += [var_xml(v, types) for v in vars3]
    lines.append("  </ModelVariables>")
    outputs, initial, _ = structure(root, scalars, vars3)
    lines.append("  <ModelStructure>")
    lines += [unknown_xml("Output", vr, e) for vr, e in outputs.items()]
    lines += [unknown_xml("InitialUnknown", vr, e) for vr, e in initial.items()]
    lines.append("  </ModelStructure>")
    lines.append("</fmiModelDescription>")
    return "\n".join(lines) + "\n"


def build_description(root, ident: str) -> str:
    files = [f.get("name") for f in root.find("CoSimulation").iter("File")]
    files = ["fmi3_cs.c" if f == "fmi2_cs.c" else f for f in files]
    if "fmi3_cs.c" not in files:
        sys.exit("the FMI 2 SourceFiles do not list fmi2_cs.c, whose place fmi3_cs.c takes")
    body = "\n".join(f'        <SourceFile name="{escape(f)}"/>' for f in files)
    return ('<?xml version="1.0" encoding="UTF-8"?>\n'
            "<!-- Generated by fmu_src/tools/gen_fmi3.py from the FMI 2.0 SourceFiles: do not edit. -->\n"
            '<fmiBuildDescription fmiVersion="3.0">\n'
            f'  <BuildConfiguration modelIdentifier="{ident}">\n'
            '    <SourceFileSet language="C99">\n'
            f"{body}\n"
            "    </SourceFileSet>\n"
            "  </BuildConfiguration>\n"
            "</fmiBuildDescription>\n")


def header(root, scalars, vars3, ident: str, src: str) -> str:
    # one row per FMI 2 value reference up to the largest, as the wrapper's table (gen_vr.py): a
    # reference the description leaves unused has length 0 and no name, so FMI 3 refuses it too
    n = max(s.vr for s in scalars) + 1
    length = [0] * n
    for v in vars3:
        length[v.vr] = len(v.elems)
    _, _, per_elem = structure(root, scalars, vars3)
    guard = f"GEN_{ident.upper()}_VARS3_H"
    out = [f"/* Generated by fmu_src/tools/gen_fmi3.py from {src}: do not edit. */",
           f"#ifndef {guard}", f"#define {guard}", "",
           "/* FMU3_LEN[vr]: elements of the FMI 3 variable with value reference vr (1 for a scalar, n for an",
           " * array of the scalars vr .. vr + n - 1), 0 if vr is not an FMI 3 variable (a later element). */",
           f"static const unsigned short FMU3_LEN[{n}] = {{"]
    for k in range(0, n, 16):
        out.append("    " + ", ".join(str(x) for x in length[k:k + 16]) + ",")
    out.append("};")
    out.append("")
    out.append("/* FMU3_NAME[vr]: the FMI 3 name of the variable with value reference vr (NULL if vr is not one). */")
    names = ["NULL"] * n
    for v in vars3:
        names[v.vr] = '"' + v.name.replace("\\", "\\\\").replace('"', '\\"') + '"'
    out.append(f"static const char *const FMU3_NAME[{n}] = {{")
    for k in range(0, n, 8):
        out.append("    " + ", ".join(names[k:k + 8]) + ",")
    out.append("};")
    out.append("")
    out.append("/* Per-element output dependencies (ModelStructure/Outputs of the FMI 2 description): the scalar")
    out.append(" * that depends, the scalar it depends on (both FMI 2 references) and the kind. */")
    out.append("typedef struct { unsigned dependent, independent; int kind; } fmu3_dependency;")
    out.append(f"#define FMU3_N_DEPENDENCIES {len(per_elem)}")
    out.append(f"static const fmu3_dependency FMU3_DEPENDENCIES[{max(1, len(per_elem))}] = {{")
    for d, i, k in per_elem:
        out.append(f"    {{{d}, {i}, {k}}},")
    if not per_elem:
        out.append("    {0, 0, 0},")
    out.append("};")
    out.append("")
    out.append("/* 1 for every FMI 2 output scalar listed in ModelStructure/Outputs with a dependency list. */")
    listed = [0] * n
    by_index = {s.index: s for s in scalars}
    outs = root.find("ModelStructure").find("Outputs")
    for u in (outs.findall("Unknown") if outs is not None else []):
        if u.get("dependencies") is not None:
            listed[by_index[int(u.get("index"))].vr] = 1
    out.append(f"static const unsigned char FMU3_DEPENDENCIES_LISTED[{n}] = {{")
    for k in range(0, n, 32):
        out.append("    " + ", ".join(str(x) for x in listed[k:k + 32]) + ",")
    out.append("};")
    out.append("")
    out.append(f"#endif /* {guard} */")
    return "\n".join(out) + "\n"


def main(mode: str, md: str, out_path: str, ident: str) -> int:
    root = etree.parse(md).getroot()
    cs = root.find("CoSimulation")
    if cs is None or cs.get("modelIdentifier") != ident:
        sys.exit(f"{md}: CoSimulation modelIdentifier is not {ident!r}")
    scalars = read_scalars(root)
    vars3 = group(scalars)
    if mode == "md":
        text = model_description(root, scalars, vars3, ident)
    elif mode == "build":
        text = build_description(root, ident)
    elif mode == "header":
        text = header(root, scalars, vars3, ident, md.split("/")[-1])
    else:
        sys.exit(__doc__)
    with open(out_path, "w") as fh:
        fh.write(text)
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    sys.exit(main(*sys.argv[1:]))
