//! `Trajectory`: the reference pose generator, one faded sinusoid per DOF.

use serde::{Deserialize, Serialize};

use crate::fmi::units::{self, HZ, RAD, S};
use crate::fmi::{Declarations, DefaultExperiment, Logger, Model, ModelError, ModelInfo, RealArray, RealVar, Spec, Values};
use crate::signals::FadedSinusoid;

use super::controller::{DOF, REFERENCE_LIMIT};
use super::parameters::parameter_error;

/// The paper's drive frequencies (MODEL.md section 6), so setting one amplitude
/// reproduces that DOF's test.
const PAPER_FREQUENCY: [f64; 6] = [2.5, 1.0, 3.0, 1.5, 1.0, 2.0];

pub struct Io {
    pose_ref: RealArray,
    pose_ref_dot: RealArray,
    pose_ref_ddot: RealArray,
    amplitude: RealArray,
    frequency: RealArray,
    phase: RealArray,
    offset: RealArray,
    ramp_time: RealVar,
}

/// The model's state is the start time: the signal is a closed-form function of time.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Trajectory {
    start_time: f64,
    signals: [FadedSinusoid; 6],
}

impl Trajectory {
    fn write_outputs(&self, io: &Io, values: &mut Values, time: f64) {
        let t = time - self.start_time;
        for (k, signal) in self.signals.iter().enumerate() {
            let s = signal.sample(t);
            values.set(io.pose_ref.at(k), s.value);
            values.set(io.pose_ref_dot.at(k), s.rate);
            values.set(io.pose_ref_ddot.at(k), s.acceleration);
        }
    }
}

impl Model for Trajectory {
    type Io = Io;

    const INFO: ModelInfo = ModelInfo {
        model_identifier: "Trajectory",
        description: "Reference pose for the Stewart platform: one sinusoid per DOF with a smooth fade-in",
        default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 4.0, step_size: 1e-3 },
        equations_html: r#"<p>For each degree of freedom k of the pose (x, y, z, roll, pitch, yaw):</p>
<pre>pose_ref[k](t) = offset[k] + r(t) · amplitude[k] · sin(2π · frequency[k] · t + phase[k])
r(t) = 10τ³ − 15τ⁴ + 6τ⁵,  τ = t / ramp_time  (r = 1 for t ≥ ramp_time)</pre>
<p><code>pose_ref_dot</code> and <code>pose_ref_ddot</code> are the exact first and second
time derivatives of that expression, fade-in included. t is measured from the
experiment's start time. The fade-in has zero first and second derivatives at both
ends, so the reference starts at rest.</p>"#,
    };

    fn declare(d: &mut Declarations) -> Io {
        let out = |what: &'static str, unit: fn(usize) -> units::Unit| {
            move |k: usize| Spec::output().unit(unit(k)).describe(format!("{what}, {}", DOF[k]))
        };
        Io {
            pose_ref: d.real_array("pose_ref", 6, out("Reference pose", units::pose)),
            pose_ref_dot: d.real_array("pose_ref_dot", 6, out("Reference pose rate", units::pose_rate)),
            pose_ref_ddot: d.real_array(
                "pose_ref_ddot",
                6,
                out("Reference pose acceleration", units::pose_acceleration),
            ),
            amplitude: d.real_array("amplitude", 6, |k| {
                Spec::parameter(0.0).unit(units::pose(k)).min(0.0).describe(format!("Sinusoid amplitude, {}", DOF[k]))
            }),
            frequency: d.real_array("frequency", 6, |k| {
                Spec::parameter(PAPER_FREQUENCY[k])
                    .unit(HZ)
                    .range(0.0, 1e3)
                    .describe(format!("Sinusoid frequency, {}", DOF[k]))
            }),
            phase: d.real_array("phase", 6, |k| {
                Spec::parameter(0.0).unit(RAD).describe(format!("Sinusoid phase at t = 0, {}", DOF[k]))
            }),
            offset: d.real_array("offset", 6, |k| {
                Spec::parameter(0.0).unit(units::pose(k)).describe(format!("Constant offset, {}", DOF[k]))
            }),
            ramp_time: d.real(
                "ramp_time",
                Spec::parameter(0.5).unit(S).range(0.0, 1e3).describe("Duration of the smooth fade-in of the amplitude"),
            ),
        }
    }

    fn initialize(io: &Io, values: &mut Values, start_time: f64, _log: &Logger) -> Result<Self, ModelError> {
        // The reference must stay inside the range the controllers' pose_ref accepts, or
        // the master's first set of it would fail mid-run: refuse it here instead.
        for k in 0..6 {
            let peak = values.get(io.offset.at(k)).abs() + values.get(io.amplitude.at(k));
            let limit = REFERENCE_LIMIT[usize::from(k >= 3)][0];
            if peak > limit {
                return Err(parameter_error(
                    &format!("amplitude[{0}] + |offset[{0}]|", k + 1),
                    peak,
                    &format!("it must be <= {limit}, the range of the controllers' input pose_ref[{}]", k + 1),
                ));
            }
        }
        let ramp_time = values.get(io.ramp_time);
        let signals = std::array::from_fn(|k| FadedSinusoid {
            amplitude: values.get(io.amplitude.at(k)),
            frequency: values.get(io.frequency.at(k)),
            phase: values.get(io.phase.at(k)),
            offset: values.get(io.offset.at(k)),
            ramp_time,
        });
        let model = Trajectory { start_time, signals };
        model.write_outputs(io, values, start_time);
        Ok(model)
    }

    fn do_step(&mut self, io: &Io, values: &mut Values, time: f64, step: f64, _log: &Logger) -> Result<(), ModelError> {
        self.write_outputs(io, values, time + step);
        Ok(())
    }
}
