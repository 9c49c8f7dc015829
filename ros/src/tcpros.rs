//! TCPROS: a connection header (u32 length, then `u32 length + key=value` fields),
//! answered by the other side's header, then length-prefixed messages.

use std::collections::BTreeMap;
use std::io::{Read, Write};

/// Largest header or message accepted (the arm's messages are a few kilobytes).
pub const LIMIT: usize = 64 << 20;

pub fn encode_header(fields: &[(&str, &str)]) -> Vec<u8> {
    let mut body = Vec::new();
    for (k, v) in fields {
        body.extend_from_slice(&((k.len() + 1 + v.len()) as u32).to_le_bytes());
        body.extend_from_slice(k.as_bytes());
        body.push(b'=');
        body.extend_from_slice(v.as_bytes());
    }
    let mut out = (body.len() as u32).to_le_bytes().to_vec();
    out.extend(body);
    out
}

pub fn write_header(w: &mut impl Write, fields: &[(&str, &str)]) -> std::io::Result<()> {
    w.write_all(&encode_header(fields))
}

fn read_len(r: &mut impl Read) -> std::io::Result<usize> {
    let mut b = [0u8; 4];
    r.read_exact(&mut b)?;
    let n = u32::from_le_bytes(b) as usize;
    if n > LIMIT {
        return Err(std::io::Error::new(std::io::ErrorKind::InvalidData, format!("a {n}-byte TCPROS frame")));
    }
    Ok(n)
}

/// Exactly `n` bytes, the buffer grown as they arrive: a peer's length prefix reserves
/// nothing until its bytes are really there.
fn read_n(r: &mut impl Read, n: usize) -> std::io::Result<Vec<u8>> {
    let mut buf = Vec::with_capacity(n.min(64 << 10));
    r.take(n as u64).read_to_end(&mut buf)?;
    if buf.len() < n {
        return Err(std::io::Error::new(
            std::io::ErrorKind::UnexpectedEof,
            format!("the peer closed the connection after {} of the {n} bytes its frame claims", buf.len()),
        ));
    }
    Ok(buf)
}

pub fn read_header(r: &mut impl Read) -> std::io::Result<BTreeMap<String, String>> {
    let n = read_len(r)?;
    let body = read_n(r, n)?;
    let mut fields = BTreeMap::new();
    let mut rest = &body[..];
    while rest.len() >= 4 {
        let len = u32::from_le_bytes(rest[..4].try_into().expect("4 bytes")) as usize;
        let field = rest.get(4..4 + len).ok_or_else(|| {
            std::io::Error::new(std::io::ErrorKind::InvalidData, "a TCPROS header field overruns its header")
        })?;
        let text = String::from_utf8_lossy(field);
        if let Some((k, v)) = text.split_once('=') {
            fields.insert(k.to_string(), v.to_string());
        }
        rest = &rest[4 + len..];
    }
    Ok(fields)
}

pub fn write_message(w: &mut impl Write, data: &[u8]) -> std::io::Result<()> {
    let mut frame = Vec::with_capacity(4 + data.len());
    frame.extend_from_slice(&(data.len() as u32).to_le_bytes());
    frame.extend_from_slice(data);
    w.write_all(&frame)
}

pub fn read_message(r: &mut impl Read) -> std::io::Result<Vec<u8>> {
    let n = read_len(r)?;
    read_n(r, n)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn headers_and_messages_round_trip() {
        let h = encode_header(&[("topic", "/hand_pose"), ("md5sum", "abc"), ("message_definition", "a=b\nc")]);
        let f = read_header(&mut &h[..]).unwrap();
        assert_eq!(f["topic"], "/hand_pose");
        assert_eq!(f["message_definition"], "a=b\nc");
        let mut buf = Vec::new();
        write_message(&mut buf, b"hello").unwrap();
        assert_eq!(read_message(&mut &buf[..]).unwrap(), b"hello");
        assert!(read_message(&mut &buf[..6]).is_err());
    }

    /// A frame that claims the limit but brings five bytes reserves about what arrived.
    #[test]
    fn a_lying_frame_length_reserves_nothing_it_does_not_receive() {
        let mut frame = ((LIMIT - 1) as u32).to_le_bytes().to_vec();
        frame.extend_from_slice(b"hello");
        let e = read_message(&mut &frame[..]).unwrap_err();
        assert_eq!(e.kind(), std::io::ErrorKind::UnexpectedEof);
        assert!(e.to_string().contains("after 5 of the 67108863 bytes"), "{e}");
        let e = read_header(&mut &frame[..]).unwrap_err();
        assert!(e.to_string().contains("after 5 of"), "{e}");
        let too_big = (u32::MAX).to_le_bytes();
        assert!(read_message(&mut &too_big[..]).unwrap_err().to_string().contains("TCPROS frame"));
    }
}
