"""Builds the extension `spacetime._spacetime` with the project's CMake build (the repository two
folders up) and puts it, libspacetime and the built-in plugin library into the package folder
(found there at run time through the RPATH $ORIGIN). Run by `pip install ./Bindings/python`."""
import pathlib
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

HERE = pathlib.Path(__file__).resolve().parent
REPOSITORY = HERE.parent.parent


class CMakeBuild(build_ext):
    """Configures, builds and installs the CMake project into a staging folder, then copies the
    package's shared libraries from there."""

    def build_extension(self, ext):
        build = pathlib.Path(self.build_temp).resolve() / "cmake"
        stage = pathlib.Path(self.build_temp).resolve() / "stage"
        generator = ["-G", "Ninja"] if shutil.which("ninja") else []
        subprocess.check_call(["cmake", "-S", str(REPOSITORY), "-B", str(build), *generator,
                               "-DCMAKE_BUILD_TYPE=Release", "-DSPACETIME_BUILD_TESTS=OFF", "-DSPACETIME_PYTHON=ON",
                               f"-DPython_EXECUTABLE={sys.executable}", f"-DCMAKE_INSTALL_PREFIX={stage}",
                               # Libraries and package in one folder: the module finds libspacetime
                               # beside itself, libspacetime its built-in plugins.
                               "-DCMAKE_INSTALL_LIBDIR=spacetime", "-DSPACETIME_PYTHON_INSTALL_DIR=."])
        subprocess.check_call(["cmake", "--build", str(build)])
        subprocess.check_call(["cmake", "--install", str(build)])
        target = pathlib.Path(self.get_ext_fullpath(ext.name)).parent
        target.mkdir(parents=True, exist_ok=True)
        for stale in target.glob("libspacetime*"):  # from an earlier build in the same build folder
            stale.unlink()
        for library in (stage / "spacetime").iterdir():
            # One copy of each library, under the name the loader looks for: libspacetime's
            # SONAME (the symbolic link to the real file), not its development link or file name.
            versioned = library.name.startswith("libspacetime.so")
            if ".so" in library.name and (not versioned or (library.is_symlink() and
                                                             not (library.parent / library.readlink()).is_symlink())):
                shutil.copy2(library, target / library.name, follow_symlinks=True)


setup(
    packages=["spacetime"],
    ext_modules=[Extension("spacetime._spacetime", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
)
