//! Foils attached to the hull (issue 4, two-way coupling).
//!
//! Kinematics. A horizontal foil's pitch axis crosses its strips at the pivot x; the strip at
//! ship-frame (x_p, y_p + s, z_p) moves vertically by h = heave + (y_p + s) roll - (x_p - xG)
//! pitch (`dof::vertical_displacement`), along the mode vector phi = (0, 1, y_p + s, -(x_p - xG)).
//! A vertical foil (root at the top, span downwards) has its strip at (x_p, y_p, z_p + s), s < 0,
//! moving to port by h = sway - (z_p + s - zG) roll (`dof::transverse_displacement`, yaw
//! neglected as in the core seed, section 5), phi = (1, 0, -(z_p + s - zG), 0).
//!
//! Forces act on the ship by virtual work, Q = sum_s phi(s) F_n(s), plus the thrust T at depth:
//! pitch (z - zG) T, and, for a horizontal foil, the moment the pitch mechanism transmits: the
//! water's pivot moment M_p for a held pitch (fixed, active, command), the spring and damper
//! moment for a spring foil (a vertical foil's pivot moment is a yaw moment, outside the four
//! dofs). The foils' dependence on the ship's accelerations at rest, -dQ/dxdd (the normal
//! added mass sum m_s phi phi^T and the active rule's rate terms), joins M + A_inf on the
//! left-hand side; what changes with the state (wetted fraction, cos theta, stall, a spring
//! foil's pitch acceleration) is resolved by a fixed-point iteration on the accelerations at
//! each evaluation, which converges at the ratio of those terms to the ship's inertia. The
//! surge of a strip from the ship's pitch, (z - zG) pitch rate, is in its axial inflow.
//!
//! The wave kinematics at the strips depend on time only (mean positions, linear waves): they
//! are computed once per RK4 stage time and once per distinct point.
//!
//! Pitch. The chord angle relative to the hull theta_rel is fixed, set by the active rule,
//! a state of the actuator (command mode: theta_rel) or a degree of freedom (spring: theta_rel
//! and its rate). The absolute chord angle the foil sees is theta_rel - ship pitch for a
//! horizontal foil, theta_rel for a vertical one.
//!
//! State layout per foil, after the ship's: lag states of `Foil`, pitch states (0, 1 or 2),
//! then `FOIL_INTEGRALS` running integrals (thrust, actuation, ship, wave, dissipated work).
//!
//! Interface to the ship (`ship.rs`): `FoilCoupling` is built from the definition and the
//! options, owns its states' layout (`reset_states`, `write_state_derivatives`,
//! `reset_integrals`) and solves the coupled accelerations from what the hull gives it in a
//! `CouplingContext` (`solve`: the hull's force or the prescribed accelerations, the pitch
//! commands, the warm start, the tolerance and the stage kinematics), leaving each foil's
//! evaluation in a `CouplingScratch` from which `outputs` builds the `ShipFoilOutput`s. The
//! ship's public foil methods (`Ship::outputs`, `Ship::set_pitch_command`, ...) are in
//! `ship.rs`.

use super::{free_block_inverse, ShipDefinition, TimeDomainOptions, SMALLEST_STEP_S};
use crate::error::{ModelError, Result};
use crate::foil::Arrangement;
pub use crate::foil_linear::PitchReference;
use crate::waves::{WaveField, WaveTime};
use nalgebra::{Matrix4, Vector4};

/// Pitch of a foil relative to the hull (the foil's theta_rel: nose up for a horizontal foil,
/// nose to port for a vertical one).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FoilPitch {
    /// A fixed angle to the hull (rad).
    Fixed { angle_rad: f64 },
    /// Active rule: the foil's angle is w times the angle phi of the line of the relative
    /// inflow at the reference point (the pivot of a horizontal foil, the midspan point of the
    /// pitch axis of a vertical one), phi = atan((hd - v_w)/(U + u_s - u_w)) with hd the normal
    /// velocity of the point, u_s its surge from the ship's pitch and (u_w, v_w) the wave's
    /// orbital velocity (core seed eqs. 2, 6; second seed eqs. 3.3, 3.5). Without
    /// `wave_corrected`, u_w = v_w = 0 (seed eq. 2). phi comes from `inflow_line_angle`,
    /// defined at every speed including U = 0. w in [0, 1] (0 fixed, 1 feathering).
    /// `reference`: `Hull` sets theta_rel = w phi (seed eqs. 13, 19, 20: the ship's pitch
    /// still tilts the foil); `Absolute` holds the absolute angle theta_rel - ship pitch = w phi
    /// against the horizon (seed eq. 3 read literally). A vertical foil's absolute angle is its
    /// relative one (no yaw), so the reference does not change it.
    Active {
        w: f64,
        wave_corrected: bool,
        reference: PitchReference,
    },
    /// Torsion spring at the pivot: the pitch is its own degree of freedom (third seed eq. 3).
    Spring(SpringPitch),
    /// The pitch follows an external command (`Ship::set_pitch_command`), held over each
    /// `Ship::advance`, through a first-order actuator with a rate limit.
    Command(PitchActuator),
    /// Forced harmonic pitch relative to the hull (the forced-motion rig's pitching foil):
    /// theta_rel = neutral + amplitude cos(omega t + phase), rate and acceleration analytic.
    Forced(ForcedPitch),
}

/// Harmonic pitch of `FoilPitch::Forced` (rad, rad/s; t the ship's simulated time).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ForcedPitch {
    pub neutral_rad: f64,
    /// Amplitude in [0, pi/2] (flapping-foil experiments pitch by up to ~50 deg).
    pub amplitude_rad: f64,
    pub phase_rad: f64,
    pub omega_rad_s: f64,
}

/// A semi-passive foil on a torsion spring and damper between foil and hull (third seed eq. 3,
/// foil-notes section 3): (I_p + I_a) theta_dd = M_water - k (theta_rel - theta_0) -
/// c d(theta_rel)/dt, with the foil's added pitch inertia I_a on the left-hand side. The foil's
/// mass centre is taken on the pitch axis (no static-moment coupling).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpringPitch {
    /// Spring stiffness k (N m/rad), > 0.
    pub stiffness_nm_per_rad: f64,
    /// Damper c between foil and hull (N m s/rad), >= 0: the power it absorbs is harvested.
    pub damping_nm_s_per_rad: f64,
    /// Structural pitch inertia about the pitch axis I_p (kg m^2), >= 0.
    pub inertia_kg_m2: f64,
    /// Neutral angle of the spring relative to the hull theta_0 (rad).
    pub neutral_rad: f64,
}

/// A command-mode foil's command as the last `Ship::advance` held it: the angle (rad,
/// relative to the hull) and its rate over that interval (rad/s): its jump from the
/// interval before, spread over the interval (see `PitchActuator`).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct HeldCommand {
    pub angle_rad: f64,
    pub rate_rad_s: f64,
}

/// Pitch actuator of the command mode: d(theta_rel)/dt = clamp((theta_cmd - theta_rel)/tau,
/// -r, r). Its acceleration, which the foil's added-mass loads need, spreads each jump of the
/// held command over the interval it starts (error of order interval / tau).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PitchActuator {
    /// Time constant tau (s), > 0.
    pub time_constant_s: f64,
    /// Largest pitch rate r (rad/s), > 0.
    pub rate_limit_rad_s: f64,
}

/// Largest foil pitch relative to the hull accepted for fixed angles, commands and neutral
/// angles (rad, about 29 deg).
pub const MAX_FOIL_PITCH_RAD: f64 = 0.5;

/// A foil attached to the ship.
#[derive(Debug, Clone, PartialEq)]
pub struct ShipFoil {
    pub foil: crate::foil::Foil,
    /// Root pivot (pitch axis on the root chord) in the ship frame (m): on the plane of symmetry
    /// of a horizontal foil, at the upper end of a vertical one.
    pub pivot_m: [f64; 3],
    pub pitch: FoilPitch,
    /// Include the chord rotation terms of a held pitch (fixed, active): the pitch rate in the
    /// 3/4-chord downwash and the non-circulatory pitch-rate and pitch-acceleration terms (from
    /// the ship's pitch and the active rule). The seed's linear theory (and `foil_linear`)
    /// neglects them. Spring and command foils always include them.
    pub rotation_terms: bool,
}

impl ShipFoil {
    /// A foil with the rotation terms included.
    pub fn new(foil: crate::foil::Foil, pivot_m: [f64; 3], pitch: FoilPitch) -> Self {
        Self {
            foil,
            pivot_m,
            pitch,
            rotation_terms: true,
        }
    }

    fn vertical(&self) -> bool {
        self.foil.geometry.planform.arrangement == Arrangement::Vertical
    }

    /// Checks this foil for `def` and the solver step as `Ship::with_foils` does, naming it
    /// `foil[number]` in the errors (so a caller with its own numbering, such as the FMU's
    /// slots, gets its own names).
    pub fn validate(&self, def: &ShipDefinition, number: usize, solver_step_s: f64) -> Result<()> {
        validate_ship_foil(self, def, number)?;
        check_spring_step(self, number, solver_step_s)
    }

    /// A warning when the root pivot lies farther than a quarter of the hull length from the
    /// hull's bounding box (stations, waterline half-beam, draft): almost surely not what the
    /// user meant (e.g. x = 100 m on a 50 m ship), though the model can run it. None when the
    /// foil is near the hull.
    pub fn placement_warning(&self, def: &ShipDefinition, number: usize) -> Option<String> {
        let sections = &def.hull.sections;
        let fold = |f: fn(&crate::hull::Section) -> f64, init: f64, pick: fn(f64, f64) -> f64| {
            sections.iter().map(f).fold(init, pick)
        };
        let x_aft = fold(|s| s.x_m, f64::INFINITY, f64::min);
        let x_fwd = fold(|s| s.x_m, f64::NEG_INFINITY, f64::max);
        let half_beam = fold(|s| 0.5 * s.beam_m, 0.0, f64::max);
        let draft = fold(|s| s.draft_m, 0.0, f64::max);
        let [x, y, z] = self.pivot_m;
        let outside = |v: f64, lo: f64, hi: f64| (lo - v).max(v - hi).max(0.0);
        let distance = (outside(x, x_aft, x_fwd).powi(2)
            + outside(y, -half_beam, half_beam).powi(2)
            + outside(z, -draft, 0.0).powi(2))
        .sqrt();
        let limit = 0.25 * def.hull.length_m;
        (distance > limit).then(|| {
            format!(
                "foil[{number}] pivot ({x}, {y}, {z}) m is {distance:.1} m outside the hull \
                 (stations {x_aft:.1}..{x_fwd:.1} m, half-beam {half_beam:.2} m, draft \
                 {draft:.2} m; warned beyond a quarter length, {limit:.1} m): check \
                 foil[{number}].x, .y, .z"
            )
        })
    }

    /// sqrt(k / I_p) of a spring foil (rad/s): its pitch oscillation out of the water.
    fn dry_pitch_frequency(&self) -> Option<f64> {
        match self.pitch {
            FoilPitch::Spring(sp) => Some((sp.stiffness_nm_per_rad / sp.inertia_kg_m2).sqrt()),
            _ => None,
        }
    }

    /// Number of pitch states: theta_rel of the actuator, theta_rel and its rate of a spring.
    fn pitch_states(&self) -> usize {
        match self.pitch {
            FoilPitch::Fixed { .. } | FoilPitch::Active { .. } | FoilPitch::Forced(_) => 0,
            FoilPitch::Command(_) => 1,
            FoilPitch::Spring(_) => 2,
        }
    }
}

/// What a ship outputs at the current instant besides its state: the accelerations of the
/// four dofs and each attached foil's outputs.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ShipOutputs {
    pub acceleration: [f64; 4],
    pub foils: Vec<ShipFoilOutput>,
    /// A free-running ship's surge (`Ship::free_running`; None at the prescribed speed).
    pub surge: Option<super::SurgeOutputs>,
}

/// Outputs of one attached foil at the current instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ShipFoilOutput {
    /// Force along +x (N), positive forward (a surge force, not in the four dofs).
    pub thrust_n: f64,
    /// Circulatory lift normal to the effective inflow (N).
    pub lift_n: f64,
    /// Vertical force of the water on the foil (N, up), added mass included; 0 for a
    /// vertical foil.
    pub vertical_force_n: f64,
    /// Side force of the water on the foil (N, to port), added mass included; 0 for a
    /// horizontal foil.
    pub side_force_n: f64,
    /// Span-weighted mean effective angle of attack (rad).
    pub angle_of_attack_rad: f64,
    /// Foil pitch relative to the hull and absolute (rad, nose up / nose to port).
    pub pitch_relative_rad: f64,
    pub pitch_absolute_rad: f64,
    /// Rate of the relative pitch (rad/s).
    pub pitch_relative_rate_rad_s: f64,
    /// Displacement of the root pivot along the foil normal (m: up for a horizontal foil, to
    /// port for a vertical one).
    pub pivot_normal_motion_m: f64,
    /// Velocity of the active rule's reference point along the foil normal (m/s; the wave's
    /// orbital velocity not included).
    pub reference_normal_velocity_m_s: f64,
    /// Angle of the line of the relative inflow at the reference point, the wave included
    /// (rad): the phi that the active rule with `wave_corrected` multiplies by w, in every
    /// pitch mode (an external controller's input).
    pub inflow_angle_rad: f64,
    /// Water's moment on the foil about its pitch axis (N m, in the sense of theta).
    pub pivot_moment_nm: f64,
    /// Power the hull delivers to the foil through its pitch mechanism (W): -M_p
    /// d(theta_rel)/dt for a held pitch (the actuator), the spring and damper's moment times
    /// d(theta_rel)/dt for a spring foil (its mean is minus the damper's harvested power).
    pub actuation_power_w: f64,
    /// Power the ship's motion delivers to the foil: -Q . xd (W).
    pub ship_power_w: f64,
    /// Power the wave orbital flow delivers: sum over strips F_n w_n + T u_w (W).
    pub wave_power_w: f64,
    /// Power the water dissipates: drag and wake (`FoilOutput::wake_power_w`) (W). A spring
    /// foil's damper is on the actuation side (its harvested power is -actuation power).
    pub dissipated_power_w: f64,
    /// Generalised force on sway, heave, roll, pitch about G (N, N m).
    pub generalized_force: [f64; 4],
    /// Yaw moment of the foil's forces about G (N m, bow to port positive): -y T for the
    /// thrust of each strip, + (x - xG) F_n for a vertical foil's side force (outside the four
    /// dofs; for a force element's host).
    pub yaw_moment_nm: f64,
    /// Means since the last `reset_foil_averages` (or t = 0): thrust (N), actuation, ship,
    /// wave and dissipated power (W), from integrals carried in the state (cost independent of
    /// time).
    pub mean_thrust_n: f64,
    pub mean_actuation_power_w: f64,
    pub mean_ship_power_w: f64,
    pub mean_wave_power_w: f64,
    pub mean_dissipated_power_w: f64,
}

/// A fixed point of the foil coupling that stopped at `max_coupling_iterations` with a
/// relative change above `REPORTED_RESIDUAL` in its last pass: that change, and the foil whose
/// spring pitch acceleration had not converged (0-based among the ship's foils; None when it
/// was the ship's accelerations).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CouplingResidual {
    pub time_s: f64,
    pub relative_change: f64,
    pub foil: Option<usize>,
}

impl CouplingResidual {
    /// The larger of this residual and `other`.
    pub(super) fn worse(self, other: Option<Self>) -> Self {
        match other {
            Some(o) if o.relative_change >= self.relative_change => o,
            _ => self,
        }
    }
}

/// Running integrals per foil: thrust impulse, actuation, ship, wave and dissipated work.
const FOIL_INTEGRALS: usize = 5;
/// Fixed-point iterations on the accelerations (at most `TimeDomainOptions::
/// max_coupling_iterations`) stop when the next iterate is within this of the fixed point,
/// relative to the acceleration (`within_tolerance`; far below the RK4 error of a step; the
/// contraction per pass is ~1e-3 when the foil stalls, much smaller otherwise).
pub(super) const ACCELERATION_TOLERANCE: f64 = 1e-10;
/// ... and for the Jacobian of `Ship::linear_modes`, whose differences of
/// `LINEARISATION_STEP` (1e-6) must see the derivative, not the iteration: 1e-13 / 1e-6 leaves
/// 1e-7 of an entry.
pub(super) const LINEARISATION_TOLERANCE: f64 = ACCELERATION_TOLERANCE * CONTRACTION_BOUND;
/// The contraction per pass that `within_tolerance` assumes at least (see above).
const CONTRACTION_BOUND: f64 = 1e-3;

/// Whether a pass whose relative change was `change` (and `previous` in the pass before, 0 for
/// the first) leaves the next iterate within `tolerance` of the fixed point: the
/// a-posteriori bound of a contraction, change rho / (1 - rho), with rho the measured ratio of
/// the last two changes but at least `CONTRACTION_BOUND` (the first passes from a warm start
/// remove its linear part at once and would understate it). NaN is never within it.
fn within_tolerance(change: f64, previous: f64, tolerance: f64) -> bool {
    let measured = if previous > 0.0 {
        change / previous
    } else {
        0.0
    };
    let rho = measured.max(CONTRACTION_BOUND);
    rho < 1.0 && change * rho / (1.0 - rho) <= tolerance
}

/// A fixed point that stops unconverged is reported only above this relative change: below
/// it the forces are within 1e-6 of the converged ones (far below the step's RK4 error) and the
/// iteration is stalled at round-off.
const REPORTED_RESIDUAL: f64 = 1e-6;
/// Floor (rad/s^2) of the scale of a spring foil's pitch acceleration in its convergence test,
/// so that a zero crossing of the acceleration does not turn round-off into a residual.
const PITCH_ACCELERATION_FLOOR: f64 = 1e-3;

#[derive(Debug, Clone, PartialEq)]
pub(super) struct AttachedFoil {
    foil: ShipFoil,
    /// Lever x_p - xG and z_p - zG (m).
    x_rel_g: f64,
    z_rel_g: f64,
    /// Offset of the lag states; the pitch states and the integrals follow.
    offset: usize,
    n_lag: usize,
    n_pitch: usize,
    /// Roll lever of the active rule's reference point from the root (0 horizontal: the pivot;
    /// span/2 vertical: midspan, core seed eq. 6).
    reference_lever_m: f64,
    /// Indices into `FoilCoupling::probes` of the wave probes at the strips' pitch-axis points,
    /// then at the active rule's reference point (mean positions).
    probe_indices: Vec<usize>,
}

#[derive(Debug, Clone, PartialEq)]
pub(super) struct FoilCoupling {
    foils: Vec<AttachedFoil>,
    /// Distinct wave probes of all foils (points with the same kinematics share one).
    probes: Vec<crate::waves::WaveProbe>,
    /// (M + A_inf + M_f)^{-1}, and the foils' part M_f = -dQ/dxdd at rest: the normal added
    /// mass sum m_s phi phi^T plus the acceleration dependence of the pitch-rate terms (the
    /// active rule's rate), so that the fixed-point iteration only resolves what changes
    /// with the state.
    inverse_mass: Matrix4<f64>,
    foil_mass: Matrix4<f64>,
    speed_m_s: f64,
    max_iterations: usize,
    /// One past the last state.
    pub(super) end: usize,
}

/// The coupled solution of the previous evaluation, where the next fixed point starts.
#[derive(Debug, Clone, Default, PartialEq)]
struct WarmStart {
    acceleration: Option<[f64; 4]>,
    pitch_acceleration: Vec<f64>,
}

/// The foil coupling's working storage: kept by the ship between steps, so that a step
/// allocates nothing once one has run. After a successful `FoilCoupling::solve` it holds each
/// foil's evaluation.
#[derive(Debug, Clone, Default, PartialEq)]
pub(super) struct CouplingScratch {
    warm: WarmStart,
    /// Kinematics at a time that is not a stage time of the step (outputs, linearisation).
    kinematics: FoilKinematics,
    distinct: Vec<crate::waves::WaveKinematics>,
    waves: Vec<FoilWaves>,
    inputs: Vec<crate::foil::FoilInput>,
    evaluations: Vec<FoilEvaluation>,
    pitch_acceleration: Vec<f64>,
    /// The worst fixed point that did not converge since the last `take_residual`.
    unconverged: Option<CouplingResidual>,
}

impl CouplingScratch {
    /// The next fixed point starts from rest.
    pub(super) fn forget_warm_start(&mut self) {
        self.warm.acceleration = None;
        self.warm.pitch_acceleration.clear();
    }

    /// The worst fixed point of `FoilCoupling::solve` that did not converge since the last
    /// call (None: all converged), forgotten.
    pub(super) fn take_residual(&mut self) -> Option<CouplingResidual> {
        self.unconverged.take()
    }

    /// Fresh storage whose fixed point starts where `other`'s last one ended.
    pub(super) fn warm_from(other: &Self) -> Self {
        Self {
            warm: other.warm.clone(),
            ..Self::default()
        }
    }
}

/// The foils' wave kinematics at the RK4 stage times of a sub-step, with their storage.
#[derive(Debug, Clone, Default, PartialEq)]
pub(super) struct StageKinematics {
    pub(super) stages: [(f64, FoilKinematics); 3],
    distinct: Vec<crate::waves::WaveKinematics>,
}

impl StageKinematics {
    /// Fills the stages for the sea at the stage times `stages`.
    pub(super) fn fill(&mut self, c: &FoilCoupling, waves: &WaveField, stages: &[WaveTime; 3]) {
        for ((t, k), wt) in self.stages.iter_mut().zip(stages) {
            *t = wt.time_s();
            c.wave_kinematics_into(waves, wt, &mut self.distinct, k);
        }
    }
}

#[derive(Debug, Clone, Default, PartialEq)]
struct FoilEvaluation {
    output: crate::foil::FoilOutput,
    pitch_relative: f64,
    pitch_relative_rate: f64,
    pitch_absolute: f64,
    pivot_motion: f64,
    /// The reference point's velocity along the normal and its relative inflow (normal and
    /// axial, the wave included), for the inflow-angle output.
    reference_velocity: f64,
    reference_inflow: (f64, f64),
    generalized: [f64; 4],
    yaw_moment: f64,
    actuation_power: f64,
    ship_power: f64,
    wave_power: f64,
    dissipated_power: f64,
    /// Derivatives of the pitch states.
    pitch_state_derivative: [f64; 2],
    /// A spring foil's absolute pitch acceleration implied by this evaluation.
    pitch_acceleration: f64,
}

/// Wave kinematics of each foil's probes (strips, then the reference point) at one time.
pub(super) type FoilKinematics = Vec<Vec<crate::waves::WaveKinematics>>;

/// Wave at the strips and at the active rule's reference point of one foil.
#[derive(Debug, Clone, Default, PartialEq)]
struct FoilWaves {
    /// Relative inflow seen by each strip (the x velocity: wave minus the strip's surge).
    strips: Vec<crate::foil::StripWave>,
    /// The wave's own x orbital velocity at each strip (for the wave power).
    wave_velocity_x: Vec<f64>,
    /// The wave's orbital velocity and its rate at the active rule's reference point, along
    /// the foil normal and along +x.
    reference_normal_velocity: f64,
    reference_normal_acceleration: f64,
    reference_axial_velocity: f64,
    reference_axial_acceleration: f64,
}

/// Relative inflow at the active rule's reference point, from ahead (axial, along +x) and
/// along the foil normal (normal: the point's velocity minus the water's), with time rates.
struct ReferenceInflow {
    normal: f64,
    normal_rate: f64,
    axial: f64,
    axial_rate: f64,
}

/// Axial inflow speed e (m/s) below which the active rule fades out (`inflow_line_angle`):
/// the rule's angle is scaled by a^2/(a^2 + e^2), 1 - 3e-4 at the seed's 5.45 m/s, 0.96 at
/// 0.5 m/s, so that a foil at rest in waves passes through each reversal of the axial flow
/// with a bounded pitch rate (about w (pi/2) |da/dt| / e) instead of a flip.
const RULE_AXIAL_SPEED_SCALE_M_S: f64 = 0.1;

/// Angle of the line of the relative inflow, faded out at small axial inflow, and its rate:
/// phi = atan(n/a) a^2/(a^2 + e^2) with n the normal and a the axial inflow,
/// e = `RULE_AXIAL_SPEED_SCALE_M_S`. atan(n/a) is the line's angle in (-pi/2, pi/2), also
/// when the flow comes from astern (the foil is never asked to turn round); the fade makes
/// it pass continuously through 0 where a changes sign. No division by the speed: defined at
/// every speed, U = 0 included (phi = 0 at rest).
fn inflow_line_angle(i: &ReferenceInflow) -> (f64, f64) {
    let (n, a) = (i.normal, i.axial);
    let e2 = RULE_AXIAL_SPEED_SCALE_M_S * RULE_AXIAL_SPEED_SCALE_M_S;
    let a2 = a * a;
    let v2 = n * n + a2;
    if v2 == 0.0 {
        return (0.0, 0.0);
    }
    // atan2(n a, a^2) = atan(n/a) for a != 0, and 0 at a = 0 (where the fade is 0 too).
    let line = (n * a).atan2(a2);
    let line_rate = (i.normal_rate * a - n * i.axial_rate) / v2;
    let fade = a2 / (a2 + e2);
    let fade_rate = 2.0 * a * i.axial_rate * e2 / ((a2 + e2) * (a2 + e2));
    (line * fade, line_rate * fade + line * fade_rate)
}

/// The active rule's angle phi of a relative inflow (m/s: normal, axial from ahead), faded
/// out below `RULE_AXIAL_SPEED_SCALE_M_S` of axial inflow (`inflow_line_angle` without its
/// rate): what an external controller applies the rule to.
pub fn inflow_angle((normal, axial): (f64, f64)) -> f64 {
    inflow_line_angle(&ReferenceInflow {
        normal,
        normal_rate: 0.0,
        axial,
        axial_rate: 0.0,
    })
    .0
}

/// What drives a prescribed pitch at one instant: the time (forced pitch) and the command
/// (command mode).
#[derive(Debug, Clone, Copy)]
struct PitchDrive {
    time_s: f64,
    command_rad: f64,
    /// The command's rate over the interval (rad/s): its jump from the last interval's
    /// command spread over this one.
    command_rate_rad_s: f64,
}

/// Pitch of a foil at one instant: relative angle and rate, and the relative acceleration.
struct PitchKinematics {
    relative: f64,
    relative_rate: f64,
    relative_acceleration: f64,
}

impl FoilCoupling {
    pub(super) fn new(
        def: &ShipDefinition,
        mass: &Matrix4<f64>,
        foils: Vec<ShipFoil>,
        first_offset: usize,
        waves: &WaveField,
        options: &TimeDomainOptions,
    ) -> Result<Self> {
        let solver_step_s = options.solver_step_s;
        let (xg, zg) = (def.hull.mass.xg_m, def.hull.mass.zg_m);
        let mut attached = Vec::with_capacity(foils.len());
        let mut probes = Vec::new();
        let mut offset = first_offset;
        for (i, f) in foils.into_iter().enumerate() {
            f.validate(def, i + 1, solver_step_s)?;
            let [xp, yp, zp] = f.pivot_m;
            let (x, z) = (xp - xg, zp - zg);
            let n_lag = f.foil.n_states();
            let n_pitch = f.pitch_states();
            let vertical = f.vertical();
            let strips = &f.foil.geometry.strips;
            let span = f.foil.geometry.planform.span_m;
            let reference_lever_m = if vertical { 0.5 * span } else { 0.0 };
            let probe_indices = strips
                .iter()
                .map(|st| {
                    let s = st.span_coordinate_m;
                    if vertical {
                        waves.probe(xp, yp, zp + s)
                    } else {
                        waves.probe(xp, yp + s, zp)
                    }
                })
                .chain(std::iter::once(waves.probe(xp, yp, zp - reference_lever_m)))
                .map(|p| distinct_probe(&mut probes, p))
                .collect();
            attached.push(AttachedFoil {
                probe_indices,
                x_rel_g: x,
                z_rel_g: z,
                offset,
                n_lag,
                n_pitch,
                reference_lever_m,
                foil: f,
            });
            offset += n_lag + n_pitch + FOIL_INTEGRALS;
        }
        let mut coupling = Self {
            foils: attached,
            probes,
            inverse_mass: Matrix4::zeros(),
            foil_mass: Matrix4::zeros(),
            speed_m_s: def.speed_m_s,
            max_iterations: options.max_coupling_iterations,
            end: offset,
        };
        coupling.foil_mass = coupling.foil_mass_at_rest()?;
        coupling.inverse_mass = free_block_inverse(&(mass + coupling.foil_mass), options.held_dofs)
            .ok_or_else(|| ModelError::Numerical {
                what: "ship mass matrix with foils".into(),
                reason: "M + A_inf + foil added mass is singular".into(),
            })?;
        Ok(coupling)
    }

    /// -dQ/dxdd of all foils with the ship at rest in calm water, by differences of the
    /// (at rest linear) dependence on each acceleration: the normal added mass
    /// sum m_s phi phi^T (phi the strip's mode vector, see the module docs) and the
    /// acceleration dependence of the pitch-rate terms.
    fn foil_mass_at_rest(&self) -> Result<Matrix4<f64>> {
        let mut y = vec![0.0; self.end];
        self.reset_states(&mut y);
        let generalized = |xdd: &[f64; 4]| -> Result<Vector4<f64>> {
            let mut q = Vector4::zeros();
            for f in &self.foils {
                let at_rest = PitchDrive {
                    time_s: 0.0,
                    command_rad: 0.0,
                    command_rate_rad_s: 0.0,
                };
                let e = f.evaluate(self.speed_m_s, &y, xdd, &f.calm_waves(), 0.0, at_rest)?;
                q += Vector4::from(e.generalized);
            }
            Ok(q)
        };
        let q0 = generalized(&[0.0; 4])?;
        let delta = 1e-3;
        let mut m = Matrix4::zeros();
        for j in 0..4 {
            let mut xdd = [0.0; 4];
            xdd[j] = delta;
            let column = (generalized(&xdd)? - q0) / -delta;
            m.set_column(j, &column);
        }
        Ok(m)
    }

    pub(super) fn foil_count(&self) -> usize {
        self.foils.len()
    }

    /// The largest pitch natural frequency of the spring foils out of the water (rad/s; 0
    /// without one): emergence can bring it, and the linear modes at rest do not see it.
    pub(super) fn fastest_dry_pitch_frequency(&self) -> f64 {
        self.foils
            .iter()
            .filter_map(|f| f.foil.dry_pitch_frequency())
            .fold(0.0, f64::max)
    }

    /// Wave kinematics at every foil's probes for the sea of `wt` (each distinct probe once)
    /// into `out`, with `distinct` for the probes' (no allocation once both have held them).
    fn wave_kinematics_into(
        &self,
        waves: &WaveField,
        wt: &WaveTime,
        distinct: &mut Vec<crate::waves::WaveKinematics>,
        out: &mut FoilKinematics,
    ) {
        distinct.clear();
        distinct.extend(self.probes.iter().map(|p| waves.probe_kinematics(p, wt)));
        out.resize_with(self.foils.len(), Vec::new);
        for (f, k) in self.foils.iter().zip(out.iter_mut()) {
            k.clear();
            k.extend(f.probe_indices.iter().map(|&i| distinct[i]));
        }
    }

    /// Lag states at rest, pitch at its start (spring neutral, actuator at 0) and zero
    /// integrals.
    pub(super) fn reset_states(&self, state: &mut [f64]) {
        for f in &self.foils {
            let init = f.foil.foil.initial_state();
            state[f.offset..f.offset + f.n_lag].copy_from_slice(&init);
            let p = f.offset + f.n_lag;
            state[p..p + f.n_pitch].fill(0.0);
            if let FoilPitch::Spring(sp) = f.foil.pitch {
                state[p] = sp.neutral_rad;
            }
            let k = p + f.n_pitch;
            state[k..k + FOIL_INTEGRALS].fill(0.0);
        }
    }

    /// The foils' state derivatives from the evaluations of a coupled solution (NaN when
    /// they do not match the foils).
    pub(super) fn write_state_derivatives(&self, scratch: &CouplingScratch, dydt: &mut [f64]) {
        let evaluations = &scratch.evaluations;
        if evaluations.len() != self.foils.len() {
            dydt[8..self.end].fill(f64::NAN);
            return;
        }
        for (f, e) in self.foils.iter().zip(evaluations) {
            let lag = &mut dydt[f.offset..f.offset + f.n_lag];
            if e.output.state_derivative.len() == lag.len() {
                lag.copy_from_slice(&e.output.state_derivative);
            } else {
                lag.fill(f64::NAN);
            }
            let p = f.offset + f.n_lag;
            dydt[p..p + f.n_pitch].copy_from_slice(&e.pitch_state_derivative[..f.n_pitch]);
            let k = p + f.n_pitch;
            dydt[k] = e.output.thrust_n;
            dydt[k + 1] = e.actuation_power;
            dydt[k + 2] = e.ship_power;
            dydt[k + 3] = e.wave_power;
            dydt[k + 4] = e.dissipated_power;
        }
    }

    /// Accelerations at (t, y) with the foils: (M + A_inf + M_f) xdd = F(x, xd) + Q(xdd) +
    /// M_f xdd solved by fixed-point iteration (Q contains -M_f xdd to first order, so the
    /// iteration only resolves the small remainder), together with each spring foil's pitch
    /// acceleration; from the previous stage's solution when `context.warm_starts`, from rest
    /// otherwise (the Jacobian's differences need a history-free derivative). Each foil's
    /// evaluation is left in `scratch`, and so is the residual of a fixed point that did not
    /// converge (`CouplingScratch::take_residual`). None when a foil evaluation failed (a
    /// non-finite state), which `Ship::advance` reports.
    pub(super) fn solve(
        &self,
        context: CouplingContext<'_>,
        t: f64,
        y: &[f64],
        scratch: &mut CouplingScratch,
    ) -> Option<[f64; 4]> {
        let CouplingScratch {
            warm,
            kinematics: computed,
            distinct,
            waves,
            inputs,
            evaluations,
            pitch_acceleration: pitch_acc,
            unconverged,
        } = scratch;
        // A prescribed motion fixes the accelerations: only the spring foils' pitch
        // accelerations are iterated, and the hull's forces are not needed.
        let prescribed = context.prescribed_acceleration;
        let base = context.hull_force;
        // Kinematics at the RK4 stage times come from the step's (they depend on time only);
        // one sin/cos per wave component otherwise.
        let kinematics = match context.stage_kinematics.iter().find(|(ts, _)| *ts == t) {
            Some((_, k)) => k,
            None => {
                let sea = context.waves;
                match context.sea_now.filter(|wt| wt.time_s() == t) {
                    Some(wt) => self.wave_kinematics_into(sea, wt, distinct, computed),
                    None => {
                        let mut wt = crate::waves::WaveTime::default();
                        sea.update_wave_time_shifted(t, context.sea_offset_m, &mut wt);
                        self.wave_kinematics_into(sea, &wt, distinct, computed)
                    }
                }
                &*computed
            }
        };
        let n = self.foils.len();
        waves.resize_with(n, FoilWaves::default);
        inputs.resize_with(n, Default::default);
        evaluations.resize_with(n, FoilEvaluation::default);
        for ((f, k), w) in self.foils.iter().zip(kinematics).zip(waves.iter_mut()) {
            f.waves_into(k, y, w);
        }
        let drive = |i: usize| PitchDrive {
            time_s: t,
            command_rad: context.pitch_commands.get(i).copied().unwrap_or(0.0),
            command_rate_rad_s: context.held_commands.get(i).map_or(0.0, |h| h.rate_rad_s),
        };
        let mut xdd = match (prescribed, warm.acceleration) {
            (Some(a), _) => a,
            (None, Some(a)) if context.warm_starts => a,
            _ => [0.0; 4],
        };
        pitch_acc.clear();
        if context.warm_starts && warm.pitch_acceleration.len() == n {
            pitch_acc.extend_from_slice(&warm.pitch_acceleration);
        } else {
            pitch_acc.resize(n, 0.0);
        }
        let waves = &*waves;
        let speed_m_s = context.forward_speed_m_s.unwrap_or(self.speed_m_s);
        let evaluate_all = |xdd: &[f64; 4],
                            pitch_acc: &[f64],
                            inputs: &mut [crate::foil::FoilInput],
                            evaluations: &mut [FoilEvaluation]|
         -> Option<()> {
            for (i, f) in self.foils.iter().enumerate() {
                f.evaluate_into(
                    (speed_m_s, y, xdd),
                    &waves[i],
                    (pitch_acc[i], drive(i)),
                    &mut inputs[i],
                    &mut evaluations[i],
                )
                .ok()?;
            }
            Some(())
        };
        let mut residual = (0.0, None);
        let mut converged = false;
        for _ in 0..self.max_iterations {
            if evaluate_all(&xdd, pitch_acc, inputs, evaluations).is_none() {
                evaluations.clear();
                return None;
            }
            let mut rhs = base + self.foil_mass * Vector4::from(xdd);
            let mut pitch_change = (0.0f64, 0);
            for (i, e) in evaluations.iter().enumerate() {
                rhs += Vector4::from(e.generalized);
                let d = (e.pitch_acceleration - pitch_acc[i]).abs();
                let relative = d / (e.pitch_acceleration.abs() + PITCH_ACCELERATION_FLOOR);
                if relative > pitch_change.0 {
                    pitch_change = (relative, i);
                }
                pitch_acc[i] = e.pitch_acceleration;
            }
            let next = match prescribed {
                Some(a) => Vector4::from(a),
                None => self.inverse_mass * rhs,
            };
            let change = (0..4).map(|i| (next[i] - xdd[i]).abs()).fold(0.0, f64::max);
            let size = next.iter().map(|v| v.abs()).fold(0.0, f64::max);
            xdd = [next[0], next[1], next[2], next[3]];
            let ship_change = change / size.max(f64::MIN_POSITIVE);
            let previous = residual.0;
            residual = if pitch_change.0 > ship_change {
                (pitch_change.0, Some(pitch_change.1))
            } else {
                (ship_change, None)
            };
            if within_tolerance(residual.0, previous, context.tolerance) {
                // The forces of this pass belong to accelerations within the tolerance.
                converged = true;
                break;
            }
        }
        if !converged {
            // Not converged in `max_iterations`: forces consistent with the last iterate,
            // and the residual kept for `Ship::take_coupling_residual`.
            if residual.0 > REPORTED_RESIDUAL {
                let this = CouplingResidual {
                    time_s: t,
                    relative_change: residual.0,
                    foil: residual.1,
                };
                *unconverged = Some(this.worse(*unconverged));
            }
            if evaluate_all(&xdd, pitch_acc, inputs, evaluations).is_none() {
                evaluations.clear();
                return None;
            }
        }
        warm.acceleration = Some(xdd);
        warm.pitch_acceleration.clear();
        warm.pitch_acceleration.extend_from_slice(pitch_acc);
        Some(xdd)
    }

    /// Each foil's outputs from the evaluations that `solve` left in `scratch` and the
    /// running integrals in `state`, their means over the last `averaging_span_s` seconds
    /// (0 before any time has passed).
    pub(super) fn outputs(
        &self,
        scratch: &CouplingScratch,
        state: &[f64],
        averaging_span_s: f64,
    ) -> Vec<ShipFoilOutput> {
        let span = averaging_span_s;
        let mean = |v: f64| if span > 0.0 { v / span } else { 0.0 };
        self.foils
            .iter()
            .zip(&scratch.evaluations)
            .map(|(f, e)| {
                let s = &state[f.integrals()];
                let normal = e.output.normal_force_n;
                let (vertical_force_n, side_force_n) = if f.vertical() {
                    (0.0, normal)
                } else {
                    (normal, 0.0)
                };
                ShipFoilOutput {
                    thrust_n: e.output.thrust_n,
                    lift_n: e.output.lift_n,
                    vertical_force_n,
                    side_force_n,
                    angle_of_attack_rad: e.output.angle_of_attack_rad,
                    pitch_relative_rad: e.pitch_relative,
                    pitch_absolute_rad: e.pitch_absolute,
                    pitch_relative_rate_rad_s: e.pitch_relative_rate,
                    pivot_normal_motion_m: e.pivot_motion,
                    reference_normal_velocity_m_s: e.reference_velocity,
                    inflow_angle_rad: inflow_angle(e.reference_inflow),
                    pivot_moment_nm: e.output.pivot_moment_nm,
                    actuation_power_w: e.actuation_power,
                    ship_power_w: e.ship_power,
                    wave_power_w: e.wave_power,
                    dissipated_power_w: e.dissipated_power,
                    generalized_force: e.generalized,
                    yaw_moment_nm: e.yaw_moment,
                    mean_thrust_n: mean(s[0]),
                    mean_actuation_power_w: mean(s[1]),
                    mean_ship_power_w: mean(s[2]),
                    mean_wave_power_w: mean(s[3]),
                    mean_dissipated_power_w: mean(s[4]),
                }
            })
            .collect()
    }

    /// The foils' total thrust (N) in the evaluations `solve` left in `scratch`.
    pub(super) fn total_thrust_n(scratch: &CouplingScratch) -> f64 {
        scratch.evaluations.iter().map(|e| e.output.thrust_n).sum()
    }

    /// Zeroes every foil's running integrals in `state` (the means restart).
    pub(super) fn reset_integrals(&self, state: &mut [f64]) {
        for f in &self.foils {
            state[f.integrals()].fill(0.0);
        }
    }

    /// The foils' added-mass matrix at rest M_f = -dQ/dxdd (sway, heave, roll, pitch).
    pub(super) fn added_mass(&self) -> Matrix4<f64> {
        self.foil_mass
    }
}

/// What the foil coupling's fixed point (`FoilCoupling::solve`) needs from the hull and the
/// integrator at one evaluation.
pub(super) struct CouplingContext<'a> {
    /// The hull's right-hand side without the foils, F_exc + F_ext - mu - B xd - C x, at the
    /// evaluation's (t, y); unused (zero) with a prescribed motion.
    pub(super) hull_force: Vector4<f64>,
    /// The prescribed motion's accelerations (None when the ship is free).
    pub(super) prescribed_acceleration: Option<[f64; 4]>,
    /// The foils' pitch commands (rad), one per foil, and as the interval holds them.
    pub(super) pitch_commands: &'a [f64],
    pub(super) held_commands: &'a [HeldCommand],
    /// Whether the fixed point starts from the scratch's last solution (else from rest).
    pub(super) warm_starts: bool,
    /// How close to its fixed point the iteration stops (relative acceleration:
    /// `ACCELERATION_TOLERANCE` or `LINEARISATION_TOLERANCE`).
    pub(super) tolerance: f64,
    /// The foils' wave kinematics at the RK4 stage times of the step (empty outside a step).
    pub(super) stage_kinematics: &'a [(f64, FoilKinematics)],
    /// The sea, for the kinematics at any other time ...
    pub(super) waves: &'a WaveField,
    /// ... but the ship's time after a step, whose exact sea the step left (`Ship::sea_now`).
    pub(super) sea_now: Option<&'a WaveTime>,
    /// A free-running ship's actual speed (None: the nominal speed) and how far it is ahead
    /// of the frame moving at the nominal speed (m; the sea's shift, 0 at the nominal speed).
    pub(super) forward_speed_m_s: Option<f64>,
    pub(super) sea_offset_m: f64,
}

fn validate_ship_foil(f: &ShipFoil, def: &ShipDefinition, number: usize) -> Result<()> {
    use crate::error::{finite, in_range, invalid, non_negative, positive};
    let name = |what: &str| format!("foil[{number}].{what}");
    for (v, axis) in f.pivot_m.iter().zip(["x", "y", "z"]) {
        finite(&name(axis), *v)?;
    }
    let rho = f.foil.options.density_kg_m3;
    if (rho - def.water.density_kg_m3).abs() > 1e-9 * def.water.density_kg_m3 {
        return Err(invalid(
            &name("density"),
            rho,
            &format!("the ship's water has {} kg/m^3", def.water.density_kg_m3),
        ));
    }
    let g = f.foil.options.gravity_m_s2;
    if (g - def.water.gravity_m_s2).abs() > 1e-9 * def.water.gravity_m_s2 {
        return Err(invalid(
            &name("gravity"),
            g,
            &format!("the ship's water has g = {} m/s^2", def.water.gravity_m_s2),
        ));
    }
    let pitch_limit = |what: &str, v: f64| {
        in_range(&name(what), v, -MAX_FOIL_PITCH_RAD, MAX_FOIL_PITCH_RAD).map(|_| ())
    };
    match f.pitch {
        FoilPitch::Fixed { angle_rad } => pitch_limit("neutralPitch", angle_rad)?,
        FoilPitch::Active { w, .. } => {
            in_range(&name("w"), w, 0.0, 1.0)?;
        }
        FoilPitch::Spring(sp) => {
            positive(&name("springStiffness"), sp.stiffness_nm_per_rad)?;
            non_negative(&name("pitchDamping"), sp.damping_nm_s_per_rad)?;
            // A massless foil out of the water would have no pitch dynamics at all.
            finite(&name("pitchInertia"), sp.inertia_kg_m2)?;
            if !(sp.inertia_kg_m2 > 0.0) {
                return Err(invalid(
                    &name("pitchInertia"),
                    sp.inertia_kg_m2,
                    "a spring foil needs a structural pitch inertia > 0 (its dynamics when \
                     it emerges from the water)",
                ));
            }
            pitch_limit("neutralPitch", sp.neutral_rad)?;
        }
        FoilPitch::Command(act) => {
            positive(&name("actuatorTimeConstant"), act.time_constant_s)?;
            positive(&name("pitchRateLimit"), act.rate_limit_rad_s)?;
        }
        FoilPitch::Forced(fp) => {
            pitch_limit("neutralPitch", fp.neutral_rad)?;
            in_range(
                &name("forcedPitchAmplitude"),
                fp.amplitude_rad,
                0.0,
                0.5 * std::f64::consts::PI,
            )?;
            finite(&name("forcedPitchPhase"), fp.phase_rad)?;
            positive("ship.forced.frequency", fp.omega_rad_s)?;
        }
    }
    Ok(())
}

/// Index of `probe` in `probes`, added unless a probe with the same kinematics is there.
fn distinct_probe(
    probes: &mut Vec<crate::waves::WaveProbe>,
    probe: crate::waves::WaveProbe,
) -> usize {
    match probes.iter().position(|p| p.same_kinematics(&probe)) {
        Some(i) => i,
        None => {
            probes.push(probe);
            probes.len() - 1
        }
    }
}

/// RK4 resolves a spring foil's pitch oscillation only if omega h stays well inside its
/// stability limit (2.8 for an undamped oscillator): omega = sqrt(k / I), h the solver step;
/// refuse omega h > 2 rather than integrate a blow-up. I = I_p + I_a submerged; the check
/// takes I_p alone, the foil's fastest pitch, out of the water (waves and motions can bring
/// any strip out). With the automatic step (`solver_step_s` 0) the smallest step is checked.
fn check_spring_step(f: &ShipFoil, number: usize, solver_step_s: f64) -> Result<()> {
    let FoilPitch::Spring(sp) = f.pitch else {
        return Ok(());
    };
    let omega = (sp.stiffness_nm_per_rad / sp.inertia_kg_m2).sqrt();
    let solver_step_s = if solver_step_s == 0.0 {
        SMALLEST_STEP_S
    } else {
        solver_step_s
    };
    if omega * solver_step_s > 2.0 {
        return Err(crate::error::invalid(
            &format!("foil[{number}].springStiffness"),
            sp.stiffness_nm_per_rad,
            &format!(
                "its pitch natural frequency {omega:.1} rad/s needs solver.step <= {:.2e} s \
                 (now {solver_step_s} s)",
                2.0 / omega
            ),
        ));
    }
    Ok(())
}

impl AttachedFoil {
    fn vertical(&self) -> bool {
        self.foil.vertical()
    }

    /// The state indices of the running integrals (thrust, actuation, ship, wave and
    /// dissipated work).
    fn integrals(&self) -> std::ops::Range<usize> {
        let k = self.offset + self.n_lag + self.n_pitch;
        k..k + FOIL_INTEGRALS
    }

    /// Displacement of the root pivot along the foil normal for ship displacements `x`.
    fn pivot_normal(&self, x: &[f64]) -> f64 {
        if self.vertical() {
            crate::dof::transverse_displacement(x[0], x[2], 0.0, self.x_rel_g, self.z_rel_g)
        } else {
            let yp = self.foil.pivot_m[1];
            crate::dof::vertical_displacement(x[1], x[2], x[3], self.x_rel_g, yp)
        }
    }

    /// The waves the strips see for the kinematics `kin` (from `wave_kinematics`) and the
    /// ship state `y`: the submergence below the instantaneous surface, and the axial inflow
    /// carrying the strip's fore-aft velocity from the ship's pitch, (z - zG) pitch rate.
    fn waves_into(&self, kin: &[crate::waves::WaveKinematics], y: &[f64], out: &mut FoilWaves) {
        let [_, yp, zp] = self.foil.pivot_m;
        let vertical = self.vertical();
        // The foil normal: ship y for a vertical foil, z for a horizontal one.
        let n_axis = if vertical { 1 } else { 2 };
        let strips = &self.foil.foil.geometry.strips;
        let wave_velocity_x = &mut out.wave_velocity_x;
        wave_velocity_x.clear();
        out.strips.clear();
        out.strips.extend(strips.iter().zip(kin).map(|(st, k)| {
            let s = st.span_coordinate_m;
            let (ys, zs) = if vertical { (yp, zp + s) } else { (yp + s, zp) };
            let z_now = zs + crate::dof::vertical_displacement(y[1], y[2], y[3], self.x_rel_g, ys);
            let surge = (self.z_rel_g + zs - zp) * y[7];
            wave_velocity_x.push(k.velocity_m_s[0]);
            crate::foil::StripWave {
                velocity_x_m_s: k.velocity_m_s[0] - surge,
                velocity_n_m_s: k.velocity_m_s[n_axis],
                acceleration_n_m_s2: k.acceleration_m_s2[n_axis],
                submergence_m: k.elevation_m - z_now,
            }
        }));
        let reference = kin.last().copied().unwrap_or_default();
        out.reference_normal_velocity = reference.velocity_m_s[n_axis];
        out.reference_normal_acceleration = reference.acceleration_m_s2[n_axis];
        out.reference_axial_velocity = reference.velocity_m_s[0];
        out.reference_axial_acceleration = reference.acceleration_m_s2[0];
    }

    /// Calm deep water at the strips' mean positions.
    fn calm_waves(&self) -> FoilWaves {
        let [_, _, zp] = self.foil.pivot_m;
        let vertical = self.vertical();
        let strips: Vec<crate::foil::StripWave> = self
            .foil
            .foil
            .geometry
            .strips
            .iter()
            .map(|st| crate::foil::StripWave {
                submergence_m: -(zp + if vertical { st.span_coordinate_m } else { 0.0 }),
                ..crate::foil::StripWave::calm_deep()
            })
            .collect();
        FoilWaves {
            wave_velocity_x: vec![0.0; strips.len()],
            strips,
            reference_normal_velocity: 0.0,
            reference_normal_acceleration: 0.0,
            reference_axial_velocity: 0.0,
            reference_axial_acceleration: 0.0,
        }
    }

    /// The relative inflow at the active rule's reference point for the ship state (x, xd),
    /// accelerations `xdd` and the wave: normal hd - v_w and axial U + u_s - u_w, with rates
    /// (the wave terms only when `wave_corrected`).
    fn reference_inflow(
        &self,
        u: f64,
        (xd, xdd): (&[f64], &[f64; 4]),
        waves: &FoilWaves,
        wave_corrected: bool,
    ) -> ReferenceInflow {
        let lever = self.reference_lever_m;
        let hd = self.pivot_normal(xd) + lever * xd[2];
        let hdd = self.pivot_normal(xdd) + lever * xdd[2];
        // Surge of the reference point from the ship's pitch: (z - zG) times the pitch rate.
        let z_rel_g = self.z_rel_g - lever;
        let wave = if wave_corrected { 1.0 } else { 0.0 };
        ReferenceInflow {
            normal: hd - wave * waves.reference_normal_velocity,
            normal_rate: hdd - wave * waves.reference_normal_acceleration,
            axial: u + z_rel_g * xd[3] - wave * waves.reference_axial_velocity,
            axial_rate: z_rel_g * xdd[3] - wave * waves.reference_axial_acceleration,
        }
    }

    /// The pitch relative to the hull now: prescribed (fixed, the active rule from the
    /// reference point's inflow `inflow` and the ship's pitch (angle, rate, acceleration)) or
    /// from the pitch states `p`.
    fn pitch(
        &self,
        drive: PitchDrive,
        inflow: impl Fn(bool) -> ReferenceInflow,
        ship_pitch: [f64; 3],
        p: &[f64],
    ) -> PitchKinematics {
        let command = drive.command_rad;
        match self.foil.pitch {
            FoilPitch::Forced(f) => {
                let (s, c) = (f.omega_rad_s * drive.time_s + f.phase_rad).sin_cos();
                let w = f.omega_rad_s;
                PitchKinematics {
                    relative: f.neutral_rad + f.amplitude_rad * c,
                    relative_rate: -f.amplitude_rad * w * s,
                    relative_acceleration: -f.amplitude_rad * w * w * c,
                }
            }
            FoilPitch::Fixed { angle_rad } => PitchKinematics {
                relative: angle_rad,
                relative_rate: 0.0,
                relative_acceleration: 0.0,
            },
            FoilPitch::Active {
                w,
                wave_corrected,
                reference,
            } => {
                // The rule's angular acceleration needs the ship's jerk: neglected.
                let (phi, phi_rate) = inflow_line_angle(&inflow(wave_corrected));
                let rule = PitchKinematics {
                    relative: w * phi,
                    relative_rate: w * phi_rate,
                    relative_acceleration: 0.0,
                };
                match reference {
                    PitchReference::Hull => rule,
                    // theta_rel - ship pitch = w phi (`ship_pitch` is zero for a vertical foil).
                    PitchReference::Absolute => PitchKinematics {
                        relative: rule.relative + ship_pitch[0],
                        relative_rate: rule.relative_rate + ship_pitch[1],
                        relative_acceleration: ship_pitch[2],
                    },
                }
            }
            FoilPitch::Command(act) => {
                // d(theta)/dt = clamp((theta_cmd - theta)/tau, -r, r), so that
                // d2(theta)/dt2 = (d(theta_cmd)/dt - d(theta)/dt)/tau off the limit. A held
                // command's rate is its jumps, impulses in the acceleration: each is spread
                // over the interval it starts, so that the interval's change of pitch rate
                // is the actuator's (without it, -rate/tau alone is a spurious mean
                // acceleration: -k/tau for a ramp k t).
                let unlimited = (command - p[0]) / act.time_constant_s;
                let rate = unlimited.clamp(-act.rate_limit_rad_s, act.rate_limit_rad_s);
                let acceleration = if rate == unlimited {
                    (drive.command_rate_rad_s - rate) / act.time_constant_s
                } else {
                    0.0
                };
                PitchKinematics {
                    relative: p[0],
                    relative_rate: rate,
                    relative_acceleration: acceleration,
                }
            }
            FoilPitch::Spring(_) => PitchKinematics {
                relative: p[0],
                relative_rate: p[1],
                relative_acceleration: 0.0,
            },
        }
    }

    /// The foil's forces for ship state (x, xd) = y[..8], accelerations `xdd`, a spring
    /// foil's guess of its absolute pitch acceleration and the pitch command.
    fn evaluate(
        &self,
        u: f64,
        y: &[f64],
        xdd: &[f64; 4],
        waves: &FoilWaves,
        spring_pitch_acceleration: f64,
        drive: PitchDrive,
    ) -> Result<FoilEvaluation> {
        let mut evaluation = FoilEvaluation::default();
        let mut input = crate::foil::FoilInput::default();
        self.evaluate_into(
            (u, y, xdd),
            waves,
            (spring_pitch_acceleration, drive),
            &mut input,
            &mut evaluation,
        )?;
        Ok(evaluation)
    }

    /// `evaluate` into `evaluation`, with `input` for the strips' inputs (no allocation once
    /// both have held this foil's).
    fn evaluate_into(
        &self,
        (u, y, xdd): (f64, &[f64], &[f64; 4]),
        waves: &FoilWaves,
        (spring_pitch_acceleration, drive): (f64, PitchDrive),
        input: &mut crate::foil::FoilInput,
        evaluation: &mut FoilEvaluation,
    ) -> Result<()> {
        let (x, xd) = (&y[..4], &y[4..8]);
        let h = self.pivot_normal(x);
        let hd = self.pivot_normal(xd);
        let hdd = self.pivot_normal(xdd);
        let p0 = self.offset + self.n_lag;
        let p = &y[p0..p0 + self.n_pitch];
        // Absolute chord angle: the ship's pitch turns a horizontal foil nose down.
        let (ship_pitch, ship_pitch_rate, ship_pitch_acc) = if self.vertical() {
            (0.0, 0.0, 0.0)
        } else {
            (x[3], xd[3], xdd[3])
        };
        let pitch = self.pitch(
            drive,
            |wave_corrected| self.reference_inflow(u, (xd, xdd), waves, wave_corrected),
            [ship_pitch, ship_pitch_rate, ship_pitch_acc],
            p,
        );
        let spring = matches!(self.foil.pitch, FoilPitch::Spring(_));
        let held_rotation = self.foil.rotation_terms
            || matches!(
                self.foil.pitch,
                FoilPitch::Command(_) | FoilPitch::Forced(_)
            );
        let (rate, acceleration) = if spring {
            (
                pitch.relative_rate - ship_pitch_rate,
                spring_pitch_acceleration,
            )
        } else if held_rotation {
            (
                pitch.relative_rate - ship_pitch_rate,
                pitch.relative_acceleration - ship_pitch_acc,
            )
        } else {
            (0.0, 0.0)
        };
        let motion = crate::foil::PivotMotion {
            speed_m_s: u,
            normal_displacement_m: h,
            normal_velocity_m_s: hd,
            normal_acceleration_m_s2: hdd,
            roll_rad: x[2],
            roll_rate_rad_s: xd[2],
            roll_acceleration_rad_s2: xdd[2],
            pitch_rad: pitch.relative - ship_pitch,
            pitch_rate_rad_s: rate,
            pitch_acceleration_rad_s2: acceleration,
        };
        let foil = &self.foil.foil;
        input.set_rigid(&foil.geometry, &motion, &waves.strips)?;
        let lag = &y[self.offset..self.offset + self.n_lag];
        foil.evaluate_into(lag, input, &mut evaluation.output)?;
        let out = &evaluation.output;
        // The moment the pitch mechanism passes to the hull (in the sense of theta): the
        // water's pivot moment for a held pitch; the spring and damper's for a spring foil.
        let (joint_moment, mut pitch_state_derivative, pitch_acceleration) = match self.foil.pitch {
            FoilPitch::Spring(sp) => {
                // (I_p + I_a) theta_dd = M_water + I_a theta_dd_guess + M_joint (third
                // seed eq. 3, added inertia on the left; M_water contains -I_a theta_dd).
                let m_joint = -sp.stiffness_nm_per_rad * (pitch.relative - sp.neutral_rad)
                    - sp.damping_nm_s_per_rad * pitch.relative_rate;
                // The added inertia of the wetted strips: exactly the theta_dd dependence of
                // M_water, so one pass resolves it whatever the emergence.
                let i_a = out.added_pitch_inertia_kg_m2;
                let theta_dd = (out.pivot_moment_nm + i_a * spring_pitch_acceleration + m_joint)
                    / (sp.inertia_kg_m2 + i_a);
                let relative_dd = theta_dd + ship_pitch_acc;
                (-m_joint, [pitch.relative_rate, relative_dd], theta_dd)
            }
            _ => (out.pivot_moment_nm, [pitch.relative_rate, 0.0], 0.0),
        };
        if self.n_pitch == 0 {
            pitch_state_derivative = [0.0; 2];
        }
        let fn_ = out.normal_force_n;
        let generalized = if self.vertical() {
            [
                fn_,
                0.0,
                -self.z_rel_g * fn_ - out.normal_force_span_moment_nm,
                self.z_rel_g * out.thrust_n + out.thrust_span_moment_nm,
            ]
        } else {
            let yp = self.foil.pivot_m[1];
            [
                0.0,
                fn_,
                yp * fn_ + out.normal_force_span_moment_nm,
                -self.x_rel_g * fn_ - joint_moment + self.z_rel_g * out.thrust_n,
            ]
        };
        let yp = self.foil.pivot_m[1];
        let yaw_moment = if self.vertical() {
            self.x_rel_g * fn_ - yp * out.thrust_n
        } else {
            -yp * out.thrust_n - out.thrust_span_moment_nm
        };
        let ship_power = -generalized.iter().zip(xd).map(|(q, v)| q * v).sum::<f64>();
        let wave_power = out
            .strips
            .iter()
            .zip(&waves.strips)
            .zip(&waves.wave_velocity_x)
            .map(|((s, w), u_w)| s.normal_force_n * w.velocity_n_m_s + s.thrust_n * u_w)
            .sum();
        evaluation.dissipated_power = out.drag_power_w + out.wake_power_w;
        evaluation.pitch_relative = pitch.relative;
        evaluation.pitch_relative_rate = pitch.relative_rate;
        evaluation.pitch_absolute = pitch.relative - ship_pitch;
        evaluation.pivot_motion = h;
        let reference = self.reference_inflow(u, (xd, xdd), waves, true);
        evaluation.reference_velocity = reference.normal + waves.reference_normal_velocity;
        evaluation.reference_inflow = (reference.normal, reference.axial);
        evaluation.generalized = generalized;
        evaluation.yaw_moment = yaw_moment;
        evaluation.actuation_power = -joint_moment * pitch.relative_rate;
        evaluation.ship_power = ship_power;
        evaluation.wave_power = wave_power;
        evaluation.pitch_state_derivative = pitch_state_derivative;
        evaluation.pitch_acceleration = pitch_acceleration;
        Ok(())
    }
}
