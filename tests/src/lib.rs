//! Cross-tool tests of the packaged FMU live here once the FMU exists (issue 3).
