//! The XML-RPC ROS 1 speaks to its master and between nodes: values, calls and
//! responses, over HTTP/1.0 with one request per connection (as rosmaster's Python
//! server and client do). Only what ROS uses: int, boolean, double, string, array,
//! struct; strings may come bare (`<value>text</value>`), as XML-RPC allows.

use std::io::{BufRead, BufReader, Read, Write};
use std::net::{TcpListener, TcpStream, ToSocketAddrs};
use std::time::Duration;

#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    Int(i32),
    Bool(bool),
    Double(f64),
    Str(String),
    Array(Vec<Value>),
    Struct(Vec<(String, Value)>),
}

impl Value {
    pub fn as_i32(&self) -> Option<i32> {
        match self {
            Value::Int(i) => Some(*i),
            _ => None,
        }
    }

    pub fn as_str(&self) -> Option<&str> {
        match self {
            Value::Str(s) => Some(s),
            _ => None,
        }
    }

    pub fn as_array(&self) -> Option<&[Value]> {
        match self {
            Value::Array(a) => Some(a),
            _ => None,
        }
    }
}

impl From<&str> for Value {
    fn from(s: &str) -> Self {
        Value::Str(s.to_string())
    }
}

impl From<String> for Value {
    fn from(s: String) -> Self {
        Value::Str(s)
    }
}

impl From<i32> for Value {
    fn from(i: i32) -> Self {
        Value::Int(i)
    }
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum XmlRpcError {
    #[error("{uri}: {message}")]
    Transport { uri: String, message: String },
    #[error("malformed XML-RPC: {0}")]
    Malformed(String),
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
}

fn unescape(s: &str) -> String {
    s.replace("&lt;", "<").replace("&gt;", ">").replace("&quot;", "\"").replace("&apos;", "'").replace("&amp;", "&")
}

fn encode_value(v: &Value, out: &mut String) {
    out.push_str("<value>");
    match v {
        Value::Int(i) => out.push_str(&format!("<i4>{i}</i4>")),
        Value::Bool(b) => out.push_str(&format!("<boolean>{}</boolean>", u8::from(*b))),
        Value::Double(d) => out.push_str(&format!("<double>{d:?}</double>")),
        Value::Str(s) => {
            out.push_str("<string>");
            out.push_str(&escape(s));
            out.push_str("</string>");
        }
        Value::Array(items) => {
            out.push_str("<array><data>");
            for i in items {
                encode_value(i, out);
            }
            out.push_str("</data></array>");
        }
        Value::Struct(members) => {
            out.push_str("<struct>");
            for (k, v) in members {
                out.push_str(&format!("<member><name>{}</name>", escape(k)));
                encode_value(v, out);
                out.push_str("</member>");
            }
            out.push_str("</struct>");
        }
    }
    out.push_str("</value>");
}

pub fn encode_call(method: &str, params: &[Value]) -> String {
    let mut s = format!("<?xml version=\"1.0\"?><methodCall><methodName>{}</methodName><params>", escape(method));
    for p in params {
        s.push_str("<param>");
        encode_value(p, &mut s);
        s.push_str("</param>");
    }
    s.push_str("</params></methodCall>");
    s
}

pub fn encode_response(v: &Value) -> String {
    let mut s = String::from("<?xml version=\"1.0\"?><methodResponse><params><param>");
    encode_value(v, &mut s);
    s.push_str("</param></params></methodResponse>");
    s
}

/// A forgiving tokenizer: tags (`<name>`, `</name>`, `<name/>`) and the text between.
#[derive(Debug, PartialEq)]
enum Token<'a> {
    Open(&'a str),
    Close(&'a str),
    Empty(&'a str),
    Text(&'a str),
}

fn tokens<'a>(xml: &'a str) -> Result<Vec<Token<'a>>, XmlRpcError> {
    let mut out = Vec::new();
    let mut rest = xml;
    while !rest.is_empty() {
        if let Some(after) = rest.strip_prefix('<') {
            let end = after.find('>').ok_or_else(|| XmlRpcError::Malformed("unterminated tag".into()))?;
            let tag = &after[..end];
            rest = &after[end + 1..];
            if tag.starts_with('?') || tag.starts_with('!') {
                continue;
            }
            let name = |t: &'a str| t.split_whitespace().next().unwrap_or("");
            if let Some(t) = tag.strip_prefix('/') {
                out.push(Token::Close(name(t)));
            } else if let Some(t) = tag.strip_suffix('/') {
                out.push(Token::Empty(name(t)));
            } else {
                out.push(Token::Open(name(tag)));
            }
        } else {
            let end = rest.find('<').unwrap_or(rest.len());
            out.push(Token::Text(&rest[..end]));
            rest = &rest[end..];
        }
    }
    Ok(out)
}

struct Parser<'a> {
    toks: Vec<Token<'a>>,
    pos: usize,
}

impl<'a> Parser<'a> {
    fn skip_space(&mut self) {
        while let Some(Token::Text(t)) = self.toks.get(self.pos) {
            if t.trim().is_empty() {
                self.pos += 1;
            } else {
                break;
            }
        }
    }

    fn expect_open(&mut self, name: &str) -> Result<(), XmlRpcError> {
        self.skip_space();
        match self.toks.get(self.pos) {
            Some(Token::Open(n)) if *n == name => {
                self.pos += 1;
                Ok(())
            }
            other => Err(XmlRpcError::Malformed(format!("expected <{name}>, found {other:?}"))),
        }
    }

    fn expect_close(&mut self, name: &str) -> Result<(), XmlRpcError> {
        self.skip_space();
        match self.toks.get(self.pos) {
            Some(Token::Close(n)) if *n == name => {
                self.pos += 1;
                Ok(())
            }
            other => Err(XmlRpcError::Malformed(format!("expected </{name}>, found {other:?}"))),
        }
    }

    fn text(&mut self) -> String {
        match self.toks.get(self.pos) {
            Some(Token::Text(t)) => {
                self.pos += 1;
                unescape(t)
            }
            _ => String::new(),
        }
    }

    fn peek_open(&mut self) -> Option<&'a str> {
        self.skip_space();
        match self.toks.get(self.pos) {
            Some(Token::Open(n)) => Some(n),
            _ => None,
        }
    }

    fn value(&mut self) -> Result<Value, XmlRpcError> {
        self.expect_open("value")?;
        // A bare string straight inside <value>: empty (`<value></value>`, as roscpp
        // writes an empty status), or text not followed by a type tag.
        if let Some(Token::Close("value")) = self.toks.get(self.pos) {
            self.pos += 1;
            return Ok(Value::Str(String::new()));
        }
        if let Some(Token::Text(_)) = self.toks.get(self.pos)
            && !matches!(self.toks.get(self.pos + 1), Some(Token::Open(_)))
        {
            let s = self.text();
            self.expect_close("value")?;
            return Ok(Value::Str(s));
        }
        self.skip_space();
        let v = match self.toks.get(self.pos) {
            Some(Token::Empty("string")) => {
                self.pos += 1;
                Value::Str(String::new())
            }
            Some(Token::Empty(_)) => {
                self.pos += 1;
                Value::Str(String::new())
            }
            Some(Token::Open(kind)) => {
                let kind = *kind;
                self.pos += 1;
                let v = match kind {
                    "i4" | "int" | "i8" => {
                        let t = self.text();
                        Value::Int(t.trim().parse().map_err(|_| XmlRpcError::Malformed(format!("int {t:?}")))?)
                    }
                    "boolean" => Value::Bool(self.text().trim() == "1"),
                    "double" => {
                        let t = self.text();
                        Value::Double(t.trim().parse().map_err(|_| XmlRpcError::Malformed(format!("double {t:?}")))?)
                    }
                    "string" => Value::Str(self.text()),
                    "array" => {
                        self.expect_open("data")?;
                        let mut items = Vec::new();
                        while self.peek_open() == Some("value") {
                            items.push(self.value()?);
                        }
                        self.expect_close("data")?;
                        Value::Array(items)
                    }
                    "struct" => {
                        let mut members = Vec::new();
                        while self.peek_open() == Some("member") {
                            self.expect_open("member")?;
                            self.expect_open("name")?;
                            let name = self.text();
                            self.expect_close("name")?;
                            members.push((name, self.value()?));
                            self.expect_close("member")?;
                        }
                        Value::Struct(members)
                    }
                    other => return Err(XmlRpcError::Malformed(format!("unsupported type <{other}>"))),
                };
                self.expect_close(kind)?;
                v
            }
            other => return Err(XmlRpcError::Malformed(format!("unexpected {other:?} in <value>"))),
        };
        self.expect_close("value")?;
        Ok(v)
    }
}

/// A methodCall's name and parameters.
pub fn parse_call(xml: &str) -> Result<(String, Vec<Value>), XmlRpcError> {
    let mut p = Parser { toks: tokens(xml)?, pos: 0 };
    p.expect_open("methodCall")?;
    p.expect_open("methodName")?;
    let method = p.text().trim().to_string();
    p.expect_close("methodName")?;
    let mut params = Vec::new();
    if p.peek_open() == Some("params") {
        p.expect_open("params")?;
        while p.peek_open() == Some("param") {
            p.expect_open("param")?;
            params.push(p.value()?);
            p.expect_close("param")?;
        }
        p.expect_close("params")?;
    }
    Ok((method, params))
}

/// A methodResponse's value (a fault is an error carrying its string).
pub fn parse_response(xml: &str) -> Result<Value, XmlRpcError> {
    let mut p = Parser { toks: tokens(xml)?, pos: 0 };
    p.expect_open("methodResponse")?;
    if p.peek_open() == Some("fault") {
        p.expect_open("fault")?;
        let v = p.value()?;
        return Err(XmlRpcError::Malformed(format!("fault: {v:?}")));
    }
    p.expect_open("params")?;
    p.expect_open("param")?;
    let v = p.value()?;
    Ok(v)
}

/// `http://host:port/` → `host:port`.
pub fn host_port(uri: &str) -> Option<String> {
    let rest = uri.strip_prefix("http://")?;
    let hp = rest.split('/').next()?;
    Some(hp.to_string())
}

/// Call `method` on the XML-RPC server at `uri`.
pub fn call(uri: &str, method: &str, params: &[Value], timeout: Duration) -> Result<Value, XmlRpcError> {
    let fail = |message: String| XmlRpcError::Transport { uri: uri.into(), message };
    let hp = host_port(uri).ok_or_else(|| fail("not an http:// URI".into()))?;
    let addr =
        hp.to_socket_addrs().map_err(|e| fail(e.to_string()))?.next().ok_or_else(|| fail("no address".into()))?;
    let mut stream = TcpStream::connect_timeout(&addr, timeout).map_err(|e| fail(format!("cannot connect: {e}")))?;
    stream.set_read_timeout(Some(timeout)).map_err(|e| fail(e.to_string()))?;
    stream.set_write_timeout(Some(timeout)).map_err(|e| fail(e.to_string()))?;
    let body = encode_call(method, params);
    let request = format!(
        "POST /RPC2 HTTP/1.0\r\nHost: {hp}\r\nUser-Agent: babble\r\nContent-Type: text/xml\r\nContent-Length: {}\r\n\r\n{body}",
        body.len()
    );
    stream.write_all(request.as_bytes()).map_err(|e| fail(format!("cannot send {method}: {e}")))?;
    let (_, body) = read_http(&mut stream).map_err(|e| fail(format!("{method}: {e}")))?;
    parse_response(&body).map_err(|e| fail(format!("{method}: {e}")))
}

/// An HTTP message that could not be read whole.
#[derive(Debug, thiserror::Error)]
enum HttpError {
    #[error(transparent)]
    Io(std::io::Error),
    #[error("the connection closed after {got} of the {length} bytes of its Content-Length")]
    Short { got: usize, length: usize },
    #[error("a {0}-byte body is too large")]
    TooLarge(usize),
}

/// Read one HTTP message: its first line and body (by Content-Length, or to EOF).
fn read_http(stream: &mut TcpStream) -> Result<(String, String), HttpError> {
    let mut reader = BufReader::new(stream);
    let mut first = String::new();
    reader.read_line(&mut first).map_err(HttpError::Io)?;
    let mut length: Option<usize> = None;
    loop {
        let mut line = String::new();
        if reader.read_line(&mut line).map_err(HttpError::Io)? == 0 {
            break;
        }
        let line = line.trim_end();
        if line.is_empty() {
            break;
        }
        if let Some((k, v)) = line.split_once(':')
            && k.eq_ignore_ascii_case("content-length")
        {
            length = v.trim().parse().ok();
        }
    }
    let mut body = Vec::new();
    match length {
        Some(n) if n <= 16 << 20 => {
            // Grown as the body arrives: a Content-Length reserves nothing by itself.
            reader.take(n as u64).read_to_end(&mut body).map_err(HttpError::Io)?;
            if body.len() < n {
                return Err(HttpError::Short { got: body.len(), length: n });
            }
        }
        Some(n) => return Err(HttpError::TooLarge(n)),
        None => {
            reader.take(16 << 20).read_to_end(&mut body).map_err(HttpError::Io)?;
        }
    }
    Ok((first, String::from_utf8_lossy(&body).into_owned()))
}

/// Serve XML-RPC on `listener` until `handler` is dropped with the thread: each
/// connection is one request, answered by `handler(method, params)`.
pub fn serve(listener: TcpListener, handler: impl Fn(&str, &[Value]) -> Value + Send + Sync + 'static) {
    let handler = std::sync::Arc::new(handler);
    for stream in listener.incoming() {
        let Ok(mut stream) = stream else { continue };
        let handler = handler.clone();
        std::thread::spawn(move || {
            let _ = stream.set_read_timeout(Some(Duration::from_secs(5)));
            let Ok((_, body)) = read_http(&mut stream) else { return };
            let response = match parse_call(&body) {
                Ok((method, params)) => handler(&method, &params),
                Err(e) => Value::Array(vec![Value::Int(-1), Value::Str(e.to_string()), Value::Int(0)]),
            };
            let body = encode_response(&response);
            let reply = format!(
                "HTTP/1.0 200 OK\r\nServer: babble\r\nContent-Type: text/xml\r\nContent-Length: {}\r\n\r\n{body}",
                body.len()
            );
            let _ = stream.write_all(reply.as_bytes());
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn calls_and_responses_round_trip() {
        let params = vec![
            Value::from("/babble"),
            Value::from("/hand_pose"),
            Value::Array(vec![Value::Array(vec![Value::from("TCPROS")])]),
            Value::Int(-3),
            Value::Bool(true),
            Value::Double(0.25),
            Value::Struct(vec![("a".into(), Value::from("x & <y>"))]),
        ];
        let (m, p) = parse_call(&encode_call("requestTopic", &params)).unwrap();
        assert_eq!(m, "requestTopic");
        assert_eq!(p, params);
        let v = Value::Array(vec![Value::Int(1), Value::from(""), Value::Array(vec![])]);
        assert_eq!(parse_response(&encode_response(&v)).unwrap(), v);
    }

    /// A peer whose Content-Length lies gets an error, and only what it sent is held.
    #[test]
    fn a_lying_content_length_is_an_error_not_a_reservation() {
        let listener = std::net::TcpListener::bind("127.0.0.1:0").unwrap();
        let addr = listener.local_addr().unwrap();
        let peer = std::thread::spawn(move || {
            let mut s = TcpStream::connect(addr).unwrap();
            s.write_all(b"POST /RPC2 HTTP/1.0\r\nContent-Length: 16000000\r\n\r\n<methodCall>").unwrap();
        });
        let (mut stream, _) = listener.accept().unwrap();
        peer.join().unwrap();
        let e = read_http(&mut stream).unwrap_err().to_string();
        assert!(e.contains("closed after 12 of the 16000000 bytes"), "{e}");
    }

    #[test]
    fn reads_what_pythons_xmlrpc_writes() {
        // As Python's xmlrpc.client dumps a rosmaster reply (bare strings, whitespace).
        let xml = "<?xml version='1.0'?>\n<methodResponse>\n<params>\n<param>\n<value><array><data>\n\
                   <value><int>1</int></value>\n<value><string>Registered [/x] as publisher of [/t]</string></value>\n\
                   <value><array><data>\n<value>http://127.0.0.1:4000/</value>\n</data></array></value>\n\
                   <value></value>\n</data></array></value>\n</param>\n</params>\n</methodResponse>\n";
        let v = parse_response(xml).unwrap();
        let a = v.as_array().unwrap();
        assert_eq!(a[0], Value::Int(1));
        assert_eq!(a[2], Value::Array(vec![Value::from("http://127.0.0.1:4000/")]));
        assert_eq!(a[3], Value::from(""));
    }

    #[test]
    fn reads_what_roscpp_writes() {
        // roscpp's requestTopic reply: an empty status as a bare <value></value>, no whitespace.
        let xml = "<?xml version=\"1.0\"?>\r\n<methodResponse><params><param>\r\n\t<value><array><data>\
                   <value><i4>1</i4></value><value></value><value><array><data><value>TCPROS</value>\
                   <value>127.0.0.1</value><value><i4>45678</i4></value></data></array></value>\
                   </data></array></value>\r\n</param></params></methodResponse>\r\n";
        let v = parse_response(xml).unwrap();
        let a = v.as_array().unwrap();
        assert_eq!(a[1], Value::from(""));
        assert_eq!(a[2], Value::Array(vec![Value::from("TCPROS"), Value::from("127.0.0.1"), Value::Int(45678)]));
    }

    proptest::proptest! {
        #[test]
        fn arbitrary_text_never_panics(s in ".{0,200}") {
            let _ = parse_call(&s);
            let _ = parse_response(&s);
        }
    }
}
