//! The integration tests, one binary: each module is one feature. See tests/README.md.

/// A faster allocator for the algebra the tests run in this process (see Cargo.toml).
#[global_allocator]
static ALLOC: mimalloc::MiMalloc = mimalloc::MiMalloc;

mod angles;
mod arithmetic;
mod base_tool;
mod book;
mod budgets;
mod chapters;
mod cliffs;
mod codegen;
mod common;
mod compactness;
mod conditioning;
mod convert;
mod dh_forward;
mod diagnostics;
mod dynamics;
mod dynamics_code;
mod dynamics_grade;
mod figures2d;
mod figures3d;
mod files;
mod front_page;
mod fuzz_regressions;
mod grade;
mod guide;
mod ik;
mod ik_codegen;
mod ik_spatial;
mod ik_spatial_convert;
mod kind_names;
mod latex_compiles;
mod layers;
mod lessons;
mod markdown_host;
mod motion;
mod noise;
mod ops;
mod practice;
mod practice_grade;
mod printed;
mod properties;
mod robots;
mod solve_out;
mod steps;
mod tex_injection;
mod trajectory_grade;
mod words;
