//! Binary data loaders: lmi-dsl's NumPy `.npy` and MATLAB level-5 `.mat`
//! readers, and der-app's column-mapped reading of both, on the same bytes.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(m) = lmi_dsl::data::npy::parse_npy(data, "fuzz.npy") {
        assert!(m.nrows() > 0 && m.ncols() > 0);
    }
    if let Ok(vars) = lmi_dsl::data::mat::parse_mat(data, "fuzz.mat") {
        // The numeric variables write out and read back the same.
        let numeric: Vec<(&str, faer::MatRef<'_, f64>)> = vars
            .iter()
            .filter_map(|(n, m)| m.as_ref().ok().map(|m| (n.as_str(), m.as_ref())))
            .collect();
        let again = lmi_dsl::data::mat::write_mat(&numeric, true);
        let back = lmi_dsl::data::mat::parse_mat(&again, "again.mat").expect("re-read");
        assert_eq!(back.len(), numeric.len());
        for ((_, a), (_, b)) in numeric.iter().zip(&back) {
            let b = b.as_ref().expect("numeric");
            assert_eq!((a.nrows(), a.ncols()), (b.nrows(), b.ncols()));
        }
    }
    let map = der_app::data::columns::ColumnMap::from_flags(&["t=0,i_od=1,i_oq=2,delta=3,v_s=4,omega_s=5".to_string()])
        .expect("a valid map");
    let _ = der_app::data::columns::parse_mapped_npy(data, "fuzz.npy", &map, None);
    let _ = der_app::data::columns::parse_mapped_mat(data, "fuzz.mat", &map, None);
});
