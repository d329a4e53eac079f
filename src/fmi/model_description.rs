//! `modelDescription.xml`, written from the variable table in the element order of the FMI 2.0
//! schema.

use super::variables::{Causality, VARIABLES, Variability, Variable};
use super::{GUID, LOG_CATEGORIES, MODEL_IDENTIFIER};
use std::fmt::Write;

/// Each unit the table uses, with its SI base-unit exponents (kg, m, s, rad).
const UNITS: &[(&str, [i32; 4])] = &[
    ("m", [0, 1, 0, 0]),
    ("s", [0, 0, 1, 0]),
    ("m/s", [0, 1, -1, 0]),
    ("m/s2", [0, 1, -2, 0]),
    ("m2/s", [0, 2, -1, 0]),
    ("kg/m3", [1, -3, 0, 0]),
    ("N", [1, 1, -2, 0]),
    ("N/m", [1, 0, -2, 0]),
    ("N.m", [1, 2, -2, 0]),
    ("J", [1, 2, -2, 0]),
    ("rad", [0, 0, 0, 1]),
    ("rad/s", [0, 0, -1, 1]),
    ("rad/s2", [0, 0, -2, 1]),
];

pub fn model_description() -> String {
    let mut xml = String::new();
    xml.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        xml,
        "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"{MODEL_IDENTIFIER}\" guid=\"{GUID}\" description=\"{}\" generationTool=\"slosh {}\" variableNamingConvention=\"structured\" numberOfEventIndicators=\"0\">",
        escape(env!("CARGO_PKG_DESCRIPTION")),
        env!("CARGO_PKG_VERSION")
    );
    let _ = writeln!(
        xml,
        "  <CoSimulation modelIdentifier=\"{MODEL_IDENTIFIER}\" canHandleVariableCommunicationStepSize=\"true\" canInterpolateInputs=\"true\" maxOutputDerivativeOrder=\"0\" canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"true\" canNotUseMemoryManagementFunctions=\"true\"/>"
    );
    unit_definitions(&mut xml);
    xml.push_str("  <LogCategories>\n");
    for (name, description) in LOG_CATEGORIES {
        let _ = writeln!(xml, "    <Category name=\"{name}\" description=\"{}\"/>", escape(description));
    }
    xml.push_str("  </LogCategories>\n");
    xml.push_str("  <DefaultExperiment startTime=\"0\" stopTime=\"0.1\" stepSize=\"0.001\"/>\n");
    xml.push_str("  <ModelVariables>\n");
    for (index, v) in VARIABLES.iter().enumerate() {
        scalar_variable(&mut xml, index + 1, v);
    }
    xml.push_str("  </ModelVariables>\n");
    model_structure(&mut xml);
    xml.push_str("</fmiModelDescription>\n");
    xml
}

fn unit_definitions(xml: &mut String) {
    xml.push_str("  <UnitDefinitions>\n");
    for (name, exponents) in UNITS {
        let mut base = String::new();
        for (attribute, exponent) in ["kg", "m", "s", "rad"].into_iter().zip(exponents) {
            if *exponent != 0 {
                let _ = write!(base, " {attribute}=\"{exponent}\"");
            }
        }
        let _ = writeln!(xml, "    <Unit name=\"{name}\"><BaseUnit{base}/></Unit>");
    }
    xml.push_str("  </UnitDefinitions>\n");
}

/// `index` is the variable's 1-based position, by which ModelStructure refers to it.
fn scalar_variable(xml: &mut String, index: usize, v: &Variable) {
    let causality = match v.causality {
        Causality::Parameter => "parameter",
        Causality::Input => "input",
        Causality::Output => "output",
    };
    let variability = match v.variability {
        Variability::Fixed => "fixed",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    };
    let initial = v.initial().map(|i| format!(" initial=\"{i}\"")).unwrap_or_default();
    let _ = writeln!(
        xml,
        "    <!-- {index} --><ScalarVariable name=\"{}\" valueReference=\"{}\" description=\"{}\" causality=\"{causality}\" variability=\"{variability}\"{initial}>",
        v.name,
        v.value_reference,
        escape(v.description)
    );
    let mut attributes = String::new();
    let mut add = |name: &str, value: Option<String>| {
        if let Some(value) = value {
            let _ = write!(attributes, " {name}=\"{}\"", escape(&value));
        }
    };
    add("unit", v.unit.map(str::to_owned));
    let (min, max) = v.range();
    add("min", min.map(|x| x.to_string()));
    add("max", max.map(|x| x.to_string()));
    add("start", v.start());
    let _ = writeln!(xml, "      <{}{attributes}/>", v.type_name());
    xml.push_str("    </ScalarVariable>\n");
}

/// Every output is an output and an initial unknown (all are calculated at initialisation).
fn model_structure(xml: &mut String) {
    let outputs: Vec<usize> =
        VARIABLES.iter().enumerate().filter(|(_, v)| v.causality == Causality::Output).map(|(i, _)| i + 1).collect();
    xml.push_str("  <ModelStructure>\n");
    for element in ["Outputs", "InitialUnknowns"] {
        let _ = writeln!(xml, "    <{element}>");
        for index in &outputs {
            let _ = writeln!(xml, "      <Unknown index=\"{index}\"/>");
        }
        let _ = writeln!(xml, "    </{element}>");
    }
    xml.push_str("  </ModelStructure>\n");
}

pub fn escape(text: &str) -> String {
    text.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}
