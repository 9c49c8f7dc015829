//! Decoding the arm stack's ROS 1 messages from their wire bytes. Every read is
//! bounds-checked: a short or corrupt message is an error naming the type and the
//! byte offset, never a panic (recordings come from other people's tools).

use thiserror::Error;

#[derive(Debug, Clone, PartialEq, Error)]
#[error("{type_name}: cannot decode at byte {offset} of {len}: {what}")]
pub struct DecodeError {
    pub type_name: &'static str,
    pub offset: usize,
    pub len: usize,
    pub what: String,
}

/// A little-endian reader over one message.
pub struct Cursor<'a> {
    buf: &'a [u8],
    pos: usize,
    type_name: &'static str,
}

impl<'a> Cursor<'a> {
    pub fn new(buf: &'a [u8], type_name: &'static str) -> Self {
        Cursor { buf, pos: 0, type_name }
    }

    fn fail(&self, what: impl Into<String>) -> DecodeError {
        DecodeError { type_name: self.type_name, offset: self.pos, len: self.buf.len(), what: what.into() }
    }

    fn take(&mut self, n: usize) -> Result<&'a [u8], DecodeError> {
        let end = self.pos.checked_add(n).filter(|&e| e <= self.buf.len()).ok_or_else(|| {
            self.fail(format!("needs {n} more bytes, {} left", self.buf.len().saturating_sub(self.pos)))
        })?;
        let s = &self.buf[self.pos..end];
        self.pos = end;
        Ok(s)
    }

    pub fn u8(&mut self) -> Result<u8, DecodeError> {
        Ok(self.take(1)?[0])
    }

    pub fn u32(&mut self) -> Result<u32, DecodeError> {
        Ok(u32::from_le_bytes(self.take(4)?.try_into().expect("4 bytes")))
    }

    pub fn i32(&mut self) -> Result<i32, DecodeError> {
        Ok(i32::from_le_bytes(self.take(4)?.try_into().expect("4 bytes")))
    }

    pub fn f32(&mut self) -> Result<f32, DecodeError> {
        Ok(f32::from_le_bytes(self.take(4)?.try_into().expect("4 bytes")))
    }

    pub fn f64(&mut self) -> Result<f64, DecodeError> {
        Ok(f64::from_le_bytes(self.take(8)?.try_into().expect("8 bytes")))
    }

    pub fn string(&mut self) -> Result<String, DecodeError> {
        let n = self.u32()? as usize;
        let bytes = self.take(n)?;
        String::from_utf8(bytes.to_vec()).map_err(|_| self.fail("string is not UTF-8"))
    }

    /// A string borrowed from the message (no allocation: the hot path of ingest).
    pub fn str_ref(&mut self) -> Result<&'a str, DecodeError> {
        let n = self.u32()? as usize;
        let bytes = self.take(n)?;
        std::str::from_utf8(bytes).map_err(|_| self.fail("string is not UTF-8"))
    }

    /// A string's raw bytes (names compared byte-wise need no UTF-8 check).
    pub fn bytes_ref(&mut self) -> Result<&'a [u8], DecodeError> {
        let n = self.u32()? as usize;
        self.take(n)
    }

    pub fn skip(&mut self, n: usize) -> Result<(), DecodeError> {
        self.take(n).map(|_| ())
    }

    fn skip_header(&mut self) -> Result<u64, DecodeError> {
        self.skip(4)?;
        let secs = self.u32()? as u64;
        let nsecs = self.u32()? as u64;
        self.bytes_ref()?;
        Ok(secs * 1_000_000_000 + nsecs)
    }

    /// An array length, checked against the bytes left so a corrupt length cannot
    /// make the caller allocate gigabytes.
    pub fn len(&mut self, min_element_bytes: usize) -> Result<usize, DecodeError> {
        let n = self.u32()? as usize;
        let left = self.buf.len() - self.pos;
        if n.saturating_mul(min_element_bytes.max(1)) > left {
            return Err(self.fail(format!("array of {n} elements cannot fit in the {left} bytes left")));
        }
        Ok(n)
    }

    /// Header stamp in seconds (seq and frame id are returned too).
    pub fn header(&mut self) -> Result<Header, DecodeError> {
        let seq = self.u32()?;
        let secs = self.u32()?;
        let nsecs = self.u32()?;
        let frame_id = self.string()?;
        let stamp_nanos = secs as u64 * 1_000_000_000 + nsecs as u64;
        Ok(Header { seq, stamp: babble_arm::seconds(stamp_nanos), stamp_nanos, frame_id })
    }

    /// Every byte must have been used: trailing bytes mean a different message type.
    pub fn finish(&self) -> Result<(), DecodeError> {
        if self.pos == self.buf.len() {
            Ok(())
        } else {
            Err(self.fail(format!("{} bytes left over after the last field", self.buf.len() - self.pos)))
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct Header {
    pub seq: u32,
    pub stamp: f64,
    pub stamp_nanos: u64,
    pub frame_id: String,
}

#[derive(Debug, Clone, PartialEq)]
pub struct MuscleCommand {
    pub name: String,
    pub pressure: f64,
    pub activation: f64,
    pub control_mode: u8,
}

#[derive(Debug, Clone, PartialEq)]
pub struct MusculatureCommand {
    pub header: Header,
    pub muscles: Vec<MuscleCommand>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct MuscleState {
    pub name: String,
    pub desired_pressure: f64,
    pub current_pressure: f64,
    pub tension: f64,
    pub tension_filtered: f64,
    pub activation: f64,
    pub control_mode: u8,
}

#[derive(Debug, Clone, PartialEq)]
pub struct MusculatureState {
    pub header: Header,
    pub muscles: Vec<MuscleState>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct PoseStamped {
    pub header: Header,
    pub position: [f64; 3],
    pub orientation: [f64; 4],
}

#[derive(Debug, Clone, PartialEq)]
pub struct TrainingData {
    pub header: Header,
    pub state: MusculatureState,
    pub shoulder: PoseStamped,
    pub elbow: PoseStamped,
    pub hand: PoseStamped,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Event {
    pub header: Header,
    pub stage: String,
    pub event: String,
    pub data: String,
}

/// One visualization_msgs/Marker, the fields babble draws with.
#[derive(Debug, Clone, PartialEq)]
pub struct Marker {
    pub header: Header,
    pub ns: String,
    pub id: i32,
    pub kind: i32,
    pub action: i32,
    pub position: [f64; 3],
    pub scale: [f64; 3],
    pub rgba: [f32; 4],
    pub points: Vec<[f64; 3]>,
}

/// A diagnostic_msgs/DiagnosticStatus.
#[derive(Debug, Clone, PartialEq)]
pub struct DiagnosticStatus {
    pub level: u8,
    pub name: String,
    pub message: String,
    pub hardware_id: String,
    pub values: Vec<(String, String)>,
}

// Smallest encodings, for array-length checks.
const HEADER_BYTES: usize = 4 + 8 + 4;
const MARKER_BYTES: usize = HEADER_BYTES + 4 + 3 * 4 + 10 * 8 + 4 * 4 + 8 + 1 + 4 + 4 + 4 + 4 + 1;
const POINT_BYTES: usize = 24;
const COLOR_BYTES: usize = 16;
const STATUS_BYTES: usize = 1 + 4 * 4;
const KEY_VALUE_BYTES: usize = 8;
const MUSCLE_COMMAND_BYTES: usize = 4 + 8 + 8 + 1;
const MUSCLE_STATE_BYTES: usize = 4 + 5 * 8 + 1;

/// The header stamp (ns since the epoch) of a message that begins with a
/// std_msgs/Header, as every message of the arm stack does.
pub fn header_stamp(data: &[u8]) -> Result<u64, DecodeError> {
    let mut c = Cursor::new(data, crate::ros1::HEADER.name);
    c.u32()?;
    let secs = c.u32()?;
    let nsecs = c.u32()?;
    Ok(secs as u64 * 1_000_000_000 + nsecs as u64)
}

pub fn musculature_command(data: &[u8]) -> Result<MusculatureCommand, DecodeError> {
    let mut c = Cursor::new(data, "arl_hw_msgs/MusculatureCommand");
    let header = c.header()?;
    let n = c.len(MUSCLE_COMMAND_BYTES)?;
    let mut muscles = Vec::with_capacity(n);
    for _ in 0..n {
        muscles.push(MuscleCommand {
            name: c.string()?,
            pressure: c.f64()?,
            activation: c.f64()?,
            control_mode: c.u8()?,
        });
    }
    c.finish()?;
    Ok(MusculatureCommand { header, muscles })
}

fn state_fields(c: &mut Cursor) -> Result<MusculatureState, DecodeError> {
    let header = c.header()?;
    let n = c.len(MUSCLE_STATE_BYTES)?;
    let mut muscles = Vec::with_capacity(n);
    for _ in 0..n {
        muscles.push(MuscleState {
            name: c.string()?,
            desired_pressure: c.f64()?,
            current_pressure: c.f64()?,
            tension: c.f64()?,
            tension_filtered: c.f64()?,
            activation: c.f64()?,
            control_mode: c.u8()?,
        });
    }
    Ok(MusculatureState { header, muscles })
}

pub fn musculature_state(data: &[u8]) -> Result<MusculatureState, DecodeError> {
    let mut c = Cursor::new(data, "arl_hw_msgs/MusculatureState");
    let s = state_fields(&mut c)?;
    c.finish()?;
    Ok(s)
}

fn pose_fields(c: &mut Cursor) -> Result<PoseStamped, DecodeError> {
    let header = c.header()?;
    let position = [c.f64()?, c.f64()?, c.f64()?];
    let orientation = [c.f64()?, c.f64()?, c.f64()?, c.f64()?];
    Ok(PoseStamped { header, position, orientation })
}

pub fn pose_stamped(data: &[u8]) -> Result<PoseStamped, DecodeError> {
    let mut c = Cursor::new(data, "geometry_msgs/PoseStamped");
    let p = pose_fields(&mut c)?;
    c.finish()?;
    Ok(p)
}

pub fn training_data(data: &[u8]) -> Result<TrainingData, DecodeError> {
    let mut c = Cursor::new(data, "arl_hand_tracker_msgs/TrainingData");
    let header = c.header()?;
    let state = state_fields(&mut c)?;
    let shoulder = pose_fields(&mut c)?;
    let elbow = pose_fields(&mut c)?;
    let hand = pose_fields(&mut c)?;
    c.finish()?;
    Ok(TrainingData { header, state, shoulder, elbow, hand })
}

/// Which pressure of a muscle message a visitor is given.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MuscleField {
    /// MusculatureCommand: `pressure`, with `control_mode`.
    CommandPressure,
    /// MusculatureState: `current_pressure` (what the regulator reached).
    CurrentPressure,
    /// MusculatureState: `desired_pressure` (the command the arm is holding).
    DesiredPressure,
}

fn visit_state(c: &mut Cursor, desired: bool, f: &mut dyn FnMut(&[u8], f64, u8)) -> Result<(), DecodeError> {
    c.skip_header()?;
    let n = c.len(MUSCLE_STATE_BYTES)?;
    for _ in 0..n {
        let name = c.bytes_ref()?;
        let d = c.f64()?;
        let current = c.f64()?;
        c.skip(24)?;
        let mode = c.u8()?;
        f(name, if desired { d } else { current }, mode);
    }
    Ok(())
}

/// Each muscle's name (raw bytes), pressure and control mode, without building the
/// message: ingest reads hundreds of thousands of these.
pub fn visit_muscles(data: &[u8], field: MuscleField, f: &mut dyn FnMut(&[u8], f64, u8)) -> Result<(), DecodeError> {
    match field {
        MuscleField::CommandPressure => {
            let mut c = Cursor::new(data, "arl_hw_msgs/MusculatureCommand");
            c.skip_header()?;
            let n = c.len(MUSCLE_COMMAND_BYTES)?;
            for _ in 0..n {
                let name = c.bytes_ref()?;
                let pressure = c.f64()?;
                c.skip(8)?;
                let mode = c.u8()?;
                f(name, pressure, mode);
            }
            c.finish()
        }
        MuscleField::CurrentPressure | MuscleField::DesiredPressure => {
            let mut c = Cursor::new(data, "arl_hw_msgs/MusculatureState");
            visit_state(&mut c, field == MuscleField::DesiredPressure, f)?;
            c.finish()
        }
    }
}

/// The marker position of a PoseStamped, without building the message.
pub fn pose_position(data: &[u8]) -> Result<[f64; 3], DecodeError> {
    let mut c = Cursor::new(data, "geometry_msgs/PoseStamped");
    c.skip_header()?;
    let x = [c.f64()?, c.f64()?, c.f64()?];
    c.skip(32)?;
    c.finish()?;
    Ok(x)
}

/// TrainingData's muscles (current pressure) through `f`, and its hand position.
pub fn visit_training(data: &[u8], f: &mut dyn FnMut(&[u8], f64, u8)) -> Result<[f64; 3], DecodeError> {
    let mut c = Cursor::new(data, "arl_hand_tracker_msgs/TrainingData");
    c.skip_header()?;
    visit_state(&mut c, false, f)?;
    for _ in 0..2 {
        c.skip_header()?;
        c.skip(56)?;
    }
    c.skip_header()?;
    let x = [c.f64()?, c.f64()?, c.f64()?];
    c.skip(32)?;
    c.finish()?;
    Ok(x)
}

pub fn event(data: &[u8]) -> Result<Event, DecodeError> {
    let mut c = Cursor::new(data, "babble_msgs/Event");
    let header = c.header()?;
    let e = Event { header, stage: c.string()?, event: c.string()?, data: c.string()? };
    c.finish()?;
    Ok(e)
}

fn marker_fields(c: &mut Cursor) -> Result<Marker, DecodeError> {
    let header = c.header()?;
    let ns = c.string()?;
    let (id, kind, action) = (c.i32()?, c.i32()?, c.i32()?);
    let position = [c.f64()?, c.f64()?, c.f64()?];
    c.skip(32)?; // orientation
    let scale = [c.f64()?, c.f64()?, c.f64()?];
    let rgba = [c.f32()?, c.f32()?, c.f32()?, c.f32()?];
    c.skip(9)?; // lifetime, frame_locked
    let n = c.len(POINT_BYTES)?;
    let mut points = Vec::with_capacity(n);
    for _ in 0..n {
        points.push([c.f64()?, c.f64()?, c.f64()?]);
    }
    let colors = c.len(COLOR_BYTES)?;
    c.skip(colors * COLOR_BYTES)?;
    c.bytes_ref()?; // text
    c.bytes_ref()?; // mesh_resource
    c.u8()?;
    Ok(Marker { header, ns, id, kind, action, position, scale, rgba, points })
}

pub fn marker_array(data: &[u8]) -> Result<Vec<Marker>, DecodeError> {
    let mut c = Cursor::new(data, "visualization_msgs/MarkerArray");
    let n = c.len(MARKER_BYTES)?;
    let mut markers = Vec::with_capacity(n);
    for _ in 0..n {
        markers.push(marker_fields(&mut c)?);
    }
    c.finish()?;
    Ok(markers)
}

pub fn diagnostic_array(data: &[u8]) -> Result<(Header, Vec<DiagnosticStatus>), DecodeError> {
    let mut c = Cursor::new(data, "diagnostic_msgs/DiagnosticArray");
    let header = c.header()?;
    let n = c.len(STATUS_BYTES)?;
    let mut status = Vec::with_capacity(n);
    for _ in 0..n {
        let level = c.u8()?;
        let (name, message, hardware_id) = (c.string()?, c.string()?, c.string()?);
        let k = c.len(KEY_VALUE_BYTES)?;
        let mut values = Vec::with_capacity(k);
        for _ in 0..k {
            values.push((c.string()?, c.string()?));
        }
        status.push(DiagnosticStatus { level, name, message, hardware_id, values });
    }
    c.finish()?;
    Ok((header, status))
}

pub fn float64(data: &[u8]) -> Result<f64, DecodeError> {
    let mut c = Cursor::new(data, "std_msgs/Float64");
    let v = c.f64()?;
    c.finish()?;
    Ok(v)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ros1;
    use proptest::prelude::*;

    #[test]
    fn markers_and_progress_round_trip() {
        let m = marker_array(&ros1::sphere_markers(
            3,
            1.5,
            "X_C",
            &[[0.1, 0.2, 0.3], [0.4, 0.5, 0.6]],
            &[0.005; 2],
            [1.0, 0.5, 0.25, 1.0],
        ))
        .unwrap();
        assert_eq!(m.len(), 1);
        assert_eq!(
            (m[0].ns.as_str(), m[0].id, m[0].kind, m[0].header.frame_id.as_str()),
            ("X_C", 0, ros1::SPHERE_LIST, "base_link")
        );
        assert_eq!(m[0].points, [[0.1, 0.2, 0.3], [0.4, 0.5, 0.6]]);
        assert_eq!((m[0].scale, m[0].rgba), ([0.01; 3], [1.0, 0.5, 0.25, 1.0]));
        let spheres =
            marker_array(&ros1::sphere_markers(3, 1.5, "g", &[[0.0; 3], [1.0; 3]], &[0.01, 0.02], [1.0; 4])).unwrap();
        assert_eq!(
            spheres.iter().map(|s| (s.id, s.kind, s.position, s.scale[0])).collect::<Vec<_>>(),
            [(0, ros1::SPHERE, [0.0; 3], 0.02), (1, ros1::SPHERE, [1.0; 3], 0.04)]
        );
        let r = babble_arm::ProgressReport::new("goal-babbling", 5, 10, "samples", 20, 0.2, Some(0.031));
        let (h, status) = diagnostic_array(&ros1::progress(9, 4.0, &r)).unwrap();
        assert_eq!((h.seq, h.stamp), (9, 4.0));
        assert_eq!(status[0].name, "babble: goal-babbling");
        assert_eq!(status[0].message, r.line());
        let get = |k: &str| status[0].values.iter().find(|(key, _)| key == k).map(|(_, v)| v.as_str());
        assert_eq!(
            (get("done"), get("total"), get("error_m"), get("robot_time_s")),
            (Some("5"), Some("10"), Some("0.031"), Some("4"))
        );
        assert_eq!(float64(&ros1::float64(0.125)).unwrap(), 0.125);
        // A corrupt count is refused before anything is reserved for it.
        let mut bad = ros1::sphere_markers(0, 0.0, "x", &[], &[], [1.0; 4]);
        bad[..4].copy_from_slice(&u32::MAX.to_le_bytes());
        assert!(marker_array(&bad).unwrap_err().to_string().contains("cannot fit"));
    }

    #[test]
    fn round_trips_what_the_recorder_encodes() {
        let names: Vec<String> = (1..=3).map(|i| format!("muscle_{i}")).collect();
        let cmd = musculature_command(&ros1::musculature_command(4, 2.25, &names, &[0.1, 0.2, 0.3])).unwrap();
        assert_eq!(cmd.header.seq, 4);
        assert_eq!(cmd.header.stamp, 2.25);
        assert_eq!(cmd.muscles.iter().map(|m| m.pressure).collect::<Vec<_>>(), [0.1, 0.2, 0.3]);
        assert_eq!(cmd.muscles[2].name, "muscle_3");
        let st =
            musculature_state(&ros1::musculature_state(4, 2.45, &names, &[0.1, 0.2, 0.3], &[0.11, 0.19, 0.3])).unwrap();
        assert_eq!(st.muscles[1].current_pressure, 0.19);
        assert_eq!(st.muscles[1].desired_pressure, 0.2);
        let p = pose_stamped(&ros1::pose_stamped(4, 2.45, [0.5, -0.25, 1.0])).unwrap();
        assert_eq!(p.position, [0.5, -0.25, 1.0]);
        assert_eq!(p.header.frame_id, "base_link");
        let e = event(&ros1::event(1, 0.0, "goal-babbling", "goal", "{\"goal\":3}")).unwrap();
        assert_eq!((e.stage.as_str(), e.event.as_str(), e.data.as_str()), ("goal-babbling", "goal", "{\"goal\":3}"));
    }

    #[test]
    fn a_wrong_type_is_an_error_not_a_panic() {
        let pose = ros1::pose_stamped(1, 0.0, [0.0; 3]);
        let e = musculature_command(&pose).unwrap_err();
        assert!(e.to_string().contains("arl_hw_msgs/MusculatureCommand"), "{e}");
        let cmd = ros1::musculature_command(1, 0.0, &["m".into()], &[0.1]);
        assert!(pose_stamped(&cmd).is_err());
        assert!(musculature_command(&cmd[..cmd.len() - 1]).is_err());
    }

    #[test]
    fn the_visitors_agree_with_the_full_decoders() {
        let names: Vec<String> = (1..=3).map(|i| format!("muscle_{i}")).collect();
        let st = ros1::musculature_state(4, 2.45, &names, &[0.1, 0.2, 0.3], &[0.11, 0.19, 0.3]);
        let mut got = Vec::new();
        visit_muscles(&st, MuscleField::CurrentPressure, &mut |n, v, m| {
            got.push((String::from_utf8(n.to_vec()).unwrap(), v, m))
        })
        .unwrap();
        let full = musculature_state(&st).unwrap();
        assert_eq!(got, full.muscles.iter().map(|m| (m.name.clone(), m.current_pressure, 0)).collect::<Vec<_>>());
        let cmd = ros1::musculature_command(4, 2.25, &names, &[0.1, 0.2, 0.3]);
        let mut got = Vec::new();
        visit_muscles(&cmd, MuscleField::CommandPressure, &mut |_, v, _| got.push(v)).unwrap();
        assert_eq!(got, [0.1, 0.2, 0.3]);
        assert_eq!(pose_position(&ros1::pose_stamped(1, 0.0, [0.5, 0.25, -1.0])).unwrap(), [0.5, 0.25, -1.0]);
        assert!(visit_muscles(&cmd, MuscleField::CurrentPressure, &mut |_, _, _| {}).is_err());
        let td = ros1::training_data(2, 1.0, &names, &[0.1; 3], &[0.2, 0.25, 0.3], [0.4, 0.5, 0.6]);
        let full = training_data(&td).unwrap();
        assert_eq!(full.hand.position, [0.4, 0.5, 0.6]);
        assert_eq!(full.state.muscles[1].current_pressure, 0.25);
        let mut got = Vec::new();
        assert_eq!(visit_training(&td, &mut |_, v, _| got.push(v)).unwrap(), [0.4, 0.5, 0.6]);
        assert_eq!(got, [0.2, 0.25, 0.3]);
    }

    proptest! {
        #[test]
        fn arbitrary_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..512)) {
            let _ = visit_muscles(&bytes, MuscleField::CommandPressure, &mut |_, _, _| {});
            let _ = visit_muscles(&bytes, MuscleField::CurrentPressure, &mut |_, _, _| {});
            let _ = visit_training(&bytes, &mut |_, _, _| {});
            let _ = pose_position(&bytes);
            let _ = musculature_command(&bytes);
            let _ = musculature_state(&bytes);
            let _ = pose_stamped(&bytes);
            let _ = training_data(&bytes);
            let _ = event(&bytes);
        }

        #[test]
        fn truncations_of_valid_messages_are_errors(cut in 0usize..200) {
            let names: Vec<String> = (1..=3).map(|i| format!("muscle_{i}")).collect();
            let b = ros1::musculature_state(1, 1.0, &names, &[0.1; 3], &[0.2; 3]);
            let cut = cut.min(b.len() - 1);
            prop_assert!(musculature_state(&b[..cut]).is_err());
        }
    }
}
