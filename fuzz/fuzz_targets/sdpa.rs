//! SDPA sparse text -> parse -> problem -> compile.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    if let Ok(d) = lmi_dsl::sdpa::parse(text, "fuzz.dat-s") {
        let p = lmi_dsl::sdpa::to_problem(&d, "fuzz.dat-s");
        // The reader bounds the sizes (`sdpa::MAX_PSD_ROWS`); compiling is
        // linear in them, so big (valid) blocks are only compiled up to a
        // budget that keeps each fuzz run short.
        let rows = d.cone_rows();
        if rows <= 100_000 {
            let _ = lmi_dsl::compile::compile(&p);
            let _ = lmi_dsl::sdpa::write(&p);
        }
    }
});
