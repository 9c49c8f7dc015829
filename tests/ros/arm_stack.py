"""A rospy stand-in of the arm stack, for `babble arm check`'s tests.

    /usr/bin/python3 tests/ros/arm_stack.py [--bad-md5] [--frame F]

Subscribes to /musculature/command and publishes /musculature/state and /hand_pose
(frame F, default base_link) at 100 Hz: every muscle holds the last commanded pressure
(0.2 MPa at start), the hand sits at a fixed point with 1 mm of tracker noise. The
message types are generated from their .msg text (genpy), so rospy checks md5sums on
every connection. --bad-md5 publishes a MusculatureState whose definition has one more
field: the same type name with another md5sum, as an arm stack built from other .msg
files would. Prints "ready" once publishing; runs until killed.
"""

import random
import signal
import sys
import time

import genpy.dynamic
import rospy

sys.path.insert(0, __file__.rsplit("/", 1)[0])
from arm_client import Command, HEADER, MUSCLE, full  # noqa: E402

bad = "--bad-md5" in sys.argv
frame = sys.argv[sys.argv.index("--frame") + 1] if "--frame" in sys.argv else "base_link"
muscle = MUSCLE + ("\nfloat64 temperature" if bad else "")
State = genpy.dynamic.generate_dynamic(
    "arl_hw_msgs/MusculatureState",
    full("Header header\nMuscle[] muscle_states", [("std_msgs/Header", HEADER), ("arl_hw_msgs/Muscle", muscle)]))
Pose = genpy.dynamic.generate_dynamic(
    "geometry_msgs/PoseStamped",
    full("Header header\nPose pose", [("std_msgs/Header", HEADER), ("geometry_msgs/Pose", "Point position\nQuaternion orientation"),
                                       ("geometry_msgs/Point", "float64 x\nfloat64 y\nfloat64 z"),
                                       ("geometry_msgs/Quaternion", "float64 x\nfloat64 y\nfloat64 z\nfloat64 w")]))

held = [0.2] * 24


def on_command(m):
    for c in m.muscle_commands:
        i = int(c.name.split("_")[1]) - 1
        if 0 <= i < 24 and c.control_mode == 0:
            held[i] = c.pressure


rospy.init_node("arm_stack", disable_signals=True)
# SIGTERM: unregister from the master, so the next check sees this node gone.
signal.signal(signal.SIGTERM, lambda *_: rospy.signal_shutdown("terminated"))
rospy.Subscriber("/musculature/command", Command["arl_hw_msgs/MusculatureCommand"], on_command)
state_pub = rospy.Publisher("/musculature/state", State["arl_hw_msgs/MusculatureState"], queue_size=10)
pose_pub = rospy.Publisher("/hand_pose", Pose["geometry_msgs/PoseStamped"], queue_size=10)
Muscle = State["arl_hw_msgs/Muscle"]
# rospy registers in a background thread: say ready once the master lists this node
# (at this process's API) as the publisher of both topics.
master = rospy.get_master()
while True:
    _, _, state = master.getSystemState()
    pubs = dict(state[0])
    _, _, uri = master.lookupNode(rospy.get_name())
    if uri == rospy.get_node_uri() and all(rospy.get_name() in pubs.get(t, []) for t in ("/musculature/state", "/hand_pose")):
        break
    time.sleep(0.05)
print("ready", flush=True)
rng = random.Random(1)
while not rospy.is_shutdown():
    s = State["arl_hw_msgs/MusculatureState"]()
    s.header.stamp = rospy.Time.now()
    s.muscle_states = [Muscle(name=f"muscle_{i + 1}", desired_pressure=held[i], current_pressure=held[i], tension=0.0,
                              tension_filtered=0.0, activation=0.0, control_mode=0) for i in range(24)]
    state_pub.publish(s)
    p = Pose["geometry_msgs/PoseStamped"]()
    p.header.stamp = rospy.Time.now()
    p.header.frame_id = frame
    p.pose.position.x, p.pose.position.y, p.pose.position.z = (0.35 + rng.gauss(0, 0.001), -0.2 + rng.gauss(0, 0.001),
                                                               0.1 + rng.gauss(0, 0.001))
    p.pose.orientation.w = 1.0
    pose_pub.publish(p)
    time.sleep(0.01)
rospy.sleep(0.1)
