//! documentation/index.html: what an FMU is, its variables (from the same table as
//! modelDescription.xml) and the markdown pages it is given, rendered to one HTML page.

use std::collections::HashMap;

use fmu_shell::variables::{Causality, Kind};
use fmu_shell::ModelInfo;
use pulldown_cmark::{CowStr, Event, HeadingLevel, Options, Tag, TagEnd};

use crate::Flavour;

/// The documentation every FMU of one packing gets.
pub struct Docs<'a> {
    /// Markdown pages (file name, text), in page order, rendered into every FMU's page.
    /// Links between them (`other.md#heading`) become links within the page; relative
    /// links to anything else are dropped, their text kept.
    pub pages: &'a [(&'a str, &'a str)],
    /// The sections of the pages that say what one model computes: (label, link target in
    /// the form `file.md#heading-slug`), listed at the top of its page.
    pub sections: &'a dyn Fn(&ModelInfo) -> Vec<(&'a str, &'a str)>,
    /// What made the FMU, as the page names it: "my-models 0.1.0".
    pub generator: &'a str,
}

impl<'a> Docs<'a> {
    /// No pages: the documentation holds the description and the variable tables.
    pub fn none(generator: &'a str) -> Self {
        Self { pages: &[], sections: &|_| Vec::new(), generator }
    }
}

fn html_escape(text: &str) -> String {
    text.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

/// The HTML id of a documentation file's section: "model.md" -> "model".
fn doc_id(file: &str) -> &str {
    file.strip_suffix(".md").unwrap_or(file)
}

/// A heading's anchor as GitHub forms it, so that links written for a repository work
/// in the FMU too: lower case, letters, digits, '-' and '_' kept, spaces to '-', the rest
/// dropped.
pub fn slug(text: &str) -> String {
    text.to_lowercase()
        .chars()
        .filter_map(|c| match c {
            ' ' => Some('-'),
            c if c.is_alphanumeric() || c == '-' || c == '_' => Some(c),
            _ => None,
        })
        .collect()
}

/// Where a link of the markdown of `this_doc` points to in the single documentation page
/// of `pages`: `None` for a relative link to something the FMU does not contain.
pub fn link_target(dest: &str, this_doc: &str, pages: &[(&str, &str)]) -> Option<String> {
    if dest.contains("://") || dest.starts_with("mailto:") {
        return Some(dest.to_string());
    }
    let (file, fragment) = match dest.split_once('#') {
        Some((file, fragment)) => (file, Some(fragment)),
        None => (dest, None),
    };
    let doc = if file.is_empty() {
        this_doc
    } else {
        let name = file.strip_prefix("./").unwrap_or(file);
        pages.iter().map(|(f, _)| *f).find(|f| *f == name)?
    };
    Some(match fragment {
        Some(fragment) if !fragment.is_empty() => format!("#{}-{fragment}", doc_id(doc)),
        _ => format!("#{}", doc_id(doc)),
    })
}

/// One markdown file as HTML for the documentation page: heading ids prefixed with the
/// file's id (so that two files cannot collide), headings one level down (the page's h1 is
/// the model), links between the files turned into links within the page. Returns the
/// title (the first heading) and the HTML.
fn render_markdown(file: &str, markdown: &str, pages: &[(&str, &str)]) -> (String, String) {
    let id = doc_id(file);
    let mut events: Vec<Event> = pulldown_cmark::Parser::new_ext(markdown, Options::ENABLE_TABLES).collect();
    let mut title = None;
    let mut seen: HashMap<String, usize> = HashMap::new();
    let mut i = 0;
    while i < events.len() {
        if let Event::Start(Tag::Heading { level, .. }) = &events[i] {
            let level = *level;
            let mut text = String::new();
            for event in &events[i + 1..] {
                match event {
                    Event::End(TagEnd::Heading(_)) => break,
                    Event::Text(t) | Event::Code(t) => text.push_str(t),
                    _ => {}
                }
            }
            let base = slug(&text);
            let count = seen.entry(base.clone()).or_insert(0);
            let anchor = if *count == 0 { base } else { format!("{base}-{count}") };
            *count += 1;
            title.get_or_insert(text);
            events[i] = Event::Start(Tag::Heading {
                level: demote(level),
                id: Some(CowStr::from(format!("{id}-{anchor}"))),
                classes: Vec::new(),
                attrs: Vec::new(),
            });
        }
        if let Event::End(TagEnd::Heading(level)) = &events[i] {
            events[i] = Event::End(TagEnd::Heading(demote(*level)));
        }
        i += 1;
    }
    let mut dropping_link = false;
    let events = events.into_iter().filter_map(|event| match event {
        Event::Start(Tag::Link { link_type, dest_url, title, id }) => {
            match link_target(&dest_url, file, pages) {
                Some(target) => {
                    Some(Event::Start(Tag::Link { link_type, dest_url: CowStr::from(target), title, id }))
                }
                None => {
                    dropping_link = true;
                    None
                }
            }
        }
        Event::End(TagEnd::Link) if dropping_link => {
            dropping_link = false;
            None
        }
        other => Some(other),
    });
    let mut html = String::new();
    pulldown_cmark::html::push_html(&mut html, events);
    (title.unwrap_or_else(|| file.to_string()), html)
}

/// h1 -> h2, …, h5 -> h6; h6 stays.
fn demote(level: HeadingLevel) -> HeadingLevel {
    match level {
        HeadingLevel::H1 => HeadingLevel::H2,
        HeadingLevel::H2 => HeadingLevel::H3,
        HeadingLevel::H3 => HeadingLevel::H4,
        HeadingLevel::H4 => HeadingLevel::H5,
        HeadingLevel::H5 | HeadingLevel::H6 => HeadingLevel::H6,
    }
}

const STYLE: &str = "body{font-family:sans-serif;line-height:1.45;max-width:62em;margin:1em auto;padding:0 1em;color:#1b1b1b}\
table{border-collapse:collapse;margin:0.6em 0}\
th,td{border:1px solid #999;padding:3px 6px;vertical-align:top;text-align:left}\
th{background:#eee}\
pre{background:#f4f4f4;padding:0.6em;overflow-x:auto;line-height:1.3}\
code{font-family:monospace}\
nav ul{padding-left:1.2em}\
section.doc{border-top:2px solid #ccc;margin-top:2em}";

/// documentation/index.html of `info` in `flavour`, with binaries for `platforms` (their
/// folder names): what the FMU is, its variables and the pages of `docs`.
pub fn documentation(info: &ModelInfo, flavour: Flavour, platforms: &[&str], docs: &Docs<'_>) -> String {
    let pages: Vec<(&str, String, String)> = docs
        .pages
        .iter()
        .map(|(file, markdown)| {
            let (title, html) = render_markdown(file, markdown, docs.pages);
            (doc_id(file), title, html)
        })
        .collect();
    let mut html = format!(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><meta name=\"viewport\" content=\"width=device-width, initial-scale=1\"><title>{name}</title><style>{STYLE}</style></head><body>\n<h1>{name}</h1>\n<p>{description}</p>\n<p>{summary} Binaries for {platforms}. Generated by {generator} from the same variable table as modelDescription.xml.</p>\n",
        summary = flavour.summary(),
        platforms = platforms.join(", "),
        name = html_escape(info.model_name),
        description = html_escape(info.description),
        generator = html_escape(docs.generator),
    );
    let sections = (docs.sections)(info);
    if !sections.is_empty() {
        html.push_str("<p>What this FMU computes:</p>\n<ul>\n");
        for (label, target) in sections {
            let href = link_target(target, "", docs.pages)
                .unwrap_or_else(|| panic!("{target}: a link into the documentation"));
            html.push_str(&format!(
                "<li><a href=\"{}\">{}</a></li>\n",
                html_escape(&href),
                html_escape(label)
            ));
        }
        html.push_str("</ul>\n");
    }
    html.push_str("<nav><h2>Contents</h2>\n<ul>\n<li><a href=\"#variables\">Variables</a></li>\n");
    for (id, title, _) in &pages {
        html.push_str(&format!("<li><a href=\"#{id}\">{}</a></li>\n", html_escape(title)));
    }
    html.push_str("</ul></nav>\n<section id=\"variables\">\n<h2>Variables</h2>\n");
    for (title, causality) in
        [("Inputs", Causality::Input), ("Outputs", Causality::Output), ("Parameters", Causality::Parameter)]
    {
        html.push_str(&format!(
            "<h3>{title}</h3>\n<table border=\"1\" cellspacing=\"0\" cellpadding=\"3\">\n<tr><th>name</th><th>type</th><th>unit</th><th>start</th><th>description</th></tr>\n"
        ));
        for v in info.variables.iter().filter(|v| v.causality == causality) {
            let unit = match v.kind {
                Kind::Real { unit: Some(u) } => u,
                _ => "",
            };
            let start = v.start.map(|s| s.to_string()).unwrap_or_default();
            html.push_str(&format!(
                "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                html_escape(&v.name),
                v.type_name(),
                html_escape(unit),
                start,
                html_escape(&v.description)
            ));
        }
        html.push_str("</table>\n");
    }
    html.push_str("</section>\n");
    for (id, _, body) in &pages {
        html.push_str(&format!("<section class=\"doc\" id=\"{id}\">\n{body}</section>\n"));
    }
    html.push_str("</body></html>\n");
    html
}
