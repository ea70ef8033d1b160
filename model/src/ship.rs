//! The time-domain 4-DOF ship (sway, heave, roll, pitch).
