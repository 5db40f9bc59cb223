//! The live sensor (issue 20): sources of a stream's bytes ([`port`]; the simulated board
//! [`sim`], a replay [`replay`], the platform's serial port [`serial`]), the pipeline that
//! turns them into the lab's current readings ([`pipeline`]), and a session's recording
//! ([`record`]).

#[cfg(not(target_arch = "wasm32"))]
pub mod device;
pub mod pipeline;
pub mod port;
pub mod record;
pub mod replay;
pub mod serial;
pub mod session;
pub mod sim;
