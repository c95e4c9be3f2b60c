"""Read SUMO's HBEFA fuel coefficient tables out of the installed libsumo library.

Provenance for ``data/sumo_emission_models.toml``: SUMO compiles its HBEFA3/HBEFA4 fits into the
library as static tables (``HelpersHBEFA3::myFunctionParameter[45][6][6]`` and
``HelpersHBEFA4::myFunctionParameter[833][7][7]``: class, pollutant, coefficient). This module finds
those symbols in the ELF dynamic symbol table of ``_libsumo.so`` and returns the fuel rows, so the
shipped numbers can be regenerated and tested against the SUMO actually installed
(tests/test_sumo_models.py). Linux/ELF only; nothing else in ecosumo needs it.
"""

from __future__ import annotations

import struct
from pathlib import Path

import numpy as np

from ecosumo.errors import EcosumoError

#: Symbol, table shape (classes, pollutants, coefficients) of each model's table.
TABLES = {
    "HBEFA3": ("_ZN13HelpersHBEFA319myFunctionParameterE", (45, 6, 6)),
    "HBEFA4": ("_ZN13HelpersHBEFA419myFunctionParameterE", (833, 7, 7)),
}
#: Index of fuel among SUMO's pollutants (CO2, CO, HC, fuel, NOx, PMx, electricity).
FUEL_INDEX = 3


def libsumo_library() -> Path:
    import libsumo  # the wheel's Python package; its extension module holds the tables

    path = Path(libsumo.__file__).resolve().parent / "_libsumo.so"
    if not path.exists():
        raise EcosumoError(f"no {path}: is libsumo installed from PyPI (libsumo==1.28.*)?")
    return path


def fuel_table(model: str, library: str | Path | None = None) -> np.ndarray:
    """The fuel coefficients of every class of ``model`` ("HBEFA3" or "HBEFA4"), [classes, k]."""
    symbol, shape = TABLES[model]
    data = Path(library) if library is not None else libsumo_library()
    raw = _read_symbol(data.read_bytes(), symbol)
    if len(raw) != 8 * int(np.prod(shape)):
        raise EcosumoError(f"{symbol} in {data} has {len(raw)} bytes, expected a {shape} table "
                           "of doubles: a SUMO version with another layout")
    return np.frombuffer(raw, dtype="<f8").reshape(shape)[:, FUEL_INDEX, :].copy()


def _read_symbol(elf: bytes, name: str) -> bytes:
    """Bytes of a defined data symbol of a little-endian ELF64 shared library."""
    if elf[:4] != b"\x7fELF" or elf[4] != 2 or elf[5] != 1:
        raise EcosumoError("libsumo is not a little-endian 64-bit ELF library")
    (phoff,) = struct.unpack_from("<Q", elf, 0x20)
    (shoff,) = struct.unpack_from("<Q", elf, 0x28)
    phentsize, phnum, shentsize, shnum = struct.unpack_from("<HHHH", elf, 0x36)
    sections = [struct.unpack_from("<IIQQQQIIQQ", elf, shoff + i * shentsize) for i in range(shnum)]
    dynsym = next((s for s in sections if s[1] == 11), None)  # SHT_DYNSYM
    if dynsym is None:
        raise EcosumoError("libsumo has no dynamic symbol table")
    strtab = sections[dynsym[6]][4]
    target = name.encode()
    for i in range(dynsym[5] // 24):
        st_name, _info, _other, shndx, value, size = struct.unpack_from("<IBBHQQ", elf,
                                                                          dynsym[4] + i * 24)
        start = strtab + st_name
        if shndx and elf[start:start + len(target) + 1] == target + b"\0":
            for j in range(phnum):  # map the virtual address to a file offset (PT_LOAD)
                p_type, _flags, offset, vaddr, _paddr, filesz, _memsz, _align = struct.unpack_from(
                    "<IIQQQQQQ", elf, phoff + j * phentsize)
                if p_type == 1 and vaddr <= value < vaddr + filesz:
                    return elf[value - vaddr + offset:value - vaddr + offset + size]
    raise EcosumoError(f"symbol {name} not found in libsumo")
