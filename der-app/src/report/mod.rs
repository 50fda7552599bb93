//! The study report: markdown tables, figures (SVG and PNG, see [`plot`])
//! and `report.md`, all written atomically (temporary file + rename) into an
//! output directory.
//!
//! ```text
//! ReportWriter::new(dir) --heading/paragraph/table/figure--> ... --finish--> dir/report.md
//!                                                 figure --> dir/NAME.svg, dir/NAME.png
//! ```

pub mod figures;
pub mod format;
pub mod plot;
pub mod tables;

use crate::files::{write_atomic, FileError};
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

/// Builds `report.md` and its figures in a directory.
#[derive(Debug)]
pub struct ReportWriter {
    dir: PathBuf,
    body: String,
    files: Vec<PathBuf>,
}

impl ReportWriter {
    /// A report in `dir` (created if missing).
    pub fn new(dir: &Path, title: &str) -> Result<Self, ReportError> {
        std::fs::create_dir_all(dir).map_err(|source| FileError::new(dir, source))?;
        Ok(Self {
            dir: dir.to_path_buf(),
            body: format!("# {title}\n\n"),
            files: Vec::new(),
        })
    }

    /// The output directory.
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// A `##` heading.
    pub fn heading(&mut self, text: &str) {
        self.body.push_str(&format!("## {text}\n\n"));
    }

    /// A paragraph of markdown.
    pub fn paragraph(&mut self, text: &str) {
        self.body.push_str(text.trim_end());
        self.body.push_str("\n\n");
    }

    /// A preformatted block.
    pub fn code(&mut self, text: &str) {
        self.body.push_str("```text\n");
        self.body.push_str(text.trim_end());
        self.body.push_str("\n```\n\n");
    }

    /// A table.
    pub fn table(&mut self, t: &Table) {
        self.body.push_str(&t.to_markdown());
        self.body.push('\n');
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
        write_atomic(&svg_path, svg)?;
        write_atomic(&png_path, &png)?;
        self.files.push(svg_path);
        self.files.push(png_path);
        self.body.push_str(&format!(
            "![{title}]({name}.svg)\n\n*{title}* ([PNG]({name}.png))\n\n",
            title = fig.title
        ));
        Ok(())
    }

    /// Write another file (e.g. a trajectory CSV) into the directory.
    pub fn attach(&mut self, file_name: &str, text: &str) -> Result<PathBuf, ReportError> {
        let p = self.dir.join(file_name);
        write_atomic(&p, text)?;
        self.files.push(p.clone());
        Ok(p)
    }

    /// The markdown so far.
    pub fn markdown(&self) -> &str {
        &self.body
    }

    /// Write `report.md`; returns its path and every file written.
    pub fn finish(self) -> Result<(PathBuf, Vec<PathBuf>), ReportError> {
        let p = self.dir.join("report.md");
        write_atomic(&p, &self.body)?;
        Ok((p, self.files))
    }
}
