//! The study report: markdown tables, figures (SVG and PNG, see [`plot`]),
//! `report.md` for terminals and a self-contained `report.html` (inline
//! SVG, verdict badges; see [`html`]), all written atomically (temporary file + rename) into an
//! output directory.
//!
//! ```text
//! ReportWriter::new(dir) --heading/paragraph/table/figure/verdict--> blocks --finish--> dir/report.md
//!                                                                                  dir/report.html
//!                                                        figure --> dir/NAME.svg, dir/NAME.png
//! ```

pub mod figures;
pub mod format;
pub mod html;
pub mod plot;
pub mod tables;

use crate::files::{write_atomic, FileError};
pub use lmi_dsl::html::Tone;
pub use plot::{Figure, LineKind, Panel, PlotError, Series};
use std::path::{Path, PathBuf};

/// A report that could not be written.
#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    /// File system failure.
    #[error(transparent)]
    Io(#[from] FileError),
    /// A figure failed to render.
    #[error(transparent)]
    Plot(#[from] PlotError),
    /// A figure name that is not a plain file stem.
    #[error("figure name `{0}` must be letters, digits, `-` or `_`")]
    BadName(String),
}

/// A markdown table.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Table {
    /// Column headers.
    pub headers: Vec<String>,
    /// Rows (each as long as `headers`; shorter rows are padded).
    pub rows: Vec<Vec<String>>,
}

impl Table {
    /// A table with these headers.
    pub fn new(headers: &[&str]) -> Self {
        Self {
            headers: headers.iter().map(|h| h.to_string()).collect(),
            rows: Vec::new(),
        }
    }

    /// Append a row.
    pub fn row(&mut self, cells: Vec<String>) {
        self.rows.push(cells);
    }

    fn escape(s: &str) -> String {
        s.replace('|', "\\|").replace('\n', " ")
    }

    /// GitHub-flavoured markdown.
    pub fn to_markdown(&self) -> String {
        let n = self
            .headers
            .len()
            .max(self.rows.iter().map(Vec::len).max().unwrap_or(0));
        let cell = |r: &[String], i: usize| r.get(i).map_or(String::new(), |c| Self::escape(c));
        let line = |r: &[String]| {
            let cells: Vec<String> = (0..n).map(|i| cell(r, i)).collect();
            format!("| {} |\n", cells.join(" | "))
        };
        let mut s = line(&self.headers);
        s.push_str(&format!("|{}\n", " --- |".repeat(n)));
        for r in &self.rows {
            s.push_str(&line(r));
        }
        s
    }

    /// Plain text with aligned columns (for the terminal).
    pub fn to_text(&self) -> String {
        let n = self.headers.len();
        let mut w: Vec<usize> = self.headers.iter().map(|h| h.chars().count()).collect();
        for r in &self.rows {
            for (i, c) in r.iter().enumerate().take(n) {
                w[i] = w[i].max(c.chars().count());
            }
        }
        let line = |r: &[String]| {
            let cells: Vec<String> = (0..n)
                .map(|i| {
                    let c = r.get(i).map_or("", |c| c.as_str());
                    format!("{c:<width$}", width = w[i])
                })
                .collect();
            format!("{}\n", cells.join("  ").trim_end())
        };
        let mut s = line(&self.headers);
        for r in &self.rows {
            s.push_str(&line(r));
        }
        s
    }
}

/// One part of a report, in order; rendered to markdown (`report.md`) and to
/// HTML (`report.html`, [`html`]).
#[derive(Debug, Clone, PartialEq)]
pub enum Block {
    /// A `##` heading: a section of its own in the HTML.
    Heading(String),
    /// A paragraph of markdown.
    Paragraph(String),
    /// A preformatted block.
    Code(String),
    /// A table.
    Table(Table),
    /// A figure written as `NAME.svg` and `NAME.png`; the SVG is inlined in
    /// the HTML.
    Figure {
        name: String,
        title: String,
        svg: String,
    },
    /// A verdict (`certified`, `falsified`, `diverged`, ...) about a subject:
    /// a badge in the section and in the summary at the top of the HTML. The
    /// markdown has it in the section's own text already and shows nothing.
    Verdict {
        subject: String,
        level: String,
        tone: Tone,
    },
    /// A source the section rests on (a spec's text), folded in the HTML;
    /// not in the markdown, which names the file.
    Source { title: String, text: String },
}

/// Builds `report.md`, `report.html` and the figures in a directory.
#[derive(Debug)]
pub struct ReportWriter {
    dir: PathBuf,
    title: String,
    meta: Vec<(String, String)>,
    blocks: Vec<Block>,
    files: Vec<PathBuf>,
}

impl ReportWriter {
    /// A report in `dir` (created if missing).
    pub fn new(dir: &Path, title: &str) -> Result<Self, ReportError> {
        std::fs::create_dir_all(dir).map_err(|source| FileError::new(dir, source))?;
        Ok(Self {
            dir: dir.to_path_buf(),
            title: title.to_string(),
            meta: vec![(
                "generated by".to_string(),
                format!("der {}", env!("CARGO_PKG_VERSION")),
            )],
            blocks: Vec::new(),
            files: Vec::new(),
        })
    }

    /// The output directory.
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// A fact about the run shown under the HTML title (the configuration,
    /// the data's provenance, the specs).
    pub fn meta(&mut self, key: &str, value: &str) {
        self.meta.push((key.to_string(), value.to_string()));
    }

    /// A `##` heading.
    pub fn heading(&mut self, text: &str) {
        self.blocks.push(Block::Heading(text.to_string()));
    }

    /// A paragraph of markdown.
    pub fn paragraph(&mut self, text: &str) {
        self.blocks
            .push(Block::Paragraph(text.trim_end().to_string()));
    }

    /// A preformatted block.
    pub fn code(&mut self, text: &str) {
        self.blocks.push(Block::Code(text.trim_end().to_string()));
    }

    /// A table.
    pub fn table(&mut self, t: &Table) {
        self.blocks.push(Block::Table(t.clone()));
    }

    /// Records a verdict of the current section (see [`Block::Verdict`]).
    pub fn verdict(&mut self, subject: &str, level: &str, tone: Tone) {
        self.blocks.push(Block::Verdict {
            subject: subject.to_string(),
            level: level.to_string(),
            tone,
        });
    }

    /// A source of the current section (see [`Block::Source`]).
    pub fn source(&mut self, title: &str, text: &str) {
        self.blocks.push(Block::Source {
            title: title.to_string(),
            text: text.to_string(),
        });
    }

    /// Render a figure to `NAME.svg` and `NAME.png` and link it (the SVG shown,
    /// the PNG linked).
    pub fn figure(&mut self, name: &str, fig: &Figure) -> Result<(), ReportError> {
        if name.is_empty()
            || !name
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_')
        {
            return Err(ReportError::BadName(name.to_string()));
        }
        let svg = plot::render_svg(fig)?;
        let png = plot::render_png(fig)?;
        let svg_path = self.dir.join(format!("{name}.svg"));
        let png_path = self.dir.join(format!("{name}.png"));
        write_atomic(&svg_path, &svg)?;
        write_atomic(&png_path, &png)?;
        self.files.push(svg_path);
        self.files.push(png_path);
        self.blocks.push(Block::Figure {
            name: name.to_string(),
            title: fig.title.clone(),
            svg,
        });
        Ok(())
    }

    /// Write another file (e.g. a trajectory CSV) into the directory.
    pub fn attach(&mut self, file_name: &str, text: &str) -> Result<PathBuf, ReportError> {
        let p = self.dir.join(file_name);
        write_atomic(&p, text)?;
        self.files.push(p.clone());
        Ok(p)
    }

    /// The blocks so far.
    pub fn blocks(&self) -> &[Block] {
        &self.blocks
    }

    /// The markdown so far.
    pub fn markdown(&self) -> String {
        let mut s = format!("# {}\n\n", self.title);
        for b in &self.blocks {
            match b {
                Block::Heading(t) => s.push_str(&format!("## {t}\n\n")),
                Block::Paragraph(t) => {
                    s.push_str(t);
                    s.push_str("\n\n");
                }
                Block::Code(t) => {
                    s.push_str("```text\n");
                    s.push_str(t);
                    s.push_str("\n```\n\n");
                }
                Block::Table(t) => {
                    s.push_str(&t.to_markdown());
                    s.push('\n');
                }
                Block::Figure { name, title, .. } => s.push_str(&format!(
                    "![{title}]({name}.svg)\n\n*{title}* ([PNG]({name}.png))\n\n"
                )),
                Block::Verdict { .. } | Block::Source { .. } => {}
            }
        }
        s
    }

    /// The self-contained HTML page so far ([`html`]).
    pub fn html(&self) -> String {
        html::page(&self.title, &self.meta, &self.blocks)
    }

    /// Write `report.md` and `report.html`; returns the path of `report.md`
    /// and every other file written (figures, attachments; `report.html` is
    /// beside `report.md`).
    pub fn finish(self) -> Result<(PathBuf, Vec<PathBuf>), ReportError> {
        let p = self.dir.join("report.md");
        write_atomic(&p, self.markdown())?;
        write_atomic(&self.dir.join("report.html"), self.html())?;
        Ok((p, self.files))
    }
}
