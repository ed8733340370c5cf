#![doc = include_str!("../README.md")]
#![warn(missing_docs)]

pub mod allan;
pub mod denoise;
pub mod dwt;
pub mod error;
pub mod log;
pub mod noise;
pub mod swt;
pub mod synth;
pub mod threshold;
pub mod wavelet;

mod alloc;
mod lanes;
mod scale;

#[cfg(target_arch = "wasm32")]
mod wasm;

pub use error::{Error, Result};
