//! ADMIRE-like delta-canard aircraft (issue: aircraft and roll-turn harness). Not built yet.
