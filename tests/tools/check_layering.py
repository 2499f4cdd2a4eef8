#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The layering of docs/architecture.md, checked: every #include "ladle/<module>/..." in
lib/ladle/<m>/ must name <m> itself or a module that <m>'s DEPS (lib/ladle/<m>/CMakeLists.txt,
collected by CMake into ladle_module_deps.txt) reach; and no header under lib/ladle names
CGAL, assimp or VTK. Usage: check_layering.py LIB_DIR MODULE_DEPS_FILE"""
import os
import re
import sys


def closure(deps, m, seen=None):
    seen = set() if seen is None else seen
    for d in deps.get(m, []):
        if d not in seen:
            seen.add(d)
            closure(deps, d, seen)
    return seen


def main():
    lib_dir, deps_file = sys.argv[1], sys.argv[2]
    deps = {}
    for line in open(deps_file):
        if ":" in line:
            name, rest = line.split(":", 1)
            deps[name.strip()] = rest.split()
    problems = []
    include = re.compile(r'^\s*#\s*include\s*[<"]([^">]+)[">]')
    for module in sorted(os.listdir(os.path.join(lib_dir, "ladle"))):
        folder = os.path.join(lib_dir, "ladle", module)
        if not os.path.isdir(folder):
            continue
        if module not in deps:
            problems.append(f"lib/ladle/{module}: no ladle_module() declaration in its CMakeLists.txt")
            continue
        allowed = closure(deps, module) | {module}
        for name in sorted(os.listdir(folder)):
            if not name.endswith((".hpp", ".cpp")):
                continue
            path = os.path.join(folder, name)
            for number, line in enumerate(open(path, encoding="utf-8"), 1):
                m = include.match(line)
                if not m:
                    continue
                target = m.group(1)
                place = f"lib/ladle/{module}/{name}:{number}"
                parts = target.split("/")
                if parts[0] == "ladle" and len(parts) > 2 and parts[1] not in allowed:
                    problems.append(f"{place}: includes {target}, but {module} may use only "
                                    f"{', '.join(sorted(allowed))} (DEPS in lib/ladle/{module}/CMakeLists.txt)")
                if name.endswith(".hpp") and re.match(r"(CGAL/|assimp/|vtk|mpi\.h|zoltan)", target):
                    problems.append(f"{place}: a header names {target} (CGAL, assimp, VTK, MPI and Zoltan stay in "
                                    ".cpp files)")
    for p in problems:
        print(p)
    print(f"check_layering: {len(deps)} modules, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
