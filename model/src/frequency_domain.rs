//! Frequency-domain solution of the linear ship (core seed eqs. 7 and 8, all four degrees of
//! freedom coupled): [-w_e^2 (M + A(U, w_e)) + i w_e (B(U, w_e) + B_visc) + C] xi = X(w, beta),
//! with A(U), B(U) from zero-speed data by Salvesen-Tuck-Faltinsen
//! (`hydrodynamics::radiation_at_speed`). RAOs are per unit wave amplitude, complex with the
//! e^{+i w_e t} convention and phase referred to the wave elevation at the ship-frame origin.

use crate::dof::SHIP_DOFS;
use crate::error::{ModelError, Result};
use crate::hydrodynamics::{encounter_frequency, radiation_at_speed};
use crate::radiation::RadiationModel;
use crate::ship::ShipDefinition;
use nalgebra::{Matrix4, Matrix6, Vector4};
use num_complex::Complex64;

/// Response of the four ship degrees of freedom (sway, heave, roll, pitch) to a unit-amplitude
/// regular wave.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rao {
    /// Absolute wave frequency (rad/s).
    pub omega: f64,
    /// Encounter frequency (rad/s), signed.
    pub omega_encounter: f64,
    pub wavenumber: f64,
    /// Complex amplitudes per unit wave amplitude, at |w_e| with e^{+i |w_e| t}: m/m, rad/m.
    pub motion: Vector4<Complex64>,
}

fn restrict(m: &Matrix6<f64>) -> Matrix4<f64> {
    Matrix4::from_fn(|i, j| m[(SHIP_DOFS[i], SHIP_DOFS[j])])
}

/// Where the zero-speed radiation coefficients come from.
#[derive(Debug, Clone, Copy)]
pub enum Radiation<'a> {
    /// The database's tables (the reference).
    Tabulated,
    /// A fitted state-space model: A_inf + Re/Im of its K(jw) (what the time domain runs).
    Fitted(&'a RadiationModel),
}

/// Added mass and damping (zero-speed data with STF speed terms) in the four ship dofs at
/// the (positive) encounter frequency.
pub fn radiation_4dof(def: &ShipDefinition, omega_e: f64) -> (Matrix4<f64>, Matrix4<f64>) {
    radiation_4dof_from(def, omega_e, Radiation::Tabulated)
}

fn radiation_4dof_from(
    def: &ShipDefinition,
    omega_e: f64,
    radiation: Radiation,
) -> (Matrix4<f64>, Matrix4<f64>) {
    let (a0, b0) = match radiation {
        Radiation::Tabulated => def.database.radiation_at(omega_e),
        Radiation::Fitted(model) => {
            let (a4, b4) = (model.added_mass(omega_e), model.damping(omega_e));
            let mut a = Matrix6::zeros();
            let mut b = Matrix6::zeros();
            for (i, &di) in model.dofs.iter().enumerate() {
                for (j, &dj) in model.dofs.iter().enumerate() {
                    a[(di, dj)] = a4[(i, j)];
                    b[(di, dj)] = b4[(i, j)];
                }
            }
            (a, b)
        }
    };
    let (a, b) = radiation_at_speed(&a0, &b0, omega_e, def.speed_m_s);
    (restrict(&a), restrict(&b))
}

/// Dynamic stiffness Z(w_e) = -w_e^2 (M + A) + i w_e (B + B_visc) + C of the four ship dofs.
pub fn impedance(def: &ShipDefinition, omega_e: f64) -> Matrix4<Complex64> {
    impedance_from(def, omega_e, Radiation::Tabulated)
}

fn impedance_from(def: &ShipDefinition, omega_e: f64, radiation: Radiation) -> Matrix4<Complex64> {
    let (a, b) = radiation_4dof_from(def, omega_e, radiation);
    let m = restrict(&def.mass_matrix);
    let c = restrict(&def.database.hydrostatics);
    let bv = restrict(&def.viscous_damping);
    Matrix4::from_fn(|i, j| {
        Complex64::new(
            -omega_e * omega_e * (m[(i, j)] + a[(i, j)]) + c[(i, j)],
            omega_e * (b[(i, j)] + bv[(i, j)]),
        )
    })
}

/// RAO of the four ship dofs for a regular wave of absolute frequency `omega` and heading.
pub fn rao(def: &ShipDefinition, omega: f64, heading: f64) -> Result<Rao> {
    rao_from(def, omega, heading, Radiation::Tabulated)
}

/// As `rao`, with the radiation coefficients taken from `radiation`.
pub fn rao_from(
    def: &ShipDefinition,
    omega: f64,
    heading: f64,
    radiation: Radiation,
) -> Result<Rao> {
    crate::error::positive("omega", omega)?;
    crate::error::finite("heading", heading)?;
    let k = def.water.wavenumber(omega);
    let we = encounter_frequency(omega, k, def.speed_m_s, heading);
    let x6 = def.database.excitation_at(omega, heading);
    let mut x = Vector4::from_fn(|i, _| x6[SHIP_DOFS[i]]);
    // A negative encounter frequency is the same oscillation at |w_e| with conjugate phase.
    if we < 0.0 {
        x = x.map(|c| c.conj());
    }
    let z = impedance_from(def, we.abs(), radiation);
    let motion = z.lu().solve(&x).ok_or_else(|| ModelError::Numerical {
        what: "RAO".into(),
        reason: format!("singular dynamic stiffness at w = {omega} rad/s, w_e = {we} rad/s"),
    })?;
    Ok(Rao {
        omega,
        omega_encounter: we,
        wavenumber: k,
        motion,
    })
}

/// Response spectra and significant amplitudes of the four dofs in a long-crested sea of
/// spectral density `spectrum(w)` (m^2 s), integrated by the trapezoid rule over `omegas`.
#[derive(Debug, Clone, PartialEq)]
pub struct ResponseStatistics {
    pub omegas: Vec<f64>,
    /// S_x(w) = |RAO|^2 S(w) per dof (in terms of absolute wave frequency).
    pub response_spectra: Vec<[f64; 4]>,
    /// Zeroth moments m0 per dof.
    pub variance: [f64; 4],
    /// Significant amplitude 2 sqrt(m0) per dof (m or rad).
    pub significant_amplitude: [f64; 4],
}

pub fn response_statistics(
    def: &ShipDefinition,
    spectrum: impl Fn(f64) -> f64,
    heading: f64,
    omegas: &[f64],
) -> Result<ResponseStatistics> {
    if omegas.len() < 2 {
        return Err(ModelError::InvalidInput {
            name: "omegas".into(),
            reason: "at least two frequencies are needed".into(),
        });
    }
    let mut spectra = Vec::with_capacity(omegas.len());
    for &w in omegas {
        let r = rao(def, w, heading)?;
        let s = spectrum(w);
        spectra.push([0, 1, 2, 3].map(|i| r.motion[i].norm_sqr() * s));
    }
    let mut variance = [0.0; 4];
    for n in 1..omegas.len() {
        let dw = omegas[n] - omegas[n - 1];
        for (i, v) in variance.iter_mut().enumerate() {
            *v += 0.5 * dw * (spectra[n][i] + spectra[n - 1][i]);
        }
    }
    Ok(ResponseStatistics {
        omegas: omegas.to_vec(),
        response_spectra: spectra,
        variance,
        significant_amplitude: variance.map(|v| 2.0 * v.sqrt()),
    })
}

/// Undamped natural frequency of one ship dof (index into sway, heave, roll, pitch) from
/// w^2 (M + A(U, w)) = C, by fixed-point iteration on the frequency-dependent added mass.
pub fn natural_frequency(def: &ShipDefinition, dof: usize) -> Result<f64> {
    let m = restrict(&def.mass_matrix)[(dof, dof)];
    let c = restrict(&def.database.hydrostatics)[(dof, dof)];
    if !(c > 0.0) {
        return Err(ModelError::Numerical {
            what: format!("natural frequency of {}", crate::dof::SHIP_DOF_NAMES[dof]),
            reason: "no hydrostatic restoring in this degree of freedom".into(),
        });
    }
    let mut w = (c / m).sqrt();
    for _ in 0..200 {
        let (a, _) = radiation_4dof(def, w);
        let next = (c / (m + a[(dof, dof)])).sqrt();
        if (next - w).abs() < 1e-12 * w {
            return Ok(next);
        }
        w = 0.5 * (w + next);
    }
    Err(ModelError::Numerical {
        what: format!("natural frequency of {}", crate::dof::SHIP_DOF_NAMES[dof]),
        reason: "fixed-point iteration did not converge".into(),
    })
}

/// Damped natural frequency of the coupled linear ship near `guess`: the complex root w of
/// det Z(w) = 0 with A and B taken at Re w (tabulated data continued off the real axis); a
/// free decay then behaves like e^{-Im(w) t} cos(Re(w) t). Found by the secant method.
pub fn damped_natural_frequency(def: &ShipDefinition, guess: Complex64) -> Result<Complex64> {
    let det = |w: Complex64| -> Complex64 {
        let wr = w.re.abs().max(1e-6);
        let (a, b) = radiation_4dof(def, wr);
        let m = restrict(&def.mass_matrix) + a;
        let c = restrict(&def.database.hydrostatics);
        let bt = b + restrict(&def.viscous_damping);
        let i = Complex64::i();
        Matrix4::from_fn(|r, s| -w * w * m[(r, s)] + i * w * bt[(r, s)] + c[(r, s)]).determinant()
    };
    let mut w0 = guess;
    let mut w1 = guess * Complex64::new(1.001, 0.0);
    let (mut f0, mut f1) = (det(w0), det(w1));
    for _ in 0..100 {
        let mut dw = -f1 * (w1 - w0) / (f1 - f0);
        if !(dw.re.is_finite() && dw.im.is_finite()) {
            break;
        }
        // Short steps keep the iteration on the root nearest the guess.
        let limit = 0.05 * w1.norm();
        if dw.norm() > limit {
            dw *= limit / dw.norm();
        }
        w0 = w1;
        f0 = f1;
        w1 += dw;
        f1 = det(w1);
        if dw.norm() < 1e-12 * w1.norm() {
            return Ok(w1);
        }
    }
    Err(ModelError::Numerical {
        what: "damped natural frequency".into(),
        reason: format!("no root of det Z(w) found near {guess}"),
    })
}
