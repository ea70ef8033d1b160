//! Assembles FoilHull.fmu. Not yet implemented: see issue 3.
fn main() {
    eprintln!("packaging: FoilHull.fmu is not built yet (issue 3); run the model's default scenario instead:");
    eprintln!("  cargo run --release -p foilhull-model --example default_scenario");
    std::process::exit(1);
}
