#!/usr/bin/env bash
# Cross-builds the FMU libraries for another platform and stages them, stripped, in the
# layout of an FMU's binaries/ folder, for the packager:
#
#   bash scripts/cross-build.sh TRIPLE PLATFORM [CRATE...]
#     TRIPLE    Rust target, e.g. x86_64-pc-windows-gnu (configured in scripts/cross-env.sh)
#     PLATFORM  the FMI folder name under binaries/: win64 (FMI 2.0), x86_64-windows (FMI 3.0)
#     CRATE     cdylib crates to build (default: every crate under fmus/)
#
# Output: target/cross/binaries/PLATFORM/<crate>.<dll|so|dylib>. The build itself goes to
# target/cross/ (not target/), so Debian's compiler never invalidates the native build.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source scripts/cross-env.sh

if [ $# -lt 2 ]; then
    sed -n '2,12p' "${BASH_SOURCE[0]}" >&2
    exit 2
fi
triple=$1 platform=$2
shift 2
cross_target "$triple"
# The cross compilers' temporary files under target/, not in /tmp.
export TMPDIR="$PWD/target/cross/tmp"
mkdir -p "$TMPDIR"
cross_install $CROSS_RUST_PACKAGES $CROSS_BUILD_PACKAGES

if [ $# -gt 0 ]; then
    crates=("$@")
else
    crates=()
    for dir in fmus/*/; do crates+=("$(basename "$dir")"); done
fi

case "$triple" in
    *-windows-*) prefix="" suffix=".dll" ;;
    *-apple-*) prefix="lib" suffix=".dylib" ;;
    *) prefix="lib" suffix=".so" ;;
esac

target_dir=target/cross
triple_env=$(echo "$triple" | tr 'a-z-' 'A-Z_')
package_args=()
for crate in "${crates[@]}"; do package_args+=(-p "$crate"); done

echo "cross-build: ${crates[*]} for $triple (binaries/$platform)"
# Debian's toolchain by path, for this one command. RUSTC_BOOTSTRAP lets its stable
# compiler take -Zbuild-std, which compiles std for the target from rust-web-src.
# No debug line tables: the staged libraries are stripped of them anyway.
env RUSTC=/usr/bin/rustc RUSTDOC=/usr/bin/rustdoc RUSTC_BOOTSTRAP=1 \
    CARGO_TARGET_DIR="$target_dir" CARGO_PROFILE_RELEASE_DEBUG=false \
    "CARGO_TARGET_${triple_env}_LINKER=${CROSS_CC_PREFIX}-gcc" \
    "CARGO_TARGET_${triple_env}_AR=${CROSS_CC_PREFIX}-ar" \
    "BINDGEN_EXTRA_CLANG_ARGS_${triple//-/_}=$CROSS_BINDGEN_ARGS" \
    /usr/bin/cargo build --release --quiet --target "$triple" -Zbuild-std=std,panic_unwind "${package_args[@]}"

staged="$target_dir/binaries/$platform"
mkdir -p "$staged"
for crate in "${crates[@]}"; do
    # FMI names the binary after the modelIdentifier alone: no "lib" prefix.
    "${CROSS_CC_PREFIX}-strip" -o "$staged/$crate$suffix" "$target_dir/$triple/release/$prefix$crate$suffix"
done
echo "cross-build: staged in $staged"
