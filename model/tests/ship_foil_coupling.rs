//! Foils attached to the time-domain ship (issue 4, two-way coupling), checked against
//! independent numbers: the frequency-domain ship with the seed's linear wing terms
//! (`foil_linear::rao_with_wings`) in the linear limit, the bare ship for a vanishing foil,
//! the ship's energy balance, and bad input.

mod common;

use common::*;
use foilhull_model::foil::{Foil, FoilOptions, Planform};
use foilhull_model::foil_linear::{rao_with_wings, LinearFoilOptions, LinearWing, UnsteadyModel};
use foilhull_model::frequency_domain::rao;
use foilhull_model::ship::{
    FoilPitch, PitchReference, Ship, ShipDefinition, ShipFoil, TimeDomainOptions,
};
use foilhull_model::water::Water;
use foilhull_model::waves::{SeaState, WaveField};
use num_complex::Complex64;
use std::f64::consts::PI;

/// Linear-theory section options: 3D factor, no stall, no drag, no free-surface factor.
fn linear_foil_options() -> FoilOptions {
    FoilOptions {
        stall: false,
        viscous_drag: false,
        free_surface: false,
        ..FoilOptions::default()
    }
}

/// The seed's horizontal wing on the time-domain ship.
fn seed_wing(pitch: FoilPitch, options: FoilOptions, rotation_terms: bool) -> ShipFoil {
    let wing = LinearWing::seed_horizontal();
    ShipFoil {
        foil: Foil::naca0012(Planform::seed_horizontal(), options).unwrap(),
        pivot_m: [wing.x_m, wing.y_m, wing.z_m],
        pitch,
        rotation_terms,
    }
}

fn regular_waves(def: &ShipDefinition, amplitude: f64, omega: f64) -> WaveField {
    let sea = SeaState::Regular {
        amplitude_m: amplitude,
        period_s: 2.0 * PI / omega,
        heading_rad: PI,
    };
    WaveField::new(&sea, &Water::default(), def.speed_m_s, 20.0).unwrap()
}

/// Steady heave and pitch amplitudes per unit wave amplitude (complex, e^{+i w_e t}).
fn steady_heave_pitch(foils: Vec<ShipFoil>, omega: f64, amplitude: f64) -> [Complex64; 2] {
    let (def, model) = seed_ship();
    let waves = regular_waves(def, amplitude, omega);
    let we = waves.components()[0].omega_encounter_rad_s;
    let opts = TimeDomainOptions {
        solver_step_s: 0.02,
        ..TimeDomainOptions::default()
    };
    let mut s = Ship::with_foils(def, model, waves, opts, foils).unwrap();
    let period = 2.0 * PI / we;
    let settle = (150.0 / period).ceil() * period;
    let window = (30.0 / period).ceil() * period;
    let dt = period / 64.0;
    let mut heave = Vec::new();
    let mut pitch = Vec::new();
    while s.time_s() < settle + window - 1e-9 {
        s.advance(dt).unwrap();
        if s.time_s() > settle + 1e-9 {
            let x = s.displacement();
            heave.push((s.time_s(), x[1]));
            pitch.push((s.time_s(), x[3]));
        }
    }
    [
        harmonic(&heave, we) / amplitude,
        harmonic(&pitch, we) / amplitude,
    ]
}

fn relative_error(a: Complex64, b: Complex64) -> f64 {
    (a - b).norm() / b.norm()
}

#[test]
fn linear_limit_matches_the_frequency_domain_ship_with_the_seed_wing() {
    let (def, _) = seed_ship();
    let length = def.hull.length_m;
    // Full sweep in release; two frequencies in debug (whole file < ~20 s).
    let (ratios, ws): (&[f64], &[f64]) = if cfg!(debug_assertions) {
        (&[1.1, 2.5], &[0.5])
    } else {
        (&[0.8, 1.1, 1.4, 1.8, 2.5, 4.0], &[0.5, 0.0])
    };
    let mut worst_exact = 0.0f64;
    println!("w    lambda/L  dof    |TD|/A      |FD exact|  |FD qs|    |TD bare|  |FD bare|  err_exact  err_qs  err_bare  err_rot");
    for &w in ws {
        for &r in ratios {
            let omega = omega_for(r, length);
            let td = steady_heave_pitch(
                vec![seed_wing(
                    FoilPitch::Active {
                        w,
                        wave_corrected: true,
                        reference: PitchReference::Hull,
                    },
                    linear_foil_options(),
                    false,
                )],
                omega,
                0.05,
            );
            let td_rot = steady_heave_pitch(
                vec![seed_wing(
                    FoilPitch::Active {
                        w,
                        wave_corrected: true,
                        reference: PitchReference::Hull,
                    },
                    linear_foil_options(),
                    true,
                )],
                omega,
                0.05,
            );
            let bare = steady_heave_pitch(Vec::new(), omega, 0.05);
            let wing = LinearWing {
                pitch_control_w: w,
                ..LinearWing::seed_horizontal()
            };
            let strips = Planform::seed_horizontal().strips;
            let exact = LinearFoilOptions {
                unsteady: UnsteadyModel::Exact,
                strips,
                ..LinearFoilOptions::default()
            };
            let qs = LinearFoilOptions {
                strips,
                ..LinearFoilOptions::default()
            };
            let fd_e = rao_with_wings(def, &[wing], &exact, omega, PI)
                .unwrap()
                .rao
                .motion;
            let fd_q = rao_with_wings(def, &[wing], &qs, omega, PI)
                .unwrap()
                .rao
                .motion;
            let fd_b = rao(def, omega, PI).unwrap().motion;
            let wavenumber = 2.0 * PI / (r * length);
            for (k, (d, name)) in [(1usize, "heave"), (3, "pitch")].iter().enumerate() {
                // A response below 5% of its natural scale (the wave amplitude for heave, the
                // slope kA for pitch; heave at lambda/L = 0.8 is 3% of A) is judged by its error
                // relative to that scale, as in ship_time_vs_frequency.
                let scale = if *d == 1 { 1.0 } else { wavenumber };
                let judged = if fd_e[*d].norm() >= 0.05 * scale {
                    relative_error(td[k], fd_e[*d])
                } else {
                    (td[k] - fd_e[*d]).norm() / scale
                };
                let e_exact = relative_error(td[k], fd_e[*d]);
                let e_qs = relative_error(td[k], fd_q[*d]);
                let e_bare = relative_error(bare[k], fd_b[*d]);
                let e_rot = relative_error(td_rot[k], fd_e[*d]);
                println!(
                    "{w:.1}  {r:6.2}    {name:5}  {:.4e}  {:.4e}  {:.4e}  {:.4e}  {:.4e}  {:7.4}  {:7.4}  {:7.4}  {:7.4}",
                    td[k].norm(),
                    fd_e[*d].norm(),
                    fd_q[*d].norm(),
                    bare[k].norm(),
                    fd_b[*d].norm(),
                    e_exact,
                    e_qs,
                    e_bare,
                    e_rot
                );
                worst_exact = worst_exact.max(judged);
            }
        }
    }
    println!("worst complex error vs FD (exact Theodorsen/Sears, scale rule): {worst_exact:.4}");
    assert!(worst_exact < 0.02, "worst {worst_exact}");
}

#[test]
fn a_vanishing_foil_reproduces_the_bare_ship() {
    let (def, model) = seed_ship();
    let omega = omega_for(1.2, def.hull.length_m);
    // Small and chi tiny (the Wagner lag rate 2U/c b_2 must stay within RK4's stability at
    // the solver step, hence a 5 cm chord rather than a vanishing one).
    let tiny = Planform {
        span_m: 1e-2,
        chord_root_m: 0.05,
        chord_tip_m: 0.05,
        ..Planform::seed_horizontal()
    };
    let options = FoilOptions {
        chi: 1e-6,
        ..linear_foil_options()
    };
    let foil = ShipFoil::new(
        Foil::naca0012(tiny, options).unwrap(),
        [15.0, 0.0, -3.6],
        FoilPitch::Active {
            w: 0.5,
            wave_corrected: true,
            reference: PitchReference::Hull,
        },
    );
    // One explicit step for both: the automatic one follows the tiny foil's fast lag and
    // would compare two integrations as well as two ships.
    let opts = TimeDomainOptions {
        solver_step_s: 0.01,
        ..TimeDomainOptions::default()
    };
    let mut bare = Ship::new(def, model, regular_waves(def, 1.0, omega), opts).unwrap();
    let mut with =
        Ship::with_foils(def, model, regular_waves(def, 1.0, omega), opts, vec![foil]).unwrap();
    let mut worst = 0.0f64;
    for _ in 0..200 {
        bare.advance(0.2).unwrap();
        with.advance(0.2).unwrap();
        for (a, b) in bare.displacement().iter().zip(with.displacement()) {
            worst = worst.max((a - b).abs());
        }
    }
    let heave_scale = bare.displacement()[1].abs().max(0.1);
    println!("largest displacement difference over 40 s: {worst:.3e} (heave ~ {heave_scale:.3})");
    assert!(worst < 1e-6 * heave_scale, "{worst}");
    assert_eq!(with.foil_count(), 1);
    // Only the 0.02 kg added-mass force of the 1 cm strip is left: |m_a a sin(theta)| ~ 1e-3 N.
    assert!(with.foil_outputs().unwrap()[0].thrust_n.abs() < 0.1);
}

/// Ship energy balance in a steady regular wave: the power the ship's motion delivers to the
/// foil (-Q . xd, from the foil forces) equals what the ship's own budget leaves for it,
/// mean(F_exc . xd) - mean(mu . xd) - mean(xd . B_visc . xd) (the speed terms are skew or
/// symmetric and do no mean work; the kinetic and potential energies are periodic).
#[test]
fn power_balance_over_a_long_regular_wave_run() {
    let (def, model) = seed_ship();
    let omega = omega_for(1.2, def.hull.length_m);
    let waves = regular_waves(def, 0.5, omega);
    let we = waves.components()[0].omega_encounter_rad_s;
    let foil = ShipFoil::new(
        Foil::naca0012(Planform::seed_horizontal(), FoilOptions::default()).unwrap(),
        [15.0, 0.0, -3.6],
        FoilPitch::Active {
            w: 0.5,
            wave_corrected: true,
            reference: PitchReference::Hull,
        },
    );
    let opts = TimeDomainOptions {
        solver_step_s: 0.02,
        ..TimeDomainOptions::default()
    };
    let mut s = Ship::with_foils(def, model, waves, opts, vec![foil]).unwrap();
    let period = 2.0 * PI / we;
    let settle = (100.0 / period).ceil() * period;
    let n_periods = if cfg!(debug_assertions) { 10 } else { 40 };
    let per_period = 64;
    let dt = period / per_period as f64;
    while s.time_s() < settle - 1e-9 {
        s.advance(dt).unwrap();
    }
    s.reset_foil_averages();
    let b = def.viscous_damping;
    let dofs = foilhull_model::dof::SHIP_DOFS;
    // Trapezoid rule over whole periods (spectrally accurate for periodic signals).
    let (mut exc, mut mem, mut visc, mut ship_p) = (0.0, 0.0, 0.0, 0.0);
    for _ in 0..n_periods * per_period {
        s.advance(dt).unwrap();
        let v = s.velocity();
        let fe = s.excitation_force();
        let mu = s.memory_force();
        exc += (0..4).map(|i| fe[i] * v[i]).sum::<f64>();
        mem += (0..4).map(|i| mu[i] * v[i]).sum::<f64>();
        visc += (0..4)
            .flat_map(|i| (0..4).map(move |j| (i, j)))
            .map(|(i, j)| v[i] * b[(dofs[i], dofs[j])] * v[j])
            .sum::<f64>();
        ship_p += s.foil_outputs().unwrap()[0].ship_power_w;
    }
    let n = (n_periods * per_period) as f64;
    let (exc, mem, visc, ship_p) = (exc / n, mem / n, visc / n, ship_p / n);
    let out = s.foil_outputs().unwrap()[0];
    let budget = exc - mem - visc;
    let u = def.speed_m_s;
    let thrust_power = out.mean_thrust_n * u;
    let dissipated =
        out.mean_actuation_power_w + out.mean_ship_power_w + out.mean_wave_power_w - thrust_power;
    println!(
        "excitation {exc:.1} W, radiated {mem:.1} W, viscous {visc:.1} W -> left for the foil {budget:.1} W"
    );
    println!(
        "foil: ship power sampled {ship_p:.1} W, integrated {:.1} W; actuation {:.1} W, wave {:.1} W, thrust {:.1} N (power {thrust_power:.1} W), dissipated (wake + drag) {dissipated:.1} W",
        out.mean_ship_power_w, out.mean_actuation_power_w, out.mean_wave_power_w, out.mean_thrust_n
    );
    let err = (ship_p - budget).abs() / budget.abs();
    let err_int = (out.mean_ship_power_w - ship_p).abs() / ship_p.abs();
    println!("ship energy balance error {err:.2e}, sampled vs integrated {err_int:.2e}");
    assert!(ship_p > 0.0 && out.mean_thrust_n > 0.0);
    assert!(err < 0.02, "{err}");
    assert!(err_int < 0.01, "{err_int}");
    // Second law: the foil's wake and drag take energy, they do not give it.
    assert!(dissipated > 0.0, "{dissipated}");
}

#[test]
fn bad_foils_are_rejected_with_their_names() {
    let (def, model) = seed_ship();
    let waves = || regular_waves(def, 0.1, 0.8);
    let opts = TimeDomainOptions::default();
    let good = || {
        seed_wing(
            FoilPitch::Active {
                w: 0.5,
                wave_corrected: true,
                reference: PitchReference::Hull,
            },
            FoilOptions::default(),
            true,
        )
    };
    let err = |f: ShipFoil| {
        Ship::with_foils(def, model, waves(), opts, vec![f])
            .expect_err("must fail")
            .to_string()
    };
    let e = err(ShipFoil {
        pitch: FoilPitch::Active {
            w: 1.5,
            wave_corrected: true,
            reference: PitchReference::Hull,
        },
        ..good()
    });
    assert!(e.contains("foil[1].w"), "{e}");
    let e = err(ShipFoil {
        pitch: FoilPitch::Active {
            w: f64::NAN,
            wave_corrected: true,
            reference: PitchReference::Hull,
        },
        ..good()
    });
    assert!(e.contains("foil[1].w"), "{e}");
    let e = err(ShipFoil {
        pitch: FoilPitch::Fixed { angle_rad: 2.0 },
        ..good()
    });
    assert!(e.contains("foil[1].neutralPitch"), "{e}");
    let e = err(ShipFoil {
        pivot_m: [15.0, f64::INFINITY, -3.6],
        ..good()
    });
    assert!(e.contains("foil[1].y"), "{e}");
    let fresh = FoilOptions {
        density_kg_m3: 1000.0,
        ..FoilOptions::default()
    };
    let e = err(seed_wing(
        FoilPitch::Active {
            w: 0.5,
            wave_corrected: true,
            reference: PitchReference::Hull,
        },
        fresh,
        true,
    ));
    assert!(e.contains("foil[1].density"), "{e}");
    // The second foil is named as such.
    let e = Ship::with_foils(
        def,
        model,
        waves(),
        opts,
        vec![
            good(),
            ShipFoil {
                pivot_m: [f64::NAN, 0.0, -3.6],
                ..good()
            },
        ],
    )
    .expect_err("must fail")
    .to_string();
    assert!(e.contains("foil[2].x"), "{e}");
}
