#!/usr/bin/python3
"""`fovx import-bag` streams its camera frames: importing a bag of twice the frames must not
raise the import's peak resident memory by more than 20 %.

The bags are written here with ROS's own Python rosbag, lz4-compressed: 24 and 48 frames of 2000 × 2000 px
mono8 (4 MB each, 96 and 192 MB decompressed), a few scans and navigation messages. An import that held
every image, as before, peaked at about the sum of the frames; one that streams holds one at a time. The
peak is getrusage's ru_maxrss of the child process. Release build only: the sanitizers' quarantine keeps
freed memory. Usage: bag_streaming_memory.py FOVX WORK_DIR
"""
import os
import resource
import shutil
import subprocess
import sys

import rosbag
import rospy
from geometry_msgs.msg import TwistStamped
from sensor_msgs.msg import CameraInfo, Image, Imu, LaserScan, NavSatFix, NavSatStatus

SIDE_PX = 2000


def stamped(msg, t_s, frame):
    msg.header.stamp = rospy.Time.from_sec(t_s)
    msg.header.frame_id = frame
    return msg


def write_bag(path, frames):
    """A bag of `frames` images at 10 Hz from t = 100 s, with scans, fixes, Imu and velocities around them."""
    duration_s = frames / 10.0
    with rosbag.Bag(path, "w", compression="lz4") as bag:
        image = Image(height=SIDE_PX, width=SIDE_PX, encoding="mono8", step=SIDE_PX, data=bytes(SIDE_PX * SIDE_PX))
        info = CameraInfo(height=SIDE_PX, width=SIDE_PX, distortion_model="plumb_bob", D=[0.0] * 5,
                          K=[1000.0, 0.0, 999.5, 0.0, 1000.0, 999.5, 0.0, 0.0, 1.0])
        bag.write("/camera/camera_info", stamped(info, 100.0, "camera"), rospy.Time.from_sec(100.0))
        for k in range(frames):
            t_s = 100.0 + 0.1 * k + 0.05
            bag.write("/camera/image_raw", stamped(image, t_s, "camera"), rospy.Time.from_sec(t_s))
        for k in range(int(duration_s * 10) + 2):
            t_s = 100.0 + 0.1 * k
            scan = LaserScan(angle_min=-1.0, angle_increment=0.5, angle_max=1.0, time_increment=0.001,
                             scan_time=0.1, range_min=0.1, range_max=30.0, ranges=[5.0] * 5)
            bag.write("/scan", stamped(scan, t_s, "laser"), rospy.Time.from_sec(t_s))
            imu = Imu()
            imu.orientation.w = 1.0
            imu.linear_acceleration.z = 9.80665
            bag.write("/imu/data", stamped(imu, t_s - 0.005, "imu"), rospy.Time.from_sec(t_s))
            velocity = TwistStamped()
            bag.write("/vel", stamped(velocity, t_s - 0.005, "gps"), rospy.Time.from_sec(t_s))
            fix = NavSatFix(latitude=52.3, longitude=10.5, altitude=80.0)
            fix.status.status = NavSatStatus.STATUS_FIX
            bag.write("/fix", stamped(fix, t_s, "gps"), rospy.Time.from_sec(t_s + 0.01))


def peak_of_import(fovx, work, frames):
    bag = os.path.join(work, f"frames{frames}.bag")
    write_bag(bag, frames)
    # A child of its own, so that ru_maxrss of the children is this import's peak alone.
    probe = ("import resource, subprocess, sys\n"
             "r = subprocess.run(sys.argv[1:], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)\n"
             "sys.stderr.write(r.stderr)\n"
             "print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss if r.returncode == 0 else -1)\n")
    out = subprocess.run([sys.executable, "-c", probe, fovx, "import-bag", bag, "-o", os.path.join(work, f"d{frames}"),
                          "-q"], capture_output=True, text=True, check=True)
    peak_kib = int(out.stdout.strip())
    if peak_kib < 0:
        sys.exit(f"FAILED: import-bag of {frames} frames failed: {out.stderr}")
    frames_written = sum(name.endswith(".png") for name in os.listdir(os.path.join(work, f"d{frames}", "camera")))
    if frames_written != frames:
        sys.exit(f"FAILED: the import of {frames} frames wrote {frames_written}")
    return peak_kib / 1024.0


def main():
    fovx, work = sys.argv[1], sys.argv[2]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    short, long = peak_of_import(fovx, work, 24), peak_of_import(fovx, work, 48)
    ratio = long / short
    print(f"peak RSS: 24 frames {short:.1f} MiB, 48 frames {long:.1f} MiB, ratio {ratio:.3f} (at most 1.2)")
    if ratio > 1.2:
        sys.exit("FAILED: twice the frames raised the import's peak by more than 20 %")


if __name__ == "__main__":
    main()
