#!/usr/bin/env python3
"""Pack an FMU:
    pack_fmu.py OUT.fmu MODEL_IDENTIFIER modelDescription.xml LIB.so [--win64=LIB.dll]
                [--doc=index.html] [--fmi3 [--build-description=buildDescription.xml]] SOURCE...

Writes modelDescription.xml, binaries/linux64/<id>.so (and binaries/win64/<id>.dll when given;
with --fmi3 the FMI 3.0 platform names x86_64-linux and x86_64-windows, and the build description
as sources/buildDescription.xml),
every SOURCE (C files and headers, flat) under sources/, so that an importer on another platform
can build the FMU, and with --doc the page a tool shows as the FMU's documentation,
documentation/index.html.

Every entry gets the same fixed timestamp, in a fixed order, so that the same inputs give the same
FMU bytes: the sweeps record the FMU's sha256 and refuse to resume against another build."""
import os
import sys
import zipfile

#: the zip timestamp of every entry (the DOS epoch): bytes must not depend on the build time
FIXED_TIME = (1980, 1, 1, 0, 0, 0)


def add(z: zipfile.ZipFile, path: str, name: str) -> None:
    info = zipfile.ZipInfo(name, date_time=FIXED_TIME)
    info.compress_type = zipfile.ZIP_DEFLATED
    info.external_attr = 0o644 << 16
    with open(path, "rb") as f:
        z.writestr(info, f.read())


def main(out, ident, md, lib, *rest):
    fmi3 = "--fmi3" in rest
    linux, win = ("x86_64-linux", "x86_64-windows") if fmi3 else ("linux64", "win64")
    binaries = {linux: (lib, ".so")}
    sources, doc, build_description = [], None, None
    for arg in rest:
        if arg == "--fmi3":
            continue
        if arg.startswith("--build-description="):
            build_description = arg.split("=", 1)[1]
        elif arg.startswith("--win64="):
            binaries[win] = (arg.split("=", 1)[1], ".dll")
        elif arg.startswith("--doc="):
            doc = arg.split("=", 1)[1]
        else:
            sources.append(arg)
    tmp = out + ".tmp"
    with zipfile.ZipFile(tmp, "w") as z:
        add(z, md, "modelDescription.xml")
        if doc:
            add(z, doc, "documentation/index.html")
        for platform, (path, ext) in binaries.items():
            add(z, path, f"binaries/{platform}/{ident}{ext}")
        names = set()
        for s in sources:
            base = os.path.basename(s)
            if base in names:
                sys.exit(f"two sources named {base}")
            names.add(base)
            add(z, s, f"sources/{base}")
        if build_description:
            add(z, build_description, "sources/buildDescription.xml")
    os.replace(tmp, out)


if __name__ == "__main__":
    if len(sys.argv) < 5:
        sys.exit(__doc__)
    main(*sys.argv[1:])
