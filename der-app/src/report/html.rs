//! `report.html`: the report's blocks as one self-contained page (the page
//! formatter is [`lmi_dsl::html::Page`]: inline style sheet, inline SVG
//! figures, no script, every text escaped).
//!
//! ```text
//! [Block] --page--> Page (sections from the headings, verdicts at the top) --render--> String
//! ```

use super::Block;
use crate::design::certify::Level;
use lmi_dsl::html::{Page, Tone};

/// The page of a report: `title`, the facts under it, then the blocks.
pub fn page(title: &str, meta: &[(String, String)], blocks: &[Block]) -> String {
    let mut p = Page::new(title);
    for (k, v) in meta {
        p.meta(k, v);
    }
    for b in blocks {
        match b {
            Block::Heading(t) => {
                p.section(t);
            }
            Block::Paragraph(t) => p.markdown(t),
            Block::Code(t) => p.code(t),
            Block::Table(t) => p.table(&t.headers, &t.rows),
            Block::Figure { name, title, svg } => {
                let (s, png) = (format!("{name}.svg"), format!("{name}.png"));
                p.figure(svg, title, &[("SVG", s.as_str()), ("PNG", png.as_str())]);
            }
            Block::Verdict {
                subject,
                level,
                tone,
            } => p.verdict(subject, level, *tone),
            Block::Source { title, text } => p.details(title, text),
        }
    }
    p.render()
}

impl Level {
    /// The colour of this level's badge.
    pub fn tone(self) -> Tone {
        match self {
            Level::Certified => Tone::Pass,
            Level::Conditional => Tone::Caution,
            Level::Falsified | Level::Infeasible | Level::NotCertified => Tone::Fail,
        }
    }
}
