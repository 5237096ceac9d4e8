//! fmu-build: packs, per model of the catalogue, one FMI 2.0 FMU and two FMI 3.0 FMUs
//! (array and scalar form), each co-simulation and model exchange, all with the same
//! binaries: the shared libraries given with `--binary PLATFORM=PATH`, one per platform
//! (scripts/build-fmus.sh builds them for x86_64-linux, x86_64-windows and aarch64-linux),
//! or else the rov-fmu library built here for this machine alone.
//!
//!     cargo run -p fmu-build --release [-- --out DIR] [--binary PLATFORM=PATH …]
//!     cargo run -p fmu-build --release -- --update-model-descriptions | --check
//!
//! A platform goes into the FMI 2.0 archives under its FMI 2.0 folder (linux64, win64, …)
//! and into the FMI 3.0 ones under its platform tuple (x86_64-linux, …); FMI 2.0 has no
//! folder for aarch64, so an aarch64 binary goes into the FMI 3.0 archives only.
//!
//! Next to each FMU it writes <modelName>_OspModelDescription.xml (see osp.rs).
//!
//! Each FMU's documentation/index.html holds its variable tables and the project's
//! documentation (docs/model.md, experiment.md, actuators.md, platforms.md) rendered to
//! HTML, so that the .fmu alone tells what it computes.
//!
//! The archives are reproducible: fixed entry order, timestamps and permissions, and the
//! documentation compiled in with `include_str!`, so the same sources and toolchain give
//! byte-identical .fmu files.

use std::collections::HashMap;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

use clap::Parser;
use pulldown_cmark::{CowStr, Event, HeadingLevel, Options, Tag, TagEnd};
use rov_fmu::fmi::layout::Form;
use rov_fmu::fmi::variables::{Causality, Kind};
use rov_fmu::fmi::{model_description3_xml, model_description_xml, ModelInfo, TableBuilder};
use rov_fmu::models::vehicle_parameters::VehicleParameters;
use rov_fmu::physics::Vehicle;
use zip::write::SimpleFileOptions;

mod osp;

/// Packs FMI 2.0 and FMI 3.0 FMUs (co-simulation and model exchange) per model, with a binary per platform.
///
/// Without options it builds the rov-fmu library for this machine and writes one .fmu per
/// model (FMI 2.0) to <target>/fmu, the FMI 3.0 ones to <target>/fmu/fmi3 (vectors and
/// matrices as arrays) and <target>/fmu/fmi3-scalar (one scalar per element), and warns if
/// the checked-in model descriptions or parameter sets are stale.
#[derive(Debug, Parser)]
#[command(name = "fmu-build", version)]
struct Cli {
    /// Folder to write the .fmu files to [default: <target dir>/fmu]
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,

    /// Rewrite modelDescription/*.xml (FMI 2.0), modelDescription/fmi3*/*.xml (FMI 3.0) and
    /// parameters/*.ssv from the variable tables, then stop (builds no FMU)
    #[arg(long, conflicts_with = "check")]
    update_model_descriptions: bool,

    /// Fail if modelDescription/ (FMI 2.0 and 3.0) or parameters/*.ssv differ from what the variable
    /// tables generate (builds no FMU)
    #[arg(long)]
    check: bool,

    /// Pack this shared library as the binary of PLATFORM (an FMI 3.0 platform tuple such as
    /// x86_64-linux, x86_64-windows, aarch64-linux); repeat for each platform. Without it,
    /// fmu-build builds the library for this machine and packs that alone.
    #[arg(long, value_name = "PLATFORM=PATH", value_parser = parse_binary, conflicts_with_all = ["check", "update_model_descriptions"])]
    binary: Vec<(Platform, PathBuf)>,
}

fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("fmu-build lives inside the workspace")
        .to_path_buf()
}

fn target_dir(root: &Path) -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR").map(PathBuf::from).unwrap_or_else(|| root.join("target"))
}

/// `cargo build --release --lib -p rov-fmu`, returning the shared library's path.
fn build_library(root: &Path) -> Result<PathBuf, String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let status = Command::new(cargo)
        .args(["build", "--release", "--lib", "-p", "rov-fmu"])
        .current_dir(root)
        .status()
        .map_err(|e| format!("cannot run cargo: {e}"))?;
    if !status.success() {
        return Err(format!("cargo build failed ({status})"));
    }
    let library = target_dir(root).join("release").join(format!(
        "{}rov_fmu{}",
        std::env::consts::DLL_PREFIX,
        std::env::consts::DLL_SUFFIX
    ));
    if library.is_file() {
        Ok(library)
    } else {
        Err(format!("the build did not produce {}", library.display()))
    }
}

/// A platform an FMU can carry a binary for: its FMI 3.0 platform tuple (FMI 3.0, section
/// 2.5.1.1), its FMI 2.0 folder where FMI 2.0 has one (section 2.3), and the file suffix of
/// a shared library there.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Platform {
    pub tuple: &'static str,
    pub fmi2_folder: Option<&'static str>,
    pub suffix: &'static str,
}

/// Every platform fmu-build knows, in the order their binaries go into an archive.
pub const PLATFORMS: [Platform; 7] = [
    Platform { tuple: "x86_64-linux", fmi2_folder: Some("linux64"), suffix: ".so" },
    Platform { tuple: "x86-linux", fmi2_folder: Some("linux32"), suffix: ".so" },
    Platform { tuple: "aarch64-linux", fmi2_folder: None, suffix: ".so" },
    Platform { tuple: "x86_64-windows", fmi2_folder: Some("win64"), suffix: ".dll" },
    Platform { tuple: "x86-windows", fmi2_folder: Some("win32"), suffix: ".dll" },
    Platform { tuple: "x86_64-darwin", fmi2_folder: Some("darwin64"), suffix: ".dylib" },
    Platform { tuple: "aarch64-darwin", fmi2_folder: None, suffix: ".dylib" },
];

impl Platform {
    pub fn by_tuple(tuple: &str) -> Option<Platform> {
        PLATFORMS.iter().copied().find(|p| p.tuple == tuple)
    }

    /// The platform of the machine fmu-build runs on.
    pub fn host() -> Result<Platform, String> {
        let arch = std::env::consts::ARCH;
        let os = match std::env::consts::OS {
            "macos" => "darwin",
            os => os,
        };
        Platform::by_tuple(&format!("{arch}-{os}"))
            .ok_or_else(|| format!("no FMI platform for {}/{}", std::env::consts::OS, std::env::consts::ARCH))
    }

    /// The folder under binaries/ of this platform in an FMU of `flavour`, if it has one.
    fn folder(self, flavour: Flavour) -> Option<&'static str> {
        match flavour {
            Flavour::Fmi2 => self.fmi2_folder,
            Flavour::Fmi3(_) => Some(self.tuple),
        }
    }
}

/// `--binary PLATFORM=PATH`: the shared library to pack for one platform.
fn parse_binary(text: &str) -> Result<(Platform, PathBuf), String> {
    let (tuple, path) =
        text.split_once('=').ok_or_else(|| format!("expected PLATFORM=PATH, got {text:?}"))?;
    let platform = Platform::by_tuple(tuple).ok_or_else(|| {
        let known: Vec<&str> = PLATFORMS.iter().map(|p| p.tuple).collect();
        format!("unknown platform {tuple:?} (known: {})", known.join(", "))
    })?;
    if path.is_empty() {
        return Err(format!("no path for {tuple}"));
    }
    Ok((platform, PathBuf::from(path)))
}

/// One kind of FMU this tool packs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Flavour {
    Fmi2,
    Fmi3(Form),
}

const FLAVOURS: [Flavour; 3] = [Flavour::Fmi2, Flavour::Fmi3(Form::Array), Flavour::Fmi3(Form::Scalar)];

impl Flavour {
    /// The sub-folder of the output and of modelDescription/ ("" for FMI 2.0).
    fn folder(self) -> &'static str {
        match self {
            Flavour::Fmi2 => "",
            Flavour::Fmi3(form) => form.folder(),
        }
    }

    fn model_description(self, info: &ModelInfo) -> String {
        match self {
            Flavour::Fmi2 => model_description_xml(info),
            Flavour::Fmi3(form) => model_description3_xml(info, form),
        }
    }

    /// What the documentation page says of the FMU's interface.
    fn summary(self) -> &'static str {
        match self {
            Flavour::Fmi2 => "FMI 2.0 co-simulation and model exchange.",
            Flavour::Fmi3(Form::Array) => {
                "FMI 3.0 co-simulation and model exchange; vectors and matrices are Float64 arrays (one value reference each, elements in row-major order)."
            }
            Flavour::Fmi3(Form::Scalar) => {
                "FMI 3.0 co-simulation and model exchange; every vector and matrix element is a scalar variable, as in the FMI 2.0 FMU."
            }
        }
    }
}

fn html_escape(text: &str) -> String {
    text.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

/// The documentation packed into every FMU: (file name, markdown), in page order.
const DOCS: [(&str, &str); 4] = [
    ("model.md", include_str!("../../docs/model.md")),
    ("experiment.md", include_str!("../../docs/experiment.md")),
    ("actuators.md", include_str!("../../docs/actuators.md")),
    ("platforms.md", include_str!("../../docs/platforms.md")),
];

/// The sections of the documentation that say what one FMU computes: (label, link target
/// in the form `file.md#heading-slug`).
fn relevant_sections(model_identifier: &str) -> &'static [(&'static str, &'static str)] {
    match model_identifier {
        "RovPlant" => &[
            ("Plant equations E1 to E6", "model.md#2-plant-equations-e1-to-e6"),
            ("Integration inside a communication step", "model.md#3-integration-inside-a-communication-step"),
            ("Vehicle parameter sets", "model.md#vehicle-parameter-sets"),
        ],
        "Mcsmc" => &[
            (
                "E8, model-compensated sliding mode control",
                "model.md#e8-mcsmc-model-compensated-sliding-mode-control",
            ),
            ("Tracking errors", "model.md#tracking-errors"),
            ("Thrust limits", "model.md#thrust-limits"),
            ("The nominal model: E1 to E6", "model.md#2-plant-equations-e1-to-e6"),
            ("Vehicle parameter sets", "model.md#vehicle-parameter-sets"),
        ],
        "Lsm" => &[
            ("E7, conventional sliding mode control", "model.md#e7-lsm-conventional-sliding-mode-control"),
            ("Tracking errors", "model.md#tracking-errors"),
            ("Thrust limits", "model.md#thrust-limits"),
            ("The nominal model: E1 to E6", "model.md#2-plant-equations-e1-to-e6"),
            ("Vehicle parameter sets", "model.md#vehicle-parameter-sets"),
        ],
        "Trajectory" => &[("Reference trajectory", "model.md#reference-trajectory")],
        "Disturbance" => &[("Disturbance", "model.md#disturbance")],
        "Thrusters" => &[
            ("E11, allocation matrix", "actuators.md#e11-allocation-matrix"),
            ("E12, thrust limits", "actuators.md#e12-thrust-limits"),
            ("Allocation with the limits", "actuators.md#allocation-with-the-limits"),
            ("Actuator dynamics", "actuators.md#actuator-dynamics"),
        ],
        "Current" => &[
            ("E10, current velocity", "actuators.md#e10-current-velocity"),
            ("Gauss-Markov speed", "actuators.md#gaussmarkov-speed"),
        ],
        _ => &[],
    }
}

/// The HTML id of a documentation file's section: "model.md" -> "model".
fn doc_id(file: &str) -> &str {
    file.strip_suffix(".md").unwrap_or(file)
}

/// A heading's anchor as GitHub forms it, so that links written for the repository work
/// in the FMU too: lower case, letters, digits, '-' and '_' kept, spaces to '-', the rest
/// dropped.
fn slug(text: &str) -> String {
    text.to_lowercase()
        .chars()
        .filter_map(|c| match c {
            ' ' => Some('-'),
            c if c.is_alphanumeric() || c == '-' || c == '_' => Some(c),
            _ => None,
        })
        .collect()
}

/// Where a link of the markdown points to in the single documentation page: `None` for a
/// relative link to something the FMU does not contain (the link is then dropped, its
/// text kept).
fn link_target(dest: &str, this_doc: &str) -> Option<String> {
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
        DOCS.iter().map(|(f, _)| *f).find(|f| *f == name)?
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
fn render_markdown(file: &str, markdown: &str) -> (String, String) {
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
        Event::Start(Tag::Link { link_type, dest_url, title, id }) => match link_target(&dest_url, file) {
            Some(target) => {
                Some(Event::Start(Tag::Link { link_type, dest_url: CowStr::from(target), title, id }))
            }
            None => {
                dropping_link = true;
                None
            }
        },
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

/// documentation/index.html: what the FMU is, its variables (from the same table as
/// modelDescription.xml) and the equations and definitions it implements.
fn documentation(info: &ModelInfo, flavour: Flavour, platforms: &[&str]) -> String {
    let docs: Vec<(&str, String, String)> = DOCS
        .iter()
        .map(|(file, markdown)| {
            let (title, html) = render_markdown(file, markdown);
            (doc_id(file), title, html)
        })
        .collect();
    let mut html = format!(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><meta name=\"viewport\" content=\"width=device-width, initial-scale=1\"><title>{name}</title><style>{STYLE}</style></head><body>\n<h1>{name}</h1>\n<p>{description}</p>\n<p>{summary} Binaries for {platforms}. Generated by rov-fmu {version} from the same variable table as modelDescription.xml.</p>\n",
        summary = flavour.summary(),
        platforms = platforms.join(", "),
        name = html_escape(info.model_name),
        description = html_escape(info.description),
        version = env!("CARGO_PKG_VERSION"),
    );
    let sections = relevant_sections(info.model_identifier);
    if !sections.is_empty() {
        html.push_str("<p>What this FMU computes:</p>\n<ul>\n");
        for (label, target) in sections {
            let href = link_target(target, "").expect("a link into the documentation");
            html.push_str(&format!(
                "<li><a href=\"{}\">{}</a></li>\n",
                html_escape(&href),
                html_escape(label)
            ));
        }
        html.push_str("</ul>\n");
    }
    html.push_str("<nav><h2>Contents</h2>\n<ul>\n<li><a href=\"#variables\">Variables</a></li>\n");
    for (id, title, _) in &docs {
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
    for (id, _, body) in &docs {
        html.push_str(&format!("<section class=\"doc\" id=\"{id}\">\n{body}</section>\n"));
    }
    html.push_str("</body></html>\n");
    html
}

/// An SSP parameter set (.ssv) of a vehicle, with the parameter names the plant and the
/// controllers share, made from the same declarations as their variable tables.
fn vehicle_parameter_set(name: &str, vehicle: &Vehicle, source: &str) -> String {
    let mut table = TableBuilder::new();
    VehicleParameters::declare(&mut table, vehicle, "vehicle");
    let mut xml = format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<!-- {name}: {}. Generated by fmu-build from the vehicle parameter table. -->\n<ssv:ParameterSet xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\" xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" version=\"1.0\" name=\"{name}\">\n  <ssv:Parameters>\n",
        html_escape(source)
    );
    for v in table.finish() {
        let unit = match v.kind {
            Kind::Real { unit: Some(u) } => format!(" unit=\"{u}\""),
            _ => String::new(),
        };
        xml.push_str(&format!(
            "    <ssv:Parameter name=\"{}\"><ssv:Real value=\"{:?}\"{unit}/></ssv:Parameter>\n",
            html_escape(&v.name),
            v.start.expect("parameters have start values")
        ));
    }
    xml.push_str("  </ssv:Parameters>\n</ssv:ParameterSet>\n");
    xml
}

/// The generated files that are checked in: model descriptions, OSP model descriptions and
/// vehicle parameter sets.
pub fn generated_files() -> Vec<(PathBuf, String)> {
    let mut files: Vec<(PathBuf, String)> = FLAVOURS
        .iter()
        .flat_map(|&flavour| {
            rov_fmu::catalogue().iter().map(move |entry| {
                let info = (entry.info)();
                (
                    PathBuf::from("modelDescription")
                        .join(flavour.folder())
                        .join(format!("{}.xml", info.model_identifier)),
                    flavour.model_description(info),
                )
            })
        })
        .collect();
    files.extend(rov_fmu::catalogue().iter().map(|entry| {
        let info = (entry.info)();
        (
            PathBuf::from("modelDescription/osp").join(osp::file_name(info)),
            osp::osp_model_description_xml(info),
        )
    }));
    files.push((
        PathBuf::from("parameters/BlueROV2Heavy.ssv"),
        vehicle_parameter_set(
            "BlueROV2Heavy",
            &Vehicle::bluerov2_heavy(),
            "von Benzon et al. 2022, J. Mar. Sci. Eng. 10, 1898",
        ),
    ));
    files.push((
        PathBuf::from("parameters/RexROV.ssv"),
        vehicle_parameter_set(
            "RexROV",
            &Vehicle::rexrov(),
            "UUV Simulator uuv_descriptions (after Berg 2012), converted to FRD",
        ),
    ));
    files
}

/// One shared library to pack, read once for every FMU.
struct Binary {
    platform: Platform,
    bytes: Vec<u8>,
}

/// The binaries/ entries of an FMU of `flavour`: one per platform that the flavour has a
/// folder for, in the order of [`PLATFORMS`].
fn binary_entries<'a>(info: &ModelInfo, flavour: Flavour, binaries: &'a [Binary]) -> Vec<(String, &'a [u8])> {
    let mut entries: Vec<(usize, String, &[u8])> = binaries
        .iter()
        .filter_map(|binary| {
            let folder = binary.platform.folder(flavour)?;
            let order = PLATFORMS.iter().position(|p| *p == binary.platform).expect("a known platform");
            let name = format!("binaries/{folder}/{}{}", info.model_identifier, binary.platform.suffix);
            Some((order, name, binary.bytes.as_slice()))
        })
        .collect();
    entries.sort_by_key(|(order, _, _)| *order);
    entries.into_iter().map(|(_, name, bytes)| (name, bytes)).collect()
}

fn pack(info: &ModelInfo, flavour: Flavour, binaries: &[Binary], out: &Path) -> Result<PathBuf, String> {
    let path = out.join(format!("{}.fmu", info.model_identifier));
    let binaries = binary_entries(info, flavour, binaries);
    if binaries.is_empty() {
        return Err(format!("{}: no binary for any platform of this FMI version", path.display()));
    }
    let folders: Vec<&str> =
        binaries.iter().map(|(name, _)| name.split('/').nth(1).expect("binaries/<folder>/…")).collect();
    let file = std::fs::File::create(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .last_modified_time(zip::DateTime::default())
        .unix_permissions(0o644);
    let model_description = flavour.model_description(info).into_bytes();
    let documentation = documentation(info, flavour, &folders).into_bytes();
    let mut entries: Vec<(String, &[u8])> = vec![("modelDescription.xml".to_string(), &model_description)];
    entries.extend(binaries);
    entries.push(("documentation/index.html".to_string(), &documentation));
    for (name, bytes) in entries {
        zip.start_file(name.as_str(), options).map_err(|e| format!("{name}: {e}"))?;
        zip.write_all(bytes).map_err(|e| format!("{name}: {e}"))?;
    }
    zip.finish().map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(path)
}

fn run(cli: Cli) -> Result<(), String> {
    let root = workspace_root();
    let out = cli.out.unwrap_or_else(|| target_dir(&root).join("fmu"));
    let catalogue = rov_fmu::catalogue();
    if cli.update_model_descriptions {
        for (relative, text) in generated_files() {
            let path = root.join(relative);
            std::fs::create_dir_all(path.parent().expect("a folder"))
                .map_err(|e| format!("{}: {e}", path.display()))?;
            std::fs::write(&path, text).map_err(|e| format!("{}: {e}", path.display()))?;
            println!("wrote {}", path.display());
        }
        return Ok(());
    }
    let stale: Vec<String> = generated_files()
        .into_iter()
        .filter(|(relative, text)| {
            std::fs::read_to_string(root.join(relative)).ok().as_deref() != Some(text.as_str())
        })
        .map(|(relative, _)| relative.display().to_string())
        .collect();
    if cli.check {
        return if stale.is_empty() {
            Ok(())
        } else {
            Err(format!(
                "stale checked-in files: {} (run with --update-model-descriptions)",
                stale.join(", ")
            ))
        };
    }
    if !stale.is_empty() {
        eprintln!(
            "fmu-build: warning: the checked-in copies of {} differ from the tables (run with --update-model-descriptions)",
            stale.join(", ")
        );
    }
    let libraries =
        if cli.binary.is_empty() { vec![(Platform::host()?, build_library(&root)?)] } else { cli.binary };
    let mut binaries: Vec<Binary> = Vec::new();
    for (platform, path) in libraries {
        if binaries.iter().any(|b| b.platform == platform) {
            return Err(format!("two binaries for {}", platform.tuple));
        }
        let bytes = std::fs::read(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        binaries.push(Binary { platform, bytes });
    }
    for flavour in FLAVOURS {
        let folder = out.join(flavour.folder());
        std::fs::create_dir_all(&folder).map_err(|e| format!("{}: {e}", folder.display()))?;
        for entry in catalogue {
            let info = (entry.info)();
            let path = pack(info, flavour, &binaries, &folder)?;
            println!("{}", path.display());
            // libcosim (FMI 2.0) reads an FMU's OSP model description from the FMU's folder.
            if flavour == Flavour::Fmi2 {
                let osp_path = folder.join(osp::file_name(info));
                std::fs::write(&osp_path, osp::osp_model_description_xml(info))
                    .map_err(|e| format!("{}: {e}", osp_path.display()))?;
            }
        }
    }
    Ok(())
}

fn main() -> ExitCode {
    match run(Cli::parse()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("fmu-build: {e}");
            ExitCode::FAILURE
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The values of every `attribute="…"` in `html`.
    fn attribute_values<'a>(html: &'a str, attribute: &str) -> Vec<&'a str> {
        let pattern = format!(" {attribute}=\"");
        html.match_indices(&pattern)
            .map(|(i, _)| {
                let rest = &html[i + pattern.len()..];
                &rest[..rest.find('"').expect("a closed attribute")]
            })
            .collect()
    }

    #[test]
    fn slugs_follow_github() {
        assert_eq!(slug("E4. Coriolis and centripetal forces"), "e4-coriolis-and-centripetal-forces");
        assert_eq!(slug("Plant equations E1 to E6"), "plant-equations-e1-to-e6");
        assert_eq!(slug("The model: equations and definitions"), "the-model-equations-and-definitions");
    }

    #[test]
    fn links_point_into_the_page_or_are_dropped() {
        assert_eq!(link_target("#e1-kinematics", "model.md").unwrap(), "#model-e1-kinematics");
        assert_eq!(link_target("model.md#metrics", "experiment.md").unwrap(), "#model-metrics");
        assert_eq!(link_target("experiment.md", "model.md").unwrap(), "#experiment");
        assert_eq!(link_target("https://fmi-standard.org", "model.md").unwrap(), "https://fmi-standard.org");
        assert_eq!(link_target("../README.md", "model.md"), None);
    }

    /// Every FMU's page holds its variables and the docs, and every link within the page
    /// lands on an element that exists, exactly once.
    #[test]
    fn documentation_is_complete_and_its_links_resolve() {
        for entry in rov_fmu::catalogue() {
            let info = (entry.info)();
            let html = documentation(info, Flavour::Fmi3(Form::Array), &["x86_64-linux"]);
            let ids = attribute_values(&html, "id");
            for id in &ids {
                assert_eq!(
                    ids.iter().filter(|x| *x == id).count(),
                    1,
                    "{}: id {id} twice",
                    info.model_identifier
                );
            }
            for href in attribute_values(&html, "href") {
                if let Some(target) = href.strip_prefix('#') {
                    assert!(ids.contains(&target), "{}: broken link {href}", info.model_identifier);
                } else {
                    assert!(
                        href.starts_with("https://"),
                        "{}: link {href} leaves the FMU",
                        info.model_identifier
                    );
                }
            }
            for v in &info.variables {
                assert!(html.contains(&format!("<td>{}</td>", html_escape(&v.name))), "{}", v.name);
            }
            for tag in ["E1", "E2", "E3", "E4", "E5", "E6", "E7", "E8"] {
                assert!(html.contains(&format!("id=\"model-{}", tag.to_lowercase())), "{tag} missing");
            }
            assert!(html.contains("id=\"experiment-4-metrics\""));
            assert!(html.contains("id=\"experiment-5-communication-step\""));
            assert!(!relevant_sections(info.model_identifier).is_empty());
        }
    }

    #[test]
    fn binaries_are_named_by_platform_tuple() {
        let (platform, path) = parse_binary("x86_64-windows=/tmp/rov_fmu.dll").unwrap();
        assert_eq!((platform.fmi2_folder, platform.suffix), (Some("win64"), ".dll"));
        assert_eq!(path, PathBuf::from("/tmp/rov_fmu.dll"));
        assert!(parse_binary("aarch64-linux=a=b.so").is_ok(), "a path may contain '='");
        assert!(parse_binary("linux64=/tmp/x.so").unwrap_err().contains("known: x86_64-linux"));
        assert!(parse_binary("x86_64-linux=").is_err());
        assert!(parse_binary("/tmp/x.so").unwrap_err().contains("PLATFORM=PATH"));
        assert!(Platform::host().is_ok());
    }

    /// FMI 2.0 archives get the platforms FMI 2.0 has folders for, FMI 3.0 ones all, in
    /// the order of PLATFORMS whatever the order given.
    #[test]
    fn each_fmi_version_gets_the_platforms_it_has_folders_for() {
        let info = (rov_fmu::catalogue()[0].info)();
        let id = info.model_identifier;
        let binaries: Vec<Binary> = ["aarch64-linux", "x86_64-windows", "x86_64-linux"]
            .iter()
            .map(|t| Binary { platform: Platform::by_tuple(t).unwrap(), bytes: t.as_bytes().to_vec() })
            .collect();
        let names = |flavour| -> Vec<(String, Vec<u8>)> {
            binary_entries(info, flavour, &binaries).into_iter().map(|(n, b)| (n, b.to_vec())).collect()
        };
        assert_eq!(
            names(Flavour::Fmi2),
            [
                (format!("binaries/linux64/{id}.so"), b"x86_64-linux".to_vec()),
                (format!("binaries/win64/{id}.dll"), b"x86_64-windows".to_vec()),
            ]
        );
        let fmi3: Vec<String> = names(Flavour::Fmi3(Form::Scalar)).into_iter().map(|(n, _)| n).collect();
        assert_eq!(
            fmi3,
            [
                format!("binaries/x86_64-linux/{id}.so"),
                format!("binaries/aarch64-linux/{id}.so"),
                format!("binaries/x86_64-windows/{id}.dll"),
            ]
        );
        let only_arm = [Binary { platform: Platform::by_tuple("aarch64-linux").unwrap(), bytes: vec![1] }];
        let out = std::env::temp_dir().join(format!("fmu-build-test-{}", std::process::id()));
        std::fs::create_dir_all(&out).unwrap();
        assert!(pack(info, Flavour::Fmi2, &only_arm, &out).unwrap_err().contains("no binary"));
        assert!(pack(info, Flavour::Fmi3(Form::Array), &only_arm, &out).is_ok());
        std::fs::remove_dir_all(&out).unwrap();
    }

    #[test]
    fn command_line() {
        use clap::CommandFactory;
        Cli::command().debug_assert();
        let cli = Cli::try_parse_from(["fmu-build", "--out", "/tmp/x", "--check"]).unwrap();
        assert_eq!(cli.out, Some(PathBuf::from("/tmp/x")));
        assert!(cli.check && !cli.update_model_descriptions);
        assert!(Cli::try_parse_from(["fmu-build", "--check", "--update-model-descriptions"]).is_err());
        assert!(Cli::try_parse_from(["fmu-build", "--out"]).is_err());
        assert!(Cli::try_parse_from(["fmu-build", "--bogus"]).is_err());
        let cli = Cli::try_parse_from([
            "fmu-build",
            "--binary",
            "x86_64-linux=a.so",
            "--binary",
            "x86_64-windows=b.dll",
        ])
        .unwrap();
        assert_eq!(cli.binary.len(), 2);
        assert!(Cli::try_parse_from(["fmu-build", "--binary", "x86_64-linux=a.so", "--check"]).is_err());
    }
}
