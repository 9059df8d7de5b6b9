//! A second FMI 3.0 importer beside fmpy runs the closed loop Trajectory → AFLC →
//! StewartPlatform through the packaged `target/fmu3/*.fmu`, and the same loop through
//! the FMI 2.0 FMUs with the `fmi` crate's FMI 2.0 import: the results must agree to
//! relative 1e-12 (the same library, the same engine: in fact bit for bit). fmpy's
//! FMI 3.0 runs are `tests/python/fmu/test_fmi3.py`.
//!
//! The importer is the `fmi` crate's FMI 3.0 loader (`fmi_sys::fmi3::Fmi3Binding`, the
//! library opened and every function resolved as the crate's import does) driven
//! directly: the crate's `Fmi3Import` cannot read an FMI 3.0 description with units
//! (fmi-schema 0.8 knows no `unit` attribute on `<Float64>` and spells BaseUnit's `A`
//! and `K` as `a`, `k`), and ecos 0.x, the other FMI 3.0 master at hand, reads no
//! array variables.
//! Needs `target/fmu/` and `target/fmu3/` (`cargo run --release --bin fmu-package`, or
//! `bash scripts/setup.sh`); skips, saying so, without them.

#[path = "common/packaged.rs"]
mod packaged;

use std::path::PathBuf;

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation as _, Common as _};
use fmi::fmi3::binding::{
    fmi3Instance, fmi3InstanceEnvironment, fmi3Status, fmi3Status_fmi3Error, fmi3Status_fmi3OK, fmi3String, Fmi3Binding,
};
use packaged::{packaged, packaged_in, value_reference};
use stewart::fmi3::Layout;
use stewart::models::{Aflc, StewartPlatform, Trajectory};

fn packaged3(id: &str) -> PathBuf {
    packaged_in("fmu3", id).expect("checked by `all_packaged`")
}

/// Are the FMUs these tests load packaged (else they skip, saying what to run)?
fn all_packaged() -> bool {
    ["Trajectory", "AFLC", "StewartPlatform"].iter().all(|id| packaged_in("fmu3", id).is_some() && packaged(id).is_some())
}

/// The FMI 3.0 layout of `M`'s table.
fn layout_of<M: stewart::fmi::Model>() -> Layout {
    stewart::fmi3::definition_now::<M>().1
}

const H: f64 = 1e-3;
const STEPS: usize = 1000;
/// What each step records: the plant's leg lengths and chamber pressures, the command.
const RECORDED: usize = 18 + 6;

/// FMI 3.0 value reference and element count of `name` (an array, or a scalar `x[k]`).
fn vr3(layout: &Layout, name: &str) -> (u32, usize) {
    let v = layout.variables.iter().find(|v| v.name == name).unwrap_or_else(|| panic!("no FMI 3.0 variable {name}"));
    (v.value_reference, v.elements.len())
}

/// One FMU of `target/fmu3`, loaded as a host does: its library extracted from the
/// archive and opened through fmi-sys's FMI 3.0 loader, the token read from its
/// modelDescription.xml.
struct Fmu3 {
    binding: Fmi3Binding,
    instance: fmi3Instance,
    _dir: PathBuf,
}

unsafe extern "C" fn log_message(_env: fmi3InstanceEnvironment, status: fmi3Status, category: fmi3String, message: fmi3String) {
    // SAFETY: the FMU passes NUL-terminated strings (FMI 3.0's logMessage contract).
    let text = |s: fmi3String| unsafe { std::ffi::CStr::from_ptr(s) }.to_string_lossy().into_owned();
    println!("[{status}] {}: {}", text(category), text(message));
}

fn ok(status: fmi3Status, what: &str) {
    assert_eq!(status, fmi3Status_fmi3OK, "{what}");
}

impl Fmu3 {
    fn load(id: &str) -> Self {
        let archive = std::fs::File::open(packaged3(id)).expect("the FMU opens");
        let mut zip = zip::ZipArchive::new(archive).expect("the FMU is a zip archive");
        let mut xml = String::new();
        std::io::Read::read_to_string(&mut zip.by_name("modelDescription.xml").expect("has a description"), &mut xml).unwrap();
        let token = xml.split("instantiationToken=\"").nth(1).and_then(|t| t.split('"').next()).expect("a token").to_string();
        // Under target/ (cargo's folder for integration tests' files), not the system's; one
        // folder per load, since the tests run in parallel threads of one process and each
        // removes its folder when it drops the FMU.
        static LOADS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
        let load = LOADS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR"))
            .join(format!("fmi3-import-{}-{load}-{id}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let library = dir.join(format!("{id}.so"));
        let mut bytes = Vec::new();
        std::io::Read::read_to_end(&mut zip.by_name(&format!("binaries/x86_64-linux/{id}.so")).expect("an x86_64-linux binary"), &mut bytes).unwrap();
        std::fs::write(&library, bytes).unwrap();
        // SAFETY: the library is this FMU's, which exports the FMI 3.0 API.
        let binding = unsafe { Fmi3Binding::new(&library) }.expect("the library loads");
        let name = std::ffi::CString::new(id).unwrap();
        let token = std::ffi::CString::new(token).unwrap();
        // SAFETY: valid NUL-terminated strings, a callback of the right type, no
        // intermediate variables; the instance is freed in Drop.
        let instance = unsafe {
            binding.fmi3InstantiateCoSimulation(
                name.as_ptr(), token.as_ptr(), std::ptr::null(), false, false, false, false,
                std::ptr::null(), 0, std::ptr::null_mut(), Some(log_message), None,
            )
        };
        assert!(!instance.is_null(), "{id}: fmi3InstantiateCoSimulation returned NULL");
        Fmu3 { binding, instance, _dir: dir }
    }

    fn get(&self, vrs: &[u32], values: &mut [f64]) {
        // SAFETY: the slices' lengths are passed with them.
        ok(unsafe { self.binding.fmi3GetFloat64(self.instance, vrs.as_ptr(), vrs.len(), values.as_mut_ptr(), values.len()) }, "get");
    }

    fn set(&self, vrs: &[u32], values: &[f64]) -> fmi3Status {
        // SAFETY: as for `get`.
        unsafe { self.binding.fmi3SetFloat64(self.instance, vrs.as_ptr(), vrs.len(), values.as_ptr(), values.len()) }
    }

    fn initialize(&self) {
        // SAFETY: a live instance.
        unsafe {
            ok(self.binding.fmi3EnterInitializationMode(self.instance, false, 0.0, 0.0, false, 0.0), "enter init");
            ok(self.binding.fmi3ExitInitializationMode(self.instance), "exit init");
        }
    }

    /// One step; returns lastSuccessfulTime.
    fn step(&self, t: f64, h: f64) -> f64 {
        let (mut event, mut terminate, mut early, mut last) = (true, true, true, f64::NAN);
        // SAFETY: a live instance, four writable out-arguments.
        let status = unsafe { self.binding.fmi3DoStep(self.instance, t, h, true, &mut event, &mut terminate, &mut early, &mut last) };
        ok(status, "step");
        assert!(!event && !terminate && !early);
        last
    }
}

impl Drop for Fmu3 {
    fn drop(&mut self) {
        // SAFETY: the instance is live and not used again.
        unsafe {
            self.binding.fmi3Terminate(self.instance);
            self.binding.fmi3FreeInstance(self.instance);
        }
        // The library stays mapped until the binding drops; its file can go now.
        let _ = std::fs::remove_dir_all(&self._dir);
    }
}

fn loop_fmi3() -> Vec<[f64; RECORDED]> {
    let (t, c, p) = (
        layout_of::<Trajectory>(),
        layout_of::<Aflc>(),
        layout_of::<StewartPlatform>(),
    );
    let trajectory = Fmu3::load("Trajectory");
    let aflc = Fmu3::load("AFLC");
    let plant = Fmu3::load("StewartPlatform");
    // Roll, 5 degrees at 1.5 Hz: amplitude mixes m and rad, so it stays six scalars;
    // frequency is one array of Hz.
    let (amplitude_roll, _) = vr3(&t, "amplitude[4]");
    let (frequency, n_frequency) = vr3(&t, "frequency");
    assert_eq!(n_frequency, 6);
    ok(trajectory.set(&[amplitude_roll], &[5f64.to_radians()]), "amplitude");
    ok(trajectory.set(&[frequency], &[1.0, 1.0, 1.0, 1.5, 1.0, 1.0]), "frequency");
    for fmu in [&trajectory, &aflc, &plant] {
        fmu.initialize();
    }
    let names = |bases: &[&str]| bases.iter().flat_map(|b| (1..=6).map(move |k| format!("{b}[{k}]"))).collect::<Vec<_>>();
    let reference: Vec<u32> = names(&["pose_ref", "pose_ref_dot", "pose_ref_ddot"]).iter().map(|n| vr3(&t, n).0).collect();
    let reference_in: Vec<u32> = names(&["pose_ref", "pose_ref_dot", "pose_ref_ddot"]).iter().map(|n| vr3(&c, n).0).collect();
    let sensors: Vec<u32> = ["length", "pA", "pB"].iter().map(|n| vr3(&p, n).0).collect();
    let sensors_in: Vec<u32> = ["length", "pA", "pB"].iter().map(|n| vr3(&c, n).0).collect();
    let (u_out, _) = vr3(&c, "u");
    let (u_in, _) = vr3(&p, "u");
    let mut out = Vec::with_capacity(STEPS);
    let mut values = [0.0; 18];
    let mut u = [0.0; 6];
    let mut last = 0.0;
    for k in 0..STEPS {
        // Gauss-Seidel at each communication point: reference and sensors in, command out.
        trajectory.get(&reference, &mut values);
        ok(aflc.set(&reference_in, &values), "reference in");
        plant.get(&sensors, &mut values); // three arrays of six
        ok(aflc.set(&sensors_in, &values), "sensors in");
        aflc.get(&[u_out], &mut u);
        ok(plant.set(&[u_in], &u), "command in");
        let mut row = [0.0; RECORDED];
        row[..18].copy_from_slice(&values);
        row[18..].copy_from_slice(&u);
        out.push(row);
        for fmu in [&trajectory, &aflc, &plant] {
            last = fmu.step(k as f64 * H, H);
        }
    }
    assert!((last - STEPS as f64 * H).abs() < 1e-12, "lastSuccessfulTime {last}");
    out
}

fn loop_fmi2() -> Vec<[f64; RECORDED]> {
    let imports: Vec<Fmi2Import> =
        ["Trajectory", "AFLC", "StewartPlatform"].iter().map(|id| fmi::import::from_path(packaged(id).expect("checked by `all_packaged`")).expect("loads")).collect();
    let vrs = |import: &Fmi2Import, names: &[String]| names.iter().map(|n| value_reference(import, n)).collect::<Vec<_>>();
    let names = |bases: &[&str]| bases.iter().flat_map(|b| (1..=6).map(move |k| format!("{b}[{k}]"))).collect::<Vec<_>>();
    let mut trajectory = imports[0].instantiate_cs("trajectory", false, true).expect("instantiates");
    let mut aflc = imports[1].instantiate_cs("aflc", false, true).expect("instantiates");
    let mut plant = imports[2].instantiate_cs("plant", false, true).expect("instantiates");
    trajectory
        .set_real(&vrs(&imports[0], &["amplitude[4]".into(), "frequency[4]".into()]), &[5f64.to_radians(), 1.5])
        .expect("parameters");
    for fmu in [&mut trajectory, &mut aflc, &mut plant] {
        fmu.setup_experiment(None, 0.0, None).expect("setup");
        fmu.enter_initialization_mode().expect("enter init");
        fmu.exit_initialization_mode().expect("exit init");
    }
    let reference = vrs(&imports[0], &names(&["pose_ref", "pose_ref_dot", "pose_ref_ddot"]));
    let reference_in = vrs(&imports[1], &names(&["pose_ref", "pose_ref_dot", "pose_ref_ddot"]));
    let sensors = vrs(&imports[2], &names(&["length", "pA", "pB"]));
    let sensors_in = vrs(&imports[1], &names(&["length", "pA", "pB"]));
    let u_out = vrs(&imports[1], &names(&["u"]));
    let u_in = vrs(&imports[2], &names(&["u"]));
    let mut out = Vec::with_capacity(STEPS);
    let mut values = [0.0; 18];
    let mut u = [0.0; 6];
    for k in 0..STEPS {
        trajectory.get_real(&reference, &mut values).expect("reference");
        aflc.set_real(&reference_in, &values).expect("reference in");
        plant.get_real(&sensors, &mut values).expect("sensors");
        aflc.set_real(&sensors_in, &values).expect("sensors in");
        aflc.get_real(&u_out, &mut u).expect("command");
        plant.set_real(&u_in, &u).expect("command in");
        let mut row = [0.0; RECORDED];
        row[..18].copy_from_slice(&values);
        row[18..].copy_from_slice(&u);
        out.push(row);
        for fmu in [&mut trajectory, &mut aflc, &mut plant] {
            fmu.do_step(k as f64 * H, H, true).expect("step");
        }
    }
    out
}

#[test]
fn the_fmi3_closed_loop_in_the_fmi_crate_equals_the_fmi2_one() {
    if !all_packaged() {
        return;
    }
    let three = loop_fmi3();
    let two = loop_fmi2();
    let mut worst: f64 = 0.0;
    for (a, b) in three.iter().zip(&two) {
        for (x, y) in a.iter().zip(b) {
            worst = worst.max((x - y).abs() / y.abs().max(1e-300));
        }
    }
    // The loop rolled the platform: legs moved by millimetres, the valves were driven.
    let travel = (0..6).map(|i| three.iter().map(|r| r[i]).fold(f64::NEG_INFINITY, f64::max) - three.iter().map(|r| r[i]).fold(f64::INFINITY, f64::min)).fold(0.0, f64::max);
    let command = three.iter().map(|r| r[18..].iter().fold(0.0f64, |m, u| m.max(u.abs()))).fold(0.0, f64::max);
    println!("FMI 3.0 vs 2.0 closed loop (fmi crate), 1 s: worst relative difference {worst:e}, leg travel {travel:.4} m, max |u| {command:.3} V");
    assert!(travel > 5e-3, "{travel}");
    assert!(command > 0.1, "{command}");
    assert!(worst <= 1e-12, "{worst}");
}

#[test]
fn the_fmi3_plant_refuses_bad_array_sizes_and_setting_time() {
    if !all_packaged() {
        return;
    }
    let layout = layout_of::<StewartPlatform>();
    let plant = Fmu3::load("StewartPlatform");
    plant.initialize();
    let (u, n) = vr3(&layout, "u");
    assert_eq!(n, 6);
    let mut state: *mut std::ffi::c_void = std::ptr::null_mut();
    // SAFETY: a live instance and a writable state handle.
    ok(unsafe { plant.binding.fmi3GetFMUState(plant.instance, &mut state) }, "get state");
    // Five values for an array of six: refused, nothing stored; after the fmi3Error only
    // a state restore (or a reset) lets the instance go on (FMI 3.0, section 2.2.3).
    assert_eq!(plant.set(&[u], &[1.0; 5]), fmi3Status_fmi3Error);
    let mut read = [1.0; 6];
    // SAFETY: as in `get`.
    let after_error = unsafe { plant.binding.fmi3GetFloat64(plant.instance, [u].as_ptr(), 1, read.as_mut_ptr(), 6) };
    assert_eq!(after_error, fmi3Status_fmi3Error, "a get after an fmi3Error");
    // SAFETY: the state this instance handed out.
    ok(unsafe { plant.binding.fmi3SetFMUState(plant.instance, state) }, "restore");
    plant.get(&[u], &mut read);
    assert_eq!(read, [0.0; 6]);
    // The independent variable reads the time and cannot be set.
    assert_eq!(plant.step(0.0, 0.01), 0.01);
    let mut time = [0.0];
    plant.get(&[layout.time], &mut time);
    assert_eq!(time[0], 0.01);
    assert_eq!(plant.set(&[layout.time], &[0.5]), fmi3Status_fmi3Error);
}
