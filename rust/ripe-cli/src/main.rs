//! # `ripe` — the command line of Ripe
//!
//! Generates produce variants (paper §III-A) and their ageing textures (§III-B) in batch,
//! builds a small virtual market scene, renders contact sheets without a GPU, validates presets
//! and prints their schema. Every failure is one line on stderr and a non-zero exit; no file is
//! overwritten without `--force`, and none is left half-written.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};

mod age;
mod common;
mod console;
mod font;
mod generate;
mod grade;
mod market;
mod out;
mod produce;
mod render;
mod schema;

/// A failed command: one line for stderr and an exit code.
#[derive(Debug)]
pub struct Failure {
    message: String,
    code: u8,
}

impl Failure {
    /// A failure with exit code 1.
    pub fn new(message: impl Into<String>) -> Self {
        Failure {
            message: message.into(),
            code: 1,
        }
    }

    /// Stop now without a word, exit 0: the reader of stdout went away (a closed pipe).
    pub fn quiet() -> Self {
        Failure {
            message: String::new(),
            code: 0,
        }
    }
}

impl From<ripe::Error> for Failure {
    fn from(e: ripe::Error) -> Self {
        Failure::new(e.to_string())
    }
}

#[derive(Parser)]
#[command(name = "ripe", version = ripe::VERSION, about = "Procedural fruits and vegetables with variability in shape, aspect and time")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// List the built-in species presets.
    Presets,
    /// Check a preset file; prints every error with its JSON path and a hint (exit 0 or 1).
    Validate {
        /// The preset JSON file.
        file: PathBuf,
    },
    /// Print the JSON Schema of a species preset (or, with --markdown, the format reference).
    Schema {
        /// Print the Markdown preset format reference instead of the JSON Schema.
        #[arg(long)]
        markdown: bool,
    },
    /// Generate N variants of a species with their textures and a manifest.
    Generate {
        /// Built-in preset id (see `ripe presets`) or a preset JSON file.
        preset: String,
        /// Seed of the first variant; variant i uses seed + i.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Number of variants.
        #[arg(long, default_value_t = 1)]
        count: u32,
        /// Deformity in [0, 1]: 0 standard, 1 very misshapen.
        #[arg(long, default_value_t = 0.0, value_parser = common::parse_unit)]
        deformity: f32,
        /// Calibrated level K/N (like 2/4, N at most 10) instead of a deformity: each item's
        /// deviation lies in the species' band for that level (the manifest records the item
        /// seed and effective deformity that replay it).
        #[arg(long, conflicts_with = "deformity")]
        level: Option<String>,
        /// Output folder (created when missing).
        #[arg(long)]
        out: PathBuf,
        /// File format.
        #[arg(long, value_enum, default_value_t = generate::Format::Glb)]
        format: generate::Format,
        /// Level of detail to export (0: most detailed).
        #[arg(long, default_value_t = 0)]
        lod: usize,
        /// Worker threads (default: every core); the output is the same for any count.
        #[arg(long, value_parser = clap::value_parser!(u64).range(1..=256))]
        threads: Option<u64>,
        /// Texture edge in texels: 512 (about 0.3–0.4 mm per texel on an apple) reads at arm's
        /// length in a headset; use 1024 for items a participant picks up (4× the memory: 4 MiB
        /// RGBA8 albedo + 2 MiB height per item at 1024², 1 + 0.5 MiB at 512²).
        #[arg(long, default_value_t = 512, value_parser = common::parse_size)]
        size: u32,
        /// Overwrite existing files.
        #[arg(long)]
        force: bool,
    },
    /// Age one item day by day: albedo and height PNGs per day and a strip of the whole ripening.
    Age {
        /// Built-in preset id or a preset JSON file.
        preset: String,
        /// Seed of the item.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Deformity of the item's shape in [0, 1] (as `generate`): 0 standard, 1 very misshapen.
        /// A spawned branch (a growth, a twin, a fork) is aged with its body, on its own skin.
        #[arg(long, default_value_t = 0.0, value_parser = common::parse_unit)]
        deformity: f32,
        /// Days as START:END:STEP (default: the preset's whole ageing, one day apart).
        #[arg(long)]
        days: Option<String>,
        /// Texture edge in texels.
        #[arg(long, default_value_t = 512, value_parser = common::parse_size)]
        size: u32,
        /// Output folder (created when missing).
        #[arg(long)]
        out: PathBuf,
        /// Overwrite existing files.
        #[arg(long)]
        force: bool,
    },
    /// The main job: a small virtual market (species, standard and misshapen, several ages) as a
    /// glTF scene with a manifest and a preview.
    Market {
        /// Output folder (created when missing).
        #[arg(long, default_value = "market")]
        out: PathBuf,
        /// A reduced market (two species, small textures) for tests.
        #[arg(long)]
        small: bool,
        /// Texture edge in texels of every item (default 512, as `generate`; `--small` uses 64):
        /// albedo, normal and roughness maps, 1 + 0.75 + 0.75 MiB per item at 512² uncompressed
        /// (4× that at 1024², for items a participant picks up).
        #[arg(long, value_parser = common::parse_size)]
        size: Option<u32>,
        /// First seed.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Worker threads (default: every core).
        #[arg(long, value_parser = clap::value_parser!(u64).range(1..=256))]
        threads: Option<u64>,
        /// Overwrite existing files.
        #[arg(long)]
        force: bool,
    },
    /// Grade one item day by day: its defects in cm² and its class under its species' standard,
    /// and the first day it reaches each class.
    Grade {
        /// Built-in preset id or a preset JSON file.
        preset: String,
        /// Seed of the item.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Deformity in [0, 1].
        #[arg(long, default_value_t = 0.0, value_parser = common::parse_unit)]
        deformity: f32,
        /// The standard's id (default: the species' own; see rust/ripe/data/grading.json).
        #[arg(long)]
        standard: Option<String>,
        /// Days between reports.
        #[arg(long, default_value_t = 1.0)]
        step: f32,
        /// Atlas edge in texels the defects are measured at.
        #[arg(long, default_value_t = 256, value_parser = common::parse_size)]
        size: u32,
    },
    /// Render a contact sheet of the items in a .glb file or a folder of them.
    Render {
        /// A .glb file or a folder holding .glb files.
        input: PathBuf,
        /// The PNG to write.
        #[arg(long)]
        out: PathBuf,
        /// Edge of each picture in pixels.
        #[arg(long, default_value_t = 192, value_parser = clap::value_parser!(u32).range(16..=2048))]
        cell: u32,
        /// Pictures per row (0: about square).
        #[arg(long, default_value_t = 0)]
        columns: u32,
        /// Where the pictures look from: the whole item from three-quarters above, or a
        /// close-up of its top or bottom end, or both ends (two pictures an item).
        #[arg(long, value_enum, default_value_t = ViewArg::ThreeQuarter)]
        view: ViewArg,
        /// Overwrite an existing output file.
        #[arg(long)]
        force: bool,
    },
}

/// `ripe render --view`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum ViewArg {
    /// 35° to the side, 25° above, the whole item.
    ThreeQuarter,
    /// The top end (stalk, cavity, pole) from 70° above.
    Top,
    /// The bottom end (calyx eye, blossom end) from 70° below.
    Bottom,
    /// Both ends, top then bottom.
    Poles,
}

impl From<ViewArg> for render::View {
    fn from(v: ViewArg) -> Self {
        match v {
            ViewArg::ThreeQuarter => render::View::ThreeQuarter,
            ViewArg::Top => render::View::Top,
            ViewArg::Bottom => render::View::Bottom,
            ViewArg::Poles => render::View::Poles,
        }
    }
}

fn run(cli: Cli) -> Result<(), Failure> {
    match cli.command {
        Command::Presets => {
            for (id, _) in ripe::presets::BUILTIN {
                let s = ripe::presets::builtin(id)?;
                let desc = if s.description.is_empty() {
                    String::new()
                } else {
                    format!(": {}", s.description)
                };
                console::out(&format!("{id:<28} {}{desc}\n", s.name))?;
            }
            Ok(())
        }
        Command::Validate { file } => validate(&file),
        Command::Schema { markdown } => {
            if markdown {
                console::out(&schema::markdown())?;
            } else {
                console::out(&schema::schema_text())?;
            }
            Ok(())
        }
        Command::Generate {
            preset,
            seed,
            count,
            deformity,
            level,
            out,
            format,
            lod,
            threads,
            size,
            force,
        } => generate::run(&generate::Args {
            preset,
            seed,
            count,
            deformity,
            level,
            out,
            format,
            lod,
            threads: common::threads(threads.map(|t| t as usize)),
            size,
            force,
        }),
        Command::Age {
            preset,
            seed,
            deformity,
            days,
            size,
            out,
            force,
        } => age::run(&age::Args {
            preset,
            seed,
            deformity,
            days,
            size,
            out,
            force,
        }),
        Command::Market {
            out,
            small,
            size,
            seed,
            threads,
            force,
        } => market::run(&market::Args {
            out,
            small,
            size: size.unwrap_or(if small {
                market::SMALL_SIZE
            } else {
                market::DEFAULT_SIZE
            }),
            seed,
            threads: common::threads(threads.map(|t| t as usize)),
            force,
        }),
        Command::Grade {
            preset,
            seed,
            deformity,
            standard,
            step,
            size,
        } => grade::run(&preset, seed, deformity, standard.as_deref(), step, size),
        Command::Render {
            input,
            out,
            cell,
            columns,
            view,
            force,
        } => {
            out::claim_file(&out, force)?;
            let items = render::load_path(&input).map_err(Failure::new)?;
            let view = render::View::from(view);
            let (w, h) = render::sheet_size_view(&items, cell, columns, view);
            if w * h > render::MAX_SHEET_PIXELS {
                return Err(Failure::new(format!(
                    "a {w}×{h} contact sheet of {} items is too large (at most {} pixels): use a smaller --cell",
                    items.len(),
                    render::MAX_SHEET_PIXELS
                )));
            }
            let (w, h, rgb) = render::contact_sheet_view(&items, cell, columns, view);
            out::write(&out, &ripe::export::png::rgb8(w, h, &rgb)?)?;
            console::note(&format!(
                "wrote {} ({} items, {w}×{h})",
                out.display(),
                items.len()
            ));
            Ok(())
        }
    }
}

/// `ripe validate`: every error on its own line with the JSON path and a hint from the schema.
fn validate(file: &std::path::Path) -> Result<(), Failure> {
    let text = console::read_preset(file)?;
    let errors: Vec<(String, String)> = match ripe::Species::from_json(&text) {
        Ok(s) => {
            console::out(&format!(
                "{}: ok — {} `{}`, content hash {}\n",
                file.display(),
                s.name,
                s.id,
                s.content_hash()
            ))?;
            return Ok(());
        }
        Err(ripe::Error::Json { path, message }) => vec![(path, message)],
        Err(ripe::Error::Invalid(list)) => list.into_iter().map(|e| (e.path, e.message)).collect(),
        Err(other) => vec![(String::new(), other.to_string())],
    };
    for (path, message) in &errors {
        let at = if path.is_empty() {
            String::new()
        } else {
            format!("{path}: ")
        };
        let mut text = format!("{}: error: {at}{message}\n", file.display());
        if let Some(h) = schema::hint_for(path) {
            text.push_str(&format!("  hint: `{path}` {h}\n"));
        } else if message.contains("unknown field") {
            text.push_str(
                "  hint: check the spelling; `ripe schema --markdown` lists every field\n",
            );
        }
        console::out(&text)?;
    }
    let n = errors.len();
    Err(Failure::new(format!(
        "{}: {n} error{} in the preset",
        file.display(),
        if n == 1 { "" } else { "s" }
    )))
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            use clap::error::ErrorKind;
            if matches!(
                e.kind(),
                ErrorKind::DisplayHelp
                    | ErrorKind::DisplayVersion
                    | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand
            ) {
                let _ = e.print();
                return if e.kind() == ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand {
                    ExitCode::from(2)
                } else {
                    ExitCode::SUCCESS
                };
            }
            // One line: clap's first line without its `error: ` prefix, and where to read more.
            let text = e.render().to_string();
            let first = text.lines().next().unwrap_or("bad arguments");
            let first = first.strip_prefix("error: ").unwrap_or(first);
            console::note(&format!("ripe: error: {first} (see `ripe --help`)"));
            return ExitCode::from(2);
        }
    };
    console::install_interrupt_handler();
    match run(cli).and_then(|()| console::flush()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(f) => {
            if !f.message.is_empty() {
                console::note(&format!("ripe: error: {}", f.message));
            }
            ExitCode::from(f.code)
        }
    }
}
