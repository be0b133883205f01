"""Installs the build into a fresh prefix with `cmake --install` (the fixture of the
other Install.* tests) and checks what lands where, as README.md's "Installing" says.

  InstallPrefix.py CMAKE BUILD_DIR PREFIX LIBDIR PLUGIN_DIR PYTHON_DIR CXX VTK_INCLUDES
"""
import glob
import os
import shutil
import subprocess
import sys

cmake, build, prefix, libdir, plugin_dir, python_dir, cxx, vtk_includes = sys.argv[1:9]
if os.path.exists(prefix):
    shutil.rmtree(prefix)  # stale files of an earlier install would hide a missing one
subprocess.run([cmake, "--install", build, "--prefix", prefix], check=True,
               stdout=subprocess.DEVNULL)

expected = [
    os.path.join(plugin_dir, "ShaftRadiosity.so"),
    os.path.join(libdir, "libShaftRadiosityFilters.so"),
    "include/ShaftRadiosity/vtkShaftRadiosityFilter.h",
    "include/ShaftRadiosity/vtkCornellBoxSource.h",
    "include/ShaftRadiosity/ShaftRadiosityFiltersModule.h",
    "include/ShaftRadiosity/OptionLimits.h",  # included by the wrapped filter headers
    os.path.join(libdir, "cmake/ShaftRadiosity/ShaftRadiosityConfig.cmake"),
    os.path.join(libdir, "cmake/ShaftRadiosity/ShaftRadiosityConfigVersion.cmake"),
    os.path.join(libdir, "cmake/ShaftRadiosity/ShaftRadiosity-targets.cmake"),
    os.path.join(python_dir, "shaftradiosity/__init__.py"),
]
missing = [p for p in expected if not os.path.exists(os.path.join(prefix, p))]
if missing:
    raise SystemExit("FAIL: not installed: %s" % missing)
wrapped = glob.glob(os.path.join(prefix, python_dir, "shaftradiosity", "ShaftRadiosityFilters*.so"))
if not wrapped:
    raise SystemExit("FAIL: no wrapped Python module in the installed package")
# The engine is folded into the module library; no header of the engine but
# OptionLimits.h belongs in the install (the wrapped headers include no other).
engine = [h for h in ("Scene.h", "Radiosity.h", "Executor.h")
          if os.path.exists(os.path.join(prefix, "include/ShaftRadiosity", h))]
if engine:
    raise SystemExit("FAIL: engine headers installed: %s" % engine)

# Every installed header compiles on its own with only the install and VTK's headers
# on the include path: none reaches for an engine header left in the source tree.
include = os.path.join(prefix, "include", "ShaftRadiosity")
flags = ["-std=c++17", "-fsyntax-only", "-I" + include] + [
    "-I" + d for d in vtk_includes.split(";") if d]
for header in sorted(os.listdir(include)):
    run = subprocess.run([cxx, *flags, "-x", "c++", os.path.join(include, header)],
                         capture_output=True, text=True)
    if run.returncode != 0:
        raise SystemExit("FAIL: installed %s does not compile alone:\n%s"
                         % (header, run.stderr[-2000:]))
print("headers compile alone:", ", ".join(sorted(os.listdir(include))))

# Installed binaries find each other inside the prefix, never through the build tree.
build_real = os.path.realpath(build)
for so in [os.path.join(prefix, expected[0]), os.path.join(prefix, expected[1])] + wrapped:
    dynamic = subprocess.run(["readelf", "-d", so], check=True, capture_output=True,
                             text=True).stdout
    paths = [line.split("[", 1)[1].rstrip("]") for line in dynamic.splitlines()
             if "(RUNPATH)" in line or "(RPATH)" in line]
    if any(build_real in p or build in p for p in paths):
        raise SystemExit("FAIL: %s has a run path into the build tree: %s" % (so, paths))
    print(os.path.relpath(so, prefix), "run path:", paths or "none")
print("ok: installed into", prefix)
