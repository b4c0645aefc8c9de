#!/usr/bin/python3
"""scripts/packages.txt (what scripts/setup.sh installs) against what the build, the tests and the
workflow use (CTest setup_packages, label setup). Fails, naming each drift, when

- a REQUIRED find_package/find_path/find_library of the tree's CMake files names no line's
  cmake: user, or a Python module the tree imports comes from no listed package;
- a line names a user that does not exist in the tree (a package nothing needs);
- what a user finds (CMake's cache entry, the command on PATH, the module, the library) is not a
  file of the line's package or of a package it depends on (dpkg).

A line of an opt-in option (--slurm, --viewer) whose package is not installed is checked for its
users' existence only.

    check_packages.py SOURCE_DIR BUILD_DIR
"""
import importlib.util
import os
import re
import shutil
import subprocess
import sys

source, build = sys.argv[1], sys.argv[2]
# A user's PATH may lack the sbin folders (ldconfig; the SLURM and MUNGE daemons).
SYSTEM_PATH = os.environ.get("PATH", "") + ":/usr/sbin:/sbin"


def tracked_files():
    """The tree's files (git's, untracked ones included; without git every file but the build's)."""
    try:
        out = subprocess.run(["git", "-C", source, "ls-files", "-z", "--cached", "--others",
                              "--exclude-standard"], capture_output=True, text=True)
        if out.returncode == 0:
            return [os.path.join(source, f) for f in out.stdout.split("\0") if f]
    except OSError:  # no git: a source archive on a bare machine
        pass
    skip = {os.path.realpath(build), os.path.realpath(os.path.join(source, ".git"))}
    found = []
    for folder, subfolders, names in os.walk(source):
        subfolders[:] = [s for s in subfolders if os.path.realpath(os.path.join(folder, s)) not in skip]
        found += [os.path.join(folder, n) for n in names]
    return found


def read(path):
    try:
        with open(path, encoding="utf-8") as f:
            return f.read()
    except (UnicodeDecodeError, OSError):
        return ""


files = tracked_files()
list_path = os.path.join(source, "scripts", "packages.txt")
texts = {f: read(f) for f in files if os.path.realpath(f) != os.path.realpath(list_path)}
cmake_texts = [t for f, t in texts.items() if f.endswith(("CMakeLists.txt", ".cmake"))]
python_files = [f for f in texts if f.endswith((".py", ".smk")) or os.path.basename(f) == "Snakefile"]
errors = []

# --- the list -------------------------------------------------------------------------------
lines = []  # (package, option or None, [(kind, name, variable)])
for number, line in enumerate(read(list_path).splitlines(), 1):
    words = line.split("#", 1)[0].split()
    if not words:
        continue
    package, rest = words[0], words[1:]
    option = rest.pop(0) if rest and rest[0].startswith("--") else None
    users = []
    for word in rest:
        m = re.fullmatch(r"(cmake|program|python3|library):([\w./+-]+)(?:\((\w+)\))?", word)
        if not m:
            errors.append(f"packages.txt:{number}: '{word}' is not kind:NAME (cmake, program, "
                          "python3, library)")
            continue
        users.append(m.groups())
    if not users:
        errors.append(f"packages.txt:{number}: {package} names no user")
    lines.append((package, option, users))

# --- dpkg: installed packages, what they depend on, who owns a file ----------------------------
status = subprocess.run(
    ["dpkg-query", "-W", "-f", "${Package}\t${db:Status-Status}\t${Depends}, ${Pre-Depends}\t"
     "${Provides}\n"], capture_output=True, text=True, check=True).stdout
depends, providers = {}, {}
for row in status.splitlines():
    name, state, needs, provides = row.split("\t")
    if state != "installed":
        continue
    depends[name] = {re.split(r"[\s(:]", a.strip())[0] for a in re.split(r"[,|]", needs)
                     if a.strip()}
    for virtual in provides.split(","):
        if virtual.strip():
            providers.setdefault(re.split(r"[\s(]", virtual.strip())[0], set()).add(name)


def closure(package):
    """The package and every installed package it depends on, directly or not."""
    seen, todo = set(), [package]
    while todo:
        p = todo.pop()
        for real in ({p} if p in depends else providers.get(p, set())) - seen:
            seen.add(real)
            todo.extend(depends[real])
    return seen


def owners_of(paths):
    """path -> the packages owning it (as given, else with its links resolved); one dpkg-query
    per pass, as each call reads dpkg's whole file database."""
    result = {}
    for resolve in (False, True):
        asked = {p: os.path.realpath(p) if resolve else p for p in paths if not result.get(p)}
        if not asked:
            break
        out = subprocess.run(["dpkg-query", "-S", *sorted(set(asked.values()))],
                             capture_output=True, text=True).stdout
        by_path = {}
        for row in out.splitlines():
            if row.startswith("diversion ") or ": " not in row:
                continue
            names, owned = row.split(": ", 1)
            by_path.setdefault(owned, set()).update(n.strip().split(":")[0] for n in names.split(","))
        for p, candidate in asked.items():
            result[p] = by_path.get(candidate, set())
    return result


# --- what each kind of user finds, and whether it exists in the tree -----------------------
cache = {}
for row in read(os.path.join(build, "CMakeCache.txt")).splitlines():
    m = re.match(r"([\w.+-]+):[A-Z]+=(.*)", row)
    if m:
        cache[m.group(1)] = m.group(2)

required_finds = set()
for text in cmake_texts:
    for m in re.finditer(r"find_(package|path|library)\s*\(\s*([\w.+-]+)([^)]*)\)", text):
        if re.search(r"\bREQUIRED\b", m.group(3)):
            required_finds.add(m.group(2))
all_finds = {m.group(1) for t in cmake_texts
             for m in re.finditer(r"find_(?:package|path|library)\s*\(\s*([\w.+-]+)", t)}

stdlib = set(sys.stdlib_module_names)
local = {os.path.splitext(os.path.basename(f))[0] for f in files if f.endswith(".py")}
imports = {}  # module -> a file importing it
for f in python_files:
    for m in re.finditer(r"^\s*(?:import|from)\s+([A-Za-z_]\w*)", texts[f], re.M):
        if m.group(1) not in stdlib | local:
            imports.setdefault(m.group(1), f)


def mentioned(word):
    return any(re.search(r"(?<![\w.-])" + re.escape(word) + r"(?![\w-])", t)
               for t in texts.values())


def cmake_found(name, variable):
    if variable:
        return cache.get(variable)
    for key in (name + "_DIR", name):
        if cache.get(key) and not cache[key].endswith("NOTFOUND"):
            return cache[key]
    return None


def module_file(name):
    """The file (or package folder) a module is imported from; None where it is not installed."""
    spec = importlib.util.find_spec(name)
    if spec is None:
        return None
    if spec.origin not in (None, "namespace"):
        return spec.origin
    return next(iter(spec.submodule_search_locations or []), None)


def find(kind, name, variable):
    """(exists in the tree, the file it finds or None, what it is in words)"""
    if kind == "cmake":
        exists = name in all_finds or (name.startswith("CMAKE_") and name in cache)
        return exists, cmake_found(name, variable), f"CMake's {variable or name}"
    if kind == "program":
        found = shutil.which(name, path=SYSTEM_PATH)
        return mentioned(name), found, f"the command {name}"
    if kind == "python3":
        return name in imports, module_file(name), f"the Python module {name}"
    ldconfig = shutil.which("ldconfig", path=SYSTEM_PATH) or "/sbin/ldconfig"
    out = subprocess.run([ldconfig, "-p"], capture_output=True, text=True).stdout
    m = re.search(r"^\s*" + re.escape(name) + r" \(.*\) => (\S+)", out, re.M)
    return mentioned(name), m and m.group(1), f"the library {name}"


named = set()
checks = []  # (package, what, the file found)
for package, option, users in lines:
    installed = package in depends
    if not installed and option is None:
        errors.append(f"{package}: not installed (scripts/setup.sh installs it)")
    for kind, name, variable in users:
        named.add((kind, name))
        exists, found, what = find(kind, name, variable)
        if not exists:
            errors.append(f"{package}: {kind}:{name}: no such user in the tree")
        if installed and not found:
            errors.append(f"{package}: {what} is not found")
        elif installed:
            checks.append((package, what, found))

modules = {module: module_file(module) for module in imports}
owner = owners_of([found for _, _, found in checks] + [f for f in modules.values() if f])

for package, what, found in checks:
    if not owner[found] & closure(package):
        errors.append(f"{package}: {what} is {found}, of "
                      f"{', '.join(sorted(owner[found])) or 'no Debian package'}: not {package} "
                      "nor a package it depends on")
for name in sorted(required_finds):
    if ("cmake", name) not in named:
        errors.append(f"find_*({name} ... REQUIRED) in CMake, but no line of packages.txt names "
                      f"cmake:{name}")
listed = set().union(*(closure(p) for p, _, _ in lines if p in depends))
opt_in = {name for _, option, users in lines if option for kind, name, _ in users
          if kind == "python3"}
for module, where in sorted(imports.items()):
    origin = modules[module]
    if origin is None and module not in opt_in:
        errors.append(f"{os.path.relpath(where, source)} imports {module}: not installed, and no "
                      "line of packages.txt names it")
    elif origin is not None and not owner[origin] & listed:
        errors.append(f"{os.path.relpath(where, source)} imports {module} ({origin}): no listed "
                      "package (nor one they depend on) provides it")

for e in errors:
    print("check_packages:", e, file=sys.stderr)
print(f"check_packages: {len(lines)} packages, {len(required_finds)} required CMake finds, "
      f"{len(imports)} imported modules: " + ("FAIL" if errors else "OK"), file=sys.stderr)
sys.exit(1 if errors else 0)
