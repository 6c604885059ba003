//! The position controller every pump-driven architecture shares (§5.5.1): P(I) on the position
//! error, a flow gain, and the locker that resets the loop inside its tolerance. The rest of
//! the VSDEHA's control chain (Figure 5.8) is the VSDEHA's own (`vsdeha::control`).

pub mod position_controller;

pub use position_controller::PositionController;
