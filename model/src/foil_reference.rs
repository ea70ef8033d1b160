//! The classical 2D references for the time-domain foil and the harnesses that measure the
//! foil against them (shared by `tests/foil_theory.rs` and the validation dossier): a 1 m
//! chord strip, rigid plunge and pitch inputs, a steady harmonic run (lift phasor and the
//! period means of thrust, input power and wake power), Wagner's and Kuessner's step
//! responses, and Theodorsen's lift (Theodorsen 1935, with any C(k)).

use crate::error::Result;
use crate::foil::{Arrangement, Foil, FoilInput, FoilOptions, GustPath, Planform, StripInput};
use num_complex::Complex64;
use std::f64::consts::PI;

/// One 2D strip: chord 1 m, span 1 m, no sweep, the pitch axis at `pivot` chord fraction.
pub fn unit_section(pivot: f64, options: FoilOptions) -> Result<Foil> {
    let p = Planform {
        arrangement: Arrangement::Horizontal,
        span_m: 1.0,
        chord_root_m: 1.0,
        chord_tip_m: 1.0,
        sweep_rad: 0.0,
        pivot_fraction: pivot,
        thickness_ratio: 0.12,
        strips: 1,
    };
    Foil::naca0012(p, options)
}

/// The input of a single deep strip at speed `u` with plunge h and pitch theta (each as value,
/// rate, acceleration: h up, theta nose up) and a vertical gust `w_wave`.
pub fn rigid_input(u: f64, h: (f64, f64, f64), th: (f64, f64, f64), w_wave: f64) -> FoilInput {
    FoilInput {
        speed_m_s: u,
        pitch_rad: th.0,
        pitch_rate_rad_s: th.1,
        pitch_acceleration_rad_s2: th.2,
        strips: vec![StripInput {
            normal_displacement_m: h.0,
            normal_velocity_m_s: h.1,
            normal_acceleration_m_s2: h.2,
            wave_velocity_n_m_s: w_wave,
            submergence_m: f64::INFINITY,
            ..StripInput::default()
        }],
    }
}

/// A steady harmonic run's results: the lift's complex amplitude (N per metre of span,
/// e^{+i w t}) and the means over one period of thrust, input power and wake power.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HarmonicResponse {
    pub lift_n: Complex64,
    pub thrust_n: f64,
    pub power_w: f64,
    pub wake_power_w: f64,
}

/// The linear 2D section (`FoilOptions::linear_2d` in water of density `rho`) in harmonic
/// plunge h = Re(h0 e^{iwt}) and pitch theta = Re(th0 e^{iwt}) at reduced frequency
/// k = w b / U (U = 1 m/s, c = 1 m), after 160 chord lengths of travel, 400 steps a period.
pub fn harmonic_response(
    rho: f64,
    k: f64,
    pivot: f64,
    h0: Complex64,
    th0: Complex64,
) -> Result<HarmonicResponse> {
    let (u, b) = (1.0, 0.5);
    let w = k * u / b;
    let period = 2.0 * PI / w;
    let n_per = 400;
    let dt = period / n_per as f64;
    let settle = (160.0 / period).ceil() as usize;
    let foil = unit_section(pivot, FoilOptions::linear_2d(rho))?;
    let motion = |t: f64| {
        let e = Complex64::from_polar(1.0, w * t);
        let iw = Complex64::new(0.0, w);
        let h = (h0 * e, h0 * e * iw, h0 * e * iw * iw);
        let th = (th0 * e, th0 * e * iw, th0 * e * iw * iw);
        rigid_input(
            u,
            (h.0.re, h.1.re, h.2.re),
            (th.0.re, th.1.re, th.2.re),
            0.0,
        )
    };
    let mut x = foil.initial_state();
    let mut t = 0.0;
    let mut prev = motion(0.0);
    let (mut lift, mut thrust, mut power, mut wake) = (Complex64::new(0.0, 0.0), 0.0, 0.0, 0.0);
    for n in 0..(settle + 1) * n_per {
        let next = motion(t + dt);
        foil.advance_states(&mut x, &prev, &next, dt)?;
        t += dt;
        prev = next;
        if n >= settle * n_per {
            let f = foil.evaluate(&x, &prev)?;
            lift += f.normal_force_n * Complex64::from_polar(1.0, -w * t);
            thrust += f.thrust_n;
            power += f.power_input_w;
            wake += f.wake_power_w;
        }
    }
    let np = n_per as f64;
    Ok(HarmonicResponse {
        lift_n: lift * 2.0 / np,
        thrust_n: thrust / np,
        power_w: power / np,
        wake_power_w: wake / np,
    })
}

/// Theodorsen's lift per span (h up, theta nose up, about the axis at `pivot` chord fraction)
/// with a given C(k), U = 1 m/s, c = 1 m, in water of density `rho`.
pub fn theodorsen_lift(
    rho: f64,
    k: f64,
    pivot: f64,
    h0: Complex64,
    th0: Complex64,
    c: Complex64,
) -> Complex64 {
    let (u, b) = (1.0, 0.5);
    let a = 2.0 * pivot - 1.0;
    let iw = Complex64::new(0.0, k * u / b);
    let nc = PI * rho * b * b * (-iw * iw * h0 + u * iw * th0 - b * a * iw * iw * th0);
    let circ = 2.0 * PI * rho * u * b * c * (-iw * h0 + u * th0 + b * (0.5 - a) * iw * th0);
    nc + circ
}

/// Circulatory lift after a step in the 3/4-chord downwash (Wagner) or a sharp-edged gust
/// (Kuessner), over pi rho U c w0, at reduced times `s_values` (increasing).
pub fn step_response(rho: f64, gust: GustPath, s_values: &[f64]) -> Result<Vec<f64>> {
    let u = 2.0;
    let w0 = 1e-4 * u;
    let mut options = FoilOptions::linear_2d(rho);
    options.gust_path = gust;
    let foil = unit_section(0.25, options)?;
    let inp = match gust {
        GustPath::Wagner => rigid_input(u, (0.0, -w0, 0.0), (0.0, 0.0, 0.0), 0.0),
        GustPath::Kuessner => rigid_input(u, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), w0),
    };
    let mut x = foil.initial_state();
    let mut s_now = 0.0;
    let mut out = Vec::with_capacity(s_values.len());
    for &s in s_values {
        let dt = (s - s_now) * 0.5 / u;
        foil.advance_states(&mut x, &inp, &inp, dt)?;
        s_now = s;
        let f = foil.evaluate(&x, &inp)?;
        out.push(f.lift_n / (PI * rho * u * w0));
    }
    Ok(out)
}
