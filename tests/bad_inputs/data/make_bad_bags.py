#!/usr/bin/python3
"""Writes the bad bench bags of tests/bad_inputs/bench_bags.cases (python3-rosbag, the bench's own
writer): each bag is right but for the one thing its name says. Run from this folder to rebuild
them:  /usr/bin/python3 make_bad_bags.py
The byte-level ones (version, compression, chunk) are patched copies of a bag this script writes."""
import os
import struct

import rosbag
import rospy
from sensor_msgs.msg import Image, JointState
from tf2_msgs.msg import TFMessage
from geometry_msgs.msg import TransformStamped

UR_JOINTS = ["shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint", "wrist_2_joint", "wrist_3_joint"]
HOME_RAD = [0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0]


def stamp(t_s):
    return rospy.Time(0, round(t_s * 1e9))  # from_sec rounds 1.2 s down to 1199999999 ns


def joints(t_s, names=UR_JOINTS, positions=HOME_RAD):
    m = JointState()
    m.header.stamp = stamp(t_s)
    m.name, m.position = list(names), list(positions)
    return m


def write(name, messages, compression="none"):  # images bz2-packed: zeros, kept small
    with rosbag.Bag(name, "w", compression=compression) as bag:
        for topic, msg, t_s in messages:
            bag.write(topic, msg, stamp(t_s))


def image(t_s, width=346, height=260, encoding="mono16", step=None, data_bytes=None, bigendian=0):
    m = Image()
    m.header.stamp = stamp(t_s)
    m.width, m.height, m.encoding, m.is_bigendian = width, height, encoding, bigendian
    bpp = {"mono8": 1, "mono16": 2, "rgb8": 3, "rgb16": 6}.get(encoding, 2)
    m.step = width * bpp if step is None else step
    m.data = bytes((m.step * height) if data_bytes is None else data_bytes)
    return m


def transform(t_s, parent, child):
    x = TransformStamped()
    x.header.stamp, x.header.frame_id, x.child_frame_id = stamp(t_s), parent, child
    x.transform.rotation.w = 1.0
    return x


def good_joint_bag(name, compression):
    write(name, [("/joint_states", joints(1.0 + 0.1 * k), 1.0 + 0.1 * k) for k in range(4)], compression)


def patched(source, target, old, new, count=1):
    data = open(source, "rb").read()
    assert data.count(old) >= count, (source, old)
    open(target, "wb").write(data.replace(old, new, count))


def main():
    write("joints_positions_short.bag", [("/joint_states", joints(1.0, positions=HOME_RAD[:5]), 1.0)])
    # Recorded in order, stamped out of it (a driver's clock stepping back).
    write("joints_out_of_order.bag", [("/joint_states", joints(stamp_s), bag_s) for stamp_s, bag_s in ((1.0, 1.0), (1.2, 1.1), (1.1, 1.2))])
    write("joints_without_wrist_3.bag", [("/joint_states", joints(t, UR_JOINTS[:5], HOME_RAD[:5]), t) for t in (1.0, 1.1)])
    write("joints_single_state.bag", [("/joint_states", joints(1.0), 1.0)])
    empty_tf = TFMessage()
    write("tf_without_transforms.bag", [("/tf", empty_tf, 1.0)])
    write("tf_without_tool.bag", [("/tf", TFMessage([transform(1.0, "world", "base"), transform(1.0, "tool0", "mockup")]), 1.0)])
    write("image_data_short.bag", [("/dvs/image_raw", image(1.0, data_bytes=346 * 2 * 259), 1.0)], "bz2")
    write("image_other_size.bag", [("/dvs/image_raw", image(t, width=240, height=180, encoding="mono8"), t) for t in (1.0, 1.1)], "bz2")
    write("image_encoding_yuv422.bag", [("/dvs/image_raw", image(1.0, encoding="yuv422", step=346 * 2), 1.0)], "bz2")
    write("image_big_endian.bag", [("/dvs/image_raw", image(1.0, bigendian=1), 1.0)], "bz2")
    good_joint_bag("_plain.bag", "none")
    good_joint_bag("_lz4.bag", "lz4")
    good_joint_bag("_bz2.bag", "bz2")
    patched("_plain.bag", "version_3.bag", b"#ROSBAG V2.0", b"#ROSBAG V3.0")
    patched("_plain.bag", "chunk_compression_unknown.bag", b"compression=none", b"compression=zstd")
    for kind in ("lz4", "bz2"):
        data = bytearray(open(f"_{kind}.bag", "rb").read())
        chunk = next(r for r in records(data, len(b"#ROSBAG V2.0\n")) if r["op"] == 5)
        for i in range(chunk["data_at"] + 8, chunk["data_at"] + 40):
            data[i] ^= 0x5A
        open(f"chunk_{kind}_garbled.bag", "wb").write(bytes(data))
    # A message record (inside an uncompressed chunk) whose data length runs past its chunk.
    data = bytearray(open("_plain.bag", "rb").read())
    chunk = next(r for r in records(data, len(b"#ROSBAG V2.0\n")) if r["op"] == 5)
    message = next(r for r in records(data, chunk["data_at"], chunk["data_at"] + chunk["data_len"]) if r["op"] == 2)
    struct.pack_into("<I", data, message["data_at"] - 4, 0x7FFFFFF0)
    open("message_longer_than_chunk.bag", "wb").write(bytes(data))
    for scratch in ("_plain.bag", "_lz4.bag", "_bz2.bag"):
        os.remove(scratch)


def records(data, at, end=None):
    """The records from `at` to `end` (ROS bag 2.0: header length, fields name=value, data length,
    data), each as its op code and where its data lies."""
    end = len(data) if end is None else end
    while at + 4 <= end:
        (header_len,) = struct.unpack_from("<I", data, at)
        fields, f = {}, at + 4
        while f < at + 4 + header_len:
            (field_len,) = struct.unpack_from("<I", data, f)
            name, _, value = bytes(data[f + 4 : f + 4 + field_len]).partition(b"=")
            fields[name], f = value, f + 4 + field_len
        (data_len,) = struct.unpack_from("<I", data, f)
        yield {"op": fields[b"op"][0], "data_at": f + 4, "data_len": data_len}
        at = f + 4 + data_len

if __name__ == "__main__":
    main()
