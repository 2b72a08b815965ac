"""The compiled stepper: the co-simulation's per-step SUMO reads in C++ (``_stepper.cpp``).

libsumo's Python module turns every value it returns into Python objects (a tuple per
position, a dict of dicts per context subscription), and with a dozen calls per step that
conversion costs about a tenth of SUMO's own step. The stepper advances SUMO and reads the
same values through SUMO's C++ API (the headers ship with ``eclipse-sumo``), in the SUMO that
libsumo's module has loaded: it is linked against libsumo's ``_libsumo.so``, which the dynamic
loader shares with the module, so both see one simulation.

It is compiled on first use, as numba compiles its kernels, with the C++ compiler that builds
Python's extensions (``g++`` or ``$CXX``), and kept in a cache folder (``$CAMPUS_MOD_CACHE``,
else ``$XDG_CACHE_HOME/campus-mod``, else ``~/.cache/campus-mod``) under a name that hashes the
source, the compiler command and the libsumo build; later processes only load it. Where it
cannot be built or loaded (no compiler, no headers, headers of another SUMO version than
libsumo's) :func:`load` returns None and the loop reads through libsumo's Python API: the same
values, so the same outputs, only slower. ``CAMPUS_MOD_STEPPER=off`` turns it off.
"""

from __future__ import annotations

import hashlib
import importlib.machinery
import importlib.metadata
import importlib.util
import os
import shlex
import shutil
import subprocess
import sys
import sysconfig
import tempfile
from pathlib import Path
from types import ModuleType

SOURCE = Path(__file__).with_name("_stepper.cpp")
#: Environment variable that turns the stepper off (``off``, ``0`` or ``no``).
SWITCH = "CAMPUS_MOD_STEPPER"
#: Seconds a compilation may take before it is given up (then the Python reads are used).
COMPILE_TIMEOUT_S = 120.0

#: This process's attempt: the module (None if it could not be had) and why not.
_LOADED: dict[str, tuple[ModuleType | None, str]] = {}
#: Why the stepper is not in use (empty while it is, or before :func:`load` was called).
why_not: str = ""


def cache_dir() -> Path:
    """Where compiled steppers are kept."""
    if os.environ.get("CAMPUS_MOD_CACHE"):
        return Path(os.environ["CAMPUS_MOD_CACHE"])
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "campus-mod"


def enabled() -> bool:
    """False when ``$CAMPUS_MOD_STEPPER`` turns the stepper off."""
    return os.environ.get(SWITCH, "").strip().lower() not in ("off", "0", "no", "false")


def _build_inputs() -> tuple[list[str], Path]:
    """The compiler command (without output) and the folder of ``_libsumo.so``.

    Raises
    ------
    RuntimeError
        Something the build needs is missing (its text says what).
    """
    libsumo = importlib.util.find_spec("libsumo")
    sumo = importlib.util.find_spec("sumo")
    if libsumo is None or libsumo.origin is None:
        raise RuntimeError("libsumo is not installed")
    lib_dir = Path(libsumo.origin).parent
    if not (lib_dir / "_libsumo.so").is_file():
        raise RuntimeError(f"no _libsumo.so in {lib_dir}")
    if sumo is None or sumo.origin is None:
        raise RuntimeError("eclipse-sumo (SUMO's C++ headers) is not installed")
    include = Path(sumo.origin).parent / "include"
    if not (include / "libsumo" / "libsumo.h").is_file():
        raise RuntimeError(f"no libsumo/libsumo.h in {include}")
    versions = {d: importlib.metadata.version(d) for d in ("libsumo", "eclipse-sumo")}
    if len(set(versions.values())) != 1:
        raise RuntimeError(f"SUMO's headers and libsumo differ in version ({versions})")
    cxx = shlex.split(os.environ.get("CXX") or "g++")
    if shutil.which(cxx[0]) is None:
        raise RuntimeError(f"no C++ compiler ({cxx[0]!r} is not on PATH)")
    cmd = [*cxx, "-O2", "-std=c++17", "-shared", "-fPIC", "-fvisibility=hidden",
           f"-I{sysconfig.get_paths()['include']}", f"-I{include}", str(SOURCE),
           f"-L{lib_dir}", "-l:_libsumo.so", f"-Wl,-rpath,{lib_dir}"]
    return cmd, lib_dir


def _key(cmd: list[str], lib_dir: Path) -> str:
    st = (lib_dir / "_libsumo.so").stat()
    h = hashlib.sha256(SOURCE.read_bytes())
    h.update("\0".join([*cmd, str(st.st_size), str(st.st_mtime_ns), sys.version]).encode())
    return h.hexdigest()[:16]


def build(target: Path | None = None) -> Path:
    """Compile the stepper (or find it compiled) and return the path of the module.

    Parameters
    ----------
    target : Path, optional
        The cache folder (default :func:`cache_dir`).

    Raises
    ------
    RuntimeError
        It cannot be built (what is missing, or the compiler's last lines).
    """
    cmd, lib_dir = _build_inputs()
    folder = target or cache_dir()
    suffix = importlib.machinery.EXTENSION_SUFFIXES[0]
    path = folder / f"_stepper-{_key(cmd, lib_dir)}{suffix}"
    if path.is_file():
        return path
    folder.mkdir(parents=True, exist_ok=True)
    # compiled beside its final name and renamed: processes that build at once never load a
    # half-written file
    fd, tmp = tempfile.mkstemp(prefix=".stepper-", suffix=suffix, dir=folder)
    os.close(fd)
    try:
        proc = subprocess.run([*cmd, "-o", tmp], capture_output=True, text=True,
                              timeout=COMPILE_TIMEOUT_S)
        if proc.returncode != 0:
            tail = " | ".join((proc.stderr or proc.stdout).strip().splitlines()[-3:])
            raise RuntimeError(f"the C++ compiler failed: {tail}")
        os.chmod(tmp, 0o755)  # mkstemp's 0600, as other builds leave their modules
        os.replace(tmp, path)
    except subprocess.TimeoutExpired:
        raise RuntimeError(f"the C++ compiler took over {COMPILE_TIMEOUT_S:g} s") from None
    finally:
        Path(tmp).unlink(missing_ok=True)
    return path


def load() -> ModuleType | None:
    """The compiled stepper module, or None where it is off or cannot be had (:data:`why_not`
    then says why). Built on the first call in an environment, loaded once per process."""
    global why_not
    if not enabled():
        why_not = f"turned off by {SWITCH}"
        return None
    if "module" in _LOADED:
        module, why_not = _LOADED["module"]
        return module
    module = None
    try:
        # called by a running SumoSession, with libsumo's module loaded: the dynamic loader
        # gives the stepper that same _libsumo.so
        path = build()
        spec = importlib.util.spec_from_file_location("_stepper", path)
        if spec is None or spec.loader is None:
            raise RuntimeError(f"{path}: not loadable")
        module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
        why_not = ""
    except (RuntimeError, OSError, ImportError, subprocess.SubprocessError) as exc:
        why_not = str(exc) or type(exc).__name__
        module = None
    _LOADED["module"] = (module, why_not)
    return module
