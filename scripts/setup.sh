#!/usr/bin/env bash
# Makes sure this machine can build and run ebweld: a Rust toolchain and a Vulkan driver (a real
# GPU's, or the software one, lavapipe). Installs lavapipe on Debian/Ubuntu when no driver is
# found; otherwise says exactly what is missing. Sourced by run.sh and test.sh.
set -euo pipefail

die() { echo "setup: $*" >&2; exit 1; }

if ! command -v cargo >/dev/null 2>&1; then
    [ -x "$HOME/.cargo/bin/cargo" ] && export PATH="$HOME/.cargo/bin:$PATH"
fi
command -v cargo >/dev/null 2>&1 || die "no Rust toolchain: install one with
  curl --proto '=https' --tlsv1.2 -sSf https://sh.rustup.rs | sh
and open a new shell (ebweld needs Rust 1.85 or newer)."

have_vulkan_driver() {
    local d
    for d in /usr/share/vulkan/icd.d /etc/vulkan/icd.d /usr/local/share/vulkan/icd.d; do
        compgen -G "$d/*.json" >/dev/null 2>&1 && return 0
    done
    [ -n "${VK_ICD_FILENAMES:-}${VK_DRIVER_FILES:-}" ]
}

if ! have_vulkan_driver || ! ldconfig -p 2>/dev/null | grep -q libvulkan.so.1; then
    if command -v apt-get >/dev/null 2>&1; then
        echo "setup: no Vulkan driver found; installing lavapipe (mesa-vulkan-drivers)" >&2
        SUDO=""
        [ "$(id -u)" -ne 0 ] && SUDO="sudo"
        export DEBIAN_FRONTEND=noninteractive
        $SUDO apt-get install -y -q mesa-vulkan-drivers libvulkan1 >/dev/null 2>&1 || {
            $SUDO apt-get update -q >/dev/null 2>&1 || true
            $SUDO apt-get install -y -q mesa-vulkan-drivers libvulkan1 >/dev/null
        } || die "could not install mesa-vulkan-drivers; install it by hand (sudo apt-get install mesa-vulkan-drivers)"
    else
        die "no Vulkan driver found. Install your GPU's Vulkan driver, or the software driver lavapipe
(Debian/Ubuntu: mesa-vulkan-drivers; Fedora: mesa-vulkan-drivers; Arch: vulkan-swrast)."
    fi
fi

# lavapipe complains harmlessly when there is no runtime directory.
if [ -z "${XDG_RUNTIME_DIR:-}" ]; then
    export XDG_RUNTIME_DIR="${TMPDIR:-/tmp}/ebweld-xdg-$(id -u)"
    mkdir -p "$XDG_RUNTIME_DIR" && chmod 700 "$XDG_RUNTIME_DIR"
fi
