"""A rospy node that talks to `babble sim-arm --ros` as a user's own script would.

    /usr/bin/python3 tests/ros/arm_client.py PRESSURE

The arm's message types are generated at run time from their .msg text (genpy), so
rospy checks babble's md5sums against its own on every connection. Publishes a
pressure command for all 24 muscles until a /musculature/state and a
/training/state_data report it as desired and the measured pressures have followed;
prints what it saw as JSON.
"""

import json
import sys
import time

import genpy.dynamic
import rospy

HEADER = "uint32 seq\ntime stamp\nstring frame_id"
CONST = "uint8 CONTROL_MODE_BY_PRESSURE=0\nuint8 CONTROL_MODE_BY_ACTIVATION=1\n"
MUSCLE_COMMAND = CONST + "string name\nfloat64 pressure\nfloat64 activation\nuint8 control_mode"
MUSCLE = (CONST + "string name\nfloat64 desired_pressure\nfloat64 current_pressure\nfloat64 tension\n"
          "float64 tension_filtered\nfloat64 activation\nuint8 control_mode")
POSE = "Point position\nQuaternion orientation"
SEP = "\n" + "=" * 80 + "\nMSG: "


def full(text, deps):
    return text + "".join(f"{SEP}{n}\n{b}" for n, b in deps)


geometry = [("geometry_msgs/Pose", POSE), ("geometry_msgs/Point", "float64 x\nfloat64 y\nfloat64 z"),
            ("geometry_msgs/Quaternion", "float64 x\nfloat64 y\nfloat64 z\nfloat64 w")]
Command = genpy.dynamic.generate_dynamic(
    "arl_hw_msgs/MusculatureCommand",
    full("Header header\nMuscleCommand[] muscle_commands",
         [("std_msgs/Header", HEADER), ("arl_hw_msgs/MuscleCommand", MUSCLE_COMMAND)]))
State = genpy.dynamic.generate_dynamic(
    "arl_hw_msgs/MusculatureState",
    full("Header header\nMuscle[] muscle_states", [("std_msgs/Header", HEADER), ("arl_hw_msgs/Muscle", MUSCLE)]))
Training = genpy.dynamic.generate_dynamic(
    "arl_hand_tracker_msgs/TrainingData",
    full("std_msgs/Header header\narl_hw_msgs/MusculatureState musculature_state\n"
         "geometry_msgs/PoseStamped shoulder_pose\ngeometry_msgs/PoseStamped elbow_pose\n"
         "geometry_msgs/PoseStamped hand_pose",
         [("std_msgs/Header", HEADER), ("arl_hw_msgs/MusculatureState", "Header header\nMuscle[] muscle_states"),
          ("arl_hw_msgs/Muscle", MUSCLE), ("geometry_msgs/PoseStamped", "Header header\nPose pose")] + geometry))


def main():
    pressure = float(sys.argv[1])
    seen = {"states": 0, "training": 0, "desired": None, "current": None, "hand": None}

    def on_state(m):
        seen["states"] += 1
        seen["desired"] = [s.desired_pressure for s in m.muscle_states]
        seen["current"] = [s.current_pressure for s in m.muscle_states]
        seen["names"] = [s.name for s in m.muscle_states]

    def on_training(m):
        seen["training"] += 1
        p = m.hand_pose.pose.position
        seen["hand"] = [p.x, p.y, p.z]

    rospy.init_node("arm_client", anonymous=True, disable_signals=True)
    rospy.Subscriber("/musculature/state", State["arl_hw_msgs/MusculatureState"], on_state)
    rospy.Subscriber("/training/state_data", Training["arl_hand_tracker_msgs/TrainingData"], on_training)
    pub = rospy.Publisher("/musculature/command", Command["arl_hw_msgs/MusculatureCommand"], queue_size=10)
    Element = Command["arl_hw_msgs/MuscleCommand"]
    deadline = time.time() + 20
    while time.time() < deadline:
        msg = Command["arl_hw_msgs/MusculatureCommand"]()
        msg.muscle_commands = [Element(name=f"muscle_{i + 1}", pressure=pressure, activation=0.0, control_mode=0)
                               for i in range(24)]
        pub.publish(msg)
        time.sleep(0.2)
        d, c = seen["desired"], seen["current"]
        if d and all(abs(v - pressure) < 1e-12 for v in d) and all(abs(v - pressure) < 0.02 for v in c) \
                and seen["training"] > 0:
            break
    print(json.dumps(seen))
    rospy.signal_shutdown("done")


if __name__ == "__main__":
    main()
