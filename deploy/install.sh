#!/bin/sh
# The image's install steps, and the only place they are written: deploy/Dockerfile runs
# them, and tests/test_wheel.py runs the same two commands in a fresh venv.
#   deploy/install.sh wheel SOURCE_DIR WHEEL_DIR   build the smmp wheel from a checkout
#   deploy/install.sh install WHEEL_DIR LOCK       install it, every dependency pinned by LOCK
#   deploy/install.sh blasfeo SOURCE_DIR           build BLASFEO for this CPU's AVX2 (the MPC's
#                                                  HPIPM; nothing where the CPU lacks it)
# "python" is whichever interpreter is first on PATH (the image's, or the venv's).
set -eu
case "${1:-}" in
  wheel)
    python -m pip wheel --quiet --no-deps --wheel-dir "$3" "$2"
    ;;
  install)
    python -m pip install --quiet --upgrade pip
    python -m pip install --quiet --constraint "$3" "$2"/smmp-*.whl
    ;;
  blasfeo)
    python -m services.mpc.blasfeo build "$2"
    ;;
  *)
    echo "usage: $0 wheel SOURCE_DIR WHEEL_DIR | install WHEEL_DIR LOCK | blasfeo SOURCE_DIR" >&2
    exit 2
    ;;
esac
