//! ROS 1 messages of the arm's stack: definitions, md5sums as ROS (genmsg) computes
//! them, the full definitions rosbag and MCAP's `ros1msg` schemas carry, and the wire
//! encoding (little-endian, strings and arrays length-prefixed with a uint32).

use md5::{Digest, Md5};

/// One message type: its package-qualified name, its `.msg` text, and the message
/// types its fields use (by full name).
pub struct MsgType {
    pub name: &'static str,
    pub text: &'static str,
    pub deps: &'static [&'static MsgType],
}

pub static HEADER: MsgType =
    MsgType { name: "std_msgs/Header", text: "uint32 seq\ntime stamp\nstring frame_id", deps: &[] };

pub static MUSCLE_COMMAND: MsgType = MsgType {
    name: "arl_hw_msgs/MuscleCommand",
    text: "uint8 CONTROL_MODE_BY_PRESSURE=0\nuint8 CONTROL_MODE_BY_ACTIVATION=1\nstring name\nfloat64 pressure\nfloat64 activation\nuint8 control_mode",
    deps: &[],
};

pub static MUSCULATURE_COMMAND: MsgType = MsgType {
    name: "arl_hw_msgs/MusculatureCommand",
    text: "Header header\nMuscleCommand[] muscle_commands",
    deps: &[&HEADER, &MUSCLE_COMMAND],
};

pub static MUSCLE: MsgType = MsgType {
    name: "arl_hw_msgs/Muscle",
    text: "uint8 CONTROL_MODE_BY_PRESSURE=0\nuint8 CONTROL_MODE_BY_ACTIVATION=1\nstring name\nfloat64 desired_pressure\nfloat64 current_pressure\nfloat64 tension\nfloat64 tension_filtered\nfloat64 activation\nuint8 control_mode",
    deps: &[],
};

pub static MUSCULATURE_STATE: MsgType = MsgType {
    name: "arl_hw_msgs/MusculatureState",
    text: "Header header\nMuscle[] muscle_states",
    deps: &[&HEADER, &MUSCLE],
};

pub static POINT: MsgType = MsgType { name: "geometry_msgs/Point", text: "float64 x\nfloat64 y\nfloat64 z", deps: &[] };

pub static QUATERNION: MsgType =
    MsgType { name: "geometry_msgs/Quaternion", text: "float64 x\nfloat64 y\nfloat64 z\nfloat64 w", deps: &[] };

pub static POSE: MsgType = MsgType {
    name: "geometry_msgs/Pose",
    text: "Point position\nQuaternion orientation",
    deps: &[&POINT, &QUATERNION],
};

pub static POSE_STAMPED: MsgType =
    MsgType { name: "geometry_msgs/PoseStamped", text: "Header header\nPose pose", deps: &[&HEADER, &POSE] };

pub static VECTOR3: MsgType =
    MsgType { name: "geometry_msgs/Vector3", text: "float64 x\nfloat64 y\nfloat64 z", deps: &[] };

pub static TRANSFORM: MsgType = MsgType {
    name: "geometry_msgs/Transform",
    text: "Vector3 translation\nQuaternion rotation",
    deps: &[&VECTOR3, &QUATERNION],
};

pub static TRANSFORM_STAMPED: MsgType = MsgType {
    name: "geometry_msgs/TransformStamped",
    text: "Header header\nstring child_frame_id\nTransform transform",
    deps: &[&HEADER, &TRANSFORM],
};

pub static TF_MESSAGE: MsgType = MsgType {
    name: "tf2_msgs/TFMessage",
    text: "geometry_msgs/TransformStamped[] transforms",
    deps: &[&TRANSFORM_STAMPED],
};

/// The frame babble's markers and poses are drawn in: the arm's base marker.
pub const BASE_FRAME: &str = "base_link";

/// A tf2_msgs/TFMessage with one identity transform from `parent` to `child`: what
/// `/tf_static` carries so a viewer whose fixed frame is `child` (or `parent`) has a
/// transform for it.
pub fn static_transform(t: f64, parent: &str, child: &str) -> Vec<u8> {
    let mut e = Encoder::default();
    e.u32(1).header(0, t, parent).string(child);
    e.f64(0.0).f64(0.0).f64(0.0).f64(0.0).f64(0.0).f64(0.0).f64(1.0);
    e.buf
}

pub static COLOR_RGBA: MsgType =
    MsgType { name: "std_msgs/ColorRGBA", text: "float32 r\nfloat32 g\nfloat32 b\nfloat32 a", deps: &[] };

/// The hand tracker's combined sample (arl_hand_tracker): the musculature state and
/// the three tracked markers, stamped together.
pub static TRAINING_DATA: MsgType = MsgType {
    name: "arl_hand_tracker_msgs/TrainingData",
    text: "std_msgs/Header header\narl_hw_msgs/MusculatureState musculature_state\ngeometry_msgs/PoseStamped shoulder_pose\ngeometry_msgs/PoseStamped elbow_pose\ngeometry_msgs/PoseStamped hand_pose",
    deps: &[&HEADER, &MUSCULATURE_STATE, &POSE_STAMPED],
};

/// visualization_msgs/Marker as ROS Noetic defines it (what rviz and Foxglove draw).
pub static MARKER: MsgType = MsgType {
    name: "visualization_msgs/Marker",
    text: "uint8 ARROW=0\nuint8 CUBE=1\nuint8 SPHERE=2\nuint8 CYLINDER=3\nuint8 LINE_STRIP=4\nuint8 LINE_LIST=5\nuint8 CUBE_LIST=6\nuint8 SPHERE_LIST=7\nuint8 POINTS=8\nuint8 TEXT_VIEW_FACING=9\nuint8 MESH_RESOURCE=10\nuint8 TRIANGLE_LIST=11\nuint8 ADD=0\nuint8 MODIFY=0\nuint8 DELETE=2\nuint8 DELETEALL=3\nHeader header\nstring ns\nint32 id\nint32 type\nint32 action\ngeometry_msgs/Pose pose\ngeometry_msgs/Vector3 scale\nstd_msgs/ColorRGBA color\nduration lifetime\nbool frame_locked\ngeometry_msgs/Point[] points\nstd_msgs/ColorRGBA[] colors\nstring text\nstring mesh_resource\nbool mesh_use_embedded_materials",
    deps: &[&HEADER, &POSE, &VECTOR3, &COLOR_RGBA, &POINT],
};

pub static FLOAT64: MsgType = MsgType { name: "std_msgs/Float64", text: "float64 data", deps: &[] };

pub static MARKER_ARRAY: MsgType =
    MsgType { name: "visualization_msgs/MarkerArray", text: "Marker[] markers", deps: &[&MARKER] };

/// diagnostic_msgs/KeyValue.
pub static KEY_VALUE: MsgType =
    MsgType { name: "diagnostic_msgs/KeyValue", text: "string key\nstring value", deps: &[] };

/// diagnostic_msgs/DiagnosticStatus, as Noetic defines it.
pub static DIAGNOSTIC_STATUS: MsgType = MsgType {
    name: "diagnostic_msgs/DiagnosticStatus",
    text: "byte OK=0\nbyte WARN=1\nbyte ERROR=2\nbyte STALE=3\nbyte level\nstring name\nstring message\nstring hardware_id\nKeyValue[] values",
    deps: &[&KEY_VALUE],
};

/// diagnostic_msgs/DiagnosticArray: a stage's progress, as key-value pairs a stock
/// ROS installation decodes (rostopic, rqt_runtime_monitor, Foxglove).
pub static DIAGNOSTIC_ARRAY: MsgType = MsgType {
    name: "diagnostic_msgs/DiagnosticArray",
    text: "Header header\nDiagnosticStatus[] status",
    deps: &[&HEADER, &DIAGNOSTIC_STATUS],
};

/// rosgraph_msgs/Log: what every ROS node writes to `/rosout`; rqt_console and
/// Foxglove's Log panel list it. babble's events go there too, as an event log.
pub static LOG: MsgType = MsgType {
    name: "rosgraph_msgs/Log",
    text: "byte DEBUG=1\nbyte INFO=2\nbyte WARN=4\nbyte ERROR=8\nbyte FATAL=16\nHeader header\nbyte level\nstring name\nstring msg\nstring file\nstring function\nuint32 line\nstring[] topics",
    deps: &[&HEADER],
};

/// A stage's own events (goal, target, phase, CMA-ES generation…), as JSON in `data`.
pub static EVENT: MsgType = MsgType {
    name: "babble_msgs/Event",
    text: "Header header\nstring stage\nstring event\nstring data",
    deps: &[&HEADER],
};

const BUILTIN: [&str; 17] = [
    "bool", "byte", "char", "int8", "uint8", "int16", "uint16", "int32", "uint32", "int64", "uint64", "float32",
    "float64", "string", "time", "duration", "Header",
];

fn find_dep<'a>(t: &'a MsgType, short: &str) -> &'a MsgType {
    t.deps
        .iter()
        .copied()
        .find(|d| d.name == short || d.name.rsplit('/').next() == Some(short))
        .unwrap_or_else(|| panic!("{}: field type {short} is not among its dependencies", t.name))
}

/// The md5sum ROS computes for a message type: over its constants, then its fields
/// with every nested message type replaced by that type's md5sum.
pub fn md5sum(t: &MsgType) -> String {
    let mut constants = Vec::new();
    let mut fields = Vec::new();
    for line in t.text.lines().map(str::trim).filter(|l| !l.is_empty() && !l.starts_with('#')) {
        let (ty, rest) = line.split_once(' ').expect("`type name` lines");
        if rest.contains('=') {
            let (name, value) = rest.split_once('=').expect("constant");
            constants.push(format!("{ty} {}={}", name.trim(), value.trim()));
            continue;
        }
        let base = ty.trim_end_matches("[]");
        let base = base.split('[').next().unwrap_or(base);
        if BUILTIN.contains(&base) && base != "Header" {
            fields.push(format!("{ty} {rest}"));
        } else {
            let dep = if base == "Header" { &HEADER } else { find_dep(t, base) };
            fields.push(format!("{} {rest}", md5sum(dep)));
        }
    }
    let text = constants.into_iter().chain(fields).collect::<Vec<_>>().join("\n");
    Md5::digest(text.as_bytes()).iter().map(|b| format!("{b:02x}")).collect()
}

/// The full definition as rosbag and `ros1msg` schemas carry it: the type's text,
/// then every dependency (depth first, once each) after a separator line.
pub fn full_definition(t: &MsgType) -> String {
    fn collect<'a>(t: &'a MsgType, out: &mut Vec<&'a MsgType>) {
        for d in t.deps {
            if !out.iter().any(|o| o.name == d.name) {
                out.push(d);
                collect(d, out);
            }
        }
    }
    let mut deps = Vec::new();
    collect(t, &mut deps);
    let mut s = t.text.to_string();
    for d in deps {
        s.push_str("\n================================================================================\nMSG: ");
        s.push_str(d.name);
        s.push('\n');
        s.push_str(d.text);
    }
    s
}

/// Little-endian ROS 1 serialisation.
#[derive(Default)]
pub struct Encoder {
    pub buf: Vec<u8>,
}

impl Encoder {
    /// An encoder with room for `bytes`: a message's size is known from its fields, and
    /// growing the buffer field by field was a tenth of a recording's cost.
    pub fn with_capacity(bytes: usize) -> Self {
        Encoder { buf: Vec::with_capacity(bytes) }
    }

    pub fn u8(&mut self, v: u8) -> &mut Self {
        self.buf.push(v);
        self
    }

    pub fn u32(&mut self, v: u32) -> &mut Self {
        self.buf.extend_from_slice(&v.to_le_bytes());
        self
    }

    pub fn i32(&mut self, v: i32) -> &mut Self {
        self.buf.extend_from_slice(&v.to_le_bytes());
        self
    }

    pub fn f32(&mut self, v: f32) -> &mut Self {
        self.buf.extend_from_slice(&v.to_le_bytes());
        self
    }

    pub fn f64(&mut self, v: f64) -> &mut Self {
        self.buf.extend_from_slice(&v.to_le_bytes());
        self
    }

    pub fn string(&mut self, s: &str) -> &mut Self {
        self.u32(s.len() as u32);
        self.buf.extend_from_slice(s.as_bytes());
        self
    }

    /// std_msgs/Header with `t` seconds of robot time.
    pub fn header(&mut self, seq: u32, t: f64, frame: &str) -> &mut Self {
        let nanos = babble_arm::nanos(t);
        self.u32(seq).u32((nanos / 1_000_000_000) as u32).u32((nanos % 1_000_000_000) as u32).string(frame)
    }
}

/// arl_hw_msgs/MusculatureCommand in pressure mode.
pub fn musculature_command(seq: u32, t: f64, names: &[String], pressures: &[f64]) -> Vec<u8> {
    let mut e = Encoder::with_capacity(20 + names.iter().map(|n| 21 + n.len()).sum::<usize>());
    e.header(seq, t, "").u32(names.len() as u32);
    for (n, p) in names.iter().zip(pressures) {
        e.string(n).f64(*p).f64(0.0).u8(0);
    }
    e.buf
}

/// arl_hw_msgs/MusculatureState: what was asked and what the regulators reached.
pub fn musculature_state(seq: u32, t: f64, names: &[String], desired: &[f64], current: &[f64]) -> Vec<u8> {
    let mut e = Encoder::with_capacity(20 + names.iter().map(|n| 45 + n.len()).sum::<usize>());
    e.header(seq, t, "").u32(names.len() as u32);
    for ((n, d), c) in names.iter().zip(desired).zip(current) {
        e.string(n).f64(*d).f64(*c).f64(0.0).f64(0.0).f64(0.0).u8(0);
    }
    e.buf
}

/// geometry_msgs/PoseStamped of the marker in `base_link` (orientation unknown: identity).
pub fn pose_stamped(seq: u32, t: f64, x: [f64; 3]) -> Vec<u8> {
    let mut e = Encoder::with_capacity(16 + 9 + 56);
    e.header(seq, t, "base_link").f64(x[0]).f64(x[1]).f64(x[2]).f64(0.0).f64(0.0).f64(0.0).f64(1.0);
    e.buf
}

/// arl_hand_tracker_msgs/TrainingData: the state and the hand marker (shoulder and
/// elbow markers, which the simulated arm does not track, at the origin).
pub fn training_data(seq: u32, t: f64, names: &[String], desired: &[f64], current: &[f64], hand: [f64; 3]) -> Vec<u8> {
    let mut e = Encoder::default();
    e.header(seq, t, "base_link");
    e.buf.extend_from_slice(&musculature_state(seq, t, names, desired, current));
    e.buf.extend_from_slice(&pose_stamped(seq, t, [0.0; 3]));
    e.buf.extend_from_slice(&pose_stamped(seq, t, [0.0; 3]));
    e.buf.extend_from_slice(&pose_stamped(seq, t, hand));
    e.buf
}

pub fn event(seq: u32, t: f64, stage: &str, event: &str, data: &str) -> Vec<u8> {
    let mut e = Encoder::default();
    e.header(seq, t, "").string(stage).string(event).string(data);
    e.buf
}

/// rosgraph_msgs/Log levels.
pub const LOG_INFO: u8 = 2;
pub const LOG_WARN: u8 = 4;
pub const LOG_ERROR: u8 = 8;

/// A stage's event as a rosgraph_msgs/Log line (node `babble`, the stage as the
/// function): `goal-babbling: babbling {"phase":"goal",…}`.
pub fn event_log(seq: u32, t: f64, level: u8, stage: &str, event: &str, data: &str) -> Vec<u8> {
    let mut e = Encoder::default();
    e.header(seq, t, "").u8(level).string("babble").string(&format!("{stage}: {event} {data}"));
    e.string("").string(stage).u32(0).u32(0);
    e.buf
}

/// One status (level OK) named `name` with `message` and key-value pairs, as a
/// diagnostic_msgs/DiagnosticArray.
pub fn diagnostics(seq: u32, t: f64, name: &str, message: &str, values: &[(&str, String)]) -> Vec<u8> {
    let mut e = Encoder::default();
    e.header(seq, t, "").u32(1).u8(0).string(name).string(message).string("").u32(values.len() as u32);
    for (k, v) in values {
        e.string(k).string(v);
    }
    e.buf
}

/// visualization_msgs/Marker types babble draws.
pub const SPHERE: i32 = 2;
pub const SPHERE_LIST: i32 = 7;
pub const POINTS: i32 = 8;
pub const TEXT_VIEW_FACING: i32 = 9;

/// A TEXT_VIEW_FACING marker `ns`/`id` at `position`, `height` metres tall, stamped 0
/// (it stands for the whole run).
pub fn text_marker(ns: &str, id: i32, position: [f64; 3], height: f64, rgba: [f32; 4], text: &str) -> Vec<u8> {
    let mut e = Encoder::default();
    e.header(0, 0.0, BASE_FRAME).string(ns).i32(id).i32(TEXT_VIEW_FACING).i32(0);
    e.f64(position[0]).f64(position[1]).f64(position[2]).f64(0.0).f64(0.0).f64(0.0).f64(1.0);
    e.f64(0.0).f64(0.0).f64(height);
    for c in rgba {
        e.f32(c);
    }
    e.i32(0).i32(0).u8(0).u32(0).u32(0).string(text).string("").u8(0);
    e.buf
}

/// One visualization_msgs/Marker in `base_link`, action ADD, identity orientation.
#[derive(Debug, Clone, PartialEq)]
pub struct MarkerSpec<'a> {
    pub ns: &'a str,
    pub id: i32,
    pub kind: i32,
    pub position: [f64; 3],
    /// SPHERE: the diameters; SPHERE_LIST: each sphere's; POINTS: the point width and height (m).
    pub scale: [f64; 3],
    pub rgba: [f32; 4],
    pub points: &'a [[f64; 3]],
}

impl<'a> MarkerSpec<'a> {
    /// Chunk `id` of point cloud `ns`: a POINTS marker, each point `size` metres wide.
    pub fn points(ns: &'a str, id: u32, points: &'a [[f64; 3]], size: f64, rgba: [f32; 4]) -> Self {
        MarkerSpec { ns, id: id as i32, kind: POINTS, position: [0.0; 3], scale: [size; 3], rgba, points }
    }
}

/// The bytes of one Marker (a MarkerArray is a count and these, one after another).
pub fn marker(seq: u32, t: f64, m: &MarkerSpec) -> Vec<u8> {
    let mut e = Encoder::default();
    e.header(seq, t, BASE_FRAME).string(m.ns).i32(m.id).i32(m.kind).i32(0);
    let p = m.position;
    e.f64(p[0]).f64(p[1]).f64(p[2]).f64(0.0).f64(0.0).f64(0.0).f64(1.0);
    e.f64(m.scale[0]).f64(m.scale[1]).f64(m.scale[2]);
    for c in m.rgba {
        e.f32(c);
    }
    // lifetime 0 (forever), not frame-locked, the points, no per-point colours, no text or mesh.
    e.i32(0).i32(0).u8(0).u32(m.points.len() as u32);
    for p in m.points {
        e.f64(p[0]).f64(p[1]).f64(p[2]);
    }
    e.u32(0).string("").string("").u8(0);
    e.buf
}

/// A visualization_msgs/MarkerArray of already encoded markers.
pub fn marker_array<'a>(markers: impl IntoIterator<Item = &'a [u8]>) -> Vec<u8> {
    let mut e = Encoder::default();
    e.u32(0);
    let mut n = 0u32;
    for m in markers {
        e.buf.extend_from_slice(m);
        n += 1;
    }
    e.buf[..4].copy_from_slice(&n.to_le_bytes());
    e.buf
}

/// One set of spheres as markers: a single SPHERE_LIST (id 0) when every radius is the
/// same, else one SPHERE per centre (ids 0, 1, …). rviz and Foxglove draw both; a list
/// is one draw call.
pub fn sphere_specs<'a>(ns: &'a str, centres: &'a [[f64; 3]], radii: &[f64], rgba: [f32; 4]) -> Vec<MarkerSpec<'a>> {
    let uniform = radii.windows(2).all(|w| w[0] == w[1]);
    if uniform {
        let d = 2.0 * radii.first().copied().unwrap_or(0.01);
        vec![MarkerSpec { ns, id: 0, kind: SPHERE_LIST, position: [0.0; 3], scale: [d; 3], rgba, points: centres }]
    } else {
        centres
            .iter()
            .zip(radii)
            .enumerate()
            .map(|(i, (c, r))| MarkerSpec {
                ns,
                id: i as i32,
                kind: SPHERE,
                position: *c,
                scale: [2.0 * r; 3],
                rgba,
                points: &[],
            })
            .collect()
    }
}

/// [`sphere_specs`] as one visualization_msgs/MarkerArray.
pub fn sphere_markers(seq: u32, t: f64, ns: &str, centres: &[[f64; 3]], radii: &[f64], rgba: [f32; 4]) -> Vec<u8> {
    let parts: Vec<Vec<u8>> = sphere_specs(ns, centres, radii, rgba).iter().map(|m| marker(seq, t, m)).collect();
    marker_array(parts.iter().map(Vec::as_slice))
}

/// A stage's progress as a diagnostic_msgs/DiagnosticArray: one status named
/// `babble: <stage>`, the terminal's line as its message, every figure as a key.
pub fn progress(seq: u32, t: f64, r: &babble_arm::ProgressReport) -> Vec<u8> {
    let opt = |v: Option<f64>| v.map_or_else(String::new, |v| format!("{v}"));
    diagnostics(
        seq,
        t,
        &format!("babble: {}", r.stage),
        &r.line(),
        &[
            ("stage", r.stage.clone()),
            ("done", r.done.to_string()),
            ("total", r.total.to_string()),
            ("unit", r.unit.clone()),
            ("commands", r.commands.to_string()),
            ("robot_time_s", format!("{}", r.robot_s)),
            ("remaining_s", opt(r.remaining_s)),
            ("error_m", opt(r.error_m)),
        ],
    )
}

/// std_msgs/Float64.
pub fn float64(v: f64) -> Vec<u8> {
    v.to_le_bytes().to_vec()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// md5sums printed by ROS (`rosmsg md5`) for the standard types.
    #[test]
    fn md5sums_match_ros_for_standard_messages() {
        assert_eq!(md5sum(&HEADER), "2176decaecbce78abc3b96ef049fabed");
        assert_eq!(md5sum(&POINT), "4a842b65f413084dc2b10fb484ea7f17");
        assert_eq!(md5sum(&QUATERNION), "a779879fadf0160734f906b8c19c7004");
        assert_eq!(md5sum(&POSE), "e45d45a5a1ce597b249e23fb30fc871f");
        assert_eq!(md5sum(&POSE_STAMPED), "d3812c3cbc69362b77dc0b19b345f8f5");
        assert_eq!(md5sum(&VECTOR3), "4a842b65f413084dc2b10fb484ea7f17");
        assert_eq!(md5sum(&COLOR_RGBA), "a29a96539573343b1310c73607334b00");
        assert_eq!(md5sum(&TRANSFORM), "ac9eff44abf714214112b05d54a3cf9b");
        assert_eq!(md5sum(&TRANSFORM_STAMPED), "b5764a33bfeb3588febc2682852579b0");
        assert_eq!(md5sum(&TF_MESSAGE), "94810edda583a504dfda3829e70d7eec");
        assert_eq!(md5sum(&MARKER), "4048c9de2a16f4ae8e0538085ebf1b97");
        assert_eq!(md5sum(&MARKER_ARRAY), "d155b9ce5188fbaf89745847fd5882d7");
        // genpy's, from Debian's python3-diagnostic-msgs.
        assert_eq!(md5sum(&KEY_VALUE), "cf57fdc6617a881a88c16e768132149c");
        assert_eq!(md5sum(&DIAGNOSTIC_STATUS), "d0ce08bc6e5ba34c7754f563a9cabaf1");
        assert_eq!(md5sum(&DIAGNOSTIC_ARRAY), "60810da900de1dd6ddd437c3503511da");
        assert_eq!(md5sum(&FLOAT64), "fdb28210bfa9d7c91146260178d9a584");
        assert_eq!(md5sum(&LOG), "acffd30cd6b6de30f120938c17c593fb");
    }

    #[test]
    fn full_definitions_list_dependencies_once() {
        let d = full_definition(&POSE_STAMPED);
        assert!(d.starts_with("Header header\nPose pose\n====="));
        for name in [
            "MSG: std_msgs/Header",
            "MSG: geometry_msgs/Pose",
            "MSG: geometry_msgs/Point",
            "MSG: geometry_msgs/Quaternion",
        ] {
            assert_eq!(d.matches(name).count(), 1, "{name} in\n{d}");
        }
    }

    #[test]
    fn command_encoding_layout() {
        let b = musculature_command(7, 1.5, &["muscle_1".into()], &[0.25]);
        // header: seq, secs, nsecs, frame_id ""; then 1 element: name, pressure, activation, mode
        assert_eq!(&b[0..4], &7u32.to_le_bytes());
        assert_eq!(&b[4..8], &1u32.to_le_bytes());
        assert_eq!(&b[8..12], &500_000_000u32.to_le_bytes());
        assert_eq!(&b[12..16], &0u32.to_le_bytes());
        assert_eq!(&b[16..20], &1u32.to_le_bytes());
        assert_eq!(&b[20..24], &8u32.to_le_bytes());
        assert_eq!(&b[24..32], b"muscle_1");
        assert_eq!(&b[32..40], &0.25f64.to_le_bytes());
        assert_eq!(b.len(), 32 + 8 + 8 + 1);
    }
}
