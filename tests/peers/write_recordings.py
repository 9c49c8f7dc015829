"""Write an arm-stack recording with someone else's writer, for `babble ingest` to read.

    python write_recordings.py mcap OUT.mcap EXPECTED.json         # mcap + mcap-ros1-support
    /usr/bin/python3 write_recordings.py bag OUT.bag EXPECTED.json [none|bz2|lz4]   # Debian's rosbag

The message classes are generated at run time (genpy) from the arm's .msg definitions,
typed here from arl_hw_msgs / arl_hand_tracker_msgs, not from babble's. The traffic is
what the arm stack publishes: commands at 5 Hz, /musculature/state and /hand_pose at
100 Hz, /training/state_data at 100 Hz, plus a topic ingest must skip. EXPECTED.json
holds the rows ingest should produce (settle 0.2 s): for each command, the last state
and pose received in (t, t + 0.2].
"""

import json
import random
import sys

HEADER = "uint32 seq\ntime stamp\nstring frame_id"
MUSCLE_COMMAND = (
    "uint8 CONTROL_MODE_BY_PRESSURE=0\nuint8 CONTROL_MODE_BY_ACTIVATION=1\n"
    "string name\nfloat64 pressure\nfloat64 activation\nuint8 control_mode"
)
MUSCLE = (
    "uint8 CONTROL_MODE_BY_PRESSURE=0\nuint8 CONTROL_MODE_BY_ACTIVATION=1\n"
    "string name\nfloat64 desired_pressure\nfloat64 current_pressure\nfloat64 tension\n"
    "float64 tension_filtered\nfloat64 activation\nuint8 control_mode"
)
POINT = "float64 x\nfloat64 y\nfloat64 z"
QUATERNION = "float64 x\nfloat64 y\nfloat64 z\nfloat64 w"
POSE = "Point position\nQuaternion orientation"
SEP = "\n" + "=" * 80 + "\n"


def full(text, deps):
    return text + "".join(f"{SEP}MSG: {name}\n{body}" for name, body in deps)


DEFS = {
    "arl_hw_msgs/MusculatureCommand": full(
        "Header header\nMuscleCommand[] muscle_commands",
        [("std_msgs/Header", HEADER), ("arl_hw_msgs/MuscleCommand", MUSCLE_COMMAND)],
    ),
    "arl_hw_msgs/MusculatureState": full(
        "Header header\nMuscle[] muscle_states", [("std_msgs/Header", HEADER), ("arl_hw_msgs/Muscle", MUSCLE)]
    ),
    "geometry_msgs/PoseStamped": full(
        "Header header\nPose pose",
        [
            ("std_msgs/Header", HEADER),
            ("geometry_msgs/Pose", POSE),
            ("geometry_msgs/Point", POINT),
            ("geometry_msgs/Quaternion", QUATERNION),
        ],
    ),
    "arl_hand_tracker_msgs/TrainingData": full(
        "std_msgs/Header header\narl_hw_msgs/MusculatureState musculature_state\n"
        "geometry_msgs/PoseStamped shoulder_pose\ngeometry_msgs/PoseStamped elbow_pose\n"
        "geometry_msgs/PoseStamped hand_pose",
        [
            ("std_msgs/Header", HEADER),
            ("arl_hw_msgs/MusculatureState", "Header header\nMuscle[] muscle_states"),
            ("arl_hw_msgs/Muscle", MUSCLE),
            ("geometry_msgs/PoseStamped", "Header header\nPose pose"),
            ("geometry_msgs/Pose", POSE),
            ("geometry_msgs/Point", POINT),
            ("geometry_msgs/Quaternion", QUATERNION),
        ],
    ),
    "std_msgs/String": "string data",
}

N_MUSCLES = 6
# BABBLE_RECORDING_SECONDS: shorter recordings, e.g. seeds for the fuzzer (fuzz/corpus.sh).
SECONDS = float(__import__("os").environ.get("BABBLE_RECORDING_SECONDS", "4.0"))


def classes(generate_dynamic):
    out = {}
    for name, text in DEFS.items():
        out[name] = generate_dynamic(name, text)[name]
    return out


def traffic(cls, Time):
    """(topic, ns, message) in receive order, and the rows ingest should produce."""
    rng = random.Random(11)
    names = [f"muscle_{i + 1}" for i in range(N_MUSCLES)]
    msgs, commands, states, poses = [], [], [], []
    cmd = [0.2] * N_MUSCLES
    measured = list(cmd)
    for tick in range(int(SECONDS * 100)):
        ns = 1_700_000_000_000_000_000 + tick * 10_000_000 + 1_000  # an absolute ROS time
        stamp = Time(ns // 10**9, ns % 10**9)
        if tick % 20 == 5:
            cmd = [min(0.4, max(0.0, c + rng.uniform(-0.05, 0.05))) for c in cmd]
            m = cls["arl_hw_msgs/MusculatureCommand"]()
            m.header.stamp = stamp
            m.muscle_commands = [command_element(n, p) for n, p in zip(names, cmd)]
            msgs.append(("/musculature/command", ns, m))
            commands.append((ns, list(cmd)))
        measured = [q + 0.3 * (c - q) + rng.uniform(-0.002, 0.002) for q, c in zip(measured, cmd)]
        st = cls["arl_hw_msgs/MusculatureState"]()
        st.header.stamp = stamp
        st.muscle_states = [state_element(n, c, q) for n, c, q in zip(names, cmd, measured)]
        msgs.append(("/musculature/state", ns + 100, st))
        states.append((ns + 100, list(measured)))
        x = [0.3 + 0.2 * measured[0], -0.1 + 0.2 * measured[1], -0.3 + 0.3 * measured[2]]
        pose = cls["geometry_msgs/PoseStamped"]()
        pose.header.stamp = stamp
        pose.header.frame_id = "base_link"
        pose.pose.position.x, pose.pose.position.y, pose.pose.position.z = x
        pose.pose.orientation.w = 1.0
        msgs.append(("/hand_pose", ns + 200, pose))
        poses.append((ns + 200, x))
        td = cls["arl_hand_tracker_msgs/TrainingData"]()
        td.header.stamp = stamp
        td.musculature_state = st
        td.hand_pose = pose
        msgs.append(("/training/state_data", ns + 300, td))
        if tick % 50 == 0:
            s = cls["std_msgs/String"]()
            s.data = "not for ingest"
            msgs.append(("/rosout_like", ns + 400, s))
    t0 = msgs[0][1]
    rows = []
    for k, (t, q_cmd) in enumerate(commands):
        end = t + 200_000_000
        if k + 1 < len(commands):
            end = min(end, commands[k + 1][0])
        s = [v for v in states if t < v[0] <= end]
        p = [v for v in poses if t < v[0] <= end]
        if s and p:
            rows.append({"t": (t - t0) / 1e9, "q_command": q_cmd, "q": s[-1][1], "x": p[-1][1]})
    return msgs, {"muscles": names, "rows": rows, "skipped": ["/rosout_like"]}


def command_element(name, pressure):
    e = COMMAND_ELEMENT()
    e.name, e.pressure, e.activation, e.control_mode = name, pressure, 0.0, 0
    return e


def state_element(name, desired, current):
    e = STATE_ELEMENT()
    e.name, e.desired_pressure, e.current_pressure = name, desired, current
    e.tension = e.tension_filtered = e.activation = 0.0
    e.control_mode = 0
    return e


COMMAND_ELEMENT = STATE_ELEMENT = None


def main():
    global COMMAND_ELEMENT, STATE_ELEMENT
    kind, out, expected = sys.argv[1], sys.argv[2], sys.argv[3]
    if kind == "mcap":
        from mcap_ros1._vendor.genpy import Time
        from mcap_ros1._vendor.genpy.dynamic import generate_dynamic
        from mcap_ros1.writer import Writer
    else:
        import rosbag
        from genpy import Time
        from genpy.dynamic import generate_dynamic
    cls = classes(generate_dynamic)
    sub = generate_dynamic("arl_hw_msgs/MusculatureCommand", DEFS["arl_hw_msgs/MusculatureCommand"])
    COMMAND_ELEMENT = sub["arl_hw_msgs/MuscleCommand"]
    STATE_ELEMENT = generate_dynamic("arl_hw_msgs/MusculatureState", DEFS["arl_hw_msgs/MusculatureState"])[
        "arl_hw_msgs/Muscle"
    ]
    msgs, exp = traffic(cls, Time)
    if kind == "mcap":
        with open(out, "wb") as f:
            w = Writer(f)
            for topic, ns, m in msgs:
                w.write_message(topic, m, log_time=ns, publish_time=ns)
            w.finish()
    else:
        compression = sys.argv[4] if len(sys.argv) > 4 else "none"
        with rosbag.Bag(out, "w", compression=compression) as bag:
            for topic, ns, m in msgs:
                bag.write(topic, m, Time(ns // 10**9, ns % 10**9))
    with open(expected, "w") as f:
        json.dump(exp, f)
    print(f"{out}: {len(msgs)} messages, {len(exp['rows'])} expected rows")


if __name__ == "__main__":
    main()
