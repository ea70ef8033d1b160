//! The parts of an FMI 2.0 modelDescription.xml an importer needs (identity, default
//! experiment, scalar variables with their causality, variability, initial, type and start),
//! read with quick-xml's event reader. Attribute values are unescaped; unknown elements and
//! attributes are ignored, as the standard allows vendor annotations.

use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;

/// The type element of a scalar variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarKind {
    Real,
    Integer,
    Boolean,
    String,
    Enumeration,
}

/// One `<ScalarVariable>` with its type element's attributes.
#[derive(Debug, Clone, PartialEq)]
pub struct ScalarVariable {
    pub name: String,
    pub value_reference: u32,
    pub kind: VarKind,
    /// FMI 2.0 default: "local".
    pub causality: String,
    /// FMI 2.0 default: "continuous".
    pub variability: String,
    pub initial: Option<String>,
    /// The `start` attribute as written.
    pub start: Option<String>,
    pub unit: Option<String>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub description: Option<String>,
}

impl ScalarVariable {
    /// Whether FMI 2.0 allows fmi2SetXXX on this variable after initialisation
    /// (inputs, and tunable parameters).
    pub fn settable_after_init(&self) -> bool {
        self.causality == "input"
            || (self.causality == "parameter" && self.variability == "tunable")
    }

    /// Whether FMI 2.0 allows fmi2SetXXX on this variable before initialisation
    /// (variables with a start value, except constants and calculated ones).
    pub fn settable_before_init(&self) -> bool {
        self.start.is_some()
            && self.variability != "constant"
            && matches!(self.causality.as_str(), "parameter" | "input")
    }
}

/// The importer's view of a modelDescription.xml.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelDescription {
    pub fmi_version: String,
    pub model_name: String,
    pub guid: String,
    /// `modelIdentifier` of the `<CoSimulation>` element.
    pub model_identifier: String,
    pub default_start_time: Option<f64>,
    pub default_stop_time: Option<f64>,
    pub default_step_size: Option<f64>,
    pub variables: Vec<ScalarVariable>,
}

impl ModelDescription {
    /// Parses the XML text.
    pub fn parse(xml: &str) -> Result<ModelDescription, String> {
        let mut reader = Reader::from_str(xml);
        let mut md = ModelDescription {
            fmi_version: String::new(),
            model_name: String::new(),
            guid: String::new(),
            model_identifier: String::new(),
            default_start_time: None,
            default_stop_time: None,
            default_step_size: None,
            variables: Vec::new(),
        };
        let mut current: Option<ScalarVariable> = None;
        loop {
            let event = reader.read_event().map_err(|e| {
                format!(
                    "modelDescription.xml at byte {}: {e}",
                    reader.buffer_position()
                )
            })?;
            match event {
                Event::Start(ref e) | Event::Empty(ref e) => {
                    let empty = matches!(event, Event::Empty(_));
                    let attrs = attributes(e)?;
                    let get = |k: &str| attrs.iter().find(|(n, _)| n == k).map(|(_, v)| v.clone());
                    match e.name().as_ref() {
                        b"fmiModelDescription" => {
                            md.fmi_version = get("fmiVersion").unwrap_or_default();
                            md.model_name = get("modelName").unwrap_or_default();
                            md.guid = get("guid").unwrap_or_default();
                        }
                        b"CoSimulation" => {
                            md.model_identifier = get("modelIdentifier").unwrap_or_default();
                        }
                        b"DefaultExperiment" => {
                            md.default_start_time = parse_f64(get("startTime"))?;
                            md.default_stop_time = parse_f64(get("stopTime"))?;
                            md.default_step_size = parse_f64(get("stepSize"))?;
                        }
                        b"ScalarVariable" => {
                            let name = get("name").ok_or("ScalarVariable without name")?;
                            let value_reference = get("valueReference")
                                .ok_or_else(|| format!("{name}: no valueReference"))?
                                .parse::<u32>()
                                .map_err(|e| format!("{name}: valueReference: {e}"))?;
                            let sv = ScalarVariable {
                                name,
                                value_reference,
                                kind: VarKind::Real,
                                causality: get("causality").unwrap_or_else(|| "local".into()),
                                variability: get("variability")
                                    .unwrap_or_else(|| "continuous".into()),
                                initial: get("initial"),
                                start: None,
                                unit: None,
                                min: None,
                                max: None,
                                description: get("description"),
                            };
                            if empty {
                                return Err(format!("{}: ScalarVariable without type", sv.name));
                            }
                            current = Some(sv);
                        }
                        tag @ (b"Real" | b"Integer" | b"Boolean" | b"String" | b"Enumeration") => {
                            if let Some(sv) = current.as_mut() {
                                sv.kind = match tag {
                                    b"Real" => VarKind::Real,
                                    b"Integer" => VarKind::Integer,
                                    b"Boolean" => VarKind::Boolean,
                                    b"String" => VarKind::String,
                                    _ => VarKind::Enumeration,
                                };
                                sv.start = get("start");
                                sv.unit = get("unit");
                                sv.min = parse_f64(get("min"))?;
                                sv.max = parse_f64(get("max"))?;
                            }
                        }
                        _ => {}
                    }
                }
                Event::End(ref e) if e.name().as_ref() == b"ScalarVariable" => {
                    if let Some(sv) = current.take() {
                        md.variables.push(sv);
                    }
                }
                Event::Eof => break,
                _ => {}
            }
        }
        if md.guid.is_empty() || md.model_identifier.is_empty() {
            return Err("modelDescription.xml: no guid or no CoSimulation modelIdentifier".into());
        }
        Ok(md)
    }

    /// The variable of a name.
    pub fn variable(&self, name: &str) -> Option<&ScalarVariable> {
        self.variables.iter().find(|v| v.name == name)
    }
}

fn attributes(e: &BytesStart) -> Result<Vec<(String, String)>, String> {
    e.attributes()
        .map(|a| {
            let a = a.map_err(|err| format!("attribute: {err}"))?;
            let key = String::from_utf8_lossy(a.key.as_ref()).into_owned();
            let value = a
                .unescape_value()
                .map_err(|err| format!("attribute {key}: {err}"))?
                .into_owned();
            Ok((key, value))
        })
        .collect()
}

fn parse_f64(s: Option<String>) -> Result<Option<f64>, String> {
    s.map(|s| {
        s.trim()
            .parse::<f64>()
            .map_err(|e| format!("number {s:?}: {e}"))
    })
    .transpose()
}

#[cfg(test)]
mod tests {
    use super::*;

    const XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="M" guid="{1234}" author="a &amp; b">
  <CoSimulation modelIdentifier="Mid" canHandleVariableCommunicationStepSize="true"/>
  <DefaultExperiment startTime="0" stopTime="3600" stepSize="0.05"/>
  <ModelVariables>
    <ScalarVariable name="p" valueReference="1" causality="parameter" variability="fixed">
      <Real start="5.453111111111111" min="0" max="20" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="s" valueReference="2" causality="parameter" variability="fixed">
      <String start="a &lt;b&gt;"/>
    </ScalarVariable>
    <ScalarVariable name="y" valueReference="3">
      <Real/>
    </ScalarVariable>
  </ModelVariables>
</fmiModelDescription>"#;

    #[test]
    fn parses_identity_experiment_and_variables_with_the_standard_defaults() {
        let md = ModelDescription::parse(XML).expect("valid");
        assert_eq!(md.guid, "{1234}");
        assert_eq!(md.model_identifier, "Mid");
        assert_eq!(md.default_stop_time, Some(3600.0));
        assert_eq!(md.default_step_size, Some(0.05));
        assert_eq!(md.variables.len(), 3);
        let p = md.variable("p").expect("p");
        assert_eq!(
            (p.kind, p.min, p.max),
            (VarKind::Real, Some(0.0), Some(20.0))
        );
        assert_eq!(p.start.as_deref(), Some("5.453111111111111"));
        assert_eq!(
            md.variable("s").and_then(|v| v.start.clone()).as_deref(),
            Some("a <b>")
        );
        let y = md.variable("y").expect("y");
        assert_eq!(
            (y.causality.as_str(), y.variability.as_str()),
            ("local", "continuous")
        );
    }

    #[test]
    fn refuses_a_description_without_guid() {
        assert!(ModelDescription::parse("<fmiModelDescription/>").is_err());
    }
}
