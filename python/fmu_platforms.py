"""What the binaries inside FMUs need from the machine that loads them.

For every binary of every FMU in a folder (FMI 2.0 and FMI 3.0, searched recursively):
its platform folder, architecture and size; for a Linux shared library the newest glibc
symbol version it requires (the check auditwheel makes for a manylinux wheel) and the
libraries it links to; for a Windows DLL the DLLs it imports. Exits with 1 if a Linux
binary needs a glibc newer than --glibc (default 2.17) or a library outside glibc, or a
DLL imports anything but Windows' own system DLLs.

    python python/fmu_platforms.py fmus
"""

import argparse
import io
import pathlib
import re
import sys
import zipfile

import pefile
from elftools.elf.elffile import ELFFile
from elftools.elf.gnuversions import GNUVerNeedSection

# The libraries of glibc itself (and the dynamic loader): what any glibc system has.
GLIBC_LIBRARIES = {"libc.so.6", "libm.so.6", "libpthread.so.0", "libdl.so.2", "librt.so.1",
                   "ld-linux-x86-64.so.2", "ld-linux-aarch64.so.1"}
# DLLs that are part of every Windows since 10, so a DLL importing only these loads on a
# Windows without any redistributable installed. api-ms-win-* are API sets of Windows
# itself.
WINDOWS_SYSTEM_DLLS = {"kernel32.dll", "ntdll.dll", "msvcrt.dll", "userenv.dll", "ws2_32.dll",
                       "advapi32.dll", "bcrypt.dll", "bcryptprimitives.dll", "user32.dll", "shell32.dll",
                       "ole32.dll", "oleaut32.dll", "secur32.dll", "crypt32.dll", "dbghelp.dll"}


def version_key(text):
    return tuple(int(part) for part in text.split("."))


def elf_needs(data):
    """(architecture, libraries linked to, newest GLIBC_x.y required) of a Linux binary."""
    elf = ELFFile(io.BytesIO(data))
    needed, glibc = [], []
    dynamic = elf.get_section_by_name(".dynamic")
    if dynamic is not None:
        needed = [tag.needed for tag in dynamic.iter_tags() if tag.entry.d_tag == "DT_NEEDED"]
    for section in elf.iter_sections():
        if isinstance(section, GNUVerNeedSection):
            for _, auxiliaries in section.iter_versions():
                for aux in auxiliaries:
                    match = re.fullmatch(r"GLIBC_(\d+(?:\.\d+)*)", aux.name)
                    if match:
                        glibc.append(match.group(1))
    newest = max(glibc, key=version_key) if glibc else None
    return elf.get_machine_arch(), needed, newest


def pe_imports(data):
    """(architecture, DLLs imported) of a Windows DLL."""
    pe = pefile.PE(data=data, fast_load=True)
    pe.parse_data_directories(directories=[pefile.DIRECTORY_ENTRY["IMAGE_DIRECTORY_ENTRY_IMPORT"]])
    machine = pefile.MACHINE_TYPE.get(pe.FILE_HEADER.Machine, hex(pe.FILE_HEADER.Machine))
    machine = {"IMAGE_FILE_MACHINE_AMD64": "x64", "IMAGE_FILE_MACHINE_ARM64": "AArch64"}.get(machine, machine)
    imports = []
    for entry in getattr(pe, "DIRECTORY_ENTRY_IMPORT", []):
        dll = entry.dll.decode()
        if dll.lower() not in (seen.lower() for seen in imports):
            imports.append(dll)
    return machine, imports


def is_system_dll(name):
    name = name.lower()
    return name in WINDOWS_SYSTEM_DLLS or name.startswith("api-ms-win-")


def inspect(fmu, glibc_limit="2.17"):
    """One row per binary of `fmu`: a dict with fmu, folder, arch, size, needs, problems."""
    rows = []
    with zipfile.ZipFile(fmu) as archive:
        for name in sorted(archive.namelist()):
            parts = name.split("/")
            if len(parts) != 3 or parts[0] != "binaries" or not parts[2]:
                continue
            data = archive.read(name)
            row = {"fmu": str(fmu), "folder": parts[1], "file": parts[2], "size": len(data), "problems": []}
            if data[:4] == b"\x7fELF":
                row["arch"], libraries, newest = elf_needs(data)
                row["needs"] = f"glibc {newest}" if newest else "no versioned glibc symbol"
                if newest and version_key(newest) > version_key(glibc_limit):
                    row["problems"].append(f"needs GLIBC_{newest} > {glibc_limit}")
                foreign = [lib for lib in libraries if lib not in GLIBC_LIBRARIES]
                if foreign:
                    row["problems"].append("links to " + ", ".join(foreign))
                row["links"] = libraries
            elif data[:2] == b"MZ":
                row["arch"], imports = pe_imports(data)
                row["needs"] = ", ".join(imports)
                row["links"] = imports
                foreign = [dll for dll in imports if not is_system_dll(dll)]
                if foreign:
                    row["problems"].append("imports non-system " + ", ".join(foreign))
            else:
                row["arch"], row["needs"], row["links"] = "?", "?", []
                row["problems"].append("neither an ELF nor a PE file")
            rows.append(row)
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("folder", type=pathlib.Path, help="a folder of .fmu files (searched recursively)")
    parser.add_argument("--glibc", default="2.17", help="the newest glibc a Linux binary may need")
    args = parser.parse_args()
    fmus = sorted(args.folder.rglob("*.fmu"))
    if not fmus:
        sys.exit(f"no .fmu under {args.folder}")
    rows = [row for fmu in fmus for row in inspect(fmu, args.glibc)]
    print("| FMU | binaries/ | arch | size | needs | |")
    print("|---|---|---|---:|---|---|")
    for row in rows:
        verdict = "; ".join(row["problems"]) or "ok"
        print(f"| {pathlib.Path(row['fmu']).relative_to(args.folder)} | {row['folder']} | {row['arch']} | "
              f"{row['size']} | {row['needs']} | {verdict} |")
    bad = [row for row in rows if row["problems"]]
    print(f"\n{len(fmus)} FMUs, {len(rows)} binaries, {len(bad)} with problems")
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
