#!/usr/bin/env bash
# `fovx calibrate`'s result read by other tools' means: the YAML by OpenCV's cv::FileStorage, the
# quaternion, Euler angles, ROS line and URDF joint rebuilt by scipy into matrices and compared with
# T_c_from_l, the ROS frames taken from spec/conventions.md's definition (written out here, not fovx's);
# the overlays, one picture per used view, written whole as docs/outputs.md says.
# Usage: calibrate_formats.sh FOVX WORK_DIR
set -euo pipefail
fovx=$1 work=$2
rm -rf "$work" && mkdir -p "$work"
"$fovx" simulate calib-target -o "$work/calib" > "$work/simulate.log" 2>&1 || { cat "$work/simulate.log"; exit 1; }
"$fovx" calibrate "$work/calib" -o "$work/result.json" --overlays "$work/overlays" > "$work/calibrate.log" || { cat "$work/calibrate.log"; exit 1; }
[[ -f $work/result.yaml ]] || { echo "FAILED: no result.yaml beside result.json"; exit 1; }
views=$(/usr/bin/python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["views"])' "$work/result.json")
[[ $(ls "$work/overlays" | grep -c '^view_.*\.png$') -eq $views && -f $work/overlays/.fovx-result.json ]] ||
  { echo "FAILED: the overlays are not one picture per used view ($views) with their marker"; exit 1; }
echo "mine" > "$work/overlays/notes.txt"
"$fovx" calibrate "$work/calib" -o "$work/result.json" --overlays "$work/overlays" > /dev/null
[[ $(cat "$work/overlays/notes.txt") == mine && -z $(ls -A "$work" | grep 'fovx-') ]] ||
  { echo "FAILED: a rerun lost the user's file among the overlays or left a temporary one"; exit 1; }
/usr/bin/python3 - "$work" <<'PY'
import json, re, sys
import cv2
import numpy as np
from scipy.spatial.transform import Rotation

work = sys.argv[1]
result = json.load(open(f"{work}/result.json"))
T = np.eye(4)
T[:3, :3] = result["T_c_from_l"]["rotation"]
T[:3, 3] = result["T_c_from_l"]["translation_m"]
R = T[:3, :3]
failures = []
def check(ok, what):
    print(("ok: " if ok else "FAILED: ") + what)
    if not ok:
        failures.append(what)

fs = cv2.FileStorage(f"{work}/result.yaml", cv2.FILE_STORAGE_READ)
check(np.abs(fs.getNode("T_c_from_l").mat() - T).max() < 1e-15, "the YAML's T_c_from_l is the JSON's")
covariance = fs.getNode("covariance_rotation_vector_translation").mat()
sigma = result["standard_deviations"]
check(np.abs(covariance - covariance.T).max() <= 1e-12 * np.abs(covariance).max(), "the YAML's covariance is symmetric")
check(np.allclose(np.sqrt(np.diag(covariance)), sigma["rotation_vector_rad"] + sigma["translation_m"], rtol=1e-12),
      "the JSON's standard deviations are the roots of the YAML covariance's diagonal")

w, x, y, z = result["quaternion_c_from_l_wxyz"]
check(np.abs(Rotation.from_quat([x, y, z, w]).as_matrix() - R).max() < 1e-12, "the quaternion is R_c_from_l")
e = result["euler_c_from_l_deg"]
check(np.abs(Rotation.from_euler("ZYX", [e["psi"], e["theta"], e["phi"]], degrees=True).as_matrix() - R).max() < 1e-12,
      "the Euler angles (z-y'-x'') are R_c_from_l")

# spec/conventions.md: x_rl = z_l, y_rl = -x_l, z_rl = -y_l; the ROS mounting is T_c_from_l · R_l_from_rl.
R_l_from_rl = np.column_stack([[0, 0, 1], [-1, 0, 0], [0, -1, 0]])
R_ros = R @ R_l_from_rl
ros = result["ros"]
words = ros["static_transform_publisher"].split()
numbers = [float(v) for v in words[3:10]]
check(words[10:] == ["camera_optical_frame", "laser"], "static_transform_publisher names parent, then child")
check(np.abs(np.array(numbers[:3]) - T[:3, 3]).max() < 1e-8, "the ROS line's translation is t_c_l")
check(np.abs(Rotation.from_quat(numbers[3:]).as_matrix() - R_ros).max() < 1e-8, "the ROS line's quaternion is R_c_from_rl")
origin = re.search(r'xyz="([^"]+)" rpy="([^"]+)"', ros["urdf_joint"])
rpy = [float(v) for v in origin.group(2).split()]
check(np.abs(np.array([float(v) for v in origin.group(1).split()]) - T[:3, 3]).max() < 1e-8, "the URDF joint's xyz is t_c_l")
check(np.abs(Rotation.from_euler("xyz", rpy).as_matrix() - R_ros).max() < 1e-8, "the URDF joint's rpy (fixed axes) is R_c_from_rl")
check(np.abs(fs.getNode("T_camera_optical_frame_from_laser").mat()[:3, :3] - R_ros).max() < 1e-15, "the YAML's ROS mounting")
sys.exit(1 if failures else 0)
PY
