//! `PDFC`: the paper's baseline, joint-space PD with friction compensation, as an FMU.

use num_dual::Dual64;

use crate::control::pdfc::{self, Pdfc as PdfcLaw, PdfcMemory, PdfcParams};
use crate::control::{Command, ControlError, Measurement, Reference};
use crate::fmi::units::{ONE, PER_S};
use crate::fmi::{Declarations, DefaultExperiment, ModelError, ModelInfo, RealVar, Search, Spec, Values};

use super::controller::{CommonIo, CommonParams, Controller, ControllerModel, Feedthrough, FrictionIo};

/// The PDFC FMU's model.
pub type Pdfc = Controller<PdfcLaw>;

pub struct PdfcIo {
    friction: FrictionIo,
    k_p: RealVar,
    k_d: RealVar,
    velocity_feedforward: RealVar,
}

impl ControllerModel for PdfcLaw {
    type Io = PdfcIo;

    const LAW_NAME: &'static str = "PD with friction compensation";
    const FEEDTHROUGH: Feedthrough = Feedthrough::PerLeg;
    const DIFFERENTIABLE: bool = true;
    const INFO: ModelInfo = ModelInfo {
        model_identifier: "PDFC",
        description: "PD controller with friction compensation (the paper's baseline), joint space, sampled",
        default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 4.0, step_size: 1e-3 },
        equations_html: concat!(
            r#"<p>Per leg i:</p>
<pre>u_i = (A1 / k_q) [ K_p e_i + K_d e&#775;_i + velocity_feedforward &middot; l&#775;_d,i + q_f,i / A1 ],  saturated at &plusmn;u_max
q_f,i = (k_c + c_lc) &Delta;p_f,i + C_v (&Delta;p_f,i(t) &minus; &Delta;p_f,i(t&minus;&Delta;t)) / &Delta;t,   &Delta;p_f,i = F&#770;_f(l&#775;_d,i) / A1
F&#770;_f(v) = [F_c + (F_s &minus; F_c) exp(&minus;(v/v_s)&sup2;)] tanh(v/v_eps) + b v</pre>
<p>e = l_d &minus; l, e&#775; = l&#775;_d &minus; l&#775; (filtered). Friction compensation as a valve command: the seals take
F&#770;_f of the actuator force, so the load pressure must carry &Delta;p_f = F&#770;_f/A1 more (eq 18); a valve sets a flow,
and the flow that builds and holds that pressure is, by the nominal load-flow relation (17)/(21), the valve's
pressure droop plus leakage, (k_c + c_lc)&Delta;p_f, plus the oil compressed when the friction reverses,
C_v d&Delta;p_f/dt (the lost motion at a reversal, &asymp;0.08 mm with the defaults). F&#770;_f is evaluated at the desired
rate, a function of the exact reference, so its difference needs no filter.</p>
<p>Velocity feed-forward is off by default (the paper's baseline has none); 1 gives full feed-forward.</p>
<p>Tuning of the defaults (K_p = 20 /s, K_d = 0): the loop is a velocity-controlled actuator, so K_p is the loop's
crossover (1/s), limited by the lightly damped hydraulic modes behind the 80 Hz valve and the 1 ms sample. Criterion:
on the closed loop with the plant at 1 ms (the paper's six tests, the project's closed-loop scan), the
largest K_p on the scan 5, 10, 15, 20, 22, 25, 27, 30, 40 /s at which all six tests stay stable and no test's worst leg
error grows with K_p. Pitch goes unstable at 25 /s (the surge/pitch mode is the softest), sway's and surge's errors
start rising at 27&ndash;30 /s; 22 /s is stable but within 1 dB of the limit, so 20 /s (&asymp;2 dB margin). A well-tuned
industrial PD pushes the gain that far because, without feed-forward, its lag is atan(&omega;/K_p). K_d was scanned
at K_p = 15 and 20: 0.05 changes the lags by &lt; 5&deg; either way (surge worse), 0.2 makes pitch unstable even at
K_p = 15 (velocity feedback excites the hydraulic mode), hence 0.</p>
"#,
            crate::controller_timing_html!()
        ),
    };

    fn declare(d: &mut Declarations, _common: &CommonIo) -> PdfcIo {
        PdfcIo {
            friction: FrictionIo::declare(d),
            k_p: d.real("K_p", Spec::tunable(pdfc::DEFAULT_K_P).unit(PER_S).min(0.0).search(Search::log(5.0, 40.0)).describe("Proportional gain on the leg error")),
            k_d: d.real(
                "K_d",
                Spec::tunable(pdfc::DEFAULT_K_D)
                    .unit(ONE)
                    .min(0.0)
                    .search(Search::linear(0.0, 0.2))
                    .describe("Derivative gain on the leg error rate"),
            ),
            velocity_feedforward: d.real(
                "velocity_feedforward",
                Spec::tunable(0.0).unit(ONE).range(0.0, 1.0).describe("Weight of the desired leg rate fed forward (0: none)"),
            ),
        }
    }

    fn derivative(
        &self,
        _io: &PdfcIo,
        memory: Option<&PdfcMemory>,
        time: f64,
        reference: &Reference<Dual64>,
        m: &Measurement<Dual64>,
        _sensitivity: &mut [f64],
    ) -> Result<Command<Dual64>, ControlError> {
        let memory = match memory {
            Some(memory) => memory.constant(),
            None => self.memory_at_rest(m),
        };
        Ok(self.compute(&memory, time, reference, m)?.0)
    }

    fn build(io: &PdfcIo, c: CommonParams, values: &Values) -> Result<Self, ModelError> {
        let friction = io.friction.friction(values)?;
        Ok(PdfcLaw::new(PdfcParams {
            k_q: c.k_q,
            k_p: values.get(io.k_p),
            k_d: values.get(io.k_d),
            velocity_feedforward: values.get(io.velocity_feedforward),
            length_filter: c.filter,
            ..PdfcParams::new(c.joints, c.nominal, friction)
        }))
    }
}
