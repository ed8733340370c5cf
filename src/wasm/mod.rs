//! The WebAssembly bindings: the only module that knows wasm-bindgen (compiled on wasm32 only).
//!
//! Each binding is thin: it converts JS values at the boundary ([`convert`]), calls the pure-Rust
//! kernels and turns their [`crate::Error`] into a thrown JS `Error` carrying the Rust message
//! (`JsError`). Options arrive as plain JS objects read by serde-wasm-bindgen into camelCase
//! structs with `deny_unknown_fields`, so a misspelled option is an error, never a silent
//! default. Every option field is an `Option`, so `{ level: undefined }` means "default".
//!
//! The JS names and the TypeScript types are in `pkg-template/index.d.ts`; keep them in step.
//! `console_error_panic_hook` is installed at start-up so that a bug still shows a message,
//! but no documented input may reach a panic: inputs are validated here or in the kernels.

mod allan;
mod convert;
mod denoise;
mod log;
mod segments;
mod synth;
mod transform;

use wasm_bindgen::prelude::*;

/// Runs once when the module is instantiated.
#[wasm_bindgen(start)]
fn start() {
    console_error_panic_hook::set_once();
}

/// The crate version (`CARGO_PKG_VERSION`), equal to the npm package version.
#[wasm_bindgen(js_name = version)]
pub fn version() -> String {
    env!("CARGO_PKG_VERSION").to_string()
}
