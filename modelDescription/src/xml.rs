//! A small, namespace-aware XML element tree with line numbers, read with quick-xml.
//!
//! Both the modelDescription parser and the master's SSP reader walk a tree like this one:
//! reading the whole (small) document first puts well-formedness errors, nesting depth and line
//! numbers in one place, and leaves each format's reader with only its own schema. Elements
//! are matched by local name (tools disagree on prefixes); the namespace and the name as
//! written are kept for checks and messages. Text, comments, CDATA and processing instructions
//! carry nothing either format defines and are skipped.
//!
//! quick-xml is a fast, permissive reader: it does not enforce every well-formedness
//! constraint of XML 1.0. The ones that let a document that other tools refuse pass here
//! are checked on top ([`read_tree`]): `--` inside a comment (and a comment ending in `-`),
//! characters outside XML's `Char` production (raw or as character references), text or a
//! DOCTYPE outside the root element, an XML declaration that is not at the very start,
//! `<` in an attribute value, `]]>` in text, references to undeclared entities, and names
//! that do not start as XML names must. Unclosed comments and CDATA sections, duplicate
//! attributes and mismatched end tags quick-xml refuses itself.

use std::fmt;

use quick_xml::events::{BytesStart, Event};
use quick_xml::name::ResolveResult;
use quick_xml::NsReader;

/// Deepest element nesting accepted. The formats need under 10 levels; vendor annotations may
/// nest further, but a document nested thousands deep is an attack on the stack.
pub const MAX_DEPTH: usize = 256;

/// One element.
#[derive(Debug)]
pub struct Element {
    /// The local name, e.g. `Component` for `<ssd:Component>`.
    pub name: String,
    /// The name as written, for messages.
    pub qname: String,
    /// The namespace URI the prefix resolves to, if any.
    pub namespace: Option<String>,
    /// Attributes as written (namespace declarations left out), values normalized.
    pub attrs: Vec<(String, String)>,
    pub children: Vec<Element>,
    /// 1-based line of the start tag.
    pub line: usize,
}

impl Element {
    /// The attribute's value.
    pub fn attr(&self, key: &str) -> Option<&str> {
        self.attrs
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.as_str())
    }

    /// The children with this local name.
    pub fn children_named<'a>(&'a self, name: &'a str) -> impl Iterator<Item = &'a Element> + 'a {
        self.children.iter().filter(move |c| c.name == name)
    }
}

/// A document that is not well-formed (or too deep), with where.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct XmlError {
    pub line: Option<usize>,
    /// The element (as written) at fault or being read.
    pub element: Option<String>,
    pub attribute: Option<String>,
    pub message: String,
}

impl fmt::Display for XmlError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some(line) = self.line {
            write!(f, "line {line}: ")?;
        }
        if let Some(e) = &self.element {
            write!(f, "<{e}>: ")?;
        }
        if let Some(a) = &self.attribute {
            write!(f, "attribute '{a}': ")?;
        }
        f.write_str(&self.message)
    }
}

impl std::error::Error for XmlError {}

/// Maps byte offsets to 1-based line numbers, incrementally (offsets only grow, except at an
/// error position, which recounts).
struct LineCounter<'a> {
    text: &'a [u8],
    pos: usize,
    line: usize,
}

impl LineCounter<'_> {
    fn line_at(&mut self, offset: usize) -> usize {
        let offset = offset.min(self.text.len());
        if offset < self.pos {
            self.pos = 0;
            self.line = 1;
        }
        self.line += self.text[self.pos..offset]
            .iter()
            .filter(|&&b| b == b'\n')
            .count();
        self.pos = offset;
        self.line
    }
}

fn error(line: usize, element: &str, attribute: Option<&str>, message: String) -> XmlError {
    XmlError {
        line: Some(line),
        element: Some(element.to_string()),
        attribute: attribute.map(str::to_string),
        message,
    }
}

/// XML 1.0 `Char`: `#x9 | #xA | #xD | [#x20-#xD7FF] | [#xE000-#xFFFD] | [#x10000-#x10FFFF]`
/// (a Rust `char` is never a surrogate).
fn is_xml_char(c: char) -> bool {
    matches!(c, '\t' | '\n' | '\r') || (c >= ' ' && c != '\u{fffe}' && c != '\u{ffff}')
}

/// The first character of an XML name (`NameStartChar`, ASCII part exact; beyond ASCII every
/// letter-like character passes, as the production's ranges mostly are).
fn is_name_start(c: char) -> bool {
    c.is_ascii_alphabetic() || c == '_' || c == ':' || (!c.is_ascii() && c.is_alphabetic())
}

fn plain(line: usize, element: Option<&str>, message: String) -> XmlError {
    XmlError {
        line: Some(line),
        element: element.map(str::to_string),
        attribute: None,
        message,
    }
}

/// Reads a whole document into its root element.
pub fn read_tree(xml: &str) -> Result<Element, XmlError> {
    let xml = xml.strip_prefix('\u{feff}').unwrap_or(xml);
    if let Some((i, c)) = xml.char_indices().find(|&(_, c)| !is_xml_char(c)) {
        let line = 1 + xml[..i].bytes().filter(|&b| b == b'\n').count();
        return Err(plain(
            line,
            None,
            format!(
                "not well-formed XML: character U+{:04X} is not allowed in XML",
                c as u32
            ),
        ));
    }
    let mut reader = NsReader::from_str(xml);
    reader.config_mut().check_end_names = true;
    let mut lines = LineCounter {
        text: xml.as_bytes(),
        pos: 0,
        line: 1,
    };
    let mut stack: Vec<Element> = Vec::new();
    let mut root: Option<Element> = None;
    loop {
        let start = reader.buffer_position() as usize;
        let (namespace, event) = match reader.read_resolved_event() {
            Ok((ResolveResult::Bound(ns), event)) => (Some(ns.as_ref().to_string()), event),
            Ok((_, event)) => (None, event),
            Err(e) => {
                let at = reader.error_position() as usize;
                return Err(XmlError {
                    line: Some(lines.line_at(at)),
                    element: stack.last().map(|e| e.qname.clone()),
                    attribute: None,
                    message: format!("not well-formed XML: {e}"),
                });
            }
        };
        let first = start == 0;
        match event {
            Event::Comment(ref c) => {
                // XML 1.0 section 2.5: "the string '--' MUST NOT occur within comments", and
                // a comment may not end in '-' ("--->").
                let text: &str = c;
                let bad = text
                    .find("--")
                    .or_else(|| text.ends_with('-').then(|| text.len() - 1));
                if let Some(i) = bad {
                    // `start` is the offset of "<!--".
                    let line = lines.line_at(start + 4 + i);
                    return Err(plain(
                        line,
                        stack.last().map(|e| e.qname.as_str()),
                        "not well-formed XML: \"--\" inside a comment (XML 1.0 forbids it; \
                         a comment may not hold \"--\" nor end in \"-\")"
                            .into(),
                    ));
                }
            }
            Event::Text(ref t) => {
                let text: &str = t;
                if stack.is_empty() && !text.trim_matches([' ', '\t', '\r', '\n']).is_empty() {
                    let offset = start + text.find(|c: char| !c.is_ascii_whitespace()).unwrap_or(0);
                    return Err(plain(
                        lines.line_at(offset),
                        None,
                        format!(
                            "not well-formed XML: text {} the root element",
                            if root.is_some() { "after" } else { "before" }
                        ),
                    ));
                }
                if let Some(i) = text.find("]]>") {
                    return Err(plain(
                        lines.line_at(start + i),
                        stack.last().map(|e| e.qname.as_str()),
                        "not well-formed XML: \"]]>\" in text".into(),
                    ));
                }
            }
            Event::GeneralRef(ref r) => {
                let at = lines.line_at(start);
                let element = stack.last().map(|e| e.qname.as_str());
                if stack.is_empty() {
                    return Err(plain(
                        at,
                        None,
                        "not well-formed XML: a reference outside the root element".into(),
                    ));
                }
                match r.resolve_char_ref() {
                    Ok(Some(c)) if is_xml_char(c) => {}
                    Ok(Some(c)) => {
                        return Err(plain(
                            at,
                            element,
                            format!(
                                "not well-formed XML: &{}; is U+{:04X}, not allowed in XML",
                                &**r, c as u32
                            ),
                        ))
                    }
                    Ok(None) if matches!(&**r, "lt" | "gt" | "amp" | "apos" | "quot") => {}
                    Ok(None) => {
                        return Err(plain(
                            at,
                            element,
                            format!("not well-formed XML: undeclared entity &{};", &**r),
                        ))
                    }
                    Err(e) => {
                        return Err(plain(
                            at,
                            element,
                            format!("not well-formed XML: bad reference &{};: {e}", &**r),
                        ))
                    }
                }
            }
            Event::Decl(_) if !first => {
                return Err(plain(
                    lines.line_at(start),
                    None,
                    "not well-formed XML: the XML declaration must be at the very start of \
                     the document"
                        .into(),
                ));
            }
            Event::DocType(_) if root.is_some() || !stack.is_empty() => {
                return Err(plain(
                    lines.line_at(start),
                    None,
                    "not well-formed XML: a DOCTYPE after the root element's start".into(),
                ));
            }
            Event::Start(ref e) | Event::Empty(ref e) => {
                let line = lines.line_at(start);
                let el = element_from(e, namespace, line)?;
                if root.is_some() {
                    return Err(error(
                        line,
                        &el.qname,
                        None,
                        "content after the root element".into(),
                    ));
                }
                if matches!(event, Event::Start(_)) {
                    if stack.len() >= MAX_DEPTH {
                        return Err(error(
                            line,
                            &el.qname,
                            None,
                            "elements nested too deeply".into(),
                        ));
                    }
                    stack.push(el);
                } else {
                    match stack.last_mut() {
                        Some(parent) => parent.children.push(el),
                        None => root = Some(el),
                    }
                }
            }
            Event::End(_) => {
                // check_end_names guarantees a matching open element.
                if let Some(done) = stack.pop() {
                    match stack.last_mut() {
                        Some(parent) => parent.children.push(done),
                        None => root = Some(done),
                    }
                }
            }
            Event::Eof => break,
            _ => {}
        }
    }
    if let Some(open) = stack.last() {
        return Err(error(
            open.line,
            &open.qname,
            None,
            "element is never closed".into(),
        ));
    }
    root.ok_or_else(|| XmlError {
        line: None,
        element: None,
        attribute: None,
        message: "no root element: not an XML document".into(),
    })
}

fn element_from(
    e: &BytesStart<'_>,
    namespace: Option<String>,
    line: usize,
) -> Result<Element, XmlError> {
    let qname = e.name().as_ref().to_string();
    let name = e.local_name().as_ref().to_string();
    if !qname.chars().next().is_some_and(is_name_start) {
        return Err(error(
            line,
            &qname,
            None,
            "not well-formed XML: not an element name".into(),
        ));
    }
    let mut attrs = Vec::new();
    for attr in e.attributes().with_checks(true) {
        let attr = attr.map_err(|x| error(line, &qname, None, format!("bad attribute: {x}")))?;
        let key = attr.key.as_ref().to_string();
        if !key.chars().next().is_some_and(is_name_start) {
            return Err(error(
                line,
                &qname,
                Some(&key),
                "not well-formed XML: not an attribute name".into(),
            ));
        }
        if attr.value.contains('<') {
            return Err(error(
                line,
                &qname,
                Some(&key),
                "not well-formed XML: '<' in an attribute value (write &lt;)".into(),
            ));
        }
        if key == "xmlns" || key.starts_with("xmlns:") {
            continue;
        }
        let value = attr
            .normalized_value(quick_xml::XmlVersion::Implicit1_0)
            .map_err(|x| error(line, &qname, Some(&key), format!("bad value: {x}")))?
            .into_owned();
        if let Some(c) = value.chars().find(|&c| !is_xml_char(c)) {
            return Err(error(
                line,
                &qname,
                Some(&key),
                format!(
                    "not well-formed XML: a reference to U+{:04X}, not allowed in XML",
                    c as u32
                ),
            ));
        }
        attrs.push((key, value));
    }
    Ok(Element {
        name,
        qname,
        namespace,
        attrs,
        children: Vec::new(),
        line,
    })
}
