//! FMI 2.0 co-simulation export (see abi.rs for the C boundary).
