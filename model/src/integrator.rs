//! Time integration of the rigid-body states.
