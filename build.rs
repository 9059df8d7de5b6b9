//! Tells the FMU packager where FMI 2.0 wants the shared library of the target
//! being built: the platform folder under `binaries/` (linux64, win64,
//! darwin64, ...) and the library's file name pattern. Derived from the target,
//! not the host, so a cross build packages correctly.

fn main() {
    let os = std::env::var("CARGO_CFG_TARGET_OS").expect("cargo sets CARGO_CFG_TARGET_OS");
    let bits = std::env::var("CARGO_CFG_TARGET_POINTER_WIDTH").expect("cargo sets the pointer width");
    let (platform, prefix, suffix) = match os.as_str() {
        "linux" => ("linux", "lib", ".so"),
        "windows" => ("win", "", ".dll"),
        "macos" => ("darwin", "lib", ".dylib"),
        other => panic!("FMI 2.0 defines no binaries folder for target OS {other}"),
    };
    println!("cargo:rustc-env=FMI_PLATFORM={platform}{bits}");
    // FMI 3.0 names the folder <arch>-<os> (x86_64-linux, aarch64-linux, x86_64-windows).
    let arch = std::env::var("CARGO_CFG_TARGET_ARCH").expect("cargo sets CARGO_CFG_TARGET_ARCH");
    let os3 = match os.as_str() {
        "macos" => "darwin",
        other => other,
    };
    println!("cargo:rustc-env=FMI3_PLATFORM={arch}-{os3}");
    println!("cargo:rustc-env=FMI_LIBRARY_PREFIX={prefix}");
    println!("cargo:rustc-env=FMI_LIBRARY_SUFFIX={suffix}");
    println!("cargo:rerun-if-changed=build.rs");
}
