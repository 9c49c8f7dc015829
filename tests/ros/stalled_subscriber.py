"""A subscriber that connects to every publisher of the given topics and never reads.

    ROS_MASTER_URI=http://127.0.0.1:PORT /usr/bin/python3 tests/ros/stalled_subscriber.py TOPIC...

It asks the master for the topics' publishers every 0.2 s (babble's appear and go with
each stage), connects to each over TCPROS with a 2 KB receive buffer and never reads, as
a frozen viewer or a stuck rosbag would. Prints "connected N" lines as it goes and runs
until it is killed. Only the standard library: no rospy, nothing registered with the
master.
"""

import os
import socket
import struct
import sys
import time
import xmlrpc.client

CALLER = "/stalled_subscriber"


def header(fields):
    body = b"".join(struct.pack("<I", len(f)) + f for f in (f"{k}={v}".encode() for k, v in fields.items()))
    return struct.pack("<I", len(body)) + body


def main():
    topics = set(sys.argv[1:])
    master = xmlrpc.client.ServerProxy(os.environ["ROS_MASTER_URI"])
    held = {}
    while True:
        try:
            _, _, (publishers, _, _) = master.getSystemState(CALLER)
        except OSError:
            time.sleep(0.2)
            continue
        for topic, nodes in publishers:
            if topic not in topics and not any(topic.startswith(t.rstrip("*")) for t in topics if t.endswith("*")):
                continue
            for node in nodes:
                try:
                    code, _, api = master.lookupNode(CALLER, node)
                    if code != 1 or (topic, api) in held:
                        continue
                    code, _, proto = xmlrpc.client.ServerProxy(api).requestTopic(CALLER, topic, [["TCPROS"]])
                    if code != 1:
                        continue
                    s = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
                    s.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 2048)
                    s.connect((proto[1], proto[2]))
                    s.sendall(header({"callerid": CALLER, "topic": topic, "md5sum": "*", "type": "*"}))
                    held[(topic, api)] = s
                    print(f"connected {len(held)} {topic} {node}", flush=True)
                except OSError:
                    continue
        time.sleep(0.2)


if __name__ == "__main__":
    main()
