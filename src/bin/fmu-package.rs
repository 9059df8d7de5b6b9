//! Packages every FMU of the project and keeps `modelDescription/` current.
//!
//! ```text
//! fmu-package [--lib-dir DIR] [--binaries DIR] [--out DIR] [--check]
//! ```
//! - writes `modelDescription/<id>.xml` (checked in, so reviews see interface changes);
//! - zips `modelDescription.xml`, `binaries/<platform>/<id>.<ext>` and
//!   `documentation/index.html` into `<out>/<id>.fmu` (deterministic: fixed
//!   timestamps and order, so the same build gives the same bytes);
//! - `--binaries DIR` (repeatable) adds another platform's libraries, cross-built and
//!   staged by `scripts/cross-build.sh` in a folder named like the FMU's platform folder
//!   (`.../win64/<id>.dll`), beside this build's own;
//! - the same for FMI 3.0: `modelDescription/fmi3/<id>.xml` and `<out3>/<id>.fmu`
//!   (default `target/fmu3`), with the same library in `binaries/<arch>-<os>/` (one
//!   library exports both APIs); `--binaries DIR` with an FMI 3.0 folder name
//!   (`.../aarch64-linux/<id>.so`) adds to the FMI 3.0 FMUs;
//! - the crate of each controller's loop FMU, `fmus/StewartLoop_<CTRL>/`, from the
//!   controllers' registry (a new controller's loop crate appears here; build again to
//!   package it);
//! - the variable lists of `docs/INTERFACE.md`, between its `<!-- begin generated:NAME -->`
//!   and `<!-- end generated:NAME -->` markers, from the same variable tables;
//! - `--check` writes nothing and fails if a checked-in description or list is stale.

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use zip::write::SimpleFileOptions;

const PLATFORM: &str = env!("FMI_PLATFORM");
const PLATFORM3: &str = env!("FMI3_PLATFORM");

/// Which FMI version a staged platform folder belongs to, by its name's form.
fn is_fmi3_folder(folder: &Path) -> bool {
    folder.file_name().and_then(|n| n.to_str()).is_some_and(|n| n.contains('-'))
}

fn library_name(id: &str) -> String {
    format!("{}{id}{}", env!("FMI_LIBRARY_PREFIX"), env!("FMI_LIBRARY_SUFFIX"))
}

/// The library of `id` staged in `folder`, a platform folder named as in the FMU
/// (`.../win64/<id>.dll`), as (path in the FMU, bytes). It must hold exactly one `<id>.*`.
fn staged_binary(id: &str, folder: &Path) -> Result<(String, Vec<u8>), String> {
    let platform = folder.file_name().and_then(|n| n.to_str()).ok_or("--binaries: no platform folder name")?;
    if platform == PLATFORM || platform == PLATFORM3 {
        return Err(format!("{}: {PLATFORM} is this build's own platform", folder.display()));
    }
    let mut libraries: Vec<PathBuf> = fs::read_dir(folder)
        .map_err(|e| format!("{}: {e}", folder.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.file_stem().and_then(|s| s.to_str()) == Some(id))
        .collect();
    let library = match libraries.len() {
        1 => libraries.remove(0),
        n => return Err(format!("{}: {n} libraries named {id}.* (want one)", folder.display())),
    };
    let name = library.file_name().and_then(|n| n.to_str()).ok_or("non-UTF-8 library name")?;
    let bytes = fs::read(&library).map_err(|e| format!("{}: {e}", library.display()))?;
    Ok((format!("binaries/{platform}/{name}"), bytes))
}

fn package(
    fmu: &stewart::models::FmuDescription,
    lib_dir: &Path,
    staged: &[PathBuf],
    out_dir: &Path,
    platform: &str,
) -> Result<PathBuf, String> {
    let id = fmu.model_identifier;
    let library = lib_dir.join(library_name(id));
    let binary = fs::read(&library)
        .map_err(|e| format!("{}: {e} (build it first: cargo build --release --workspace)", library.display()))?;
    let others = staged.iter().map(|folder| staged_binary(id, folder)).collect::<Result<Vec<_>, _>>()?;
    let path = out_dir.join(format!("{id}.fmu"));
    let mut zip = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    let options = SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .last_modified_time(zip::DateTime::default())
        .unix_permissions(0o644);
    let mut entries: Vec<(String, &[u8])> = vec![
        ("modelDescription.xml".into(), fmu.model_description_xml.as_bytes()),
        (format!("binaries/{platform}/{}", library_name(id).trim_start_matches("lib")), &binary),
    ];
    entries.extend(others.iter().map(|(name, bytes)| (name.clone(), bytes.as_slice())));
    entries.push(("documentation/index.html".into(), fmu.documentation_html.as_bytes()));
    for (name, bytes) in entries {
        let options = if name.starts_with("binaries/") { options.unix_permissions(0o755) } else { options };
        zip.start_file(name.as_str(), options).map_err(|e| format!("{name}: {e}"))?;
        zip.write_all(bytes).map_err(|e| format!("{name}: {e}"))?;
    }
    let bytes = zip.finish().map_err(|e| format!("{}: {e}", path.display()))?.into_inner();
    write_if_changed(&path, &bytes)?;
    Ok(path)
}

/// Writes `bytes` to `path` unless it holds them already, through a file beside it
/// renamed over it: packaging the same FMUs again changes no file and no modification
/// time, and a test reading an FMU or a description while another suite packages
/// (scripts/test.sh runs suites side by side) sees the old file or the new one, whole.
/// (The archives are reproducible: fixed entry times and order.)
fn write_if_changed(path: &Path, bytes: &[u8]) -> Result<(), String> {
    if fs::read(path).is_ok_and(|old| old == bytes) {
        return Ok(());
    }
    let name = path.file_name().and_then(|n| n.to_str()).ok_or(format!("{}: not a file name", path.display()))?;
    let partial = path.with_file_name(format!(".{name}.partial"));
    fs::write(&partial, bytes)
        .and_then(|()| fs::rename(&partial, path))
        .map_err(|e| format!("{}: {e}", path.display()))
}

/// The generated blocks of docs/INTERFACE.md: (marker name, Markdown), from the FMI 2.0
/// descriptions' variable tables.
fn interface_blocks(fmus: &[stewart::models::FmuDescription]) -> Result<Vec<(String, String)>, String> {
    use stewart::fmi::interface_doc::variable_table;
    use stewart::fmi::variables::Causality;
    let by_id = |id: &str| fmus.iter().find(|f| f.model_identifier == id).ok_or(format!("no FMU {id}"));
    let mut blocks = Vec::new();
    let plant = by_id("StewartPlatform")?;
    blocks.push(("StewartPlatform".into(), variable_table(&plant.variables, |v| v.causality != Causality::Local)));
    blocks.push(("StewartPlatform-states".into(), variable_table(&plant.variables, |v| v.causality == Causality::Local)));
    let loops: Vec<_> = fmus.iter().filter(|f| f.model_identifier.starts_with("StewartLoop_")).collect();
    // The controllers in one block, a section each: a new controller's table appears
    // with no marker of its own to add.
    let mut controllers = Vec::new();
    for c in stewart::models::CONTROLLERS {
        controllers.push(format!("### {}\n\n{}", c.name, variable_table(&by_id(c.name)?.variables, |_| true)));
    }
    blocks.push(("controllers".into(), controllers.join("\n")));
    blocks.push(("Trajectory".into(), variable_table(&by_id("Trajectory")?.variables, |_| true)));
    // The loops' own variables (every one without a `<model>.` prefix) are alike; their
    // parameters `<model>.<name>` are the three models' above.
    let own = |f: &stewart::models::FmuDescription| variable_table(&f.variables, |v| !v.name.contains('.'));
    let first = loops.first().ok_or("no StewartLoop_* FMU")?;
    if let Some(other) = loops.iter().find(|f| own(f) != own(first)) {
        return Err(format!("{} and {} differ in their own variables: give each its block", first.model_identifier, other.model_identifier));
    }
    let mut text = own(first);
    for f in &loops {
        let prefixed = f.variables.iter().filter(|v| v.name.contains('.')).count();
        text += &format!("\n`{}`: {prefixed} more parameters, `<model>.<name>` of its three models.\n", f.model_identifier);
    }
    blocks.push(("StewartLoop".into(), text));
    Ok(blocks)
}

/// The files of each registered controller's loop crate, `fmus/StewartLoop_<CTRL>/`:
/// (path under the repository, contents). One line of Rust each: the loop model is
/// generic over the law.
fn loop_crates() -> Vec<(PathBuf, String)> {
    let generated = "Generated by fmu-package from the controllers' registry (src/models/mod.rs): do not edit.";
    let mut files = Vec::new();
    for c in stewart::models::CONTROLLERS {
        let dir = Path::new("fmus").join(c.loop_name);
        let (id, name) = (c.loop_name, c.name);
        files.push((dir.join("Cargo.toml"), format!(
            "# {generated}\n[package]\nname = \"{id}\"\n\
             description = \"FMI 2.0 / 3.0 CS FMU: the closed loop Trajectory -> {name} -> StewartPlatform\"\n\
             version.workspace = true\nedition.workspace = true\nlicense.workspace = true\npublish.workspace = true\n\n\
             [lib]\nname = \"{id}\"\ncrate-type = [\"cdylib\"]\npath = \"src/lib.rs\"\n\
             # One macro line, no tests of its own: `cargo test` need not build it as a test harness.\n\
             test = false\ndoctest = false\n\n[dependencies]\nstewart = {{ path = \"../..\" }}\n"
        )));
        files.push((dir.join("src/lib.rs"), format!(
            "//! The `{id}` FMU: the closed loop of `{name}`, `stewart::models::StewartLoop`.\n\
             //! {generated}\n\
             // FMI names the library after the modelIdentifier.\n\
             #![allow(non_snake_case)]\n\
             stewart::export_fmu!(stewart::models::StewartLoop<stewart::control::{}>);\n",
            c.law_type
        )));
    }
    files
}

/// Keeps the loop crates current (`check`: only says which are stale); loop crates of
/// controllers no longer registered are stale too. Returns whether all were current.
fn sync_loop_crates(root: &Path, check: bool) -> Result<bool, String> {
    let files = loop_crates();
    let mut current = true;
    for (path, text) in &files {
        let full = root.join(path);
        if fs::read_to_string(&full).ok().as_deref() == Some(text.as_str()) {
            continue;
        }
        current = false;
        if check {
            eprintln!("stale: {} (run fmu-package to regenerate)", path.display());
        } else {
            fs::create_dir_all(full.parent().expect("a file in a crate")).map_err(|e| format!("{}: {e}", full.display()))?;
            fs::write(&full, text).map_err(|e| format!("{}: {e}", full.display()))?;
            println!("{} (generated; build again to package its loop FMU: cargo build --release --workspace)", path.display());
        }
    }
    let registered: Vec<&str> = stewart::models::CONTROLLERS.iter().map(|c| c.loop_name).collect();
    for entry in fs::read_dir(root.join("fmus")).map_err(|e| format!("fmus/: {e}"))?.flatten() {
        let name = entry.file_name().to_string_lossy().into_owned();
        if name.starts_with("StewartLoop_") && !registered.contains(&name.as_str()) {
            eprintln!("stale: fmus/{name}: no such controller in the registry (remove the folder)");
            return Ok(false);
        }
    }
    Ok(current || !check)
}

/// `page` with each block's text between its markers; an error names a missing marker.
fn with_blocks(page: &str, blocks: &[(String, String)]) -> Result<String, String> {
    let mut out = page.to_string();
    for (name, text) in blocks {
        let (begin, end) = (format!("<!-- begin generated:{name} -->\n"), format!("<!-- end generated:{name} -->"));
        let a = out.find(&begin).ok_or(format!("docs/INTERFACE.md: no {begin:?} marker"))? + begin.len();
        let b = a + out[a..].find(&end).ok_or(format!("docs/INTERFACE.md: no {end:?} marker"))?;
        out.replace_range(a..b, text);
    }
    Ok(out)
}

fn main() -> ExitCode {
    let mut lib_dir = PathBuf::from("target/release");
    let mut out_dir = PathBuf::from("target/fmu");
    let mut out3_dir = PathBuf::from("target/fmu3");
    let mut staged: Vec<PathBuf> = Vec::new();
    let mut check = false;
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        match arg.as_str() {
            "--lib-dir" => lib_dir = args.next().map(PathBuf::from).unwrap_or(lib_dir),
            "--binaries" => staged.extend(args.next().map(PathBuf::from)),
            "--out" => out_dir = args.next().map(PathBuf::from).unwrap_or(out_dir),
            "--out3" => out3_dir = args.next().map(PathBuf::from).unwrap_or(out3_dir),
            "--check" => check = true,
            "-h" | "--help" => {
                println!("usage: fmu-package [--lib-dir DIR] [--binaries DIR] [--out DIR] [--out3 DIR] [--check]");
                return ExitCode::SUCCESS;
            }
            other => {
                eprintln!("fmu-package: unknown argument {other:?} (try --help)");
                return ExitCode::FAILURE;
            }
        }
    }
    let descriptions_dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("modelDescription");
    let descriptions3_dir = descriptions_dir.join("fmi3");
    let mut failed = false;
    if !check {
        let made = fs::create_dir_all(&out_dir)
            .and(fs::create_dir_all(&out3_dir))
            .and(fs::create_dir_all(&descriptions3_dir));
        if let Err(e) = made {
            eprintln!("fmu-package: {e}");
            return ExitCode::FAILURE;
        }
    }
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    match sync_loop_crates(root, check) {
        Ok(true) => {}
        Ok(false) => failed = true,
        Err(e) => {
            eprintln!("fmu-package: {e}");
            failed = true;
        }
    }
    let (staged3, staged2): (Vec<PathBuf>, Vec<PathBuf>) = staged.into_iter().partition(|f| is_fmi3_folder(f));
    let versions = [
        (stewart::models::all(), &descriptions_dir, &out_dir, PLATFORM, &staged2),
        (stewart::models::all_fmi3(), &descriptions3_dir, &out3_dir, PLATFORM3, &staged3),
    ];
    for (fmus, descriptions_dir, out_dir, platform, staged) in versions {
    for fmu in fmus {
        let xml_path = descriptions_dir.join(format!("{}.xml", fmu.model_identifier));
        if check {
            let current = fs::read_to_string(&xml_path).unwrap_or_default();
            if current != fmu.model_description_xml {
                eprintln!("stale: {} (run fmu-package to regenerate)", xml_path.display());
                failed = true;
            }
            continue;
        }
        if let Err(e) = write_if_changed(&xml_path, fmu.model_description_xml.as_bytes()) {
            eprintln!("fmu-package: {e}");
            failed = true;
            continue;
        }
        match package(&fmu, &lib_dir, staged, out_dir, platform) {
            Ok(path) => println!("{} ({})", path.display(), fmu.guid),
            Err(e) => {
                eprintln!("fmu-package: {e}");
                failed = true;
            }
        }
    }
    }
    let interface_path = Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/INTERFACE.md");
    let interface = fs::read_to_string(&interface_path)
        .map_err(|e| format!("{}: {e}", interface_path.display()))
        .and_then(|page| Ok((with_blocks(&page, &interface_blocks(&stewart::models::all())?)?, page)));
    match interface {
        Err(e) => {
            eprintln!("fmu-package: {e}");
            failed = true;
        }
        Ok((new, old)) if new != old => {
            if check {
                eprintln!("stale: {} (run fmu-package to regenerate its variable lists)", interface_path.display());
                failed = true;
            } else if let Err(e) = write_if_changed(&interface_path, new.as_bytes()) {
                eprintln!("fmu-package: {e}");
                failed = true;
            } else {
                println!("{} (variable lists)", interface_path.display());
            }
        }
        Ok(_) => {}
    }
    if failed { ExitCode::FAILURE } else { ExitCode::SUCCESS }
}
