"""A stand-in for the arm stack's /emergency_stop (std_srvs/Empty): prints one line per call."""

import sys

import rospy
from std_srvs.srv import Empty, EmptyResponse


def main():
    rospy.init_node("estop_server", disable_signals=True)

    def handle(_req):
        print("emergency_stop called", flush=True)
        return EmptyResponse()

    rospy.Service("/emergency_stop", Empty, handle)
    print("ready", flush=True)
    rospy.spin()


if __name__ == "__main__":
    sys.exit(main())
