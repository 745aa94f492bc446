"""setuptools build of the extension midair._core by the project's CMake (no scikit-build on
Debian 12): cmake configures the library and python/ alone and writes _core into the
package folder setuptools asks for. Programs are started with argument vectors."""
import os
import shutil
import subprocess
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = Path(__file__).resolve().parent


class CMakeExtension(Extension):
    def __init__(self, name):
        super().__init__(name, sources=[])


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        out = Path(self.get_ext_fullpath(ext.name)).resolve().parent  # .../midair
        build = Path(self.build_temp).resolve() / "cmake"
        build.mkdir(parents=True, exist_ok=True)
        import pybind11
        args = [
            "cmake", "-S", str(ROOT), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release",
            "-DMIDAIR_BUILD_TOOLS=OFF", "-DMIDAIR_BUILD_TESTS=OFF", "-DMIDAIR_BUILD_BENCH=OFF", "-DMIDAIR_PYTHON=ON",
            f"-DMIDAIR_PYTHON_OUTPUT_DIR={out.parent}", f"-DPython_EXECUTABLE={sys.executable}",
            f"-Dpybind11_DIR={pybind11.get_cmake_dir()}",
        ]
        if os.environ.get("CMAKE_GENERATOR") is None and shutil.which("ninja"):
            args += ["-G", "Ninja"]
        subprocess.run(args, check=True)
        subprocess.run(["cmake", "--build", str(build), "--target", "midair_python", "-j", str(os.cpu_count() or 2)], check=True)


setup(ext_modules=[CMakeExtension("midair._core")], cmdclass={"build_ext": CMakeBuild})
