//! The single table of FMU variables. Not yet implemented: see issue 3.
