//! The SSP readers walk `model_description::xml`'s namespace-aware element tree (shared with
//! the modelDescription parser); this module adds what they need on top: errors that name the
//! file, and the "at most once" child lookup.

use std::path::Path;

pub(crate) use model_description::xml::Element;

use super::error::SspError;

/// SSP-specific lookups on an element, with errors naming the file.
pub(crate) trait SspElement {
    fn required(&self, file: &Path, key: &str) -> Result<&str, SspError>;
    /// The only child of that name, if any; a second one is an error.
    fn child<'a>(&'a self, file: &Path, name: &'a str) -> Result<Option<&'a Element>, SspError>;
    fn error(&self, file: &Path, attribute: Option<&str>, message: &str) -> SspError;
}

impl SspElement for Element {
    fn required(&self, file: &Path, key: &str) -> Result<&str, SspError> {
        self.attr(key)
            .ok_or_else(|| self.error(file, Some(key), "required attribute is missing"))
    }

    fn child<'a>(&'a self, file: &Path, name: &'a str) -> Result<Option<&'a Element>, SspError> {
        let mut it = self.children_named(name);
        let first = it.next();
        if let Some(second) = it.next() {
            return Err(second.error(
                file,
                None,
                &format!("may appear only once in <{}>", self.qname),
            ));
        }
        Ok(first)
    }

    fn error(&self, file: &Path, attribute: Option<&str>, message: &str) -> SspError {
        SspError::at(file, Some(self.line), Some(&self.qname), attribute, message)
    }
}

/// Reads a whole document into its root element.
pub(crate) fn read(file: &Path, xml: &str) -> Result<Element, SspError> {
    model_description::xml::read_tree(xml).map_err(|e| {
        SspError::at(
            file,
            e.line,
            e.element.as_deref(),
            e.attribute.as_deref(),
            &e.message,
        )
    })
}
