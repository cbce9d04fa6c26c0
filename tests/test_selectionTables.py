"""Every entry of every run-time selection table is exercised (issue 13).

The tables and their entries are read from the sources: every
``addToRunTimeSelectionTable(base, Class, table)`` (and the boundary
conditions of ``makePatchTypeField``) under src/, with the run-time name of
Class from its ``TypeName("...")``.  An entry counts as exercised when a
case or card the tests run selects it: a dictionary entry ``<keyword>
<name>;`` (a material card's ``model``, a tool's ``contactLaw``, a patch's
``type``, ...) in tests/, tutorials/ or etc/materials/, or the name as a
quoted string in the tests or in the case writers of python/formflow.

Registries that no user selects are listed in REGISTRIES with the reason
they are covered anyway; a new model that no test selects fails here.
"""

import pathlib
import re

import pytest

REPO = pathlib.Path(__file__).resolve().parents[1]

ADD_RE = re.compile(
    r"add(?:Named)?ToRunTimeSelectionTable\s*\(\s*(\w+)\s*,\s*(\w+)\s*,"
    r"\s*(\w+)", re.S)
PATCH_RE = re.compile(r"makePatchTypeField\s*\(\s*(\w+)\s*,\s*(\w+)\s*\)", re.S)
TYPENAME_RE = re.compile(r"TypeName\s*\(\s*\"([^\"]+)\"\s*\)")

# Tables whose entries are not selected by a user's keyword, and why each
# is exercised all the same
REGISTRIES = {
    # Every owner of the restart state is constructed by every restart
    # and every refinement event (sheetState::owners): the restart and
    # refinement tests run them all
    "sheetState": ("test_sheetState.py", "test_sheetRefinement.py"),
}


def _sources(root):
    for path in sorted(root.rglob("*.[CH]")):
        parts = set(path.relative_to(root).parts)
        if "lnInclude" in parts or any(p.startswith("linux") for p in parts):
            continue
        yield path


def _type_name(cls, path):
    """The TypeName of class cls: in its declaration in the registering
    file itself, else its header next to it, else any header named cls.H
    under src/."""
    text = path.read_text(errors="replace")
    m = re.search(r"\bclass\s+" + cls + r"\b[^;]*?" + TYPENAME_RE.pattern,
                  text, re.S)
    if m:
        return m.group(1)
    candidates = [path.with_suffix(".H"), path.parent / (cls + ".H")]
    candidates += sorted((REPO / "src").rglob(cls + ".H"))
    for header in candidates:
        if header.is_file() and "lnInclude" not in header.parts:
            m = TYPENAME_RE.search(header.read_text(errors="replace"))
            if m:
                return m.group(1)
    return None


def selection_tables(root=REPO / "src"):
    """{base: {run-time name: source file}} of every registered entry."""
    tables = {}
    for path in _sources(root):
        text = path.read_text(errors="replace")
        # Macro definitions (a #define's body) are not registrations
        text = re.sub(r"#define[^\n]*(\\\n[^\n]*)*", "", text)
        for base, cls, _table in ADD_RE.findall(text):
            name = _type_name(cls, path)
            assert name, f"{path}: no TypeName for {cls}"
            tables.setdefault(base, {})[name] = path
        for kind, cls in PATCH_RE.findall(text):
            name = _type_name(cls, path)
            assert name, f"{path}: no TypeName for {cls}"
            tables.setdefault(kind, {})[name] = path
    return tables


def _corpus():
    """The text of every case file, card and test the suite runs."""
    texts = []
    for sub in ("tests", "tutorials", "etc/materials", "python/formflow"):
        for path in sorted((REPO / sub).rglob("*")):
            if not path.is_file() or path.suffix in {".png", ".stl", ".vtk",
                                                     ".pyc", ".gz"}:
                continue
            if "__pycache__" in path.parts or path.name == pathlib.Path(
                    __file__).name:
                continue
            try:
                texts.append(path.read_text())
            except UnicodeDecodeError:
                continue
    return "\n".join(texts)


def exercised(name, corpus):
    """Is name selected somewhere: a dictionary entry '<key> name;' or a
    quoted string 'name' / "name"?"""
    esc = re.escape(name)
    return bool(
        re.search(r"(?:^|[\s{;])\w+\s+" + esc + r"\s*;", corpus, re.M)
        or re.search(r"[\"']" + esc + r"[\"']", corpus))


@pytest.fixture(scope="module")
def tables():
    return selection_tables()


@pytest.fixture(scope="module")
def corpus():
    return _corpus()


def test_tables_are_found(tables):
    """The parser sees the families the project is made of (a parser that
    finds nothing would make the coverage test below pass vacuously)."""
    for base in ("viscosityLaw", "equationOfState", "hyperelasticLaw",
                 "crystallisationModel", "solidStateModel",
                 "fibreOrientationModel", "orientationClosure",
                 "functionObject"):
        assert base in tables, f"no table {base}: found {sorted(tables)}"
    assert sum(len(v) for v in tables.values()) >= 25


def test_unselected_name_is_reported(corpus):
    """Negative control: a name no case selects is not exercised."""
    assert not exercised("noSuchModelAnywhere42", corpus)
    assert exercised("CrossWLF", corpus)


def test_every_entry_is_exercised(tables, corpus):
    missing = []
    for base, entries in sorted(tables.items()):
        if base in REGISTRIES:
            for test in REGISTRIES[base]:
                assert (REPO / "tests" / test).is_file(), \
                    f"{base}: the covering test {test} is missing"
            continue
        for name, path in sorted(entries.items()):
            if not exercised(name, corpus):
                missing.append(
                    f"{base}::{name} ({path.relative_to(REPO)})")
    assert not missing, (
        "run-time selectable entries no test or tutorial selects:\n  "
        + "\n  ".join(missing))
