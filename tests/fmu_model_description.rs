//! The committed modelDescription/modelDescription.xml is exactly what the code generates, so a
//! change of the variable table shows in review. To accept a change, regenerate it with
//! `SLOSH_BLESS=1 cargo test --release --test fmu_model_description`.

use std::path::Path;

#[test]
fn committed_model_description_matches_the_generated_one() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("modelDescription/modelDescription.xml");
    let generated = slosh::fmi::model_description::model_description();
    if std::env::var_os("SLOSH_BLESS").is_some() {
        std::fs::write(&path, &generated).unwrap();
    }
    let committed = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        committed == generated,
        "{} differs from the generated model description; if the change is intended, run SLOSH_BLESS=1 cargo test --release --test fmu_model_description",
        path.display()
    );
}
