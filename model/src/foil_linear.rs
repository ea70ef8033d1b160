//! Linearised flapping wings in the frequency domain (core seed, Belibassakis & Politis 2013,
//! sections 4-6): the horizontal wing driven by heave and pitch (eqs. 9-23) and the vertical
//! wing-keel driven by sway and roll (eqs. 24-35), coupled to the four-dof ship of
//! `frequency_domain`, with the linear mean thrust in regular waves and in a sea spectrum.
//!
//! # Model
//!
//! Each wing is cut into spanwise strips (midpoint rule). At strip s, with chord c(s) and width
//! ds, the normal displacement is h(s) = phi(s) . xi (xi = sway, heave, roll, pitch at G):
//! horizontal wing phi = (0, 1, y, -(x - xG)) (`dof::vertical_displacement`), vertical wing
//! phi = (1, 0, -(z - zG), 0) (`dof::transverse_displacement`, yaw neglected as in the seed).
//! The inflow angle is eps(s) = (v(s) - dh/dt)/U with v the wave orbital velocity normal to the
//! wing (seed eqs. 10, 25; W of eq. 24 linearised, n = (1, 0)). The active pitch rule sets the
//! wing pitch relative to the hull to delta = w eps(ref) (seed eqs. 13, 28), ref = the pivot
//! section of a horizontal wing (y = pivot y) and the midspan section of a vertical one. The
//! angle of attack is alpha(s) = g . xi + eps(s) - w eps(ref), with g = (0, 0, 0, -1) for the
//! horizontal wing (bow-down pitch lowers the nose, seed eq. 9) and g = 0 for the vertical one.
//! For the horizontal wing in head seas this is exactly seed eq. 13, alpha = -xi5 + (1 - w) eps
//! (`PitchReference::Hull`, the default). `PitchReference::Absolute` reads the rule as seed
//! eq. 3 (the wing's absolute angle, so the controller also cancels the ship's pitch):
//! alpha = (1 - w) eps, g = 0. With the hull reference and w > 0 the mean thrust turns negative
//! in waves much longer than the ship: there eps -> -i k A and xi5 -> -i k A, so alpha ->
//! i w k A and T -> -(1/2) K w (kA)^2 (K the wing's lift slope); with the absolute reference
//! T = K (1 - w) |eps|^2 / 2 >= 0 (inflow-normal lift).
//!
//! Strip force (normal to the wing, up or to port; seed eqs. 14, 16, 31):
//! dF = (1/2) rho U^2 c ds chi AR/(AR+2) [2 pi (C(k) alpha_motion + S(k) alpha_wave)
//!      + 2 pi k^2 h / c] (+ the wave-acceleration added-mass force, see below),
//! k = w_e c / (2U). `UnsteadyModel::QuasiSteady` takes C = S = 1 (the seed) and the seed's
//! root-chord form of the added-mass term (eq. 18a: G cR h0 w^2/(4 U^2)); `Exact` takes the
//! Theodorsen and Sears functions (eq. 17) at each strip's reduced frequency and the local chord
//! in the added-mass term. The generalised force on the ship is Q = sum_s phi(s) dF(s) (virtual
//! work: heave force, roll moment y F_z or -(z - zG) F_y, pitch moment -(x - xG) F_z).
//!
//! For the horizontal wing with C = S = 1 the assembly reproduces the seed's closed forms
//! (`seed_horizontal_coefficients`): G = chi pi rho U^2 S AR/(AR+2), delta b33 = G(1-w)/U,
//! b35 = b53 = -G(1-w)x/U, b55 = G(1-w)x^2/U (eq. 19), delta c35 = G, c55 = -G x (eq. 20), the
//! excitation X_B (eq. 22) and the added mass G cR/(4U^2) (eq. 21). Sign of eq. 21: the seed
//! prints delta a33 = -G cR/(4U^2), but its own eq. 18a puts +G cR w^2 h0/(4U^2) in the force,
//! which moved to the left-hand side -w^2 (m + a33) xi3 is a *positive* added mass (a plate's
//! added mass pi rho b^2 is positive); the seed's |delta a33| = 2898 kg is reproduced with the
//! physical sign, and a35 = -x G cR/(4U^2), a55 = x^2 G cR/(4U^2) accordingly.
//!
//! Wave added mass: the seed keeps only the heaving-section added mass (eq. 16). Following
//! foil-notes section 2 (the time-domain model's choice), `wave_added_mass` adds the
//! non-circulatory force of the wave's fluid acceleration, m_a dv/dt (dv/dt = i w v with the
//! absolute frequency w, as `waves` defines the acceleration). It is on by default.
//!
//! Thrust (seed eq. 23): T = L sin(theta_n) ~ dF theta_n per strip, second order in the wave
//! amplitude; its time average in a regular wave is (1/2) Re(dF conj(theta_n)) summed over the
//! strips. `ThrustDirection::InflowNormal` (default): lift normal to the instantaneous inflow,
//! theta_n = theta + alpha = eps(s) (the inflow angle). `ChordNormal`: theta_n = theta, the
//! wing's absolute nose-down angle, xi5 + w eps(ref) for the horizontal wing, w eps(ref) for the
//! vertical one. (Seed eq. 35 takes the midspan inflow angle for the whole vertical wing; here
//! each strip uses its own.) In a sea of spectrum S(w), the mean thrust is
//! sum over components of (1/2) a_j^2 T1(w_j) = int 2 T1(w) S(w) dw with T1 the mean thrust per
//! unit amplitude squared.
//!
//! Conventions: the ship's (DESIGN.md): x forward, y port, z up, origin midship on the calm
//! waterline, roll starboard down and pitch bow down positive, e^{+i w_e t}, phases referred to
//! the wave elevation at the origin; a negative encounter frequency is solved at |w_e| with
//! conjugated excitation, as `frequency_domain::rao` does. The wing's structural mass and the
//! wing pitching about its own pivot (whose rate terms the seed neglects) are not included; the
//! pivot chord fraction is carried for the time-domain model only.

use crate::dof::SHIP_DOFS;
use crate::error::{finite, in_range, non_negative, positive, ModelError, Result};
use crate::frequency_domain::{impedance, Rao};
use crate::hydrodynamics::encounter_frequency;
use crate::ship::ShipDefinition;
use nalgebra::{Matrix4, Vector4};
use num_complex::Complex64;
use std::f64::consts::PI;

/// Default number of spanwise strips per wing.
pub const DEFAULT_STRIPS: usize = 64;
/// Largest accepted number of strips.
pub const MAX_STRIPS: usize = 10_000;
/// Reduced frequency below which C(k) and S(k) are taken as their k -> 0 limit 1.
const SMALL_REDUCED_FREQUENCY: f64 = 1e-9;

/// Which ship motions drive the wing.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WingArrangement {
    /// Horizontal wing, span along y about the pivot: driven by heave, roll and pitch.
    Horizontal,
    /// Vertical wing-keel, root at the pivot z, span downwards: driven by sway and roll.
    Vertical,
}

/// A wing of the linear theory (trapezoidal planform, active pitch rule delta = w eps(ref)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearWing {
    pub arrangement: WingArrangement,
    /// Pivot of the root chord in the ship frame (m): for a horizontal wing the root chord is
    /// on its plane of symmetry y; for a vertical wing the root is the upper end.
    pub x_m: f64,
    pub y_m: f64,
    pub z_m: f64,
    /// Full span (m): tip to tip for a horizontal wing, root to tip for a vertical one.
    pub span_m: f64,
    pub chord_root_m: f64,
    pub chord_tip_m: f64,
    /// Pivot position as a fraction of the chord from the leading edge (not used by the linear
    /// theory, which neglects the wing's own pitching; kept for the time-domain model).
    pub pivot_chord_fraction: f64,
    /// Pitch control parameter w (0 fixed wing, 1 feathering), seed eqs. 13, 28.
    pub pitch_control_w: f64,
    /// Correction factor chi on the lift (seed eqs. 18, 33).
    pub chi: f64,
}

impl LinearWing {
    /// The seed's horizontal wing: 15 m forward of midship, 3.6 m below the waterline, span
    /// 6 m, chords 1 / 0.5 m (S = 4.5 m^2, AR = 8), pivot at c/4 of the root, w = 0.5, chi = 1.
    pub fn seed_horizontal() -> Self {
        Self {
            arrangement: WingArrangement::Horizontal,
            x_m: 15.0,
            y_m: 0.0,
            z_m: -3.6,
            span_m: 6.0,
            chord_root_m: 1.0,
            chord_tip_m: 0.5,
            pivot_chord_fraction: 0.25,
            pitch_control_w: 0.5,
            chi: 1.0,
        }
    }

    /// The seed's vertical wing-keel: at midship, root 2.8 m below the waterline, span 6 m
    /// downwards, chords 1 / 0.5 m, pivot at c/3, w = 0.5, chi = 1.
    pub fn seed_vertical() -> Self {
        Self {
            arrangement: WingArrangement::Vertical,
            x_m: 0.0,
            y_m: 0.0,
            z_m: -2.8,
            span_m: 6.0,
            chord_root_m: 1.0,
            chord_tip_m: 0.5,
            pivot_chord_fraction: 1.0 / 3.0,
            pitch_control_w: 0.5,
            chi: 1.0,
        }
    }

    /// Finite position, span and chords >= 0, pivot in [0, 1], w in [0, 1], chi >= 0.
    pub fn validate(&self) -> Result<()> {
        finite("foil.x", self.x_m)?;
        finite("foil.y", self.y_m)?;
        finite("foil.z", self.z_m)?;
        non_negative("foil.span", self.span_m)?;
        non_negative("foil.chordRoot", self.chord_root_m)?;
        non_negative("foil.chordTip", self.chord_tip_m)?;
        in_range("foil.pivot", self.pivot_chord_fraction, 0.0, 1.0)?;
        in_range("foil.w", self.pitch_control_w, 0.0, 1.0)?;
        non_negative("foil.chi", self.chi)?;
        Ok(())
    }

    /// Planform area S = span (cR + cT)/2 (m^2).
    pub fn area_m2(&self) -> f64 {
        0.5 * self.span_m * (self.chord_root_m + self.chord_tip_m)
    }

    /// Aspect ratio span^2 / S (0 for a wing of no area).
    pub fn aspect_ratio(&self) -> f64 {
        let s = self.area_m2();
        if s > 0.0 {
            self.span_m * self.span_m / s
        } else {
            0.0
        }
    }

    /// Lifting-line factor chi AR/(AR + 2) (seed eq. 14 with the correction chi).
    pub fn finite_span_factor(&self) -> f64 {
        let ar = self.aspect_ratio();
        self.chi * ar / (ar + 2.0)
    }

    /// G = chi pi rho U^2 S AR/(AR + 2) (N/rad), seed eq. 18.
    pub fn lift_gain_g(&self, density_kg_m3: f64, speed_m_s: f64) -> f64 {
        PI * density_kg_m3 * speed_m_s * speed_m_s * self.area_m2() * self.finite_span_factor()
    }
}

/// Unsteady lift functions.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum UnsteadyModel {
    /// C(k) = S(k) = 1 and the seed's root-chord added mass (the seed's eqs. 18-22).
    QuasiSteady,
    /// C(k) = S(k) = 1 with each strip's own chord in the added mass (the time-domain foil's
    /// `Circulation::QuasiSteady`).
    QuasiSteadyLocalChord,
    /// Exact Theodorsen and Sears functions at each strip's reduced frequency (seed eq. 17).
    Exact,
}

/// Direction of the lift in the linear thrust T = L sin(theta_n) (seed eq. 23).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ThrustDirection {
    /// Lift normal to the instantaneous inflow: theta_n = theta + alpha (the inflow angle).
    InflowNormal,
    /// Lift normal to the chord: theta_n = theta (the wing's absolute nose-down angle).
    ChordNormal,
}

/// What the active pitch rule delta = w eps(ref) is measured from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PitchReference {
    /// The wing pitch is set relative to the hull, so the ship's pitch still tilts the wing:
    /// alpha = -xi5 + (1 - w) eps (seed eq. 13, the form its eqs. 19-20 use).
    Hull,
    /// The wing's absolute angle follows the rule (seed eq. 3): the controller also cancels
    /// the ship's pitch, alpha = (1 - w) eps (no delta c35, c55).
    Absolute,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearFoilOptions {
    pub unsteady: UnsteadyModel,
    pub pitch_reference: PitchReference,
    pub thrust: ThrustDirection,
    /// Add the added-mass force of the wave's fluid acceleration (foil-notes section 2).
    pub wave_added_mass: bool,
    /// Spanwise strips per wing.
    pub strips: usize,
}

impl Default for LinearFoilOptions {
    fn default() -> Self {
        Self {
            unsteady: UnsteadyModel::QuasiSteady,
            pitch_reference: PitchReference::Hull,
            thrust: ThrustDirection::InflowNormal,
            wave_added_mass: true,
            strips: DEFAULT_STRIPS,
        }
    }
}

/// The headline walk's frequency-domain rows (`LinearFoilOptions::headline_steps`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HeadlineSteps {
    /// 1: the seed's model (eqs. 13-23): C = S = 1, root-chord added mass, hull reference.
    pub seed: LinearFoilOptions,
    /// 2: (1) with the earth pitch reference (eq. 3 read literally).
    pub absolute: LinearFoilOptions,
    /// 3: (1) + the wave's added-mass force m_a dv/dt.
    pub wave_added_mass: LinearFoilOptions,
    /// 4: (3) + the local chord in the added mass.
    pub local_chord: LinearFoilOptions,
    /// 5: (4) with Theodorsen C(k) and Sears S(k).
    pub exact: LinearFoilOptions,
}

impl LinearFoilOptions {
    /// The seed's model verbatim: C = S = 1, no wave added mass, inflow-normal lift.
    pub fn seed() -> Self {
        Self {
            wave_added_mass: false,
            ..Self::default()
        }
    }

    /// The frequency-domain steps of the headline walk (README, "The headline explained",
    /// rows 1-5) from the seed's model on `strips` strips, each one modelling step on.
    pub fn headline_steps(strips: usize) -> HeadlineSteps {
        let seed = Self {
            strips,
            ..Self::seed()
        };
        let wave_added_mass = Self {
            wave_added_mass: true,
            ..seed
        };
        let local_chord = Self {
            unsteady: UnsteadyModel::QuasiSteadyLocalChord,
            ..wave_added_mass
        };
        HeadlineSteps {
            seed,
            absolute: Self {
                pitch_reference: PitchReference::Absolute,
                ..seed
            },
            wave_added_mass,
            local_chord,
            exact: Self {
                unsteady: UnsteadyModel::Exact,
                ..local_chord
            },
        }
    }

    fn validate(&self) -> Result<()> {
        if self.strips == 0 || self.strips > MAX_STRIPS {
            return Err(crate::error::invalid(
                "foil.strips",
                self.strips as f64,
                &format!("must be in [1, {MAX_STRIPS}]"),
            ));
        }
        Ok(())
    }
}

// ---------------------------------------------------------------------------------------------
// Theodorsen and Sears functions
// ---------------------------------------------------------------------------------------------

/// Hankel functions of the second kind (H0, H1) = (J0 - i Y0, J1 - i Y1) for k > 0.
fn hankel2_01(k: f64) -> (Complex64, Complex64) {
    (
        Complex64::new(libm::j0(k), -libm::y0(k)),
        Complex64::new(libm::j1(k), -libm::y1(k)),
    )
}

/// Theodorsen's function C(k) = H1 / (H1 + i H0) (second kind, e^{+i w t}); C(0) = 1.
pub fn theodorsen(k: f64) -> Result<Complex64> {
    non_negative("k", k)?;
    if k < SMALL_REDUCED_FREQUENCY {
        return Ok(Complex64::new(1.0, 0.0));
    }
    let (h0, h1) = hankel2_01(k);
    Ok(h1 / (h1 + Complex64::i() * h0))
}

/// Sears' function S(k) = 2i / (pi k (H1 + i H0)) (seed eq. 17, gust referred to midchord);
/// S(0) = 1.
pub fn sears(k: f64) -> Result<Complex64> {
    non_negative("k", k)?;
    if k < SMALL_REDUCED_FREQUENCY {
        return Ok(Complex64::new(1.0, 0.0));
    }
    let (h0, h1) = hankel2_01(k);
    Ok(Complex64::new(0.0, 2.0) / (PI * k * (h1 + Complex64::i() * h0)))
}

// ---------------------------------------------------------------------------------------------
// Strips
// ---------------------------------------------------------------------------------------------

/// One spanwise strip of a wing.
#[derive(Debug, Clone, Copy)]
struct Strip {
    /// Position in the ship frame (m).
    x: f64,
    y: f64,
    z: f64,
    chord: f64,
    width: f64,
    /// Normal displacement per unit ship dof (sway, heave, roll, pitch).
    phi: [f64; 4],
}

/// The wing's strips and its reference section (pivot section / midspan).
struct WingStrips {
    strips: Vec<Strip>,
    reference: Strip,
    /// Change of the angle of attack per unit ship dof (rotation of the wing with the hull).
    incidence: [f64; 4],
}

fn mode_shape(wing: &LinearWing, x: f64, y: f64, z: f64, def: &ShipDefinition) -> [f64; 4] {
    let (xg, zg) = (def.hull.mass.xg_m, def.hull.mass.zg_m);
    match wing.arrangement {
        // dof::vertical_displacement(heave, roll, pitch, x - xG, y)
        WingArrangement::Horizontal => [0.0, 1.0, y, -(x - xg)],
        // dof::transverse_displacement(sway, roll, yaw, x - xG, z - zG)
        WingArrangement::Vertical => [1.0, 0.0, -(z - zg), 0.0],
    }
}

fn wing_strips(wing: &LinearWing, def: &ShipDefinition, n: usize) -> WingStrips {
    let (cr, ct) = (wing.chord_root_m, wing.chord_tip_m);
    let ds = wing.span_m / n as f64;
    let strips = (0..n)
        .map(|i| {
            // Spanwise coordinate from one tip (horizontal) or the root (vertical).
            let s = (i as f64 + 0.5) * ds;
            let (x, y, z, eta) = match wing.arrangement {
                WingArrangement::Horizontal => {
                    let y = wing.y_m - 0.5 * wing.span_m + s;
                    let eta = if wing.span_m > 0.0 {
                        2.0 * (y - wing.y_m).abs() / wing.span_m
                    } else {
                        0.0
                    };
                    (wing.x_m, y, wing.z_m, eta)
                }
                WingArrangement::Vertical => {
                    let eta = if wing.span_m > 0.0 {
                        s / wing.span_m
                    } else {
                        0.0
                    };
                    (wing.x_m, wing.y_m, wing.z_m - s, eta)
                }
            };
            Strip {
                x,
                y,
                z,
                chord: cr + (ct - cr) * eta,
                width: ds,
                phi: mode_shape(wing, x, y, z, def),
            }
        })
        .collect();
    let (ry, rz, rc) = match wing.arrangement {
        WingArrangement::Horizontal => (wing.y_m, wing.z_m, cr),
        WingArrangement::Vertical => (wing.y_m, wing.z_m - 0.5 * wing.span_m, 0.5 * (cr + ct)),
    };
    let reference = Strip {
        x: wing.x_m,
        y: ry,
        z: rz,
        chord: rc,
        width: 0.0,
        phi: mode_shape(wing, wing.x_m, ry, rz, def),
    };
    let incidence = match wing.arrangement {
        WingArrangement::Horizontal => [0.0, 0.0, 0.0, -1.0],
        WingArrangement::Vertical => [0.0; 4],
    };
    WingStrips {
        strips,
        reference,
        incidence,
    }
}

/// A regular wave of unit amplitude as seen by the ship.
#[derive(Debug, Clone, Copy)]
struct UnitWave {
    omega: f64,
    wavenumber: f64,
    heading: f64,
    /// |w_e| (rad/s), the frequency the ship responds at.
    omega_e: f64,
    /// The encounter frequency is negative: phasors are conjugated.
    conjugate: bool,
}

impl UnitWave {
    fn new(def: &ShipDefinition, omega: f64, heading: f64) -> Result<Self> {
        positive("omega", omega)?;
        finite("heading", heading)?;
        let k = def.water.wavenumber(omega);
        let we = encounter_frequency(omega, k, def.speed_m_s, heading);
        Ok(Self {
            omega,
            wavenumber: k,
            heading,
            omega_e: we.abs(),
            conjugate: we < 0.0,
        })
    }

    /// Orbital velocity normal to the wing (vertical or to port) at a strip, per unit wave
    /// amplitude, as a phasor at e^{i |w_e| t} (waves.rs kinematics, deep or finite depth).
    fn normal_velocity(
        &self,
        def: &ShipDefinition,
        arrangement: WingArrangement,
        p: &Strip,
    ) -> Complex64 {
        let (k, w, b) = (self.wavenumber, self.omega, self.heading);
        let z = p.z.min(0.0);
        let h = def.water.depth_m;
        let (f_horizontal, f_vertical) = if h.is_infinite() {
            let e = libm::exp(k * z);
            (e, e)
        } else {
            let z = z.max(-h);
            let d = 1.0 - libm::exp(-2.0 * k * h);
            let (a, c) = (libm::exp(k * z), libm::exp(-k * (z + 2.0 * h)));
            ((a + c) / d, (a - c) / d)
        };
        let phase = Complex64::from_polar(1.0, -k * (p.x * libm::cos(b) + p.y * libm::sin(b)));
        let v = match arrangement {
            // w_w = Re(i w f e^{i psi})
            WingArrangement::Horizontal => Complex64::new(0.0, w * f_vertical) * phase,
            // v_w = sin(b) Re(w f e^{i psi})
            WingArrangement::Vertical => phase * (w * f_horizontal * libm::sin(b)),
        };
        if self.conjugate {
            v.conj()
        } else {
            v
        }
    }
}

/// Per-strip linear force model at one encounter frequency: dF = motion . xi + wave.
#[derive(Debug, Clone, Copy)]
struct StripForce {
    /// dF per unit ship dof (N per m or rad).
    motion: Vector4<Complex64>,
    /// dF per unit wave amplitude (N/m).
    wave: Complex64,
    /// Inflow angle eps = (v - dh/dt)/U: per unit dof and per unit wave amplitude.
    inflow_motion: Vector4<Complex64>,
    inflow_wave: Complex64,
    phi: Vector4<f64>,
}

/// A wing linearised at one encounter frequency.
struct WingModel {
    strips: Vec<StripForce>,
    /// The wing's absolute nose-down angle theta = -g . xi + w eps(ref) (g = 0 for the
    /// absolute pitch reference): per dof, per wave.
    chord_angle_motion: Vector4<Complex64>,
    chord_angle_wave: Complex64,
}

fn real4(v: Vector4<f64>) -> Vector4<Complex64> {
    v.map(|x| Complex64::new(x, 0.0))
}

fn wing_model(
    def: &ShipDefinition,
    wing: &LinearWing,
    options: &LinearFoilOptions,
    wave: &UnitWave,
) -> Result<WingModel> {
    let u = def.speed_m_s;
    if !(u > 0.0) {
        return Err(crate::error::invalid(
            "ship.speed",
            u,
            "the linear wing theory needs forward speed > 0",
        ));
    }
    wing.validate()?;
    options.validate()?;
    let rho = def.water.density_kg_m3;
    let we = wave.omega_e;
    let iw = Complex64::new(0.0, we);
    let geometry = wing_strips(wing, def, options.strips);
    let factor = wing.finite_span_factor();
    let w_ctrl = wing.pitch_control_w;
    let r = &geometry.reference;
    // Inflow angle at the reference section drives the pitch rule delta = w eps_ref.
    let eps_ref_motion = real4(Vector4::from(r.phi)).map(|p| -iw * p / u);
    let eps_ref_wave = wave.normal_velocity(def, wing.arrangement, r) / u;
    let incidence = match options.pitch_reference {
        PitchReference::Hull => real4(Vector4::from(geometry.incidence)),
        PitchReference::Absolute => Vector4::zeros(),
    };
    let mut strips = Vec::with_capacity(geometry.strips.len());
    for s in &geometry.strips {
        let phi = Vector4::from(s.phi);
        let k = we * s.chord / (2.0 * u);
        let (c_k, s_k) = match options.unsteady {
            UnsteadyModel::QuasiSteady | UnsteadyModel::QuasiSteadyLocalChord => {
                (Complex64::new(1.0, 0.0), Complex64::new(1.0, 0.0))
            }
            UnsteadyModel::Exact => (theodorsen(k)?, sears(k)?),
        };
        // Lift per radian: (1/2) rho U^2 c ds chi AR/(AR+2) 2 pi (eqs. 14, 16).
        let lift_slope = PI * rho * u * u * s.chord * s.width * factor;
        // Added mass: lift_slope (2 pi k^2 h/c)/(2 pi) = lift_slope c w^2 h/(4 U^2), with the
        // seed's root chord (eq. 18a) or the local chord.
        let chord_am = match options.unsteady {
            UnsteadyModel::QuasiSteady => wing.chord_root_m,
            UnsteadyModel::QuasiSteadyLocalChord | UnsteadyModel::Exact => s.chord,
        };
        let added_mass = lift_slope * chord_am / (4.0 * u * u);
        let v = wave.normal_velocity(def, wing.arrangement, s);
        let inflow_motion = real4(phi).map(|p| -iw * p / u);
        let inflow_wave = v / u;
        let alpha_motion = incidence + inflow_motion - eps_ref_motion * Complex64::new(w_ctrl, 0.0);
        let alpha_wave = inflow_wave - eps_ref_wave * w_ctrl;
        let motion = alpha_motion * (c_k * lift_slope) + real4(phi * (added_mass * we * we));
        let mut wave_force = alpha_wave * s_k * lift_slope;
        if options.wave_added_mass {
            // m_a times the fluid acceleration i w v (absolute frequency).
            wave_force += Complex64::new(0.0, wave.omega) * v * added_mass;
        }
        strips.push(StripForce {
            motion,
            wave: wave_force,
            inflow_motion,
            inflow_wave,
            phi,
        });
    }
    Ok(WingModel {
        strips,
        chord_angle_motion: eps_ref_motion * Complex64::new(w_ctrl, 0.0) - incidence,
        chord_angle_wave: eps_ref_wave * w_ctrl,
    })
}

impl WingModel {
    /// delta Z = -dQ/dxi (moved to the left-hand side of Z xi = X).
    fn impedance(&self) -> Matrix4<Complex64> {
        let mut z = Matrix4::zeros();
        for s in &self.strips {
            z -= real4(s.phi) * s.motion.transpose();
        }
        z
    }

    /// X_B: the generalised force of the wave-dependent part (eq. 22).
    fn excitation(&self) -> Vector4<Complex64> {
        self.strips
            .iter()
            .fold(Vector4::zeros(), |acc, s| acc + real4(s.phi) * s.wave)
    }

    fn response(&self, xi: &Vector4<Complex64>, thrust: ThrustDirection) -> WingResponse {
        let mut force = Complex64::new(0.0, 0.0);
        let mut generalized = Vector4::zeros();
        let mut mean_thrust = 0.0;
        let chord_angle = self.chord_angle_motion.dot(xi) + self.chord_angle_wave;
        for s in &self.strips {
            let f = s.motion.dot(xi) + s.wave;
            force += f;
            generalized += real4(s.phi) * f;
            let theta_n = match thrust {
                ThrustDirection::InflowNormal => s.inflow_motion.dot(xi) + s.inflow_wave,
                ThrustDirection::ChordNormal => chord_angle,
            };
            // <Re(F e^{iwt}) Re(theta e^{iwt})> = Re(F conj(theta))/2 (eq. 23, linearised).
            mean_thrust += 0.5 * (f * theta_n.conj()).re;
        }
        WingResponse {
            force,
            generalized_force: generalized,
            roll_moment: generalized[ROLL4],
            chord_angle,
            mean_thrust_n_per_m2: mean_thrust,
        }
    }
}

const ROLL4: usize = 2;
const _: () = assert!(SHIP_DOFS[ROLL4] == crate::dof::ROLL);

/// A wing's response to a unit-amplitude regular wave (complex amplitudes at e^{i |w_e| t}).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WingResponse {
    /// Total normal force (up for a horizontal wing, to port for a vertical one), N/m.
    pub force: Complex64,
    /// Its generalised force on sway, heave, roll, pitch (N/m, N m/m).
    pub generalized_force: Vector4<Complex64>,
    /// Roll moment of the wing about G (N m per m of wave amplitude).
    pub roll_moment: Complex64,
    /// The wing's absolute nose-down pitch angle theta (rad/m).
    pub chord_angle: Complex64,
    /// Mean thrust per unit wave amplitude squared (N/m^2): multiply by A^2.
    pub mean_thrust_n_per_m2: f64,
}

/// RAO of the ship with wings and each wing's response.
#[derive(Debug, Clone, PartialEq)]
pub struct WingedRao {
    pub rao: Rao,
    pub wings: Vec<WingResponse>,
}

/// Dynamic stiffness added by the wings at the (positive) encounter frequency `omega_e`
/// of a wave (`omega`, `heading`), and their wave excitation X_B: (delta Z, X_B).
pub fn wing_terms(
    def: &ShipDefinition,
    wings: &[LinearWing],
    options: &LinearFoilOptions,
    omega: f64,
    heading: f64,
) -> Result<(Matrix4<Complex64>, Vector4<Complex64>)> {
    let wave = UnitWave::new(def, omega, heading)?;
    let mut z = Matrix4::zeros();
    let mut x = Vector4::zeros();
    for wing in wings {
        let m = wing_model(def, wing, options, &wave)?;
        z += m.impedance();
        x += m.excitation();
    }
    Ok((z, x))
}

/// RAO of sway, heave, roll, pitch with `wings` (per unit wave amplitude, phase referred to
/// the elevation at the origin): [Z(w_e) + sum delta Z] xi = X_hull + sum X_B. With no wings
/// this is `frequency_domain::rao`.
pub fn rao_with_wings(
    def: &ShipDefinition,
    wings: &[LinearWing],
    options: &LinearFoilOptions,
    omega: f64,
    heading: f64,
) -> Result<WingedRao> {
    let wave = UnitWave::new(def, omega, heading)?;
    let models = wings
        .iter()
        .map(|w| wing_model(def, w, options, &wave))
        .collect::<Result<Vec<_>>>()?;
    let x6 = def.database.excitation_at(omega, heading);
    let mut x = Vector4::from_fn(|i, _| x6[SHIP_DOFS[i]]);
    if wave.conjugate {
        x = x.map(|c| c.conj());
    }
    let mut z = impedance(def, wave.omega_e);
    for m in &models {
        z += m.impedance();
        x += m.excitation();
    }
    let motion = z.lu().solve(&x).ok_or_else(|| ModelError::Numerical {
        what: "RAO with wings".into(),
        reason: format!(
            "singular dynamic stiffness at w = {omega} rad/s, w_e = {} rad/s",
            wave.omega_e
        ),
    })?;
    let responses = models
        .iter()
        .map(|m| m.response(&motion, options.thrust))
        .collect();
    Ok(WingedRao {
        rao: Rao {
            omega,
            omega_encounter: if wave.conjugate {
                -wave.omega_e
            } else {
                wave.omega_e
            },
            wavenumber: wave.wavenumber,
            motion,
        },
        wings: responses,
    })
}

/// Statistics of one wing in a long-crested sea.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WingSeaStatistics {
    /// Linear mean thrust int 2 T1(w) S(w) dw (N).
    pub mean_thrust_n: f64,
    /// Variance of the wing's normal force (N^2) and of its roll moment about G ((N m)^2).
    pub force_variance: f64,
    pub roll_moment_variance: f64,
    /// Significant amplitude 2 sqrt(m0) of the roll moment (N m).
    pub roll_moment_significant: f64,
}

/// Motions and wing statistics in a long-crested sea.
#[derive(Debug, Clone, PartialEq)]
pub struct WingedSeaStatistics {
    /// Zeroth moments of sway, heave, roll, pitch (m^2, rad^2).
    pub variance: [f64; 4],
    pub significant_amplitude: [f64; 4],
    pub wings: Vec<WingSeaStatistics>,
}

/// Response statistics with wings in a long-crested sea of density `spectrum(w)` (m^2 s),
/// trapezoid rule over `omegas` (as `frequency_domain::response_statistics`).
pub fn sea_statistics(
    def: &ShipDefinition,
    wings: &[LinearWing],
    options: &LinearFoilOptions,
    spectrum: impl Fn(f64) -> f64,
    heading: f64,
    omegas: &[f64],
) -> Result<WingedSeaStatistics> {
    if omegas.len() < 2 {
        return Err(ModelError::InvalidInput {
            name: "omegas".into(),
            reason: "at least two frequencies are needed".into(),
        });
    }
    let n_w = wings.len();
    // Per frequency: 4 motion densities, then per wing (thrust, force, roll moment) densities.
    let mut rows: Vec<Vec<f64>> = Vec::with_capacity(omegas.len());
    for &w in omegas {
        let r = rao_with_wings(def, wings, options, w, heading)?;
        let s = spectrum(w);
        finite("spectrum", s)?;
        let mut row: Vec<f64> = (0..4).map(|i| r.rao.motion[i].norm_sqr() * s).collect();
        for wr in &r.wings {
            row.push(2.0 * wr.mean_thrust_n_per_m2 * s);
            row.push(wr.force.norm_sqr() * s);
            row.push(wr.roll_moment.norm_sqr() * s);
        }
        rows.push(row);
    }
    let mut total = vec![0.0; 4 + 3 * n_w];
    for n in 1..omegas.len() {
        let dw = omegas[n] - omegas[n - 1];
        for (i, t) in total.iter_mut().enumerate() {
            *t += 0.5 * dw * (rows[n][i] + rows[n - 1][i]);
        }
    }
    let variance = [total[0], total[1], total[2], total[3]];
    Ok(WingedSeaStatistics {
        variance,
        significant_amplitude: variance.map(|v| 2.0 * v.sqrt()),
        wings: (0..n_w)
            .map(|j| {
                let t = &total[4 + 3 * j..7 + 3 * j];
                WingSeaStatistics {
                    mean_thrust_n: t[0],
                    force_variance: t[1],
                    roll_moment_variance: t[2],
                    roll_moment_significant: 2.0 * t[2].sqrt(),
                }
            })
            .collect(),
    })
}

/// The seed's closed-form coefficients of the horizontal wing (eqs. 19-21), about G.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeedHorizontalCoefficients {
    /// G = chi pi rho U^2 S AR/(AR + 2) (N/rad).
    pub g: f64,
    /// Lever arm x_wing = x - xG (m).
    pub x_wing_m: f64,
    pub b33: f64,
    pub b35: f64,
    pub b53: f64,
    pub b55: f64,
    pub c35: f64,
    pub c55: f64,
    /// Added mass (physical sign, see the module doc): a33 = G cR/(4 U^2) > 0.
    pub a33: f64,
    pub a35: f64,
    pub a53: f64,
    pub a55: f64,
}

/// Seed eqs. 19-21 for a horizontal wing on `def` (no strips: the closed forms).
pub fn seed_horizontal_coefficients(
    def: &ShipDefinition,
    wing: &LinearWing,
) -> Result<SeedHorizontalCoefficients> {
    wing.validate()?;
    let u = positive("ship.speed", def.speed_m_s)?;
    let g = wing.lift_gain_g(def.water.density_kg_m3, u);
    let x = wing.x_m - def.hull.mass.xg_m;
    let one_w = 1.0 - wing.pitch_control_w;
    let a = g * wing.chord_root_m / (4.0 * u * u);
    Ok(SeedHorizontalCoefficients {
        g,
        x_wing_m: x,
        b33: g * one_w / u,
        b35: -g * one_w * x / u,
        b53: -g * one_w * x / u,
        b55: g * one_w * x * x / u,
        c35: g,
        c55: -g * x,
        a33: a,
        a35: -x * a,
        a53: -x * a,
        a55: x * x * a,
    })
}
