//! FMI 2.0 Co-Simulation C boundary of FoilHull. Not yet implemented: see issue 3.
