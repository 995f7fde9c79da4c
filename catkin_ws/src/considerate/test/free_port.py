#!/usr/bin/python3
"""Print a TCP port for a private ROS master: free now, and below the kernel's ephemeral
range. A random port inside that range can be the local port of one of the many client
connections a test run opens (roslaunch then failed with "Address already in use" in a
fresh-clone CI run); ports below it are only ever taken by listening servers."""
import random
import socket
import sys


def ephemeral_low():
    try:
        with open("/proc/sys/net/ipv4/ip_local_port_range") as f:
            return int(f.read().split()[0])
    except (OSError, ValueError, IndexError):
        return 32768


def main():
    high = ephemeral_low() - 1
    low = min(20000, max(1025, high - 1000))
    for _ in range(500):
        port = random.randint(low, high)
        with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
            try:
                s.bind(("127.0.0.1", port))
            except OSError:
                continue
        print(port)
        return 0
    print("free_port: no free port in %d..%d" % (low, high), file=sys.stderr)
    return 1


if __name__ == "__main__":
    sys.exit(main())
