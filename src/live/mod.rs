//! The live sensor (issue 20): sources of a stream's bytes ([`port`]; the simulated board
//! [`sim`], a replay [`replay`], the platform's serial port [`serial`]) and the pipeline that
//! turns them into the lab's current readings ([`pipeline`]).

pub mod pipeline;
pub mod port;
pub mod serial;
