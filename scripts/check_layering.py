#!/usr/bin/env python3
"""The direction of dependence of docs/architecture.md "Modules and the direction of dependence", checked on every #include of src/.

Target links enforce it for libraries; this also catches a header-only include across the
line (core and learn must never see Bullet, GL, assimp or JSON headers)."""
import pathlib
import re
import sys

# module -> the project modules and third-party include prefixes it may use
ALLOWED = {
    "core": ({"core"}, set()),
    "learn": ({"core", "learn"}, {"glpk.h", "hwy/"}),
    "tune": ({"core", "tune"}, set()),
    "io": ({"core", "learn", "tune", "io"}, {"nlohmann/", "urdf_parser/", "tinyxml.h"}),
    "physics": ({"core", "physics"}, {"btBulletDynamicsCommon", "BulletDynamics/", "BulletCollision/", "LinearMath/", "Eigen/"}),
    "render": ({"core", "render"}, {"GL/", "assimp/", "cairo", "png", "Eigen/"}),
    "experiment": ({"core", "learn", "tune", "io", "physics", "render", "experiment"}, set()),
    "cli": ({"core", "learn", "tune", "io", "physics", "render", "experiment", "mpi", "cli"}, {"CLI/", "nlohmann/"}),
    "mpi": ({"core", "learn", "tune", "io", "experiment", "mpi"}, {"mpi.h"}),
    # the Python module: a front end beside cli (it never includes cli), pybind11 its own
    "python": ({"core", "learn", "tune", "io", "physics", "render", "experiment", "python"}, {"pybind11/"}),
}
# io headers a module may not include although it may use io: experiment takes the definitions the
# door loaded (docs/architecture.md "Inputs at the door") and never reads a robot or model file
FORBIDDEN = {
    "experiment": {"io/robot_json.hpp", "io/robot_urdf.hpp", "io/urdf_check.hpp", "io/transition_json.hpp",
                   "io/run_inputs.hpp"},
}
THIRD_PARTY = ("nlohmann/", "CLI/", "GL/", "assimp/", "btBullet", "Bullet", "LinearMath/", "Eigen/", "cairo", "png",
               "glpk", "hwy/", "benchmark/", "gtest/", "pybind11/", "mpi.h", "urdf", "tinyxml")
MODULES = set(ALLOWED)

root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parent.parent / "src")
bad = []
for path in sorted(root.rglob("*")):
    if path.suffix not in {".hpp", ".cpp", ".h", ".in"}:
        continue
    module = path.relative_to(root).parts[0]
    own, third = ALLOWED.get(module, (set(), set()))
    for n, line in enumerate(path.read_text().splitlines(), 1):
        m = re.match(r'\s*#\s*include\s*[<"]([^>"]+)[>"]', line)
        if not m:
            continue
        inc = m.group(1)
        head = inc.split("/")[0]
        if head in MODULES and "/" in inc:
            if head not in own or inc in FORBIDDEN.get(module, set()):
                bad.append(f"{path}:{n}: {module} may not include {inc}")
        elif inc.startswith(THIRD_PARTY) and not inc.startswith(tuple(third)):
            bad.append(f"{path}:{n}: {module} may not include {inc}")
for b in bad:
    print(b)
print("layering: ok" if not bad else f"layering: {len(bad)} violation(s)")
sys.exit(1 if bad else 0)
