"""One source of truth for the interface: the typed function spec (derivation/codegen/spec.py, ports.py), the
vector table of docs/interfaces.md, the C header's index / dimension / status macros and the generated Python
``_spec`` must agree."""

from __future__ import annotations

import re

import pytest

from robofish.derivation.codegen import api_tables
from robofish.derivation.codegen.functions import build_functions
from robofish.derivation.codegen.ports import INPUTS, VECTOR_TABLE_BEGIN, VECTOR_TABLE_END, vector_table
from robofish.generated import _spec

from _c_api_fixtures import ROOT

HEADER = ROOT / "generated" / "c" / "api" / "robofish.h"  # hand-written (csrc/); its macros are in the generated config
CONFIG = ROOT / "generated" / "c" / "api" / "robofish_config.h"


@pytest.fixture(scope="module")
def specs():
    return {s.name: s for s in build_functions()}


@pytest.fixture(scope="module")
def macros() -> dict[str, str]:
    assert '#include "robofish_config.h"' in HEADER.read_text()
    return dict(re.findall(r"^#define (ROBOFISH_[A-Z0-9_]+) (\S+)", HEADER.read_text() + CONFIG.read_text(), re.M))


def test_docs_vector_table_is_the_spec():
    text = (ROOT / "docs" / "interfaces.md").read_text()
    assert VECTOR_TABLE_BEGIN in text and VECTOR_TABLE_END in text
    block = text.split(VECTOR_TABLE_BEGIN, 1)[1].split(VECTOR_TABLE_END, 1)[0].strip().splitlines()
    assert block == vector_table()


def test_python_spec_is_the_function_spec(specs):
    assert list(_spec.FUNCTIONS) == list(specs)
    for name, s in specs.items():
        g = _spec.FUNCTIONS[name]
        for got, ports in ((g["inputs"], s.inputs), (g["outputs"], s.outputs)):
            assert [(n, r, c, d, list(e)) for n, r, c, d, e in got] == [(p.name, p.rows, p.cols, p.doc, list(p.names))
                                                                      for p in ports], name
        assert g["has_f32"] == ("float32" in s.precisions), name
        for p in s.inputs:  # every input is a port of the catalogue, with its layout
            assert p == INPUTS[p.name], (name, p.name)


def test_header_macros_are_the_spec(specs, macros):
    step = specs["controller_step"]
    integral = specs["controller_step_integral"]
    governor = specs["reference_governor"]
    checked = 0
    # the C API's vectors: controller_step's ports, and the ki / gov settings of the integral law and governor
    ports = [*step.inputs, *step.outputs, integral.port("xi"), integral.port("ki"), governor.port("gov")]
    for p in ports:
        if p.size == 1 or not p.elements:
            continue
        for i, e in enumerate(p.elements):
            key = f"ROBOFISH_{p.name.upper()}_{e.ident.upper()}"
            assert macros.get(key) == str(i), key
            checked += 1
    assert checked > 60
    dims = {"NX": "x", "NLAM": "lam", "NREF": "ref", "NP": "p", "NK": "k", "NCFG": "cfg", "NTAIL": "tail", "NU": "u",
            "NFLAGS": "flags"}
    for macro, port in dims.items():
        assert macros[f"ROBOFISH_{macro}"] == str(step.port(port).size), macro
    assert macros["ROBOFISH_NXI"] == str(integral.port("xi").size)
    assert macros["ROBOFISH_NKI"] == str(integral.port("ki").size)
    assert macros["ROBOFISH_NGOV"] == str(governor.port("gov").size)


def test_status_codes_have_one_table(macros):
    table = {s.name: s for s in api_tables.STATUS}
    assert set(_spec.STATUS) == set(table)
    for name, s in table.items():
        assert int(macros[f"ROBOFISH_{name}"], 16) == s.bit, name
        assert _spec.STATUS[name] == (s.bit, s.message, s.error), name
    assert int(macros["ROBOFISH_ERR_MASK"], 16) == _spec.ERR_MASK == api_tables.ERR_MASK
    assert int(macros["ROBOFISH_FLAG_MASK"], 16) == _spec.FLAG_MASK == api_tables.FLAG_MASK
    # robofish_status_str: one message per bit, in the priority order of the table (robofish_config.h's X-macro,
    # which the hand-written status_str expands)
    c = (ROOT / "generated" / "c" / "api" / "robofish.c").read_text()
    body = c[c.index("robofish_status_str(int status)"):]
    assert "ROBOFISH_STATUS_MESSAGES(ROBOFISH_STATUS_MESSAGE)" in body
    cfg = CONFIG.read_text()
    messages = cfg[cfg.index("#define ROBOFISH_STATUS_MESSAGES(X)"):].split("\n\n", 1)[0]
    found = re.findall(r'X\(ROBOFISH_([A-Z_]+), "([^"]+)"\)', messages)
    assert found == [(n, table[n].message) for n in api_tables.STATUS_PRIORITY]
    version = ".".join(map(str, api_tables.API_VERSION))
    assert macros["ROBOFISH_API_VERSION"] == f'"{version}"' and _spec.API_VERSION == api_tables.API_VERSION


def test_golden_tolerances_exported_once():
    assert _spec.TOLERANCES == api_tables.TOLERANCES
    check = (ROOT / "generated" / "c" / "test" / "robofish_golden_check.h").read_text()
    for prec in ("double", "float32"):
        for key in ("tail", "other", "floor_tail", "floor_other"):
            assert str(api_tables.TOLERANCES[prec][key]) in check, (prec, key)
    for f in ("robofish_test_harness.c", "robofish_fw_main.c"):
        t = (ROOT / "generated" / "c" / "test" / f).read_text()
        assert '#include "robofish_golden_check.h"' in t, f
        assert "#define TOL_SET" not in t and "rel_err(double c" not in t, f


def test_source_hash_names_the_serialised_functions(macros):
    """ROBOFISH_SOURCE_SHA256 is `sha256sum controller_step.casadi controller_step_integral.casadi
    reference_governor.casadi | sha256sum` in generated/casadi: the derivation the committed C API wraps."""
    import hashlib

    from robofish.derivation.codegen.c_api import KERNELS

    casadi = ROOT / "generated" / "casadi"
    digests = {n: hashlib.sha256((casadi / f"{n}.casadi").read_bytes()).hexdigest() for n in KERNELS}
    lines = "".join(f"{d}  {n}.casadi\n" for n, d in digests.items())
    assert macros["ROBOFISH_SOURCE_SHA256"] == f'"{hashlib.sha256(lines.encode()).hexdigest()}"'
