//! Frequency-domain solution of the linear ship model (core seed eqs. 7 and 8): RAOs, response spectra, significant amplitudes.
