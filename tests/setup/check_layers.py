#!/usr/bin/python3
"""The library's layers as lib/CMakeLists.txt declares them, held by every #include in lib/:
a file of module M includes only headers of M and of the modules M links (anisogran_module(M
...), transitively; `anisogran` stands for every library module), and <CLI/CLI.hpp> only where
M links CLI11::CLI11 (the app layer). CLI11 and the other header-only packages sit in
/usr/include, so a wrong include would compile; this test is what keeps the layers.
tests/setup/check_layers.py; exit 0 pass, 1 fail."""

import os
import re
import sys

TOP = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
LIB = os.path.join(TOP, "lib")
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^>"]+)[>"]', re.M)


def declared_modules():
    """module -> (modules it links directly, whether it links CLI11)."""
    with open(os.path.join(LIB, "CMakeLists.txt")) as f:
        text = re.sub(r"#.*", "", f.read())
    modules = {}
    for name, arguments in re.findall(r"anisogran_module\((\w+)([^)]*)\)", text):
        if name == "name":  # the function's own definition
            continue
        words = arguments.split()
        modules[name] = ({w[len("anisogran_"):] for w in words if w.startswith("anisogran_")}
                         | ({"*"} if "anisogran" in words else set()), "CLI11::CLI11" in words)
    return modules


def closure(modules, name):
    library = {m for m, (_, cli) in modules.items() if not cli}
    seen, todo = set(), [name]
    while todo:
        for dep in modules[todo.pop()][0]:
            for m in (library if dep == "*" else {dep}):
                if m not in seen:
                    seen.add(m)
                    todo.append(m)
    return seen


def main():
    modules = declared_modules()
    if "core" not in modules or "app" not in modules:
        print(f"check_layers: FAIL lib/CMakeLists.txt declares {sorted(modules)}")
        return 1
    problems, files = [], 0
    for name in sorted(modules):
        allowed = closure(modules, name) | {name}
        links_cli = modules[name][1] or any(modules[m][1] for m in allowed)
        for folder, _, names in os.walk(os.path.join(LIB, name)):
            for file in names:
                if not file.endswith((".hpp", ".cpp", ".in")):
                    continue
                path = os.path.join(folder, file)
                files += 1
                with open(path) as f:
                    for header in INCLUDE.findall(f.read()):
                        top = header.split("/")[0]
                        where = os.path.relpath(path, TOP)
                        if header.startswith("CLI/") and not links_cli:
                            problems.append(f"{where}: <{header}> in module {name}, which does "
                                            "not link CLI11 (only the app layer does)")
                        elif top in modules and top not in allowed:
                            others = sorted(allowed - {name})
                            problems.append(f"{where}: includes {header}, but module {name} "
                                            + (f"links only {others}" if others
                                               else "links no other module"))
    for p in problems:
        print("check_layers: FAIL", p)
    print(f"check_layers: {len(modules)} modules, {files} files, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
