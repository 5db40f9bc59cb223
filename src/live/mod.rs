//! The live sensor (issue 20): sources of a stream's bytes ([`port`]) and the pipeline that
//! turns them into the lab's current readings.

#[cfg(not(target_arch = "wasm32"))]
pub mod device;
pub mod port;
pub mod serial;
