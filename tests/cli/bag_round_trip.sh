#!/usr/bin/env bash
# fovx export-bag and import-bag from the command line (docs/rosbag.md):
# - ROS's own Python reader (python3-rosbag, not our C++ path) reads the exported bag, and scipy turns its
#   ROS frames back into ours from spec/conventions.md's definitions (written out here, not fovx's);
# - the maps (laser-only and fused) of the imported dataset are those of the original, byte for byte;
# - usage and input errors exit 2 with a message naming what is wrong.
# Usage: bag_round_trip.sh FOVX WORK_DIR
set -euo pipefail
fovx=$1 work=$2
rm -rf "$work" && mkdir -p "$work"
run() { "$@" > "$work/run.log" 2>&1 || { cat "$work/run.log"; echo "FAILED: $*"; exit 1; }; }
run "$fovx" simulate meadow-short -o "$work/original" --scans 40 --quiet
run "$fovx" export-bag "$work/original" -o "$work/meadow.bag" --quiet
"$fovx" import-bag "$work/meadow.bag" --list > "$work/list.txt"
grep -q "/scan  sensor_msgs/LaserScan  40 messages" "$work/list.txt" || { cat "$work/list.txt"; echo "FAILED: --list"; exit 1; }

/usr/bin/python3 - "$work" <<'PY'
import csv, json, math, sys
import numpy as np
import rosbag
from scipy.spatial.transform import Rotation

work = sys.argv[1]
failures = []
def check(ok, what):
    if not ok:
        print("FAILED: " + what)
        failures.append(what)

def rows(name):
    with open(f"{work}/original/{name}") as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))

manifest = json.load(open(f"{work}/original/manifest.json"))
scans, frames, navigation = rows("laser/scans.csv"), rows("camera/frames.csv"), rows("navigation.csv")
bag = rosbag.Bag(f"{work}/meadow.bag")
info = bag.get_type_and_topic_info().topics
expected = {"/scan": ("sensor_msgs/LaserScan", len(scans)), "/camera/image_raw": ("sensor_msgs/Image", len(frames)),
            "/camera/camera_info": ("sensor_msgs/CameraInfo", len(frames)), "/fix": ("sensor_msgs/NavSatFix", len(navigation)),
            "/imu/data": ("sensor_msgs/Imu", len(navigation)), "/vel": ("geometry_msgs/TwistStamped", len(navigation)),
            "/fovx/dataset": ("std_msgs/String", 1)}
for topic, (kind, count) in expected.items():
    check(topic in info and info[topic].msg_type == kind and info[topic].message_count == count, f"{topic}: {kind} x {count}")

# spec/conventions.md: a LaserScan angle α is our φ = −α; stamps are 10^9 s + dataset time.
laser = manifest["laser"]
for k, (_, m, _) in enumerate(bag.read_messages(topics=["/scan"])):
    check(m.angle_min == np.float32(-laser["first_beam_angle_rad"]), f"scan {k}: angle_min")
    check(m.angle_increment == np.float32(-laser["angular_step_rad"]), f"scan {k}: angle_increment")
    t = float(scans[k]["t_start_s"])
    check(abs(m.header.stamp.secs - 1e9 + m.header.stamp.nsecs * 1e-9 - t) < 1e-6, f"scan {k}: stamp")
    ranges = np.array([float(scans[k][f"range_{i}_m"]) for i in range(laser["beam_count"])], dtype=np.float32)
    check(np.array_equal(np.array(m.ranges, dtype=np.float32), ranges, equal_nan=True), f"scan {k}: ranges")

# ENU = (east, north, up) of o = (north, east, down); base_link (forward, left, up) of b (forward, right, down).
R_enu_from_ned = np.array([[0, 1, 0], [1, 0, 0], [0, 0, -1]], dtype=float)
R_flu_from_frd = np.diag([1.0, -1.0, -1.0])
for k, (_, m, t) in enumerate(bag.read_messages(topics=["/imu/data"])):
    q = m.orientation
    R_enu_from_flu = Rotation.from_quat([q.x, q.y, q.z, q.w]).as_matrix()
    R_o_from_b = R_enu_from_ned.T @ R_enu_from_flu @ R_flu_from_frd
    yaw, pitch, roll = Rotation.from_matrix(R_o_from_b).as_euler("ZYX")
    row = navigation[k]
    want = np.array([float(row["yaw_rad"]), float(row["pitch_rad"]), float(row["roll_rad"])])
    diff = (np.array([yaw, pitch, roll]) - want + math.pi) % (2 * math.pi) - math.pi
    check(np.abs(diff).max() < 1e-9, f"imu {k}: attitude {yaw, pitch, roll} against {want}")
    # at the bag time of a solution's publication, stamped at its validity
    check(abs(t.to_sec() - 1e9 - float(row["t_publish_s"])) < 1e-6, f"imu {k}: bag time is the publication time")
for k, (_, m, _) in enumerate(bag.read_messages(topics=["/fix"])):
    check(m.latitude == float(navigation[k]["lat_deg"]) and m.longitude == float(navigation[k]["lon_deg"]), f"fix {k}")
for k, (_, m, _) in enumerate(bag.read_messages(topics=["/vel"])):
    row = navigation[k]
    check(np.allclose([m.twist.linear.x, m.twist.linear.y, m.twist.linear.z],
                      [float(row["v_east_m_s"]), float(row["v_north_m_s"]), -float(row["v_down_m_s"])], atol=1e-12), f"vel {k}")
camera = manifest["camera"]
for k, (_, m, _) in enumerate(bag.read_messages(topics=["/camera/camera_info"])):
    check(m.distortion_model == "plumb_bob" and list(m.K) == [camera["fx_px"], 0, camera["cx_px"], 0, camera["fy_px"], camera["cy_px"], 0, 0, 1],
          f"camera_info {k}")
print(f"ROS's reader: {sum(v[1] for v in expected.values())} messages checked, {len(failures)} failures")
sys.exit(1 if failures else 0)
PY

run "$fovx" import-bag "$work/meadow.bag" -o "$work/imported" --quiet
for d in original imported; do
  run "$fovx" map "$work/$d" -o "$work/$d.bt" --quiet
  run "$fovx" map "$work/$d" -o "$work/${d}_fused.bt" --fusion --quiet
done
cmp "$work/original.bt" "$work/imported.bt" || { echo "FAILED: the laser map of the imported dataset differs"; exit 1; }
cmp "$work/original_fused.bt" "$work/imported_fused.bt" || { echo "FAILED: the fused map of the imported dataset differs"; exit 1; }
cmp "$work/original_fused_laser.bt" "$work/imported_fused_laser.bt" || { echo "FAILED: the fused run's laser map differs"; exit 1; }

# Usage and input errors: exit 2, a message naming the problem.
expect_error() {  # expect_error PATTERN COMMAND...
  local pattern=$1; shift
  set +e; "$@" > "$work/out.txt" 2> "$work/err.txt"; local status=$?; set -e
  [[ $status -eq 2 ]] || { echo "FAILED: $* exited $status, not 2"; exit 1; }
  grep -q -- "$pattern" "$work/err.txt" || { cat "$work/err.txt"; echo "FAILED: $*: no '$pattern'"; exit 1; }
}
expect_error "give the dataset directory with -o" "$fovx" import-bag "$work/meadow.bag"
expect_error "has no topic /laser" "$fovx" import-bag "$work/meadow.bag" -o "$work/x" --scan-topic /laser
expect_error "is not a readable ROS1 bag" "$fovx" import-bag "$work/list.txt" -o "$work/x"
expect_error "does not exist" "$fovx" import-bag "$work/nothing.bag" --list
expect_error "refusing to write into it" "$fovx" import-bag "$work/meadow.bag" -o "$work/original/laser"
expect_error "directory does not exist" "$fovx" export-bag "$work/original" -o "$work/no/such/dir.bag"
[[ ! -e $work/x ]] || { echo "FAILED: a failed import left $work/x"; exit 1; }
echo "bag round trip: ok"
