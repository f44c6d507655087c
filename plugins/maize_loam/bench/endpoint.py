"""One Table 4 row: the end point's distance from the goal over the path (both paths from their
start, translation only; also horizontally, x and y only; and with the estimate's start pose
aligned to the truth's, rotation included: each estimate lives in the robot's start frame,
which is pitched and rolled with the ground), the APE (agrimap-cli eval traj, origin alignment), frames/s from the
run's report and the Table 5 figures from its metrics."""
import json
import math
import sys


def load(path):
    poses, quats = {}, {}
    for line in open(path):
        if line.startswith("#") or not line.strip():
            continue
        v = [float(x) for x in line.split()]
        poses[round(v[0], 2)] = v[1:4]
        quats[round(v[0], 2)] = (v[7], v[4], v[5], v[6])  # w x y z
    return poses, quats


def rotate(q, v):
    """v rotated by the unit quaternion q = (w, x, y, z)."""
    w, x, y, z = q
    t = [2 * (y * v[2] - z * v[1]), 2 * (z * v[0] - x * v[2]), 2 * (x * v[1] - y * v[0])]
    return [v[0] + w * t[0] + y * t[2] - z * t[1], v[1] + w * t[1] + z * t[0] - x * t[2],
            v[2] + w * t[2] + x * t[1] - y * t[0]]


(ref, ref_q), (est, est_q) = load(sys.argv[1]), load(sys.argv[2])
report, ape = json.load(open(sys.argv[3])), json.load(open(sys.argv[4]))
days, pipeline = sys.argv[5], sys.argv[6]
keys = sorted(k for k in est if k in ref)
length = sum(math.dist(ref[a], ref[b]) for a, b in zip(keys, keys[1:]))
travel = lambda p: [p[keys[-1]][i] - p[keys[0]][i] for i in range(3)]
end = math.dist(travel(ref), travel(est))
end_xy = math.dist(travel(ref)[:2], travel(est)[:2])
# The estimate's travel in its start frame, then in the truth's start frame.
inv = lambda q: (q[0], -q[1], -q[2], -q[3])
local = rotate(inv(est_q[keys[0]]), travel(est))
end_aligned = math.dist(travel(ref), rotate(ref_q[keys[0]], local))
m = report.get("metrics", {})
fps = report["frames"] / report["wall_time_s"]
apet = ape.get("ape", {}).get("translation_m", {}).get("mean", float("nan"))
aper = ape.get("ape", {}).get("rotation_deg", {}).get("mean", float("nan"))
matched = m.get("map.stalks_matched_per_sweep")
success = m.get("map.association_success")
fmt = lambda v, f: "-" if v is None else f.format(v)
print(f"| {days} | {pipeline} | {length:.2f} | {end:.3f} | {100 * end / length:.2f} | "
      f"{100 * end_xy / length:.2f} | {100 * end_aligned / length:.2f} | "
      f"{apet:.3f} | {aper:.2f} | {fps:.1f} | {fmt(matched, '{:.1f}')} | "
      f"{fmt(None if success is None else 100 * success, '{:.1f}')} |")
