//! `AFLC`: the paper's approximate feedback linearization controller as an FMU.

use num_dual::Dual64;

use crate::control::aflc::{self, Aflc as AflcLaw, AflcCommand, AflcMemory, AflcParams, HForm, Switch};
use crate::control::{Command, ControlError, Measurement, RateFilter, Reference};
use crate::fmi::units::{Unit, HZ, M, M_PER_S, ONE, PER_S};

/// (m/s)/Pa, the unit of the damping gain.
const M_PER_S_PA: Unit = Unit { name: "m/(s.Pa)", base: crate::fmi::units::BaseExponents { kg: -1, m: 2, s: 1, a: 0, rad: 0 }, display: &[] };
use crate::fmi::variables::IntegerVar;
use crate::fmi::{Declarations, DefaultExperiment, ModelError, ModelInfo, RealArray, RealVar, Search, Spec, Values};

use super::controller::{element, CommonIo, CommonParams, Controller, ControllerModel, Feedthrough};
use super::parameters::positive;

/// The AFLC FMU's model.
pub type Aflc = Controller<AflcLaw>;

pub struct AflcIo {
    k_p1: RealVar,
    e_max: RealVar,
    e_dot_max: RealVar,
    eps: RealVar,
    eps_dot: RealVar,
    h_filter: RealVar,
    pressure_damping: RealVar,
    damping_filter: RealVar,
    switch: IntegerVar,
    h_form: IntegerVar,
    h: RealArray,
    k: RealArray,
}

impl ControllerModel for AflcLaw {
    type Io = AflcIo;

    const LAW_NAME: &'static str = "approximate feedback linearization";
    const FEEDTHROUGH: Feedthrough = Feedthrough::PerLeg;
    const DIFFERENTIABLE: bool = true;
    const INFO: ModelInfo = ModelInfo {
        model_identifier: "AFLC",
        description: "Approximate feedback linearization controller (the paper's), joint space, sampled",
        default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 4.0, step_size: 1e-3 },
        equations_html: concat!(
            r#"<p>Per leg i, eqs (23), (25), (27), (29) of the paper, with its printed typos corrected (H divided by A1 so that it is a velocity; "and" in the hard switch (28)):</p>
<pre>u_i = (A1 / k_q) [ l&#775;_d,i + K_p1 e_i + h_i ],   saturated at &plusmn;u_max      (23)
h_i = k_i H_i(t &minus; &Delta;t)                                                  (27)
H_i = [ (k_c + c_lc) p_L,i + c_lic p_s + C_v p&#775;_L,i ] / A1   (m/s)            (25)
k_i = exp(&minus;(|e_i| / e_max + |e&#775;_i| / e_dot_max))        (switch = 0)   (29)
k_i = 1 if |e_i| &lt; eps AND |e&#775;_i| &lt; eps_dot, else 0   (switch = 1)   (28)</pre>
<p>e = l_d &minus; l, e&#775; = l&#775;_d &minus; l&#775;; l_d, l&#775;_d from the inverse kinematics of the reference
(l&#775;_d = J_l(q_d) q&#772;&#775;_d). H(t&minus;&Delta;t) is evaluated at the previous sample from that sample's
measured pressures: k_c is the slope of the nominal valve law
(q_L = C_d w x_v &radic;(2&Delta;/(&rho;(1+n&sup3;))), &Delta; = p_s &minus; p_L or n p_s + p_L) at the previous command and p_L,
c_lic = &minus;n&sup2;(1&minus;n&sup2;)C_ip/((1+n&sup2;)(1+n&sup3;)) (extending; divided by n&sup2; retracting),
c_lc = (1+n)C_ip/(1+n&sup3;) + C_ep/(1+n&sup2;), C_v = (V_A + n&sup3;V_B)/((1+n&sup2;)(1+n&sup3;)E) at the measured stroke.</p>
<p><code>H_form = 1</code>: time-delay estimation (Youcef-Toumi &amp; Ito 1990),
H(t&minus;&Delta;t) = (k_q/A1) u(t&minus;&Delta;t) &minus; l&#775;(t&minus;&Delta;t), with u(t&minus;&Delta;t) the command held over the
last interval and l&#775; the filtered rate over that interval; it also absorbs flow-gain errors
(valve asymmetry, a mis-tuned k_q) that eq (25) cannot see.</p>
<p>Two additions the plant needs at 1 ms (not in the paper; 0 turns each off, giving the paper's law exactly):
<code>h_filter</code> (default 20 Hz): H(t&minus;&Delta;t) passes a first-order low-pass (exact discretization);
<code>K_pf</code> (default 1e-7 (m/s)/Pa) with <code>damping_filter</code> (5 Hz): active damping,
u_i = (A1/k_q)[l&#775;_d + K_p1 e + h &minus; K_pf (p_L &minus; p&#772;_L)], p&#772;_L the low-passed p_L (dynamic pressure feedback).
As printed, both forms of h destabilize the plant on surge, sway, roll and pitch for every K_p1 tried (6&ndash;25 /s):
the k_c p_L term of eq (25) cancels the valve's flow&ndash;pressure droop, the main damping of the lightly damped
hydraulic modes, C_v p&#775;_L cancels the oil compliance a sample late, and the time-delay form is a velocity integrator
of gain 1/&Delta;t behind the 80 Hz valve. A low-pass alone needs &le; 2 Hz, too slow for the time-delay estimate to absorb a
flow-gain error at the 2.5&ndash;3 Hz drives; with the damping, 20 Hz is stable on all six paper tests in both forms, and
the time-delay form keeps its lag within 2&deg; under &plusmn;20 % k_q error. K_pf = 1e-7 is &zeta;_h &asymp; 0.3 by
k_c = 2&zeta;A1&sup2;/&radic;(K_h m), K_pf = k_c/A1; 3e-7 overdamps.</p>
<p>Defaults: K_p1 = 20 /s, the PDFC baseline's K_p (so the comparison isolates feed-forward, h and damping);
e_max = 20 mm, e_dot_max = 0.2 m/s, several times the tracking errors of the paper's tests, so k &asymp; 1 while
tracking and h fades out in large transients.</p>
"#,
            crate::controller_timing_html!()
        ),
    };

    fn declare(d: &mut Declarations, common: &CommonIo) -> AflcIo {
        // Leg by leg: k on e and ė; h = k H also on the pressures, through the estimate
        // at rest before the first sample (and the time-delay form's rate).
        let c = common;
        let h = d.real_array("h", 6, |k| {
            Spec::discrete_output()
                .unit(M_PER_S)
                .depends_on(&[c.pose_ref, c.pose_ref_dot, element(c.length, k), element(c.p_a, k), element(c.p_b, k)])
                .describe(format!("h = k H(t - dt) of leg {}", k + 1))
        });
        let k = d.real_array("k", 6, |k| {
            Spec::discrete_output()
                .unit(ONE)
                .depends_on(&[c.pose_ref, c.pose_ref_dot, element(c.length, k)])
                .describe(format!("Switch factor k of leg {}", k + 1))
        });
        AflcIo {
            k_p1: d.real("K_p1", Spec::tunable(aflc::DEFAULT_K_P1).unit(PER_S).min(0.0).search(Search::log(5.0, 80.0)).describe("Leg error gain K_p1")),
            e_max: d.real(
                "e_max",
                Spec::tunable(aflc::DEFAULT_E_MAX).unit(M).min(0.0).describe("Error scale of the continuous switch (29)"),
            ),
            e_dot_max: d.real(
                "e_dot_max",
                Spec::tunable(aflc::DEFAULT_E_DOT_MAX)
                    .unit(M_PER_S)
                    .min(0.0)
                    .describe("Error-rate scale of the continuous switch (29)"),
            ),
            eps: d.real("eps", Spec::tunable(0.005).unit(M).min(0.0).describe("Error threshold of the hard switch (28)")),
            eps_dot: d.real(
                "eps_dot",
                Spec::tunable(0.05).unit(M_PER_S).min(0.0).describe("Error-rate threshold of the hard switch (28)"),
            ),
            h_filter: d.real(
                "h_filter",
                Spec::tunable(aflc::DEFAULT_H_FILTER_CORNER)
                    .unit(HZ)
                    .min(0.0)
                    .search(Search::log(5.0, 80.0))
                    .describe("Corner of the low-pass on the estimate H(t - dt); 0 = none (the paper's exact form)"),
            ),
            pressure_damping: d.real(
                "K_pf",
                Spec::tunable(aflc::DEFAULT_PRESSURE_DAMPING)
                    .unit(M_PER_S_PA)
                    .min(0.0)
                    .search(Search::log(2e-8, 5e-7))
                    .describe("Active damping: -K_pf (p_L - lowpass(p_L)) in the bracket of eq (23); 0 = off (the paper's law)"),
            ),
            damping_filter: d.real(
                "damping_filter",
                Spec::tunable(aflc::DEFAULT_DAMPING_FILTER_CORNER)
                    .unit(HZ)
                    .min(0.0)
                    .search(Search::log(1.0, 30.0))
                    .describe("Corner of the low-pass whose output the damping term subtracts from p_L"),
            ),
            switch: d.integer(
                "switch",
                Spec::parameter(0.0).range(0.0, 1.0).describe("0: continuous switch (29), 1: hard switch (28)"),
            ),
            h_form: d.integer(
                "H_form",
                Spec::parameter(0.0)
                    .range(0.0, 1.0)
                    .describe("0: H from pressures, eq (25); 1: time-delay estimation from the last command and rate"),
            ),
            h,
            k,
        }
    }

    fn build(io: &AflcIo, c: CommonParams, values: &Values) -> Result<Self, ModelError> {
        let positive = |v: RealVar, name: &str| positive(name, values.get(v));
        let switch = match values.integer(io.switch) {
            0 => Switch::Continuous { e_max: positive(io.e_max, "e_max")?, e_dot_max: positive(io.e_dot_max, "e_dot_max")? },
            _ => Switch::Hard { eps: values.get(io.eps), eps_dot: values.get(io.eps_dot) },
        };
        let h_form = if values.integer(io.h_form) == 0 { HForm::Pressure } else { HForm::TimeDelay };
        Ok(AflcLaw::new(AflcParams {
            k_q: c.k_q,
            k_p1: values.get(io.k_p1),
            switch,
            h_form,
            length_filter: c.filter,
            pressure_filter: c.filter,
            pressure_damping: values.get(io.pressure_damping),
            damping_filter: RateFilter { corner: values.get(io.damping_filter).max(1e-9) },
            h_filter: RateFilter { corner: if values.get(io.h_filter) > 0.0 { values.get(io.h_filter) } else { f64::INFINITY } },
            ..AflcParams::new(c.joints, c.nominal)
        }))
    }

    fn derivative(
        &self,
        io: &AflcIo,
        memory: Option<&AflcMemory>,
        time: f64,
        reference: &Reference<Dual64>,
        m: &Measurement<Dual64>,
        sensitivity: &mut [f64],
    ) -> Result<Command<Dual64>, ControlError> {
        let memory = match memory {
            Some(memory) => memory.constant(),
            None => self.memory_at_rest(m),
        };
        let (out, _) = self.compute(&memory, time, reference, m)?;
        for k in 0..6 {
            sensitivity[io.h.at(k).slot] = out.h[k].eps;
            sensitivity[io.k.at(k).slot] = out.k[k].eps;
        }
        Ok(out.command)
    }

    fn write_diagnostics(io: &AflcIo, values: &mut Values, out: &AflcCommand) {
        values.set_array(io.h, &out.h);
        values.set_array(io.k, &out.k);
    }
}
