"""Cited documents exist, and the equation index (docs/equations.md) agrees with the code.

- every ``docs/<name>.md`` cited in the project's sources and documents exists, and so does every section
  ``docs/<name>.md §N`` it cites and every relative Markdown link to a ``.md`` file;
- nothing cites the research notes outside the project (docs/model.md is the project's account of the model);
- every name in docs/equations.md exists: printed formula, derivation function or field, generated function,
  output and element, test; each row's printed formulas are used by one of its tests; every printed formula and
  every generated function is indexed.
"""

from __future__ import annotations

import ast
import dataclasses
import importlib
import re
import typing
from functools import cache, lru_cache
from pathlib import Path

import pytest
from test_paper_crosscheck import _printed_formulas

from robofish import generated as G
from robofish.derivation import paper_printed as pp

ROOT = Path(__file__).resolve().parents[1]
SKIP_DIRS = {".git", ".venv", "_build", "build", "dist", "results", "__pycache__", ".pytest_cache"}
CITATION = re.compile(r"docs/([\w-]+\.md)(?:\s*§\s*(\d+))?")
MD_LINK = re.compile(r"\]\(([\w./-]+\.md)(?:#[\w-]*)?\)")
RESEARCH_NOTES = re.compile(r"(model|embedded)-notes\s*(§|Sec\.|\d)|codegen-anchors|shared/docs/")


def _sources() -> list[Path]:
    out = []
    for p in ROOT.rglob("*"):
        rel = p.relative_to(ROOT)
        if p.is_file() and p.suffix in {".py", ".md", ".jinja", ".c", ".h"} and not SKIP_DIRS & set(rel.parts):
            out.append(p)
    return out


def _sections(doc: Path) -> set[str]:
    return set(re.findall(r"^#{2,3} (\d+)\.", doc.read_text(), re.M))


def test_cited_documents_and_sections_exist():
    missing = []
    for src in _sources():
        text = src.read_text(errors="replace")
        for name, section in CITATION.findall(text):
            doc = ROOT / "docs" / name
            if not doc.is_file():
                missing.append(f"{src.relative_to(ROOT)}: docs/{name}")
            elif section and section not in _sections(doc):
                missing.append(f"{src.relative_to(ROOT)}: docs/{name} §{section}")
        if src.suffix == ".md":
            for link in MD_LINK.findall(text):
                if not (src.parent / link).is_file():
                    missing.append(f"{src.relative_to(ROOT)}: link {link}")
    assert not missing, "cited documents or sections that do not exist:\n" + "\n".join(missing)


def test_the_research_notes_outside_the_project_are_not_cited():
    cites = [f"{src.relative_to(ROOT)}: {m.group(0)}" for src in _sources() if src != Path(__file__).resolve()
             for m in RESEARCH_NOTES.finditer(src.read_text(errors="replace"))]
    assert not cites, "cite docs/model.md (or the paper) instead:\n" + "\n".join(cites)


# ---- docs/equations.md ------------------------------------------------------------------------------------
COLUMNS = ("eq", "quantity", "printed", "derivation", "generated", "tests")


@lru_cache(maxsize=1)
def _rows() -> list[dict[str, list[str]]]:
    rows = []
    for line in (ROOT / "docs" / "equations.md").read_text().splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")] if line.startswith("|") else []
        if len(cells) != len(COLUMNS) or cells[0] in ("eq.", "---"):
            continue
        rows.append({col: re.findall(r"`([^`]+)`", cell) for col, cell in zip(COLUMNS, cells)} | {"eq": [cells[0]]})
    return rows


def _tokens(column: str) -> list[str]:
    return [tok for row in _rows() for tok in row[column]]


def test_equation_index_has_rows():
    assert len(_rows()) > 50
    assert all(row["tests"] for row in _rows()), "a row without a test"


def test_printed_formulas_exist():
    for tok in _tokens("printed"):
        assert tok.startswith("pp.") and hasattr(pp, tok[3:]), tok


def _resolve_derivation(tok: str) -> None:
    m = re.fullmatch(r"(\w+)\.(\w+)(?:\(\)\.(\w+))?", tok)
    assert m, f"derivation reference {tok!r}: expected module.name or module.function().field"
    module, name, field = m.groups()
    obj = getattr(importlib.import_module(f"robofish.derivation.{module}"), name)
    if field:
        ret = typing.get_type_hints(obj)["return"]
        names = {f.name for f in dataclasses.fields(ret)} if dataclasses.is_dataclass(ret) else set()
        assert field in names or hasattr(ret, field), f"{tok}: {ret.__name__} has no {field!r}"


@pytest.mark.parametrize("tok", sorted(set(_tokens("derivation"))))
def test_derivation_references_exist(tok):
    _resolve_derivation(tok)


def _outputs(function: str) -> dict[str, list[str]]:
    """Output name -> element names of a generated function (from the generated signatures)."""
    return {o[0]: list(o[4]) for o in G.FUNCTIONS[function]["outputs"]}


def _generated_function(tok: str) -> str:
    m = re.fullmatch(r"(\w+)(?:\.(\w+)(?:\[(.+)\])?)?", tok)
    assert m, f"generated reference {tok!r}: expected function, function.output or function.output[element]"
    function, output, element = m.groups()
    assert function in G.FUNCTIONS, f"{tok}: no generated function {function!r}"
    if output:
        outs = _outputs(function)
        assert output in outs, f"{tok}: {function} has no output {output!r} ({list(outs)})"
        assert element is None or element in outs[output], f"{tok}: {output} has no element {element!r}"
    return function


def test_generated_references_exist_and_every_generated_function_is_indexed():
    indexed = {_generated_function(tok) for tok in _tokens("generated")}
    assert set(G.FUNCTIONS) - indexed == set(), "generated functions missing from docs/equations.md"


@cache
def _test_functions(module: str) -> dict[str, ast.FunctionDef]:
    path = ROOT / "tests" / f"{module}.py"
    assert path.is_file(), f"no tests/{module}.py"
    tree = ast.parse(path.read_text())
    return {n.name: n for n in tree.body if isinstance(n, ast.FunctionDef) and n.name.startswith("test_")}


def test_tests_exist():
    for tok in _tokens("tests"):
        module, _, name = tok.partition("::")
        assert name in _test_functions(module), f"{tok}: no such test"


def test_each_rows_printed_formulas_are_used_by_its_tests():
    graph = _printed_formulas()
    for row in _rows():
        used: set[str] = set()
        for tok in row["tests"]:
            module, _, name = tok.partition("::")
            node = _test_functions(module)[name]
            used |= {n.attr for n in ast.walk(node) if isinstance(n, ast.Attribute) and isinstance(n.value, ast.Name)
                     and n.value.id == "pp"}
        reached, todo = set(), list(used)
        while todo:
            name = todo.pop()
            if name in graph and name not in reached:
                reached.add(name)
                todo.extend(graph[name])
        listed = {tok[3:] for tok in row["printed"]}
        assert listed <= reached, f"eq. {row['eq'][0]}: {sorted(listed - reached)} not used by {row['tests']}"


def test_every_printed_formula_is_indexed():
    listed = {tok[3:] for tok in _tokens("printed")}
    assert set(_printed_formulas()) - listed == set(), "printed formulas missing from docs/equations.md"
