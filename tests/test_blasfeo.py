"""The AVX2 BLASFEO under the MPC's HPIPM (services/mpc/blasfeo.py): built by ``make install``,
mapped before casadi's own, and solving the closed loop exactly as casadi's generic build does."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from services.mpc import blasfeo

REPO = Path(__file__).resolve().parents[1]


def _loop(**env: str) -> dict:
    done = subprocess.run(
        [sys.executable, "-m", "tests.harness.pick_loop", "4"],
        cwd=REPO,
        env={**os.environ, "PYTHONPATH": str(REPO), **env},
        capture_output=True,
        text=True,
        timeout=600,
        check=True,
    )
    return json.loads(done.stdout)


@pytest.mark.skipif(not blasfeo.cpu_can_run(), reason="this CPU lacks AVX2 or FMA")
def test_the_avx2_build_drives_the_loop_as_casadis_generic_build_does() -> None:
    assert blasfeo.default_library().is_file(), "make install builds it on a CPU with AVX2"
    ours, theirs = _loop(), _loop(SMMP_BLASFEO="casadi")
    assert ours["choice"] == "avx2" and theirs["choice"] == "casadi"
    assert ours["mapped"] == [str(blasfeo.default_library())]
    assert len(theirs["mapped"]) == 1 and "site-packages/casadi" in theirs["mapped"][0]
    a, b = np.array(ours["commands"]), np.array(theirs["commands"])
    assert a.shape == b.shape and len(a) >= 60  # 4 s at 20 Hz, the first solve included
    assert np.abs(a).max() > 0.05  # the robot moves
    np.testing.assert_allclose(a, b, atol=1e-9)


_PLUGINS = """
import ctypes, json, os, sys
from pathlib import Path
import casadi
from services.mpc import blasfeo
assert blasfeo.load().kind == "avx2"
folder = Path(casadi.__file__).parent
bound = []
for lib in sorted(folder.glob("lib*.so*")):
    if lib.is_symlink() or "blasfeo" in lib.name:
        continue
    if b"libblasfeo.so.0" not in lib.read_bytes():
        continue
    ctypes.CDLL(str(lib), mode=os.RTLD_NOW)  # every undefined symbol resolved now, or OSError
    bound.append(lib.name)
json.dump({"bound": bound, "mapped": [str(p) for p in blasfeo.mapped()]}, sys.stdout)
"""


@pytest.mark.skipif(not blasfeo.cpu_can_run(), reason="this CPU lacks AVX2 or FMA")
def test_every_casadi_library_that_links_blasfeo_binds_to_the_avx2_build() -> None:
    """The build exports what casadi's plugins take from BLASFEO (a casadi upgrade that needs
    a newer BLASFEO fails here, not in a solve)."""
    done = subprocess.run(
        [sys.executable, "-c", _PLUGINS],
        cwd=REPO,
        env={**os.environ, "PYTHONPATH": str(REPO)},
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )
    assert done.returncode == 0, done.stderr[-3000:]
    seen = json.loads(done.stdout)
    assert "libhpipm.so" in seen["bound"], seen
    assert any("conic_hpipm" in name for name in seen["bound"]), seen
    assert seen["mapped"] == [str(blasfeo.default_library())]


def test_cpu_flags_are_read_from_the_first_processor(tmp_path: Path) -> None:
    info = tmp_path / "cpuinfo"
    info.write_text("processor : 0\nflags : fpu sse3 avx2 fma\n\nprocessor : 1\nflags : fpu\n")
    assert blasfeo.cpu_flags(info) == {"fpu", "sse3", "avx2", "fma"}
    assert blasfeo.cpu_flags(tmp_path / "missing") == frozenset()


def test_a_source_the_compiler_refuses_is_reported_with_its_command(tmp_path: Path) -> None:
    (tmp_path / "include").mkdir()
    (tmp_path / "broken.c").write_text("int f(void) { return }\n")
    (tmp_path / "sources.txt").write_text("broken.c\n")
    with pytest.raises(blasfeo.BlasfeoBuildError) as err:
        blasfeo.build(tmp_path, tmp_path / "lib" / blasfeo.SONAME)
    assert str(tmp_path / "broken.c") in err.value.command
    assert "broken.c" in err.value.output and "error" in err.value.output
    assert not (tmp_path / "lib" / blasfeo.SONAME).exists()


@pytest.mark.skipif(not blasfeo.cpu_can_run(), reason="this CPU lacks AVX2 or FMA")
def test_a_failed_build_leaves_no_older_library_and_does_not_fail_the_install(
    tmp_path: Path, capsys
) -> None:
    (tmp_path / "include").mkdir()
    (tmp_path / "broken.c").write_text("int f(void) { return }\n")
    (tmp_path / "sources.txt").write_text("broken.c\n")
    stale = tmp_path / "lib" / blasfeo.SONAME
    stale.parent.mkdir()
    stale.write_bytes(b"an older build")
    assert blasfeo.main(["build", str(tmp_path)], library=stale) == 0
    assert not stale.exists()
    assert "the build failed" in capsys.readouterr().err
