//! Shared helpers of the integration tests.
#![allow(dead_code)]

pub mod golden;
pub mod naive_dwt;
pub mod segments;
