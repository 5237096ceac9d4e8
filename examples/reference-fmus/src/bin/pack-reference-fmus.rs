//! Packs BouncingBall, VanDerPol and Feedthrough into FMUs with the generic packer:
//!
//!     cargo run --release -p reference-fmus --bin pack-reference-fmus -- [--out DIR] [--binary PLATFORM=PATH …]
//!
//! FMI 2.0 into DIR (default target/fmu/reference-fmus), FMI 3.0 into DIR/fmi3 (arrays) and
//! DIR/fmi3-scalar; without --binary it builds this library for this machine and packs it.

use std::path::Path;
use std::process::ExitCode;

use fmu_pack::cli::{self, Library};
use fmu_pack::Docs;

/// The page each FMU's documentation holds besides its variables.
const PAGES: [(&str, &str); 1] = [("reference-fmus.md", include_str!("../../README.md"))];

fn main() -> ExitCode {
    let workspace = Path::new(env!("CARGO_MANIFEST_DIR"));
    cli::main(
        &reference_fmus::CATALOGUE,
        &Library {
            workspace,
            package: "reference-fmus",
            lib_name: "reference_fmus",
            docs: Docs {
                pages: &PAGES,
                sections: &|_| Vec::new(),
                generator: concat!("reference-fmus ", env!("CARGO_PKG_VERSION")),
            },
        },
    )
}
