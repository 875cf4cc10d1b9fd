#!/usr/bin/python3
"""Splices two time ranges of a survey bag into one continuous drive: a kidnap test.

The messages of [first_start, first_end) are copied, then those of [second_start,
second_end) follow as if the drive went on: their stamps are shifted to continue 1/126 s
after the first part, and the odometry is translated so it continues where the first part
stopped (the wheels never noticed). Ground truth (/ground_truth/pose) and GPS keep their
real positions, so the true position jumps at the splice: the localizer must notice
and find the vehicle again. Times are seconds after the bag's first message.
The output is written beside its target and renamed into place.

Usage: splice_bags.py IN.bag OUT.bag --first 0 20 --second 45 65 [--odom-topic /odom]
"""
import argparse
import os
import sys

import rosbag
import rospy

from edenet_localization.atomic import atomic_path


def shifted(msg, dt):
    if hasattr(msg, "header"):
        msg.header.stamp = msg.header.stamp + dt
    return msg


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("inp")
    p.add_argument("out")
    p.add_argument("--first", nargs=2, type=float, required=True, metavar=("START", "END"))
    p.add_argument("--second", nargs=2, type=float, required=True, metavar=("START", "END"))
    p.add_argument("--odom-topic", default="/odom")
    a = p.parse_args(argv)
    if not (a.first[0] < a.first[1] and a.second[0] < a.second[1]):
        sys.exit("splice_bags: each range needs START < END")

    with rosbag.Bag(a.inp) as bag:
        t0 = bag.get_start_time()
        r1 = [rospy.Time.from_sec(t0 + t) for t in a.first]
        r2 = [rospy.Time.from_sec(t0 + t) for t in a.second]
        dt = (r1[1] - r2[0]) + rospy.Duration(1.0 / 126.0)
        # Odometry at the end of part one and the start of part two: the offset that
        # makes part two's odometry continue from part one's.
        last1 = first2 = None
        for _, m, t in bag.read_messages(topics=[a.odom_topic], start_time=r1[0], end_time=r1[1]):
            last1 = m.pose.pose.position
        for _, m, t in bag.read_messages(topics=[a.odom_topic], start_time=r2[0], end_time=r2[1]):
            first2 = m.pose.pose.position
            break
        if last1 is None or first2 is None:
            sys.exit("splice_bags: %s has no odometry on %s in both ranges" % (a.inp, a.odom_topic))
        ox, oy = last1.x - first2.x, last1.y - first2.y

        with atomic_path(a.out) as tmp, rosbag.Bag(tmp, "w") as out:
            n1 = n2 = 0
            for topic, m, t in bag.read_messages(start_time=r1[0], end_time=r1[1]):
                out.write(topic, m, t)
                n1 += 1
            for topic, m, t in bag.read_messages(start_time=r2[0], end_time=r2[1]):
                if topic == a.odom_topic:
                    m.pose.pose.position.x += ox
                    m.pose.pose.position.y += oy
                out.write(topic, shifted(m, dt), t + dt)
                n2 += 1
    print("splice_bags: %d + %d messages -> %s (splice at %.3f s)" % (n1, n2, a.out, r1[1].to_sec()))


if __name__ == "__main__":
    main()
