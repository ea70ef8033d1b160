//! Writes modelDescription.xml, FoilHull_OspModelDescription.xml, index.html, the controller's
//! FoilController_modelDescription.xml and OspSystemStructure.xml into the directory given as
//! the first argument (default: the current directory).

use std::path::PathBuf;

fn main() -> std::io::Result<()> {
    let dir = PathBuf::from(std::env::args().nth(1).unwrap_or_else(|| ".".into()));
    std::fs::create_dir_all(&dir)?;
    std::fs::write(
        dir.join("modelDescription.xml"),
        foilhull_model_description::model_description_xml(),
    )?;
    std::fs::write(
        dir.join("FoilHull_OspModelDescription.xml"),
        foilhull_model_description::osp_model_description_xml(),
    )?;
    std::fs::write(
        dir.join("index.html"),
        foilhull_model_description::documentation_html(),
    )?;
    std::fs::write(
        dir.join("FoilController_modelDescription.xml"),
        foilhull_model_description::controller_model_description_xml(),
    )?;
    std::fs::write(
        dir.join("OspSystemStructure.xml"),
        foilhull_model_description::osp_system_structure_xml(),
    )?;
    println!("GUID {}", foilhull_model_description::guid());
    println!(
        "FoilController GUID {}",
        foilhull_model_description::controller_guid()
    );
    Ok(())
}
