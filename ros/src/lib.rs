//! # babble-ros: the live arm over ROS 1
//!
//! ```text
//! stage ─► Arm (safety) ─► RosArm ──/musculature/command──► arm stack (or babble sim-arm --ros)
//!                            ▲◄──/musculature/state, /hand_pose (or /training/state_data)──┘
//! ```
//!
//! [`node`] is a small native ROS 1 node — master registration over [`xmlrpc`], the
//! slave API, [`tcpros`] publishing and subscribing — written here because the Rust
//! clients either bind every interface (roslibrust) or hold a global singleton on an
//! old HTTP stack (rosrust), and the protocol is small. [`arm`] is the adapter behind
//! the arm boundary, [`live`] the view topics it publishes beside the commands (markers,
//! events, progress, metrics), [`sim_node`] the simulated arm as a node.

pub mod arm;
pub mod live;
pub mod node;
pub mod preflight;
pub mod sim_node;
pub mod tcpros;
pub mod xmlrpc;

pub use arm::{RosArm, RosConfig, RosConfigError};
pub use node::{Node, NodeConfig, RosError};
