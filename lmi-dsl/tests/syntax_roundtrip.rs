//! Parser and printer: precedence, matrix literals versus block matrices,
//! line continuation, and `parse(print(spec)) == spec` on generated trees.

use lmi_dsl::syntax::ast::*;
use lmi_dsl::syntax::{parse, parse_expr, print};
use proptest::prelude::*;

#[path = "support/switches.rs"]
mod switches;
use switches::proptest_cases;

fn sp() -> Span {
    Span::default()
}

fn e(kind: ExprKind) -> Expr {
    Expr::new(kind, sp())
}

fn name(n: &str) -> Expr {
    e(ExprKind::Name(n.into()))
}

fn bin(op: BinOp, a: Expr, b: Expr) -> Expr {
    e(ExprKind::Binary {
        op,
        lhs: Box::new(a),
        rhs: Box::new(b),
    })
}

#[test]
fn precedence_of_minus_product_and_transpose() {
    // -A * B' + C  ==  ((-A) * (B')) + C
    let got = parse_expr("-A * B' + C").unwrap();
    let want = bin(
        BinOp::Add,
        bin(
            BinOp::Mul,
            e(ExprKind::Neg(Box::new(name("A")))),
            e(ExprKind::Transpose(Box::new(name("B")))),
        ),
        name("C"),
    );
    assert_eq!(got, want);
    // a - b - c is left-associative
    let got = parse_expr("a - b - c").unwrap();
    assert_eq!(
        got,
        bin(BinOp::Sub, bin(BinOp::Sub, name("a"), name("b")), name("c"))
    );
    // (A * B)' keeps the parentheses' grouping
    let got = parse_expr("(A * B)'").unwrap();
    assert_eq!(
        got,
        e(ExprKind::Transpose(Box::new(bin(
            BinOp::Mul,
            name("A"),
            name("B")
        ))))
    );
}

#[test]
fn numbers_with_exponents() {
    assert_eq!(parse_expr("1e-3").unwrap(), e(ExprKind::Num(1e-3)));
    assert_eq!(parse_expr("2.5E+2").unwrap(), e(ExprKind::Num(250.0)));
    assert_eq!(parse_expr(".5").unwrap(), e(ExprKind::Num(0.5)));
}

#[test]
fn matrix_literals_and_blocks() {
    // Spaces separate numbers; a minus glued to a number is its sign.
    assert_eq!(
        parse_expr("[1 -2; 3 4]").unwrap(),
        e(ExprKind::Literal(vec![vec![1.0, -2.0], vec![3.0, 4.0]]))
    );
    assert_eq!(
        parse_expr("[1, 0\n 0, 1]").unwrap(),
        e(ExprKind::Literal(vec![vec![1.0, 0.0], vec![0.0, 1.0]]))
    );
    // With a space after it, the minus is an operator: one entry, 1 - 2.
    assert_eq!(
        parse_expr("[1 - 2]").unwrap(),
        e(ExprKind::Block(vec![vec![bin(
            BinOp::Sub,
            e(ExprKind::Num(1.0)),
            e(ExprKind::Num(2.0))
        )]]))
    );
    let got = parse_expr("[P, 0;\n 0, I]").unwrap();
    assert_eq!(
        got,
        e(ExprKind::Block(vec![
            vec![name("P"), e(ExprKind::Num(0.0))],
            vec![e(ExprKind::Num(0.0)), e(ExprKind::Identity)]
        ]))
    );
}

#[test]
fn statements_lines_and_comments() {
    let src = "# header\n\ndim n = 2   # two states\ndata A : n x n\nparam w = -1e-3\nvar P, Q : sym(n)\nsubject to\n  lyap: A' * P +\n        P * A < 0\n\n  # a comment line\n  P >= 0 for all R, S\nminimize trace(P)\noutput K = inv(P)\n";
    let spec = parse(src).unwrap();
    assert_eq!(spec.items.len(), 7);
    let Item::SubjectTo(s) = &spec.items[4] else {
        panic!("expected subject to, got {:?}", spec.items[4])
    };
    assert_eq!(s.constraints.len(), 2);
    assert_eq!(s.constraints[0].label.as_ref().unwrap().name, "lyap");
    assert_eq!(s.constraints[0].relation.op, RelOp::Lt);
    assert_eq!(s.constraints[1].for_all.len(), 2);
    let Item::Param(p) = &spec.items[2] else {
        panic!()
    };
    assert_eq!(p.value, -1e-3);
    // Spans point into the source.
    let c = &s.constraints[0];
    assert_eq!(&src[c.span.range()], "lyap: A' * P +\n        P * A < 0");
}

#[test]
fn robust_forms_parse() {
    let src = "uncertain R : p x q where R * R' <= DR * DR'\nuncertain S = E * D where D * D' <= DD * DD'\nsubject to\n  He((X1 - R) * Y) + F' * inv(S) * F <= 0 for all R\n";
    let spec = parse(src).unwrap();
    let Item::Uncertain(u) = &spec.items[1] else {
        panic!()
    };
    assert!(u.def.is_some() && u.bound.is_some() && u.shape.is_none());
    assert_eq!(parse(&print(&spec)).unwrap(), spec);
}

#[test]
fn syntax_errors_are_located() {
    let err = parse("var P : sym(2)\nsubject to\n  P >\n").unwrap_err();
    assert_eq!(err.message, "syntax error");
    // The right side may start on the next line, so the error is there.
    assert_eq!(
        err.primary.span.start,
        "var P : sym(2)\nsubject to\n  P >\n".len()
    );
    assert_eq!(err.primary.message, "unexpected end of file");
    let err = parse("dim n = 2\nvariable P : sym(n)\n").unwrap_err();
    assert_eq!(err.primary.span.start, 10);
    assert_eq!(err.primary.span.end, 18);
    assert!(err.notes[0].contains("a statement"), "{:?}", err.notes);
}

#[test]
fn worked_specs_print_canonically() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../specs");
    let mut n = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|x| x == "lmi") {
            let text = std::fs::read_to_string(&path).unwrap();
            let spec = parse(&text).unwrap_or_else(|d| panic!("{}: {d:?}", path.display()));
            let printed = print(&spec);
            let again = parse(&printed).unwrap();
            assert_eq!(again, spec, "{}", path.display());
            assert_eq!(print(&again), printed, "printing is idempotent");
            n += 1;
        }
    }
    assert!(n >= 4);
}

// ------------------------------------------------------------------ proptest

const KEYWORDS: &[&str] = &[
    "dim",
    "data",
    "param",
    "var",
    "uncertain",
    "subject",
    "to",
    "minimize",
    "maximize",
    "output",
    "where",
    "for",
    "all",
    "I",
];

fn ident_name() -> impl Strategy<Value = String> {
    "[a-zA-Z_][a-zA-Z0-9_]{0,3}".prop_filter("not a keyword", |s| !KEYWORDS.contains(&s.as_str()))
}

fn ident() -> impl Strategy<Value = Ident> {
    ident_name().prop_map(|name| Ident { name, span: sp() })
}

fn number() -> impl Strategy<Value = f64> {
    prop_oneof![
        (0u32..100).prop_map(f64::from),
        (1u32..1000).prop_map(|k| f64::from(k) / 16.0),
        (1u32..100, -12i32..20).prop_map(|(m, x)| f64::from(m) * 10f64.powi(x)),
    ]
}

fn signed() -> impl Strategy<Value = f64> {
    (number(), any::<bool>()).prop_map(|(v, neg)| if neg { -v } else { v })
}

fn literal() -> impl Strategy<Value = Vec<Vec<f64>>> {
    (1usize..3, 1usize..4)
        .prop_flat_map(|(r, c)| prop::collection::vec(prop::collection::vec(signed(), c), r))
}

fn is_numeric(e: &Expr) -> bool {
    match &e.kind {
        ExprKind::Num(_) => true,
        ExprKind::Neg(a) => matches!(a.kind, ExprKind::Num(_)),
        _ => false,
    }
}

fn expr() -> impl Strategy<Value = Expr> {
    let leaf = prop_oneof![
        number().prop_map(|v| e(ExprKind::Num(v))),
        ident_name().prop_map(|n| e(ExprKind::Name(n))),
        Just(e(ExprKind::Identity)),
        literal().prop_map(|l| e(ExprKind::Literal(l))),
    ];
    leaf.prop_recursive(4, 32, 4, |inner| {
        prop_oneof![
            inner.clone().prop_map(|a| e(ExprKind::Neg(Box::new(a)))),
            inner
                .clone()
                .prop_map(|a| e(ExprKind::Transpose(Box::new(a)))),
            (
                prop_oneof![
                    Just(BinOp::Add),
                    Just(BinOp::Sub),
                    Just(BinOp::Mul),
                    Just(BinOp::Div)
                ],
                inner.clone(),
                inner.clone()
            )
                .prop_map(|(op, a, b)| bin(op, a, b)),
            (ident(), prop::collection::vec(inner.clone(), 0..3))
                .prop_map(|(func, args)| e(ExprKind::Call { func, args })),
            (inner.clone(), index_range(), index_range()).prop_map(|(a, rows, cols)| e(
                ExprKind::Index {
                    base: Box::new(a),
                    rows,
                    cols
                }
            )),
            (1usize..3, 1usize..3)
                .prop_flat_map(move |(r, c)| prop::collection::vec(
                    prop::collection::vec(inner.clone(), c),
                    r
                ))
                // An all-number block reads back as a matrix literal.
                .prop_filter("not all numbers", |rows| !rows
                    .iter()
                    .flatten()
                    .all(is_numeric))
                .prop_map(|rows| e(ExprKind::Block(rows))),
        ]
    })
}

/// `:`, `i` or `lo:hi` of an index `X[rows, cols]`.
fn index_range() -> impl Strategy<Value = IndexRange> {
    prop_oneof![
        Just(IndexRange::All),
        dim_expr().prop_map(IndexRange::One),
        (dim_expr(), dim_expr()).prop_map(|(a, b)| IndexRange::Span(a, b)),
    ]
}

fn dim_expr() -> impl Strategy<Value = DimExpr> {
    let leaf = prop_oneof![
        (0u64..50).prop_map(|v| DimExpr {
            kind: DimExprKind::Lit(v),
            span: sp()
        }),
        ident_name().prop_map(|n| DimExpr {
            kind: DimExprKind::Name(n),
            span: sp()
        }),
    ];
    leaf.prop_recursive(3, 8, 2, |inner| {
        (0u8..3, inner.clone(), inner).prop_map(|(k, a, b)| {
            let (a, b) = (Box::new(a), Box::new(b));
            let kind = match k {
                0 => DimExprKind::Add(a, b),
                1 => DimExprKind::Sub(a, b),
                _ => DimExprKind::Mul(a, b),
            };
            DimExpr { kind, span: sp() }
        })
    })
}

fn shape() -> impl Strategy<Value = ShapeExpr> {
    (dim_expr(), dim_expr()).prop_map(|(rows, cols)| ShapeExpr {
        rows,
        cols,
        span: sp(),
    })
}

fn rel_op() -> impl Strategy<Value = RelOp> {
    prop_oneof![
        Just(RelOp::Eq),
        Just(RelOp::Le),
        Just(RelOp::Ge),
        Just(RelOp::Lt),
        Just(RelOp::Gt),
        Just(RelOp::ElemLe),
        Just(RelOp::ElemGe),
    ]
}

fn relation() -> impl Strategy<Value = Relation> {
    (expr(), rel_op(), expr()).prop_map(|(lhs, op, rhs)| Relation {
        lhs,
        op,
        op_span: sp(),
        rhs,
        span: sp(),
    })
}

fn constraint() -> impl Strategy<Value = Constraint> {
    (
        prop::option::of(ident()),
        relation(),
        prop::collection::vec(ident(), 0..3),
    )
        .prop_map(|(label, relation, for_all)| Constraint {
            label,
            relation,
            for_all,
            span: sp(),
        })
}

fn var_type() -> impl Strategy<Value = VarType> {
    prop_oneof![
        Just(VarType::Scalar),
        dim_expr().prop_map(VarType::Sym),
        dim_expr().prop_map(VarType::Diag),
        (dim_expr(), dim_expr()).prop_map(|(m, n)| VarType::Mat(m, n)),
    ]
}

fn item() -> impl Strategy<Value = Item> {
    prop_oneof![
        (ident(), prop::option::of(dim_expr())).prop_map(|(name, value)| Item::Dim(DimDecl {
            name,
            value,
            span: sp()
        })),
        (ident(), prop::option::of(shape()), prop::option::of(expr())).prop_map(
            |(name, shape, value)| Item::Data(DataDecl {
                name,
                shape,
                value,
                span: sp()
            })
        ),
        (ident(), signed()).prop_map(|(name, value)| Item::Param(ParamDecl {
            name,
            value,
            span: sp()
        })),
        (prop::collection::vec(ident(), 1..3), var_type()).prop_map(|(names, ty)| Item::Var(
            VarDecl {
                names,
                ty,
                span: sp()
            }
        )),
        (
            ident(),
            prop::option::of(shape()),
            prop::option::of(expr()),
            prop::option::of(relation()),
            prop::collection::vec(expr(), 0..3)
        )
            .prop_map(|(name, shape, def, bound, vertices)| Item::Uncertain(
                UncertainDecl {
                    name,
                    shape,
                    // `= EXPR` and `in co(...)` exclude each other.
                    vertices: if def.is_some() { Vec::new() } else { vertices },
                    def,
                    bound,
                    span: sp()
                }
            )),
        prop::collection::vec(constraint(), 0..3).prop_map(|constraints| Item::SubjectTo(
            SubjectTo {
                constraints,
                span: sp()
            }
        )),
        (
            any::<bool>(),
            expr(),
            prop::option::of((signed(), signed()))
        )
            .prop_map(|(min, expr, bracket)| Item::Objective(Objective {
                sense: if min {
                    Sense::Minimize
                } else {
                    Sense::Maximize
                },
                expr,
                // `by bisection in [lo, hi]` (the parser does not order lo, hi).
                bisection: bracket.map(|(lo, hi)| Bisection { lo, hi, span: sp() }),
                span: sp()
            })),
        (ident(), expr()).prop_map(|(name, expr)| Item::Output(OutputDecl {
            name,
            expr,
            span: sp()
        })),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(proptest_cases(400)))]

    #[test]
    fn parse_print_round_trip(items in prop::collection::vec(item(), 0..6)) {
        let spec = Spec { items };
        let text = print(&spec);
        let back = parse(&text).map_err(|d| TestCaseError::fail(format!("{d:?}\n{text}")))?;
        prop_assert_eq!(&back, &spec, "printed:\n{}", text);
        prop_assert_eq!(print(&back), text);
    }

    #[test]
    fn expressions_round_trip(x in expr()) {
        let text = lmi_dsl::syntax::print::expr(&x);
        let back = parse_expr(&text).map_err(|d| TestCaseError::fail(format!("{d:?}\n{text}")))?;
        prop_assert_eq!(back, x, "printed: {}", text);
    }
}
