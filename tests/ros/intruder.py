"""A second driver that appears mid-run: a rospy node, not babble, that publishes
arl_hw_msgs/MusculatureCommand on /musculature/command.

    /usr/bin/python3 tests/ros/intruder.py NAME RATE_HZ SECONDS

Prints `advertised` once the master has its publisher, then publishes every muscle at
0.2 MPa at RATE_HZ for SECONDS and unregisters.
"""

import sys
import time

import rospy

from arm_client import Command


def main():
    name, rate, seconds = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
    rospy.init_node(name, disable_signals=True)
    pub = rospy.Publisher("/musculature/command", Command["arl_hw_msgs/MusculatureCommand"], queue_size=10)
    print("advertised", flush=True)
    Element = Command["arl_hw_msgs/MuscleCommand"]
    end = time.time() + seconds
    while time.time() < end:
        msg = Command["arl_hw_msgs/MusculatureCommand"]()
        msg.muscle_commands = [Element(name=f"muscle_{i + 1}", pressure=0.2, activation=0.0, control_mode=0)
                               for i in range(24)]
        pub.publish(msg)
        time.sleep(1.0 / rate)
    pub.unregister()
    rospy.signal_shutdown("done")


if __name__ == "__main__":
    main()
