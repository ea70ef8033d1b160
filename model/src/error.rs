//! Typed errors of the physics library. Every public constructor validates its inputs and
//! returns one of these instead of panicking or producing NaN.

use std::fmt;

#[derive(Debug, Clone, PartialEq)]
pub enum ModelError {
    /// A numeric parameter is NaN, infinite or outside its admissible range.
    InvalidParameter {
        name: String,
        value: f64,
        reason: String,
    },
    /// A structured input (table, array, string) is inconsistent.
    InvalidInput { name: String, reason: String },
    /// A file is missing, unreadable, truncated or corrupt.
    File {
        path: String,
        line: Option<usize>,
        problem: String,
    },
    /// A numerical procedure failed (singular matrix, fit that did not converge...).
    Numerical { what: String, reason: String },
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ModelError::InvalidParameter {
                name,
                value,
                reason,
            } => write!(f, "parameter {name} = {value}: {reason}"),
            ModelError::InvalidInput { name, reason } => write!(f, "{name}: {reason}"),
            ModelError::File {
                path,
                line: Some(line),
                problem,
            } => write!(f, "{path}:{line}: {problem}"),
            ModelError::File {
                path,
                line: None,
                problem,
            } => write!(f, "{path}: {problem}"),
            ModelError::Numerical { what, reason } => write!(f, "{what}: {reason}"),
        }
    }
}

impl std::error::Error for ModelError {}

pub type Result<T> = std::result::Result<T, ModelError>;

pub fn invalid(name: &str, value: f64, reason: &str) -> ModelError {
    ModelError::InvalidParameter {
        name: name.to_string(),
        value,
        reason: reason.to_string(),
    }
}

/// The value must be finite.
pub fn finite(name: &str, value: f64) -> Result<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(invalid(name, value, "must be a finite number"))
    }
}

/// The value must be finite and > 0.
pub fn positive(name: &str, value: f64) -> Result<f64> {
    finite(name, value)?;
    if value > 0.0 {
        Ok(value)
    } else {
        Err(invalid(name, value, "must be > 0"))
    }
}

/// The value must be finite and >= 0.
pub fn non_negative(name: &str, value: f64) -> Result<f64> {
    finite(name, value)?;
    if value >= 0.0 {
        Ok(value)
    } else {
        Err(invalid(name, value, "must be >= 0"))
    }
}

/// The value must be finite and in [lo, hi].
pub fn in_range(name: &str, value: f64, lo: f64, hi: f64) -> Result<f64> {
    finite(name, value)?;
    if (lo..=hi).contains(&value) {
        Ok(value)
    } else {
        Err(invalid(name, value, &format!("must be in [{lo}, {hi}]")))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn checks_name_the_parameter() {
        let e = positive("wave.Hs", -1.0).unwrap_err();
        assert!(e.to_string().contains("wave.Hs"));
        assert!(finite("x", f64::NAN).is_err());
        assert!(finite("x", f64::INFINITY).is_err());
        assert!(non_negative("x", 0.0).is_ok());
        assert!(in_range("x", 2.0, 0.0, 1.0).is_err());
        assert!(in_range("x", f64::NAN, 0.0, 1.0).is_err());
    }
}
