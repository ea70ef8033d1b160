//! Reader of hydrodynamic databases in WAMIT format (.1, .3, .hst), as Capytaine exports them.
