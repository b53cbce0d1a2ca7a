//! XML 1.0 well-formedness constraints quick-xml does not enforce by itself, checked in
//! `xml::read_tree`: each case is refused with "not well-formed" and the line at fault, and
//! the same document without the fault is accepted (so the check is on the fault, not on
//! the document).

use model_description::parse;
use model_description::xml::read_tree;

const MD: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="m" guid="{1}">
  <CoSimulation modelIdentifier="m"/>
  <!-- a comment
       spread over lines COMMENT -->
  <ModelVariables>
    <ScalarVariable name="y" valueReference="1" causality="output">
      <Real/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs><Unknown index="1"/></Outputs>
  </ModelStructure>
</fmiModelDescription>
"#;

#[test]
fn a_double_hyphen_inside_a_comment_is_refused_naming_its_line() {
    parse(&MD.replace("COMMENT", "and fine")).expect("the document without the fault is valid");
    let e = parse(&MD.replace("COMMENT", "-- not allowed")).expect_err("-- in a comment");
    assert_eq!(e.line, Some(5), "{e}");
    assert!(e.message.contains("\"--\" inside a comment"), "{e}");
    // "--->" ends a comment in '-', which XML 1.0 forbids as well.
    let e = parse(&MD.replace("COMMENT -->", "COMMENT --->")).expect_err("--->");
    assert_eq!(e.line, Some(5), "{e}");
}

#[test]
fn unclosed_comments_and_duplicate_attributes_are_refused() {
    let e = parse(&MD.replace("COMMENT -->", "COMMENT")).expect_err("unclosed comment");
    assert!(e.message.contains("comment not closed"), "{e}");
    let e = parse(&MD.replace(
        r#"causality="output">"#,
        r#"causality="output" causality="input">"#,
    ))
    .expect_err("duplicate attribute");
    assert!(e.message.contains("duplicated attribute"), "{e}");
    assert_eq!(e.line, Some(7), "{e}");
}

#[test]
fn other_well_formedness_errors_are_refused_with_their_line() {
    let ok = "<a x=\"1\">\n  <b/>\n</a>\n";
    read_tree(ok).expect("the base document is well-formed");
    let cases: &[(&str, usize, &str)] = &[
        (
            "junk\n<a x=\"1\">\n  <b/>\n</a>\n",
            1,
            "text before the root element",
        ),
        (
            "<a x=\"1\">\n  <b/>\n</a>\njunk\n",
            4,
            "text after the root element",
        ),
        (
            "\n<?xml version=\"1.0\"?><a x=\"1\">\n  <b/>\n</a>\n",
            2,
            "XML declaration must be at the very start",
        ),
        (
            "<a x=\"1\">\n  <b y=\"\u{1}\"/>\n</a>\n",
            2,
            "U+0001 is not allowed",
        ),
        (
            "<a x=\"1\">\n  <b y=\"&#1;\"/>\n</a>\n",
            2,
            "U+0001, not allowed",
        ),
        (
            "<a x=\"1\">\n  <b y=\"<\"/>\n</a>\n",
            2,
            "'<' in an attribute value",
        ),
        (
            "<a x=\"1\">\n  <b/>&nope;\n</a>\n",
            2,
            "undeclared entity &nope;",
        ),
        ("<a x=\"1\">\n  <b/>]]>\n</a>\n", 2, "\"]]>\" in text"),
        ("<a x=\"1\">\n  <1b/>\n</a>\n", 2, "not an element name"),
        (
            "<a x=\"1\">\n  <b/>\n</a>\n<!DOCTYPE a>\n",
            4,
            "DOCTYPE after",
        ),
    ];
    for (xml, line, what) in cases {
        let e = read_tree(xml).expect_err(xml);
        assert_eq!(e.line, Some(*line), "{xml:?}: {e}");
        assert!(e.message.contains("not well-formed"), "{xml:?}: {e}");
        assert!(e.message.contains(what), "{xml:?}: {e}");
    }
    // What XML allows stays accepted: the predefined entities, character references, a
    // DOCTYPE before the root, whitespace around it, "-" alone in a comment.
    read_tree("<!DOCTYPE a>\n<a x=\"&lt;&#x41;\">&amp;&#66;<!-- a - b --></a>\n\n")
        .expect("well-formed");
}
