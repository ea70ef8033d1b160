//! Discretised irregular seas of `waves`: energy, statistics of simulated records, seeds,
//! encounter frequencies and directional spreading.

use foilhull_model::water::Water;
use foilhull_model::waves::{spreading_density, SeaState, Spectrum, WaveField};
use std::f64::consts::PI;

const HEAD: f64 = PI;
/// Seed ship speed 10.6 kn.
const SPEED: f64 = 5.45;

fn bretschneider() -> Spectrum {
    Spectrum::Bretschneider {
        hs_m: 5.0,
        tp_s: 11.0,
    }
}

fn jonswap() -> Spectrum {
    Spectrum::Jonswap {
        hs_m: 5.0,
        tp_s: 11.0,
        gamma: Some(3.3),
    }
}

#[test]
fn default_helpers_use_200_components() {
    let sea = SeaState::long_crested(bretschneider(), HEAD, 1);
    assert_eq!(field(&sea, 0.0).components().len(), 200);
    let sea = SeaState::short_crested(bretschneider(), HEAD, 4.0, 1);
    assert_eq!(field(&sea, 0.0).components().len(), 200);
}

fn long_crested(spectrum: Spectrum, components: usize, seed: u64) -> SeaState {
    SeaState::LongCrested {
        spectrum,
        heading_rad: HEAD,
        components,
        seed,
    }
}

fn field(sea: &SeaState, speed: f64) -> WaveField {
    WaveField::new(sea, &Water::default(), speed, 0.0).unwrap()
}

/// Independent midpoint quadrature of w^n S over [a, b].
fn band_moment(spectrum: &Spectrum, a: f64, b: f64, n: i32) -> f64 {
    let s = spectrum.density_fn();
    let m = 200_000;
    let h = (b - a) / m as f64;
    (0..m)
        .map(|i| {
            let w = a + (i as f64 + 0.5) * h;
            s(w) * w.powi(n)
        })
        .sum::<f64>()
        * h
}

#[test]
fn discrete_moments_match_the_spectrum() {
    for spectrum in [bretschneider(), jonswap()] {
        let f = field(&long_crested(spectrum, 200, 7), 0.0);
        let (lo, hi) = spectrum.band();
        let w_min = f
            .components()
            .iter()
            .map(|c| c.omega_rad_s)
            .fold(f64::MAX, f64::min);
        let w_max = f
            .components()
            .iter()
            .map(|c| c.omega_rad_s)
            .fold(0.0, f64::max);
        assert!(w_min >= lo && w_max <= hi);
        let m0_band = band_moment(&spectrum, lo, hi, 0);
        // The band holds >= 99.5 % of the energy (analytic m0 of the spectrum).
        let fraction = m0_band / spectrum.moment(0);
        assert!(fraction >= 0.995, "band holds {fraction}");
        // m0 of the components is the band energy (bin energies are exact integrals).
        let m0 = f.discrete_moment(0);
        assert!((m0 / m0_band - 1.0).abs() < 1e-6, "m0 {m0} vs {m0_band}");
        // Higher moments depend on where the jittered frequencies fall: within 0.5 %.
        for n in [1, 2] {
            let mn = f.discrete_moment(n);
            let exact = band_moment(&spectrum, lo, hi, n);
            assert!((mn / exact - 1.0).abs() < 0.005, "m{n}: {mn} vs {exact}");
        }
        println!(
            "band fraction {fraction:.5}, m0 ratio {:.3e}",
            m0 / m0_band - 1.0
        );
    }
}

fn record(f: &WaveField, duration_s: f64, dt: f64) -> Vec<f64> {
    let n = (duration_s / dt).round() as usize;
    (0..n)
        .map(|i| f.elevation(0.0, 0.0, i as f64 * dt))
        .collect()
}

fn hs_of_record(eta: &[f64]) -> f64 {
    let n = eta.len() as f64;
    let mean = eta.iter().sum::<f64>() / n;
    let var = eta.iter().map(|e| (e - mean) * (e - mean)).sum::<f64>() / n;
    4.0 * var.sqrt()
}

#[test]
fn three_hour_records_have_the_input_hs() {
    for (name, spectrum) in [("Bretschneider", bretschneider()), ("JONSWAP", jonswap())] {
        for speed in [0.0, SPEED] {
            let f = field(&long_crested(spectrum, 200, 2013), speed);
            let hs = hs_of_record(&record(&f, 10_800.0, 0.25));
            println!("{name} U = {speed}: Hs from 3 h record {hs:.4} m (input 5)");
            assert!((hs / 5.0 - 1.0).abs() < 0.03, "{name} U {speed}: Hs {hs}");
        }
    }
}

#[test]
fn same_seed_same_sea_different_seed_different_sea() {
    let a = field(&long_crested(jonswap(), 200, 42), SPEED);
    let b = field(&long_crested(jonswap(), 200, 42), SPEED);
    let c = field(&long_crested(jonswap(), 200, 43), SPEED);
    assert_eq!(a.components(), b.components());
    let ra = record(&a, 200.0, 0.5);
    let rb = record(&b, 200.0, 0.5);
    let rc = record(&c, 200.0, 0.5);
    assert!(ra.iter().zip(&rb).all(|(x, y)| x.to_bits() == y.to_bits()));
    let differs = ra
        .iter()
        .zip(&rc)
        .filter(|(x, y)| (*x - *y).abs() > 1e-3)
        .count();
    assert!(differs > ra.len() / 2);
    // The stream is pinned (ChaCha8Rng::seed_from_u64, explicit 53-bit floats, libm): the
    // first component of seed 42 and one elevation, bit for bit, as produced when written.
    let c0 = a.components()[0];
    println!(
        "seed 42 component 0: w {:e} a {:e} phase {:e}; eta(0,0,123.4) {:e}",
        c0.omega_rad_s,
        c0.amplitude_m,
        c0.phase_rad,
        a.elevation(0.0, 0.0, 123.4)
    );
    assert_eq!(c0.omega_rad_s, 3.909570587684908e-1);
    assert_eq!(c0.amplitude_m, 6.718212760440946e-2);
    assert_eq!(c0.phase_rad, 5.970756479261842e0);
    assert_eq!(a.elevation(0.0, 0.0, 123.4), 1.5812770366610847e0);
}

#[test]
fn jittered_frequencies_do_not_repeat_the_sea() {
    let spectrum = bretschneider();
    let n = 200;
    let f = field(&long_crested(spectrum, n, 5), 0.0);
    let (lo, hi) = spectrum.band();
    let dw = (hi - lo) / n as f64;
    // Off the uniform grid: jitter spreads over the bins.
    let off: Vec<f64> = f
        .components()
        .iter()
        .enumerate()
        .map(|(j, c)| (c.omega_rad_s - lo) / dw - j as f64)
        .collect();
    assert!(off.iter().all(|&u| (0.0..1.0).contains(&u)));
    let mean = off.iter().sum::<f64>() / n as f64;
    let var = off.iter().map(|u| (u - mean) * (u - mean)).sum::<f64>() / n as f64;
    assert!((var - 1.0 / 12.0).abs() < 0.03, "jitter variance {var}");
    // An equally spaced sea would repeat itself exactly after 2 pi / dw (correlation 1).
    let period = 2.0 * PI / dw;
    let (mut c, mut v0, mut v1) = (0.0, 0.0, 0.0);
    for i in 0..4000 {
        let t = i as f64 * 0.5;
        let (e0, e1) = (f.elevation(0.0, 0.0, t), f.elevation(0.0, 0.0, t + period));
        c += e0 * e1;
        v0 += e0 * e0;
        v1 += e1 * e1;
    }
    let corr = c / (v0 * v1).sqrt();
    assert!(corr.abs() < 0.5, "correlation after {period} s: {corr}");
}

#[test]
fn encounter_frequency_rises_in_head_and_falls_in_following_seas() {
    let g = 9.81;
    for (heading, sign) in [(PI, 1.0), (0.0, -1.0)] {
        let sea = SeaState::Regular {
            amplitude_m: 1.0,
            period_s: 8.0,
            heading_rad: heading,
        };
        let f = field(&sea, SPEED);
        let c = f.components()[0];
        let w = 2.0 * PI / 8.0;
        assert_eq!(c.omega_rad_s, w);
        assert_eq!(c.wavenumber_rad_m, w * w / g);
        let expected = w + sign * w * w / g * SPEED;
        assert!((c.omega_encounter_rad_s - expected).abs() < 1e-14);
        // The elevation at the ship origin oscillates at w_e.
        let te = 2.0 * PI / c.omega_encounter_rad_s.abs();
        for t in [0.3, 1.7, 5.2] {
            let d = f.elevation(0.0, 0.0, t + te) - f.elevation(0.0, 0.0, t);
            assert!(d.abs() < 1e-12);
        }
    }
    // Following seas faster than the ship pass it from behind: w_e < 0 when k U > w.
    let sea = SeaState::Regular {
        amplitude_m: 1.0,
        period_s: 3.0,
        heading_rad: 0.0,
    };
    let c = field(&sea, SPEED).components()[0];
    assert!(c.omega_encounter_rad_s < 0.0);
}

#[test]
fn short_crested_directional_energy_follows_cos2s() {
    let s = 8.0;
    let theta0 = 2.5;
    let n = 20_000;
    let sea = SeaState::ShortCrested {
        spectrum: jonswap(),
        heading_rad: theta0,
        spreading_s: s,
        components: n,
        seed: 11,
    };
    let f = field(&sea, 0.0);
    let comps = f.components();
    let m0 = f.discrete_moment(0);
    let long = field(&long_crested(jonswap(), n, 11), 0.0);
    assert!((m0 / long.discrete_moment(0) - 1.0).abs() < 1e-12);
    let shares: Vec<f64> = comps
        .iter()
        .map(|c| 0.5 * c.amplitude_m * c.amplitude_m / m0)
        .collect();
    let max_share = shares.iter().cloned().fold(0.0, f64::max);
    // Energy per sector vs m0 * P(sector) from an independent quadrature of D: energy
    // stratification bounds the error by the two slices cut at the sector ends.
    let sectors = 16;
    let width = 2.0 * PI / sectors as f64;
    let mut energy = vec![0.0; sectors];
    for (c, e) in comps.iter().zip(&shares) {
        let u = c.heading_rad - theta0;
        assert!(u.abs() <= PI);
        let i = (((u + PI) / width) as usize).min(sectors - 1);
        energy[i] += e;
    }
    for (i, e) in energy.iter().enumerate() {
        let a = -PI + i as f64 * width;
        let m = 2000;
        let p: f64 = (0..m)
            .map(|q| spreading_density(s, a + (q as f64 + 0.5) * width / m as f64))
            .sum::<f64>()
            * width
            / m as f64;
        assert!(
            (e - p).abs() <= 2.0 * max_share + 1e-6,
            "sector {i}: energy {e} vs {p} (largest share {max_share})"
        );
    }
    // Energy-weighted circular moments vs E cos(m u) = s(s-1)..(s-m+1) / ((s+1)..(s+m)).
    let cos_moment = |m: usize| {
        (0..m)
            .map(|i| (s - i as f64) / (s + 1.0 + i as f64))
            .product::<f64>()
    };
    let (mut c1, mut c2, mut s1) = (0.0, 0.0, 0.0);
    for (c, e) in comps.iter().zip(&shares) {
        let u = c.heading_rad - theta0;
        c1 += e * u.cos();
        s1 += e * u.sin();
        c2 += e * (2.0 * u).cos();
    }
    println!(
        "E cos u {c1:.6} (exact {:.6}), E cos 2u {c2:.6} ({:.6}), E sin u {s1:.2e}, largest share {max_share:.2e}",
        cos_moment(1),
        cos_moment(2)
    );
    assert!((c1 - cos_moment(1)).abs() < 1e-3);
    assert!((c2 - cos_moment(2)).abs() < 1e-3);
    assert!(s1.abs() < 1e-3);
}

#[test]
fn short_crested_directions_follow_cos2s_with_200_components() {
    // The default N: directional energy still within 2 largest shares per sector.
    let s = 2.0;
    let sea = SeaState::ShortCrested {
        spectrum: bretschneider(),
        heading_rad: HEAD,
        spreading_s: s,
        components: 200,
        seed: 99,
    };
    let f = field(&sea, SPEED);
    let m0 = f.discrete_moment(0);
    let shares: Vec<f64> = f
        .components()
        .iter()
        .map(|c| 0.5 * c.amplitude_m * c.amplitude_m / m0)
        .collect();
    let max_share = shares.iter().cloned().fold(0.0, f64::max);
    let mut c1 = 0.0;
    let mut ahead = 0.0; // energy within +-90 deg of the mean direction
    for (c, e) in f.components().iter().zip(&shares) {
        let u = c.heading_rad - HEAD;
        c1 += e * u.cos();
        if u.abs() < 0.5 * PI {
            ahead += e;
        }
    }
    // P(|u| < pi/2) for s = 2 by quadrature of D.
    let m = 20_000;
    let h = PI / m as f64;
    let p: f64 = (0..m)
        .map(|q| spreading_density(s, -0.5 * PI + (q as f64 + 0.5) * h))
        .sum::<f64>()
        * h;
    println!("s = 2, N = 200: E cos u {c1:.4} (exact {:.4}), within 90 deg {ahead:.4} (exact {p:.4}), largest share {max_share:.4}", s / (s + 1.0));
    assert!((ahead - p).abs() <= 2.0 * max_share);
    assert!((c1 - s / (s + 1.0)).abs() < 0.02);
}

#[test]
fn short_crested_sea_varies_across_the_crest() {
    // A long-crested head sea is the same on every line x = const; a short-crested one is not.
    let long = field(&long_crested(bretschneider(), 200, 3), 0.0);
    let short = field(
        &SeaState::ShortCrested {
            spectrum: bretschneider(),
            heading_rad: HEAD,
            spreading_s: 2.0,
            components: 200,
            seed: 3,
        },
        0.0,
    );
    let (mut dl, mut ds) = (0.0f64, 0.0f64);
    for i in 0..200 {
        let t = i as f64;
        dl = dl.max((long.elevation(0.0, 0.0, t) - long.elevation(0.0, 50.0, t)).abs());
        ds = ds.max((short.elevation(0.0, 0.0, t) - short.elevation(0.0, 50.0, t)).abs());
    }
    assert!(dl < 1e-9);
    assert!(ds > 0.5);
}

#[test]
fn the_largest_component_count_is_accepted() {
    let sea = SeaState::ShortCrested {
        spectrum: jonswap(),
        heading_rad: HEAD,
        spreading_s: 10.0,
        components: foilhull_model::waves::MAX_COMPONENTS,
        seed: 8,
    };
    let f = field(&sea, SPEED);
    assert_eq!(f.components().len(), 100_000);
    let (lo, hi) = jonswap().band();
    let m0_band = band_moment(&jonswap(), lo, hi, 0);
    assert!((f.discrete_moment(0) / m0_band - 1.0).abs() < 1e-6);
    assert!(f.elevation(0.0, 0.0, 10.0).is_finite());
}
