"""Builds the Python package hvg with CMake (the same build as the C++ library; docs/python.md):
`python3 -m pip install . --no-build-isolation` works offline with Debian's python3-setuptools,
pybind11-dev and the C++ build's packages (scripts/install-deps.sh)."""
import os
import pathlib
import re
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).resolve().parent


def version():
    text = (ROOT / "CMakeLists.txt").read_text()
    return re.search(r"project\(hvg VERSION ([0-9.]+)", text).group(1)


class CMakeBuild(build_ext):
    """Configures a Release build of the module only (no tests, demos, benchmarks or OMPL) for
    this interpreter, builds the target hvg_python and copies the extension into the package."""

    def build_extension(self, ext):
        build = pathlib.Path(self.build_temp).resolve() / "cmake"
        generator = ["-G", "Ninja"] if shutil.which("ninja") else []
        launcher = os.environ.get("HVG_LAUNCHER") or shutil.which("ccache")
        subprocess.run(["cmake", "-S", str(ROOT), "-B", str(build), *generator,
                        "-DCMAKE_BUILD_TYPE=Release", "-DHVG_PYTHON=ON", "-DHVG_BUILD_TESTS=OFF",
                        "-DHVG_BUILD_DEMOS=OFF", "-DHVG_BUILD_BENCH=OFF", "-DHVG_BUILD_OMPL=OFF",
                        "-DHVG_INSTALL=OFF", f"-DPython_EXECUTABLE={sys.executable}",
                        *([f"-DCMAKE_CXX_COMPILER_LAUNCHER={launcher}"] if launcher else [])],
                       check=True)
        subprocess.run(["cmake", "--build", str(build), "--target", "hvg_python", "--parallel",
                        str(os.cpu_count() or 1)], check=True)
        built = next((build / "python" / "hvg").glob("_hvg*.so"))
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built, target)


setup(
    version=version(),
    ext_modules=[Extension("hvg._hvg", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    # Beside build/ (the C++ build), not in it.
    options={"build": {"build_base": "build-python"}},
)
