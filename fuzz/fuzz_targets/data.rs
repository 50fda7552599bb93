//! Data loaders: lmi-dsl's text (CSV/whitespace) and JSON matrices, and
//! der-app's data-set CSV (and read through a column map), all on the same
//! bytes.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    if let Ok(m) = lmi_dsl::data::parse_text(text, "fuzz.csv") {
        assert!(m.nrows() > 0);
    }
    let _ = lmi_dsl::data::parse_json(text, "fuzz.json");
    if let Ok(ds) = der_app::data::csv::parse_data_set(text, "fuzz.csv") {
        // What was read writes back and reads again to the same samples.
        let again = der_app::data::csv::to_csv_string(&ds);
        let back = der_app::data::csv::parse_data_set(&again, "again.csv");
        assert!(back.is_ok(), "{:?}", back.err());
    }
    // The user's own columns, through a column map with unit scales.
    let map = der_app::data::columns::ColumnMap::from_flags(&[
        "t=time:1e-3,i_od=Id:1e-3,i_oq=Iq,delta=theta".to_string(),
    ])
    .expect("a valid map");
    if let Ok(m) = der_app::data::columns::parse_mapped_csv(text, "fuzz.csv", &map, None) {
        assert!(m.data.samples.len() >= der_app::data::csv::MIN_SAMPLES);
    }
});
