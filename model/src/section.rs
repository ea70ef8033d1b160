//! Two-dimensional added mass, damping and wave amplitude ratios of Lewis sections (Ursell-Tasai multipoles) in sway, heave and roll.
