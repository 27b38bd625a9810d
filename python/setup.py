"""Builds the extension discoverage._discoverage with the project's CMake build.

A setuptools build_ext that configures the repository (the parent of this directory) with only
the libraries and the Python module, builds the `_discoverage` target, and puts it into the
package. The CMake build directory is <repository>/build/python-package, so repeated installs are
incremental (and share ccache entries with build/release when CMAKE_CXX_COMPILER_LAUNCHER=ccache
is set in the environment). Extra CMake arguments: DISCOVERAGE_CMAKE_ARGS.
"""

import os
import pathlib
import shlex
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

HERE = pathlib.Path(__file__).resolve().parent
REPOSITORY = HERE.parent


class CMakeExtension(Extension):
    def __init__(self, name):
        super().__init__(name, sources=[])


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build_dir = REPOSITORY / "build" / "python-package"
        build_dir.mkdir(parents=True, exist_ok=True)
        args = [
            "cmake", "-S", str(REPOSITORY), "-B", str(build_dir), "-G", "Ninja" if shutil.which("ninja") else "Unix Makefiles",
            "-DCMAKE_BUILD_TYPE=RelWithDebInfo",
            "-DDISCOVERAGE_BUILD_TESTS=OFF", "-DDISCOVERAGE_BUILD_BENCH=OFF", "-DDISCOVERAGE_BUILD_EXAMPLES=OFF",
            "-DDISCOVERAGE_BUILD_PYTHON=ON", f"-DPython3_EXECUTABLE={sys.executable}",
        ]
        if os.environ.get("CMAKE_CXX_COMPILER_LAUNCHER"):
            args.append(f"-DCMAKE_CXX_COMPILER_LAUNCHER={os.environ['CMAKE_CXX_COMPILER_LAUNCHER']}")
        args += shlex.split(os.environ.get("DISCOVERAGE_CMAKE_ARGS", ""))
        subprocess.run(args, check=True)
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", str(min(os.cpu_count() or 1, 2)))
        subprocess.run(["cmake", "--build", str(build_dir), "--target", "_discoverage", "-j", jobs], check=True)
        built = next((build_dir / "python" / "discoverage").glob("_discoverage*.so"))
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(built, target)


setup(ext_modules=[CMakeExtension("discoverage._discoverage")], cmdclass={"build_ext": CMakeBuild})
