//! Two-dimensional hydrodynamics of a catamaran section: two identical demihulls, their
//! centrelines at y = +-s/2 (s = `hull.demihullSpacing`), with or without the hydrodynamic
//! interaction of the two (issue 9, catamarans).
//!
//! With interaction ([`TwinInteraction::Full`]) the pair is one body for Frank's close-fit
//! method ([`CloseFitSolver::twin`]): the panels are the whole contour of the port demihull
//! (both its sides), the starboard demihull is their mirror image, and since the pair is
//! symmetric about y = 0 the heave problem (symmetric) and the sway and roll problems
//! (antisymmetric) separate exactly as for a monohull. Each demihull gets its own lid against
//! the irregular frequencies of its interior; the water between the hulls is free surface.
//!
//! Without interaction ([`TwinInteraction::Independent`]) each demihull radiates as if the
//! other were absent. A demihull at y_c = +-s/2 moving with the pair (sway x2, heave x3, roll
//! x4 about y = 0, z = 0) has the local motions (x2, x3 + y_c x4, x4) about its own
//! waterline centre, and its local forces (F2, F3, F4') give F4 = F4' + y_c F3 about y = 0:
//! A_pair = sum over y_c of T^T A_own T, T = [[1, 0, 0], [0, 1, y_c], [0, 0, 1]], hence
//!   a22 = 2 a22', a24 = 2 a24', a33 = 2 a33', a44 = 2 (a44' + (s/2)^2 a33'),
//! a23 = a34 = 0 (the y_c a33' terms cancel between the hulls), the same for the damping (')
//! marks the demihull alone about its own centreline). Its far-field waves are the two
//! demihulls' waves superposed as if each were transparent to the other's:
//!   H2 = 2 cos(K s/2) H2', H3 = 2 cos(K s/2) H3', H4 = 2 cos(K s/2) H4' + i s sin(K s/2) H3'
//! (y > 0 side, e^{-i K y}); their energy flux is NOT the damping of this option (heave:
//! 2 b33' (1 + cos K s) against 2 b33'), which is the inconsistency of neglecting the
//! interaction.
//!
//! Large spacing. The interaction does not fade with the spacing in 2D: the waves of one
//! demihull reach the other undiminished and are partly reflected (R) and transmitted (T).
//! Superposing the plane waves between the hulls (the local, non-wave part of the
//! disturbance decays like 1/(K d)^2) gives, with the demihull's own radiation amplitudes
//! A_j (potential per unit velocity, y' > 0 side; y' < 0 side -A2, A3, -A4) and, from the
//! two symmetry channels of a symmetric body, S_s = -A3/conj(A3), S_a = -A2/conj(A2),
//! R = (S_s + S_a)/2, T = (S_s - S_a)/2 (Green's theorem between phi_j and conj(phi_j)):
//!   f_ij(pair) = 2 c_i^T f' c_j + 2 i rho eps A_i^- A_j^- e^{-iKs} / (1 - eps R e^{-iKs}),
//! f = a - i b/w, eps = +1 heave, -1 sway and roll, c_j the local combination of pair mode j
//! on the port hull and A_j^- = c_j . (-A2, A3, -A4) its wave towards the other hull.
//! Averaged over one wavelength of s the interaction term vanishes (pair = independent
//! option). In long waves (R -> 0, A3 imaginary) the heave damping ratio is
//! b33 / (2 b33') -> 1 + cos(K s), in general 1 - Re[e^{i(2 delta3 - K s)} / (1 - R e^{-iKs})]
//! (delta3 = arg A3). Near 1 - eps R e^{-iKs} -> small, i.e. K s + arg terms ~ n pi for the
//! short waves that a demihull reflects almost totally, the gap holds a standing wave: the
//! added mass swings through large positive and negative values and the damping peaks or
//! vanishes. This is real potential-flow physics of a twin-hull strip (viscosity and 3D
//! effects limit it on a real catamaran); it is kept, not smoothed.
//!
//! Measured (tests/twin_section.rs, `cargo test --release -p foilhull-model --test
//! twin_section -- --nocapture`; semicircle, B/T 2 rectangle and triangle demihulls):
//! - wide spacing: the radiation terms f_ij and the waves agree with the multiple-scattering
//!   sum within 4e-3 (s >= 15 B, K gap >= 7) and 1e-3 from K gap 30 (s = 50 B); at s = 5 B
//!   within 1.5 % (the neglected double-body interaction, ~ (B/s)^2);
//! - the spacing average over one wavelength (s = 20 B.., K B/2 = 0.3) of a33, b33, a22, b22 is
//!   twice the demihull within 0.1 %; in long waves (K B/2 = 0.002, s up to 1600 B) b33 /
//!   (2 b33') = 1 + cos K s within 0.01, the general wide-spacing form within 0.0012;
//! - infinite-frequency heave of twin semicircles (s = 1.05 B .. 10 B) vs the image series of
//!   two circles: within 0.21 % (0.14 % of it is the single semicircle's own panel error);
//! - energy flux vs pressure damping within 3e-3 (s = 1.1 B .. 4 B, also at the resonances),
//!   reciprocity f24 = f42 within 3e-4, |H3| -> 2 K B within 0.9 %;
//! - Kramers-Kronig: heave through the piston resonance within 0.3 %; sway (slow, ignored
//!   test) within 0.16 % of a22(inf) in the difference form, 1.6 % from a22(inf) (the
//!   sloshing resonances above K a = 20 are not integrated);
//! - no trace of the demihulls' irregular frequencies with the lids (2e-4 of the cubic
//!   through the neighbours; without them jumps of 4-80 times).
//!
//! Run time (release, one core, a shared machine): 40-55 ms per frequency for 64 panels on
//! the half contour (148 body + 66 lid panels for the pair), 14-19 ms for 32; 7 ms without
//! interaction (the demihull alone); set-up 8-13 ms.
//!
//! Strip theory: the potentials of a solution refer to [`TwinSection::panels`] (the port
//! demihull). The starboard demihull's panels are their mirror images (y -> -y, n_y ->
//! -n_y), on which the heave potential is the same and the sway and roll potentials change
//! sign; integrate Froude-Krylov and Haskind diffraction over the port panels and add the
//! mirrored contribution (for waves that are not symmetric about y = 0 the incident wave
//! is evaluated at the mirrored points, not simply doubled). For example, the heave
//! added mass of the pair from the potentials:
//!
//! ```
//! use foilhull_model::close_fit::{CloseFitOptions, SectionContour};
//! use foilhull_model::twin_section::{TwinInteraction, TwinSection};
//! use foilhull_model::water::Water;
//! let demihull = SectionContour::rectangle(2.0, 1.0, 32).unwrap();
//! let water = Water::default();
//! let twin = TwinSection::new(&demihull, 6.0, &water, CloseFitOptions::default(),
//!                             TwinInteraction::Full).unwrap();
//! let sol = twin.solve(2.0).unwrap();
//! // -rho int phi n_z ds over both demihulls = 2 x the port demihull.
//! let f33: f64 = twin.panels().iter().zip(&sol.heave)
//!     .map(|(p, phi)| -2.0 * water.density_kg_m3 * phi.re * p.n_z * p.length_m).sum();
//! assert!((f33 / sol.coefficients.a33 - 1.0).abs() < 1e-9);
//! ```

use crate::close_fit::{
    check_twin_spacing, twin_body_panels, CloseFitOptions, CloseFitSolution, CloseFitSolver, Panel,
    SectionContour,
};
use crate::error::{positive, Result};
use crate::water::Water;
use num_complex::Complex64;

/// Whether the 2D problem of a catamaran section includes the interaction of the demihulls.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TwinInteraction {
    /// Both demihulls in one boundary-value problem (waves between the hulls, resonance).
    Full,
    /// Twice the demihull alone, moved to the catamaran centreline.
    Independent,
}

/// A catamaran section ready to be solved at many frequencies.
#[derive(Debug, Clone, PartialEq)]
pub struct TwinSection {
    spacing_m: f64,
    interaction: TwinInteraction,
    water: Water,
    /// The pair (Full) or the demihull alone about its own centreline (Independent).
    solver: CloseFitSolver,
    /// The port demihull, both sides (as `CloseFitSolver::twin` numbers them).
    panels: Vec<Panel>,
    infinite: CloseFitSolution,
}

impl TwinSection {
    /// Two demihulls of half contour `demihull` (keel on the demihull's own centreline to its
    /// waterline) with centrelines `spacing_m` apart. Errors: a spacing that is not finite or
    /// not larger than the demihull's waterline beam ("hull.demihullSpacing"), bad water.
    pub fn new(
        demihull: &SectionContour,
        spacing_m: f64,
        water: &Water,
        options: CloseFitOptions,
        interaction: TwinInteraction,
    ) -> Result<Self> {
        check_twin_spacing(demihull, spacing_m)?;
        let (solver, panels) = match interaction {
            TwinInteraction::Full => {
                let s = CloseFitSolver::twin(demihull, spacing_m, water, options)?;
                let p = s.panels().to_vec();
                (s, p)
            }
            TwinInteraction::Independent => {
                let s = CloseFitSolver::new(demihull, water, options)?;
                let p = twin_body_panels(s.panels(), spacing_m);
                (s, p)
            }
        };
        let mut twin = Self {
            spacing_m,
            interaction,
            water: *water,
            solver,
            panels,
            infinite: CloseFitSolution::default(),
        };
        twin.infinite = match interaction {
            TwinInteraction::Full => twin.solver.infinite().clone(),
            TwinInteraction::Independent => {
                twin.independent_pair(twin.solver.infinite(), f64::INFINITY)
            }
        };
        Ok(twin)
    }

    /// Potentials and coefficients of the pair at `omega` (rad/s), deep water.
    pub fn solve(&self, omega: f64) -> Result<CloseFitSolution> {
        positive("omega", omega)?;
        let own = self.solver.solve(omega)?;
        Ok(match self.interaction {
            TwinInteraction::Full => own,
            TwinInteraction::Independent => self.independent_pair(&own, omega),
        })
    }

    /// Infinite-frequency solution of the pair (phi = 0 on the free surface).
    pub fn infinite(&self) -> &CloseFitSolution {
        &self.infinite
    }

    /// Body panels of the port demihull, both sides: from its inner waterline (y = (s -
    /// B)/2) down to its keel (y = s/2) and up to its outer waterline (y = (s + B)/2), n
    /// panels on each side (panels n - 1 - k and n + k mirror each other about y = s/2).
    pub fn panels(&self) -> &[Panel] {
        &self.panels
    }

    /// Spacing of the demihull centrelines (m).
    pub fn spacing_m(&self) -> f64 {
        self.spacing_m
    }

    /// With or without the interaction of the demihulls.
    pub fn interaction(&self) -> TwinInteraction {
        self.interaction
    }

    /// The underlying solver: the pair (Full) or the demihull alone (Independent).
    pub fn solver(&self) -> &CloseFitSolver {
        &self.solver
    }

    /// The pair from the demihull alone (`own`, about its own centreline) without
    /// interaction: coefficients 2 T^T f' T, potentials of the local motions on both sides of
    /// the port demihull, waves superposed with the phases e^{+-i K s/2}.
    fn independent_pair(&self, own: &CloseFitSolution, omega: f64) -> CloseFitSolution {
        let c = 0.5 * self.spacing_m;
        let f = &own.radiation;
        let zero = Complex64::new(0.0, 0.0);
        let radiation = [
            [2.0 * f[0][0], zero, 2.0 * f[0][2]],
            [zero, 2.0 * f[1][1], zero],
            [2.0 * f[2][0], zero, 2.0 * (f[2][2] + c * c * f[1][1])],
        ];
        // Potentials: outer side = the demihull's half, inner side its mirror image (heave
        // even, sway and roll odd about the demihull's centreline); pair roll = own roll +
        // (s/2) own heave on the port demihull.
        let both = |phi: &[Complex64], sign: f64| -> Vec<Complex64> {
            phi.iter()
                .rev()
                .map(|v| sign * v)
                .chain(phi.iter().copied())
                .collect()
        };
        let sway = both(&own.sway, -1.0);
        let heave = both(&own.heave, 1.0);
        let roll: Vec<Complex64> = both(&own.roll, -1.0)
            .iter()
            .zip(&heave)
            .map(|(r, h)| r + c * h)
            .collect();
        let wave_amplitudes = if omega.is_finite() {
            let k = omega * omega / self.water.gravity_m_s2;
            let h = own.wave_amplitudes;
            let (cs, sn) = ((k * c).cos(), (k * c).sin());
            [
                2.0 * cs * h[0],
                2.0 * cs * h[1],
                2.0 * cs * h[2] + Complex64::i() * self.spacing_m * sn * h[1],
            ]
        } else {
            [zero; 3]
        };
        CloseFitSolution::from_parts(
            radiation,
            wave_amplitudes,
            [sway, heave, roll],
            omega,
            &self.water,
        )
    }
}
