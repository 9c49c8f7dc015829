//! XML-RPC as the master and other nodes send it: calls and responses parse or fail,
//! never panic; what parses re-encodes and parses to the same value.
#![no_main]

use babble_ros::xmlrpc;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    if let Ok((method, params)) = xmlrpc::parse_call(text) {
        let again = xmlrpc::parse_call(&xmlrpc::encode_call(&method, &params)).expect("what babble encodes parses");
        // Debug text, so a NaN double compares equal to itself.
        assert_eq!(format!("{again:?}"), format!("{:?}", (method, params)));
    }
    if let Ok(v) = xmlrpc::parse_response(text) {
        let again = xmlrpc::parse_response(&xmlrpc::encode_response(&v)).expect("what babble encodes parses");
        assert_eq!(format!("{again:?}"), format!("{v:?}"));
    }
});
