//! The core's integration tests in one binary (one link, the generic code they share compiled
//! once): one module per file, each named after what it tests. no_alloc.rs stays a binary of
//! its own: its counting allocator is the whole binary's.

#[path = "../common/mod.rs"]
mod common;
mod controller;
mod corrections;
mod heading_hold;
mod inputs;
mod landing;
mod leg;
mod levelling;
mod limits;
mod loads;
mod posture_recovery;
mod reach;
mod refusal;
mod robot;
mod rolling;
mod rolling_state;
mod rotation;
mod touchdown;
mod trajectory;
mod walk;
