"""The column registry lib/core/columns.yaml, the one source of the names and units of the
tools' series columns (the tools compile it in as anisogran::column::<name>): COLUMN maps each
name to its Column, COL holds them as attributes (COL.scaled_pressure), so that a script never
types a column name; a name the registry lacks is an AttributeError where it is used.

A Column is the name itself (a str) with .unit and .description. Families such as
delta_<response> are expanded as the build expands them (the rule is at the file's top)."""

import os
import re
import types

import yaml

REGISTRY_FILE = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                              os.pardir, os.pardir, "lib", "core", "columns.yaml"))
_PATTERN = re.compile(r"([a-z0-9_]*)<([a-z][a-z0-9_]*)>([a-z0-9_]*)")


class Column(str):
    """A column name with its unit and description."""

    def __new__(cls, name, unit, description):
        self = super().__new__(cls, name)
        self.unit = unit
        self.description = description
        return self


def load(path=REGISTRY_FILE):
    """{name: Column} in the registry's order, families expanded; ValueError on an entry of no
    known form, a set member that is no column above, or a name listed twice."""
    with open(path) as f:
        entries = yaml.safe_load(f)
    columns, sets = {}, {}

    def add(name, unit, description):
        if name in columns:
            raise ValueError(f"{path}: column '{name}' is listed twice")
        columns[name] = Column(name, unit, description)

    for key, entry in entries.items():
        pattern = _PATTERN.fullmatch(key)
        if pattern is None:
            add(key, entry["unit"], entry["description"])
        elif set(entry) == {"members"} and not pattern[1] and not pattern[3]:
            missing = [m for m in entry["members"] if m not in columns]
            if missing:
                raise ValueError(f"{path}: set {key}: {missing} are no columns listed above")
            sets[pattern[2]] = [columns[m] for m in entry["members"]]
        elif set(entry) == {"description"} and pattern[2] in sets:
            for member in sets[pattern[2]]:
                add(pattern[1] + member + pattern[3], member.unit,
                    f"{entry['description']}: {member.description}")
        else:
            raise ValueError(f"{path}: entry {key}: neither a column, a set nor a family of a set "
                             "above")
    return columns


def family_affixes(path=REGISTRY_FILE):
    """The prefixes and suffixes of the registry's families (delta_, _plus, ...)."""
    with open(path) as f:
        keys = list(yaml.safe_load(f))
    affixes = set()
    for key in keys:
        pattern = _PATTERN.fullmatch(key)
        if pattern:
            affixes.update(a for a in (pattern[1], pattern[3]) if a)
    return affixes


COLUMN = load()
COL = types.SimpleNamespace(**COLUMN)
