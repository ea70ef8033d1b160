//! The ship: its linear definition (hull, hydrodynamic database, inertia, speed) shared by
//! the frequency-domain solver, and the time-domain 4-DOF model (sway, heave, roll, pitch).
//!
//! Time domain (Cummins, with Salvesen-Tuck-Faltinsen speed terms; notes section 2): with
//! zero-speed kernel K0(s) = B0 + s (A0 - A0_inf) and L the speed operator (L35 = 1),
//! (M + A_inf) xdd + [B_visc + U (A_inf L - L^T A_inf)] xd + [C - U^2 L^T A_inf L] x +
//! K0 * xd + U [K0 L - L^T K0] * x - U^2 L^T (K0/s) L * x = F_exc + F_ext,
//! which is term by term the frequency-domain system of `frequency_domain` at w_e. Every
//! kernel K0_ij is realised once (`radiation`) as c^T (sI - A)^{-1} b and driven by the
//! displacement x_j: its state w then yields K0 * x = c^T w, K0 * xd = c^T A w + c^T b x_j and
//! (K0/s) * x = c^T A^{-1} w, so one realisation serves all three terms. That memory is
//! `radiation::ForwardSpeedStateSpace` (the modal states of `radiation::RadiationStateSpace`
//! on the displacement), its direct-convolution reference `radiation::ForwardSpeedConvolution`;
//! their states follow the rigid body's in the RK4 state.
//!
//! Foils (`Ship::with_foils`, issue 4; module `foils`): horizontal (heave/pitch driven) and
//! vertical (sway/roll driven) foils attached at a pivot, pitch fixed, by the active rule,
//! on a torsion spring (its own degree of freedom) or commanded through a rate-limited
//! actuator; their lag states, pitch states and running integrals (thrust, actuation, ship,
//! wave and dissipated work) join the RK4 state after the memory states; their forces act on
//! sway, heave, roll and pitch by virtual work, their normal added mass on the left-hand side.
//! A ship without foils runs exactly the code it ran before. `Ship::set_motion` prescribes the
//! motion instead (`ShipMotion`: the forced-motion rig and the foil force element of issue 8):
//! the foils act on it and `Ship::foil_loads_at_g` gives their loads. The foils see the hull
//! only through `foils::CouplingContext` (the hull's force, the prescribed accelerations, the
//! pitch commands, the stage kinematics): the fixed point of the coupling is
//! `FoilCoupling::solve`, the per-foil outputs `FoilCoupling::outputs`.
//!
//! Surge (issue 11, module `surge`): `Ship::free_running` appends the forward speed, the
//! distance and the surge works to the state; the sea is then met at the ship's own position
//! and the foils' inflow is the actual speed (the module doc lists what stays at `ship.speed`).
//! `Ship::with_added_resistance_of_motions` estimates the mean added resistance from the
//! ship's own heave and pitch as it runs (`added_resistance::RunningAddedResistance`).
//!
//! Integration (issue 10): RK4 with a step from `TimeDomainOptions::solver_step_s`, or chosen
//! from the linear modes and the sea when that is 0 (`automatic_step_s`); the sea is
//! evaluated once per communication step and rotated to the stage times (`StageWaves`); the
//! foil coupling's storage is the ship's, so a step allocates nothing once one has run.

use crate::added_resistance::RunningAddedResistance;
use crate::dof::{HEAVE, PITCH, ROLL, SHIP_DOFS};
use crate::error::{ModelError, Result};
use crate::hull::Hull;
use crate::hydrodynamics::HydroDatabase;
use crate::integrator::{substep_count, OdeSystem, Rk4};
use crate::radiation::{ForwardSpeedConvolution, ForwardSpeedStateSpace, RadiationModel};
use crate::water::Water;
use crate::waves::{SeaState, WaveComponent, WaveField, WaveTime};
use nalgebra::{DMatrix, Matrix4, Matrix6, Vector4};
use num_complex::Complex64;

mod foils;
mod surge;
pub use foils::{
    inflow_angle, CouplingResidual, FoilPitch, ForcedPitch, HeldCommand, PitchActuator,
    PitchReference, ShipFoil, ShipFoilOutput, ShipOutputs, SpringPitch, MAX_FOIL_PITCH_RAD,
};
use foils::{CouplingContext, CouplingScratch, FoilCoupling, FoilKinematics, StageKinematics};
pub use surge::{
    prolate_spheroid_k1, surge_added_mass_kg, AddedResistanceCurve, Surge, SurgeForces,
    SurgeOutputs,
};
use surge::{SurgeDynamics, SURGE_STATES};

/// Everything the linear ship needs, in one place: both solvers read it.
#[derive(Debug, Clone, PartialEq)]
pub struct ShipDefinition {
    pub hull: Hull,
    pub database: HydroDatabase,
    pub water: Water,
    /// Mean forward speed U (m/s).
    pub speed_m_s: f64,
    /// Rigid-body inertia about G (WAMIT dof order).
    pub mass_matrix: Matrix6<f64>,
    /// Linear viscous damping added to the radiation damping (roll).
    pub viscous_damping: Matrix6<f64>,
    /// Viscous roll damping ratio that produced `viscous_damping`.
    pub roll_damping_ratio: f64,
    /// Critical roll damping 2 sqrt(C44 (I44 + A44(w_n))) (N m s/rad): B44_visc = zeta times it.
    pub roll_critical_damping: f64,
}

impl ShipDefinition {
    /// A ship of `hull` with `database` at speed U. The viscous roll damping is the linear
    /// B44 = 2 zeta sqrt(C44 (I44 + A44(w_n))) at the roll natural frequency.
    pub fn new(
        hull: Hull,
        database: HydroDatabase,
        water: Water,
        speed_m_s: f64,
        roll_damping_ratio: f64,
    ) -> Result<Self> {
        crate::error::non_negative("ship.speed", speed_m_s)?;
        crate::error::in_range("hull.rollDampingRatio", roll_damping_ratio, 0.0, 1.0)?;
        database.validate()?;
        hull.validate()?;
        let mass_matrix = hull.mass_matrix();
        let s = database.excitation_speed;
        if s != 0.0 && (s - speed_m_s).abs() > 1e-9 * speed_m_s.max(1.0) {
            return Err(crate::error::invalid(
                "ship.speed",
                speed_m_s,
                &format!(
                    "the excitation of {} was computed for {s} m/s",
                    database.source
                ),
            ));
        }
        let mut def = Self {
            hull,
            database,
            water,
            speed_m_s,
            mass_matrix,
            viscous_damping: Matrix6::zeros(),
            roll_damping_ratio,
            roll_critical_damping: 0.0,
        };
        let c44 = def.database.hydrostatics[(ROLL, ROLL)];
        if c44 > 0.0 {
            let roll = 2; // index of roll among the four ship dofs
            let wn = crate::frequency_domain::natural_frequency(&def, roll)?;
            let (a, _) = crate::frequency_domain::radiation_4dof(&def, wn);
            let i44 = def.mass_matrix[(ROLL, ROLL)] + a[(roll, roll)];
            def.roll_critical_damping = 2.0 * (c44 * i44).sqrt();
        } else if roll_damping_ratio > 0.0 {
            return Err(crate::error::invalid(
                "hull.rollDampingRatio",
                roll_damping_ratio,
                "a damping ratio needs roll restoring (C44 > 0)",
            ));
        }
        def.viscous_damping[(ROLL, ROLL)] = roll_damping_ratio * def.roll_critical_damping;
        Ok(def)
    }
}

/// Radiation-fit settings of the ship: the band starts at 0.3 rad/s (w sqrt(L/g) ~ 0.7 for
/// the default hull; strip-theory heave added mass diverges like log w below it) and the
/// target is R^2 >= 0.99999 on A and B of every pair (orders 5-7 on the default hull), so that
/// fitted and tabulated ship responses agree within about 0.5%.
pub fn radiation_fit_options() -> crate::radiation::RadiationFitOptions {
    crate::radiation::RadiationFitOptions {
        omega_min: Some(0.3),
        r2_target: 0.99999,
        ..Default::default()
    }
}

/// Heave and pitch positions among the four ship dofs (state order of `SHIP_DOFS`).
pub(crate) const HEAVE4: usize = 1;
pub(crate) const PITCH4: usize = 3;
pub(crate) const ROLL4: usize = 2;
const _: () =
    assert!(SHIP_DOFS[HEAVE4] == HEAVE && SHIP_DOFS[PITCH4] == PITCH && SHIP_DOFS[ROLL4] == ROLL);

// ---------------------------------------------------------------------------------------------
// Time domain
// ---------------------------------------------------------------------------------------------

/// How the radiation memory is evaluated.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RadiationMethod {
    /// The fitted state-space realisation, integrated with the rigid-body states.
    StateSpace,
    /// Direct convolution of retardation functions computed from B0(w) (reference; needs
    /// communication steps that are whole multiples of the solver step).
    Convolution { memory_s: f64 },
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TimeDomainOptions {
    /// Largest internal RK4 step (s); every communication step is split into equal sub-steps.
    /// 0 chooses it from the dynamics present (`automatic_step_s`).
    pub solver_step_s: f64,
    pub radiation: RadiationMethod,
    /// Largest number of fixed-point passes of the foil coupling per evaluation (>= 1); one
    /// that stops here unconverged is reported by `Ship::take_coupling_residual`.
    pub max_coupling_iterations: usize,
    /// Dofs (sway, heave, roll, pitch) held at zero by a rig, as a towing-tank model free in
    /// heave and pitch only: their equations become x = 0 (the free dofs' accelerations
    /// solve the free block of the mass matrix; the rig's reaction is not computed).
    pub held_dofs: [bool; 4],
}

/// The shifts (1/s) and the Schur iteration's convergence tests (a subdiagonal entry against
/// its neighbouring diagonal ones) of `eigenvalues`, in turn: the last four at 1e-12, still
/// far below the 1e-7 to which the central differences give the Jacobian.
const SCHUR_ATTEMPTS: [(f64, f64); 8] = [
    (1.0, 1e-14),
    (0.37, 1e-14),
    (2.9, 1e-14),
    (-0.61, 1e-14),
    (1.0, 1e-12),
    (0.37, 1e-12),
    (2.9, 1e-12),
    (-0.61, 1e-12),
];

/// Eigenvalues of a real square matrix. States that nothing depends on (zero columns, such
/// as running integrals and free drift) are eigenvalues 0 and are deflated first; the rest
/// is balanced (`balance`) and shifted by -1 (1/s) so that the Schur iteration's test,
/// relative to the diagonal, also converges on eigenvalues near 0. The QR iteration can
/// stall on the exactly repeated eigenvalues of identical foils (the four-foil ship of the
/// benchmark: three copies of the wing); another shift of the spectrum, an exact
/// transformation, then restarts it (`SCHUR_ATTEMPTS`).
fn eigenvalues(mut m: DMatrix<f64>) -> Result<Vec<Complex64>> {
    let mut zeros = 0;
    while let Some(j) = (0..m.ncols()).find(|&j| m.column(j).iter().all(|v| *v == 0.0)) {
        m = m.remove_row(j).remove_column(j);
        zeros += 1;
    }
    let mut values = vec![Complex64::new(0.0, 0.0); zeros];
    if m.nrows() == 0 {
        return Ok(values);
    }
    balance(&mut m);
    for (shift, eps) in SCHUR_ATTEMPTS {
        let mut shifted = m.clone();
        for i in 0..shifted.nrows() {
            shifted[(i, i)] -= shift;
        }
        if let Some(schur) = nalgebra::Schur::try_new(shifted, eps, 100_000) {
            values.extend(schur.complex_eigenvalues().iter().map(|v| v + shift));
            return Ok(values);
        }
    }
    Err(ModelError::Numerical {
        what: "linear modes".into(),
        reason: "the Schur decomposition did not converge".into(),
    })
}

/// Balances `m` in place by a diagonal similarity D^-1 m D with powers of 2 (exact, the
/// eigenvalues unchanged) until each row and its column have comparable norms (Parlett &
/// Reinsch 1969, as LAPACK's dgebal): the states of a ship with foils span many orders of
/// magnitude (rad, m, memory states, Wagner states), and the QR iteration of the Schur
/// decomposition converges on the balanced matrix where it may not on the raw one.
fn balance(m: &mut DMatrix<f64>) {
    let n = m.nrows();
    for _sweep in 0..100 {
        let mut converged = true;
        for i in 0..n {
            let (mut c, mut r) = (0.0, 0.0);
            for j in (0..n).filter(|&j| j != i) {
                c += m[(j, i)].abs();
                r += m[(i, j)].abs();
            }
            if c == 0.0 || r == 0.0 {
                continue;
            }
            let (mut f, s) = (1.0, c + r);
            let (mut c2, mut r2) = (c, r);
            while c2 < r2 / 2.0 {
                f *= 2.0;
                c2 *= 2.0;
                r2 /= 2.0;
            }
            while c2 >= 2.0 * r2 {
                f /= 2.0;
                c2 /= 2.0;
                r2 *= 2.0;
            }
            if c2 + r2 < 0.95 * s {
                converged = false;
                for j in 0..n {
                    m[(i, j)] /= f;
                    m[(j, i)] *= f;
                }
            }
        }
        if converged {
            break;
        }
    }
}

/// State perturbation (m, rad, and the memory and foil states' units) of `Ship::linear_modes`.
pub const LINEARISATION_STEP: f64 = 1e-6;

/// The inverse of `m` on the free dofs: (M_FF)^-1 embedded with zero rows and columns for
/// the held ones, so that a = inverse rhs leaves a held dof unaccelerated. None if singular.
pub(crate) fn free_block_inverse(m: &Matrix4<f64>, held: [bool; 4]) -> Option<Matrix4<f64>> {
    let h = |i: usize| held[i];
    let padded = Matrix4::from_fn(|i, j| {
        if h(i) || h(j) {
            if i == j {
                1.0
            } else {
                0.0
            }
        } else {
            m[(i, j)]
        }
    });
    let inverse = padded.try_inverse()?;
    Some(Matrix4::from_fn(|i, j| {
        if h(i) || h(j) {
            0.0
        } else {
            inverse[(i, j)]
        }
    }))
}

impl Default for TimeDomainOptions {
    fn default() -> Self {
        Self {
            solver_step_s: 0.0,
            radiation: RadiationMethod::StateSpace,
            max_coupling_iterations: 20,
            held_dofs: [false; 4],
        }
    }
}

/// How the ship's four dofs (sway, heave, roll, pitch at G) move: free, or prescribed (the
/// forced-motion rig of issue 8, a towing tank for the foils). With a prescribed motion the
/// foils act on it (their lag, pitch and integral states are integrated as usual) and their
/// loads are outputs (`Ship::foil_loads_at_g`); the hull's forces are not computed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ShipMotion {
    /// The equations of motion of the hull and the foils (the default).
    Free,
    /// Dof k moves as amplitude[k] cos(omega t + phase[k]) (m, rad), exactly (analytic rate
    /// and acceleration at every stage time).
    Harmonic {
        omega_rad_s: f64,
        amplitude: [f64; 4],
        phase_rad: [f64; 4],
    },
    /// Set by the host before each `advance`: displacement, velocity and acceleration at the
    /// start of the interval, extended over it with the acceleration held (second-order
    /// Taylor polynomial; the host's samples are all the FMU knows of the motion).
    Sampled {
        displacement: [f64; 4],
        velocity: [f64; 4],
        acceleration: [f64; 4],
    },
}

impl ShipMotion {
    /// Displacement, velocity and acceleration at time `t` for a motion sampled at `t0`
    /// (None when free).
    fn at(&self, t: f64, t0: f64) -> Option<[[f64; 4]; 3]> {
        match *self {
            ShipMotion::Free => None,
            ShipMotion::Harmonic {
                omega_rad_s: w,
                amplitude,
                phase_rad,
            } => {
                let mut m = [[0.0; 4]; 3];
                for k in 0..4 {
                    let (s, c) = (w * t + phase_rad[k]).sin_cos();
                    m[0][k] = amplitude[k] * c;
                    m[1][k] = -amplitude[k] * w * s;
                    m[2][k] = -amplitude[k] * w * w * c;
                }
                Some(m)
            }
            ShipMotion::Sampled {
                displacement: x,
                velocity: v,
                acceleration: a,
            } => {
                let tau = t - t0;
                Some([
                    std::array::from_fn(|k| x[k] + tau * (v[k] + 0.5 * tau * a[k])),
                    std::array::from_fn(|k| v[k] + tau * a[k]),
                    a,
                ])
            }
        }
    }

    fn validate(&self) -> Result<()> {
        let all = |name: &str, v: &[f64; 4]| {
            v.iter()
                .zip(crate::dof::SHIP_DOF_NAMES)
                .try_for_each(|(x, dof)| {
                    crate::error::finite(&format!("{name}.{dof}"), *x).map(|_| ())
                })
        };
        match self {
            ShipMotion::Free => Ok(()),
            ShipMotion::Harmonic {
                omega_rad_s,
                amplitude,
                phase_rad,
            } => {
                crate::error::positive("ship.forced.frequency", *omega_rad_s)?;
                all("ship.forced.amplitude", amplitude)?;
                all("ship.forced.phase", phase_rad)
            }
            ShipMotion::Sampled {
                displacement,
                velocity,
                acceleration,
            } => {
                all("ship.input.displacement", displacement)?;
                all("ship.input.velocity", velocity)?;
                all("ship.input.acceleration", acceleration)
            }
        }
    }
}

/// Excitation of one wave component: F(t) = Re(force e^{i w_e t}) (force includes a e^{i phi}).
#[derive(Debug, Clone, Copy, PartialEq)]
struct ExcitationComponent {
    /// Force per unit complex wave amplitude: F = Re(transfer a e^{i(w_e t + phi)}), the
    /// phasor of `WaveTime`.
    transfer: [Complex64; 4],
}

/// The sea at the RK4 stage times t, t + h/2, t + h of a sub-step: the first from the
/// sub-step before (or, at the start of a communication step, one sin/cos per component), the
/// others by rotation (`WaveField::rotate_wave_time`). Shared by the hull's excitation and
/// the foils.
#[derive(Debug, Clone, Default, PartialEq)]
struct StageWaves {
    /// The sub-step h of `half_step_rotations`.
    step_s: f64,
    half_step_rotations: Vec<Complex64>,
    stages: [WaveTime; 3],
    /// Whether the last stage is the exact sea at the end of a communication step.
    exact_end: bool,
}

impl StageWaves {
    /// Fills the stages of the sub-step from `t` by `h`: from the previous sub-step's end;
    /// the first of a communication step from the exact sea of the previous step's end
    /// (`finish`), or from an exact evaluation if that is not the sea at `t`.
    ///
    /// A free-running ship (`surge`: its offset from the nominal frame at `t` and its rate,
    /// u - U) meets the sea `dx` ahead (`WaveField::update_wave_time_shifted`): each stage is
    /// evaluated exactly at the offset extrapolated linearly over the sub-step (a phase error
    /// k du/dt h^2 / 8 at the middle stage, where the ship's surge acceleration bends it).
    fn prepare(
        &mut self,
        waves: &WaveField,
        (t, h): (f64, f64),
        first: bool,
        surge: Option<(f64, f64)>,
    ) {
        if let Some((dx, rate)) = surge {
            for (stage, tau) in self.stages.iter_mut().zip([0.0, 0.5 * h, h]) {
                waves.update_wave_time_shifted(t + tau, dx + rate * tau, stage);
            }
            self.exact_end = false;
            return;
        }
        if self.step_s != h {
            waves.rotations(0.5 * h, &mut self.half_step_rotations);
            self.step_s = h;
        }
        if first && !self.is_exact_at(waves, t) {
            waves.update_wave_time(t, &mut self.stages[0]);
        } else {
            self.stages.swap(0, 2);
            self.stages[0].relabel(t);
        }
        self.exact_end = false;
        let [start, middle, end] = &mut self.stages;
        waves.rotate_wave_time(start, &self.half_step_rotations, t + 0.5 * h, middle);
        waves.rotate_wave_time(middle, &self.half_step_rotations, t + h, end);
    }

    /// The sea at the end `t_end` of a communication step, evaluated exactly: the sea of the
    /// outputs and of the next step's start, the same however the ship got to `t_end`.
    /// `dx_m`: a free-running ship's offset from the nominal frame (0 at the nominal speed).
    fn finish(&mut self, waves: &WaveField, t_end: f64, dx_m: f64) {
        waves.update_wave_time_shifted(t_end, dx_m, &mut self.stages[2]);
        self.exact_end = true;
    }

    /// The exact sea at `t` if the last stage holds it (`finish`).
    fn exact_at(&self, waves: &WaveField, t: f64) -> Option<&WaveTime> {
        self.is_exact_at(waves, t).then_some(&self.stages[2])
    }

    /// Whether the last stage holds the exact sea at `t` (`finish`).
    fn is_exact_at(&self, waves: &WaveField, t: f64) -> bool {
        let end = &self.stages[2];
        self.exact_end
            && end.time_s().to_bits() == t.to_bits()
            && end.phasors().len() == waves.components().len()
    }
}

/// The hull's wave excitation (N, N m) for the sea of `wt`.
fn excitation_of(excitation: &[ExcitationComponent], wt: &WaveTime) -> [f64; 4] {
    let mut f = [0.0; 4];
    for (c, p) in excitation.iter().zip(wt.phasors()) {
        for (fi, x) in f.iter_mut().zip(c.transfer.iter()) {
            *fi += x.re * p.re - x.im * p.im;
        }
    }
    f.map(|v| v * wt.ramp())
}

/// The linear, time-invariant part of the equations of motion, shared by both radiation
/// methods (4x4, state order of `SHIP_DOFS`).
#[derive(Debug, Clone, PartialEq)]
struct LinearTerms {
    inverse_mass: Matrix4<f64>,
    damping: Matrix4<f64>,
    stiffness: Matrix4<f64>,
}

/// The time-domain ship.
#[derive(Debug, Clone)]
pub struct Ship {
    linear: LinearTerms,
    /// Critical roll damping of the definition, for `set_roll_damping_ratio`.
    roll_critical_damping: f64,
    /// The state-space radiation memory (None with the convolution reference).
    memory_states: Option<ForwardSpeedStateSpace>,
    excitation: Vec<ExcitationComponent>,
    waves: WaveField,
    options: TimeDomainOptions,
    convolution: Option<ForwardSpeedConvolution>,
    /// [x (4), xd (4), memory states...]
    state: Vec<f64>,
    time_s: f64,
    external_force: [f64; 4],
    rk4: Rk4,
    /// Foils attached to the hull (None: the bare ship, exactly as before).
    coupling: Option<FoilCoupling>,
    /// Start of the foils' running means (s).
    average_start_s: f64,
    /// Pitch commands of the foils (rad, relative to the hull), one per foil, and as the last
    /// `advance` held them.
    pitch_commands: Vec<f64>,
    held_commands: Vec<HeldCommand>,
    /// The worst unconverged foil coupling since the last `take_coupling_residual`.
    unconverged: Option<CouplingResidual>,
    /// How the dofs move, and the time a sampled motion was set at.
    motion: (ShipMotion, f64),
    /// The sea at the stage times of the current sub-step (buffers kept between steps).
    stage_waves: StageWaves,
    /// The foils' wave kinematics at those times, and the coupling's storage (kept between
    /// steps: a step allocates nothing once one has run).
    stage_kinematics: StageKinematics,
    scratch: CouplingScratch,
    /// A free-running ship's surge (None: the speed is prescribed, `ship.speed`).
    surge: Option<SurgeDynamics>,
    surge_forces: SurgeForces,
    /// The distance run when the running means started (m).
    average_start_distance_m: f64,
    /// The added resistance of the ship's own heave and pitch (`with_added_resistance_of_motions`).
    added_resistance_of_motions: Option<RunningAddedResistance>,
}

fn restrict4(m: &Matrix6<f64>) -> Matrix4<f64> {
    Matrix4::from_fn(|i, j| m[(SHIP_DOFS[i], SHIP_DOFS[j])])
}

/// The convolution reference of `def`'s tabulated damping B0(w) on the ship's dofs, sampled
/// every `dt` over `memory_s`.
fn convolution_reference(
    def: &ShipDefinition,
    memory_s: f64,
    dt: f64,
) -> Result<ForwardSpeedConvolution> {
    let db = &def.database;
    let damping: Vec<DMatrix<f64>> = db
        .damping
        .iter()
        .map(|m| DMatrix::from_fn(4, 4, |i, j| m[(SHIP_DOFS[i], SHIP_DOFS[j])]))
        .collect();
    ForwardSpeedConvolution::from_damping(
        &db.omega,
        &damping,
        (def.speed_m_s, HEAVE4, PITCH4),
        dt,
        memory_s,
    )
}

/// (t0, mu(t0), d mu/dt) of the convolution reference, for linear extrapolation over the
/// coming step.
fn extrapolation(convolution: &ForwardSpeedConvolution) -> (f64, [f64; 4], [f64; 4]) {
    let (mut mu, mut rate) = ([0.0; 4], [0.0; 4]);
    let t0 = convolution.extrapolation_into(&mut mu, &mut rate);
    (t0, mu, rate)
}

impl Ship {
    pub fn new(
        def: &ShipDefinition,
        radiation: &RadiationModel,
        waves: WaveField,
        options: TimeDomainOptions,
    ) -> Result<Self> {
        Self::with_foils(def, radiation, waves, options, Vec::new())
    }

    /// The ship with `foils` attached (two-way coupling, see `ShipFoil`); with no foils this
    /// is `Ship::new`.
    pub fn with_foils(
        def: &ShipDefinition,
        radiation: &RadiationModel,
        waves: WaveField,
        options: TimeDomainOptions,
        foils: Vec<ShipFoil>,
    ) -> Result<Self> {
        crate::error::non_negative("solver.step", options.solver_step_s)?;
        if options.solver_step_s == 0.0 {
            return Self::with_automatic_step(def, radiation, waves, options, foils);
        }
        if options.max_coupling_iterations == 0 {
            return Err(crate::error::invalid(
                "solver.maxCouplingIterations",
                0.0,
                "must be >= 1",
            ));
        }
        if radiation.dofs != SHIP_DOFS {
            return Err(ModelError::InvalidInput {
                name: "radiation model".into(),
                reason: format!(
                    "fitted for dofs {:?}, the ship needs {:?}",
                    radiation.dofs, SHIP_DOFS
                ),
            });
        }
        let u = def.speed_m_s;
        let a_inf = Matrix4::from_fn(|i, j| radiation.added_mass_infinite[(i, j)]);
        let mass = restrict4(&def.mass_matrix) + a_inf;
        let inverse_mass =
            free_block_inverse(&mass, options.held_dofs).ok_or_else(|| ModelError::Numerical {
                what: "ship mass matrix".into(),
                reason: "M + A_inf is singular".into(),
            })?;
        // Constant speed terms: B += U (A_inf L - L^T A_inf); C -= U^2 L^T A_inf L.
        let mut damping = restrict4(&def.viscous_damping);
        let mut stiffness = restrict4(&def.database.hydrostatics);
        for k in 0..4 {
            damping[(k, PITCH4)] += u * a_inf[(k, HEAVE4)];
            damping[(PITCH4, k)] -= u * a_inf[(HEAVE4, k)];
        }
        stiffness[(PITCH4, PITCH4)] -= u * u * a_inf[(HEAVE4, HEAVE4)];

        let excitation = waves
            .components()
            .iter()
            .map(|wc| {
                let x6 = def.database.excitation_at(wc.omega_rad_s, wc.heading_rad);
                ExcitationComponent {
                    transfer: [0, 1, 2, 3].map(|i| x6[SHIP_DOFS[i]]),
                }
            })
            .collect();
        let (memory_states, convolution) = match options.radiation {
            RadiationMethod::StateSpace => (
                Some(ForwardSpeedStateSpace::new(radiation, u, HEAVE4, PITCH4)?),
                None,
            ),
            RadiationMethod::Convolution { memory_s } => (
                None,
                Some(convolution_reference(def, memory_s, options.solver_step_s)?),
            ),
        };
        let offset = 8 + memory_states
            .as_ref()
            .map_or(0, ForwardSpeedStateSpace::n_states);
        let coupling = if foils.is_empty() {
            None
        } else {
            Some(FoilCoupling::new(
                def, &mass, foils, offset, &waves, &options,
            )?)
        };
        let mut state = vec![0.0; offset];
        if let Some(c) = &coupling {
            state.resize(c.end, 0.0);
            c.reset_states(&mut state);
        }
        let n_state = state.len();
        let n_foils = coupling.as_ref().map_or(0, FoilCoupling::foil_count);
        Ok(Self {
            roll_critical_damping: def.roll_critical_damping,
            linear: LinearTerms {
                inverse_mass,
                damping,
                stiffness,
            },
            memory_states,
            excitation,
            waves,
            options,
            convolution,
            state,
            time_s: 0.0,
            external_force: [0.0; 4],
            rk4: Rk4::new(n_state),
            pitch_commands: vec![0.0; n_foils],
            held_commands: vec![HeldCommand::default(); n_foils],
            coupling,
            average_start_s: 0.0,
            unconverged: None,
            motion: (ShipMotion::Free, 0.0),
            stage_waves: StageWaves::default(),
            stage_kinematics: StageKinematics::default(),
            scratch: CouplingScratch::default(),
            surge: None,
            surge_forces: SurgeForces::default(),
            average_start_distance_m: 0.0,
            added_resistance_of_motions: None,
        })
    }

    /// This ship estimating its mean added resistance from its own heave and pitch as it
    /// runs (`added_resistance::RunningAddedResistance`, for its sea's components): the
    /// foils' effect on the motions included. Its integrals follow every other state.
    pub fn with_added_resistance_of_motions(
        mut self,
        mut estimator: RunningAddedResistance,
    ) -> Self {
        let offset = self.state.len();
        estimator.set_offset(offset);
        self.state.resize(offset + estimator.n_states(), 0.0);
        self.rk4 = Rk4::new(self.state.len());
        self.added_resistance_of_motions = Some(estimator);
        self
    }

    /// The running mean added resistance (N) of the ship's own motions since t = 0 (None
    /// without `with_added_resistance_of_motions`).
    pub fn added_resistance_of_motions_n(&self) -> Option<f64> {
        self.added_resistance_of_motions
            .as_ref()
            .map(|e| e.mean_n(&self.state))
    }

    /// This ship free-running in surge (`surge` module): its speed starts at
    /// `surge.initial_speed_m_s` and follows (m + a11) du/dt = propulsion + foils' thrust +
    /// external - resistance - added resistance (`set_surge_forces`). The surge states follow
    /// every other state. Errors for a ship that has run or moves prescribed.
    pub fn free_running(mut self, def: &ShipDefinition, surge: Surge) -> Result<Self> {
        if self.time_s != 0.0 || self.surge.is_some() || self.motion.0 != ShipMotion::Free {
            return Err(ModelError::InvalidInput {
                name: "ship.speedMode".into(),
                reason: "free running needs a free ship (ship.motion = 0) at t = 0".into(),
            });
        }
        let offset = self.state.len();
        let initial = surge.initial_speed_m_s;
        let dynamics = SurgeDynamics::new(def, surge, offset)?;
        self.state.resize(offset + SURGE_STATES, 0.0);
        dynamics.initial_states(initial, &mut self.state);
        self.rk4 = Rk4::new(self.state.len());
        self.surge = Some(dynamics);
        Ok(self)
    }
}

/// The right-hand side of the equations of motion at one instant, borrowed from a `Ship`.
struct Dynamics<'a> {
    linear: &'a LinearTerms,
    memory_states: Option<&'a ForwardSpeedStateSpace>,
    excitation: &'a [ExcitationComponent],
    waves: &'a WaveField,
    external_force: [f64; 4],
    /// Convolution method: memory force mu(t) = mu0 + (t - t0) mu_rate over the step.
    memory_extrapolation: Option<(f64, [f64; 4], [f64; 4])>,
    /// Excitation precomputed at the RK4 stage times (t, t + h/2, t + h) of the step.
    excitation_at_stages: Option<[(f64, [f64; 4]); 3]>,
    coupling: Option<&'a FoilCoupling>,
    /// The foils' pitch commands (rad), one per foil, and as the interval holds them.
    pitch_commands: &'a [f64],
    held_commands: &'a [HeldCommand],
    /// Foil wave kinematics precomputed at the RK4 stage times of the step.
    foil_kinematics: &'a [(f64, FoilKinematics)],
    /// The exact sea at the ship's time after a step (`Ship::sea_now`), for an evaluation
    /// outside a step at that time (the outputs); None in a step, or before the first.
    sea_now: Option<&'a WaveTime>,
    /// The prescribed motion and the time of its sample (free: `ShipMotion::Free`).
    motion: (ShipMotion, f64),
    /// The foil coupling's working storage and last solution.
    scratch: &'a std::cell::RefCell<CouplingScratch>,
    /// Whether the coupling's fixed point starts from its last solution (else from rest).
    warm_starts: bool,
    /// How close to its fixed point the foil coupling stops (relative acceleration).
    coupling_tolerance: f64,
    /// A free-running ship's surge and the host's surge forces.
    surge: Option<&'a SurgeDynamics>,
    surge_forces: SurgeForces,
    /// The added resistance of the motions, and the sea at the step's stage times (empty
    /// outside a step).
    added_resistance: Option<&'a RunningAddedResistance>,
    stage_seas: &'a [WaveTime],
}

impl Dynamics<'_> {
    /// How far a free-running ship is ahead of the frame moving at the nominal speed (m; 0 at
    /// the prescribed speed): the shift of the sea it meets.
    fn sea_offset_m(&self, t: f64, y: &[f64]) -> f64 {
        self.surge.map_or(0.0, |s| s.offset_from_frame_m(t, y))
    }

    /// `f` of the sea at (t, y): a stage's of the step, the ship's exact sea now, or evaluated
    /// (at a free-running ship's position).
    fn with_sea<R>(&self, t: f64, y: &[f64], f: impl FnOnce(&WaveTime) -> R) -> R {
        let known = self
            .stage_seas
            .iter()
            .find(|wt| wt.time_s() == t)
            .or_else(|| self.sea_now.filter(|wt| wt.time_s() == t));
        match known {
            Some(wt) => f(wt),
            None => {
                let mut wt = WaveTime::default();
                self.waves
                    .update_wave_time_shifted(t, self.sea_offset_m(t, y), &mut wt);
                f(&wt)
            }
        }
    }

    /// The prescribed displacement, velocity and acceleration at `t` (None when free).
    fn prescribed(&self, t: f64) -> Option<[[f64; 4]; 3]> {
        self.motion.0.at(t, self.motion.1)
    }

    fn excitation_force(&self, t: f64, y: &[f64]) -> [f64; 4] {
        if let Some(stages) = &self.excitation_at_stages {
            if let Some((_, f)) = stages.iter().find(|(ts, _)| *ts == t) {
                return *f;
            }
        }
        self.with_sea(t, y, |wt| excitation_of(self.excitation, wt))
    }

    fn memory_force(&self, t: f64, y: &[f64]) -> [f64; 4] {
        if let Some((t0, mu0, rate)) = self.memory_extrapolation {
            return [0, 1, 2, 3].map(|i| mu0[i] + (t - t0) * rate[i]);
        }
        let mut mu = [0.0; 4];
        if let Some(m) = self.memory_states {
            m.memory_force_into(&y[8..8 + m.n_states()], &y[..4], &mut mu);
        }
        mu
    }

    /// Right-hand side of the rigid-body equation without the foils: F_exc + F_ext - mu -
    /// B xd - C x.
    fn hull_force(&self, t: f64, y: &[f64]) -> Vector4<f64> {
        let fe = self.excitation_force(t, y);
        let mu = self.memory_force(t, y);
        let l = self.linear;
        let mut rhs = Vector4::zeros();
        for i in 0..4 {
            let mut r = fe[i] + self.external_force[i] - mu[i];
            for j in 0..4 {
                r -= l.damping[(i, j)] * y[4 + j] + l.stiffness[(i, j)] * y[j];
            }
            rhs[i] = r;
        }
        rhs
    }

    /// Accelerations at (t, y) with the foils (`FoilCoupling::solve`): the hull's force, or
    /// the prescribed accelerations, and the step's pitch commands and stage kinematics.
    fn coupled(&self, c: &FoilCoupling, t: f64, y: &[f64]) -> Option<[f64; 4]> {
        let prescribed_acceleration = self.prescribed(t).map(|[_, _, a]| a);
        let hull_force = if prescribed_acceleration.is_some() {
            Vector4::zeros()
        } else {
            self.hull_force(t, y)
        };
        let context = CouplingContext {
            hull_force,
            prescribed_acceleration,
            pitch_commands: self.pitch_commands,
            held_commands: self.held_commands,
            warm_starts: self.warm_starts,
            tolerance: self.coupling_tolerance,
            stage_kinematics: self.foil_kinematics,
            waves: self.waves,
            sea_now: self.sea_now,
            forward_speed_m_s: self.surge.map(|s| s.speed(y)),
            sea_offset_m: self.sea_offset_m(t, y),
        };
        c.solve(context, t, y, &mut self.scratch.borrow_mut())
    }

    /// Accelerations from positions, velocities and memory (the rigid-body equation), or the
    /// prescribed motion's.
    fn acceleration(&self, t: f64, y: &[f64]) -> [f64; 4] {
        if let Some([_, _, a]) = self.prescribed(t) {
            return a;
        }
        if let Some(c) = self.coupling {
            return self.coupled(c, t, y).unwrap_or([f64::NAN; 4]);
        }
        let acc = self.linear.inverse_mass * self.hull_force(t, y);
        [acc[0], acc[1], acc[2], acc[3]]
    }
}

impl OdeSystem for Dynamics<'_> {
    fn dimension(&self) -> usize {
        let ship = match self.coupling {
            Some(c) => c.end,
            None => {
                8 + self
                    .memory_states
                    .map_or(0, ForwardSpeedStateSpace::n_states)
            }
        };
        ship + self.surge.map_or(0, |_| SURGE_STATES)
            + self
                .added_resistance
                .map_or(0, RunningAddedResistance::n_states)
    }

    fn derivative(&self, t: f64, y: &[f64], dydt: &mut [f64]) {
        // A prescribed motion replaces the rigid-body states at every stage.
        let moved;
        let y = match self.prescribed(t) {
            Some([x, v, _]) => {
                let mut m = y.to_vec();
                m[..4].copy_from_slice(&x);
                m[4..8].copy_from_slice(&v);
                moved = m;
                &moved[..]
            }
            None => y,
        };
        dydt[..4].copy_from_slice(&y[4..8]);
        let mut foil_thrust_n = 0.0;
        if let Some(c) = self.coupling {
            let acceleration = self.coupled(c, t, y).unwrap_or([f64::NAN; 4]);
            dydt[4..8].copy_from_slice(&acceleration);
            let scratch = self.scratch.borrow();
            c.write_state_derivatives(&scratch, dydt);
            foil_thrust_n = FoilCoupling::total_thrust_n(&scratch);
        } else {
            dydt[4..8].copy_from_slice(&self.acceleration(t, y));
        }
        if let Some(s) = self.surge {
            let ramp = self.waves.ramp(t);
            s.write_derivatives(y, (foil_thrust_n, ramp), self.surge_forces, dydt);
        }
        if let Some(e) = self.added_resistance {
            let (heave, pitch) = (y[HEAVE4], y[PITCH4]);
            self.with_sea(t, y, |wt| e.write_derivatives(wt, heave, pitch, dydt));
        }
        if let Some(m) = self.memory_states {
            let states = 8..8 + m.n_states();
            m.derivative_into(&y[states.clone()], &y[..4], &mut dydt[states]);
        }
    }
}

impl Ship {
    /// The right-hand side now, with `scratch` for the foil coupling (from rest).
    fn dynamics<'a>(&'a self, scratch: &'a std::cell::RefCell<CouplingScratch>) -> Dynamics<'a> {
        Dynamics {
            linear: &self.linear,
            memory_states: self.memory_states.as_ref(),
            excitation: &self.excitation,
            waves: &self.waves,
            external_force: self.external_force,
            memory_extrapolation: self.convolution.as_ref().map(extrapolation),
            excitation_at_stages: None,
            coupling: self.coupling.as_ref(),
            pitch_commands: &self.pitch_commands,
            held_commands: &self.held_commands,
            foil_kinematics: &[],
            sea_now: self.sea_now(),
            motion: self.motion,
            scratch,
            warm_starts: false,
            coupling_tolerance: foils::ACCELERATION_TOLERANCE,
            surge: self.surge.as_ref(),
            surge_forces: self.surge_forces,
            added_resistance: self.added_resistance_of_motions.as_ref(),
            stage_seas: &[],
        }
    }

    /// The exact sea now, as the last step left it (None before the first step): the outputs'
    /// evaluations take it instead of evaluating the sea again.
    fn sea_now(&self) -> Option<&WaveTime> {
        self.stage_waves.exact_at(&self.waves, self.time_s)
    }

    /// Simulated time (s).
    pub fn time_s(&self) -> f64 {
        self.time_s
    }

    /// Sway (m), heave (m), roll (rad), pitch (rad) at G.
    pub fn displacement(&self) -> [f64; 4] {
        [self.state[0], self.state[1], self.state[2], self.state[3]]
    }

    pub fn velocity(&self) -> [f64; 4] {
        [self.state[4], self.state[5], self.state[6], self.state[7]]
    }

    pub fn acceleration(&self) -> [f64; 4] {
        let scratch = Default::default();
        self.dynamics(&scratch)
            .acceleration(self.time_s, &self.state)
    }

    /// Wave excitation force (N, N m) on the four dofs now.
    pub fn excitation_force(&self) -> [f64; 4] {
        self.dynamics(&Default::default())
            .excitation_force(self.time_s, &self.state)
    }

    /// Radiation memory force (N, N m) now.
    pub fn memory_force(&self) -> [f64; 4] {
        self.dynamics(&Default::default())
            .memory_force(self.time_s, &self.state)
    }

    /// Wave elevation (m) at the ship-frame point (x, y) now.
    pub fn wave_elevation(&self, x_m: f64, y_m: f64) -> f64 {
        let dx = self.sea_offset_m();
        self.waves.elevation(x_m + dx, y_m, self.time_s)
    }

    /// How far a free-running ship is ahead of the frame moving at the nominal speed now (m;
    /// 0 at the prescribed speed).
    fn sea_offset_m(&self) -> f64 {
        self.surge
            .as_ref()
            .map_or(0.0, |s| s.offset_from_frame_m(self.time_s, &self.state))
    }

    /// The incident wave elevation (m) at `probe` (from `WaveField::probe`) now: with the
    /// sea of the end of the last step, without a sin/cos.
    pub fn probe_elevation(&self, probe: &crate::waves::WaveProbe) -> f64 {
        if self.stage_waves.is_exact_at(&self.waves, self.time_s) {
            self.waves
                .probe_elevation(probe, &self.stage_waves.stages[2])
        } else {
            let mut wt = WaveTime::default();
            self.waves
                .update_wave_time_shifted(self.time_s, self.sea_offset_m(), &mut wt);
            self.waves.probe_elevation(probe, &wt)
        }
    }

    pub fn waves(&self) -> &WaveField {
        &self.waves
    }

    /// Sets how the ship moves from now on (issue 8's forced-motion rig); a `Sampled` motion
    /// is taken as sampled now and must be set again before each `advance`. The rigid-body
    /// states jump to the motion at once. Errors name the parameter (NaN, infinite, omega <= 0).
    pub fn set_motion(&mut self, motion: ShipMotion) -> Result<()> {
        motion.validate()?;
        if self.surge.is_some() && motion != ShipMotion::Free {
            return Err(ModelError::InvalidInput {
                name: "ship.motion".into(),
                reason: "a free-running ship (ship.speedMode = 1) moves free".into(),
            });
        }
        self.motion = (motion, self.time_s);
        if let Some([x, v, _]) = motion.at(self.time_s, self.time_s) {
            self.state[..4].copy_from_slice(&x);
            self.state[4..8].copy_from_slice(&v);
        }
        Ok(())
    }

    /// How the ship moves.
    pub fn motion(&self) -> ShipMotion {
        self.motion.0
    }

    /// External force and moments (N, N m) on sway, heave, roll, pitch, held until changed.
    pub fn set_external_force(&mut self, force: [f64; 4]) -> Result<()> {
        for (f, name) in force.iter().zip([
            "ship.externalForce.sway",
            "ship.externalForce.heave",
            "ship.externalMoment.roll",
            "ship.externalMoment.pitch",
        ]) {
            crate::error::finite(name, *f)?;
        }
        self.external_force = force;
        Ok(())
    }

    /// Holds the ship at `displacement` with zero velocity (for free decay): the memory
    /// states are set to the equilibrium of a displacement held since forever.
    pub fn set_displacement(&mut self, displacement: [f64; 4]) -> Result<()> {
        for (d, name) in displacement.iter().zip(crate::dof::SHIP_DOF_NAMES) {
            crate::error::finite(name, *d)?;
        }
        self.state.iter_mut().for_each(|v| *v = 0.0);
        self.state[..4].copy_from_slice(&displacement);
        if let Some(m) = &self.memory_states {
            m.hold_into(&displacement, &mut self.state[8..8 + m.n_states()])?;
        }
        if let Some(conv) = self.convolution.as_mut() {
            conv.hold(&displacement);
        }
        if let Some(c) = &self.coupling {
            c.reset_states(&mut self.state);
        }
        Ok(())
    }

    /// Advances by `interval_s` (> 0) in equal RK4 sub-steps no longer than the solver step.
    pub fn advance(&mut self, interval_s: f64) -> Result<()> {
        crate::error::positive("communication step", interval_s)?;
        let n = substep_count(interval_s, self.options.solver_step_s);
        let h = interval_s / n as f64;
        if let Some(conv) = &self.convolution {
            conv.check_step(h)?;
        }
        let t_start = self.time_s;
        self.hold_pitch_commands(interval_s);
        // The foil coupling's fixed point starts from the previous stage's solution, and each
        // step's first one from rest: a step depends only on the state, so that a restored
        // FMU state continues bit for bit. The storage is the ship's, kept between steps.
        let scratch = std::cell::RefCell::new(std::mem::take(&mut self.scratch));
        scratch.borrow_mut().forget_warm_start();
        for k in 0..n {
            let t = t_start + k as f64 * h;
            let surge = self.surge.as_ref().map(|s| {
                let u = s.speed(&self.state);
                (
                    s.offset_from_frame_m(t, &self.state),
                    u - self.waves.speed_m_s(),
                )
            });
            self.stage_waves.prepare(&self.waves, (t, h), k == 0, surge);
            let stages = &self.stage_waves.stages;
            if let Some(c) = &self.coupling {
                self.stage_kinematics.fill(c, &self.waves, stages);
            }
            let dynamics = Dynamics {
                linear: &self.linear,
                memory_states: self.memory_states.as_ref(),
                excitation: &self.excitation,
                waves: &self.waves,
                external_force: self.external_force,
                memory_extrapolation: self.convolution.as_ref().map(extrapolation),
                excitation_at_stages: Some(
                    stages
                        .each_ref()
                        .map(|wt| (wt.time_s(), excitation_of(&self.excitation, wt))),
                ),
                coupling: self.coupling.as_ref(),
                pitch_commands: &self.pitch_commands,
                held_commands: &self.held_commands,
                foil_kinematics: if self.coupling.is_some() {
                    &self.stage_kinematics.stages
                } else {
                    &[]
                },
                sea_now: None,
                motion: self.motion,
                scratch: &scratch,
                warm_starts: true,
                coupling_tolerance: foils::ACCELERATION_TOLERANCE,
                surge: self.surge.as_ref(),
                surge_forces: self.surge_forces,
                added_resistance: self.added_resistance_of_motions.as_ref(),
                stage_seas: stages,
            };
            self.rk4.step(&dynamics, t, &mut self.state, h);
            if let Some(r) = scratch.borrow_mut().take_residual() {
                self.unconverged = Some(r.worse(self.unconverged));
            }
            // The last sub-step lands exactly on the end of the interval.
            self.time_s = if k + 1 == n {
                t_start + interval_s
            } else {
                t + h
            };
            if let Some([x, v, _]) = self.motion.0.at(self.time_s, self.motion.1) {
                self.state[..4].copy_from_slice(&x);
                self.state[4..8].copy_from_slice(&v);
            }
            if let Some(conv) = self.convolution.as_mut() {
                conv.push(self.time_s, &self.state[..4], &self.state[4..8]);
            }
        }
        self.scratch = scratch.into_inner();
        // The sea now, for the outputs and the next step.
        let dx = self.sea_offset_m();
        self.stage_waves.finish(&self.waves, self.time_s, dx);
        self.check_step()
    }

    /// Whether the step just taken left a finite state (and a free-running ship's speed
    /// within its resistance's range).
    fn check_step(&self) -> Result<()> {
        if let Some(s) = &self.surge {
            s.check_speed(&self.state, self.time_s)?;
        }
        if self.state.iter().any(|v| !v.is_finite()) {
            return Err(ModelError::Numerical {
                what: "time integration".into(),
                reason: format!("non-finite state at t = {} s", self.time_s),
            });
        }
        Ok(())
    }
}

// ---------------------------------------------------------------------------------------------
// Foil outputs, loads and commands (issues 4 and 8)
// ---------------------------------------------------------------------------------------------

impl Ship {
    /// Number of attached foils.
    pub fn foil_count(&self) -> usize {
        self.coupling.as_ref().map_or(0, FoilCoupling::foil_count)
    }

    /// Outputs of every attached foil now (empty for a bare ship).
    pub fn foil_outputs(&self) -> Result<Vec<ShipFoilOutput>> {
        Ok(self.outputs()?.foils)
    }

    /// The accelerations and every foil's outputs now, from one coupled evaluation.
    pub fn outputs(&self) -> Result<ShipOutputs> {
        let Some(c) = &self.coupling else {
            return Ok(ShipOutputs {
                acceleration: self.acceleration(),
                foils: Vec::new(),
                surge: self.surge_outputs(0.0),
            });
        };
        // From the last stage's solution of the step, or from rest before a step has run
        // (as after restoring a state): the two agree within the coupling's tolerance.
        let scratch = std::cell::RefCell::new(CouplingScratch::warm_from(&self.scratch));
        let dynamics = Dynamics {
            warm_starts: true,
            ..self.dynamics(&scratch)
        };
        let acceleration = dynamics.coupled(c, self.time_s, &self.state);
        let scratch = scratch.into_inner();
        let Some(acceleration) = acceleration else {
            return Err(ModelError::Numerical {
                what: "foil forces".into(),
                reason: format!("foil evaluation failed at t = {} s", self.time_s),
            });
        };
        let foils = c.outputs(&scratch, &self.state, self.time_s - self.average_start_s);
        Ok(ShipOutputs {
            acceleration,
            foils,
            surge: self.surge_outputs(FoilCoupling::total_thrust_n(&scratch)),
        })
    }

    /// The foils' total load on the ship at G from `outputs` (`foil_outputs`): forces surge
    /// (the thrust), sway, heave (N) and moments roll, pitch, yaw (N m), in the ship's sign
    /// conventions. With a prescribed motion this is the force element a host applies to its
    /// own vessel model.
    pub fn foil_loads_at_g(outputs: &[ShipFoilOutput]) -> [f64; 6] {
        let mut q = [0.0; 6];
        for o in outputs {
            let g = o.generalized_force;
            for (total, v) in
                q.iter_mut()
                    .zip([o.thrust_n, g[0], g[1], g[2], g[3], o.yaw_moment_nm])
            {
                *total += v;
            }
        }
        q
    }

    /// The foils' added-mass matrix at rest, -dQ/dxdd (sway, heave, roll, pitch; kg, kg m,
    /// kg m^2): the part of the foil loads that is proportional to the ship's accelerations,
    /// which a host can move to its left-hand side. Zero for a bare ship.
    pub fn foil_added_mass(&self) -> Matrix4<f64> {
        self.coupling
            .as_ref()
            .map_or_else(Matrix4::zeros, FoilCoupling::added_mass)
    }

    /// Sets the pitch command (rad, relative to the hull) of foil `index` (0-based among the
    /// ship's foils), used by `FoilPitch::Command` foils from the next `advance`.
    pub fn set_pitch_command(&mut self, index: usize, angle_rad: f64) -> Result<()> {
        let count = self.foil_count();
        if index >= count {
            return Err(ModelError::InvalidInput {
                name: "foil.pitchCommand".into(),
                reason: format!("foil index {index} with {count} foils"),
            });
        }
        // The name is formatted only for the error (a step passes every command on).
        if !(angle_rad.abs() <= MAX_FOIL_PITCH_RAD) {
            crate::error::in_range(
                &format!("foil[{}].pitchCommand", index + 1),
                angle_rad,
                -MAX_FOIL_PITCH_RAD,
                MAX_FOIL_PITCH_RAD,
            )?;
        }
        self.pitch_commands[index] = angle_rad;
        Ok(())
    }

    /// The pitch commands of the foils (rad), in foil order.
    pub fn pitch_commands(&self) -> &[f64] {
        &self.pitch_commands
    }

    /// The commands as the last `advance` held them (in foil order; zero before the first):
    /// the next interval's command rate is the jump from them. With `state`, what a restored
    /// ship needs.
    pub fn held_pitch_commands(&self) -> &[HeldCommand] {
        &self.held_commands
    }

    /// Restores `held_pitch_commands` (with `set_state`).
    pub fn set_held_pitch_commands(&mut self, held: &[HeldCommand]) -> Result<()> {
        if held.len() != self.held_commands.len() {
            return Err(ModelError::InvalidInput {
                name: "held pitch commands".into(),
                reason: format!(
                    "{} values, this ship has {} foils",
                    held.len(),
                    self.held_commands.len()
                ),
            });
        }
        for (i, h) in held.iter().enumerate() {
            let n = i + 1;
            let limit = MAX_FOIL_PITCH_RAD;
            crate::error::in_range(
                &format!("foil[{n}].heldPitchCommand"),
                h.angle_rad,
                -limit,
                limit,
            )?;
            crate::error::finite(&format!("foil[{n}].heldPitchCommandRate"), h.rate_rad_s)?;
        }
        self.held_commands.copy_from_slice(held);
        Ok(())
    }

    /// At the start of an interval: each command's rate over it is its jump from the held
    /// one spread over the interval (the actuator's impulse, `FoilPitch::Command`), and the
    /// command is held from now on.
    fn hold_pitch_commands(&mut self, interval_s: f64) {
        for (held, command) in self.held_commands.iter_mut().zip(&self.pitch_commands) {
            *held = HeldCommand {
                angle_rad: *command,
                rate_rad_s: (command - held.angle_rad) / interval_s,
            };
        }
    }

    /// The worst fixed point of the foil coupling that did not converge since the last call
    /// (None: every evaluation converged), and forgets it. The forces of such an evaluation
    /// belong to the last iterate; a host reports it (the FMU: fmi2Warning naming the foil).
    pub fn take_coupling_residual(&mut self) -> Option<CouplingResidual> {
        self.unconverged.take()
    }

    /// Restarts the foils' running means from now (e.g. after the start-up transient).
    pub fn reset_foil_averages(&mut self) {
        if let Some(c) = &self.coupling {
            c.reset_integrals(&mut self.state);
        }
        self.average_start_s = self.time_s;
        self.average_start_distance_m = self.distance_m();
    }

    /// The distance run since t = 0 (m): a free-running ship's, U t at the prescribed speed.
    pub fn distance_m(&self) -> f64 {
        match &self.surge {
            Some(s) => s.distance(&self.state),
            None => self.waves.speed_m_s() * self.time_s,
        }
    }

    /// The forward speed now (m/s): a free-running ship's, the nominal one otherwise.
    pub fn forward_speed_m_s(&self) -> f64 {
        match &self.surge {
            Some(s) => s.speed(&self.state),
            None => self.waves.speed_m_s(),
        }
    }

    /// The mean forward speed since the running means started (`reset_foil_averages`; the
    /// speed now before any time has passed; the nominal speed at the prescribed speed).
    pub fn mean_forward_speed_m_s(&self) -> f64 {
        let span = self.time_s - self.average_start_s;
        if self.surge.is_none() {
            self.waves.speed_m_s()
        } else if span > 0.0 {
            (self.distance_m() - self.average_start_distance_m) / span
        } else {
            self.forward_speed_m_s()
        }
    }

    /// Whether the ship runs free in surge (`free_running`).
    pub fn is_free_running(&self) -> bool {
        self.surge.is_some()
    }

    /// The propulsion thrust and external surge force (N) of a free-running ship, held until
    /// changed; a ship at the prescribed speed ignores them.
    pub fn set_surge_forces(&mut self, forces: SurgeForces) -> Result<()> {
        crate::error::finite("ship.propulsionThrust", forces.propulsion_thrust_n)?;
        crate::error::finite("ship.externalForce.surge", forces.external_n)?;
        self.surge_forces = forces;
        Ok(())
    }

    /// A free-running ship's steady speed without the foils' thrust (m/s): where its
    /// calm-water and mean added resistance balance the propulsion thrust and the external
    /// force now (None at the prescribed speed or beyond the resistance's range).
    pub fn steady_speed_without_foils_m_s(&self) -> Option<f64> {
        let f = self.surge_forces;
        self.surge
            .as_ref()?
            .steady_speed_m_s(f.propulsion_thrust_n + f.external_n)
    }

    /// A free-running ship's surge now for the foils' thrust `foil_thrust_n` (None at the
    /// prescribed speed).
    fn surge_outputs(&self, foil_thrust_n: f64) -> Option<SurgeOutputs> {
        let ramp = self.waves.ramp(self.time_s);
        self.surge
            .as_ref()
            .map(|s| s.outputs(&self.state, (foil_thrust_n, ramp), self.surge_forces))
    }
}

// ---------------------------------------------------------------------------------------------
// State access for FMU state snapshots and serialisation (issue 3)
// ---------------------------------------------------------------------------------------------

/// The automatic RK4 step takes |lambda| h <= `OSCILLATORY_STEP` for the oscillatory linear
/// modes (|Im| >= |Re|) and for the sea's encounter frequency (`wave_band_frequency`): RK4's
/// phase error, (w h)^4 / 120 per radian, is then below 7e-5.
const OSCILLATORY_STEP: f64 = 0.3;
/// ... and |lambda| h <= `DAMPED_STEP` for the damped ones (the foils' lag, the fast radiation
/// poles): the local error of such a transient, (|lambda| h)^5 / 120 per step, is below 1 % of
/// a transient that decays by a factor e in that step, well inside RK4's stability limit 2.78.
const DAMPED_STEP: f64 = 1.0;
/// The automatic step's bound: the largest explicit `solver.step`, as the nonlinear events
/// (stall, emergence) are not in the linear modes.
const LARGEST_AUTOMATIC_STEP_S: f64 = 0.1;
/// The smallest explicit `solver.step`; also the step of the automatic step's probe ship,
/// which is never advanced.
pub(crate) const SMALLEST_STEP_S: f64 = 1e-4;

/// The sea's encounter frequency (rad/s) for RK4's error: the amplitude-weighted fourth-power
/// mean of |w_e|, (sum a |w_e|^4 / sum a)^(1/4). RK4's phase error per radian being
/// (w h)^4 / 120, this frequency times h bounds the amplitude-weighted mean error of the
/// components as one frequency's (a regular wave: its own |w_e|); an irregular sea's faint
/// high-frequency tail does not set the step alone.
fn wave_band_frequency(sea: &[WaveComponent]) -> f64 {
    let (moment, weight) = sea.iter().fold((0.0, 0.0), |(m, w), c| {
        (
            m + c.amplitude_m * c.omega_encounter_rad_s.powi(4),
            w + c.amplitude_m,
        )
    });
    if weight > 0.0 {
        (moment / weight).powf(0.25)
    } else {
        0.0
    }
}

/// The automatic step (s) for a state Jacobian, a sea and the spring foils' largest pitch
/// frequency out of the water (rad/s), taken as an oscillatory mode (notes on the constants
/// above). If the eigenvalues cannot be found, the Jacobian's largest absolute row sum, which
/// bounds them all (Gershgorin), is taken as an oscillatory mode's.
pub fn automatic_step_s(
    jacobian: DMatrix<f64>,
    sea: &[WaveComponent],
    dry_pitch_rad_s: f64,
) -> f64 {
    let bound = jacobian
        .row_iter()
        .map(|r| r.iter().map(|v| v.abs()).sum::<f64>())
        .fold(0.0, f64::max);
    let modes = eigenvalues(jacobian).unwrap_or_else(|_| vec![Complex64::new(0.0, bound)]);
    let mode_rate = modes
        .iter()
        .map(|l| {
            if l.im.abs() >= l.re.abs() {
                l.norm() / OSCILLATORY_STEP
            } else {
                l.norm() / DAMPED_STEP
            }
        })
        .fold(0.0, f64::max);
    let wave_rate = wave_band_frequency(sea) / OSCILLATORY_STEP;
    let rate = mode_rate
        .max(wave_rate)
        .max(dry_pitch_rad_s / OSCILLATORY_STEP);
    if rate > 0.0 {
        (1.0 / rate).clamp(SMALLEST_STEP_S, LARGEST_AUTOMATIC_STEP_S)
    } else {
        LARGEST_AUTOMATIC_STEP_S
    }
}

impl Ship {
    /// The integrator state [x (4), xd (4), memory states...]; with `time_s` and
    /// `external_force` it is everything that changes while a state-space ship runs.
    pub fn state(&self) -> &[f64] {
        &self.state
    }

    /// The eigenvalues of the time-domain model linearised about its current state and time
    /// (for the stability of a ship in calm water: built with a calm `WaveField`, at rest or
    /// trimmed by its foils' steady loads): the Jacobian of the state derivative (rigid body,
    /// radiation memory, and the foils' lag, pitch and integral states) by central
    /// differences of `LINEARISATION_STEP` in each state, exact for the linear hull. A mode with a positive real part grows without any
    /// wave: the model is not passive at this speed. The foils' running integrals are pure
    /// integrators (zero eigenvalues).
    pub fn linear_modes(&self) -> Result<Vec<Complex64>> {
        eigenvalues(self.jacobian()?)
    }

    /// The internal RK4 step (s): `solver.step` as given, or the automatic one.
    pub fn solver_step_s(&self) -> f64 {
        self.options.solver_step_s
    }

    /// A ship whose RK4 step comes from its dynamics (`automatic_step_s`): the linear modes
    /// of the same ship at rest in calm water, and the sea (`wave_band_frequency`).
    fn with_automatic_step(
        def: &ShipDefinition,
        radiation: &RadiationModel,
        waves: WaveField,
        options: TimeDomainOptions,
        foils: Vec<ShipFoil>,
    ) -> Result<Self> {
        let probe_options = TimeDomainOptions {
            solver_step_s: SMALLEST_STEP_S,
            radiation: RadiationMethod::StateSpace,
            ..options
        };
        let calm = WaveField::new(&SeaState::Calm, &def.water, def.speed_m_s, 0.0)?;
        let probe = Self::with_foils(def, radiation, calm, probe_options, foils.clone())?;
        let dry_pitch = probe
            .coupling
            .as_ref()
            .map_or(0.0, FoilCoupling::fastest_dry_pitch_frequency);
        let step = automatic_step_s(probe.jacobian()?, waves.components(), dry_pitch);
        let options = TimeDomainOptions {
            solver_step_s: step,
            ..options
        };
        Self::with_foils(def, radiation, waves, options, foils)
    }

    /// The Jacobian of the state derivative at the current state and time, by central
    /// differences of `LINEARISATION_STEP` (exact for the linear hull).
    fn jacobian(&self) -> Result<DMatrix<f64>> {
        let n = self.state.len();
        let scratch = Default::default();
        let dynamics = Dynamics {
            coupling_tolerance: foils::LINEARISATION_TOLERANCE,
            ..self.dynamics(&scratch)
        };
        let t = self.time_s;
        let d = LINEARISATION_STEP;
        let mut jacobian = DMatrix::zeros(n, n);
        let (mut plus, mut minus) = (vec![0.0; n], vec![0.0; n]);
        let mut y = self.state.clone();
        for j in 0..n {
            let y0 = y[j];
            y[j] = y0 + d;
            dynamics.derivative(t, &y, &mut plus);
            y[j] = y0 - d;
            dynamics.derivative(t, &y, &mut minus);
            y[j] = y0;
            for i in 0..n {
                jacobian[(i, j)] = (plus[i] - minus[i]) / (2.0 * d);
            }
        }
        if jacobian.iter().any(|v: &f64| !v.is_finite()) {
            return Err(ModelError::Numerical {
                what: "linear modes".into(),
                reason: "non-finite Jacobian".into(),
            });
        }
        Ok(jacobian)
    }

    /// Changes the viscous roll damping ratio from now on (B44_visc = zeta times the critical
    /// roll damping of the definition).
    pub fn set_roll_damping_ratio(&mut self, zeta: f64) -> Result<()> {
        crate::error::in_range("hull.rollDampingRatio", zeta, 0.0, 1.0)?;
        if self.options.held_dofs[ROLL4] {
            // A held roll has no equation to damp: the ratio is ignored.
            return Ok(());
        }
        if zeta > 0.0 && !(self.roll_critical_damping > 0.0) {
            return Err(crate::error::invalid(
                "hull.rollDampingRatio",
                zeta,
                "a damping ratio needs roll restoring (C44 > 0)",
            ));
        }
        self.linear.damping[(ROLL4, ROLL4)] = zeta * self.roll_critical_damping;
        Ok(())
    }

    /// External force and moments (N, N m) last set with `set_external_force`.
    pub fn external_force(&self) -> [f64; 4] {
        self.external_force
    }

    /// Restores a time and a state taken with `time_s()` and `state()` from a ship built from
    /// the same definition, radiation model, waves and options. State-space radiation only
    /// (the convolution reference keeps a history that is not part of the state).
    pub fn set_state(&mut self, time_s: f64, state: &[f64]) -> Result<()> {
        crate::error::finite("time", time_s)?;
        if self.convolution.is_some() {
            return Err(ModelError::InvalidInput {
                name: "ship state".into(),
                reason: "the convolution reference cannot be restored from a state vector".into(),
            });
        }
        if state.len() != self.state.len() {
            return Err(ModelError::InvalidInput {
                name: "ship state".into(),
                reason: format!(
                    "has {} values, this ship has {}",
                    state.len(),
                    self.state.len()
                ),
            });
        }
        if state.iter().any(|v| !v.is_finite()) {
            return Err(ModelError::InvalidInput {
                name: "ship state".into(),
                reason: "contains a non-finite value".into(),
            });
        }
        self.state.copy_from_slice(state);
        self.time_s = time_s;
        // A free-running ship's sea depends on its distance, which the state has just set.
        self.stage_waves.exact_end = false;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eigenvalues_deflate_integrators_and_find_modes_at_zero() {
        // An undamped oscillator (+-2i), a free drift (double 0: x' = v, v' = 0) and an
        // integrator of the oscillator's position (a zero column).
        let m = DMatrix::from_row_slice(
            5,
            5,
            &[
                0.0, 1.0, 0.0, 0.0, 0.0, //
                -4.0, 0.0, 0.0, 0.0, 0.0, //
                0.0, 0.0, 0.0, 1.0, 0.0, //
                0.0, 0.0, 0.0, 0.0, 0.0, //
                1.0, 0.0, 0.0, 0.0, 0.0,
            ],
        );
        let mut v = eigenvalues(m).unwrap();
        v.sort_by(|a, b| a.im.partial_cmp(&b.im).unwrap());
        assert_eq!(v.len(), 5);
        assert!((v[0] - Complex64::new(0.0, -2.0)).norm() < 1e-12);
        assert!((v[4] - Complex64::new(0.0, 2.0)).norm() < 1e-12);
        assert!(v[1..4].iter().all(|z| z.norm() < 1e-12), "{v:?}");
    }

    #[test]
    fn the_free_block_inverse_solves_the_free_dofs_and_holds_the_others() {
        let m = Matrix4::new(
            4.0, 0.0, 0.5, 0.0, //
            0.0, 3.0, 0.0, 0.7, //
            0.5, 0.0, 2.0, 0.0, //
            0.0, 0.7, 0.0, 5.0,
        );
        let held = [true, false, true, false];
        let inv = free_block_inverse(&m, held).unwrap();
        let rhs = Vector4::new(1.0, 2.0, 3.0, 4.0);
        let a = inv * rhs;
        assert_eq!((a[0], a[2]), (0.0, 0.0));
        // The heave-pitch block alone: [[3, 0.7], [0.7, 5]] a = (2, 4).
        let det = 3.0 * 5.0 - 0.7 * 0.7;
        assert!((a[1] - (5.0 * 2.0 - 0.7 * 4.0) / det).abs() < 1e-15);
        assert!((a[3] - (3.0 * 4.0 - 0.7 * 2.0) / det).abs() < 1e-15);
        assert_eq!(free_block_inverse(&m, [false; 4]), m.try_inverse());
    }
}
