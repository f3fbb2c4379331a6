//! The one XML writer of everything packaged: quick-xml events, attribute values and text escaped
//! by quick-xml, two-space indentation, a trailing newline.

use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, BytesText, Event};
use quick_xml::Writer;
use std::borrow::Cow;

/// An XML document being written. Writing into memory cannot fail, so no method returns an error.
pub struct Xml {
    w: Writer<Vec<u8>>,
}

/// Attributes in document order: (name, value), values unescaped.
pub type Attrs<'a> = [(&'a str, String)];

fn element<'a>(name: &'a str, attrs: &Attrs<'_>) -> BytesStart<'a> {
    let mut e = BytesStart::new(name);
    for (k, v) in attrs {
        e.push_attribute((*k, v.as_str()));
    }
    e
}

impl Xml {
    /// A document that starts with `<?xml version="1.0" encoding="UTF-8"?>`.
    pub fn new() -> Self {
        let mut x = Self {
            w: Writer::new_with_indent(Vec::new(), b' ', 2),
        };
        x.event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)));
        x
    }

    fn event(&mut self, e: Event<'_>) {
        self.w
            .write_event(e)
            .expect("writing XML into memory cannot fail");
    }

    /// `<name attrs>`; close it with [`Xml::close`].
    pub fn open(&mut self, name: &str, attrs: &Attrs<'_>) {
        self.event(Event::Start(element(name, attrs)));
    }

    /// `<name attrs/>`.
    pub fn empty(&mut self, name: &str, attrs: &Attrs<'_>) {
        self.event(Event::Empty(element(name, attrs)));
    }

    /// `</name>`.
    pub fn close(&mut self, name: &str) {
        self.event(Event::End(BytesEnd::new(name)));
    }

    /// `<!--text-->`.
    pub fn comment(&mut self, text: &str) {
        self.event(Event::Comment(BytesText::new(text)));
    }

    /// The document, with a final newline.
    pub fn finish(self) -> String {
        let mut s = String::from_utf8(self.w.into_inner()).expect("quick-xml writes UTF-8");
        s.push('\n');
        s
    }
}

impl Default for Xml {
    fn default() -> Self {
        Self::new()
    }
}

/// `s` as XML or HTML character data: `&`, `<` and `>` escaped (quotes need no escape in text).
pub fn text(s: &str) -> Cow<'_, str> {
    quick_xml::escape::partial_escape(s)
}

/// `"true"` / `"false"`, as FMI and SSP write booleans.
pub fn flag(b: bool) -> String {
    b.to_string()
}
