//! Panel mesh of a hull (quadrilaterals on its Lewis sections) and its export for BEM codes (WAMIT GDF).
