//! `TFL`: traditional feedback linearization (computed force) with a pressure loop, as an FMU.

use crate::control::tfl::{self, Tfl as TflLaw, TflCommand, TflParams};
use crate::fmi::units::{self, PER_S, PER_S2};
use crate::fmi::{
    Coordinate, Declarations, DefaultExperiment, ModelError, ModelInfo, RealArray, RealVar, Scale, Search, Spec, Values,
};
use crate::physics::mechanics::Mechanics;

use super::controller::{CommonIo, CommonParams, Controller, ControllerModel, FrictionIo, DOF};
use super::parameters::{hydraulic_error, mechanics_error, MassIo};

/// The TFL FMU's model.
pub type Tfl = Controller<TflLaw>;

/// The tuning searches TFL's pose loop by its natural frequency: K_p = ω_n², K_d = 1.5 ω_n
/// (ζ = 0.75, as the defaults), so one coordinate moves both without changing the damping.
pub const OMEGA_N: Coordinate = Coordinate {
    name: "omega_n",
    min: 40.0,
    max: 200.0,
    start: 120.0,
    scale: Scale::Log,
    description: "Natural frequency of the pose loop (rad/s): K_p = omega_n^2, K_d = 1.5 omega_n",
};

pub struct TflIo {
    friction: FrictionIo,
    mass: MassIo,
    k_p: RealVar,
    k_d: RealVar,
    k_f: RealVar,
    force_ref: RealArray,
    pose_est: RealArray,
}

impl ControllerModel for TflLaw {
    type Io = TflIo;

    const RATE_FILTER_CORNER: f64 = tfl::DEFAULT_FILTER_CORNER;
    const LAW_NAME: &'static str = "traditional feedback linearization";
    const INFO: ModelInfo = ModelInfo {
        model_identifier: "TFL",
        description: "Traditional feedback linearization (computed force, model-based) with a pressure loop, sampled",
        default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 4.0, step_size: 1e-3 },
        equations_html: concat!(
            r#"<p>Eq (19) with the sign of G as in eq (12), realized by a pressure loop that inverts the nominal hydraulics (eq 22):</p>
<pre>q = FK(l_meas)  (Newton&ndash;Raphson, warm-started from the last pose),   q&#772;&#775; = J_l&#8315;&sup1; l&#775;   (l&#775; filtered)
e_q = (c_d &minus; c, rotvec(R_d R&#7488;)),   e&#775;_q = q&#772;&#775;_d &minus; q&#772;&#775;
F_Ld = J_l&#8315;&#7488; [ M(q)(q&#772;&#776;_d + K_d e&#775;_q + K_p e_q) + C(q, q&#772;&#775;) q&#772;&#775; &minus; G(q) ] + F&#770;_f(l&#775;)      (19)
p_Ld = F_Ld / A1,    p&#775;_L,cmd = K_f (p_Ld &minus; p_L)
q_Ld = A1 l&#775; + c_lc p_L + c_lic p_s + C_v p&#775;_L,cmd                           (17)
u = q_Ld / k_q(p_L)                                                      (22)</pre>
<p>M, C q&#772;&#775;, G are the 13-body dynamics of the plant's mechanics module with the controller's own mass
parameters; G is the generalized gravity force. k_q(p_L) = (k_q / k_q,0) k_0 C_d w &radic;(2&Delta;/(&rho;(1+n&sup3;))) on the branch
of q_Ld's sign (&Delta; = p_s &minus; p_L extending, n p_s + p_L retracting): the nominal law is linear in u at fixed p_L,
so this is eq (22)'s (k_c + c_lc)p_L form without its linearization error; k_q,0 is the default k_q, so a mis-tuned
k_q scales it. If forward kinematics fails the step is discarded.</p>
<p>Defaults, tuned on the closed loop with the plant at 1 ms (the paper's six tests and a 1&ndash;5 Hz sweep, the project's
closed-loop scan and probe): K_f = 200 /s, K_p = 14400 /s&sup2;, K_d = 180 /s (&omega;_n = 120 rad/s, &zeta; = 0.75). K_f = 250 /s with
K_d = 240 /s (&zeta; = 1) held a 43&ndash;44 Hz limit cycle of 15&ndash;18 bar RMS in the chambers on surge, sway and pitch: the velocity
loop M K_d e&#775; closed through the pressure loop, whose crossover (&asymp;K_f) sits under the valve (80 Hz) and the 1 ms hold;
K_f &ge; 225 /s with a lower K_d moves it to a 97 Hz line of the pressure loop against the valve. The rate filter's corner is 200 Hz (AFLC, PDFC: 100 Hz):
at 100 Hz a slow 0.5 Hz pitch held bursts of a 96 Hz line (1.3 bar RMS), the pressure loop against the valve through the friction
compensation's steep slope near zero speed and the filter's lag, and a 5 Hz roll saturated its valves 14 % of the time. A slow outer loop (&omega;_n = 30) lags up
to 31&deg; on heave and pitch: the pressure loop does not realize F_Ld exactly, and only a stiff outer loop corrects the force error.</p>
"#,
            crate::controller_timing_html!()
        ),
    };

    fn declare(d: &mut Declarations, common: &CommonIo) -> TflIo {
        let inputs = common.inputs();
        let force_ref = d.real_array("force_ref", 6, |k| {
            Spec::discrete_output().unit(units::N).depends_on(&inputs).describe(format!("Desired actuator force F_Ld of leg {}", k + 1))
        });
        let pose_est = d.real_array("pose_est", 6, |k| {
            Spec::discrete_output()
                .unit(units::pose(k))
                .depends_on(&inputs)
                .describe(format!("Pose from forward kinematics of the measured lengths, {}", DOF[k]))
        });
        TflIo {
            friction: FrictionIo::declare(d),
            mass: MassIo::declare(d),
            k_p: d.real(
                "K_p",
                Spec::tunable(tfl::DEFAULT_K_P)
                    .unit(PER_S2)
                    .min(0.0)
                    .search(Search::through(&OMEGA_N, 1.0, 2))
                    .describe("Pose error gain of eq (19)"),
            ),
            k_d: d.real(
                "K_d",
                Spec::tunable(tfl::DEFAULT_K_D)
                    .unit(PER_S)
                    .min(0.0)
                    .search(Search::through(&OMEGA_N, 1.5, 1))
                    .describe("Pose error-rate gain of eq (19)"),
            ),
            k_f: d.real(
                "K_f",
                Spec::tunable(tfl::DEFAULT_K_F)
                    .unit(PER_S)
                    .min(0.0)
                    .search(Search::log(80.0, 600.0))
                    .describe("Pressure-loop gain"),
            ),
            force_ref,
            pose_est,
        }
    }

    fn build(io: &TflIo, c: CommonParams, values: &Values) -> Result<Self, ModelError> {
        let friction = io.friction.friction(values)?;
        let mechanics = Mechanics::new(c.geometry, io.mass.read(values)).map_err(mechanics_error)?;
        let default_k_q =
            crate::physics::hydraulics::NominalHydraulics::new(&c.hydraulics).map_err(hydraulic_error)?.k_q_extend(0.0);
        Ok(TflLaw::new(TflParams {
            k_q_scale: c.k_q / default_k_q,
            k_p: values.get(io.k_p),
            k_d: values.get(io.k_d),
            k_f: values.get(io.k_f),
            length_filter: c.filter,
            ..TflParams::new(mechanics, c.nominal, friction)
        }))
    }

    fn write_diagnostics(io: &TflIo, values: &mut Values, out: &TflCommand) {
        values.set_array(io.force_ref, &out.force_ref);
        values.set_array(io.pose_est, &out.pose);
    }
}
