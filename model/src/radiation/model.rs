//! The fitted radiation model of several dofs: [`RadiationModel`] and its quality figures,
//! [`fit_radiation`] (pair classification, order search per pair, passivity of the whole
//! matrix) and [`fit_database`].

use super::fit::{pair_r2, PairSearch};
use super::passivity::{
    enforce_passivity, log_grid, passivity_scan, FitMetric, KernelSet, PassivityReport,
    PASSIVITY_TOLERANCE,
};
use super::realization::KernelRealization;
use super::retardation::estimate_added_mass_infinite;
use super::time_domain::RadiationStateSpace;
use super::{bad_input, check_matrix, check_tables, HighFrequencyTail, RadiationFitOptions};
use crate::error::{ModelError, Result};
use crate::hydrodynamics::HydroDatabase;
use nalgebra::DMatrix;
use num_complex::Complex64;
use std::fmt::Write as _;

/// Fit figures of one (i, j) pair (indices into the model's `dofs`).
#[derive(Debug, Clone, PartialEq)]
pub struct PairQuality {
    pub i: usize,
    pub j: usize,
    /// Number of states (0: negligible pair, no kernel).
    pub order: usize,
    /// R^2 of the reconstructed A_ij(w) on the band (1 for negligible pairs).
    pub r2_added_mass: f64,
    /// R^2 of the reconstructed B_ij(w) on the band.
    pub r2_damping: f64,
    /// R^2 of A_ij(w) of the selected order before the passivity enforcement.
    pub r2_added_mass_before_enforcement: f64,
    /// R^2 of B_ij(w) of the selected order before the passivity enforcement.
    pub r2_damping_before_enforcement: f64,
    /// Both final R^2 (after enforcement) reach the target. When no order up to `max_order`
    /// does, the pair keeps its best order and this is false.
    pub target_met: bool,
    /// Peak |K_ij(jw)| on the band relative to sqrt(peak|K_ii| peak|K_jj|).
    pub relative_magnitude: f64,
    /// The fit is shared with (j, i) (symmetric data).
    pub shared_with_transpose: bool,
}

/// Everything about the quality of a [`RadiationModel`].
#[derive(Debug, Clone, PartialEq)]
pub struct FitQuality {
    pub pairs: Vec<PairQuality>,
    /// The R^2 target of the fit.
    pub r2_target: f64,
    /// Every fitted pair met the target (see [`PairQuality::target_met`]).
    pub targets_met: bool,
    pub passivity: PassivityReport,
    /// Fitted band (rad/s).
    pub band: (f64, f64),
}

/// The fitted radiation model of the `dofs` (indices of the source 6x6 matrices, or 0..n).
#[derive(Debug, Clone, PartialEq)]
pub struct RadiationModel {
    pub dofs: Vec<usize>,
    pub added_mass_infinite: DMatrix<f64>,
    /// kernels[i][j] fits K_ij; None for negligible pairs.
    pub kernels: Vec<Vec<Option<KernelRealization>>>,
    pub quality: FitQuality,
}

impl RadiationModel {
    /// Number of degrees of freedom.
    pub fn size(&self) -> usize {
        self.dofs.len()
    }

    /// Full fitted K(j omega), n x n.
    pub fn frequency_response(&self, omega: f64) -> DMatrix<Complex64> {
        let n = self.size();
        DMatrix::from_fn(n, n, |i, j| {
            self.kernels[i][j]
                .as_ref()
                .map_or(Complex64::new(0.0, 0.0), |k| k.frequency_response(omega))
        })
    }

    /// Reconstructed A(w) = A_inf + Im K(jw)/w.
    pub fn added_mass(&self, omega: f64) -> DMatrix<f64> {
        &self.added_mass_infinite + self.frequency_response(omega).map(|z| z.im / omega)
    }

    /// Reconstructed B(w) = Re K(jw).
    pub fn damping(&self, omega: f64) -> DMatrix<f64> {
        self.frequency_response(omega).map(|z| z.re)
    }

    /// K_ij(t) of the fitted model, n x n.
    pub fn impulse_response(&self, t: f64) -> DMatrix<f64> {
        let n = self.size();
        DMatrix::from_fn(n, n, |i, j| {
            self.kernels[i][j]
                .as_ref()
                .map_or(0.0, |k| k.impulse_response(t))
        })
    }

    /// Total number of states.
    pub fn n_states(&self) -> usize {
        self.kernels
            .iter()
            .flatten()
            .flatten()
            .map(|k| k.order())
            .sum()
    }

    /// The state-space evaluator of this model.
    pub fn state_space(&self) -> RadiationStateSpace {
        RadiationStateSpace::new(self)
    }

    /// Human-readable fit summary.
    pub fn report(&self) -> String {
        let q = &self.quality;
        let mut s = String::new();
        let _ = writeln!(
            s,
            "Radiation fit on {:.4}..{:.4} rad/s, dofs {:?}, {} states",
            q.band.0,
            q.band.1,
            self.dofs,
            self.n_states()
        );
        let _ = writeln!(
            s,
            " pair    order   R2(A)     R2(B)     before enforcement    |K|rel"
        );
        for p in &q.pairs {
            let _ = writeln!(
                s,
                " ({},{})   {:>3}   {:.6}  {:.6}  ({:.6}  {:.6})  {:.2e}{}{}",
                self.dofs[p.i],
                self.dofs[p.j],
                p.order,
                p.r2_added_mass,
                p.r2_damping,
                p.r2_added_mass_before_enforcement,
                p.r2_damping_before_enforcement,
                p.relative_magnitude,
                if p.order == 0 {
                    "  negligible"
                } else if p.shared_with_transpose {
                    "  (= transpose)"
                } else {
                    ""
                },
                if p.target_met { "" } else { "  TARGET NOT MET" }
            );
        }
        let _ = writeln!(
            s,
            "R^2 target {}: {}",
            q.r2_target,
            if q.targets_met {
                "met by every pair".to_string()
            } else {
                format!(
                    "NOT met by {} pair(s), best order kept",
                    q.pairs.iter().filter(|p| !p.target_met).count()
                )
            }
        );
        let pr = &q.passivity;
        let _ = writeln!(
            s,
            "Passivity on {} points {:.2e}..{:.2e} rad/s: worst eig/norm = {:.3e} at {:.4} rad/s \
             (before enforcement {:.3e}, {} iterations): {}",
            pr.grid.2,
            pr.grid.0,
            pr.grid.1,
            pr.worst_relative_eigenvalue,
            pr.at_omega,
            pr.worst_before_enforcement,
            pr.enforcement_iterations,
            if pr.passive { "passive" } else { "NOT passive" }
        );
        s
    }
}

/// Fitted band from the options, clipped to the grid; indices of the grid points inside.
fn fitted_band(omega: &[f64], options: &RadiationFitOptions) -> Result<(f64, f64, Vec<usize>)> {
    let lo = options.omega_min.unwrap_or(omega[0]);
    let hi = options.omega_max.unwrap_or(omega[omega.len() - 1]);
    if !(hi > lo) {
        return Err(crate::error::invalid(
            "RadiationFitOptions.omega_max",
            hi,
            "must exceed omega_min",
        ));
    }
    let idx: Vec<usize> = (0..omega.len())
        .filter(|&k| omega[k] >= lo && omega[k] <= hi)
        .collect();
    if idx.len() < 4 {
        return Err(bad_input(
            "RadiationFitOptions.omega_min/omega_max",
            format!(
                "band {lo}..{hi} rad/s holds {} grid points, needs >= 4",
                idx.len()
            ),
        ));
    }
    Ok((omega[idx[0]], omega[idx[idx.len() - 1]], idx))
}

/// One round of the order search: the selected orders, the kernels after the passivity
/// enforcement, the worst relative eigenvalue before and after it, and the final R^2.
struct EnforcedRound {
    set: KernelSet,
    chosen: Vec<usize>,
    before: (f64, f64),
    after: (f64, f64),
    iterations: usize,
    after_r2: Vec<(f64, f64)>,
}

impl EnforcedRound {
    /// Ranking of rounds: passive first, then the number of pairs meeting the target, then
    /// the worst R^2.
    fn score(&self, target: f64) -> (bool, usize, f64) {
        let met = self
            .after_r2
            .iter()
            .filter(|(a, b)| *a >= target && *b >= target)
            .count();
        let worst = self
            .after_r2
            .iter()
            .map(|(a, b)| a.min(*b))
            .fold(f64::INFINITY, f64::min);
        (self.after.0 >= -PASSIVITY_TOLERANCE, met, worst)
    }
}

/// Fit the radiation model of n dofs from tabulated A(w), B(w) (n x n each) and A_inf.
/// `dofs` of the result are 0..n.
pub fn fit_radiation(
    omega: &[f64],
    added_mass: &[DMatrix<f64>],
    damping: &[DMatrix<f64>],
    added_mass_infinite: &DMatrix<f64>,
    options: &RadiationFitOptions,
) -> Result<RadiationModel> {
    let n = check_tables(omega, added_mass, damping)?;
    check_matrix("added_mass_infinite", added_mass_infinite, n)?;
    options.validate()?;
    let (lo, hi, idx) = fitted_band(omega, options)?;
    let w_band: Vec<f64> = idx.iter().map(|&k| omega[k]).collect();
    let w_ref = (lo * hi).sqrt();
    let column = |tab: &[DMatrix<f64>], i: usize, j: usize| -> Vec<f64> {
        idx.iter().map(|&k| tab[k][(i, j)]).collect()
    };
    let peak = |i: usize, j: usize| -> f64 {
        let (a, b) = (column(added_mass, i, j), column(damping, i, j));
        w_band
            .iter()
            .zip(a.iter().zip(&b))
            .map(|(w, (a, b))| Complex64::new(*b, w * (a - added_mass_infinite[(i, j)])).norm())
            .fold(0.0, f64::max)
    };
    let diag_peaks: Vec<f64> = (0..n).map(|i| peak(i, i)).collect();
    let max_diag = diag_peaks.iter().cloned().fold(0.0, f64::max);

    // Classify the pairs: negligible, shared with the transpose, or fitted (unique index u).
    let mut map: Vec<Vec<Option<usize>>> = vec![vec![None; n]; n];
    let mut searches: Vec<PairSearch> = Vec::new();
    let mut metrics: Vec<FitMetric> = Vec::new();
    let mut pairs = Vec::new();
    for i in 0..n {
        for j in 0..n {
            let reference = if i == j {
                max_diag
            } else {
                let r = (diag_peaks[i] * diag_peaks[j]).sqrt();
                if r > 0.0 {
                    r
                } else {
                    max_diag
                }
            };
            // Diagonal terms are never negligible unless empty (their own reference is 1).
            let rel = if i == j {
                if diag_peaks[i] > 0.0 {
                    1.0
                } else {
                    0.0
                }
            } else if reference > 0.0 {
                peak(i, j) / reference
            } else {
                0.0
            };
            let mut quality = PairQuality {
                i,
                j,
                order: 0,
                r2_added_mass: 1.0,
                r2_damping: 1.0,
                r2_added_mass_before_enforcement: 1.0,
                r2_damping_before_enforcement: 1.0,
                target_met: true,
                relative_magnitude: rel,
                shared_with_transpose: false,
            };
            let negligible = !(rel > 0.0) || (i != j && rel < options.coupling_threshold);
            if !negligible {
                if j < i
                    && map[j][i].is_some()
                    && symmetric_pair(added_mass, damping, added_mass_infinite, i, j)
                {
                    map[i][j] = map[j][i];
                    quality.shared_with_transpose = true;
                } else {
                    let (a, b) = (column(added_mass, i, j), column(damping, i, j));
                    let a_inf = added_mass_infinite[(i, j)];
                    if let Some(search) = PairSearch::new(&w_band, &a, &b, a_inf, w_ref, options) {
                        map[i][j] = Some(searches.len());
                        searches.push(search);
                        metrics.push(FitMetric::new(&w_band, &a, &b, a_inf));
                    }
                }
            }
            pairs.push(quality);
        }
    }

    // Order search per pair, then passivity of the whole matrix. A pair whose R^2 the
    // enforcement pushes below the target moves to its next order that reaches the target,
    // and the enforcement is redone from the unperturbed fits.
    let mut chosen = Vec::with_capacity(searches.len());
    for search in searches.iter_mut() {
        let (order, _) = search
            .select(options.min_order, options.r2_target)?
            .ok_or_else(|| ModelError::Numerical {
                what: "radiation fit".into(),
                reason: "no order gave a finite fit".into(),
            })?;
        chosen.push(order);
    }
    let grid = log_grid(0.01 * lo, 100.0 * hi, options.passivity_points);
    let target = options.r2_target;
    let mut best: Option<EnforcedRound> = None;
    for _round in 0..=options.max_order {
        let unique: Vec<KernelRealization> = searches
            .iter()
            .zip(&chosen)
            .map(|(s, &o)| s.fit(o).map(|f| f.kernel.clone()))
            .collect::<Option<_>>()
            .ok_or_else(|| ModelError::Numerical {
                what: "radiation fit".into(),
                reason: "a selected order has no fit".into(),
            })?;
        let mut set = KernelSet {
            unique,
            metrics: metrics.clone(),
            map: map.clone(),
        };
        let before = passivity_scan(&set.expand(), &grid)?.worst();
        let mut iterations = 0;
        if before.0 < -PASSIVITY_TOLERANCE && options.enforce_passivity {
            iterations = enforce_passivity(&mut set, &grid, (lo, hi), 30)?;
        }
        let after_r2: Vec<(f64, f64)> = searches
            .iter()
            .zip(&set.unique)
            .map(|(s, k)| pair_r2(k, &s.omega, &s.a, &s.b, s.a_inf))
            .collect();
        let after = passivity_scan(&set.expand(), &grid)?.worst();
        let this = EnforcedRound {
            set,
            chosen: chosen.clone(),
            before,
            after,
            iterations,
            after_r2,
        };
        // Pairs whose target the enforcement broke move to their next order reaching it.
        let mut changed = false;
        if iterations > 0 {
            for (u, search) in searches.iter_mut().enumerate() {
                let pre_met = search
                    .fit(chosen[u])
                    .is_some_and(|f| f.r2_a >= target && f.r2_b >= target);
                let (ra, rb) = this.after_r2[u];
                if pre_met && !(ra >= target && rb >= target) {
                    if let Some((order, true)) = search.select(chosen[u] + 1, target)? {
                        chosen[u] = order;
                        changed = true;
                    }
                }
            }
        }
        if best
            .as_ref()
            .is_none_or(|b| this.score(target) > b.score(target))
        {
            best = Some(this);
        }
        if !changed {
            break;
        }
    }
    let EnforcedRound {
        set,
        chosen,
        before,
        after,
        iterations,
        after_r2,
    } = best.ok_or_else(|| ModelError::Numerical {
        what: "radiation fit".into(),
        reason: "no order search round".into(),
    })?;

    // Quality figures per pair (shared pairs copy their transpose).
    for p in pairs.iter_mut() {
        let Some(u) = map[p.i][p.j] else { continue };
        let fit = searches[u].fit(chosen[u]);
        p.order = set.unique[u].order();
        p.r2_added_mass_before_enforcement = fit.map_or(f64::NAN, |f| f.r2_a);
        p.r2_damping_before_enforcement = fit.map_or(f64::NAN, |f| f.r2_b);
        p.r2_added_mass = after_r2[u].0;
        p.r2_damping = after_r2[u].1;
        p.target_met = p.r2_added_mass >= target && p.r2_damping >= target;
    }
    let kernels = set.expand();
    let passive = after.0 >= -PASSIVITY_TOLERANCE;
    Ok(RadiationModel {
        dofs: (0..n).collect(),
        added_mass_infinite: added_mass_infinite.clone(),
        kernels,
        quality: FitQuality {
            targets_met: pairs.iter().all(|p| p.target_met),
            r2_target: target,
            pairs,
            passivity: PassivityReport {
                worst_relative_eigenvalue: after.0,
                at_omega: after.1,
                worst_before_enforcement: before.0,
                enforcement_iterations: iterations,
                passive,
                grid: (grid[0], grid[grid.len() - 1], grid.len()),
            },
            band: (lo, hi),
        },
    })
}

/// K_ji data equal to K_ij data within 1e-9 of their size.
fn symmetric_pair(
    added_mass: &[DMatrix<f64>],
    damping: &[DMatrix<f64>],
    a_inf: &DMatrix<f64>,
    i: usize,
    j: usize,
) -> bool {
    let close = |x: f64, y: f64, s: f64| (x - y).abs() <= 1e-9 * s;
    let sa = added_mass
        .iter()
        .map(|m| m[(i, j)].abs().max(m[(j, i)].abs()))
        .fold(0.0, f64::max)
        .max(a_inf[(i, j)].abs())
        .max(1e-300);
    let sb = damping
        .iter()
        .map(|m| m[(i, j)].abs().max(m[(j, i)].abs()))
        .fold(0.0, f64::max)
        .max(1e-300);
    close(a_inf[(i, j)], a_inf[(j, i)], sa)
        && added_mass.iter().all(|m| close(m[(i, j)], m[(j, i)], sa))
        && damping.iter().all(|m| close(m[(i, j)], m[(j, i)], sb))
}

/// Fit the `dofs` (indices 0..6 of the 6x6 database, e.g. `SHIP_DOFS`) of a database. If the
/// database's A_inf block of those dofs is all zero, A_inf is estimated by Ogilvie's relation
/// ([`estimate_added_mass_infinite`], default tail).
pub fn fit_database(
    db: &HydroDatabase,
    dofs: &[usize],
    options: &RadiationFitOptions,
) -> Result<RadiationModel> {
    if dofs.is_empty() {
        return Err(bad_input("dofs", "is empty"));
    }
    for (k, &d) in dofs.iter().enumerate() {
        if d >= 6 {
            return Err(crate::error::invalid(
                &format!("dofs[{k}]"),
                d as f64,
                "must be a dof index < 6",
            ));
        }
        if dofs[..k].contains(&d) {
            return Err(bad_input("dofs", format!("dof {d} is repeated")));
        }
    }
    let n = dofs.len();
    let sub = |m: &nalgebra::Matrix6<f64>| DMatrix::from_fn(n, n, |i, j| m[(dofs[i], dofs[j])]);
    let a: Vec<DMatrix<f64>> = db.added_mass.iter().map(sub).collect();
    let b: Vec<DMatrix<f64>> = db.damping.iter().map(sub).collect();
    let mut a_inf = sub(&db.added_mass_infinite);
    if a_inf.iter().all(|v| *v == 0.0) {
        a_inf = estimate_added_mass_infinite(&db.omega, &a, &b, HighFrequencyTail::default())?;
    }
    let mut model = fit_radiation(&db.omega, &a, &b, &a_inf, options)?;
    model.dofs = dofs.to_vec();
    Ok(model)
}
