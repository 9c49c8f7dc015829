//! A TCPROS connection as a peer may send it: a header, then length-prefixed messages.
//! Never panics, and never holds more than the bytes that arrived.
#![no_main]

use babble_ros::tcpros;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let mut r = data;
    if tcpros::read_header(&mut r).is_ok() {
        while let Ok(m) = tcpros::read_message(&mut r) {
            assert!(m.len() <= data.len());
        }
    }
});
