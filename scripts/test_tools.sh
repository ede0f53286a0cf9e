#!/usr/bin/env bash
# The independent tools the tests check ebweld's outputs with: a headless browser that renders
# report.html (Debian's chromium-headless-shell) and Python's meshio, a VTK reader that shares
# no code with ebweld, in a virtual environment under target/. Installed when missing; says
# what is missing otherwise. Sourced by test.sh after setup.sh.
set -euo pipefail

if ! command -v chromium-headless-shell >/dev/null 2>&1 && ! command -v chromium >/dev/null 2>&1; then
    if command -v apt-get >/dev/null 2>&1; then
        echo "setup: installing a headless browser for the report test (chromium-headless-shell)" >&2
        SUDO=""
        [ "$(id -u)" -ne 0 ] && SUDO="sudo"
        export DEBIAN_FRONTEND=noninteractive
        $SUDO apt-get install -y -q chromium-headless-shell >/dev/null 2>&1 || {
            $SUDO apt-get update -q >/dev/null 2>&1 || true
            $SUDO apt-get install -y -q chromium-headless-shell >/dev/null
        } || die "could not install chromium-headless-shell; install it (or chromium) by hand"
    else
        die "the report test needs a headless browser: install chromium (chromium-headless-shell on Debian)"
    fi
fi

EBWELD_PYENV="$PWD/target/pyenv"
if [ ! -x "$EBWELD_PYENV/bin/python" ] || ! "$EBWELD_PYENV/bin/python" -c "import meshio" 2>/dev/null; then
    echo "setup: installing meshio into $EBWELD_PYENV for the VTK read-back test" >&2
    rm -rf "$EBWELD_PYENV"
    if ! { command -v python3 >/dev/null 2>&1 && python3 -m venv "$EBWELD_PYENV" >/dev/null 2>&1; }; then
        # Debian ships venv apart from python3.
        command -v apt-get >/dev/null 2>&1 \
            || die "the VTK read-back test needs python3 with its venv module"
        SUDO=""
        [ "$(id -u)" -ne 0 ] && SUDO="sudo"
        export DEBIAN_FRONTEND=noninteractive
        $SUDO apt-get install -y -q python3 python3-venv >/dev/null 2>&1 || {
            $SUDO apt-get update -q >/dev/null 2>&1 || true
            $SUDO apt-get install -y -q python3 python3-venv >/dev/null
        } || die "could not install python3-venv; install it by hand (sudo apt-get install python3-venv)"
        rm -rf "$EBWELD_PYENV"
        /usr/bin/python3 -m venv "$EBWELD_PYENV" || die "python3 -m venv failed"
    fi
    "$EBWELD_PYENV/bin/pip" install -q meshio numpy >/dev/null \
        || die "could not install meshio and numpy into $EBWELD_PYENV (pip needs the network once)"
fi
export EBWELD_PYTHON="$EBWELD_PYENV/bin/python"
