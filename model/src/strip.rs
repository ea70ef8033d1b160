//! Strip theory at forward speed (Salvesen-Tuck-Faltinsen): the hull's HydroDatabase from its sections.
