//! Time integration of the rigid-body and memory states: the classical 4th-order Runge-Kutta
//! method with a preallocated workspace, and exact sub-stepping of any communication step.

/// A first-order system y' = f(t, y) of fixed dimension.
pub trait OdeSystem {
    fn dimension(&self) -> usize;
    /// Writes f(t, y) into `dydt`.
    fn derivative(&self, t: f64, y: &[f64], dydt: &mut [f64]);
}

/// Classical RK4 with its stage buffers kept between steps (no allocation per step).
#[derive(Debug, Clone, Default)]
pub struct Rk4 {
    k1: Vec<f64>,
    k2: Vec<f64>,
    k3: Vec<f64>,
    k4: Vec<f64>,
    stage: Vec<f64>,
}

impl Rk4 {
    pub fn new(dimension: usize) -> Self {
        let z = vec![0.0; dimension];
        Self {
            k1: z.clone(),
            k2: z.clone(),
            k3: z.clone(),
            k4: z.clone(),
            stage: z,
        }
    }

    fn resize(&mut self, n: usize) {
        for v in [
            &mut self.k1,
            &mut self.k2,
            &mut self.k3,
            &mut self.k4,
            &mut self.stage,
        ] {
            v.resize(n, 0.0);
        }
    }

    /// One RK4 step of length h from (t, y), in place.
    pub fn step<S: OdeSystem + ?Sized>(&mut self, system: &S, t: f64, y: &mut [f64], h: f64) {
        self.resize(y.len());
        system.derivative(t, y, &mut self.k1);
        axpy(&mut self.stage, y, 0.5 * h, &self.k1);
        system.derivative(t + 0.5 * h, &self.stage, &mut self.k2);
        axpy(&mut self.stage, y, 0.5 * h, &self.k2);
        system.derivative(t + 0.5 * h, &self.stage, &mut self.k3);
        axpy(&mut self.stage, y, h, &self.k3);
        system.derivative(t + h, &self.stage, &mut self.k4);
        for (i, yi) in y.iter_mut().enumerate() {
            *yi += h / 6.0 * (self.k1[i] + 2.0 * (self.k2[i] + self.k3[i]) + self.k4[i]);
        }
    }
}

/// out = y + a k.
fn axpy(out: &mut [f64], y: &[f64], a: f64, k: &[f64]) {
    for ((o, yi), ki) in out.iter_mut().zip(y).zip(k) {
        *o = yi + a * ki;
    }
}

/// Number of equal sub-steps, none longer than `max_step`, that cover `interval` exactly.
pub fn substep_count(interval: f64, max_step: f64) -> usize {
    let n = (interval / max_step * (1.0 - 1e-12)).ceil();
    if n.is_finite() && n >= 1.0 {
        n as usize
    } else {
        1
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Undamped oscillator x'' = -w^2 x.
    struct Oscillator {
        omega: f64,
    }

    impl OdeSystem for Oscillator {
        fn dimension(&self) -> usize {
            2
        }
        fn derivative(&self, _t: f64, y: &[f64], dydt: &mut [f64]) {
            dydt[0] = y[1];
            dydt[1] = -self.omega * self.omega * y[0];
        }
    }

    fn error_after_one_period(h: f64) -> f64 {
        let sys = Oscillator { omega: 1.0 };
        let mut rk = Rk4::new(2);
        let mut y = [1.0, 0.0];
        let period = std::f64::consts::TAU;
        let n = substep_count(period, h);
        let dt = period / n as f64;
        for i in 0..n {
            rk.step(&sys, i as f64 * dt, &mut y, dt);
        }
        ((y[0] - 1.0).powi(2) + y[1].powi(2)).sqrt()
    }

    #[test]
    fn fourth_order_convergence_on_an_oscillator() {
        let e1 = error_after_one_period(0.1);
        let e2 = error_after_one_period(0.05);
        let order = (e1 / e2).log2();
        assert!((order - 4.0).abs() < 0.2, "observed order {order}");
    }

    #[test]
    fn substeps_cover_the_interval_exactly() {
        assert_eq!(substep_count(0.05, 0.01), 5);
        assert_eq!(substep_count(0.051, 0.01), 6);
        assert_eq!(substep_count(1e-6, 0.01), 1);
        assert_eq!(substep_count(10.0, 0.01), 1000);
    }
}
