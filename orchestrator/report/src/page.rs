//! The report page: sections of HTML and figures, written as one self-contained file (style
//! sheet and scripts inline, no network), and the figures alone as SVG files.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use crate::error::ReportError;
use crate::plot::esc;

/// A figure: its SVG and the file name it gets under `--figures`.
#[derive(Clone, Debug, PartialEq)]
pub struct Figure {
    /// File stem (the SVG's id).
    pub name: String,
    /// The SVG document.
    pub svg: String,
}

/// A section of the page.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Section {
    /// Anchor id.
    pub id: String,
    /// Heading.
    pub title: String,
    /// Its HTML.
    pub html: String,
    /// Drawn closed (a long list the reader opens when wanted).
    pub collapsed: bool,
}

impl Section {
    /// An empty section.
    pub fn new(id: &str, title: &str) -> Section {
        Section {
            id: id.to_string(),
            title: title.to_string(),
            ..Section::default()
        }
    }
}

/// A report page being built.
#[derive(Clone, Debug, Default)]
pub struct Page {
    /// The page title.
    pub title: String,
    /// Lines under the title (outcome in a sentence).
    pub lead: Vec<String>,
    /// Sections, in order.
    pub sections: Vec<Section>,
    /// Every figure of the sections, for `--figures`.
    pub figures: Vec<Figure>,
    /// Extra scripts (a task's animation).
    pub scripts: Vec<String>,
}

impl Page {
    /// A page with a title.
    pub fn new(title: &str) -> Page {
        Page {
            title: title.to_string(),
            ..Page::default()
        }
    }

    /// Adds `svg` to `section` and to the figure list.
    pub fn figure(&mut self, section: &mut Section, svg: String) {
        let name = svg_id(&svg).unwrap_or_else(|| format!("figure-{}", self.figures.len()));
        let _ = write!(section.html, r#"<div class="figure">{svg}</div>"#);
        self.figures.push(Figure { name, svg });
    }

    /// The whole HTML document.
    pub fn html(&self) -> String {
        let mut s = String::with_capacity(1 << 20);
        let _ = write!(
            s,
            "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{}</title><style>{PAGE_STYLE}</style><script>{ERROR_TRAP}</script></head><body>\n<h1>{}</h1>\n",
            esc(&self.title),
            esc(&self.title)
        );
        for l in &self.lead {
            let _ = writeln!(s, "<p class=\"lead\">{l}</p>");
        }
        s.push_str("<nav>");
        for sec in &self.sections {
            let _ = write!(
                s,
                r##"<a href="#{}">{}</a> "##,
                esc(&sec.id),
                esc(&sec.title)
            );
        }
        s.push_str("</nav>\n");
        for sec in &self.sections {
            if sec.collapsed {
                let _ = writeln!(
                    s,
                    r#"<section id="{}"><details><summary><h2>{}</h2></summary>{}</details></section>"#,
                    esc(&sec.id),
                    esc(&sec.title),
                    sec.html
                );
            } else {
                let _ = writeln!(
                    s,
                    r#"<section id="{}"><h2>{}</h2>{}</section>"#,
                    esc(&sec.id),
                    esc(&sec.title),
                    sec.html
                );
            }
        }
        let _ = write!(s, "<div id=\"tooltip\"></div><script>{TOOLTIP}</script>");
        for js in &self.scripts {
            let _ = write!(s, "<script>{js}</script>");
        }
        s.push_str("</body></html>\n");
        s
    }

    /// Writes the page to `path`, through a temporary file so a reader never sees half.
    pub fn write(&self, path: &Path) -> Result<(), ReportError> {
        write_atomic(path, self.html().as_bytes())
    }

    /// Writes each figure as `dir/<name>.svg`; returns the files.
    pub fn write_figures(&self, dir: &Path) -> Result<Vec<PathBuf>, ReportError> {
        std::fs::create_dir_all(dir).map_err(|e| ReportError::io(dir, e))?;
        let mut out = Vec::new();
        for f in &self.figures {
            let path = dir.join(format!("{}.svg", f.name));
            let doc = format!("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{}\n", f.svg);
            write_atomic(&path, doc.as_bytes())?;
            out.push(path);
        }
        Ok(out)
    }
}

/// Writes `bytes` to `path` via a sibling temporary file and a rename.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), ReportError> {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy())
        .unwrap_or_default();
    let tmp = path.with_file_name(format!(".{name}.tmp"));
    std::fs::write(&tmp, bytes).map_err(|e| ReportError::io(&tmp, e))?;
    std::fs::rename(&tmp, path).map_err(|e| ReportError::io(path, e))
}

fn svg_id(svg: &str) -> Option<String> {
    let start = svg.find(" id=\"")? + 5;
    let len = svg[start..].find('"')?;
    Some(svg[start..start + len].to_string())
}

/// An HTML table from a header and rows of already escaped cells.
pub fn table(header: &[&str], rows: &[Vec<String>]) -> String {
    let mut s = String::from("<table><thead><tr>");
    for h in header {
        let _ = write!(s, "<th>{}</th>", esc(h));
    }
    s.push_str("</tr></thead><tbody>");
    for r in rows {
        s.push_str("<tr>");
        for c in r {
            let _ = write!(s, "<td>{c}</td>");
        }
        s.push_str("</tr>");
    }
    s.push_str("</tbody></table>");
    s
}

const PAGE_STYLE: &str = "body{font:14px/1.4 sans-serif;margin:1.5em auto;max-width:1500px;padding:0 1em;color:#222}\
h1{font-size:1.5em}h2{font-size:1.2em;display:inline-block;margin:.8em 0 .4em}nav a{margin-right:.8em}\
.figure{display:inline-block;margin:4px;vertical-align:top}\
table{border-collapse:collapse;margin:.5em 0}td,th{border:1px solid #ccc;padding:2px 8px;text-align:left;font-size:13px}\
td.num{text-align:right;font-variant-numeric:tabular-nums}.ok{color:#070;font-weight:bold}.bad{color:#c00;font-weight:bold}\
pre{background:#f6f6f6;padding:.6em;overflow:auto;max-height:30em}code{background:#f3f3f3;padding:0 3px}\
#tooltip{position:fixed;pointer-events:none;background:rgba(255,255,255,.95);border:1px solid #888;padding:3px 6px;font:12px monospace;display:none;white-space:pre;z-index:9}\
.note{color:#8a5a00}#js-errors{background:#fdd;border:1px solid #c00;padding:.5em}";

/// Any script error is shown on the page and counted on the body, so a reader (and the
/// browser test, from the DOM) sees it.
const ERROR_TRAP: &str = "window.__errors=[];window.addEventListener('error',function(e){\
window.__errors.push(String(e.message));var b=document.body;if(b){b.setAttribute('data-js-errors',window.__errors.length);\
var d=document.getElementById('js-errors');if(!d){d=document.createElement('div');d.id='js-errors';b.insertBefore(d,b.firstChild);}\
d.textContent='script error: '+window.__errors.join('; ');}});";

/// Hover a time plot: the exact logged values of the drawn samples nearest in time.
const TOOLTIP: &str = r#"(function(){
var tip=document.getElementById('tooltip');
function nums(s){return s?s.split(' ').map(Number):[];}
document.querySelectorAll('svg.time-plot').forEach(function(svg){
  var x0=+svg.dataset.x0,x1=+svg.dataset.x1,l=+svg.dataset.left,r=+svg.dataset.right;
  var series=[].map.call(svg.querySelectorAll('path.series'),function(p){return {name:p.dataset.name,t:nums(p.dataset.t),v:nums(p.dataset.v)};});
  svg.addEventListener('mousemove',function(ev){
    var box=svg.getBoundingClientRect(),px=(ev.clientX-box.left)*svg.viewBox.baseVal.width/box.width;
    if(px<l||px>r){tip.style.display='none';return;}
    var t=x0+(px-l)/(r-l)*(x1-x0),lines=[];
    series.forEach(function(s){if(!s.t.length)return;var lo=0,hi=s.t.length-1;
      while(hi-lo>1){var m=(lo+hi)>>1;if(s.t[m]<t)lo=m;else hi=m;}
      var i=Math.abs(s.t[lo]-t)<Math.abs(s.t[hi]-t)?lo:hi;lines.push(s.name+' = '+s.v[i]+'  (t = '+s.t[i]+' s)');});
    tip.textContent=lines.join('\n');tip.style.display='block';tip.style.left=(ev.clientX+14)+'px';tip.style.top=(ev.clientY+10)+'px';});
  svg.addEventListener('mouseleave',function(){tip.style.display='none';});
});})();"#;
