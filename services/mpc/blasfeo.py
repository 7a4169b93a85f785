"""BLASFEO, the linear algebra under casadi's HPIPM, compiled for this CPU's AVX2 and FMA.

casadi's wheel ships BLASFEO built for its GENERIC target (scalar C kernels, no ymm
instruction in ``libblasfeo.so``). An interior-point iteration of the MPC's QP is a Riccati
recursion over N = 100 stages of dense (nx + nu) = 27 wide blocks, and with the generic
kernels it took about 1.3 ms, three quarters of a tick's solve. The same BLASFEO commit
compiled for ``X64_INTEL_HASWELL`` (256-bit FMA kernels) solves the same QPs to the same
iterates (equal to 1e-9, ``tests/test_blasfeo.py``) in 0.45-0.65 of the time (Fig. 5a's pick
solve p50, measured beside each other).

How it is swapped in: casadi dlopens its HPIPM plugin on the first ``ca.conic(..., "hpipm")``,
and the plugin's ``NEEDED libblasfeo.so.0`` (``RUNPATH $ORIGIN``) is looked up by soname
first among the objects already mapped. :func:`load` maps this build, whose soname is the
same, before that happens, so the plugin binds to it; casadi's files are not touched.

- :func:`build` compiles ``third_party/blasfeo`` (``make install`` runs :func:`main`, which
  says why and leaves casadi's in place on a CPU without AVX2 and FMA, or where the build
  fails);
- :func:`load` chooses, once per process: this build where it is installed and the CPU can
  run it, else casadi's own. ``SMMP_BLASFEO=casadi`` keeps casadi's.
"""

from __future__ import annotations

import ctypes
import os
import shutil
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import Literal

from pydantic_settings import BaseSettings, SettingsConfigDict

__all__ = [
    "BlasfeoBuildError",
    "BlasfeoSettings",
    "Choice",
    "build",
    "cpu_can_run",
    "default_library",
    "load",
    "mapped",
]

SONAME = "libblasfeo.so.0"
REQUIRED_CPU_FLAGS = frozenset({"avx2", "fma"})
# the flags upstream's CMake gives TARGET=X64_INTEL_HASWELL, LA=HIGH_PERFORMANCE, BLAS_API=ON
# at this commit (its flags.make); third_party/blasfeo/sources.txt is its list of objects
_DEFINES = [
    "-DLA_HIGH_PERFORMANCE",
    "-DMF_PANELMAJ",
    "-DBLAS_API",
    "-DOS_LINUX",
    "-DTARGET_X64_INTEL_HASWELL",
    "-DTARGET_PHANTOM",
    "-DNDEBUG",
]
_C_FLAGS = [
    *_DEFINES,
    "-DBLASFEO_REF_API",
    "-DDP_ROUTINES",
    "-DSP_ROUTINES",
    "-DK_MAX_STACK=300",
    "-DUSE_C99_MATH",
    "-DEXT_DEP",
    "-DEXT_DEP_MALLOC",
    "-DEXTERNAL_BLAS_NONE",
    "-m64",
    "-mavx",
    "-mavx2",
    "-mfma",
    "-O3",
    "-fPIC",
]
_ASM_FLAGS = [*_DEFINES, "-DMACRO_LEVEL=1", "-O3", "-fPIC"]


class BlasfeoSettings(BaseSettings):
    """Which BLASFEO the MPC's HPIPM uses. Env: ``SMMP_BLASFEO``, ``SMMP_BLASFEO_LIBRARY``."""

    model_config = SettingsConfigDict(env_prefix="SMMP_", extra="ignore")

    blasfeo: Literal["auto", "casadi"] = "auto"
    blasfeo_library: Path | None = None  # default: default_library()


@dataclass(frozen=True)
class Choice:
    """The BLASFEO this process uses: ``kind`` ("avx2" or "casadi"), the file mapped (None
    before anything mapped casadi's), and why."""

    kind: Literal["avx2", "casadi"]
    path: Path | None
    reason: str


class BlasfeoBuildError(RuntimeError):
    """The compiler or the linker refused: the command and what it printed."""

    def __init__(self, command: list[str], output: str) -> None:
        super().__init__(f"{' '.join(command)}\n{output}")
        self.command, self.output = command, output


def default_library() -> Path:
    """Where :func:`build` installs the library: this interpreter's prefix (the venv, or the
    image's Python), beside nothing of casadi's."""
    return Path(sys.prefix) / "lib" / "smmp" / SONAME


def cpu_flags(cpuinfo: Path = Path("/proc/cpuinfo")) -> frozenset[str]:
    """The first processor's feature flags (empty where /proc/cpuinfo says none)."""
    try:
        text = cpuinfo.read_text()
    except OSError:
        return frozenset()
    for line in text.splitlines():
        key, _, value = line.partition(":")
        if key.strip() == "flags":
            return frozenset(value.split())
    return frozenset()


def cpu_can_run() -> bool:
    """Whether this CPU has the instructions the Haswell kernels use."""
    return cpu_flags() >= REQUIRED_CPU_FLAGS


def mapped() -> list[Path]:
    """The BLASFEO files mapped into this process (from /proc/self/maps)."""
    try:
        lines = Path("/proc/self/maps").read_text().splitlines()
    except OSError:
        return []
    paths = {line.split(maxsplit=5)[-1] for line in lines if "libblasfeo" in line}
    return sorted(Path(p) for p in paths)


_choice: Choice | None = None


def load(settings: BlasfeoSettings | None = None) -> Choice:
    """Map the AVX2 build if this process may use it; call before the first HPIPM solver is
    made (later calls return the first call's choice)."""
    global _choice
    if _choice is None:
        _choice = _choose(settings or BlasfeoSettings())
    return _choice


def _choose(settings: BlasfeoSettings) -> Choice:
    already = mapped()
    library = settings.blasfeo_library or default_library()
    if already:
        kind = "avx2" if library.resolve() in {p.resolve() for p in already} else "casadi"
        return Choice(kind, already[0], "mapped before the choice was made")
    if settings.blasfeo == "casadi":
        return Choice("casadi", None, "SMMP_BLASFEO=casadi")
    if not library.is_file():
        return Choice("casadi", None, f"no AVX2 build at {library} (make install builds it)")
    if not cpu_can_run():
        return Choice("casadi", None, "this CPU lacks AVX2 or FMA")
    ctypes.CDLL(str(library), mode=os.RTLD_NOW | os.RTLD_GLOBAL)
    return Choice("avx2", library, "built for X64_INTEL_HASWELL")


def build(source: Path, library: Path | None = None, jobs: int | None = None) -> Path:
    """Compile BLASFEO from ``source`` (third_party/blasfeo) into ``library``
    (:func:`default_library`), replacing it atomically; return its path."""
    library = library or default_library()
    compiler = os.environ.get("CC") or shutil.which("cc") or shutil.which("gcc")
    if compiler is None:
        raise BlasfeoBuildError(["cc"], "no C compiler on PATH (set CC)")
    sources = [s for s in (source / "sources.txt").read_text().split() if s]
    include = f"-I{source / 'include'}"
    with tempfile.TemporaryDirectory(prefix="smmp-blasfeo-") as tmp:
        objects = [Path(tmp) / f"{i:03d}.o" for i in range(len(sources))]
        commands = [
            [
                compiler,
                *(_ASM_FLAGS if name.endswith(".S") else _C_FLAGS),
                include,
                "-c",
                str(source / name),
                "-o",
                str(obj),
            ]
            for name, obj in zip(sources, objects, strict=True)
        ]
        with ThreadPoolExecutor(max_workers=jobs or os.cpu_count() or 1) as pool:
            for _ in pool.map(_run, commands):
                pass
        library.parent.mkdir(parents=True, exist_ok=True)
        staged = library.with_name(library.name + ".tmp")
        _run(
            [
                compiler,
                "-shared",
                f"-Wl,-soname,{SONAME}",
                "-o",
                str(staged),
                *map(str, objects),
                "-lm",
            ]
        )
        staged.replace(library)
    return library


def _run(command: list[str]) -> None:
    done = subprocess.run(command, capture_output=True, text=True, check=False)
    if done.returncode:
        raise BlasfeoBuildError(command, done.stdout + done.stderr)


def main(argv: list[str] | None = None, library: Path | None = None) -> int:
    """``python -m services.mpc.blasfeo build [SOURCE]``: build it where this CPU can run it
    (a failed build says why, removes any older one and leaves HPIPM on casadi's: an install
    does not fail for it); ``python -m services.mpc.blasfeo status``: say which BLASFEO a
    solver would use."""
    args = sys.argv[1:] if argv is None else argv
    if args[:1] == ["build"]:
        source = Path(args[1]) if len(args) > 1 else Path("third_party/blasfeo")
        if not cpu_can_run():
            print("BLASFEO: this CPU lacks AVX2 or FMA; HPIPM keeps casadi's generic build")
            return 0
        library = library or default_library()
        stamp = library.with_name(library.name + ".source")
        digest = _digest(source)
        if library.is_file() and stamp.is_file() and stamp.read_text() == digest:
            print(f"BLASFEO: {library} is up to date")
            return 0
        print(f"BLASFEO: compiling {source} for X64_INTEL_HASWELL into {library}", flush=True)
        try:
            build(source, library)
        except BlasfeoBuildError as err:
            library.unlink(missing_ok=True)
            stamp.unlink(missing_ok=True)
            print(
                f"BLASFEO: the build failed; HPIPM keeps casadi's generic build\n{err}",
                file=sys.stderr,
            )
            return 0
        stamp.write_text(digest)
        return 0
    if args[:1] == ["status"]:
        choice = load()
        _map_hpipm()
        print(f"BLASFEO: {choice.kind} ({choice.reason}); mapped: {', '.join(map(str, mapped()))}")
        return 0
    print(main.__doc__)
    return 2


def _map_hpipm() -> None:
    """Make (and solve) a one-stage HPIPM QP, so that casadi maps its plugin."""
    import casadi as ca

    qp = ca.conic(
        "probe",
        "hpipm",
        {"h": ca.Sparsity.dense(1, 1), "a": ca.Sparsity(0, 1)},
        {"N": 0, "nx": [1], "nu": [0], "ng": [0], "error_on_fail": False},
    )
    qp(h=1.0, g=-1.0)


def _digest(source: Path) -> str:
    """The build's inputs, to rebuild only when they change: the flags and the sources."""
    import hashlib

    h = hashlib.sha256(" ".join(_C_FLAGS + _ASM_FLAGS).encode())
    for path in sorted(p for p in source.rglob("*") if p.suffix in {".c", ".h", ".S", ".txt"}):
        h.update(str(path.relative_to(source)).encode())
        h.update(path.read_bytes())
    return h.hexdigest()


if __name__ == "__main__":
    sys.exit(main())
