//! Radiation memory in the time domain (Cummins): retardation functions, a fitted state-space model and a direct-convolution reference.
