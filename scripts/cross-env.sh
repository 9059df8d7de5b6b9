#!/usr/bin/env bash
# Shared by the cross-build scripts (sourced, never run): what each supported target
# triple needs, and an idempotent apt installer.
#
# rustup here cannot add targets, so cross builds use Debian's Rust (rustc-web,
# cargo-web, rust-web-src: the standard library's source) with -Zbuild-std, called by
# path (/usr/bin/cargo, /usr/bin/rustc) in the cross-build command only; everything else
# keeps using the rustup toolchain first on PATH.

# Packages every cross build needs: Debian's toolchain and the std source for build-std.
CROSS_RUST_PACKAGES="rustc-web cargo-web rust-web-src"

# cross_target TRIPLE: sets, for that target,
#   CROSS_BUILD_PACKAGES  linker and C toolchain (apt);
#   CROSS_RUN_PACKAGES    what runs its binaries on this x86_64 Linux host (apt);
#   CROSS_CC_PREFIX       prefix of its gcc/ar/strip/objdump;
#   CROSS_BINDGEN_ARGS    extra clang arguments for fmi-sys's bindgen, if any.
cross_target() {
    CROSS_BINDGEN_ARGS=""
    case "$1" in
        x86_64-pc-windows-gnu)
            CROSS_BUILD_PACKAGES="gcc-mingw-w64-x86-64"
            CROSS_RUN_PACKAGES="wine64"
            CROSS_CC_PREFIX="x86_64-w64-mingw32"
            # mingw's malloc.h includes mm_malloc.h, which only clang's own headers have.
            local clang_include
            clang_include=$(ls -d /usr/lib/llvm-*/lib/clang/*/include 2>/dev/null | sort -V | tail -n 1)
            [ -n "$clang_include" ] && CROSS_BINDGEN_ARGS="-isystem $clang_include"
            ;;
        aarch64-unknown-linux-gnu)
            CROSS_BUILD_PACKAGES="gcc-aarch64-linux-gnu libc6-dev-arm64-cross"
            CROSS_RUN_PACKAGES="qemu-user"
            CROSS_CC_PREFIX="aarch64-linux-gnu"
            ;;
        *)
            echo "cross: no configuration for target $1 (see scripts/cross-env.sh)" >&2
            return 1
            ;;
    esac
}

# cross_install PACKAGE...: installs the missing ones (apt-get update once, as root).
cross_install() {
    local missing=() p
    for p in "$@"; do
        dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
    done
    [ ${#missing[@]} -eq 0 ] && return 0
    echo "cross: installing ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq -o DPkg::Lock::Timeout=600
    apt-get install -y -qq -o DPkg::Lock::Timeout=600 --no-install-recommends "${missing[@]}" >/dev/null
}
