#!/usr/bin/env python3
"""Write the model descriptions of the vehicle's partner FMUs, Bridge and Track.

Their interfaces are regular (64 loads, 4 wheelsets), so they are written by this script rather
than by hand; the XML files it writes are committed and are the single source of truth the build
reads (gen_vr.py). tests/test_bridge.py checks that the committed files equal this script's output.

Usage: gen_partner_md.py [bridge|track|all] [OUTDIR]   (default: all, into fmu_src/<model>/)
"""
from __future__ import annotations

import sys
from pathlib import Path
from xml.sax.saxutils import quoteattr

HERE = Path(__file__).resolve().parent
N_LOADS = 64   # 16 vehicles of 4 wheelsets
N_WHEELSETS = 4
#: generationDateAndTime of both descriptions: when their interface last changed, written by hand
#: (a build-time stamp would change the FMUs' bytes at every build, and with them their sha256)
GENERATION_DATE = "2026-12-16T00:00:00Z"

UNITS = {
    "s": 's="1"', "m": 'm="1"', "m/s": 'm="1" s="-1"', "m/s2": 'm="1" s="-2"', "N": 'kg="1" m="1" s="-2"',
    "N.m2": 'kg="1" m="3" s="-2"', "kg/m": 'kg="1" m="-1"', "rad": 'rad="1"', "1": "",
}
TYPES = {  # declared type -> (quantity, unit)
    "Time": ("time", "s"), "Length": ("length", "m"), "Velocity": ("velocity", "m/s"),
    "Acceleration": ("acceleration", "m/s2"), "Force": ("force", "N"),
    "BendingStiffness": ("bendingStiffness", "N.m2"), "MassPerLength": ("massPerLength", "kg/m"),
    "Angle": ("angle", "rad"), "Factor": ("factor", "1"),
}


class Var:
    """One ScalarVariable. For outputs, `depends_on`: the names of the inputs whose values at a
    communication point the output follows at once, before the next step (its ModelStructure/Outputs
    dependencies; empty: none); `initially_depends_on`: the inputs and parameters its value after
    initialisation depends on (its InitialUnknowns dependencies; None: not declared, i.e. all)."""

    def __init__(self, name, causality, variability, description, *, type_="Real", declared=None,
                 start=None, min_=None, max_=None, display_unit=None, depends_on=(), initially_depends_on=None):
        self.name, self.causality, self.variability = name, causality, variability
        self.description, self.type, self.declared = description, type_, declared
        self.start, self.min, self.max = start, min_, max_
        self.display_unit, self.depends_on = display_unit, tuple(depends_on)
        self.initially_depends_on = None if initially_depends_on is None else tuple(initially_depends_on)


def num(x) -> str:
    return repr(float(x)) if isinstance(x, float) else str(x)


def header(model: str, guid: str, description: str, comment: str, sources: list[str], units: list[str],
           types: list[str], stop_time: float) -> list[str]:
    out = ['<?xml version="1.0" encoding="UTF-8"?>',
           f"<!-- {comment}\n     Written by fmu_src/tools/gen_partner_md.py: edit the script, not this file. -->",
           f'<fmiModelDescription fmiVersion="2.0" modelName="{model}" guid="{{{guid}}}"',
           f"  description={quoteattr(description)}",
           '  author="railfmu developers" version="0.1.0" license="MIT" generationTool="railfmu" '
           f'generationDateAndTime="{GENERATION_DATE}" '
           'variableNamingConvention="structured" numberOfEventIndicators="0">',
           f'  <CoSimulation modelIdentifier="{model}" needsExecutionTool="false" '
           'canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" '
           'canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" '
           'canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" '
           'providesDirectionalDerivative="false">',
           "    <SourceFiles>"]
    out += [f'      <File name="{s}"/>' for s in sources]
    out += ["    </SourceFiles>", "  </CoSimulation>", "  <UnitDefinitions>"]
    for u in units:
        base = f"<BaseUnit {UNITS[u]}/>" if UNITS[u] else "<BaseUnit/>"
        display = '<DisplayUnit name="km/h" factor="3.6"/>' if u == "m/s" else ""
        out.append(f'    <Unit name="{u}">{base}{display}</Unit>')
    out += ["  </UnitDefinitions>", "  <TypeDefinitions>"]
    for t in types:
        q, u = TYPES[t]
        out.append(f'    <SimpleType name="{t}"><Real quantity="{q}" unit="{u}"/></SimpleType>')
    out += ["  </TypeDefinitions>", "  <LogCategories>",
            '    <Category name="logStatusError" description="errors: invalid arguments and parameters, calling sequence"/>',
            '    <Category name="logStatusWarning" description="warnings"/>',
            f'    <Category name="logEvents" description="{"loads entering and leaving the span" if model == "Bridge" else "events (none are logged by this model)"}"/>',
            '    <Category name="logAll" description="everything, including calls"/>',
            "  </LogCategories>",
            f'  <DefaultExperiment startTime="0" stopTime="{num(stop_time)}" stepSize="0.001"/>',
            "  <ModelVariables>"]
    return out


def variables(vs: list[Var]) -> tuple[list[str], list[tuple[int, list[int], list[int] | None]]]:
    """The ModelVariables lines, and per output its index, the indices of its dependencies and
    those of its initial dependencies (None: not declared)."""
    out, outputs = [], []
    index_of = {v.name: vr + 1 for vr, v in enumerate(vs)}
    for vr, v in enumerate(vs):
        index = vr + 1
        attrs = f'name="{v.name}" valueReference="{vr}" causality="{v.causality}" variability="{v.variability}"'
        out.append(f"    <!-- {index} --><ScalarVariable {attrs} description={quoteattr(v.description)}>")
        a = []
        if v.declared:
            a.append(f'declaredType="{v.declared}"')
        if v.display_unit:
            a.append(f'displayUnit="{v.display_unit}"')
        if v.start is not None:
            a.append(f'start="{num(v.start)}"')
        if v.min is not None:
            a.append(f'min="{num(v.min)}"')
        if v.max is not None:
            a.append(f'max="{num(v.max)}"')
        out.append(f"      <{v.type}{(' ' + ' '.join(a)) if a else ''}/>")
        out.append("    </ScalarVariable>")
        if v.causality == "output":
            deps = sorted(index_of[n] for n in v.depends_on)
            if any(vs[d - 1].causality != "input" for d in deps):
                raise ValueError(f"{v.name}: an output depends on inputs only")
            init = None
            if v.initially_depends_on is not None:
                init = sorted(index_of[n] for n in v.initially_depends_on)
                if any(vs[d - 1].causality not in ("input", "parameter") for d in init):
                    raise ValueError(f"{v.name}: initially, an output depends on inputs and parameters only")
            outputs.append((index, deps, init))
        elif v.depends_on or v.initially_depends_on is not None:
            raise ValueError(f"{v.name}: only outputs have dependencies")
    return out, outputs


def footer(outputs: list[tuple[int, list[int], list[int] | None]]) -> list[str]:
    out = ["  </ModelVariables>", "  <ModelStructure>", "    <Outputs>"]
    out += [f'      <Unknown index="{i}" dependencies="{" ".join(map(str, deps))}"/>' for i, deps, _ in outputs]
    out += ["    </Outputs>", "    <InitialUnknowns>"]
    out += [f'      <Unknown index="{i}"/>' if init is None else
            f'      <Unknown index="{i}" dependencies="{" ".join(map(str, init))}"/>' for i, _, init in outputs]
    out += ["    </InitialUnknowns>", "  </ModelStructure>", "</fmiModelDescription>", ""]
    return out


def time_var() -> Var:
    return Var("time", "independent", "continuous", "simulation time", declared="Time")


# ---------------------------------------------------------------------------------- Bridge ----
#: default span and deck: a 25 m single-track high-speed span. m = 15 t/m (deck with ballast);
#: EI_z = 3.1e10 N m2 puts the first vertical frequency at (pi / (2 L^2)) sqrt(EI_z / m) = 3.61 Hz,
#: just above the lower limit 23.58 L^-0.592 = 3.51 Hz of EN 1991-2 Fig. 6.10 for L = 25 m (so the
#: train's 25 m coach spacing resonates at 3.61 * 25 / i m/s: 325 km/h for i = 1, 162 km/h for
#: i = 2); EI_y = 3.0e11 N m2 (wide deck) gives 11.2 Hz laterally; zeta = 1 % (EN 1991-2 Table 6.6
#: for prestressed concrete spans of 20 m and more); nModes = 3 reaches n_3 = 9 n_0 = 32.5 Hz, the
#: max(30 Hz, 1.5 n0, n3) to which EN 1991-2 6.4.6.3 counts deck accelerations.
BRIDGE_DEFAULTS = dict(L=25.0, EI_z=3.1e10, EI_y=3.0e11, m=15000.0, zeta=0.01, nModes=3, v=250.0 / 3.6)


def bridge_md() -> str:
    d = BRIDGE_DEFAULTS
    vs = [time_var(),
          Var("L", "parameter", "fixed", "span between the supports", declared="Length", start=d["L"], min_=0.0),
          Var("EI_z", "parameter", "fixed", "vertical bending stiffness", declared="BendingStiffness",
              start=d["EI_z"], min_=0.0),
          Var("EI_y", "parameter", "fixed", "lateral bending stiffness", declared="BendingStiffness",
              start=d["EI_y"], min_=0.0),
          Var("m", "parameter", "fixed", "mass per unit length (deck, ballast, track)", declared="MassPerLength",
              start=d["m"], min_=0.0),
          Var("zeta", "parameter", "fixed", "modal damping ratio, every mode, both directions", declared="Factor",
              start=d["zeta"], min_=0.0, max_=0.99),
          Var("nModes", "parameter", "fixed", "sine modes per bending direction", type_="Integer",
              start=d["nModes"], min_=1, max_=50),
          Var("v", "parameter", "tunable",
              "speed of the loads along the span: positions are advanced at v within a step, and rail rates "
              "include v times the slope", declared="Velocity", display_unit="km/h", start=d["v"], min_=-200.0,
              max_=200.0)]
    for k in range(1, N_LOADS + 1):
        vs += [Var(f"load[{k}].x", "input", "continuous",
                   f"position of load {k} from the left support (off the span, x < 0 or x > L, it does nothing)",
                   declared="Length", start=-1.0),
               Var(f"load[{k}].Fz", "input", "continuous", f"vertical force of load {k} on the deck, down positive",
                   declared="Force", start=0.0),
               Var(f"load[{k}].Fy", "input", "continuous", f"lateral force of load {k} on the deck (+y)",
                   declared="Force", start=0.0)]
    # outputs from the modal state alone: none depends on the loads set at the same instant (the
    # next step integrates them), hence no direct feedthrough and no algebraic loop with a vehicle.
    # After initialisation the beam is at rest (every deflection and rate 0, whatever the knowns),
    # and its accelerations are the modal forcing of the loads on the span: (2/(m L)) sum F sin.
    at_rest = dict(depends_on=(), initially_depends_on=())
    forcing = ["L", "m", "nModes"] + [f"load[{k}].x" for k in range(1, N_LOADS + 1)]
    for k in range(1, N_LOADS + 1):
        vs += [Var(f"load[{k}].z", "output", "continuous",
                   f"vertical rail position under load {k}, down positive (the deck deflection)", declared="Length",
                   **at_rest),
               Var(f"load[{k}].vz", "output", "continuous",
                   f"rate of the vertical rail position under the moving load {k} (w_t + v w_x)", declared="Velocity",
                   **at_rest),
               Var(f"load[{k}].y", "output", "continuous", f"lateral rail position under load {k}", declared="Length",
                   **at_rest),
               Var(f"load[{k}].vy", "output", "continuous",
                   f"rate of the lateral rail position under the moving load {k} (y_t + v y_x)", declared="Velocity",
                   **at_rest)]
    vs += [Var("midspan.z", "output", "continuous", "vertical deflection at midspan, down positive", declared="Length",
               **at_rest),
           Var("midspan.az", "output", "continuous", "vertical acceleration at midspan, down positive",
               declared="Acceleration",
               initially_depends_on=forcing + [f"load[{k}].Fz" for k in range(1, N_LOADS + 1)]),
           Var("midspan.y", "output", "continuous", "lateral deflection at midspan", declared="Length", **at_rest),
           Var("midspan.ay", "output", "continuous", "lateral acceleration at midspan", declared="Acceleration",
               initially_depends_on=forcing + [f"load[{k}].Fy" for k in range(1, N_LOADS + 1)])]
    # appended after the first interface: the vertical rail acceleration under each moving load, for
    # the inertia of the wheelset riding on it (at rest after initialisation but for the forcing)
    vs += [Var(f"load[{k}].az", "output", "continuous",
               f"vertical rail acceleration under the moving load {k}, down positive: w_tt + 2 v w_xt + v^2 w_xx "
               "(the convective terms: the load moves through the deflected, moving deck)", declared="Acceleration",
               initially_depends_on=forcing + [f"load[{j}].Fz" for j in range(1, N_LOADS + 1)])
           for k in range(1, N_LOADS + 1)]
    body, outputs = variables(vs)
    head = header("Bridge", "e6852a6a-ac4a-4284-9c5a-b74a1607198d",
                  "Simply supported Euler-Bernoulli railway bridge bending vertically and laterally under up to "
                  "64 moving loads: modal superposition of sine modes, each integrated exactly for a load linear "
                  "over the step",
                  "The interface of the Bridge FMU (fmu_src/bridge). Defaults: a 25 m single-track high-speed span,\n"
                  "     first vertical frequency 3.61 Hz (see BRIDGE_DEFAULTS in the script for how they were chosen).",
                  ["fmu_core.c", "fmi2_cs.c", "model.c", "bridge_beam.c"],
                  ["s", "m", "m/s", "m/s2", "N", "N.m2", "kg/m", "1"],
                  ["Time", "Length", "Velocity", "Acceleration", "Force", "BendingStiffness", "MassPerLength", "Factor"],
                  5.0)
    return "\n".join(head + body + footer(outputs))


# ----------------------------------------------------------------------------------- Track ----
#: default band: wavelengths 3-150 m, the ranges D1-D3 of EN 13848-1 (3-25, 25-70, 70-150 m).
TRACK_DEFAULTS = dict(spectrum=1, seed=1, lambdaMin=3.0, lambdaMax=150.0, nHarmonics=2048, b=0.75,
                      samplesPerLambda=32, v=250.0 / 3.6)


def track_md() -> str:
    d = TRACK_DEFAULTS
    vs = [time_var(),
          Var("spectrum", "parameter", "fixed",
              "German high-speed track spectrum: 0 none (outputs = base inputs), 1 low disturbance, 2 high disturbance",
              type_="Integer", start=d["spectrum"], min_=0, max_=2),
          Var("seed", "parameter", "fixed", "seed of the random phases: the same seed gives the same track",
              type_="Integer", start=d["seed"], min_=0, max_=2147483647),
          Var("lambdaMin", "parameter", "fixed", "shortest wavelength of the realisation", declared="Length",
              start=d["lambdaMin"], min_=0.0),
          Var("lambdaMax", "parameter", "fixed", "longest wavelength of the realisation", declared="Length",
              start=d["lambdaMax"], min_=0.0),
          Var("nHarmonics", "parameter", "fixed",
              "harmonics per profile, equally spaced in wavenumber over [2 pi/lambdaMax, 2 pi/lambdaMin]",
              type_="Integer", start=d["nHarmonics"], min_=1, max_=4096),
          Var("b", "parameter", "fixed", "half the rail gauge, in the cross-level spectrum", declared="Length",
              start=d["b"], min_=0.0),
          Var("samplesPerLambda", "parameter", "fixed",
              "grid points per lambdaMin on which the outputs are interpolated (cubic Hermite on exact values "
              "and slopes); 0: the exact sum at every position (slower)",
              type_="Integer", start=d["samplesPerLambda"], min_=0, max_=1024),
          Var("v", "parameter", "tunable",
              "speed of the wheelsets along the track: positions are advanced at v over a step, rail rates are "
              "v times the slope", declared="Velocity", display_unit="km/h", start=d["v"], min_=-200.0,
              max_=200.0)]
    for j in range(1, N_WHEELSETS + 1):
        vs += [Var(f"wheelset[{j}].x", "input", "continuous", f"position of wheelset {j} along the track",
                   declared="Length", start=0.0),
               Var(f"wheelset[{j}].base.y", "input", "continuous",
                   f"lateral rail position of the supporting structure under wheelset {j} (e.g. a bridge), added",
                   declared="Length", start=0.0),
               Var(f"wheelset[{j}].base.z", "input", "continuous",
                   f"vertical rail position (down) of the supporting structure under wheelset {j}, added",
                   declared="Length", start=0.0),
               Var(f"wheelset[{j}].base.vy", "input", "continuous", f"rate of wheelset[{j}].base.y, added",
                   declared="Velocity", start=0.0),
               Var(f"wheelset[{j}].base.vz", "input", "continuous", f"rate of wheelset[{j}].base.z, added",
                   declared="Velocity", start=0.0)]
    # the base inputs pass through at once (rail = base + irregularity); the positions are read at
    # the step start, so no output depends on them at the same instant. After initialisation the
    # outputs are the realisation at the input positions (plus the base; rates times v).
    realisation = ["spectrum", "seed", "lambdaMin", "lambdaMax", "nHarmonics", "samplesPerLambda"]
    for j in range(1, N_WHEELSETS + 1):
        base, at = f"wheelset[{j}].base", realisation + [f"wheelset[{j}].x"]
        vs += [Var(f"wheelset[{j}].rail.y", "output", "continuous",
                   f"lateral rail position under wheelset {j}: base + alignment irregularity", declared="Length",
                   depends_on=[f"{base}.y"], initially_depends_on=at + [f"{base}.y"]),
               Var(f"wheelset[{j}].rail.z", "output", "continuous",
                   f"vertical rail position (down positive) under wheelset {j}: base + level irregularity",
                   declared="Length", depends_on=[f"{base}.z"], initially_depends_on=at + [f"{base}.z"]),
               Var(f"wheelset[{j}].rail.vy", "output", "continuous", f"rate of wheelset[{j}].rail.y",
                   declared="Velocity", depends_on=[f"{base}.vy"], initially_depends_on=at + ["v", f"{base}.vy"]),
               Var(f"wheelset[{j}].rail.vz", "output", "continuous", f"rate of wheelset[{j}].rail.z",
                   declared="Velocity", depends_on=[f"{base}.vz"], initially_depends_on=at + ["v", f"{base}.vz"]),
               Var(f"wheelset[{j}].crossLevel", "output", "continuous",
                   f"cross-level irregularity under wheelset {j}, an angle as the spectrum defines it (rad): the "
                   "rails' height difference is 2 b times it; not an input of RailVehicle, whose wheelsets have no "
                   "roll", declared="Angle", initially_depends_on=at + ["b"])]
    # appended after the first interface: the vertical acceleration along the moving wheelset, in and out
    vs += [Var(f"wheelset[{j}].base.az", "input", "continuous",
               f"vertical rail acceleration (down) of the supporting structure under the moving wheelset {j} "
               "(e.g. a bridge's load[k].az), added", declared="Acceleration", start=0.0)
           for j in range(1, N_WHEELSETS + 1)]
    vs += [Var(f"wheelset[{j}].rail.az", "output", "continuous",
               f"vertical rail acceleration (down positive) under the moving wheelset {j}: base + v^2 times the level "
               "irregularity's curvature", declared="Acceleration", depends_on=[f"wheelset[{j}].base.az"],
               initially_depends_on=realisation + [f"wheelset[{j}].x", "v", f"wheelset[{j}].base.az"])
           for j in range(1, N_WHEELSETS + 1)]
    body, outputs = variables(vs)
    head = header("Track", "3d8ee105-7559-4c08-a52e-6684e4ebf97d",
                  "Track irregularities (alignment, level, cross-level) from the German high-speed track spectra "
                  "as a reproducible sum of harmonics, seen by the four wheelsets of one vehicle",
                  "The interface of the Track FMU (fmu_src/track): spectra and coefficients in docs/model.md, wavelengths\n"
                  "     3-150 m by default (EN 13848-1 ranges D1-D3).",
                  ["fmu_core.c", "fmi2_cs.c", "model.c", "track_irreg.c"],
                  ["s", "m", "m/s", "m/s2", "rad", "1"],
                  ["Time", "Length", "Velocity", "Acceleration", "Angle"],
                  10.0)
    return "\n".join(head + body + footer(outputs))


GENERATORS = {"bridge": bridge_md, "track": track_md}


def main(argv: list[str]) -> int:
    which = argv[0] if argv else "all"
    names = list(GENERATORS) if which == "all" else [which]
    for name in names:
        if name not in GENERATORS:
            sys.exit(__doc__)
        outdir = Path(argv[1]) if len(argv) > 1 else HERE.parent / name
        (outdir / "modelDescription.xml").write_text(GENERATORS[name]())
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
