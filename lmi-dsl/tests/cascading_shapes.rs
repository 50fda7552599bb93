//! Cascading shape errors: when one contradiction makes the shapes of the
//! enclosing operations wrong too, only the root cause is reported (with a
//! count of the errors it explains); independent errors are all reported.

use lmi_dsl::diagnostics::SourceFile;

fn errors(text: &str) -> Vec<String> {
    let file = SourceFile::new("c.lmi", text);
    match lmi_dsl::front::front_text(file, 1e-6) {
        Ok(_) => panic!("accepted:\n{text}"),
        Err((f, d)) => d
            .iter()
            .map(|d| {
                let (l, c) = f.line_col(d.primary.span.start);
                format!("{l}:{c} {} | {}", d.message, d.notes.join(" | "))
            })
            .collect(),
    }
}

#[test]
fn a_wrong_product_is_reported_not_the_sums_built_on_it() {
    // A is 3 x 3, P is 2 x 2: both products fail; the two sums and the
    // square check only repeat it.
    let e = errors("data A : 3 x 3\nvar P : sym(2)\nsubject to\n  A' * P + P * A + I <= 0\n");
    assert_eq!(e.len(), 2, "{e:#?}");
    assert!(
        e[0].starts_with("4:3 the inner dimensions of `*` differ"),
        "{e:#?}"
    );
    assert!(e[0].contains("3 further shape error(s)"), "{e:#?}");
    assert!(
        e[1].starts_with("4:12 the inner dimensions of `*` differ"),
        "{e:#?}"
    );
    assert!(!e[1].contains("further"), "{e:#?}");
}

#[test]
fn the_root_comes_first_inside_a_block() {
    // The wrong product sits inside a block: the block layout error it
    // causes is not reported.
    let e = errors("data A : 3 x 2\nvar P : sym(3)\nsubject to\n  [A * P, P; P, -P] <= 0\n");
    assert_eq!(e.len(), 1, "{e:#?}");
    assert!(
        e[0].starts_with("4:4 the inner dimensions of `*` differ"),
        "{e:#?}"
    );
}

#[test]
fn independent_errors_are_all_reported() {
    // Two constraints, each with its own error: both are reported.
    let e = errors("data A : 3 x 3\nvar P : sym(2)\nsubject to\n  A * P <= 0\n  P + A >= 0\n");
    assert_eq!(e.len(), 2, "{e:#?}");
    assert!(e[0].starts_with("4:3") && e[1].starts_with("5:3"), "{e:#?}");
}
