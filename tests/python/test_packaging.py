"""The libraries inside the FMUs: packed without debug information (the release profile's
`strip = "debuginfo"`; a master that extracts the archive at every load pays for every
megabyte), with their symbol table kept (function names in profiles and backtraces), and
packed as cargo built them (the same machine code)."""

import struct
import zipfile

import pytest

from conftest import IDS, ROOT

CARGO_LIB = {"LauncherPlant": "liblauncher_plant.so", "AttitudeController": "libattitude_controller.so"}


def elf_sections(data):
    """{name: bytes} of the sections of a little-endian ELF64 image."""
    assert data[:4] == b"\x7fELF" and data[4] == 2 and data[5] == 1, "ELF64, little-endian"
    (shoff,) = struct.unpack_from("<Q", data, 0x28)
    shentsize, shnum, shstrndx = struct.unpack_from("<HHH", data, 0x3A)
    headers = []
    for i in range(shnum):
        name, kind, _flags, _addr, offset, size = struct.unpack_from("<IIQQQQ", data, shoff + i * shentsize)
        headers.append((name, kind, offset, size))
    _, _, str_off, str_size = headers[shstrndx]
    names = data[str_off : str_off + str_size]
    out = {}
    for name, kind, offset, size in headers:
        n = names[name : names.index(b"\0", name)].decode()
        out[n] = b"" if kind == 8 else data[offset : offset + size]  # SHT_NOBITS (.bss) has no bytes
    return out


@pytest.mark.parametrize("fmu_id", IDS)
def test_the_packed_library_has_no_debug_information_and_the_built_code(fmu_paths, fmu_id):
    packed = zipfile.ZipFile(fmu_paths[fmu_id]).read(f"binaries/linux64/{fmu_id}.so")
    sections = elf_sections(packed)
    debug = sorted(n for n in sections if n.startswith(".debug") or n.startswith(".zdebug"))
    assert not debug, f"{fmu_id}.so carries debug sections {debug}"
    assert ".symtab" in sections and len(sections[".symtab"]) > 0, "the symbol table is kept"
    assert len(sections[".text"]) > 100_000
    assert len(packed) < 3_000_000, f"{fmu_id}.so is {len(packed)} bytes"
    built = ROOT / "target" / "release" / CARGO_LIB[fmu_id]
    if not built.is_file() or built.stat().st_mtime > fmu_paths[fmu_id].stat().st_mtime:
        pytest.skip(f"{built} is missing or newer than the FMU: not the library it was packed from")
    original = elf_sections(built.read_bytes())
    for name in (".text", ".rodata", ".data.rel.ro", ".dynsym", ".dynstr"):
        assert sections[name] == original[name], f"{name} differs from {built}"
