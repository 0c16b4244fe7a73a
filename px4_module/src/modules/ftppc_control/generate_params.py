#!/usr/bin/env python3
"""Generate the C++ parameter tables of ftppc_control from its module yaml files, their one source.

PX4's convention: the module's yaml files (module.yaml, and module_baselines.yaml in a build
with the baselines) define every parameter (name, type, default, range, unit, description)
and code is generated from them. This writes one header, ftppc_params.hpp, with
  - ftppc::param_default::NAME: each default, which StackParams and FaultParams initialise
    their fields with;
  - ftppc::StackParamId / kStackParamInfo: the rows of the control stack (every group but
    the ones below), in the files' order;
  - ftppc::FaultParamId / kFaultParamInfo: the rows of the fault-injection part (group
    "FTPPC Fault Injection"), in the files' order; left out when there are none (a flight
    build has no fault injection).
The group "FTPPC PX4 Shell" belongs to the PX4 shell alone (DEFINE_PARAMETERS) and is not
written. A unit that PX4's list lacks is kept out of 'unit' (PX4 refuses it) and named by a
line "Unit: U (not in PX4's unit list)." of description.long; the tables carry it.

Usage: generate_params.py --module-yaml FILE [FILE ...] --out FILE   (exit 2 with one line on bad input)
"""
from __future__ import annotations

import argparse
import math
import re
import sys
from dataclasses import dataclass
from pathlib import Path

import yaml

FAULT_GROUP = "FTPPC Fault Injection"
SHELL_GROUP = "FTPPC PX4 Shell"
_EXTRA_UNIT = re.compile(r"^\s*Unit: (?P<unit>\S+) \(not in PX4's unit list\)\.\s*$", re.M)
_NAME = re.compile(r"^[0-9A-Z_]{1,16}$")


class ParamError(Exception):
    """module.yaml cannot be turned into a table (the message names the parameter)."""


@dataclass(frozen=True)
class Row:
    name: str
    description: str
    is_float: bool
    default: float
    min_value: float
    max_value: float
    unit: str


def _number(name: str, key: str, value: object) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ParamError(f"{name}: {key} {value!r} is not a finite number")
    return float(value)


def _range(name: str, d: dict[str, object]) -> tuple[float, float]:
    ptype = d.get("type")
    if ptype == "boolean":
        return 0.0, 1.0
    if ptype == "enum":
        values = d.get("values")
        if not isinstance(values, dict) or not values:
            raise ParamError(f"{name}: enum without values")
        keys = [_number(name, "enum value", k) for k in values]
        return min(keys), max(keys)
    if "min" not in d or "max" not in d:
        raise ParamError(f"{name}: {ptype} needs min and max")
    return _number(name, "min", d["min"]), _number(name, "max", d["max"])


def _unit(d: dict[str, object]) -> str:
    unit = d.get("unit")
    if isinstance(unit, str):
        return unit
    desc = d.get("description")
    long = desc.get("long") if isinstance(desc, dict) else None
    found = _EXTRA_UNIT.search(long) if isinstance(long, str) else None
    return found["unit"] if found else ""


def row(name: str, d: dict[str, object]) -> Row:
    if not _NAME.match(name):
        raise ParamError(f"{name}: name must match [0-9A-Z_] and be at most 16 characters")
    ptype = d.get("type")
    if ptype not in ("float", "int32", "boolean", "enum"):
        raise ParamError(f"{name}: type {ptype!r} has no table form")
    desc = d.get("description")
    short = desc.get("short") if isinstance(desc, dict) else None
    if not isinstance(short, str) or not short or len(short) > 70 or '"' in short or "\\" in short:
        raise ParamError(f"{name}: description.short must be 1..70 characters without quotes")
    lo, hi = _range(name, d)
    default = _number(name, "default", d.get("default"))
    if not lo <= default <= hi:
        raise ParamError(f"{name}: default {default:g} outside [{lo:g}, {hi:g}]")
    if ptype != "float" and any(v != int(v) for v in (default, lo, hi)):
        raise ParamError(f"{name}: {ptype} with a non-integer default or range")
    return Row(name, short, ptype == "float", default, lo, hi, _unit(d))


def load(module_yaml: Path, stack: list[Row], fault: list[Row]) -> None:
    """Appends the file's rows to the stack's and the fault part's tables."""
    try:
        doc = yaml.safe_load(module_yaml.read_text(encoding="utf-8"))
    except (OSError, yaml.YAMLError) as exc:
        raise ParamError(f"cannot read: {exc}".splitlines()[0]) from exc
    if not isinstance(doc, dict) or not isinstance(doc.get("parameters"), list):
        raise ParamError("no 'parameters' list")
    for group in doc["parameters"]:
        name = group.get("group") if isinstance(group, dict) else None
        defs = group.get("definitions") if isinstance(group, dict) else None
        if not isinstance(name, str) or not isinstance(defs, dict):
            raise ParamError("every parameters entry needs 'group' and 'definitions'")
        if name == SHELL_GROUP:
            continue
        target = fault if name == FAULT_GROUP else stack
        for key, value in defs.items():
            if any(r.name == str(key) for r in stack + fault):
                raise ParamError(f"{key}: defined twice")
            target.append(row(str(key), value if isinstance(value, dict) else {}))


def _float(v: float) -> str:
    text = repr(v)
    return text + "f" if ("." in text or "e" in text) else text + ".f"


def _defaults(rows: list[Row]) -> str:
    lines = []
    for r in rows:
        if r.is_float:
            lines.append(f"constexpr float {r.name} = {_float(r.default)};")
        else:
            lines.append(f"constexpr int32_t {r.name} = {int(r.default)};")
    return "\n".join(lines)


def _table(kind: str, rows: list[Row]) -> str:
    ids = "\n".join(f"\t{r.name}," for r in rows)
    info = "\n".join(
        f'\t{{"{r.name}", "{r.description}", ParamType::{"Float" if r.is_float else "Int32"}, '
        f'{_float(r.default)}, {_float(r.min_value)}, {_float(r.max_value)}, "{r.unit}"}},'
        for r in rows)
    return (f"enum class {kind}ParamId : uint16_t {{\n{ids}\n\tCount\n}};\n\n"
            f"constexpr ParamInfo k{kind}ParamInfo[] = {{\n{info}\n}};\n"
            f"static_assert(sizeof(k{kind}ParamInfo) / sizeof(k{kind}ParamInfo[0]) == "
            f"static_cast<size_t>({kind}ParamId::Count), \"one row per id\");\n")


def header(stack: list[Row], fault: list[Row], source: str) -> str:
    return (f"// GENERATED from {source} by generate_params.py at build time: edit the yaml.\n"
            "#pragma once\n\n#include <cstddef>\n#include <cstdint>\n\n#include \"param_info.hpp\"\n\n"
            "namespace ftppc {\n\nnamespace param_default {\n"
            + _defaults(stack + fault) + "\n}  // namespace param_default\n\n"
            + _table("Stack", stack) + ("\n" + _table("Fault", fault) if fault else "") + "\n}  // namespace ftppc\n")


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--module-yaml", type=Path, nargs="+", required=True)
    parser.add_argument("--out", type=Path, required=True)
    args = parser.parse_args(argv)
    stack: list[Row] = []
    fault: list[Row] = []
    for path in args.module_yaml:
        try:
            load(path, stack, fault)
        except ParamError as exc:
            print(f"generate_params: {path}: {exc}", file=sys.stderr)
            return 2
    text = header(stack, fault, " + ".join(p.name for p in args.module_yaml))
    args.out.parent.mkdir(parents=True, exist_ok=True)
    if not args.out.exists() or args.out.read_text(encoding="utf-8") != text:
        args.out.write_text(text, encoding="utf-8")  # unchanged output keeps dependants built
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
