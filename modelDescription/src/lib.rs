//! The single table of FoilHull's FMU variables and everything generated from it. Everything
//! that names a variable — the modelDescription.xml generator, the value-reference dispatch of
//! the `fmu` crate, the HTML documentation and the OSP model description — reads this table;
//! nothing is written twice.
//!
//! Each variable carries a `Key`, the meaning the FMU dispatches on, so value references are
//! assigned here and only here.
//!
//! - [`model_description_xml`] gives FMI 2.0 `modelDescription.xml` (serde + quick-xml).
//! - [`guid`] gives `{8-4-4-4-12}`, a hash of the description and of the model/fmu sources.
//! - [`documentation_html`] gives `documentation/index.html`.
//! - [`osp_model_description_xml`] gives `FoilHull_OspModelDescription.xml` (OSP-IS 1.0).
//! - [`controller_variables`] and [`controller_model_description_xml`]: the same for the
//!   second FMU, `FoilController.fmu` (the foils' pitch controller).
//! - [`osp_system_structure_xml`] gives `OspSystemStructure.xml`, the OSP system that closes
//!   the loop between the two.

mod controller;
mod guid;
mod html;
mod osp;
mod system;
pub mod table;
mod xml;

pub use controller::{
    controller_guid, controller_key_index, controller_model_description_xml, controller_variable,
    controller_variables, ControllerKey, WingIn, WingOut, CONTROLLER_IDENTIFIER,
    CONTROLLER_STEP_SIZE_S, CONTROLLER_WINGS,
};
pub use guid::{fnv1a_128, fnv1a_128_of, guid, guid_of, uuid_text, SOURCE_FINGERPRINT};
pub use html::{documentation_html, escape as escape_html};
pub use osp::{osp_model_description_xml, OSP_NAMESPACE};
pub use system::{
    osp_system_structure_xml, system_connections, CONTROLLER_INSTANCE, OSP_SYSTEM_NAMESPACE,
    SHIP_INSTANCE,
};
pub use table::{
    foil_value_reference, key_index, unit_definition, units, variable, variable_index, variables,
    BaseUnitExponents, Causality, DisplayUnit, FoilOut, FoilParam, Initial, Key, Start,
    UnitDefinition, VarType, Variability, Variable, DEFAULT_SPRING_STIFFNESS,
    FOILS_TOTAL_THRUST_VR, FOIL_PITCH_COMMAND_K, FOIL_SLOTS, MAX_FOIL_PITCH_RAD,
};
pub use xml::{
    model_description_xml, DEFAULT_START_TIME_S, DEFAULT_STEP_SIZE_S, DEFAULT_STOP_TIME_S,
    LOG_CATEGORIES, MODEL_IDENTIFIER,
};
